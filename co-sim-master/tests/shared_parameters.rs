//! System parameter connectors (SSP 1.0: `kind="parameter"` on a system, bound by the system's
//! ParameterBindings, connected to component parameters) and the SharedParameter check: one value
//! reaches every component connected to the connector, precedence is `--set` > outermost binding,
//! doubly given values are refused with both origins, and connected components that must share a
//! parameter are refused when they would start with different values.
//!
//! Self-contained: the C test FMU (csrc/test_fmu.c, built by build.rs) packaged here with a
//! description of its own that adds a String parameter `world`, declared shared or not.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use co_sim_master::fmu::LoadOptions;
use co_sim_master::{session, ssp};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The `world` parameter a packaged FMU has: none, a plain one, or one declared shared.
#[derive(Clone, Copy, PartialEq)]
enum World {
    Absent,
    Plain,
    Shared,
}

/// Packages the C test FMU as `dir/<name>.fmu`, with `world` (start "default.json") as asked.
fn fmu(dir: &Path, name: &str, world: World) -> PathBuf {
    let annotation = if world == World::Shared {
        "<Annotations><Tool name=\"acts-cosim\"><SharedParameter/></Tool></Annotations>"
    } else {
        ""
    };
    let world = if world == World::Absent {
        String::new()
    } else {
        format!("<ScalarVariable name=\"world\" valueReference=\"0\" causality=\"parameter\" variability=\"fixed\"><String start=\"default.json\"/>{annotation}</ScalarVariable>")
    };
    let md = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="{name}" guid="{{cosim-test-fmu-{name}}}" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="cosim_test_fmu" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="t_event" valueReference="2" causality="parameter" variability="fixed"><Real start="1e300"/></ScalarVariable>
    <ScalarVariable name="max_step" valueReference="3" causality="parameter" variability="fixed"><Real start="1e300"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="rejected" valueReference="1" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
    {world}
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="1"/><Unknown index="6" dependencies=""/></Outputs>
    <InitialUnknowns><Unknown index="2" dependencies="1"/><Unknown index="6" dependencies=""/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#
    );
    let path = dir.join(format!("{name}.fmu"));
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    zip.write_all(md.as_bytes()).unwrap();
    zip.start_file("binaries/linux64/cosim_test_fmu.so", options)
        .unwrap();
    zip.write_all(&std::fs::read(env!("COSIM_TEST_FMU_SO")).unwrap())
        .unwrap();
    zip.finish().unwrap();
    path
}

/// An inline ParameterBindings element: (name, ssv type, value) per parameter.
fn bindings(values: &[(&str, &str, &str)]) -> String {
    let parameters: String = values
        .iter()
        .map(|(n, t, v)| {
            format!("<ssv:Parameter name=\"{n}\"><ssv:{t} value=\"{v}\"/></ssv:Parameter>")
        })
        .collect();
    format!("<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>{parameters}</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>")
}

/// A system parameter connector declaration (`ty` the ssc type element).
fn parameter_connector(name: &str, ty: &str) -> String {
    format!("<ssd:Connectors><ssd:Connector name=\"{name}\" kind=\"parameter\"><ssc:{ty}/></ssd:Connector></ssd:Connectors>")
}

/// A component element with optional extra content (bindings).
fn component(name: &str, fmu: &Path, inner: &str) -> String {
    format!(
        "<ssd:Component name=\"{name}\" source=\"{}\">{inner}</ssd:Component>\n",
        fmu.display()
    )
}

/// A connection; an empty element is the enclosing system's own connector.
fn connection(from: (&str, &str), to: (&str, &str)) -> String {
    let end = |attr: &str, (element, connector): (&str, &str)| {
        let e = if element.is_empty() {
            String::new()
        } else {
            format!("{attr}Element=\"{element}\" ")
        };
        format!("{e}{attr}Connector=\"{connector}\"")
    };
    format!(
        "<ssd:Connection {} {}/>\n",
        end("start", from),
        end("end", to)
    )
}

/// A system: its connectors, elements, connections and bindings, in SSD order.
fn system(
    name: &str,
    connectors: &str,
    elements: &str,
    connections: &str,
    bindings: &str,
) -> String {
    format!("<ssd:System name=\"{name}\">\n{connectors}\n<ssd:Elements>\n{elements}</ssd:Elements>\n<ssd:Connections>\n{connections}</ssd:Connections>\n{bindings}\n</ssd:System>\n")
}

fn ssd(root: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="t">
{root}<ssd:DefaultExperiment startTime="0" stopTime="0.3"><ssd:Annotations><ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.1"/></osp:Algorithm></ssc:Annotation></ssd:Annotations></ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
    )
}

/// `dir/system.ssd`:line of the first line containing `needle`.
fn at(dir: &Path, text: &str, needle: &str) -> String {
    let line = text
        .lines()
        .position(|l| l.contains(needle))
        .unwrap_or_else(|| panic!("{needle:?} not in the SSD"));
    format!("{}:{}", dir.join("system.ssd").display(), line + 1)
}

/// Runs `cosim run` on `text` (written to dir/system.ssd): exit code, stderr, and the result
/// columns (header -> values).
fn run(dir: &Path, text: &str, extra: &[&str]) -> (i32, String, Vec<(String, Vec<f64>)>) {
    let path = dir.join("system.ssd");
    std::fs::write(&path, text).unwrap();
    let csv = dir.join("out.csv");
    let _ = std::fs::remove_file(&csv);
    let out = Command::new(env!("CARGO_BIN_EXE_cosim"))
        .arg("run")
        .arg(&path)
        .arg("-o")
        .arg(&csv)
        .args(extra)
        .output()
        .unwrap();
    let mut columns = Vec::new();
    if let Ok(table) = std::fs::read_to_string(&csv) {
        let mut lines = table.lines();
        let header: Vec<String> = lines
            .next()
            .unwrap()
            .split(',')
            .map(|h| h.trim_matches('"').to_owned())
            .collect();
        columns = header.into_iter().map(|h| (h, Vec::new())).collect();
        for l in lines {
            for (cell, (_, col)) in l.split(',').zip(columns.iter_mut()) {
                col.push(cell.parse().unwrap_or(f64::NAN));
            }
        }
    }
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        columns,
    )
}

fn column<'a>(columns: &'a [(String, Vec<f64>)], name: &str) -> &'a [f64] {
    &columns
        .iter()
        .find(|(h, _)| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
        .1
}

/// Reads `text` as dir/system.ssd and checks it against its FMUs: Ok, or every problem.
fn check(dir: &Path, text: &str, set: &[(&str, &str, &str)]) -> Result<(), String> {
    let path = dir.join("system.ssd");
    std::fs::write(&path, text).unwrap();
    let mut system = ssp::read_ssd(&path).map_err(|e| e.to_string())?;
    for (element, variable, value) in set {
        system.start_values.push(co_sim_master::system::StartValue {
            element: (*element).into(),
            variable: (*variable).into(),
            value: (*value).into(),
            origin: Default::default(),
        });
    }
    let fmus = session::load_fmus(&system, &LoadOptions::default()).unwrap();
    session::check(&system, &fmus)
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn a_system_parameter_connector_gives_its_value_to_every_connected_parameter() {
    let dir = tempfile::tempdir().unwrap();
    let f = fmu(dir.path(), "F", World::Absent);
    // mode 1: y = t; mode 0: y = u (0).
    let text = ssd(&system(
        "sys",
        &parameter_connector("mode", "Integer"),
        &(component("a", &f, "") + &component("b", &f, "") + &component("c", &f, "")),
        &(connection(("", "mode"), ("a", "mode")) + &connection(("", "mode"), ("b", "mode"))),
        &bindings(&[("mode", "Integer", "1")]),
    ));
    let (code, stderr, columns) = run(dir.path(), &text, &[]);
    assert_eq!(code, 0, "{stderr}");
    let t = column(&columns, "time").to_vec();
    assert_eq!(column(&columns, "a.y"), t, "mode 1 from the system");
    assert_eq!(column(&columns, "b.y"), t, "mode 1 from the system");
    assert!(
        column(&columns, "c.y").iter().all(|y| *y == 0.0),
        "c is not connected: its own start (mode 0)"
    );
    // --set on the connector wins over its binding, for every component it feeds.
    let (code, stderr, columns) = run(dir.path(), &text, &["--set", "mode=0"]);
    assert_eq!(code, 0, "{stderr}");
    for y in ["a.y", "b.y"] {
        assert!(column(&columns, y).iter().all(|v| *v == 0.0), "{y}");
    }
    // --set on one component variable wins over the connector's value for that one alone.
    let (code, stderr, columns) = run(dir.path(), &text, &["--set", "b.mode=0"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(column(&columns, "a.y"), t);
    assert!(column(&columns, "b.y").iter().all(|v| *v == 0.0));
}

#[test]
fn in_nested_systems_the_outermost_value_wins() {
    let dir = tempfile::tempdir().unwrap();
    let f = fmu(dir.path(), "F", World::Absent);
    // Sub binds its own connector to 0; the root binds "Sub.mode" to 1 (higher level: wins).
    let sub = system(
        "Sub",
        &parameter_connector("mode", "Integer"),
        &component("k", &f, ""),
        &connection(("", "mode"), ("k", "mode")),
        &bindings(&[("mode", "Integer", "0")]),
    );
    let text = ssd(&system(
        "sys",
        "",
        &sub,
        "",
        &bindings(&[("Sub.mode", "Integer", "1")]),
    ));
    let (code, stderr, columns) = run(dir.path(), &text, &[]);
    assert_eq!(code, 0, "{stderr}");
    let t = column(&columns, "time").to_vec();
    assert_eq!(column(&columns, "Sub.k.y"), t, "the root's binding");
    // The same through a root connector connected to Sub's: the root's value (1) wins over Sub's (0),
    // and without a root value Sub's own applies.
    let chained = |root_binding: &str| {
        ssd(&system(
            "sys",
            &parameter_connector("mode", "Integer"),
            &sub,
            &connection(("", "mode"), ("Sub", "mode")),
            root_binding,
        ))
    };
    let (code, stderr, columns) = run(
        dir.path(),
        &chained(&bindings(&[("mode", "Integer", "1")])),
        &[],
    );
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(column(&columns, "Sub.k.y"), t);
    let (code, stderr, columns) = run(dir.path(), &chained(""), &[]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        column(&columns, "Sub.k.y").iter().all(|v| *v == 0.0),
        "Sub's own 0"
    );
    // --set on the nested connector by its path.
    let (code, stderr, columns) = run(
        dir.path(),
        &chained(&bindings(&[("mode", "Integer", "0")])),
        &["--set", "Sub.mode=1"],
    );
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(column(&columns, "Sub.k.y"), t);
}

#[test]
fn doubly_given_values_and_misused_connectors_are_refused_with_their_origins() {
    let dir = tempfile::tempdir().unwrap();
    let f = fmu(dir.path(), "F", World::Absent);
    let text = ssd(&system(
        "sys",
        "<ssd:Connectors><ssd:Connector name=\"mode\" kind=\"parameter\"><ssc:Integer/></ssd:Connector><ssd:Connector name=\"label\" kind=\"parameter\"><ssc:String/></ssd:Connector></ssd:Connectors>",
        &(component("a", &f, &bindings(&[("mode", "Integer", "2")]))
            + &component("b", &f, "")),
        &(connection(("", "mode"), ("a", "mode"))
            + &connection(("", "mode"), ("b", "u"))
            + &connection(("", "label"), ("b", "mode"))),
        &bindings(&[("mode", "Integer", "1"), ("mode", "Integer", "3")]),
    ));
    let e = check(dir.path(), &text, &[]).unwrap_err();
    let o = |needle| at(dir.path(), &text, needle);
    for expected in [
        format!(
            "{}: a.mode is given 2 values by the system description (2 at {}; 1 at {} through system parameter connector \"mode\" connected at {})",
            o("endElement=\"a\" endConnector=\"mode\""),
            o("value=\"2\""),
            o("value=\"1\""),
            o("endElement=\"a\" endConnector=\"mode\""),
        ),
        format!(
            "{}: system parameter connector \"mode\" is given two values at one level: \"1\" at {} and \"3\" at {}",
            o("value=\"3\""),
            o("value=\"1\""),
            o("value=\"3\""),
        ),
        format!(
            "{}: b.u has causality Input; system parameter connector \"mode\" gives values to parameters",
            o("endConnector=\"u\"")
        ),
        format!(
            "{}: system parameter connector \"label\" is declared String but gives a value to b.mode of type Integer",
            o("startConnector=\"label\"")
        ),
    ] {
        assert!(e.contains(&expected), "{expected}\nnot in:\n{e}");
    }
    assert!(e.contains("4 problem(s)"), "{e}");
    // Read-time problems: a no-dot name that is no parameter connector, an ssv type unlike the
    // connector's, a transformation on a parameter connection.
    let text = ssd(&system(
        "sys",
        &parameter_connector("mode", "Integer"),
        &component("a", &f, ""),
        "<ssd:Connection startConnector=\"mode\" endElement=\"a\" endConnector=\"mode\"><ssc:LinearTransformation factor=\"2\"/></ssd:Connection>\n",
        &bindings(&[("mode", "Real", "1"), ("nobody", "Integer", "1")]),
    ));
    let e = check(dir.path(), &text, &[]).unwrap_err();
    let o = |needle| at(dir.path(), &text, needle);
    for expected in [
        format!("{}: a transformation on a connection from system parameter connector \"mode\" is not supported", o("LinearTransformation")),
        format!("{}: parameter \"mode\" is given as ssv:Real but the system parameter connector is declared Integer", o("name=\"mode\"><ssv:Real")),
        format!("{}: system-level parameter \"nobody\" names no parameter connector of the root system", o("name=\"nobody\"")),
    ] {
        assert!(e.contains(&expected), "{expected}\nnot in:\n{e}");
    }
}

/// Components a -> b connected (a.y drives b.u); c connected to a; d connected to nothing.
fn connected(dir: &Path, a_world: &str, c: World) -> String {
    let shared = fmu(dir, "Shared", World::Shared);
    let plain = fmu(dir, "Plain", World::Plain);
    let other = fmu(dir, "Other", c);
    ssd(&system(
        "sys",
        "",
        &(component("a", &shared, &bindings(&[("world", "String", a_world)]))
            + &component("b", &plain, "")
            + &component("c", &other, "")
            + &component(
                "d",
                &shared,
                &bindings(&[("world", "String", "elsewhere.json")]),
            )),
        &(connection(("a", "y"), ("b", "u")) + &connection(("a", "y"), ("c", "u"))),
        "",
    ))
}

#[test]
fn connected_components_must_agree_on_a_shared_parameter() {
    let dir = tempfile::tempdir().unwrap();
    let text = connected(dir.path(), "columns.json", World::Absent);
    let e = check(dir.path(), &text, &[]).unwrap_err();
    let binding = at(dir.path(), &text, "value=\"columns.json\"");
    let expected = format!(
        "{binding}: components \"a\" and \"b\" must agree on parameter \"world\" (declared shared by a) but a.world = \"columns.json\" (bound at {binding}) and b.world = \"default.json\" (the start value in {})",
        dir.path().join("Plain.fmu").display()
    );
    assert!(e.contains(&expected), "{expected}\nnot in:\n{e}");
    assert!(
        e.contains("1 problem(s)"),
        "c has no world and d is connected to nobody: neither is compared\n{e}"
    );
    // The same value passes (d, unconnected, still differs); so does a --set that makes them agree.
    let text = connected(dir.path(), "default.json", World::Absent);
    check(dir.path(), &text, &[]).unwrap();
    let text = connected(dir.path(), "columns.json", World::Absent);
    check(dir.path(), &text, &[("b", "world", "columns.json")]).unwrap();
    // A --set on one of them alone is refused, and says so.
    let text = connected(dir.path(), "default.json", World::Absent);
    let e = check(dir.path(), &text, &[("b", "world", "x.json")]).unwrap_err();
    assert!(
        e.contains("b.world = \"x.json\" (given on the command line)"),
        "{e}"
    );
    // c with a plain world of another value: a declares it shared, so c must agree too.
    let text = connected(dir.path(), "default.json", World::Plain);
    check(dir.path(), &text, &[]).unwrap();
    let e = check(dir.path(), &text, &[("c", "world", "x.json")]).unwrap_err();
    assert!(e.contains("components \"a\" and \"c\" must agree"), "{e}");
    // Given once for every component that has it ("*"), they agree, whatever the bindings said;
    // a name no component has is refused.
    let text = connected(dir.path(), "columns.json", World::Plain);
    check(dir.path(), &text, &[("*", "world", "x.json")]).unwrap();
    let e = check(dir.path(), &text, &[("*", "wrold", "x.json")]).unwrap_err();
    assert!(e.contains("no component has a variable \"wrold\""), "{e}");
    // The cosim CLI refuses the run before it starts (exit code 4).
    let text = connected(dir.path(), "columns.json", World::Absent);
    let (code, stderr, _) = run(dir.path(), &text, &[]);
    assert_eq!(code, 4, "{stderr}");
    assert!(stderr.contains(&expected), "{stderr}");
}

#[test]
fn one_system_parameter_connector_feeding_two_components_connects_them() {
    let dir = tempfile::tempdir().unwrap();
    let shared = fmu(dir.path(), "Shared", World::Shared);
    let text = ssd(&system(
        "sys",
        &parameter_connector("world", "String"),
        &(component("p", &shared, "") + &component("q", &shared, "")),
        &(connection(("", "world"), ("p", "world")) + &connection(("", "world"), ("q", "world"))),
        &bindings(&[("world", "String", "columns.json")]),
    ));
    check(dir.path(), &text, &[]).unwrap();
    let e = check(dir.path(), &text, &[("q", "world", "x.json")]).unwrap_err();
    let binding = at(dir.path(), &text, "value=\"columns.json\"");
    assert!(
        e.contains(&format!("p.world = \"columns.json\" (bound at {binding}, through system parameter connector \"world\") and q.world = \"x.json\" (given on the command line)")),
        "{e}"
    );
}
