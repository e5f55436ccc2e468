//! SIGKILL loses at most the last 100 ms of wall time's rows (the CSV writer flushes every 25 ms):
//! the packaged closed loop of `$ACTS_DIST`, every output recorded (about 9.4 kB a row), killed
//! after about a second; what a reader sees is every row whole but perhaps the last line, which a
//! kill inside the writer's write(2) can cut (it then has no newline).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use common::process::{self, Files, Watch};
use std::time::{Duration, Instant};

/// The loss allowed (s of wall time).
const LOSS: f64 = 0.1;

/// Polls between reads of the growing file.
const POLL: Duration = Duration::from_millis(1);

/// Runs the closed loop with `extra`, watches its CSV grow, kills it a second after its first row:
/// (the watch, the kill instant, the rows in the file after the kill).
fn kill_after_a_second(extra: &[&str]) -> (Watch, Instant, Vec<f64>) {
    let _one = process::exclusive();
    let dir = tempfile::tempdir().unwrap();
    let files = Files::in_dir(dir.path());
    let mut args = vec!["--stop-time", "1e5"];
    args.extend(extra);
    let mut child = process::command(false, &process::closed_loop(), &files, &args)
        .spawn()
        .unwrap();
    let mut watch = Watch::new(&files.csv);
    watch.follow(POLL, |w| !w.rows.is_empty());
    let first = watch.rows[0].0;
    watch.follow(POLL, |_| first.elapsed() >= Duration::from_secs(1));
    child.kill().unwrap();
    let killed = Instant::now();
    let status = process::wait(&mut child);
    assert_eq!(status.code(), None, "killed: {}", files.stderr());
    let (times, cut) = process::check_rows(&files.csv);
    eprintln!(
        "{} whole rows; last line {}",
        times.len(),
        if cut.is_empty() {
            "whole".to_owned()
        } else {
            format!("cut after {} bytes (no newline)", cut.len())
        }
    );
    (watch, killed, times)
}

#[test]
fn sigkill_under_real_time_pacing_loses_at_most_100_ms_of_rows() {
    // Paced, row t is computed at S + t (S: the loop's start, unknown from outside) and seen at
    // S + t + its lag: the smallest of (seen - t) is S, to the poll and one write.
    let (watch, killed, times) = kill_after_a_second(&["--real-time"]);
    let offsets = watch.rows.iter().map(|(seen, t)| (*seen, *t));
    let base = watch.rows[0].0;
    let lags: Vec<f64> = offsets
        .map(|(seen, t)| seen.duration_since(base).as_secs_f64() - t)
        .collect();
    let start = lags.iter().copied().fold(f64::INFINITY, f64::min);
    let largest = lags.iter().copied().fold(f64::NEG_INFINITY, f64::max) - start;
    // Computed by the kill: t = killed - S; on disk: the last whole row.
    let computed = killed.duration_since(base).as_secs_f64() - start;
    let last = *times.last().unwrap();
    let lost = computed - last;
    eprintln!(
        "paced at real time: killed at t = {computed:.3} s, last row on disk t = {last} s: {:.1} ms \
         of rows lost; rows reached the file at most {:.1} ms after they were computed ({} rows seen)",
        lost * 1e3,
        largest * 1e3,
        watch.rows.len()
    );
    assert!(lost <= LOSS, "lost {lost} s of rows");
    assert!(largest <= LOSS, "a row waited {largest} s for the file");
}

#[test]
fn sigkill_at_full_speed_leaves_whole_rows() {
    // Unpaced (90 MB/s of rows here), every whole row must parse; a cut last line is allowed. How
    // much was lost is not known from outside to better than the loop's jitter: the figures below
    // are estimates from the run's own speed (rows per second between the first and last growth),
    // not checked. On a machine with more runnable threads than cores the writer can wait for a
    // core longer than 100 ms (seen once at load 14 on 2 cores: the file did not grow for 250 ms).
    let (watch, killed, times) = kill_after_a_second(&[]);
    assert!(times.len() > 100, "{} rows", times.len());
    let (first, last_seen) = (watch.rows[0], *watch.rows.last().unwrap());
    let quiet = killed.duration_since(last_seen.0).as_secs_f64();
    let rate = (last_seen.1 - first.1) / last_seen.0.duration_since(first.0).as_secs_f64();
    let last = *times.last().unwrap();
    let estimate = (last_seen.1 + quiet * rate - last) / rate;
    eprintln!(
        "full speed ({rate:.1} s simulated per s): the file last grew {:.1} ms before the kill; \
         last row on disk t = {last} s; estimated loss {:.1} ms of wall time's rows",
        quiet * 1e3,
        estimate * 1e3
    );
}
