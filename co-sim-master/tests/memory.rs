//! Memory stays flat over a run (issue 11): the real `cosim` binary runs the packaged closed loop
//! (`$ACTS_DIST/ClosedLoop/ClosedLoop.ssd`) for 120 s of simulated time (60 000 steps, every output
//! formatted by the CSV writer), and its resident set, sampled from /proc while it runs, does not
//! grow between the middle and the end of the run. A leak of 20 bytes a step would add 1.2 MB; the
//! bound is 1 MiB.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

mod common;

use std::process::Stdio;
use std::time::{Duration, Instant};

use acts_test_support::dist;

/// The process's resident set in kB (`VmRSS` of /proc/<pid>/status), if it is still running.
fn rss_kb(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

#[test]
fn resident_memory_is_flat_over_a_long_run() {
    let ssd = dist::closed_loop_file("ClosedLoop.ssd");
    let dir = tempfile::tempdir().unwrap();
    let summary = dir.path().join("summary.json");
    let mut child = common::cosim(false)
        .args([
            "run",
            "--quiet",
            "--stop-time",
            "120",
            "--output",
            "/dev/null",
            "--summary",
        ])
        .arg(&summary)
        .arg(&ssd)
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let mut samples: Vec<(Duration, u64)> = Vec::new();
    while child.try_wait().unwrap().is_none() {
        if let Some(kb) = rss_kb(child.id()) {
            samples.push((start.elapsed(), kb));
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let status = child.wait().unwrap();
    assert!(status.success(), "cosim failed: {status}");
    let run: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    assert_eq!(run["steps"], 60_000);
    let wall = start.elapsed();
    // Initialization (unpacking, instantiation) is in the first part of the wall time, the
    // stepping in the rest: compare the middle with the end.
    let window = |from: f64, to: f64| {
        samples
            .iter()
            .filter(|(t, _)| (from..to).contains(&(t.as_secs_f64() / wall.as_secs_f64())))
            .map(|(_, kb)| *kb)
            .collect::<Vec<_>>()
    };
    let (middle, end) = (window(0.4, 0.6), window(0.8, 1.0));
    assert!(
        middle.len() >= 3 && end.len() >= 3,
        "too few samples over {wall:?}: {} and {}",
        middle.len(),
        end.len()
    );
    let (middle_max, end_max) = (
        middle.iter().max().copied().unwrap(),
        end.iter().max().copied().unwrap(),
    );
    println!(
        "VmRSS: {middle_max} kB in the middle of the run, {end_max} kB at its end ({} samples over {wall:?})",
        samples.len()
    );
    assert!(
        end_max <= middle_max + 1024,
        "resident memory grew from {middle_max} kB to {end_max} kB over the second half of the run"
    );
}
