//! Nested SSP systems end to end: a two-level nesting gives the flat system's values, linear
//! transformations compose through system connectors, Boolean, Integer and Enumeration mapping
//! transformations are applied, dangling system connectors are reported with file:line, root
//! connectors are driven by `--set`/`--input` and recorded as result columns, parameter bindings and
//! step-size hints reach nested components.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use acts_test_support::alloc::Counting;
use acts_test_support::ssd::{component, connection, experiment, HEAD};
use acts_test_support::table::Table;
use acts_test_support::thirdparty;
use common::{c_fmu, run_ssd, CFmu};
use std::path::{Path, PathBuf};

/// `<ssd:Connectors>` with these (name, kind, type) entries.
fn connectors(list: &[(&str, &str, &str)]) -> String {
    let c: String = list
        .iter()
        .map(|(n, k, t)| {
            format!("<ssd:Connector name=\"{n}\" kind=\"{k}\"><ssc:{t}/></ssd:Connector>")
        })
        .collect();
    format!("<ssd:Connectors>{c}</ssd:Connectors>\n")
}

/// An `<ssd:System>` (nested, or the root when `root`): connectors, elements, connections, extra.
fn system(
    name: &str,
    conns: &str,
    elements: &[String],
    connections: &[String],
    extra: &str,
) -> String {
    format!(
        "<ssd:System name=\"{name}\">\n{conns}<ssd:Elements>\n{}</ssd:Elements>\n<ssd:Connections>\n{}</ssd:Connections>\n{extra}</ssd:System>\n",
        elements.concat(),
        connections.concat()
    )
}

fn ssd(root: &str, tail: &str) -> String {
    format!("{HEAD}{root}{tail}</ssd:SystemStructureDescription>\n")
}

fn int_param(name: &str, value: i32) -> String {
    format!("<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters><ssv:Parameter name=\"{name}\"><ssv:Integer value=\"{value}\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>")
}

fn linear(factor: f64, offset: f64) -> String {
    format!("<ssc:LinearTransformation factor=\"{factor}\" offset=\"{offset}\"/>")
}

/// The 1-based line of the first line of `text` containing `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

struct Fmus {
    clock: PathBuf,
    pass: PathBuf,
}

fn fmus(dir: &Path) -> Fmus {
    Fmus {
        clock: c_fmu(dir, "Clock", &CFmu::default()),
        pass: c_fmu(dir, "Pass", &CFmu::default()),
    }
}

/// src (y = t) -> a -> b -> c (each y = u), flat.
fn flat_chain(f: &Fmus) -> String {
    ssd(
        &system(
            "sys",
            "",
            &[
                component("src", &f.clock, &int_param("mode", 1)),
                component("a", &f.pass, ""),
                component("b", &f.pass, ""),
                component("c", &f.pass, ""),
            ],
            &[
                connection("src.y", "a.u", ""),
                connection("a.y", "b.u", ""),
                connection("b.y", "c.u", ""),
            ],
            "",
        ),
        &experiment(0.5, 0.1),
    )
}

/// The same chain with a in Outer and b in Outer.Inner, every link through system connectors;
/// `t1`, `t2`: transformations on src -> Outer.in and on Outer.in -> Inner.in.
fn nested_chain(f: &Fmus, t1: &str, t2: &str) -> String {
    let io = connectors(&[("in", "input", "Real"), ("out", "output", "Real")]);
    let inner = system(
        "Inner",
        &io,
        &[component("b", &f.pass, "")],
        &[connection("in", "b.u", ""), connection("b.y", "out", "")],
        "",
    );
    let outer = system(
        "Outer",
        &io,
        &[component("a", &f.pass, ""), inner],
        &[
            connection("in", "a.u", ""),
            connection("a.y", "Inner.in", t2),
            connection("Inner.out", "out", ""),
        ],
        "",
    );
    ssd(
        &system(
            "sys",
            "",
            &[
                component("src", &f.clock, &int_param("mode", 1)),
                outer,
                component("c", &f.pass, ""),
            ],
            &[
                connection("src.y", "Outer.in", t1),
                connection("Outer.out", "c.u", ""),
            ],
            "",
        ),
        &experiment(0.5, 0.1),
    )
}

#[test]
fn two_level_nesting_gives_the_flat_systems_values() {
    let dir = tempfile::tempdir().unwrap();
    let f = fmus(dir.path());
    for algorithm in ["jacobi", "gauss-seidel"] {
        let args = ["--algorithm", algorithm];
        let (code, stderr, flat, _) = run_ssd(dir.path(), &flat_chain(&f), false, &args);
        assert_eq!(code, 0, "{stderr}");
        let (code, stderr, nested, _) =
            run_ssd(dir.path(), &nested_chain(&f, "", ""), false, &args);
        assert_eq!(code, 0, "{stderr}");
        let renamed: Vec<String> = flat
            .names()
            .iter()
            .map(|h| {
                if h.starts_with("a.") {
                    format!("Outer.{h}")
                } else if h.starts_with("b.") {
                    format!("Outer.Inner.{h}")
                } else {
                    h.clone()
                }
            })
            .collect();
        assert_eq!(nested.names(), renamed, "only the path prefix differs");
        assert_eq!(
            nested.rows(),
            flat.rows(),
            "{algorithm}: the same values, bit for bit"
        );
        assert_eq!(nested.len(), 6);
        if algorithm == "gauss-seidel" {
            assert_eq!(
                nested.col("c.y")[5],
                0.5,
                "no delay through the system connectors"
            );
        }
    }
}

#[test]
fn linear_transformations_compose_through_two_levels() {
    let dir = tempfile::tempdir().unwrap();
    let f = fmus(dir.path());
    let text = nested_chain(&f, &linear(2.0, 1.0), &linear(3.0, 0.5));
    let (code, stderr, csv, _) =
        run_ssd(dir.path(), &text, false, &["--algorithm", "gauss-seidel"]);
    assert_eq!(code, 0, "{stderr}");
    let (src, a, b) = (
        csv.col("src.y"),
        csv.col("Outer.a.y"),
        csv.col("Outer.Inner.b.y"),
    );
    for k in 1..src.len() {
        assert!((a[k] - (2.0 * src[k] + 1.0)).abs() < 1e-12, "a at {k}");
        // The second transformation sits on a.y -> Inner.in: b = 3 a + 0.5 = 6 src + 3.5.
        assert!(
            (b[k] - (6.0 * src[k] + 3.5)).abs() < 1e-12,
            "b at {k}: {}",
            b[k]
        );
    }
}

#[test]
fn linear_transformations_on_one_chain_compose_into_one_wire() {
    // src.y -(2x+1)-> Outer.in -(3x+0.5)-> Inner.in -> b.u, with no component between.
    let dir = tempfile::tempdir().unwrap();
    let f = fmus(dir.path());
    let io = connectors(&[("in", "input", "Real")]);
    let inner = system(
        "Inner",
        &io,
        &[component("b", &f.pass, "")],
        &[connection("in", "b.u", "")],
        "",
    );
    let outer = system(
        "Outer",
        &io,
        &[inner],
        &[connection("in", "Inner.in", &linear(3.0, 0.5))],
        "",
    );
    let text = ssd(
        &system(
            "sys",
            "",
            &[component("src", &f.clock, &int_param("mode", 1)), outer],
            &[connection("src.y", "Outer.in", &linear(2.0, 1.0))],
            "",
        ),
        &experiment(0.3, 0.1),
    );
    let (code, stderr, csv, _) =
        run_ssd(dir.path(), &text, false, &["--algorithm", "gauss-seidel"]);
    assert_eq!(code, 0, "{stderr}");
    let (src, b) = (csv.col("src.y"), csv.col("Outer.Inner.b.y"));
    for k in 1..src.len() {
        assert!(
            (b[k] - (3.0 * (2.0 * src[k] + 1.0) + 0.5)).abs() < 1e-12,
            "{k}: {}",
            b[k]
        );
    }
}

#[test]
fn boolean_and_integer_mappings_are_applied() {
    // Types: count += 1 per step, i_out = 2 i_in + count, b_out = !b_in.
    let dir = tempfile::tempdir().unwrap();
    let types = thirdparty::fmu("Types");
    let int_map = "<ssc:IntegerMappingTransformation><ssc:MapEntry source=\"1\" target=\"10\"/><ssc:MapEntry source=\"3\" target=\"30\"/></ssc:IntegerMappingTransformation>";
    let bool_map = "<ssc:BooleanMappingTransformation><ssc:MapEntry source=\"true\" target=\"false\"/></ssc:BooleanMappingTransformation>";
    let sub = system(
        "Sub",
        &connectors(&[("i", "input", "Integer"), ("b", "input", "Boolean")]),
        &[component("B", &types, "")],
        &[connection("i", "B.i_in", ""), connection("b", "B.b_in", "")],
        "",
    );
    let text = ssd(
        &system(
            "sys",
            "",
            &[component("A", &types, ""), sub, component("C", &types, "")],
            &[
                connection("A.count", "Sub.i", int_map),
                connection("A.b_out", "Sub.b", bool_map),
                connection("A.count", "C.i_in", ""),
                connection("A.b_out", "C.b_in", ""),
            ],
            "",
        ),
        &experiment(0.004, 0.001),
    );
    let (code, stderr, csv, _) = run_ssd(dir.path(), &text, true, &["--algorithm", "gauss-seidel"]);
    assert_eq!(code, 0, "{stderr}");
    let (count, b_i, b_count, b_b) = (
        csv.col("A.count"),
        csv.col("Sub.B.i_out"),
        csv.col("Sub.B.count"),
        csv.col("Sub.B.b_out"),
    );
    let (c_i, c_count, c_b) = (csv.col("C.i_out"), csv.col("C.count"), csv.col("C.b_out"));
    let map = |x: f64| match x as i32 {
        1 => 10.0,
        3 => 30.0,
        other => f64::from(other), // no entry: unchanged
    };
    assert_eq!(count.len(), 5);
    for k in 1..count.len() {
        assert_eq!(count[k], k as f64);
        assert_eq!(
            b_i[k],
            2.0 * map(count[k]) + b_count[k],
            "mapped integer at step {k}"
        );
        assert_eq!(
            c_i[k],
            2.0 * count[k] + c_count[k],
            "unmapped connection at step {k}"
        );
        // A.b_out is true; mapped to false, B.b_out = !false = true; C gets true: C.b_out = false.
        assert_eq!((b_b[k], c_b[k]), (1.0, 0.0), "boolean map at step {k}");
    }
    assert_eq!(
        b_i[2],
        2.0 * 2.0 + 2.0,
        "2 has no map entry and passes unchanged"
    );
}

/// The C test FMU with `mode` (vr 0) as an Enumeration input `e_in` of type Mode, and `rejected`
/// (vr 1, always 0) as an Enumeration output `e_out`; y = u in mode 0, y = t + h otherwise.
fn enum_fmu(dir: &Path, name: &str, items: &str) -> PathBuf {
    let md = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="{name}" guid="{{cosim-test-fmu-{name}}}" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="cosim_test_fmu" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true"/>
  <TypeDefinitions><SimpleType name="Mode"><Enumeration>{items}</Enumeration></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="e_in" valueReference="0" causality="input" variability="discrete"><Enumeration declaredType="Mode" start="0"/></ScalarVariable>
    <ScalarVariable name="e_out" valueReference="1" causality="output" variability="discrete" initial="calculated"><Enumeration declaredType="Mode"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="1"/><Unknown index="4" dependencies=""/></Outputs>
    <InitialUnknowns><Unknown index="2" dependencies="1"/><Unknown index="4" dependencies=""/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#
    );
    let path = dir.join(format!("{name}.fmu"));
    common::write_zip(
        &path,
        &[
            ("modelDescription.xml", md.as_bytes()),
            (
                "binaries/linux64/cosim_test_fmu.so",
                &std::fs::read(common::c_fmu_so()).unwrap(),
            ),
        ],
    );
    path
}

#[test]
fn enumeration_mapping_goes_by_item_names() {
    let dir = tempfile::tempdir().unwrap();
    // Source: item "off" = 0 (its e_out is always 0). Target: "off" = 0, "run" = 3.
    let src = enum_fmu(dir.path(), "Src", "<Item name=\"off\" value=\"0\"/>");
    let dst = enum_fmu(
        dir.path(),
        "Dst",
        "<Item name=\"off\" value=\"0\"/><Item name=\"run\" value=\"3\"/>",
    );
    let text = |entry: &str| {
        ssd(
            &system(
                "sys",
                "",
                &[component("s", &src, ""), component("d", &dst, "")],
                &[connection(
                    "s.e_out",
                    "d.e_in",
                    &format!("<ssc:EnumerationMappingTransformation>{entry}</ssc:EnumerationMappingTransformation>"),
                )],
                "",
            ),
            &experiment(0.3, 0.1),
        )
    };
    let (code, stderr, csv, _) = run_ssd(
        dir.path(),
        &text("<ssc:MapEntry source=\"off\" target=\"run\"/>"),
        false,
        &["--algorithm", "gauss-seidel"],
    );
    assert_eq!(code, 0, "{stderr}");
    // Mapped to "run" (3): the target leaves mode 0 and its y follows time instead of u = 0.
    assert_eq!(csv.col("d.e_out").len(), 4);
    let (t, y) = (csv.col("time"), csv.col("d.y"));
    assert!((y[3] - t[3]).abs() < 1e-12, "{y:?}");
    let (code, stderr, _, _) = run_ssd(
        dir.path(),
        &text("<ssc:MapEntry source=\"off\" target=\"fast\"/>"),
        false,
        &[],
    );
    assert_eq!(code, 4, "{stderr}");
    assert!(
        stderr.contains("d.e_in: its enumeration type has no item \"fast\""),
        "{stderr}"
    );
}

#[test]
fn dangling_system_connectors_and_bad_mappings_are_reported_with_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let f = fmus(dir.path());
    let sub = system(
        "Sub",
        &connectors(&[
            ("x", "input", "Real"),
            ("z", "input", "Integer"),
            ("w", "input", "Real"),
        ]),
        &[component("p", &f.pass, ""), component("q", &f.pass, "")],
        &[
            connection("x", "p.u", "<!-- dangling -->"),
            connection("nope", "q.u", "<!-- undeclared -->"),
        ],
        "",
    );
    let text = ssd(
        &system(
            "sys",
            "",
            &[component("src", &f.clock, ""), sub],
            &[
                connection(
                    "src.rejected",
                    "Sub.z",
                    "<ssc:MapTransformation/><!-- not SSP -->",
                ),
                connection(
                    "src.y",
                    "Sub.w",
                    "<ssc:IntegerMappingTransformation><ssc:MapEntry source=\"1\" target=\"2\"/><ssc:MapEntry source=\"1\" target=\"3\"/></ssc:IntegerMappingTransformation>",
                ),
            ],
            "",
        ),
        &experiment(0.1, 0.1),
    );
    let (code, stderr, _, _) = run_ssd(dir.path(), &text, false, &[]);
    assert_eq!(code, 4, "{stderr}");
    let at = |needle: &str| {
        format!(
            "{}:{}:",
            dir.path().join("system.ssd").display(),
            line_of(&text, needle)
        )
    };
    for (needle, message) in [
        ("dangling", "connector \"x\" of system \"Sub\" is dangling"),
        ("undeclared", "system \"Sub\" has no connector \"nope\""),
        (
            "undeclared",
            "connector \"nope\" of system \"Sub\" is dangling",
        ),
        (
            "<ssc:MapTransformation/>",
            "<ssc:MapTransformation> is not an SSP 1.0 element",
        ),
        (
            "source=\"1\" target=\"3\"",
            "MapEntry source 1 is mapped twice",
        ),
    ] {
        assert!(
            stderr.contains(&format!("{} {message}", at(needle))),
            "{message}:\n{stderr}"
        );
    }
    assert!(stderr.contains("5 problem(s)"), "{stderr}");
}

#[test]
fn root_connectors_are_result_columns_and_take_set_and_input_values() {
    let dir = tempfile::tempdir().unwrap();
    let f = fmus(dir.path());
    let root_io = connectors(&[("x", "input", "Real"), ("out", "output", "Real")]);
    let sub = system(
        "Sub",
        &connectors(&[("in", "input", "Real"), ("out", "output", "Real")]),
        &[component("p", &f.pass, "")],
        &[connection("in", "p.u", ""), connection("p.y", "out", "")],
        "",
    );
    let text = ssd(
        &system(
            "sys",
            &root_io,
            &[sub, component("q", &f.pass, "")],
            &[
                connection("x", "Sub.in", "<!-- x in -->"),
                connection("x", "q.u", &linear(10.0, 0.0)),
                connection("Sub.out", "out", ""),
            ],
            "",
        ),
        &experiment(0.3, 0.1),
    );
    let (code, stderr, csv, _) = run_ssd(dir.path(), &text, false, &["--set", "x=0.5"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(csv.col("Sub.p.y"), vec![0.5; 4]);
    assert_eq!(
        csv.col("out"),
        csv.col("Sub.p.y"),
        "the root output is a column"
    );
    assert_eq!(
        csv.col("q.y"),
        vec![5.0; 4],
        "the linear transformation applies to --set"
    );
    // Undriven: an error naming the connector where it is connected.
    let (code, stderr, _, _) = run_ssd(dir.path(), &text, false, &[]);
    assert_eq!(code, 4, "{stderr}");
    let line = line_of(&text, "x in");
    assert!(
        stderr.contains(&format!(
            "system.ssd:{line}: input connector \"x\" of the root system has no source: give --set x=VALUE"
        )),
        "{stderr}"
    );
    // An input column: only where the connections take the value unchanged.
    let input = dir.path().join("in.csv");
    std::fs::write(&input, "time,x\n0,1\n0.3,4\n").unwrap();
    let (code, stderr, _, _) = run_ssd(
        dir.path(),
        &text,
        false,
        &["--input", input.to_str().unwrap()],
    );
    assert_eq!(code, 4, "{stderr}");
    assert!(stderr.contains("input columns do not apply"), "{stderr}");
    let plain = text.replace(&linear(10.0, 0.0), "");
    let (code, stderr, csv, _) = run_ssd(
        dir.path(),
        &plain,
        false,
        &[
            "--input",
            input.to_str().unwrap(),
            "--output-variables",
            "out,q.y",
        ],
    );
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(csv.names(), ["time", "out", "q.y"]);
    let (t, out) = (csv.col("time"), csv.col("out"));
    for k in 1..t.len() {
        // Jacobi: the pass-through FMU shows at t_k the input it got at t_(k-1), x = 1 + 10 t.
        assert!(
            (out[k] - (1.0 + 10.0 * t[k - 1])).abs() < 1e-9,
            "{k}: {out:?}"
        );
    }
}

#[test]
fn parameter_bindings_and_step_hints_reach_nested_components() {
    let dir = tempfile::tempdir().unwrap();
    let f = fmus(dir.path());
    let hint = "<ssd:Annotations><ssc:Annotation type=\"com.opensimulationplatform\"><osp:StepSizeHint value=\"0.2\"/></ssc:Annotation></ssd:Annotations>";
    // Outer's bindings name "k.mode" (its own component) and "Inner.m.mode" (one level down).
    let bindings = "<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\
<ssv:Parameter name=\"k.mode\"><ssv:Integer value=\"1\"/></ssv:Parameter>\
<ssv:Parameter name=\"Inner.m.mode\"><ssv:Integer value=\"1\"/></ssv:Parameter>\
</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n";
    let inner = system(
        "Inner",
        "",
        &[
            component("m", &f.clock, ""),
            component("slow", &f.clock, &format!("{}{hint}", int_param("mode", 1))),
        ],
        &[],
        "",
    );
    let outer = system(
        "Outer",
        "",
        &[component("k", &f.clock, ""), inner],
        &[],
        bindings,
    );
    let text = ssd(
        &system("sys", "", &[component("off", &f.clock, ""), outer], &[], ""),
        &experiment(1.0, 0.1),
    );
    let (code, stderr, csv, json) = run_ssd(
        dir.path(),
        &text,
        false,
        &["--set", "Outer.Inner.m.t_event=0.5"],
    );
    assert_eq!(code, 0, "{stderr}");
    let t = csv.col("time");
    assert_eq!(csv.col("off.y").last(), Some(&0.0), "mode 0: y = u");
    assert_eq!(csv.col("Outer.k.y"), t, "mode 1 from Outer's binding");
    assert_eq!(
        csv.col("Outer.Inner.m.y"),
        t,
        "mode 1 from Outer's binding, one level down"
    );
    let names: Vec<&str> = json["fmus"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["name"].as_str().unwrap())
        .collect();
    let slow = names.iter().position(|n| *n == "Outer.Inner.slow").unwrap();
    assert_eq!(
        json["fmus"][slow]["steps"], 5,
        "{names:?}: the hint of a nested component"
    );
    // --set with a dotted nested path found the component (a wrong one is reported).
    let (code, stderr, _, _) = run_ssd(
        dir.path(),
        &text,
        false,
        &["--set", "Outer.Inner.nobody.mode=1"],
    );
    assert_eq!(code, 4, "{stderr}");
    assert!(
        stderr.contains("\"Outer.Inner.nobody.mode\" names no component"),
        "{stderr}"
    );
}

#[test]
fn read_ssd_flattens_names_and_sources() {
    let dir = tempfile::tempdir().unwrap();
    let text = ssd(
        &system(
            "sys",
            "",
            &[system(
                "Sub",
                "",
                &[component("c", Path::new("resources/c.fmu"), "")],
                &[],
                "",
            )],
            &[],
            "",
        ),
        "",
    );
    let path = dir.path().join("s.ssd");
    std::fs::write(&path, text).unwrap();
    let system = co_sim_master::ssp::read_ssd(&path).unwrap();
    assert_eq!(system.components[0].name, "Sub.c");
    assert_eq!(
        system.components[0].source,
        dir.path().join("resources/c.fmu"),
        "sources in nested systems are relative to the .ssd"
    );
}

// Allocations counted per thread, so that the other tests of this file running at the same time do
// not disturb the count of the one that measures.
#[global_allocator]
static COUNTING: Counting = Counting;

#[test]
fn mapped_connections_through_nested_systems_allocate_nothing_per_step() {
    use co_sim_master::master::{Algorithm, Recording, Run, Settings};
    let dir = tempfile::tempdir().unwrap();
    let src = enum_fmu(dir.path(), "Src", "<Item name=\"off\" value=\"0\"/>");
    let dst = enum_fmu(
        dir.path(),
        "Dst",
        "<Item name=\"off\" value=\"0\"/><Item name=\"run\" value=\"3\"/>",
    );
    let map = "<ssc:EnumerationMappingTransformation><ssc:MapEntry source=\"off\" target=\"run\"/></ssc:EnumerationMappingTransformation>";
    let sub = system(
        "Sub",
        &connectors(&[("e", "input", "Enumeration")]),
        &[component("d", &dst, "")],
        &[connection("e", "d.e_in", "")],
        "",
    );
    let text = ssd(
        &system(
            "sys",
            "",
            &[component("s", &src, ""), sub],
            &[connection("s.e_out", "Sub.e", map)],
            "",
        ),
        "",
    );
    let path = dir.path().join("s.ssd");
    std::fs::write(&path, text).unwrap();
    let (system, _) = co_sim_master::ssp::read_system(&path).unwrap();
    let fmus = co_sim_master::session::load_fmus(&system, &Default::default()).unwrap();
    let wiring = co_sim_master::session::check(&system, &fmus).unwrap();
    assert!(wiring.wires[0].map.is_some());
    let csv = dir.path().join("o.csv");
    for algorithm in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let count = |steps: u32| {
            let settings = Settings {
                stop_time: f64::from(steps) * 0.01,
                step_size: 0.01,
                algorithm,
                ..Settings::default()
            };
            let recording = Recording {
                csv: Some(&csv),
                ..Recording::default()
            };
            let mut run = Run::build(&system, &fmus, &wiring, settings, &recording).unwrap();
            Counting::count_on_this_thread(|| {
                let summary = run.execute(&wiring.starts, &mut |_| {});
                assert!(summary.end.is_success());
            })
        };
        count(10); // warm-up: what the first run allocates once
        let (short, long) = (count(100), count(2100));
        assert!(
            long.abs_diff(short) == 0,
            "{algorithm:?}: {} allocations per 2000 extra steps",
            long.abs_diff(short)
        );
    }
    let rows = Table::read_text_as_nan(&csv);
    let (t, y) = (rows.col("time"), rows.col("Sub.d.y"));
    assert!(
        (y[5] - t[5]).abs() < 1e-12,
        "the map applied in the measured run"
    );
}
