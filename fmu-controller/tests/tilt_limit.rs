//! Appendix A's roll/pitch saturation of the rotational reference (input_shaper::tilt_limit) as
//! the payload trajectory generator runs it: the limits hold at every sample over random rotation
//! commands, a roll or pitch command stops at the limit (and only there), yaw goes on meanwhile, and
//! far from the limits the reference is Eq. 48's unchanged.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use common::random::Rng;
use fmu_controller::input_shaper::TiltParams;
use fmu_controller::model::rotation::{rpy_from_rotation, world_omega_from_rpy_rates};
use fmu_controller::reference::{PayloadTrajectory, PayloadTrajectoryParams};
use nalgebra::{Matrix3, Vector3};

fn params(phi_max_deg: f64, theta_max_deg: f64) -> PayloadTrajectoryParams {
    PayloadTrajectoryParams {
        tilt: TiltParams {
            phi_max: phi_max_deg.to_radians(),
            theta_max: theta_max_deg.to_radians(),
        },
        ..PayloadTrajectoryParams::default()
    }
}

fn trajectory(p: PayloadTrajectoryParams) -> PayloadTrajectory {
    PayloadTrajectory::new(p, Vector3::zeros(), Matrix3::identity()).unwrap()
}

/// Runs `seconds` of the operator's roll-pitch-yaw rate `rate(t)` (rad/s), converted to omega at
/// the reference attitude as the controller does; returns (t, rpy) per sample and the largest
/// ||omega_ref|| / V and ||omega_dot_ref|| / A.
fn run(
    traj: &mut PayloadTrajectory,
    p: &PayloadTrajectoryParams,
    seconds: f64,
    mut rate: impl FnMut(f64) -> Vector3<f64>,
) -> (Vec<(f64, Vector3<f64>)>, f64, f64) {
    let t_s = p.rotation.t_s;
    let (mut v_ratio, mut a_ratio) = (0.0_f64, 0.0_f64);
    let mut out = Vec::new();
    let steps = (seconds / t_s).round() as usize;
    for k in 0..steps {
        let t = k as f64 * t_s;
        let omega = world_omega_from_rpy_rates(&rpy_from_rotation(traj.attitude()), &rate(t));
        let x = traj.sample(&Vector3::zeros(), &omega);
        v_ratio = v_ratio.max(x.omega.norm() / p.rotation.v_max);
        a_ratio = a_ratio.max(x.omega_dot.norm() / p.rotation.a_max);
        out.push((t, x.rpy));
    }
    (out, v_ratio, a_ratio)
}

#[test]
fn a_roll_command_stops_at_phi_max_and_yaw_goes_on() {
    let p = params(15.0, 15.0);
    let mut traj = trajectory(p);
    let limit = 15f64.to_radians();
    // Roll at 0.2 rad/s for 3 s (0.6 rad if unlimited), yaw at 0.1 rad/s throughout, then roll back.
    let (rpy, v_ratio, a_ratio) = run(&mut traj, &p, 8.0, |t| {
        let roll = if t < 3.0 {
            0.2
        } else if t >= 5.0 {
            -0.2
        } else {
            0.0
        };
        Vector3::new(roll, 0.0, 0.1)
    });
    let peak = rpy.iter().map(|(_, v)| v.x).fold(f64::MIN, f64::max);
    println!(
        "roll peak {:.6} deg (limit 15), |omega|/V <= {v_ratio:.3}, |omega_dot|/A <= {a_ratio:.3}",
        peak.to_degrees()
    );
    assert!(peak <= limit + 1e-6, "roll {peak} rad beyond {limit}");
    assert!(peak >= limit - 1e-6, "roll stopped short: {peak} rad");
    // Held at the limit while the command pushes (t in [2.5, 3]) and yaw goes on.
    let at = |t: f64| rpy.iter().find(|(s, _)| *s >= t).unwrap().1;
    assert!((at(2.9).x - limit).abs() < 1e-6);
    assert!(at(2.9).z > at(2.0).z + 0.08, "yaw stopped with the roll");
    // Released by the opposite command: the roll comes back below zero by the end.
    assert!(at(7.9).x < 0.0);
    assert!(rpy
        .iter()
        .all(|(_, v)| v.x.abs() <= limit + 1e-6 && v.y.abs() <= limit + 1e-6));
}

#[test]
fn without_the_limit_the_same_command_overshoots() {
    // The check above can fail: with phi_max = 180 deg the roll passes 15 deg.
    let p = params(180.0, 15.0);
    let mut traj = trajectory(p);
    let (rpy, _, _) = run(&mut traj, &p, 4.0, |t| {
        Vector3::new(if t < 3.0 { 0.2 } else { 0.0 }, 0.0, 0.1)
    });
    let peak = rpy.iter().map(|(_, v)| v.x).fold(f64::MIN, f64::max);
    assert!(peak > 0.5, "roll peak {peak} rad");
}

/// With both angles at their limits at once the SO(3) integration passes a limit by about 1e-5 rad
/// (seed 0x7117 run 1, before the projection); `tilt_limit::project` clamps it back, so the limits
/// hold to round-off.
#[test]
fn roll_and_pitch_stay_within_their_limits_over_random_commands() {
    let mut rng = Rng(0x7117);
    let (mut v_worst, mut a_worst, mut engaged) = (0.0_f64, 0.0_f64, 0usize);
    let mut overshoot = 0.0_f64;
    for run_k in 0..24 {
        let (phi, theta) = (rng.uniform(5.0, 30.0), rng.uniform(5.0, 30.0));
        let p = params(phi, theta);
        let mut traj = trajectory(p);
        let (mut value, mut left) = (Vector3::zeros(), 0.0);
        let t_s = p.rotation.t_s;
        let (rpy, v_ratio, a_ratio) = run(&mut traj, &p, 20.0, |_| {
            if left <= 0.0 {
                left = rng.uniform(0.05, 3.0);
                value = rng.unit_vector() * rng.uniform(0.0, 3.0) * p.rotation.v_max;
            }
            left -= t_s;
            value
        });
        v_worst = v_worst.max(v_ratio);
        a_worst = a_worst.max(a_ratio);
        let (lp, lt) = (phi.to_radians(), theta.to_radians());
        for (t, v) in &rpy {
            overshoot = overshoot.max(v.x.abs() - lp).max(v.y.abs() - lt);
            // Round-off of the rpy <-> matrix conversions only.
            assert!(
                v.x.abs() <= lp + 1e-12 && v.y.abs() <= lt + 1e-12,
                "run {run_k}, t = {t}: rpy {v:?} beyond ({lp}, {lt})"
            );
        }
        if rpy
            .iter()
            .any(|(_, v)| v.x.abs() > lp - 1e-3 || v.y.abs() > lt - 1e-3)
        {
            engaged += 1;
        }
    }
    println!(
        "24 runs, {engaged} reached a limit: largest overshoot {overshoot:.2e} rad, |omega_ref|/V <= {v_worst:.4}, |omega_dot_ref|/A <= {a_worst:.4}"
    );
    assert!(
        engaged >= 12,
        "the random commands rarely reach a limit ({engaged})"
    );
    // The limit has priority over Eq. 48's A: roll and pitch may each brake at A while yaw keeps
    // its Eq. 48 acceleration (up to A), mixed by E(v) and its E_dot v_dot term: sqrt(3) A and a
    // little more (measured 1.78 A over these runs); 2 A would mean the rule braked harder than A
    // on an angle.
    assert!(a_worst <= 2.0, "|omega_dot_ref| = {a_worst} A");
    // omega_ref integrates the limited acceleration held over a sample: the rule, written for the
    // angles' rates, keeps |omega_ref| within V to O(T^2) (measured 3.5e-6 V over these runs).
    assert!(v_worst <= 1.0 + 1e-5, "|omega_ref| = {v_worst} V");
}

#[test]
fn far_from_the_limits_the_reference_is_eq_48s() {
    let (p, q) = (params(15.0, 15.0), params(180.0, 85.0));
    let (mut a, mut b) = (trajectory(p), trajectory(q));
    for k in 0..5000 {
        let t = k as f64 * p.rotation.t_s;
        let w = Vector3::new(0.05 * t.sin(), 0.04 * (0.7 * t).cos(), 0.2);
        let (x, y) = (
            a.sample(&Vector3::zeros(), &w),
            b.sample(&Vector3::zeros(), &w),
        );
        assert!(x.rpy.x.abs() < 0.2 && x.rpy.y.abs() < 0.2);
        assert_eq!(x, y, "k = {k}");
        assert!(!a.tilt_activity().any());
    }
}

#[test]
fn refuses_bad_limits() {
    let p = params(15.0, 89.0);
    assert!(PayloadTrajectory::new(p, Vector3::zeros(), Matrix3::identity()).is_err());
}
