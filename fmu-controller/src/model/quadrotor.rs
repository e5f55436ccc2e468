//! Quadrotor model (Section 3.2.2, Eq. 23-25), north-west-up body frame F_Qi with the thrust along
//! +z of F_Qi and the anchor at the centre of mass (Assumption 1).

use nalgebra::{Matrix3, Vector3};

use super::params::QuadParams;

impl QuadParams {
    /// Eq. 23: a_ddot_i = -g e3 + (tau_i W R_Qi e3 - n_i t_i) / m_i, all in F_W.
    pub fn linear_acceleration(
        &self,
        r: &Matrix3<f64>,
        thrust: f64,
        n: &Vector3<f64>,
        tension: f64,
        g: f64,
    ) -> Vector3<f64> {
        let e3 = Vector3::z();
        (r * e3 * thrust - n * tension) / self.mass - e3 * g
    }

    /// Eq. 24: J_i omega_dot = -omega x J_i omega + zeta_i, body frame; returns omega_dot (rad/s^2).
    pub fn angular_acceleration(
        &self,
        omega_b: &Vector3<f64>,
        zeta: &Vector3<f64>,
    ) -> Vector3<f64> {
        let j = self.inertia;
        let rhs = zeta - omega_b.cross(&j.component_mul(omega_b));
        rhs.component_div(&j)
    }
}

/// Eq. 25: the projectors pi_R = n n^T (along the cable) and pi_K = I - n n^T (orthogonal to it).
/// Only pi_R m_i a_ddot_i feels the cable tension.
pub fn cable_projectors(n: &Vector3<f64>) -> (Matrix3<f64>, Matrix3<f64>) {
    let pi_r = n * n.transpose();
    (pi_r, Matrix3::identity() - pi_r)
}
