//! Ends and faults (issue 5): fmi2Discard with rollback, fmi2Discard without FMU-state support,
//! fmi2Discard + fmi2Terminated, fmi2Error; each with the rows before it on disk and the right exit code.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use acts_test_support::table::Table;
use acts_test_support::thirdparty;
use common::{c_fmu, run_cosim, CFmu};
use std::path::Path;

fn run(fmu: &Path, dir: &Path, extra: &[&str]) -> common::Outcome {
    let csv = dir.join("out.csv");
    let summary = dir.join("summary.json");
    let mut args: Vec<std::ffi::OsString> = vec![
        "run-single".into(),
        fmu.into(),
        "--stop-time".into(),
        "1".into(),
        "--step".into(),
        "0.1".into(),
        "-o".into(),
        csv.clone().into(),
        "--summary".into(),
        summary.clone().into(),
    ];
    args.extend(extra.iter().map(Into::into));
    let (code, stderr) = run_cosim(false, &args);
    let json = std::fs::read_to_string(&summary)
        .map(|s| serde_json::from_str(&s).unwrap())
        .unwrap_or(serde_json::Value::Null);
    (code, stderr, Table::read_text_as_nan(&csv), json)
}

#[test]
fn discard_with_state_support_rolls_back_and_completes() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Discarding", &CFmu::default());
    // mode 1: a step across t = 0.55 longer than 0.03 s is discarded; h = 0.1 -> 0.05 -> 0.025 passes.
    let (code, stderr, csv, json) = run(
        &fmu,
        dir.path(),
        &[
            "--set",
            "mode=1",
            "--set",
            "t_event=0.55",
            "--set",
            "max_step=0.03",
            "--max-retries",
            "4",
        ],
    );
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(json["end"]["kind"], "completed");
    // [0.5, 0.6] is refused, then its first half [0.5, 0.55] (0.05 > 0.03); [0.5, 0.525] and
    // [0.525, 0.55] (0.025) pass, and so does [0.55, 0.6], which no longer crosses t_event.
    assert_eq!(json["retries"], 2, "{json}");
    let t = csv.col("time");
    assert_eq!(t.len(), 11, "rows only at the base grid");
    let y = csv.col("y");
    assert!(
        (y[10] - 1.0).abs() < 1e-12,
        "the FMU reached the stop time: {y:?}"
    );
    let rejected = csv.col("rejected");
    assert!(
        rejected[10] >= 2.0,
        "the FMU saw discarded attempts: {rejected:?}"
    );
}

#[test]
fn discard_without_state_support_stops_cleanly_with_rows_on_disk() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(
        dir.path(),
        "NoState",
        &CFmu {
            can_get_and_set_state: false,
            ..CFmu::default()
        },
    );
    // Rollback asked for, but the FMU cannot save its state.
    let (code, stderr, csv, json) = run(
        &fmu,
        dir.path(),
        &[
            "--set",
            "mode=1",
            "--set",
            "t_event=0.55",
            "--set",
            "max_step=0.03",
            "--max-retries",
            "4",
        ],
    );
    assert_eq!(code, 5, "{stderr}");
    assert!(
        stderr.contains("NoState") && stderr.contains("fmi2Discard"),
        "{stderr}"
    );
    assert_eq!(json["end"]["kind"], "discarded");
    assert_eq!(json["end"]["time"], 0.5);
    let t = csv.col("time");
    assert_eq!(
        t.last().copied(),
        Some(0.5),
        "every row before the fault is on disk: {t:?}"
    );
    assert_eq!(t.len(), 6);
}

#[test]
fn without_opting_in_a_discard_stops_at_the_last_good_point() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Discarding", &CFmu::default());
    // The same FMU as above, the master's defaults: no states saved, no rollback.
    let (code, stderr, csv, json) = run(
        &fmu,
        dir.path(),
        &[
            "--set",
            "mode=1",
            "--set",
            "t_event=0.55",
            "--set",
            "max_step=0.03",
        ],
    );
    assert_eq!(code, 5, "{stderr}");
    assert_eq!(json["end"]["kind"], "discarded");
    assert_eq!(json["retries"], 0, "{json}");
    assert_eq!(
        csv.col("time").last().copied(),
        Some(0.5),
        "every row before the fault is on disk"
    );
}

#[test]
fn retries_are_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Stubborn", &CFmu::default());
    // max_step 1e-9 cannot be reached with 2 halvings: stop after the bounded retries.
    let (code, stderr, csv, json) = run(
        &fmu,
        dir.path(),
        &[
            "--set",
            "mode=1",
            "--set",
            "t_event=0.55",
            "--set",
            "max_step=1e-9",
            "--max-retries",
            "2",
        ],
    );
    assert_eq!(code, 5, "{stderr}");
    assert!(stderr.contains("2 step halvings"), "{stderr}");
    assert_eq!(json["end"]["kind"], "discarded");
    assert_eq!(csv.col("time").last().copied(), Some(0.5));
}

#[test]
fn discard_with_terminated_is_a_normal_end_at_the_last_successful_time() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Ends", &CFmu::default());
    let (code, stderr, csv, json) = run(
        &fmu,
        dir.path(),
        &["--set", "mode=3", "--set", "t_event=0.45"],
    );
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(json["end"]["kind"], "terminated-by-model");
    let t = csv.col("time");
    assert_eq!(t.last().copied(), Some(0.45), "{t:?}");
    assert_eq!(csv.col("y").last().copied(), Some(0.45));
    assert_eq!(json["retries"], 0, "a terminating discard is never retried");
}

#[test]
fn error_stops_and_reports_the_fmu_with_its_log() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Broken", &CFmu::default());
    let (code, stderr, csv, json) = run(
        &fmu,
        dir.path(),
        &["--set", "mode=2", "--set", "t_event=0.35"],
    );
    assert_eq!(code, 6, "{stderr}");
    // The master's own message names the FMU's reason (its last error log line) on the same line;
    // the message went through the variadic logger: formatted by the C shim.
    let line = stderr
        .lines()
        .find(|l| l.contains("Broken: fmi2DoStep returned Error at t = 0.30000000000000004"))
        .unwrap_or_else(|| panic!("{stderr}"));
    assert!(
        line.contains(": failing at t = 0.35 as configured (mode 2, on purpose)"),
        "{line}"
    );
    assert_eq!(json["end"]["kind"], "failed");
    assert_eq!(json["end"]["log"][0]["category"], "logStatusError");
    assert_eq!(
        csv.col("time").len(),
        4,
        "rows 0, 0.1, 0.2, 0.3 are on disk"
    );
}

#[test]
fn pythonfmu_discard_is_its_terminate_request() {
    // pythonfmu maps `do_step` returning False to fmi2Discard with fmi2Terminated = true, so the master
    // ends normally at the last successful time, as fmpy does.
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("d.csv");
    let fmu = thirdparty::fmu("Discard");
    let (code, stderr) = common::run_cosim(
        true,
        &[
            std::ffi::OsStr::new("run-single"),
            fmu.as_os_str(),
            "--stop-time".as_ref(),
            "1".as_ref(),
            "--step".as_ref(),
            "0.1".as_ref(),
            "-o".as_ref(),
            csv.as_os_str(),
        ],
    );
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.contains("ended the simulation"), "{stderr}");
    let t = Table::read_text_as_nan(&csv).col("time").to_vec();
    assert!((t.last().unwrap() - 0.4).abs() < 1e-12, "{t:?}");
}

#[test]
fn pythonfmu_exception_is_reported_with_the_fmu_log() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("f.csv");
    let fmu = thirdparty::fmu("Fails");
    let (code, stderr) = common::run_cosim(
        true,
        &[
            std::ffi::OsStr::new("run-single"),
            fmu.as_os_str(),
            "--stop-time".as_ref(),
            "1".as_ref(),
            "--step".as_ref(),
            "0.1".as_ref(),
            "-o".as_ref(),
            csv.as_os_str(),
            "--fmu-logging".as_ref(),
        ],
    );
    assert_eq!(code, 6, "{stderr}");
    assert!(stderr.contains("Fails: fmi2DoStep returned"), "{stderr}");
    assert!(
        stderr.contains("the model broke on purpose at t_fail"),
        "{stderr}"
    );
    assert_eq!(Table::read_text_as_nan(&csv).col("time").len(), 4);
}

/// Start values are set after fmi2SetupExperiment, as fmpy and libcosim set them: an FMU that
/// resets its parameters there (the C test FMU's mode 4 resets t_event) keeps the values cosim set,
/// so the configured error at t_event happens, as under fmpy (which fails the same run).
#[test]
fn start_values_survive_an_fmu_that_resets_parameters_in_setup_experiment() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Resets", &CFmu::default());
    let (code, stderr, csv, _) = run(
        &fmu,
        dir.path(),
        &["--set", "mode=4", "--set", "t_event=0.35"],
    );
    assert_eq!(
        code, 6,
        "t_event set after fmi2SetupExperiment was kept: {stderr}"
    );
    assert!(stderr.contains("failing at t = 0.35"), "{stderr}");
    assert_eq!(csv.col("time").len(), 4);
    let out = std::process::Command::new(acts_test_support::thirdparty::python())
        .args(["-m", "fmpy", "simulate"])
        .arg(&fmu)
        .args([
            "--stop-time",
            "1",
            "--step-size",
            "0.1",
            "--start-values",
            "mode",
            "4",
            "t_event",
            "0.35",
        ])
        .output()
        .unwrap();
    let fmpy = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        !out.status.success(),
        "fmpy kept t_event too, and failed: {fmpy}"
    );
}

/// A model-requested end at a time already recorded adds no row: pythonfmu's `do_step` returning
/// False reports fmi2Discard + fmi2Terminated with the last successful time at the step's start,
/// the time of the row before. Result time strictly increases on every end path.
#[test]
fn a_model_requested_end_at_a_recorded_time_writes_no_second_row() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("out.csv");
    let fmu = acts_test_support::thirdparty::fmu("Discard");
    let args: Vec<std::ffi::OsString> = vec![
        "run-single".into(),
        fmu.into(),
        "--stop-time".into(),
        "1".into(),
        "-o".into(),
        csv.clone().into(),
    ];
    let (code, stderr) = run_cosim(true, &args);
    assert_eq!(code, 0, "{stderr}");
    let t = Table::read(&csv).col("time").to_vec();
    assert!(
        t.windows(2).all(|w| w[1] > w[0]),
        "time not strictly increasing at the end: {:?}",
        &t[t.len() - 3..]
    );
    assert!(
        (t[t.len() - 1] - 0.499).abs() < 1e-12,
        "{:?}",
        &t[t.len() - 3..]
    );
}

/// FMU states are not free of side effects in real FMUs (the C test FMU's mode 5: each
/// fmi2GetFMUstate shifts its output, as state capture disturbs some FMUs' solvers). With its
/// defaults cosim saves no states, so it gives fmpy's results; the opt-in rollback (`--max-retries`)
/// saves one before every step, and such an FMU's results then change: the documented price.
#[test]
fn with_its_defaults_cosim_gives_fmpys_results_on_an_fmu_whose_state_capture_has_side_effects() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Captures", &CFmu::default());
    let (code, stderr, csv, _) = run(&fmu, dir.path(), &["--set", "mode=5"]);
    assert_eq!(code, 0, "{stderr}");
    let ours = csv.col("y").to_vec();
    let theirs = dir.path().join("fmpy.csv");
    thirdparty::fmpy_simulate(
        &fmu,
        &[
            "--stop-time",
            "1",
            "--step-size",
            "0.1",
            "--output-interval",
            "0.1",
            "--start-values",
            "mode",
            "5",
        ],
        &theirs,
    );
    let fmpy = Table::read(&theirs).col("y").to_vec();
    assert_eq!(ours.len(), fmpy.len());
    for (a, b) in ours.iter().zip(&fmpy) {
        assert!((a - b).abs() < 1e-12, "cosim {ours:?}\nfmpy {fmpy:?}");
    }
    let (code, stderr, csv, _) = run(&fmu, dir.path(), &["--set", "mode=5", "--max-retries", "2"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        csv.col("y").last() > ours.last(),
        "states saved every step shift this FMU's output"
    );
}
