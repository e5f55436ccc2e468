//! Reference trajectory generator (Fig. 5), the parts that exist so far:
//!
//! - human inputs (4.1.1): nu_dot_hmn -> omega_hmn = T(v_ref) nu_dot_hmn (rpy of the reference);
//! - payload trajectory: the DIB output (here p_dot_hmn and omega_hmn, no obstacle term and no DIB
//!   filtering yet) through the input shaper (Eq. 48) -> x_ref, x_dot_ref, x_ddot_ref; the rotation
//!   W R_P,ref is integrated from omega_ref on the shapers' grid;
//! - cable configuration: ^P eta_dot_hmn through the elevation shaper (Eq. 49) -> ^P eta_des; N_ref is
//!   N_des (the internal-motion generator of Eq. 29-30 will sit here): ^P n_i = n(^P eta_des, ^P alpha_i)
//!   (Eq. 26), n_i = W R_P,ref ^P n_i, with cable angular velocity and acceleration (F_W)
//!   omega_i = omega_ref + R u_i eta_dot, omega_dot_i = omega_dot_ref + omega_ref x (R u_i eta_dot)
//!   + R u_i eta_ddot, u_i = (sin alpha_i, -cos alpha_i, 0) the elevation axis in F_P;
//! - anchor references chi_ref, chi_dot_ref, chi_ddot_ref from Eq. 2, 4, 5 (per cable, Eq. 1).
//!
//! Time: samples s_k = t_0 + k T; a step from t to t + h computes every sample with t <= s_k < t + h
//! using the inputs set at t, and references between samples hold the last sample's acceleration
//! (as the input shaper FMU does). So the references never depend on inputs set at the same instant.

use nalgebra::{Matrix3, Rotation3, Vector3, Vector6};

use super::params::SharedParams;
use crate::control::{PayloadReference, UavReference};
use crate::input_shaper::{
    RangeLimiter, RangeSample, RangeState, Tracker, TrackingSample, TrackingState,
};
use crate::model::kinematics::{
    anchor_acceleration, anchor_position, anchor_velocity, n_ddot, n_dot,
};
use crate::model::rotation::{rpy_from_rotation, world_omega_from_rpy_rates};

/// A step longer than this many samples is refused.
const MAX_SAMPLES_PER_STEP: f64 = 1e7;

/// The references of one cable and its quadrotor.
#[derive(Clone, Debug, PartialEq)]
pub struct CableReference {
    /// n_i,ref (F_W).
    pub n: Vector3<f64>,
    /// omega_i, omega_dot_i of the cable (F_W).
    pub omega: Vector3<f64>,
    pub omega_dot: Vector3<f64>,
    /// ^P eta_des, ^P alpha_des (rad).
    pub eta: f64,
    pub alpha: f64,
    pub uav: UavReference,
}

/// The reference generator's state and its current output.
pub struct ReferenceGenerator {
    trn: Tracker,
    rot: Tracker,
    eta: RangeLimiter,
    t_0: f64,
    t_s: f64,
    /// Samples computed so far.
    done: u64,
    /// W R_P,ref at the last sample.
    r_last: Matrix3<f64>,
    last_trn: TrackingSample,
    last_rot: TrackingSample,
    last_eta: RangeSample,
    /// Output at the current time.
    pub payload: PayloadReference,
    pub cables: Vec<CableReference>,
}

fn rest_tracking(x: Vector3<f64>) -> TrackingSample {
    TrackingSample {
        x_ref: x,
        v_ref: Vector3::zeros(),
        a_ref: Vector3::zeros(),
        saturation: crate::input_shaper::Saturation::None,
    }
}

fn stack(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

impl ReferenceGenerator {
    /// At rest at the measured pose (p_0, R_0) at time t_0, cables at ^P eta_0.
    pub fn new(
        params: &SharedParams,
        t_0: f64,
        p_0: Vector3<f64>,
        r_0: Matrix3<f64>,
    ) -> Result<Self, String> {
        params.validate()?;
        let eta_0 = params.eta_0;
        let cable = CableReference {
            n: Vector3::z(),
            omega: Vector3::zeros(),
            omega_dot: Vector3::zeros(),
            eta: eta_0,
            alpha: 0.0,
            uav: UavReference {
                a: p_0,
                a_dot: Vector3::zeros(),
                a_ddot: Vector3::zeros(),
                yaw: 0.0,
            },
        };
        let mut g = ReferenceGenerator {
            trn: Tracker::new(params.shaper_trn, TrackingState::at_rest(p_0))?,
            rot: Tracker::new(params.shaper_rot, TrackingState::at_rest(Vector3::zeros()))?,
            eta: RangeLimiter::new(params.shaper_eta, RangeState::at_rest(eta_0))?,
            t_0,
            t_s: params.t_s,
            done: 0,
            r_last: r_0,
            last_trn: rest_tracking(p_0),
            last_rot: rest_tracking(Vector3::zeros()),
            last_eta: RangeSample {
                eta_des: eta_0,
                eta_dot_des: 0.0,
                eta_ddot_des: 0.0,
                activity: crate::input_shaper::RangeActivity::Free,
            },
            payload: PayloadReference::hold(p_0, r_0),
            cables: vec![cable; params.m()],
        };
        g.evaluate(params, t_0);
        Ok(g)
    }

    fn sample_time(&self, k: u64) -> f64 {
        self.t_0 + k as f64 * self.t_s
    }

    /// omega_hmn (F_W) from the operator's roll-pitch-yaw rates, at the reference attitude.
    pub fn omega_hmn(&self, rpy_rate: &Vector3<f64>) -> Vector3<f64> {
        world_omega_from_rpy_rates(&rpy_from_rotation(&self.payload.r), rpy_rate)
    }

    /// Advances from t to t + h with the inputs held (p_dot_DIB and omega_DIB in F_W, eta rate).
    pub fn step(
        &mut self,
        params: &SharedParams,
        t: f64,
        h: f64,
        p_dot_cmd: &Vector3<f64>,
        omega_cmd: &Vector3<f64>,
        eta_rate: f64,
    ) -> Result<(), String> {
        let end = t + h;
        if (h / self.t_s) > MAX_SAMPLES_PER_STEP {
            return Err(format!(
                "step h = {h} s is more than {MAX_SAMPLES_PER_STEP} samples of T"
            ));
        }
        // Half a nanosecond of slack so that s_k = t + h (up to round-off) goes to the next step.
        while self.sample_time(self.done) < end - 5e-10 {
            if self.done > 0 {
                // Advance W R_P,ref to s_k with the previous sample's omega, omega_dot.
                self.r_last = self.rotation_at(self.t_s);
            }
            self.last_trn = self.trn.sample(p_dot_cmd);
            self.last_rot = self.rot.sample(omega_cmd);
            self.last_eta = self.eta.sample(eta_rate);
            self.done += 1;
        }
        self.evaluate(params, end);
        Ok(())
    }

    /// W R_P,ref sigma seconds after the last sample (omega_dot held).
    fn rotation_at(&self, sigma: f64) -> Matrix3<f64> {
        let s = &self.last_rot;
        let angle = s.v_ref * sigma + s.a_ref * (0.5 * sigma * sigma);
        (Rotation3::new(angle) * Rotation3::from_matrix_unchecked(self.r_last)).into_inner()
    }

    /// The references at time t (after the samples of the last step).
    fn evaluate(&mut self, params: &SharedParams, t: f64) {
        let sigma = if self.done == 0 {
            0.0
        } else {
            (t - self.sample_time(self.done - 1)).max(0.0)
        };
        let (trn, rot, eta) = (
            self.last_trn.at(sigma),
            self.last_rot.at(sigma),
            self.last_eta.at(sigma),
        );
        let r = Rotation3::from_matrix(&self.rotation_at(sigma)).into_inner();
        self.payload = PayloadReference {
            p: trn.x_ref,
            r,
            x_dot: stack(&trn.v_ref, &rot.v_ref),
            x_ddot: stack(&trn.a_ref, &rot.a_ref),
        };
        let yaw = rpy_from_rotation(&r).z;
        let (omega, omega_dot) = (rot.v_ref, rot.a_ref);
        for (i, c) in self.cables.iter_mut().enumerate() {
            let alpha = params.azimuths.get(i).copied().unwrap_or(0.0);
            let rho = params.system.rho.get(i).copied().unwrap_or(1.0);
            let b = r * params.attachment(i);
            let n_p = Vector3::from(acts_interface::geometry::cable_direction(
                eta.eta_des,
                alpha,
            ));
            let u = r * Vector3::new(alpha.sin(), -alpha.cos(), 0.0);
            let n = r * n_p;
            let w_i = omega + u * eta.eta_dot_des;
            let w_dot_i = omega_dot + omega.cross(&(u * eta.eta_dot_des)) + u * eta.eta_ddot_des;
            let (nd, ndd) = (n_dot(&w_i, &n), n_ddot(&w_dot_i, &w_i, &n));
            let x_dot = &self.payload.x_dot;
            c.n = n;
            c.omega = w_i;
            c.omega_dot = w_dot_i;
            c.eta = eta.eta_des;
            c.alpha = alpha;
            c.uav = UavReference {
                a: anchor_position(&trn.x_ref, &b, &n, rho),
                a_dot: anchor_velocity(&b, x_dot, &nd, rho),
                a_ddot: anchor_acceleration(&b, x_dot, &self.payload.x_ddot, &ndd, rho),
                yaw,
            };
        }
    }
}
