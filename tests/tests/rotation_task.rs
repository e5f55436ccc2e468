//! The paper's rotation task (Section 5.1.2) on the packaged loop: `dist/ClosedLoop/ClosedLoop.ssd`
//! with both FMUs given `columns.json` (the payload holds (0, 0, 4) among four vertical columns) and
//! the operator's script `operator-scripts/rotation-among-columns.csv`, 24 s through our master: yaw at
//! 0.2 rad/s for 8 s (1.6 rad, the quadrotors sweep past the columns), then roll to 0.1 rad and back,
//! then pitch to 0.1 rad and back.
//!
//! Checked: nothing touches and every part keeps more than delta_min = 0.1 m from the columns; the
//! attitude tracks its reference and ends at the commanded yaw; every tension stays within [0.1, 10] N
//! and the tension distribution is always optimal. Tilts of 0.1 rad are what this formation carries
//! with every cable taut: at 0.18 rad of pitch a cable goes slack and the tension distribution turns
//! infeasible for a while (README, "The paper's rotation task").
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::M;
use acts_test_support::table::Table;

const STOP_TIME: f64 = 24.0;
/// The script's yaw: 0.2 rad/s for 8 s.
const YAW: f64 = 1.6;

fn recorded() -> Vec<String> {
    let mut v = acts_tests::diagnostics();
    for k in 1..=3 {
        v.push(format!("plant.truth.payload.p[{k}]"));
        v.push(format!("plant.truth.payload.rpy[{k}]"));
        v.push(format!("controller.ref.rpy[{k}]"));
    }
    v
}

#[test]
fn the_payload_turns_and_tilts_among_the_columns() {
    let script = acts_tests::script("rotation-among-columns.csv");
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("rotation.csv");
    let summary = acts_tests::run_closed_loop(
        &script,
        Some(STOP_TIME),
        Some("columns.json"),
        recorded(),
        &csv,
    );
    let r = Table::read(&csv);
    let t = r.col("time");
    let rpy = |k: usize| r.col(&format!("plant.truth.payload.rpy[{k}]"));
    let rpy_ref = |k: usize| r.col(&format!("controller.ref.rpy[{k}]"));
    let p = |k: usize| r.col(&format!("plant.truth.payload.p[{k}]"));
    let (mut attitude, mut tilt, mut drift) = (0.0f64, 0.0f64, 0.0f64);
    let (mut clearance, mut t_lo, mut t_hi) = (f64::INFINITY, f64::INFINITY, 0.0f64);
    // Every step after the first (the row at t = 0 precedes any step: no tension measured yet).
    for j in 1..t.len() {
        for k in 1..=3 {
            attitude = attitude.max(acts_tests::wrap(rpy(k)[j] - rpy_ref(k)[j]).abs());
        }
        tilt = tilt.max(rpy(1)[j].abs().max(rpy(2)[j].abs()));
        let d = (1..=3).map(|k| (p(k)[j] - p(k)[0]).powi(2)).sum::<f64>();
        drift = drift.max(d.sqrt());
        clearance = clearance.min(r.col("plant.clearance.min")[j]);
        for c in 1..=M {
            t_lo = t_lo.min(r.col(&format!("plant.cable[{c}].tension"))[j]);
            t_hi = t_hi.max(r.col(&format!("plant.cable[{c}].tension_peak"))[j]);
        }
    }
    let last = t.len() - 1;
    let yaw_end = acts_tests::wrap(rpy(3)[last] - rpy(3)[0] - YAW);
    println!(
        "clearance >= {clearance:.3} m; attitude error <= {attitude:.4} rad; roll/pitch <= {tilt:.3} rad; \
         payload within {drift:.4} m of its start; final yaw error {yaw_end:.4} rad; \
         tensions in [{t_lo:.3}, {t_hi:.3}] N; {:.1}x real time",
        summary.real_time_factor
    );
    assert_eq!(r.col("plant.contacts")[last], 0.0, "contacts");
    assert!(clearance > 0.1, "came within {clearance} m of a column");
    assert!(
        tilt > 0.07,
        "the script's roll and pitch did not happen: {tilt} rad"
    );
    assert!(attitude < 0.03, "attitude error {attitude} rad");
    assert!(yaw_end.abs() < 0.01, "final yaw off by {yaw_end} rad");
    assert!(drift < 0.05, "the payload left its position by {drift} m");
    assert!(
        (0.1..=10.0).contains(&t_lo) && t_hi <= 10.0,
        "tensions in [{t_lo}, {t_hi}] N"
    );
    acts_tests::assert_tension_distribution_always_optimal(&r);
}
