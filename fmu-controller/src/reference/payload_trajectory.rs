//! The payload trajectory generator (Section 4.2.3, Fig. 5): the DIB output [p_dot_DIB; omega_DIB]
//! through the input shaper (Appendix A, Eq. 48) gives x_ref, x_dot_ref, x_ddot_ref.
//!
//! Translation: one [`Tracker`] on p_dot_DIB (F_W) gives p_ref, p_dot_ref, p_ddot_ref directly.
//! Rotation: a second tracker on omega_DIB (F_W; V in rad/s, A in rad/s^2) gives omega_ref and
//! omega_dot_ref; the attitude is integrated on SO(3) over each sample with the held acceleration,
//! `R(k+1) = exp([omega_ref T + omega_dot_ref T^2/2]_x) R(k)`, and reported as W R_P and as
//! roll-pitch-yaw v_ref = (phi, theta, psi) with R = Rz(psi) Ry(theta) Rx(phi). Appendix A's roll and
//! pitch saturation ([`crate::input_shaper::tilt_limit`]) limits omega_dot_ref so that
//! |phi_ref| <= phi_max and |theta_ref| <= theta_max.

use serde::{Deserialize, Serialize};

use nalgebra::{Matrix3, UnitQuaternion, Vector3, Vector6};

use crate::input_shaper::{
    limit_tilt, project_tilt, Saturation, TiltActivity, TiltParams, Tracker, TrackingParams,
    TrackingState,
};
use crate::model::rotation::{nearest_rotation, rpy_from_rotation};

/// The two shapers' parameters (the rotation one in rad units) and the roll/pitch limits.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PayloadTrajectoryParams {
    pub translation: TrackingParams,
    pub rotation: TrackingParams,
    pub tilt: TiltParams,
}

/// x_ref, x_dot_ref, x_ddot_ref at sample k (F_W).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PayloadReference {
    /// p_ref (m), p_dot_ref (m/s), p_ddot_ref (m/s^2).
    pub p: Vector3<f64>,
    pub p_dot: Vector3<f64>,
    pub p_ddot: Vector3<f64>,
    /// W R_P,ref and its roll-pitch-yaw v_ref (rad).
    pub r: Matrix3<f64>,
    pub rpy: Vector3<f64>,
    /// omega_ref (rad/s), omega_dot_ref (rad/s^2).
    pub omega: Vector3<f64>,
    pub omega_dot: Vector3<f64>,
    /// Which limit of Eq. 48 was active in each shaper.
    pub saturation_trn: Saturation,
    pub saturation_rot: Saturation,
}

impl PayloadReference {
    /// x_dot_ref = [p_dot_ref; omega_ref].
    pub fn x_dot(&self) -> Vector6<f64> {
        stack(&self.p_dot, &self.omega)
    }

    /// x_ddot_ref = [p_ddot_ref; omega_dot_ref].
    pub fn x_ddot(&self) -> Vector6<f64> {
        stack(&self.p_ddot, &self.omega_dot)
    }
}

fn stack(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// DIB output -> x_ref (Eq. 48 twice, attitude on SO(3)).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PayloadTrajectory {
    translation: Tracker,
    rotation: Tracker,
    tilt: TiltParams,
    /// What the roll/pitch limit did at the last sample.
    tilt_activity: TiltActivity,
    /// W R_P,ref(k) as a unit quaternion (renormalised each step; cheaper and more robust than
    /// re-orthonormalising a matrix) and as the matrix reported.
    q: UnitQuaternion<f64>,
    r: Matrix3<f64>,
    t_s: f64,
}

impl PayloadTrajectory {
    /// At rest at position `p_0` (m) and attitude `r_0` (W R_P). Both shapers need the same T.
    pub fn new(
        params: PayloadTrajectoryParams,
        p_0: Vector3<f64>,
        r_0: Matrix3<f64>,
    ) -> Result<Self, String> {
        if params.translation.t_s != params.rotation.t_s {
            return Err("payload trajectory: both shapers need the same sample time".into());
        }
        params.tilt.validate()?;
        if !(r_0.iter().all(|x| x.is_finite()) && p_0.iter().all(|x| x.is_finite())) {
            return Err(format!(
                "payload trajectory: p_0 and R_0 must be finite, got {p_0} and {r_0}"
            ));
        }
        // One-off projection of r_0 onto SO(3) (it may come from measured, noisy data).
        let q = UnitQuaternion::from_rotation_matrix(&nearest_rotation(&r_0));
        Ok(PayloadTrajectory {
            translation: Tracker::new(params.translation, TrackingState::at_rest(p_0))?,
            rotation: Tracker::new(params.rotation, TrackingState::at_rest(Vector3::zeros()))?,
            tilt: params.tilt,
            tilt_activity: TiltActivity::NONE,
            q,
            r: q.to_rotation_matrix().into_inner(),
            t_s: params.translation.t_s,
        })
    }

    /// Whether a generator read back (from an FMU state) is one that `built` (made from the same
    /// parameters) could have become: the same shapers, limits and T, finite shaper states, and
    /// an attitude that is a rotation (q unit, R orthonormal with det 1, both to 1e-9). A corrupt
    /// state fails here instead of at a later sample (`f64::clamp` on crossed limits panics).
    pub fn check_restored(&self, built: &PayloadTrajectory) -> Result<(), String> {
        let same_shaper = |a: &Tracker, b: &Tracker| {
            a.params() == b.params() && Tracker::new(*a.params(), *a.state()).ok() == Some(*a)
        };
        if !(same_shaper(&self.translation, &built.translation)
            && same_shaper(&self.rotation, &built.rotation)
            && self.tilt == built.tilt
            && self.t_s == built.t_s)
        {
            return Err("payload trajectory: the state's shapers are not its parameters'".into());
        }
        let finite = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
        let states = [self.translation.state(), self.rotation.state()];
        if !states.iter().all(|s| {
            [s.filter.v_lp, s.filter.v_dot_lp, s.x_ref, s.v_ref]
                .iter()
                .all(finite)
        }) {
            return Err("payload trajectory: a shaper state is not finite".into());
        }
        let q = self.q.quaternion();
        let r_is_rotation = self.r.iter().all(|x| x.is_finite())
            && (self.r.transpose() * self.r - Matrix3::identity()).amax() <= 1e-9
            && (self.r.determinant() - 1.0).abs() <= 1e-9;
        if !(q.coords.iter().all(|x| x.is_finite())
            && (q.norm() - 1.0).abs() <= 1e-9
            && r_is_rotation)
        {
            return Err("payload trajectory: the state's attitude is not a rotation".into());
        }
        Ok(())
    }

    /// W R_P,ref of the next sample.
    pub fn attitude(&self) -> &Matrix3<f64> {
        &self.r
    }

    /// Whether the roll/pitch limit shaped the last sample.
    pub fn tilt_activity(&self) -> TiltActivity {
        self.tilt_activity
    }

    /// p_ref (m) of the next sample (it does not depend on the next command).
    pub fn position(&self) -> Vector3<f64> {
        self.translation.state().x_ref
    }

    /// Computes sample k with the DIB output (`p_dot_dib` m/s, `omega_dib` rad/s, F_W) held until
    /// k+1, then advances. As in the shaper, sample k does not depend on this call's command.
    pub fn sample(
        &mut self,
        p_dot_dib: &Vector3<f64>,
        omega_dib: &Vector3<f64>,
    ) -> PayloadReference {
        let trn = self.translation.sample(p_dot_dib);
        let (tilt, r, t_s) = (&self.tilt, &self.r, self.t_s);
        let a_brake = self.rotation.params().a_max;
        let mut activity = TiltActivity::NONE;
        let rot = self.rotation.sample_with(omega_dib, |state, a| {
            let (a, act) = limit_tilt(tilt, r, &state.v_ref, a, a_brake, t_s);
            activity = act;
            a
        });
        self.tilt_activity = activity;
        let out = PayloadReference {
            p: trn.x_ref,
            p_dot: trn.v_ref,
            p_ddot: trn.a_ref,
            r: self.r,
            rpy: rpy_from_rotation(&self.r),
            omega: rot.v_ref,
            omega_dot: rot.a_ref,
            saturation_trn: trn.saturation,
            saturation_rot: rot.saturation,
        };
        let t = self.t_s;
        let step = UnitQuaternion::from_scaled_axis(rot.v_ref * t + rot.a_ref * (0.5 * t * t));
        // Renormalise so that round-off does not accumulate over long runs.
        self.q = UnitQuaternion::new_normalize((step * self.q).into_inner());
        self.r = self.q.to_rotation_matrix().into_inner();
        if project_tilt(&self.tilt, &mut self.r) {
            self.q = UnitQuaternion::from_rotation_matrix(&nearest_rotation(&self.r));
        }
        out
    }
}
