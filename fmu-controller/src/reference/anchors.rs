//! Anchor (UAV) references from the payload reference and N_ref with constant cable lengths rho_i
//! (Assumption 2), cable by cable, F_W:
//!
//! ```text
//!   chi_ref,i      = p + b_i + n_i rho_i                                             (Eq. 2)
//!   chi_dot_ref,i  = p_dot + omega x b_i + n_dot_i rho_i                             (Eq. 4)
//!   chi_ddot_ref,i = p_ddot + omega_dot x b_i + omega x (omega x b_i) + n_ddot_i rho_i (Eq. 5)
//! ```
//!
//! with b_i = W R_P,ref ^P b_i; xi_dot, xi_ddot are the velocity and acceleration of B_i.

use serde::{Deserialize, Serialize};

use nalgebra::Vector3;

use super::internal_motion::CableReference;
use super::payload_trajectory::PayloadReference;
use crate::model::kinematics::{anchor_acceleration, anchor_position, anchor_velocity};

/// a_ref,i and its two derivatives (m, m/s, m/s^2), F_W.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AnchorReference {
    pub chi: Vector3<f64>,
    pub chi_dot: Vector3<f64>,
    pub chi_ddot: Vector3<f64>,
}

/// Eq. 2, 4, 5 for one cable: `b_p` = ^P b_i (m), `rho` (m), `cable` the N_ref sample.
pub fn anchor_reference(
    x: &PayloadReference,
    b_p: &Vector3<f64>,
    rho: f64,
    cable: &CableReference,
) -> AnchorReference {
    let b = x.r * b_p;
    let (x_dot, x_ddot) = (x.x_dot(), x.x_ddot());
    AnchorReference {
        chi: anchor_position(&x.p, &b, &cable.n, rho),
        chi_dot: anchor_velocity(&b, &x_dot, &cable.n_dot, rho),
        chi_ddot: anchor_acceleration(&b, &x_dot, &x_ddot, &cable.n_ddot, rho),
    }
}

/// Eq. 2, 4, 5 for all cables into `out` (as many as the shortest of the slices).
pub fn anchors_into(
    x: &PayloadReference,
    b_p: &[Vector3<f64>],
    rho: &[f64],
    cables: &[CableReference],
    out: &mut [AnchorReference],
) {
    for (((o, b), r), c) in out.iter_mut().zip(b_p).zip(rho).zip(cables) {
        *o = anchor_reference(x, b, *r, c);
    }
}
