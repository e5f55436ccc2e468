//! The closed loop against its committed reference, as a user's CI would check it (README, "Comparing
//! runs in CI"): `dist/ClosedLoop/ClosedLoop.ssd` with `operator-scripts/translate-and-yaw.csv`, 20 s,
//! the payload's true position and the 8 tensions every 50 ms (`--output-interval 0.05`), compared
//! by `cosim compare`'s tube (`co_sim_master::compare`) with `tests/references/closed-loop.csv`.
//!
//! After an intended change of the loop's behaviour, rewrite the reference with
//! `ACTS_BLESS=1 cargo xtask test` (or this test alone with the variables `cargo xtask test` sets)
//! and commit it with the change that explains it.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use acts_interface::{signals as sig, M};
use acts_test_support::{cosim, dist};
use co_sim_master::compare::{compare, Tolerance};
use co_sim_master::input::InputTable;
use co_sim_master::master::Algorithm;
use std::path::Path;

/// A row every 25 steps of 2 ms.
const EVERY: u64 = 25;

fn signals() -> Vec<String> {
    (0..3)
        .map(|k| format!("plant.truth.{}", sig::payload_position(k)))
        .chain((0..M).map(|i| format!("plant.{}", sig::cable_tension(i))))
        .collect()
}

#[test]
fn the_closed_loop_stays_in_the_tube_of_its_committed_reference() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("closed-loop.csv");
    let (system, _unpacked) = cosim::read(&dist::closed_loop_file("ClosedLoop.ssd"));
    let script = InputTable::read(&acts_tests::script("translate-and-yaw.csv")).unwrap();
    cosim::run(
        &system,
        cosim::Run {
            algorithm: Algorithm::GaussSeidel,
            inputs: Some(&script),
            variables: Some(signals()),
            output_every: EVERY,
            ..cosim::Run::to(&csv)
        },
    );
    let reference = Path::new(env!("CARGO_MANIFEST_DIR")).join("references/closed-loop.csv");
    if std::env::var_os("ACTS_BLESS").is_some() {
        std::fs::copy(&csv, &reference).unwrap();
        return;
    }
    let result = InputTable::read(&csv).unwrap();
    let expected = InputTable::read(&reference).unwrap();
    // The same grid: point by point, no time tolerance.
    let tol = Tolerance::default();
    let reports = compare(&result, &expected, &tol, None);
    assert_eq!(reports.len(), 3 + M);
    let failed: Vec<String> = reports
        .iter()
        .filter(|r| !r.passed())
        .map(ToString::to_string)
        .collect();
    assert!(failed.is_empty(), "{failed:#?}");
    // The check can fail: the same run with the payload 2 mm higher leaves the tube.
    let mut moved = result.clone();
    let z = moved
        .names
        .iter()
        .position(|n| n == "plant.truth.payload.p[3]")
        .unwrap();
    moved.columns[z].iter_mut().for_each(|x| *x += 2e-3);
    assert!(!compare(&moved, &expected, &tol, None)
        .iter()
        .all(|r| r.passed()));
}
