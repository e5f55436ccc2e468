//! What co-sim-master's own tests share: the minimal C test FMU (csrc/test_fmu.c, built by build.rs)
//! packaged under any name, and the `cosim` binary of this build run on an SSD. What other crates'
//! tests need too (third-party FMUs, tables, SSD builders, the allocator) is in `acts-test-support`.
#![allow(
    dead_code,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

pub mod process;

use std::path::{Path, PathBuf};
use std::process::Command;

use acts_test_support::table::Table;
use acts_test_support::thirdparty;

/// The `cosim` binary built for this test run; `python`: preload libpython for pythonfmu FMUs.
pub fn cosim(python: bool) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cosim"));
    if python {
        c.arg("--preload").arg(thirdparty::libpython());
    }
    c
}

/// Options for packaging the C test FMU (csrc/test_fmu.c).
pub struct CFmu<'a> {
    pub can_get_and_set_state: bool,
    pub once_per_process: bool,
    /// Unit of u and y (declared in UnitDefinitions with the given SI factor), if any.
    pub unit: Option<(&'a str, f64)>,
}

impl Default for CFmu<'_> {
    fn default() -> Self {
        CFmu {
            can_get_and_set_state: true,
            once_per_process: false,
            unit: None,
        }
    }
}

/// The C test FMU's shared library.
pub fn c_fmu_so() -> &'static str {
    // build.rs sets it whenever the C compiler succeeded; a missing C compiler is a build failure here.
    env!("COSIM_TEST_FMU_SO")
}

/// Packages the C test FMU into `dir/<name>.fmu`.
pub fn c_fmu(dir: &Path, name: &str, options: &CFmu<'_>) -> PathBuf {
    let path = dir.join(format!("{name}.fmu"));
    write_zip(
        &path,
        &[
            (
                "modelDescription.xml",
                c_fmu_description(name, options).as_bytes(),
            ),
            (
                "binaries/linux64/cosim_test_fmu.so",
                &std::fs::read(c_fmu_so()).unwrap(),
            ),
        ],
    );
    path
}

/// The C test FMU's modelDescription.xml.
pub fn c_fmu_description(name: &str, options: &CFmu<'_>) -> String {
    let (units, unit_attr) = match options.unit {
        Some((u, factor)) => (
            format!(
                "<UnitDefinitions><Unit name=\"{u}\"><BaseUnit {} factor=\"{factor}\"/></Unit></UnitDefinitions>",
                if u == "s" { "s=\"1\"" } else { "m=\"1\"" }
            ),
            format!(" unit=\"{u}\""),
        ),
        None => (String::new(), String::new()),
    };
    let md = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="{name}" guid="{{cosim-test-fmu-{name}}}" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="cosim_test_fmu" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="{state}" canBeInstantiatedOnlyOncePerProcess="{once}"/>
  {units}
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"><Real start="0"{unit_attr}/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="calculated"><Real{unit_attr}/></ScalarVariable>
    <ScalarVariable name="t_event" valueReference="2" causality="parameter" variability="fixed"><Real start="1e300"/></ScalarVariable>
    <ScalarVariable name="max_step" valueReference="3" causality="parameter" variability="fixed"><Real start="1e300"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="rejected" valueReference="1" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1"/>
      <Unknown index="6" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1"/>
      <Unknown index="6" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#,
        state = options.can_get_and_set_state,
        once = options.once_per_process,
    );
    md
}

/// Writes a zip with these (name, content) entries.
pub fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    use std::io::Write;
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, data) in entries {
        zip.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        zip.write_all(data).unwrap();
    }
    zip.finish().unwrap();
}

/// A finished run: exit code, stderr, result table (empty if none was written; text cells NaN),
/// JSON summary (Null if none was written).
pub type Outcome = (i32, String, Table, serde_json::Value);

/// Runs `cosim` with these arguments: (exit code, stderr).
pub fn run_cosim<S: AsRef<std::ffi::OsStr>>(python: bool, args: &[S]) -> (i32, String) {
    let out = cosim(python).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs `cosim run` on `text` written to dir/system.ssd: (code, stderr, csv, summary).
pub fn run_ssd(dir: &Path, text: &str, python: bool, extra: &[&str]) -> Outcome {
    let ssd = dir.join("system.ssd");
    std::fs::write(&ssd, text).unwrap();
    let csv = dir.join("out.csv");
    let _ = std::fs::remove_file(&csv);
    let summary = dir.join("summary.json");
    let _ = std::fs::remove_file(&summary);
    let mut args: Vec<std::ffi::OsString> = vec![
        "run".into(),
        ssd.into(),
        "-o".into(),
        csv.clone().into(),
        "--summary".into(),
        summary.clone().into(),
    ];
    args.extend(extra.iter().map(Into::into));
    let (code, stderr) = run_cosim(python, &args);
    let json = std::fs::read_to_string(&summary)
        .map(|s| serde_json::from_str(&s).unwrap())
        .unwrap_or(serde_json::Value::Null);
    let csv = if csv.exists() {
        Table::read_text_as_nan(&csv)
    } else {
        Table::default()
    };
    (code, stderr, csv, json)
}
