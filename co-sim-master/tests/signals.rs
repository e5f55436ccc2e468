//! SIGINT and SIGTERM end `cosim run` and `cosim run-single` at a step boundary: FMUs terminated
//! and freed, every computed row on disk, the summary written (end kind "interrupted"), exit code
//! 130 (SIGINT) or 143 (SIGTERM). The packaged FMUs of `$ACTS_DIST`, a stop time far away.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use acts_test_support::dist;
use common::process::{self, Files, Watch};
use std::time::Duration;

/// Starts the run, lets it compute for about a second, sends `signal`; checks the ending.
fn interrupt(single: bool, signal: i32, name: &str, code: i32) {
    let dir = tempfile::tempdir().unwrap();
    let files = Files::in_dir(dir.path());
    let (target, components) = if single {
        (dist::dir().join("CablePlant.fmu"), vec!["CablePlant"])
    } else {
        (process::closed_loop(), process::COMPONENTS.to_vec())
    };
    let mut child = process::command(single, &target, &files, &["--stop-time", "1e5"])
        .spawn()
        .unwrap();
    // About a second of stepping after the first rows reached the file.
    let mut watch = Watch::new(&files.csv);
    watch.follow(Duration::from_millis(5), |w| !w.rows.is_empty());
    std::thread::sleep(Duration::from_secs(1));
    process::signal(&child, signal);
    let status = process::wait(&mut child);
    let stderr = files.stderr();
    assert_eq!(status.code(), Some(code), "{name}: {stderr}");
    assert!(
        stderr.contains(&format!("interrupted by {name}")),
        "{stderr}"
    );
    process::assert_terminated_and_freed(&stderr, &components);

    let summary = files.summary();
    assert_eq!(summary["end"]["kind"], "interrupted", "{summary}");
    assert_eq!(summary["end"]["signal"], name);
    let stopped = summary["end"]["time"].as_f64().unwrap();
    // serde_json's default float parsing is not always correctly rounded: times within 1e-12 s.
    let same = |a: f64, b: f64| (a - b).abs() < 1e-12 * b.abs().max(1.0);
    assert!(same(summary["final_time"].as_f64().unwrap(), stopped));
    assert!(stopped > 0.0 && stopped < 1e5, "stopped at {stopped}");

    // Every row computed is in the file, whole, the last one at the time the run stopped.
    let (times, cut) = process::check_rows(&files.csv);
    assert!(
        cut.is_empty(),
        "a cut last line: {:?}",
        String::from_utf8_lossy(&cut)
    );
    assert_eq!(times.len() as u64, summary["rows"].as_u64().unwrap());
    assert!(same(*times.last().unwrap(), stopped), "{times:?}");
    eprintln!(
        "{name} ({}): stopped at t = {stopped} s, {} rows whole on disk",
        if single { "run-single" } else { "run" },
        times.len()
    );
}

#[test]
fn sigint_ends_a_system_run_cleanly() {
    interrupt(false, libc::SIGINT, "SIGINT", 130);
}

#[test]
fn sigterm_ends_a_system_run_cleanly() {
    interrupt(false, libc::SIGTERM, "SIGTERM", 143);
}

#[test]
fn sigint_ends_a_single_fmu_run_cleanly() {
    interrupt(true, libc::SIGINT, "SIGINT", 130);
}

#[test]
fn sigterm_ends_a_single_fmu_run_cleanly() {
    interrupt(true, libc::SIGTERM, "SIGTERM", 143);
}
