//! Human inputs (Section 4.1.1): the 6-D command `x_dot_v,hmn = [p_dot_hmn; v_dot_hmn]` of the
//! input device and the elevation rate `^P eta_dot_hmn`.
//!
//! `v = (phi, theta, psi)` are roll-pitch-yaw angles with `R = Rz(psi) Ry(theta) Rx(phi)` (Z-Y-X,
//! docs/interface.md). The world angular velocity is `omega = E(v) v_dot` with
//!
//! ```text
//!   E(v) = [ cos(psi) cos(theta)  -sin(psi)  0 ]
//!          [ sin(psi) cos(theta)   cos(psi)  0 ]
//!          [ -sin(theta)           0         1 ]
//! ```
//!
//! evaluated at the payload's reference orientation (the command moves the reference). The
//! elevation rate (rad/s, in F_P) is broadcast to all cables: `^P eta_dot_hmn,i = ^P eta_dot_hmn`.

use serde::{Deserialize, Serialize};

use nalgebra::Vector3;

use crate::model::rotation::world_omega_from_rpy_rates;

/// What the operator commands at one sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HumanCommand {
    /// `p_dot_hmn` (m/s), F_W.
    pub p_dot: Vector3<f64>,
    /// `v_dot_hmn` (rad/s): roll, pitch, yaw rates.
    pub v_dot: Vector3<f64>,
    /// `^P eta_dot_hmn` (rad/s): the elevation rate of all cables, F_P.
    pub eta_dot: f64,
}

/// The human inputs as the reference generator uses them: `x_dot_hmn = [p_dot_hmn; omega_hmn]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HumanInputs {
    /// `p_dot_hmn` (m/s), F_W.
    pub p_dot: Vector3<f64>,
    /// `omega_hmn` (rad/s), F_W.
    pub omega: Vector3<f64>,
    /// `^P eta_dot_hmn` (rad/s), the same for every cable.
    pub eta_dot: f64,
}

impl HumanCommand {
    /// Converts the command at the orientation `v` (roll-pitch-yaw, rad). Non-finite entries
    /// become zero, so that a broken device cannot inject NaN into the references.
    pub fn to_inputs(&self, v: &Vector3<f64>) -> HumanInputs {
        let clean = |x: &Vector3<f64>| x.map(|c| if c.is_finite() { c } else { 0.0 });
        HumanInputs {
            p_dot: clean(&self.p_dot),
            omega: world_omega_from_rpy_rates(v, &clean(&self.v_dot)),
            eta_dot: if self.eta_dot.is_finite() {
                self.eta_dot
            } else {
                0.0
            },
        }
    }
}

/// `^P eta_dot_hmn,i = ^P eta_dot_hmn` for every cable i (the broadcast of Section 4.1.1).
pub fn broadcast_elevation_rate(eta_dot: f64, out: &mut [f64]) {
    out.iter_mut().for_each(|x| *x = eta_dot);
}
