//! Shared test harness: where the test FMUs are, and what a pythonfmu FMU needs in a Rust process.
//!
//! pythonfmu binaries do not link libpython (a Python host provides it). In a Rust process the master
//! must make libpython's symbols global first: `cosim --preload <libpython>` or
//! [`co_sim_master::fmi2::preload_global`]. The library is found from the Python named by `ACTS_PYTHON`
//! (its version, `LIBDIR`, then the dynamic loader's cache). The embedded interpreter uses that
//! library's own prefix for the standard library; pythonfmu itself is shipped inside each FMU.
#![allow(
    dead_code,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

pub mod ssd;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

fn env_dir(var: &str) -> PathBuf {
    match std::env::var_os(var) {
        Some(v) => PathBuf::from(v),
        None => {
            panic!("environment variable {var} is not set: run the tests with `cargo xtask test`")
        }
    }
}

/// A pythonfmu test FMU built from tests/python/thirdparty/<name>.py.
pub fn thirdparty(name: &str) -> PathBuf {
    let p = env_dir("ACTS_THIRDPARTY_FMUS").join(format!("{name}.fmu"));
    assert!(
        p.is_file(),
        "{} missing: run the tests with `cargo xtask test`",
        p.display()
    );
    p
}

/// The Python interpreter of the test venv.
pub fn python() -> PathBuf {
    env_dir("ACTS_PYTHON")
}

/// libpython matching `ACTS_PYTHON`'s version.
pub fn libpython() -> &'static Path {
    static LIB: OnceLock<PathBuf> = OnceLock::new();
    LIB.get_or_init(|| {
        let out = Command::new(python())
            .args(["-c", "import sys, sysconfig; print(f'{sys.version_info[0]}.{sys.version_info[1]}'); print(sysconfig.get_config_var('LIBDIR') or '')"])
            .output()
            .expect("run ACTS_PYTHON");
        let text = String::from_utf8(out.stdout).unwrap();
        let mut lines = text.lines();
        let version = lines.next().expect("python version").trim().to_owned();
        let libdir = lines.next().unwrap_or("").trim().to_owned();
        let name = format!("libpython{version}.so.1.0");
        let candidate = Path::new(&libdir).join(&name);
        if candidate.is_file() {
            return candidate;
        }
        let cache = Command::new("ldconfig").arg("-p").output().expect("ldconfig -p");
        let cache = String::from_utf8_lossy(&cache.stdout).into_owned();
        for line in cache.lines() {
            if line.trim_start().starts_with(&name) {
                if let Some(path) = line.split("=>").nth(1) {
                    return PathBuf::from(path.trim());
                }
            }
        }
        panic!("no {name} found (LIBDIR {libdir:?} or ldconfig); install the shared libpython for {version}")
    })
}

/// Makes libpython global in this test process (once).
pub fn preload_python() {
    static DONE: OnceLock<()> = OnceLock::new();
    DONE.get_or_init(|| {
        co_sim_master::fmi2::preload_global(libpython()).expect("preload libpython")
    });
}

/// The `cosim` binary built for this test run; `python`: preload libpython for pythonfmu FMUs.
pub fn cosim(python: bool) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cosim"));
    if python {
        c.arg("--preload").arg(libpython());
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

/// A result CSV: header and rows of numbers (booleans 0/1, strings NaN).
pub type Csv = (Vec<String>, Vec<Vec<f64>>);

/// A finished run: exit code, stderr, result CSV, JSON summary (Null if none was written).
pub type Outcome = (i32, String, Csv, serde_json::Value);

/// Reads a result CSV.
pub fn read_csv(path: &Path) -> Csv {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.trim_matches('"').to_owned())
        .collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|c| c.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    (header, rows)
}

/// Column `name` of a CSV read by [`read_csv`].
pub fn column(csv: &Csv, name: &str) -> Vec<f64> {
    let j = csv
        .0
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {:?}", csv.0));
    csv.1.iter().map(|r| r[j]).collect()
}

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
        read_csv(&csv)
    } else {
        (Vec::new(), Vec::new())
    };
    (code, stderr, csv, json)
}
