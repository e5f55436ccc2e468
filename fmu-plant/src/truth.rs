//! The noise-free state of each body, in the output conventions, and its measured (noisy) copy.

use rapier3d_f64::prelude::*;

use crate::math::{arr3, quat_from_rpy, quat_wxyz, rpy};
use crate::sensors::{Gaussian, NoiseConfig};

/// One rigid body's pose and twist.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyState {
    /// Position of the body frame's origin in F_W, m.
    pub p: [f64; 3],
    /// Orientation (w, x, y, z), body to F_W.
    pub q: [f64; 4],
    /// Roll-pitch-yaw (phi, theta, psi), rad.
    pub rpy: [f64; 3],
    /// Linear velocity in F_W, m/s.
    pub v: [f64; 3],
    /// Angular velocity in F_W, rad/s.
    pub omega: [f64; 3],
    /// Angular velocity in the body frame (body rates), rad/s.
    pub omega_body: [f64; 3],
}

impl BodyState {
    pub fn of(b: &RigidBody) -> Self {
        let r = *b.rotation();
        let w = b.angvel();
        BodyState {
            p: arr3(b.translation()),
            q: quat_wxyz(&r),
            rpy: rpy(&r),
            v: arr3(b.linvel()),
            omega: arr3(w),
            omega_body: arr3(r.inverse() * w),
        }
    }

    /// The measurement: truth plus `noise`; the quaternion is rebuilt from the noisy angles.
    pub fn measured(&self, noise: &BodyNoise) -> Self {
        let add = |a: [f64; 3], d: [f64; 3]| [a[0] + d[0], a[1] + d[1], a[2] + d[2]];
        let angles = add(self.rpy, noise.angle);
        BodyState {
            p: add(self.p, noise.position),
            q: quat_wxyz(&quat_from_rpy(angles)),
            rpy: angles,
            v: add(self.v, noise.velocity),
            omega: add(self.omega, noise.angular_velocity),
            omega_body: add(self.omega_body, noise.angular_velocity),
        }
    }
}

/// One body's noise sample, held over a communication step.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BodyNoise {
    pub position: [f64; 3],
    pub angle: [f64; 3],
    pub velocity: [f64; 3],
    pub angular_velocity: [f64; 3],
}

impl BodyNoise {
    pub fn sample(g: &mut Gaussian, cfg: &NoiseConfig) -> Self {
        BodyNoise {
            position: g.vec3(cfg.position),
            angle: g.vec3(cfg.angle),
            velocity: g.vec3(cfg.velocity),
            angular_velocity: g.vec3(cfg.angular_velocity),
        }
    }
}
