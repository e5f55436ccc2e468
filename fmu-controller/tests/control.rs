//! Closed-loop controllers (Eq. 35, 43-44) and the haptic controller (Eq. 47), hand-computed cases.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use fmu_controller::control::*;
use fmu_controller::haptic::HapticController;
use fmu_controller::model::rotation::{rotation_from_rpy, rpy_from_rotation};
use fmu_controller::model::{PayloadParams, QuadParams};
use nalgebra::{Matrix3, Vector3, Vector6};

const G: f64 = 9.81;

fn task_space() -> TaskSpaceController {
    TaskSpaceController {
        payload: PayloadParams::nominal(),
        gains: TaskSpaceGains::default(),
        g: G,
    }
}

fn at_rest(p: Vector3<f64>, r: Matrix3<f64>) -> PayloadState {
    PayloadState {
        p,
        r,
        x_dot: Vector6::zeros(),
    }
}

#[test]
fn task_space_at_reference_carries_the_weight() {
    let c = task_space();
    let p = Vector3::new(1.0, 2.0, 3.0);
    let f = c.wrench(
        &PayloadReference::hold(p, Matrix3::identity()),
        &at_rest(p, Matrix3::identity()),
    );
    assert!((f - Vector6::new(0.0, 0.0, 1.5 * G, 0.0, 0.0, 0.0)).norm() < 1e-12);
}

#[test]
fn task_space_errors_and_feedforward() {
    let c = task_space();
    let i3 = Matrix3::identity();
    let p = Vector3::zeros();
    // Position error 0.1 m along x: m K2 e_p.
    let f = c.wrench(
        &PayloadReference::hold(Vector3::new(0.1, 0.0, 0.0), i3),
        &at_rest(p, i3),
    );
    assert!((f[0] - 1.5 * 4.0 * 0.1).abs() < 1e-12);
    // Yaw error 0.1 rad: J_zz K2 0.1 about z, with the yaw axis's own gain.
    let r_ref = rotation_from_rpy(&Vector3::new(0.0, 0.0, 0.1));
    let f = c.wrench(&PayloadReference::hold(p, r_ref), &at_rest(p, i3));
    let jzz = PayloadParams::nominal().inertia_c[(2, 2)];
    let k2_yaw = c.gains.k2[5];
    assert_eq!(
        k2_yaw, 64.0,
        "the attitude's default gain (8 rad/s, critically damped)"
    );
    assert!((f[5] - jzz * k2_yaw * 0.1).abs() < 1e-12 && f[3].abs() < 1e-12);
    // Velocity error and acceleration feedforward.
    let mut r = PayloadReference::hold(p, i3);
    r.x_dot[1] = 0.5;
    r.x_ddot[1] = 0.2;
    let f = c.wrench(&r, &at_rest(p, i3));
    assert!((f[1] - 1.5 * (0.2 + 4.0 * 0.5)).abs() < 1e-12);
}

fn joint_space() -> JointSpaceController {
    JointSpaceController {
        quad: QuadParams::nominal(),
        gains: JointSpaceGains::default(),
        g: G,
    }
}

fn hover_state(a: Vector3<f64>, r: Matrix3<f64>) -> UavState {
    UavState {
        a,
        a_dot: Vector3::zeros(),
        r,
        omega_b: Vector3::zeros(),
    }
}

fn reference(a: Vector3<f64>, yaw: f64) -> UavReference {
    UavReference {
        a,
        a_dot: Vector3::zeros(),
        a_ddot: Vector3::zeros(),
        yaw,
    }
}

#[test]
fn joint_space_hover_balances_weight_and_tension() {
    let c = joint_space();
    let a = Vector3::new(0.5, 0.2, 3.0);
    let n = Vector3::new(0.5, -0.3, 0.8).normalize();
    let t_r = 2.5;
    let yaw = 0.4;
    // First: where the controller wants the quadrotor to point.
    let first = c.command(
        &reference(a, yaw),
        &hover_state(a, rotation_from_rpy(&Vector3::new(0.0, 0.0, yaw))),
        &n,
        t_r,
    );
    // At that attitude with zero error: thrust balances m g e3 + n t_r, no torque.
    let r = rotation_from_rpy(&first.rpy_ref);
    let cmd = c.command(&reference(a, yaw), &hover_state(a, r), &n, t_r);
    let f = Vector3::z() * c.quad.mass * G + n * t_r;
    assert!(
        (cmd.thrust - f.norm()).abs() < 1e-9,
        "{} vs {}",
        cmd.thrust,
        f.norm()
    );
    assert!(cmd.torque.norm() < 1e-9, "{}", cmd.torque);
    // Eq. 23 with this thrust and the cable tension: no acceleration.
    assert!(
        c.quad
            .linear_acceleration(&r, cmd.thrust, &n, t_r, G)
            .norm()
            < 1e-9
    );
    assert!((rpy_from_rotation(&r).z - yaw).abs() < 1e-12);

    // Vertical cable, level quadrotor: thrust m g + t, level reference.
    let cmd = c.command(
        &reference(a, 0.0),
        &hover_state(a, Matrix3::identity()),
        &Vector3::z(),
        t_r,
    );
    assert!((cmd.thrust - (c.quad.mass * G + t_r)).abs() < 1e-12);
    assert!(cmd.rpy_ref.norm() < 1e-12 && cmd.torque.norm() < 1e-12);
}

#[test]
fn joint_space_signs() {
    let c = joint_space();
    let a = Vector3::new(0.0, 0.0, 2.0);
    let level = Matrix3::identity();
    // Reference ahead in +x (NWU: forward): pitch down the nose, positive theta about +y.
    let cmd = c.command(
        &reference(a + Vector3::x() * 0.5, 0.0),
        &hover_state(a, level),
        &Vector3::z(),
        0.0,
    );
    assert!(cmd.rpy_ref.y > 0.0 && cmd.rpy_ref.x.abs() < 1e-12);
    // Reference to the left (+y): roll negative (right side up), since R e3 y = -sin(phi) at yaw 0.
    let cmd = c.command(
        &reference(a + Vector3::y() * 0.5, 0.0),
        &hover_state(a, level),
        &Vector3::z(),
        0.0,
    );
    assert!(cmd.rpy_ref.x < 0.0);
    // Roll error of +0.1 rad: positive torque about body x, J_x k_p 0.1.
    let state = hover_state(a, level);
    let zeta = c.attitude_loop(&Vector3::new(0.1, 0.0, 0.0), &state);
    assert!((zeta.x - c.quad.inertia.x * c.gains.kp * 0.1).abs() < 1e-12);
    // Yaw error across +-pi is wrapped: -179 deg actual, +179 deg desired -> -2 deg error.
    let r = rotation_from_rpy(&Vector3::new(0.0, 0.0, (-179f64).to_radians()));
    let zeta = c.attitude_loop(
        &Vector3::new(0.0, 0.0, 179f64.to_radians()),
        &hover_state(a, r),
    );
    assert!((zeta.z - c.quad.inertia.z * c.gains.kp * (-2f64).to_radians()).abs() < 1e-9);
    // Body rates are damped.
    let mut spinning = hover_state(a, level);
    spinning.omega_b = Vector3::new(0.0, 1.0, 0.0);
    let zeta = c.attitude_loop(&Vector3::zeros(), &spinning);
    assert!((zeta.y + c.quad.inertia.y * c.gains.kd).abs() < 1e-12);
    // Tilt limit.
    let cmd = c.command(
        &reference(a + Vector3::x() * 100.0, 0.0),
        &hover_state(a, level),
        &Vector3::z(),
        0.0,
    );
    assert!(cmd.rpy_ref.y <= c.gains.max_tilt + 1e-12);
}

#[test]
fn haptic_eq_47() {
    let h = HapticController { k1: 0.5, k2: 3.0 };
    let q_dot = Vector6::new(0.1, 0.0, 0.0, 0.0, 0.0, -0.2);
    let cmd = Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.3);
    let exec = Vector6::new(0.4, 0.0, 0.1, 0.0, 0.0, 0.3);
    let tau = h.wrench(&q_dot, &cmd, &exec);
    assert!((tau - Vector6::new(-0.05 - 3.0 * 0.6, 0.0, 0.3, 0.0, 0.0, 0.1)).norm() < 1e-12);
    // Perfect tracking and a still device: no force.
    assert_eq!(h.wrench(&Vector6::zeros(), &cmd, &cmd), Vector6::zeros());
}
