//! `cosim run-single` against `fmpy simulate` (the venv named by ACTS_PYTHON) on the same FMU.
//! Stated tolerance: 1e-9 absolute (both drive the same deterministic FMU on the same grid; only the
//! last digits of the printed numbers may differ).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use common::{column, read_csv};
use std::process::Command;

const TOLERANCE: f64 = 1e-9;

#[test]
fn run_single_agrees_with_fmpy_simulate() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::thirdparty("SpringMass");
    let ours = dir.path().join("cosim.csv");
    let theirs = dir.path().join("fmpy.csv");
    let out = Command::new(common::python())
        .args(["-m", "fmpy", "simulate"])
        .arg(&fmu)
        .args([
            "--stop-time",
            "2",
            "--output-interval",
            "0.01",
            "--start-values",
            "x0",
            "2",
            "x_other",
            "0.5",
            "k",
            "3",
            "--output-file",
        ])
        .arg(&theirs)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "fmpy: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (code, stderr) = common::run_cosim(
        true,
        &[
            std::ffi::OsStr::new("run-single"),
            fmu.as_os_str(),
            "--stop-time".as_ref(),
            "2".as_ref(),
            "--step".as_ref(),
            "0.01".as_ref(),
            "--set".as_ref(),
            "x0=2".as_ref(),
            "--set".as_ref(),
            "x_other=0.5".as_ref(),
            "--set".as_ref(),
            "k=3".as_ref(),
            "-o".as_ref(),
            ours.as_os_str(),
        ],
    );
    assert_eq!(code, 0, "{stderr}");
    let (a, b) = (read_csv(&ours), read_csv(&theirs));
    assert_eq!(a.0, b.0, "same columns in the same order");
    assert_eq!(a.1.len(), b.1.len(), "same number of rows");
    for name in &a.0 {
        let (x, y) = (column(&a, name), column(&b, name));
        let worst = x
            .iter()
            .zip(&y)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max);
        assert!(worst <= TOLERANCE, "{name}: max difference {worst}");
    }
    // And the run did something: x oscillates around x_other.
    assert!(column(&a, "x").iter().any(|x| *x < 0.5));
}
