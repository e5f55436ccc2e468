//! `cosim check-plant`: the shipped plants keep the contract of docs/interface.md (CablePlant, and
//! SpringCablePlant written in pythonfmu from the document alone), and deliberately broken copies
//! of CablePlant are caught, each with the violation that names what is broken and where the
//! document states the rule.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use acts_test_support::{dist, thirdparty};
use co_sim_master::contract::{check_plant, PlantCheck, Report};
use std::io::Read;
use std::path::{Path, PathBuf};

fn check(plant: &Path) -> Report {
    let controller = dist::dir().join("SharedController.fmu");
    check_plant(&PlantCheck {
        plant,
        controller: Some(&controller),
        world: "default.json",
        hover_seconds: 1.0,
        load: Default::default(),
    })
    .unwrap()
}

fn messages(r: &Report) -> Vec<String> {
    r.violations.iter().map(ToString::to_string).collect()
}

/// A copy of CablePlant.fmu whose modelDescription.xml is `edit`ed (the binary unchanged).
fn broken(dir: &Path, name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let source = dist::dir().join("CablePlant.fmu");
    let mut zip = zip::ZipArchive::new(std::fs::File::open(source).unwrap()).unwrap();
    let mut entries = Vec::new();
    for k in 0..zip.len() {
        let mut f = zip.by_index(k).unwrap();
        if f.is_dir() {
            continue;
        }
        let mut data = Vec::new();
        f.read_to_end(&mut data).unwrap();
        let name = f.name().to_owned();
        if name == "modelDescription.xml" {
            data = edit(String::from_utf8(data).unwrap()).into_bytes();
        }
        entries.push((name, data));
    }
    let path = dir.join(format!("{name}.fmu"));
    let refs: Vec<(&str, &[u8])> = entries
        .iter()
        .map(|(n, d)| (n.as_str(), d.as_slice()))
        .collect();
    common::write_zip(&path, &refs);
    path
}

#[test]
fn the_shipped_plants_keep_the_contract() {
    let r = check(&dist::dir().join("CablePlant.fmu"));
    assert!(r.violations.is_empty(), "{:?}", messages(&r));
    assert!(
        r.checked.iter().any(|c| c.contains("hover")),
        "{:?}",
        r.checked
    );
    thirdparty::preload_python();
    let r = check(&thirdparty::fmu("SpringCablePlant"));
    assert!(r.violations.is_empty(), "{:?}", messages(&r));
}

#[test]
fn a_plant_without_units_is_told_which_unit_each_signal_needs() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = broken(dir.path(), "NoUnits", |md| {
        md.replace(" unit=\"m\"", "")
            .replace(" unit=\"N\"", "")
            .replace(" unit=\"m/s\"", "")
    });
    let m = messages(&check(&fmu));
    for expected in [
        "payload.p[1] declares no unit; the contract's is \"m\"",
        "quad[1].thrust declares no unit; the contract's is \"N\"",
        "(docs/interface.md, \"Plant outputs\")",
        "(docs/interface.md, \"Plant inputs\")",
    ] {
        assert!(m.iter().any(|v| v.contains(expected)), "{expected}: {m:#?}");
    }
}

#[test]
fn a_plant_serving_quaternions_as_xyzw_is_caught_at_initialization() {
    let dir = tempfile::tempdir().unwrap();
    // Rename the binary's (w, x, y, z) components so the names read (x, y, z, w).
    let fmu = broken(dir.path(), "Xyzw", |md| {
        let mut md = md;
        for prefix in
            std::iter::once("payload".to_owned()).chain((1..=8).map(|i| format!("quad[{i}]")))
        {
            for (from, to) in [(1, 9), (2, 1), (3, 2), (4, 3), (9, 4)] {
                md = md.replace(
                    &format!("name=\"{prefix}.q[{from}]\""),
                    &format!("name=\"{prefix}.q[{to}]\""),
                );
            }
        }
        md
    });
    let m = messages(&check(&fmu));
    assert!(
        m.iter().any(|v| v.contains("payload.q is")
            && v.contains("(x, y, z, w)?")
            && v.contains("\"Initialization\"")),
        "{m:#?}"
    );
}

#[test]
fn a_missing_output_and_undeclared_dependencies_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = broken(dir.path(), "Missing", |md| {
        md.replace("name=\"quad[3].omega[2]\"", "name=\"quad[3].omega_y\"")
    });
    let m = messages(&check(&fmu));
    assert!(
        m.iter()
            .any(|v| v.contains("quad[3].omega[2] is missing (a required Output)")),
        "{m:#?}"
    );
    let fmu = broken(dir.path(), "Undeclared", |md| {
        md.replace(" dependencies=\"\"", "")
    });
    let m = messages(&check(&fmu));
    assert!(
        m.iter().any(|v| v
            .contains("are not declared with dependencies=\"\" in ModelStructure/Outputs")
            && v.contains("\"ModelStructure\"")),
        "{m:#?}"
    );
}

#[test]
fn the_cli_exits_7_on_a_violation_and_0_on_a_kept_contract() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = broken(dir.path(), "Undeclared", |md| {
        md.replace(" dependencies=\"\"", "")
    });
    let controller = dist::dir().join("SharedController.fmu");
    let args = |p: &Path| {
        vec![
            "check-plant".into(),
            p.as_os_str().to_owned(),
            "--controller".into(),
            controller.as_os_str().to_owned(),
            "--hover-seconds".into(),
            "0.5".into(),
        ]
    };
    let (code, stderr) = common::run_cosim::<std::ffi::OsString>(false, &args(&fmu));
    assert_eq!(code, 7, "{stderr}");
    assert!(
        stderr.contains("violation(s) of the plant contract"),
        "{stderr}"
    );
    let (code, stderr) =
        common::run_cosim::<std::ffi::OsString>(false, &args(&dist::dir().join("CablePlant.fmu")));
    assert_eq!(code, 0, "{stderr}");
}
