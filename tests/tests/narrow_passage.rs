//! The paper's translation task (Section 5.1.1) on the packaged loop: `dist/ClosedLoop/ClosedLoop.ssd`
//! with the operator's script `operator-scripts/narrow-passage.csv`, 74 s through our master, in the world
//! both FMUs read (`default.json`: two walls along x with a 2.9 m gap between x = -4 and 4, a low
//! transversal bar in the gap, a sphere off to the side). The operator flies -x at 0.5 m/s, raises
//! the cables' elevation by 0.3 rad before the passage (the formation narrows, as the paper's
//! operator does), lowers it after, then flies down to the goal at (-15, 5, 1).
//!
//! Checked: nothing touches and every part keeps more than delta_min = 0.1 m from the walls; the
//! obstacle avoidance acts on the cables in the passage (Eq. 28: their reference directions leave the
//! desired ones); the elevation follows the command; every tension stays within [0.1, 10] N and the
//! tension distribution is always optimal; the payload tracks its reference and reaches the goal.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::M;
use acts_test_support::table::Table;

const STOP_TIME: f64 = 74.0;
const GOAL: [f64; 3] = [-15.0, 5.0, 1.0];
/// The passage: walls along x in [-4, 4].
const PASSAGE: (f64, f64) = (-4.0, 4.0);
/// The script's elevation change: +0.1 rad/s for 3 s before the passage.
const ELEVATION_RAISE: f64 = 0.3;

fn recorded() -> Vec<String> {
    let mut v = acts_tests::diagnostics();
    for k in 1..=3 {
        v.push(format!("plant.truth.payload.p[{k}]"));
        v.push(format!("controller.ref.p[{k}]"));
    }
    for c in 1..=M {
        for what in ["eta_des", "eta_ref", "alpha_des", "alpha_ref"] {
            v.push(format!("controller.cable[{c}].{what}"));
        }
    }
    v
}

#[test]
fn the_formation_narrows_through_the_passage_and_reaches_the_goal() {
    let script = acts_tests::script("narrow-passage.csv");
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("narrow-passage.csv");
    let summary = acts_tests::run_closed_loop(&script, Some(STOP_TIME), None, recorded(), &csv);
    let r = Table::read(&csv);
    let t = r.col("time");
    let p = |k: usize| r.col(&format!("plant.truth.payload.p[{k}]"));
    let p_ref = |k: usize| r.col(&format!("controller.ref.p[{k}]"));
    let (mut tracking, mut clearance) = (0.0f64, f64::INFINITY);
    let (mut t_lo, mut t_hi) = (f64::INFINITY, 0.0f64);
    let (mut deformed, mut eta_in_passage) = (0.0f64, f64::INFINITY);
    // Every step after the first (the row at t = 0 precedes any step: no tension measured yet).
    for j in 1..t.len() {
        let e = (1..=3)
            .map(|k| (p(k)[j] - p_ref(k)[j]).powi(2))
            .sum::<f64>();
        tracking = tracking.max(e.sqrt());
        clearance = clearance.min(r.col("plant.clearance.min")[j]);
        let in_passage = (PASSAGE.0..=PASSAGE.1).contains(&p(1)[j]);
        for c in 1..=M {
            let col = |what: &str| r.col(&format!("controller.cable[{c}].{what}"))[j];
            t_lo = t_lo.min(r.col(&format!("plant.cable[{c}].tension"))[j]);
            t_hi = t_hi.max(r.col(&format!("plant.cable[{c}].tension_peak"))[j]);
            if in_passage {
                let d_alpha = acts_tests::wrap(col("alpha_ref") - col("alpha_des")).abs();
                let d_eta = (col("eta_ref") - col("eta_des")).abs();
                deformed = deformed.max(d_alpha.max(d_eta));
                eta_in_passage = eta_in_passage.min(col("eta_des"));
            }
        }
    }
    let last = t.len() - 1;
    let goal = (1..=3)
        .map(|k| (p(k)[last] - GOAL[k - 1]).powi(2))
        .sum::<f64>()
        .sqrt();
    let eta_0 = r.col("controller.cable[1].eta_des")[0];
    let eta_end = r.col("controller.cable[1].eta_des")[last];
    println!(
        "clearance >= {clearance:.3} m; formation deformed by the avoidance up to {deformed:.4} rad; \
         elevation in the passage >= {:.1} deg (start {:.1} deg, end {:.1} deg); tracking <= {tracking:.4} m; \
         tensions in [{t_lo:.3}, {t_hi:.3}] N; {goal:.3} m from the goal; {:.1}x real time",
        eta_in_passage.to_degrees(),
        eta_0.to_degrees(),
        eta_end.to_degrees(),
        summary.real_time_factor
    );
    assert_eq!(r.col("plant.contacts")[last], 0.0, "contacts");
    assert!(clearance > 0.1, "came within {clearance} m of a wall");
    assert!(
        deformed > 1e-3,
        "the avoidance never moved a cable: {deformed} rad"
    );
    assert!(
        (eta_in_passage - (eta_0 + ELEVATION_RAISE)).abs() < 0.01,
        "elevation in the passage {eta_in_passage} rad, start {eta_0} rad"
    );
    assert!(
        (eta_end - eta_0).abs() < 0.01,
        "elevation back to {eta_end} rad"
    );
    assert!(
        (0.1..=10.0).contains(&t_lo) && t_hi <= 10.0,
        "tensions in [{t_lo}, {t_hi}] N"
    );
    acts_tests::assert_tension_distribution_always_optimal(&r);
    assert!(tracking < 0.06, "tracking error {tracking} m");
    assert!(goal < 0.25, "ended {goal} m from the goal {GOAL:?}");
}
