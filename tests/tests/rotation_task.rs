//! The paper's rotation task (Section 5.1.2) with the person in the loop: the packaged
//! `dist/PersonInTheLoop/PersonInTheLoop.ssd`, every component given `columns.json` (the payload
//! holds (0, 0, 4) among four vertical columns 1.6 m from it), 40 s through our master. The
//! person's task: yaw to 44 deg, then roll and pitch to 12 deg each (the paper's final attitude),
//! the device in rotation mode.
//!
//! Checked, as the paper tells it (Figs. 14-17): the DIB blocks the yaw among the columns (Eq. 34)
//! and the stylus is pushed back against the person's yaw command; the person squeezes after the
//! block began, the yaw resumes and reaches 44 deg; the person opens the formation once the yaw is
//! done, wider than at the start (to the goal's 35 deg of elevation, where this layout holds the
//! tilt with reserve: docs/formation-layout.md); the payload ends within the paper's 0.3 deg of
//! (12, 12, 44) deg; no contacts; every tension stays within [0.1, 10] N (Eq. 22) through the yaw
//! and the tilt.
#![allow(
    clippy::needless_range_loop,
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::M;
use acts_test_support::table::Table;

const STOP_TIME: f64 = 40.0;
/// The task's attitudes (deg): the yaw waypoint, then the goal.
const YAW_DEG: f64 = 44.0;
const GOAL_DEG: [f64; 3] = [12.0, 12.0, 44.0];
/// The paper's attitude accuracy (deg).
const ACCURACY_DEG: f64 = 0.3;
/// The goal's elevation in `columns.json` (deg): the person opens the formation to it for the tilt.
const TILT_ELEVATION_DEG: f64 = 35.0;

fn recorded() -> Vec<String> {
    let mut v = acts_tests::diagnostics();
    for k in 1..=3 {
        v.push(format!("plant.truth.payload.rpy[{k}]"));
        v.push(format!("device.tau_rendered[{k}]"));
        v.push(format!("device.hmn.rpy_rate[{k}]"));
    }
    for what in ["dib.blocked_rot", "cable[1].eta_des"] {
        v.push(format!("controller.{what}"));
    }
    for what in ["phase", "leg", "goal_reached", "mode"] {
        v.push(format!("operator.{what}"));
    }
    v
}

#[test]
fn the_person_feels_the_yaw_blocked_squeezes_turns_opens_and_tilts_to_the_goal() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("rotation.csv");
    let summary = acts_tests::run_person_loop(STOP_TIME, Some("columns.json"), recorded(), &csv);
    let r = Table::read(&csv);
    let t = r.col("time");
    let (blocked, phase, leg) = (
        r.col("controller.dib.blocked_rot"),
        r.col("operator.phase"),
        r.col("operator.leg"),
    );
    let rpy = |k: usize, j: usize| r.col(&format!("plant.truth.payload.rpy[{k}]"))[j].to_degrees();
    let last = t.len() - 1;
    let first_block = (0..t.len())
        .find(|&j| blocked[j] > 0.5)
        .expect("the DIB never blocked the yaw");
    let first_squeeze = (0..t.len())
        .find(|&j| phase[j] == 1.0)
        .expect("the person never squeezed");
    let first_open = (0..t.len())
        .find(|&j| phase[j] == 2.0)
        .expect("the person never opened");
    let tilt_leg = (0..t.len())
        .find(|&j| leg[j] == 2.0)
        .expect("the yaw was never done");
    let (mut opposed, mut clearance) = (f64::INFINITY, f64::INFINITY);
    let (mut t_lo_yaw, mut t_hi_yaw) = (f64::INFINITY, 0.0f64);
    let (mut t_lo_tilt, mut t_hi_tilt) = (f64::INFINITY, 0.0f64);
    for j in 1..t.len() {
        clearance = clearance.min(r.col("plant.clearance.min")[j]);
        let (lo, hi) = (1..=M).fold((f64::INFINITY, 0.0f64), |(lo, hi), c| {
            (
                lo.min(r.col(&format!("plant.cable[{c}].tension"))[j]),
                hi.max(r.col(&format!("plant.cable[{c}].tension_peak"))[j]),
            )
        });
        if j < tilt_leg {
            (t_lo_yaw, t_hi_yaw) = (t_lo_yaw.min(lo), t_hi_yaw.max(hi));
        } else {
            (t_lo_tilt, t_hi_tilt) = (t_lo_tilt.min(lo), t_hi_tilt.max(hi));
        }
        if blocked[j] > 0.5 && j < tilt_leg {
            // The yaw axis of the stylus (mode 1: axis 3 commands the yaw rate).
            let (f, w) = (
                r.col("device.tau_rendered[3]")[j],
                r.col("device.hmn.rpy_rate[3]")[j],
            );
            if w.abs() > 1e-6 {
                opposed = opposed.min(f * w.signum());
            }
        }
    }
    let end = [rpy(1, last), rpy(2, last), rpy(3, last)];
    println!(
        "DIB blocked the yaw from {:.1} s at {:.1} deg; stylus force along the yaw command while blocked <= {opposed:.3} N; \
         squeezed from {:.1} s; yaw done at {:.1} s ({:.2} deg); opened from {:.1} s; end rpy {end:.2?} deg; \
         clearance >= {clearance:.3} m; tensions during the yaw in [{t_lo_yaw:.3}, {t_hi_yaw:.3}] N, \
         during the tilt in [{t_lo_tilt:.3}, {t_hi_tilt:.3}] N; {:.1}x real time",
        t[first_block], rpy(3, first_block), t[first_squeeze], t[tilt_leg], rpy(3, tilt_leg),
        t[first_open], summary.real_time_factor
    );
    assert!(
        rpy(3, first_block) < YAW_DEG - 1.0,
        "blocked only at {} deg",
        rpy(3, first_block)
    );
    assert!(
        opposed < -0.05,
        "the stylus was not pushed back against the yaw: {opposed} N"
    );
    assert!(
        t[first_squeeze] > t[first_block],
        "squeezed before anything blocked"
    );
    // The person judges the yaw done from the measured attitude (the plant's sensors), within the
    // waypoint's 0.3 deg of it; the truth may differ by a few tenths.
    assert!(
        (rpy(3, tilt_leg) - YAW_DEG).abs() <= 1.0,
        "the yaw leg ended at {} deg",
        rpy(3, tilt_leg)
    );
    assert!(
        t[first_open] >= t[tilt_leg],
        "opened before the yaw was done"
    );
    for (k, goal) in GOAL_DEG.iter().enumerate() {
        assert!(
            (end[k] - goal).abs() <= ACCURACY_DEG,
            "ended at {end:?} deg, not {GOAL_DEG:?}"
        );
    }
    assert_eq!(r.col("operator.goal_reached")[last], 1.0);
    assert!(
        r.col("operator.mode").iter().skip(1).all(|m| *m == 1.0),
        "the person left rotation mode"
    );
    assert_eq!(r.col("plant.contacts")[last], 0.0, "contacts");
    assert!(
        (0.1..=10.0).contains(&t_lo_yaw) && t_hi_yaw <= 10.0,
        "tensions during the yaw in [{t_lo_yaw}, {t_hi_yaw}] N"
    );
    assert!(
        (0.1..=10.0).contains(&t_lo_tilt) && t_hi_tilt <= 10.0,
        "tensions during the tilt in [{t_lo_tilt}, {t_hi_tilt}] N"
    );
    let eta = r.col("controller.cable[1].eta_des");
    assert!(
        (eta[last].to_degrees() - TILT_ELEVATION_DEG).abs() < 0.5,
        "the formation was not opened to the tilt's elevation: {} deg",
        eta[last].to_degrees()
    );
}
