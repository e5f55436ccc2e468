//! Parameters of the model: payload (m_P, ^C I_C, ^P c_P), quadrotors (m_i, J_i), geometry
//! (^P b_i, rho_i) and tension bounds (Eq. 22). Defaults: acts_interface::geometry (Section 5).

use serde::{Deserialize, Serialize};

use acts_interface::geometry as nominal;
use nalgebra::{Matrix3, Vector3};

/// Rigid payload (Section 3.2.1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PayloadParams {
    /// m_P (kg).
    pub mass: f64,
    /// ^C I_C: inertia about the centre of mass, axes of F_P (kg m^2).
    pub inertia_c: Matrix3<f64>,
    /// ^P c_P: origin of F_P -> centre of mass, in F_P (m).
    pub c_p: Vector3<f64>,
}

/// One quadrotor (Section 3.2.2); the controller uses the same values for all.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct QuadParams {
    /// m_i (kg).
    pub mass: f64,
    /// diag(J_i) in the NWU body frame (kg m^2).
    pub inertia: Vector3<f64>,
}

/// The whole system for m cables.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SystemParams {
    pub payload: PayloadParams,
    pub quad: QuadParams,
    /// ^P b_i (m), one per cable.
    pub b: Vec<Vector3<f64>>,
    /// rho_i (m), one per cable.
    pub rho: Vec<f64>,
    /// t_min, t_max (N), Eq. 22.
    pub t_min: f64,
    pub t_max: f64,
    /// g (m/s^2).
    pub g: f64,
}

impl PayloadParams {
    pub fn nominal() -> Self {
        PayloadParams {
            mass: nominal::PAYLOAD_MASS,
            inertia_c: Matrix3::from_diagonal(&Vector3::from(nominal::payload_inertia())),
            c_p: Vector3::zeros(),
        }
    }
}

impl QuadParams {
    pub fn nominal() -> Self {
        QuadParams {
            mass: nominal::QUAD_MASS,
            inertia: Vector3::from(nominal::QUAD_INERTIA_CONTROLLER),
        }
    }
}

impl SystemParams {
    /// The nominal system of docs/interface.md with m cables.
    pub fn nominal(m: usize) -> Self {
        SystemParams {
            payload: PayloadParams::nominal(),
            quad: QuadParams::nominal(),
            b: (0..m)
                .map(|i| Vector3::from(nominal::attachment_point(i, m)))
                .collect(),
            rho: vec![nominal::CABLE_LENGTH; m],
            t_min: nominal::TENSION_MIN,
            t_max: nominal::TENSION_MAX,
            g: nominal::GRAVITY,
        }
    }

    /// Number of cables m.
    pub fn m(&self) -> usize {
        self.b.len()
    }
}
