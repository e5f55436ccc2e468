//! Our own FMUs (built by `cargo xtask dist` into ACTS_DIST): each validates, runs under `cosim
//! run-single`, and agrees with `fmpy simulate` on the same grid to 1e-9.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use common::{column, read_csv, run_cosim};
use std::ffi::OsStr;
use std::path::PathBuf;

fn dist_fmus() -> Vec<PathBuf> {
    let dir = std::env::var_os("ACTS_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            panic!(
                "environment variable ACTS_DIST is not set: run the tests with `cargo xtask test`"
            )
        });
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    fmus.sort();
    assert!(!fmus.is_empty(), "no FMUs in {}", dir.display());
    fmus
}

#[test]
fn our_fmus_validate_run_and_agree_with_fmpy() {
    for fmu in dist_fmus() {
        let name = fmu.file_stem().unwrap().to_string_lossy().into_owned();
        let (code, stderr) = run_cosim(false, &[OsStr::new("validate"), fmu.as_os_str()]);
        assert_eq!(code, 0, "{name}: {stderr}");
        let dir = tempfile::tempdir().unwrap();
        let (ours, theirs) = (dir.path().join("cosim.csv"), dir.path().join("fmpy.csv"));
        let (code, stderr) = run_cosim(
            false,
            &[
                OsStr::new("run-single"),
                fmu.as_os_str(),
                "--strict".as_ref(),
                "--stop-time".as_ref(),
                "1".as_ref(),
                "--step".as_ref(),
                "0.01".as_ref(),
                "-o".as_ref(),
                ours.as_os_str(),
            ],
        );
        assert_eq!(code, 0, "{name}: {stderr}");
        let out = std::process::Command::new(common::python())
            .args(["-m", "fmpy", "simulate"])
            .arg(&fmu)
            .args([
                "--stop-time",
                "1",
                "--output-interval",
                "0.01",
                "--output-file",
            ])
            .arg(&theirs)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{name}: fmpy: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let (a, b) = (read_csv(&ours), read_csv(&theirs));
        assert_eq!(a.0, b.0, "{name}: same columns");
        assert_eq!(a.1.len(), 101, "{name}");
        assert_eq!(a.1.len(), b.1.len(), "{name}: same rows");
        for col in &a.0 {
            let worst = column(&a, col)
                .iter()
                .zip(column(&b, col))
                .map(|(p, q)| (p - q).abs())
                .fold(0.0, f64::max);
            assert!(worst <= 1e-9, "{name}: {col} differs by {worst}");
        }
    }
}
