//! The paper's translation task (Section 5.1.1) with the person in the loop: the packaged
//! `dist/PersonInTheLoop/PersonInTheLoop.ssd` (Operator.fmu on HapticDevice.fmu steering
//! SharedController.fmu holding CablePlant.fmu) through our master, 100 s, in `default.json`: from
//! (15, 0, 4) through a 2.4 m wide passage (the 45 deg formation does not fit) over a transversal bar
//! to the goal box at (-15, 5, 1). Nobody scripts the buttons: the person pushes towards the task's
//! waypoints, feels the push-back, squeezes, passes, opens.
//!
//! Checked, as the paper tells it (Figs. 10-13): the DIB blocks at the passage's entrance and the
//! force on the stylus opposes the person's command then (Fig. 13a); the person squeezes after the
//! block began and the DIB releases; the obstacle avoidance lifts the payload over the bar (Fig.
//! 11b) and deforms the formation in the passage (Fig. 11h-i); the person opens the formation after
//! the passage; every part keeps the paper's 0.3 m from the obstacles at every step (Fig. 13b); every
//! tension stays in [0.1, 10] N (Fig. 13c); the goal box is reached; the payload's attitude stays
//! within the paper's 0.3 deg of its reference in roll, pitch and yaw.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::{World, M};
use acts_test_support::table::Table;

const STOP_TIME: f64 = 100.0;
/// The passage: walls along x in [-4, 4]; the bar at |x| <= 0.3.
const PASSAGE: (f64, f64) = (-4.0, 4.0);
const BAR: f64 = 0.3;
/// The paper's clearance (Section 5.1.1, Fig. 13b).
const CLEARANCE_MIN: f64 = 0.3;

fn recorded() -> Vec<String> {
    let mut v = acts_tests::diagnostics();
    for k in 1..=3 {
        for what in ["p", "rpy"] {
            v.push(format!("plant.truth.payload.{what}[{k}]"));
            v.push(format!("controller.ref.{what}[{k}]"));
        }
        v.push(format!("controller.obs.p_dot[{k}]"));
        v.push(format!("device.tau_rendered[{k}]"));
        v.push(format!("device.hmn.v[{k}]"));
    }
    for c in 1..=M {
        for what in ["eta_des", "eta_ref", "alpha_des", "alpha_ref"] {
            v.push(format!("controller.cable[{c}].{what}"));
        }
    }
    for what in ["dib.blocked_trn", "dib.ratio_trn"] {
        v.push(format!("controller.{what}"));
    }
    for what in ["phase", "goal_reached"] {
        v.push(format!("operator.{what}"));
    }
    for what in ["energy_out", "energy_in", "modulated"] {
        v.push(format!("passivity.passivity.{what}"));
    }
    v
}

#[test]
fn the_person_feels_the_dib_block_squeezes_the_formation_passes_and_reaches_the_goal() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("narrow-passage.csv");
    let summary = acts_tests::run_person_loop(STOP_TIME, None, recorded(), &csv);
    let r = Table::read(&csv);
    let t = r.col("time");
    let x = r.col("plant.truth.payload.p[1]");
    let blocked = r.col("controller.dib.blocked_trn");
    let phase = r.col("operator.phase");
    let eta = r.col("controller.cable[1].eta_des");
    let (eta_0, last) = (eta[0], t.len() - 1);
    let first_block = (0..t.len())
        .find(|&j| blocked[j] > 0.5)
        .expect("the DIB never blocked");
    let block_end = (first_block..t.len())
        .find(|&j| blocked[j] < 0.5)
        .expect("the DIB never released");
    let first_squeeze = (0..t.len())
        .find(|&j| phase[j] == 1.0)
        .expect("the person never squeezed");
    let (mut clearance, mut t_lo, mut t_hi) = (f64::INFINITY, f64::INFINITY, 0.0f64);
    let (mut opposed, mut lift_over_bar, mut deformed, mut eta_in_passage) =
        (f64::INFINITY, 0.0f64, 0.0f64, f64::INFINITY);
    let mut attitude_error = [0.0f64; 3];
    // Every step after the first (the row at t = 0 precedes any step: no tension measured yet).
    for j in 1..t.len() {
        clearance = clearance.min(r.col("plant.clearance.min")[j]);
        for c in 1..=M {
            t_lo = t_lo.min(r.col(&format!("plant.cable[{c}].tension"))[j]);
            t_hi = t_hi.max(r.col(&format!("plant.cable[{c}].tension_peak"))[j]);
        }
        for (k, e) in attitude_error.iter_mut().enumerate() {
            let a = r.col(&format!("plant.truth.payload.rpy[{}]", k + 1))[j];
            let a_ref = r.col(&format!("controller.ref.rpy[{}]", k + 1))[j];
            *e = e.max(acts_tests::wrap(a - a_ref).abs().to_degrees());
        }
        if blocked[j] > 0.5 {
            // Fig. 13a: the force along the person's command, negative when it pushes back.
            let f: Vec<f64> = (1..=3)
                .map(|k| r.col(&format!("device.tau_rendered[{k}]"))[j])
                .collect();
            let v: Vec<f64> = (1..=3)
                .map(|k| r.col(&format!("device.hmn.v[{k}]"))[j])
                .collect();
            let norm = v.iter().map(|a| a * a).sum::<f64>().sqrt().max(1e-9);
            opposed = opposed.min(f.iter().zip(&v).map(|(f, v)| f * v).sum::<f64>() / norm);
        }
        if x[j].abs() <= BAR + 0.5 {
            lift_over_bar = lift_over_bar.max(r.col("controller.obs.p_dot[3]")[j]);
        }
        if (PASSAGE.0..=PASSAGE.1).contains(&x[j]) {
            for c in 1..=M {
                let col = |what: &str| r.col(&format!("controller.cable[{c}].{what}"))[j];
                let d_alpha = acts_tests::wrap(col("alpha_ref") - col("alpha_des")).abs();
                deformed = deformed.max(d_alpha.max((col("eta_ref") - col("eta_des")).abs()));
            }
            eta_in_passage = eta_in_passage.min(eta[j]);
        }
    }
    let task = World::default_world().unwrap().task.unwrap();
    let p_end = [1, 2, 3].map(|k| r.col(&format!("plant.truth.payload.p[{k}]"))[last]);
    println!(
        "DIB blocked {:.1}-{:.1} s at x = {:.2} m; force along the command while blocked <= {opposed:.3} N; \
         squeezed from {:.1} s; elevation in the passage >= {:.1} deg (start {:.1}, end {:.1}); \
         obstacle avoidance over the bar up to {lift_over_bar:.3} m/s; formation deformed up to {deformed:.4} rad; \
         clearance >= {clearance:.3} m; tensions in [{t_lo:.3}, {t_hi:.3}] N; attitude error <= {attitude_error:.3?} deg \
         (the paper: 0.3); end {p_end:.3?}; {:.1}x real time",
        t[first_block], t[block_end], x[first_block], t[first_squeeze], eta_in_passage.to_degrees(),
        eta_0.to_degrees(), eta[last].to_degrees(), summary.real_time_factor
    );
    assert!(
        x[first_block] > PASSAGE.1,
        "blocked at x = {}, not at the entrance",
        x[first_block]
    );
    assert!(
        opposed < -0.3,
        "the force never pushed back against the command: {opposed} N"
    );
    assert!(
        t[first_squeeze] > t[first_block],
        "squeezed before anything blocked"
    );
    assert!(
        eta_in_passage > eta_0 + 0.2,
        "crossed the passage at {eta_in_passage} rad"
    );
    assert!(
        lift_over_bar > 0.01,
        "no obstacle-avoidance input over the bar"
    );
    assert!(
        deformed > 1e-3,
        "the avoidance never moved a cable: {deformed} rad"
    );
    assert!(
        (eta[last] - eta_0).abs() < 0.01,
        "the formation was not opened again: {} rad",
        eta[last]
    );
    assert_eq!(r.col("plant.contacts")[last], 0.0, "contacts");
    assert!(
        clearance >= CLEARANCE_MIN,
        "came within {clearance} m of an obstacle"
    );
    assert!(
        (0.1..=10.0).contains(&t_lo) && t_hi <= 10.0,
        "tensions in [{t_lo}, {t_hi}] N"
    );
    acts_tests::assert_tension_distribution_always_optimal(&r);
    assert!(
        task.goal.reached(&p_end, &[0.0; 3]),
        "ended at {p_end:?}, outside the goal box"
    );
    assert_eq!(r.col("operator.goal_reached")[last], 1.0);
    // The passivity layer (ref. [27]): the device never received more than E_0 + the harvest.
    let (out, harvested) = (
        r.col("passivity.passivity.energy_out"),
        r.col("passivity.passivity.energy_in"),
    );
    for j in 0..t.len() {
        assert!(
            out[j] <= PASSIVITY_E_0 + harvested[j] + 1e-12,
            "at {} s: {} J delivered",
            t[j],
            out[j]
        );
    }
    assert!(
        attitude_error.iter().all(|e| *e < ATTITUDE_ERROR_DEG),
        "attitude error {attitude_error:?} deg"
    );
}

/// PassivityLayer's default initial energy budget E_0 (J).
const PASSIVITY_E_0: f64 = 0.01;

/// The paper's attitude accuracy (deg), Section 5.1.1.
const ATTITUDE_ERROR_DEG: f64 = 0.3;
