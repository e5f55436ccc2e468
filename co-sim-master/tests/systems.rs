//! SSP systems end to end: the split two-mass spring against the analytic solution, Gauss-Seidel vs
//! Jacobi on a feedthrough chain, unit conversion, LinearTransformation, step multiples, the integer
//! time base, zipped .ssp, and connection checks that report every problem with file and line.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use acts_test_support::ssd::{component, connection, experiment, HEAD};
use acts_test_support::table::Table;
use acts_test_support::thirdparty;
use common::{c_fmu, run_cosim, run_ssd, CFmu};
use std::path::Path;

fn ssd(components: &[String], connections: &[String], tail: &str) -> String {
    format!(
        "{HEAD}  <ssd:System name=\"sys\">\n    <ssd:Elements>\n{}    </ssd:Elements>\n    <ssd:Connections>\n{}    </ssd:Connections>\n  </ssd:System>\n{tail}</ssd:SystemStructureDescription>\n",
        components.concat(),
        connections.concat()
    )
}

fn int_param(name: &str, value: i32) -> String {
    format!("<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters><ssv:Parameter name=\"{name}\"><ssv:Integer value=\"{value}\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>")
}

#[test]
fn two_masses_split_across_two_fmus_match_the_analytic_solution() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = thirdparty::fmu("SpringMass");
    std::fs::write(
        dir.path().join("right.ssv"),
        r#"<?xml version="1.0"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="right">
  <ssv:Parameters><ssv:Parameter name="x0"><ssv:Real value="-1"/></ssv:Parameter></ssv:Parameters>
</ssv:ParameterSet>"#,
    )
    .unwrap();
    let left_x0 = "<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"l\"><ssv:Parameters><ssv:Parameter name=\"x0\"><ssv:Real value=\"1\"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>";
    let right_x0 = "<ssd:ParameterBindings><ssd:ParameterBinding source=\"right.ssv\"/></ssd:ParameterBindings>";
    let text = ssd(
        &[
            component("left", &fmu, left_x0),
            component("right", &fmu, right_x0),
        ],
        &[
            connection("left.x", "right.x_other", ""),
            connection("right.x", "left.x_other", ""),
        ],
        &experiment(2.0, 1e-3),
    );
    let (code, stderr, csv, json) = run_ssd(dir.path(), &text, true, &[]);
    assert_eq!(code, 0, "{stderr}");
    // m x1'' = k (x2 - x1), m x2'' = k (x1 - x2), x1(0) = 1 = -x2(0): x1 = cos(w t), w = sqrt(2 k / m).
    let w = (2.0f64 * 4.0 / 1.0).sqrt();
    let t = csv.col("time");
    let (x1, x2) = (csv.col("left.x"), csv.col("right.x"));
    assert_eq!(t.len(), 2001);
    let err = t
        .iter()
        .zip(x1.iter().zip(x2))
        .map(|(t, (a, b))| (a - (w * t).cos()).abs().max((b + (w * t).cos()).abs()))
        .fold(0.0, f64::max);
    // The Jacobi coupling holds the other mass's position over each 1 ms step: error O(h).
    eprintln!("two masses: max error vs analytic {err:.3e}");
    assert!(err < 5e-3, "max error {err}");
    // Both outputs depend on every input (no `dependencies` in pythonfmu's description): a loop, by name.
    let loops = json["algebraic_loops"].as_array().unwrap();
    assert_eq!(loops.len(), 1, "{json}");
    let names: Vec<&str> = loops[0]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    for n in ["left.x", "right.x_other", "right.x", "left.x_other"] {
        assert!(names.contains(&n), "{names:?}");
    }
    assert!(stderr.contains("algebraic loop"), "{stderr}");
    // One line that says what usually removes it.
    assert!(
        stderr.contains("declare dependencies=\"\" for them in ModelStructure/Outputs"),
        "{stderr}"
    );
}

/// src (y = time) -> a (y = u) -> b (y = u), declared in reverse to exercise the ordering.
fn chain(dir: &Path) -> String {
    let src = c_fmu(dir, "Clock", &CFmu::default());
    let pass = c_fmu(dir, "Pass", &CFmu::default());
    ssd(
        &[
            component("b", &pass, ""),
            component("a", &pass, ""),
            component("src", &src, &int_param("mode", 1)),
        ],
        &[connection("a.y", "b.u", ""), connection("src.y", "a.u", "")],
        &experiment(1.0, 0.1),
    )
}

#[test]
fn gauss_seidel_removes_the_jacobi_one_step_delay_per_link() {
    let dir = tempfile::tempdir().unwrap();
    let text = chain(dir.path());
    let (code, stderr, jacobi, _) = run_ssd(dir.path(), &text, false, &["--algorithm", "jacobi"]);
    assert_eq!(code, 0, "{stderr}");
    let (code, stderr, gs, _) = run_ssd(dir.path(), &text, false, &["--algorithm", "gauss-seidel"]);
    assert_eq!(code, 0, "{stderr}");
    let h = 0.1;
    let t = gs.col("time");
    let (ja, jb) = (jacobi.col("a.y"), jacobi.col("b.y"));
    let (ga, gb) = (gs.col("a.y"), gs.col("b.y"));
    for k in 2..t.len() {
        assert!(
            (ga[k] - t[k]).abs() < 1e-12 && (gb[k] - t[k]).abs() < 1e-12,
            "GS has no delay at {k}"
        );
        assert!(
            (ja[k] - (t[k] - h)).abs() < 1e-9,
            "Jacobi: one step per link, a at {k}: {}",
            ja[k]
        );
        assert!(
            (jb[k] - (t[k] - 2.0 * h)).abs() < 1e-9,
            "Jacobi: two links, b at {k}: {}",
            jb[k]
        );
    }
}

#[test]
fn initialization_fixed_point_makes_initial_outputs_consistent() {
    // c0 -> c1 -> c2, each y = u; c0.u = 5 is set before initialization. Only a repeated
    // outputs -> inputs pass inside Initialization Mode makes c2.y = 5 in the row at t0.
    let dir = tempfile::tempdir().unwrap();
    let pass = c_fmu(dir.path(), "Pass", &CFmu::default());
    let text = ssd(
        &[
            component("c0", &pass, ""),
            component("c1", &pass, ""),
            component("c2", &pass, ""),
        ],
        &[
            connection("c0.y", "c1.u", ""),
            connection("c1.y", "c2.u", ""),
        ],
        &experiment(0.1, 0.1),
    );
    let (code, stderr, csv, _) = run_ssd(dir.path(), &text, false, &["--set", "c0.u=5", "-v"]);
    assert_eq!(code, 0, "{stderr}");
    for c in ["c0.y", "c1.y", "c2.y"] {
        assert_eq!(csv.col(c)[0], 5.0, "{c} at t0");
    }
    assert!(
        stderr.contains("fixed point reached after 3 pass(es)"),
        "{stderr}"
    );
}

#[test]
fn system_level_parameter_bindings_with_prefix() {
    let dir = tempfile::tempdir().unwrap();
    let clock = c_fmu(dir.path(), "Clock", &CFmu::default());
    let bindings = "  <ssd:ParameterBindings><ssd:ParameterBinding prefix=\"sys.\"><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>\
<ssv:Parameter name=\"sys.a.mode\"><ssv:Integer value=\"3\"/></ssv:Parameter>\
<ssv:Parameter name=\"sys.a.t_event\"><ssv:Real value=\"0.25\"/></ssv:Parameter>\
</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\n";
    let text = ssd(&[component("a", &clock, "")], &[], &experiment(1.0, 0.1)).replace(
        "    <ssd:Connections>",
        &format!("{bindings}    <ssd:Connections>"),
    );
    let (code, stderr, csv, json) = run_ssd(dir.path(), &text, false, &[]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(
        json["end"]["kind"], "terminated-by-model",
        "mode 3 and t_event came from the bindings"
    );
    assert_eq!(csv.col("a.y").last().copied(), Some(0.25));
}

#[test]
fn parallel_stepping_gives_the_same_results() {
    let dir = tempfile::tempdir().unwrap();
    let text = chain(dir.path());
    let (code, stderr, sequential, _) = run_ssd(dir.path(), &text, false, &[]);
    assert_eq!(code, 0, "{stderr}");
    let (code, stderr, parallel, json) = run_ssd(dir.path(), &text, false, &["--parallel"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(json["settings"]["parallel"], true);
    assert_eq!(sequential, parallel);
}

/// FMI 2.0 compares units by their BaseUnit, not by name: "Nm" and "N.m" with the same exponents
/// and factor connect unchanged; a side that declares no unit connects with a warning naming both.
#[test]
fn units_compare_by_base_unit_and_a_missing_unit_is_warned() {
    let dir = tempfile::tempdir().unwrap();
    let unit = |name: &str, u: &'static str| {
        c_fmu(
            dir.path(),
            name,
            &CFmu {
                unit: Some((u, 1.0)),
                ..CFmu::default()
            },
        )
    };
    let (a, b) = (unit("A", "Nm"), unit("B", "N.m"));
    let plain = c_fmu(dir.path(), "Plain", &CFmu::default());
    let text = ssd(
        &[
            component("a", &a, &int_param("mode", 1)),
            component("b", &b, ""),
            component("c", &plain, ""),
        ],
        &[connection("a.y", "b.u", ""), connection("a.y", "c.u", "")],
        &experiment(0.3, 0.1),
    );
    let (code, stderr, csv, _) =
        run_ssd(dir.path(), &text, false, &["--algorithm", "gauss-seidel"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(csv.col("b.y")[3], csv.col("a.y")[3], "Nm -> N.m unchanged");
    assert!(
        stderr.contains("c.u declares no unit, a.y is in \"Nm\": connected unchecked"),
        "{stderr}"
    );
}

#[test]
fn units_are_converted_and_linear_transformations_applied() {
    let dir = tempfile::tempdir().unwrap();
    let km = c_fmu(
        dir.path(),
        "Km",
        &CFmu {
            unit: Some(("km", 1000.0)),
            ..CFmu::default()
        },
    );
    let m = c_fmu(
        dir.path(),
        "M",
        &CFmu {
            unit: Some(("m", 1.0)),
            ..CFmu::default()
        },
    );
    let plain = c_fmu(dir.path(), "Plain", &CFmu::default());
    let text = ssd(
        &[
            component("src", &km, &int_param("mode", 1)),
            component("meters", &m, ""),
            component("lin", &plain, ""),
        ],
        &[
            connection("src.y", "meters.u", ""),
            connection(
                "src.y",
                "lin.u",
                "<ssc:LinearTransformation factor=\"2\" offset=\"1\"/>",
            ),
        ],
        &experiment(0.5, 0.1),
    );
    let (code, stderr, csv, _) =
        run_ssd(dir.path(), &text, false, &["--algorithm", "gauss-seidel"]);
    assert_eq!(code, 0, "{stderr}");
    let (src, meters, lin) = (csv.col("src.y"), csv.col("meters.y"), csv.col("lin.y"));
    for k in 1..src.len() {
        assert!((meters[k] - 1000.0 * src[k]).abs() < 1e-9, "km -> m at {k}");
        assert!(
            (lin[k] - (2.0 * src[k] + 1.0)).abs() < 1e-12,
            "factor/offset at {k}"
        );
    }
}

/// The C test FMU with `unit` on u and y but no UnitDefinitions of its own.
fn undefined_unit_fmu(dir: &Path, name: &str, unit: &str) -> std::path::PathBuf {
    let md = common::c_fmu_description(
        name,
        &CFmu {
            unit: Some((unit, 1.0)),
            ..CFmu::default()
        },
    );
    let start = md.find("<UnitDefinitions>").unwrap();
    let end = md.find("</UnitDefinitions>").unwrap() + "</UnitDefinitions>".len();
    let md = format!("{}{}", &md[..start], &md[end..]);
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
fn ssd_units_convert_where_the_fmus_define_none() {
    let dir = tempfile::tempdir().unwrap();
    let km = undefined_unit_fmu(dir.path(), "Km", "km");
    let m = undefined_unit_fmu(dir.path(), "M", "m");
    let units = "  <ssd:Units>\n    <ssc:Unit name=\"km\"><ssc:BaseUnit m=\"1\" factor=\"1000\"/></ssc:Unit>\n    <ssc:Unit name=\"m\"><ssc:BaseUnit m=\"1\"/></ssc:Unit>\n  </ssd:Units>\n";
    let parts = (
        [
            component("src", &km, &int_param("mode", 1)),
            component("dst", &m, ""),
        ],
        [connection("src.y", "dst.u", "")],
    );
    let with_units = ssd(
        &parts.0,
        &parts.1,
        &format!("{}{units}", experiment(0.3, 0.1)),
    );
    let (code, stderr, csv, _) = run_ssd(
        dir.path(),
        &with_units,
        false,
        &["--algorithm", "gauss-seidel"],
    );
    assert_eq!(code, 0, "{stderr}");
    let (src, dst) = (csv.col("src.y"), csv.col("dst.y"));
    assert!((dst[3] - 1000.0 * src[3]).abs() < 1e-9, "{src:?} {dst:?}");
    let without = ssd(&parts.0, &parts.1, &experiment(0.3, 0.1));
    let (code, stderr, _, _) = run_ssd(dir.path(), &without, false, &[]);
    assert_eq!(code, 4, "{stderr}");
    assert!(
        stderr.contains("unit \"km\" of src.y has no definition")
            && stderr.contains("cannot be compared with \"m\""),
        "{stderr}"
    );
}

#[test]
fn every_connection_problem_is_reported_at_once_with_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let km = c_fmu(
        dir.path(),
        "Km",
        &CFmu {
            unit: Some(("km", 1000.0)),
            ..CFmu::default()
        },
    );
    let s = c_fmu(
        dir.path(),
        "S",
        &CFmu {
            unit: Some(("s", 1.0)),
            ..CFmu::default()
        },
    );
    let plain = c_fmu(dir.path(), "Plain", &CFmu::default());
    let text = ssd(
        &[
            component("a", &km, ""),
            component("b", &s, ""),
            component("c", &plain, ""),
        ],
        &[
            connection("a.y", "b.u", ""), // km -> s: units that cannot be converted
            connection("nobody.y", "c.u", ""), // unknown element
            connection("a.nothing", "c.u", ""), // unknown connector
            connection("a.y", "c.y", ""), // output -> output
            connection("a.rejected", "c.u", ""), // Integer -> Real
            connection("a.u", "c.u", ""), // input as a source
        ],
        "",
    );
    let (code, stderr, _, _) = run_ssd(dir.path(), &text, false, &[]);
    assert_eq!(code, 4, "{stderr}");
    let file = dir.path().join("system.ssd");
    let at = |line: usize| format!("{}:{line}:", file.display());
    // Connections start on line 14 (HEAD is 6 lines, then System, Elements, 3 components, /Elements, Connections).
    assert!(
        stderr.contains(&format!(
            "{} unit mismatch: a.y is in \"km\" but b.u is in \"s\"",
            at(14)
        )),
        "{stderr}"
    );
    assert!(
        stderr.contains(&format!(
            "{} connection names unknown element \"nobody\"",
            at(15)
        )),
        "{stderr}"
    );
    assert!(
        stderr.contains(&format!("{} a has no variable \"nothing\"", at(16))),
        "{stderr}"
    );
    assert!(
        stderr.contains(&format!(
            "{} c.y has causality Output; a connection ends at an input",
            at(17)
        )),
        "{stderr}"
    );
    assert!(
        stderr.contains(&format!(
            "{} type mismatch: a.rejected is Integer but c.u is Real",
            at(18)
        )),
        "{stderr}"
    );
    assert!(
        stderr.contains(&format!(
            "{} a.u has causality Input; a connection starts at an output",
            at(19)
        )),
        "{stderr}"
    );
    assert!(stderr.contains("6 problem(s)"), "{stderr}");
}

#[test]
fn step_multiples_and_the_integer_time_base() {
    let dir = tempfile::tempdir().unwrap();
    let clock = c_fmu(dir.path(), "Clock", &CFmu::default());
    let hint = "<ssd:Annotations><ssc:Annotation type=\"com.opensimulationplatform\"><osp:StepSizeHint value=\"0.2\"/></ssc:Annotation></ssd:Annotations>";
    let text = ssd(
        &[
            component("fast", &clock, &int_param("mode", 1)),
            component("slow", &clock, &format!("{}{hint}", int_param("mode", 1))),
        ],
        &[],
        &experiment(100.0, 0.1),
    );
    let (code, stderr, csv, json) = run_ssd(dir.path(), &text, false, &[]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(json["fmus"][0]["steps"], 1000);
    assert_eq!(
        json["fmus"][1]["steps"], 500,
        "the slow FMU steps every second base step"
    );
    let t = csv.col("time");
    for (k, tk) in t.iter().enumerate() {
        assert_eq!(
            *tk,
            k as f64 * 0.1,
            "t_k = t0 + k h exactly, no accumulated drift (k = {k})"
        );
    }
    let slow = csv.col("slow.y");
    assert_eq!(
        slow[3], 0.2,
        "held between its steps: at t_3 the slow FMU is at t_2"
    );
    assert_eq!(slow[4], 0.4);
}

#[test]
fn zipped_ssp_runs_with_sources_inside_the_package() {
    let dir = tempfile::tempdir().unwrap();
    let clock = c_fmu(dir.path(), "Clock", &CFmu::default());
    let text = ssd(
        &[component(
            "c",
            Path::new("resources/Clock.fmu"),
            &int_param("mode", 1),
        )],
        &[],
        &experiment(0.3, 0.1),
    );
    let ssp = dir.path().join("sys.ssp");
    common::write_zip(
        &ssp,
        &[
            ("SystemStructure.ssd", text.as_bytes()),
            ("resources/Clock.fmu", &std::fs::read(&clock).unwrap()),
        ],
    );
    let csv = dir.path().join("o.csv");
    let (code, stderr) = run_cosim(
        false,
        &[
            std::ffi::OsStr::new("run"),
            ssp.as_os_str(),
            "-o".as_ref(),
            csv.as_os_str(),
        ],
    );
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(
        Table::read_text_as_nan(&csv).col("c.y").last().copied(),
        Some(0.3),
        "the last step ends exactly at the stop time"
    );
}

#[test]
fn omsimulator_step_annotation_and_default_experiment_are_read() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("oms.ssd");
    std::fs::write(
        &path,
        format!(
            "{HEAD}  <ssd:System name=\"sys\">\n    <ssd:Annotations><ssc:Annotation type=\"org.openmodelica\"><oms:Annotations xmlns:oms=\"x\"><oms:SimulationInformation><oms:FixedStepMaster description=\"oms-ma\" stepSize=\"0.025000\"/></oms:SimulationInformation></oms:Annotations></ssc:Annotation></ssd:Annotations>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"1\" stopTime=\"3\"/>\n</ssd:SystemStructureDescription>\n"
        ),
    )
    .unwrap();
    let system = co_sim_master::ssp::read_ssd(&path).unwrap();
    assert_eq!(system.experiment.step_size, Some(0.025));
    assert_eq!(system.experiment.start_time, Some(1.0));
    assert_eq!(system.experiment.stop_time, Some(3.0));
}

#[test]
fn malformed_ssd_names_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.ssd");
    std::fs::write(
        &path,
        format!("{HEAD}  <ssd:System name=\"s\">\n    <ssd:Elements>\n  </ssd:System>\n"),
    )
    .unwrap();
    let e = co_sim_master::ssp::read_ssd(&path)
        .err()
        .unwrap()
        .to_string();
    assert!(e.starts_with(&format!("{}:", path.display())), "{e}");
    assert!(e.contains(":9:") || e.contains(":8:"), "{e}");
}
