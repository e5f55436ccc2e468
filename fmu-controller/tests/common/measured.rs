//! A measured system for driving the shared controller without a plant: the formation at rest,
//! and a system that follows the controller's own references with small errors, so that every
//! period solves a feasible, non-trivial problem. Benches include this file by path.
#![allow(dead_code)]

use acts_interface::Geometry;
use fmu_controller::shared::{Measured, SharedController};
use nalgebra::{Rotation3, Vector3};

/// The nominal formation of `m` quadrotors at rest with the payload at `p` (m, F_W), yawed by
/// `yaw` (rad).
pub fn at_rest(m: usize, p: Vector3<f64>, yaw: f64) -> Measured {
    let mut measured = Measured::at_rest(m);
    let r = Rotation3::from_euler_angles(0.0, 0.0, yaw).into_inner();
    measured.payload.p = p;
    measured.payload.r = r;
    let anchors = Geometry::nominal(m).anchors_in_payload_frame();
    for (quad, a) in measured.quads.iter_mut().zip(anchors) {
        quad.a = p + r * Vector3::from(a);
    }
    measured
}

/// What a system that follows `c`'s references at `t` (s) measures, in F_W: the payload about
/// 2 cm off its reference position (the offset wobbling by 1 % at 7 rad/s), turned from its
/// reference attitude by roll 0.01, pitch -0.01, yaw 0.02 rad, at 90 % of its reference twist;
/// quadrotor i within 1 cm of its anchor reference, at the reference anchor velocity, at roll
/// 0.05 e, pitch -0.1 rad and the reference yaw (e = 0.01 sin(i + t)). The quadrotors' body
/// rates are left as they are.
pub fn follow(measured: &mut Measured, c: &SharedController, t: f64) {
    let reference = &c.references;
    let wobble = 0.01 * (7.0 * t).sin();
    measured.payload.p = reference.payload.p + Vector3::new(0.02, -0.01, 0.01) * (1.0 + wobble);
    measured.payload.r =
        Rotation3::from_euler_angles(0.01, -0.01, 0.02).into_inner() * reference.payload.r;
    measured.payload.x_dot = reference.payload.x_dot * 0.9;
    for (i, (quad, cable)) in measured.quads.iter_mut().zip(&reference.cables).enumerate() {
        let e = 0.01 * (i as f64 + t).sin();
        quad.a = cable.uav.a + Vector3::new(e, -e, 0.5 * e);
        quad.a_dot = cable.uav.a_dot;
        quad.r = Rotation3::from_euler_angles(0.05 * e, -0.1, cable.uav.yaw).into_inner();
    }
}
