//! The `disturbances` binary writes the library's schedule byte for byte (the table `cargo xtask
//! dist` ships for the paper's seed, a selection of it, another seed) and refuses bad arguments.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use std::process::{Command, Output};

use acts_interface::disturbances::{Schedule, SEED};
use acts_interface::M;

fn disturbances(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_disturbances"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs the binary into a temporary file; returns the table and the timing line.
fn table(args: &[&str]) -> (String, serde_json::Value) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("d.csv");
    let mut all = args.to_vec();
    all.extend(["--out", out.to_str().unwrap()]);
    let run = disturbances(&all);
    assert!(run.status.success(), "{run:?}");
    let timing = serde_json::from_slice(&run.stdout).unwrap();
    (std::fs::read_to_string(&out).unwrap(), timing)
}

#[test]
fn the_paper_seed_is_the_library_schedule() {
    let (csv, timing) = table(&[]);
    assert_eq!(csv, Schedule::paper(M, SEED).input_csv("plant"));
    assert_eq!(timing["seed"], SEED);
    assert_eq!(timing["stop_time"], 75.0);
    assert_eq!(timing["sequences"][0], serde_json::json!(["D1", 5.0, 15.0]));
}

#[test]
fn a_seed_and_a_selection_are_the_library_schedule() {
    let (csv, timing) = table(&["--seed", "17", "--only", "D3,D4", "--element", "p"]);
    let want = Schedule::paper(M, 17).only(&["D3", "D4"]).unwrap();
    assert_eq!(csv, want.input_csv("p"));
    assert_eq!(timing["stop_time"], 45.0);
    assert_eq!(
        timing["sequences"],
        serde_json::json!([["D3", 5.0, 20.0], ["D4", 25.0, 40.0]])
    );
    assert_ne!(csv, table(&["--seed", "18", "--only", "D3,D4"]).0);
}

#[test]
fn bad_arguments_exit_2_with_a_message() {
    for (args, says) in [
        (&["--seed", "x", "--out", "f"][..], "--seed \"x\""),
        (&["--only", "D9", "--out", "f"][..], "\"D9\""),
        (&["--seed", "1"][..], "--out is required"),
        (&["--frobnicate"][..], "unknown argument"),
    ] {
        let run = disturbances(args);
        assert_eq!(run.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert!(stderr.contains(says), "{args:?}: {stderr}");
    }
}
