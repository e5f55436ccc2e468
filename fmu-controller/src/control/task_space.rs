//! Task-space controller, Section 4.3.1, Eq. 35 (closed-loop inverse dynamics):
//!
//!   f_r = B_P z_ddot + C_P x_dot - g_P
//!   z_ddot = x_ddot_ref + K_1 (x_dot_ref - x_dot) + K_2 (x_v,ref - x_v)
//!
//! with K_1, K_2 diagonal and positive. The pose error x_v,ref - x_v is [p_ref - p; e_R], where the
//! attitude error e_R = log(W R_ref W R_P^T) is the world-frame rotation vector: to first order it is
//! the roll-pitch-yaw difference mapped into F_W (where omega and omega_dot live), without the
//! gimbal singularity or angle wrapping of a raw Euler-angle difference. Units: f_r in N and N m
//! (moment about the origin of F_P), F_W.

use serde::{Deserialize, Serialize};

use nalgebra::{Matrix3, Vector3, Vector6};

use crate::model::rotation::attitude_error;
use crate::model::PayloadParams;

/// Diagonal gains of Eq. 35: k1 on the velocity error (1/s), k2 on the pose error (1/s^2);
/// components 0-2 translation, 3-5 rotation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TaskSpaceGains {
    pub k1: Vector6<f64>,
    pub k2: Vector6<f64>,
}

impl Default for TaskSpaceGains {
    /// Critically damped on every axis: translation at 2 rad/s, slower than the quadrotors'
    /// position loops (4 rad/s) that realise the anchor references; attitude at 8 rad/s (still
    /// below their 20 rad/s attitude loops), because the paper's 0.3 deg of attitude accuracy needs
    /// it: at 2 rad/s the narrow passage's walls, deforming the formation while the DIB stops the
    /// payload, pitch it by 0.8 deg (0.29 deg at 8 rad/s). Measured stable in every run of the
    /// test suite (both experiments, D1-D4 with both cable models, the third-party plant).
    fn default() -> Self {
        TaskSpaceGains {
            k1: Vector6::new(4.0, 4.0, 4.0, 16.0, 16.0, 16.0),
            k2: Vector6::new(4.0, 4.0, 4.0, 64.0, 64.0, 64.0),
        }
    }
}

/// The payload reference (x_v,ref, x_dot_ref, x_ddot_ref) from the trajectory generator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PayloadReference {
    /// p_ref (m), F_W.
    pub p: Vector3<f64>,
    /// W R_P,ref.
    pub r: Matrix3<f64>,
    /// [p_dot_ref; omega_ref] (m/s, rad/s), F_W.
    pub x_dot: Vector6<f64>,
    /// [p_ddot_ref; omega_dot_ref] (m/s^2, rad/s^2), F_W.
    pub x_ddot: Vector6<f64>,
}

/// The measured payload state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PayloadState {
    /// p (m), F_W.
    pub p: Vector3<f64>,
    /// W R_P.
    pub r: Matrix3<f64>,
    /// [p_dot; omega] (m/s, rad/s), F_W.
    pub x_dot: Vector6<f64>,
}

impl PayloadReference {
    /// A payload held at rest at the given pose.
    pub fn hold(p: Vector3<f64>, r: Matrix3<f64>) -> Self {
        PayloadReference {
            p,
            r,
            x_dot: Vector6::zeros(),
            x_ddot: Vector6::zeros(),
        }
    }
}

/// Eq. 35 with its parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskSpaceController {
    pub payload: PayloadParams,
    pub gains: TaskSpaceGains,
    /// g (m/s^2).
    pub g: f64,
}

impl TaskSpaceController {
    /// The pose error x_v,ref - x_v as [p_ref - p; e_R] (m, rad), F_W.
    pub fn pose_error(reference: &PayloadReference, state: &PayloadState) -> Vector6<f64> {
        let e_p = reference.p - state.p;
        let e_r = attitude_error(&reference.r, &state.r);
        Vector6::new(e_p.x, e_p.y, e_p.z, e_r.x, e_r.y, e_r.z)
    }

    /// z_ddot of Eq. 35 (m/s^2, rad/s^2).
    pub fn z_ddot(&self, reference: &PayloadReference, state: &PayloadState) -> Vector6<f64> {
        let e_v = reference.x_dot - state.x_dot;
        reference.x_ddot
            + self.gains.k1.component_mul(&e_v)
            + self
                .gains
                .k2
                .component_mul(&Self::pose_error(reference, state))
    }

    /// f_r of Eq. 35: the wrench the cables must apply to the payload (N, N m), F_W.
    pub fn wrench(&self, reference: &PayloadReference, state: &PayloadState) -> Vector6<f64> {
        let z_ddot = self.z_ddot(reference, state);
        self.payload.inertia_matrix(&state.r) * z_ddot
            + self.payload.coriolis(&state.r, &state.x_dot)
            - self.payload.gravity(&state.r, self.g)
    }
}
