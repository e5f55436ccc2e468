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

use acts_test_support::table::Table;
use acts_test_support::thirdparty;

const TOLERANCE: f64 = 1e-9;

#[test]
fn run_single_agrees_with_fmpy_simulate() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = thirdparty::fmu("SpringMass");
    let ours = dir.path().join("cosim.csv");
    let theirs = dir.path().join("fmpy.csv");
    thirdparty::fmpy_simulate(
        &fmu,
        &[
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
        ],
        &theirs,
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
    let (a, b) = (
        Table::read_text_as_nan(&ours),
        Table::read_text_as_nan(&theirs),
    );
    assert_eq!(a.names(), b.names(), "same columns in the same order");
    assert_eq!(a.len(), b.len(), "same number of rows");
    for name in a.names() {
        let worst = a.max_difference(&b, name);
        assert!(worst <= TOLERANCE, "{name}: max difference {worst}");
    }
    // And the run did something: x oscillates around x_other.
    assert!(a.col("x").iter().any(|x| *x < 0.5));
}
