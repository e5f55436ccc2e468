//! Joint-space controller of one quadrotor, Section 4.3.2 (the near-hover controller of [26]).
//!
//! Outer loop, Eq. 43: y_ddot = a_ddot_ref + k_1 (a_dot_ref - a_dot) + k_2 (a_ref - a), and the force
//! the rotors must produce follows from Eq. 23 with the reference tension t_r,i:
//!
//!   f_i = tau_i W R_Qi e3 = m_i (y_ddot + g e3) + n_i t_r,i.
//!
//! The thrust is tau_i = [f_i]_3 / (cos phi_i cos theta_i) (measured roll, pitch), as in Eq. 43. The
//! desired roll and pitch put e3 of F_Qi along f_i for the desired yaw psi_r: with
//! u = Rz(-psi_r) f_i / |f_i| = (sin theta cos phi, -sin phi, cos theta cos phi),
//! phi_r = asin(-u_y), theta_r = atan2(u_x, u_z). Linearised, this is Eq. 43's
//! [sin theta_r; sin phi_r] = (m T / tau_i)(...) (the printed signs follow another convention; this
//! form is derived for NWU and R = Rz Ry Rx). Tilt is limited to `max_tilt`.
//!
//! Inner loop, Eq. 44: zeta_i = J_i (-k_d ^Q omega + k_p E^{-1}(v) (v_r - v)), yaw error wrapped.

use serde::{Deserialize, Serialize};

use nalgebra::{Matrix3, Vector3};

use crate::model::rotation::{e_inverse_from, rpy_from_rotation, wrap_angle};
use crate::model::QuadParams;

/// Gains of Eq. 43-44.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointSpaceGains {
    /// k_1 on the velocity error (1/s).
    pub k1: f64,
    /// k_2 on the position error (1/s^2).
    pub k2: f64,
    /// k_p on the attitude error (1/s^2).
    pub kp: f64,
    /// k_d on the body rates (1/s).
    pub kd: f64,
    /// Largest commanded roll or pitch (rad).
    pub max_tilt: f64,
}

impl Default for JointSpaceGains {
    /// Position loop critically damped at 4 rad/s; attitude loop critically damped at 20 rad/s.
    fn default() -> Self {
        JointSpaceGains {
            k1: 8.0,
            k2: 16.0,
            kp: 400.0,
            kd: 40.0,
            max_tilt: 45f64.to_radians(),
        }
    }
}

/// The anchor reference (a_i,ref and derivatives, Eq. 2, 4, 5) and yaw reference of one quadrotor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UavReference {
    pub a: Vector3<f64>,
    pub a_dot: Vector3<f64>,
    pub a_ddot: Vector3<f64>,
    /// psi_r (rad).
    pub yaw: f64,
}

/// Measured state of one quadrotor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UavState {
    /// a_i (m), F_W.
    pub a: Vector3<f64>,
    /// a_dot_i (m/s), F_W.
    pub a_dot: Vector3<f64>,
    /// W R_Qi.
    pub r: Matrix3<f64>,
    /// ^Qi omega_Qi (rad/s), body frame.
    pub omega_b: Vector3<f64>,
}

/// Output of one joint-space controller.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct UavCommand {
    /// tau_i (N), >= 0.
    pub thrust: f64,
    /// zeta_i (N m), body frame.
    pub torque: Vector3<f64>,
    /// v_i,r = (phi_r, theta_r, psi_r) (rad).
    pub rpy_ref: Vector3<f64>,
}

/// The measured roll-pitch-yaw v = (phi, theta, psi) of one quadrotor (rad) with the sines and
/// cosines of phi and theta that Eq. 43 (thrust) and Eq. 44 (E^{-1}(v)) read.
struct MeasuredAttitude {
    v: Vector3<f64>,
    sin_phi: f64,
    cos_phi: f64,
    sin_theta: f64,
    cos_theta: f64,
}

impl MeasuredAttitude {
    fn of(state: &UavState) -> Self {
        let v = rpy_from_rotation(&state.r);
        let (sin_phi, cos_phi) = v.x.sin_cos();
        let (sin_theta, cos_theta) = v.y.sin_cos();
        MeasuredAttitude {
            v,
            sin_phi,
            cos_phi,
            sin_theta,
            cos_theta,
        }
    }

    /// E^{-1}(v) of Eq. 44 from the sines held here.
    fn e_inverse(&self) -> Matrix3<f64> {
        e_inverse_from(
            (self.sin_phi, self.cos_phi),
            (self.sin_theta, self.cos_theta),
        )
    }
}

/// Eq. 43-44 for one quadrotor.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpaceController {
    pub quad: QuadParams,
    pub gains: JointSpaceGains,
    /// g (m/s^2).
    pub g: f64,
}

impl JointSpaceController {
    /// f_i = m_i (y_ddot + g e3) + n_i t_r,i (N, F_W): the force the rotors must produce.
    pub fn rotor_force(
        &self,
        reference: &UavReference,
        state: &UavState,
        n: &Vector3<f64>,
        t_r: f64,
    ) -> Vector3<f64> {
        let gains = &self.gains;
        let y_ddot = reference.a_ddot
            + (reference.a_dot - state.a_dot) * gains.k1
            + (reference.a - state.a) * gains.k2;
        (y_ddot + Vector3::z() * self.g) * self.quad.mass + n * t_r
    }

    /// Eq. 43: thrust tau_i and desired roll-pitch-yaw from the rotor force f_i.
    pub fn position_loop(
        &self,
        f: &Vector3<f64>,
        state: &UavState,
        yaw_ref: f64,
    ) -> (f64, Vector3<f64>) {
        self.position_loop_at(f, &MeasuredAttitude::of(state), yaw_ref, yaw_ref.sin_cos())
    }

    /// Eq. 44: zeta_i = J_i (-k_d omega_b + k_p E^{-1}(v) (v_r - v)) (N m, body frame).
    pub fn attitude_loop(&self, rpy_ref: &Vector3<f64>, state: &UavState) -> Vector3<f64> {
        self.attitude_loop_at(rpy_ref, state, &MeasuredAttitude::of(state))
    }

    /// [`JointSpaceController::position_loop`] with the measured attitude's angles given.
    fn position_loop_at(
        &self,
        f: &Vector3<f64>,
        att: &MeasuredAttitude,
        yaw_ref: f64,
        (s, c): (f64, f64),
    ) -> (f64, Vector3<f64>) {
        // Near-vertical thrust direction assumed by [26]; the floor keeps tau bounded if tilted.
        let tilt = (att.cos_phi * att.cos_theta).max(0.5);
        let thrust = (f.z / tilt).max(0.0);
        let norm = f.norm();
        if norm < 1e-9 {
            return (thrust, Vector3::new(0.0, 0.0, yaw_ref));
        }
        let u = Vector3::new(c * f.x + s * f.y, -s * f.x + c * f.y, f.z) / norm;
        let max = self.gains.max_tilt;
        let phi_r = (-u.y).clamp(-1.0, 1.0).asin().clamp(-max, max);
        let theta_r = u.x.atan2(u.z).clamp(-max, max);
        (thrust, Vector3::new(phi_r, theta_r, yaw_ref))
    }

    /// [`JointSpaceController::attitude_loop`] with the measured attitude's angles given.
    fn attitude_loop_at(
        &self,
        rpy_ref: &Vector3<f64>,
        state: &UavState,
        att: &MeasuredAttitude,
    ) -> Vector3<f64> {
        let mut e = rpy_ref - att.v;
        e.z = wrap_angle(e.z);
        let alpha = -state.omega_b * self.gains.kd + att.e_inverse() * e * self.gains.kp;
        self.quad.inertia.component_mul(&alpha)
    }

    /// Eq. 43-44 together, with the cable direction n_i and reference tension t_r,i (N).
    pub fn command(
        &self,
        reference: &UavReference,
        state: &UavState,
        n: &Vector3<f64>,
        t_r: f64,
    ) -> UavCommand {
        self.command_at_yaw(reference, state, n, t_r, reference.yaw.sin_cos())
    }

    /// [`JointSpaceController::command`] with (sin, cos) of the yaw reference psi_r given: the
    /// formation's quadrotors share it, so the shared controller computes it once a step.
    pub fn command_at_yaw(
        &self,
        reference: &UavReference,
        state: &UavState,
        n: &Vector3<f64>,
        t_r: f64,
        yaw_sc: (f64, f64),
    ) -> UavCommand {
        let f = self.rotor_force(reference, state, n, t_r);
        // Both loops read the measured roll-pitch-yaw: its angles and their sines once.
        let att = MeasuredAttitude::of(state);
        let (thrust, rpy_ref) = self.position_loop_at(&f, &att, reference.yaw, yaw_sc);
        UavCommand {
            thrust,
            torque: self.attitude_loop_at(&rpy_ref, state, &att),
            rpy_ref,
        }
    }
}
