//! `cosim run --real-time`: the packaged closed loop of `$ACTS_DIST` paced to the wall clock
//! (deadlines from the start instant: no drift), overruns in the summary; a factor the loop cannot
//! reach is reported as overruns and a warning. Wall times are the summary's (initialization to
//! the last step) beside the same run unpaced, in the same test.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use common::process::{self, Files};

/// Runs the closed loop to `stop` (s) with `extra`: (summary, stderr, the process's wall time in s).
fn run(stop: &str, extra: &[&str]) -> (serde_json::Value, String, f64) {
    let _one = process::exclusive();
    let dir = tempfile::tempdir().unwrap();
    let files = Files::in_dir(dir.path());
    let mut args = vec!["--stop-time", stop];
    args.extend(extra);
    let started = std::time::Instant::now();
    let status = process::command(false, &process::closed_loop(), &files, &args)
        .status()
        .unwrap();
    let process = started.elapsed().as_secs_f64();
    assert!(status.success(), "{}", files.stderr());
    (files.summary(), files.stderr(), process)
}

fn wall(summary: &serde_json::Value) -> f64 {
    summary["wall_seconds"].as_f64().unwrap()
}

#[test]
fn a_paced_run_takes_its_simulated_time_over_the_factor() {
    let (unpaced, _, _) = run("2", &[]);
    assert!(unpaced.get("real_time").is_none(), "{unpaced}");
    let cases: [(&[&str], f64, f64); 2] = [
        (&["--real-time"], 1.0, 2.0),
        (&["--real-time-factor", "2"], 2.0, 1.0),
    ];
    for (args, factor, expected) in cases {
        let (paced, _, process) = run("2", args);
        let rt = &paced["real_time"];
        let w = wall(&paced);
        eprintln!(
            "2 s with {args:?}: {w:.4} s wall (expected {expected} s; unpaced {:.3} s; the process \
             {process:.3} s); {} overrun(s) of {} steps, largest lag {:.2} ms",
            wall(&unpaced),
            rt["overruns"],
            paced["steps"],
            rt["max_lag_seconds"].as_f64().unwrap() * 1e3
        );
        assert!((w - expected).abs() <= 0.05 * expected, "{w} s wall");
        assert!(process >= expected, "the process ended after {process} s");
        // Else the pace would not be what made the run this long.
        assert!(
            wall(&unpaced) < 0.8 * expected,
            "unpaced: {}",
            wall(&unpaced)
        );
        assert_eq!(rt["factor"].as_f64(), Some(factor));
        assert!(rt["overruns"].as_u64().is_some() && rt["max_lag_seconds"].as_f64().is_some());
    }
}

#[test]
fn a_factor_the_loop_cannot_reach_is_reported_as_overruns() {
    // 1000x real time: a 2 ms step in 2 us of wall time, which no FMU step here takes.
    let (summary, stderr, _) = run("2", &["--real-time-factor", "1000"]);
    let rt = &summary["real_time"];
    let (overruns, steps) = (
        rt["overruns"].as_u64().unwrap(),
        summary["steps"].as_u64().unwrap(),
    );
    let lag = rt["max_lag_seconds"].as_f64().unwrap();
    eprintln!(
        "factor 1000: {overruns} overrun(s) of {steps} steps, largest lag {:.1} ms, {:.4} s wall",
        lag * 1e3,
        wall(&summary)
    );
    assert!(overruns >= steps / 2, "{summary}");
    // Behind by the run's wall time less its 2 ms of deadlines, at the end.
    assert!(lag >= 0.5 * (wall(&summary) - 0.002), "{summary}");
    assert!(stderr.contains("behind the wall clock"), "{stderr}");
    assert!(
        stderr.contains(&format!(
            "real time: {overruns} of {steps} steps ended after their wall-clock deadline"
        )),
        "{stderr}"
    );
}

#[test]
fn sigint_ends_a_slowly_paced_run_without_waiting_for_the_step() {
    // At 1/1000 of real time a 2 ms step lasts 2 s of wall time; Ctrl-C ends the wait.
    let dir = tempfile::tempdir().unwrap();
    let files = Files::in_dir(dir.path());
    let args = ["--stop-time", "1", "--real-time-factor", "0.001"];
    let _one = process::exclusive();
    let mut child = process::command(false, &process::closed_loop(), &files, &args)
        .spawn()
        .unwrap();
    let mut watch = process::Watch::new(&files.csv);
    watch.follow(std::time::Duration::from_millis(5), |w| !w.rows.is_empty());
    std::thread::sleep(std::time::Duration::from_millis(300));
    let signalled = std::time::Instant::now();
    process::signal(&child, libc::SIGINT);
    let status = process::wait(&mut child);
    let took = signalled.elapsed().as_secs_f64();
    eprintln!("ended {:.1} ms after SIGINT", took * 1e3);
    assert_eq!(status.code(), Some(130), "{}", files.stderr());
    assert!(took < 1.0, "{took} s after SIGINT");
    let summary = files.summary();
    assert_eq!(summary["end"]["kind"], "interrupted");
    assert!(summary["steps"].as_u64().unwrap() <= 1, "{summary}");
}
