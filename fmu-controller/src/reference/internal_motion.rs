//! The internal-motion generator (Section 4.2.1, Eq. 29-30): the reference cable configuration
//! N_ref, integrated with N_dot = W N (Eq. 6) and N_ddot = W_dot N + W N_dot (Eq. 7) from
//! W_ref = W_obs + W_hmn (Eq. 29).
//!
//! Desired configuration. Every cable's desired direction in F_P is Eq. 26 with the common desired
//! elevation `^P eta_des` of the input shaper's elevation channel (Eq. 49, broadcast command) and a
//! constant azimuth `^P alpha_des,i`. In F_W, with the payload's reference attitude R = W R_P,
//! angular velocity omega_P and acceleration omega_dot_P (F_W):
//!
//! ```text
//!   n_des      = R ^P n,    ^P n_dot = d^P n/d eta eta_dot,   ^P n_ddot = d^P n/d eta eta_ddot - ^P n eta_dot^2
//!   n_dot_des  = omega_P x n_des + R ^P n_dot
//!   n_ddot_des = omega_dot_P x n_des + omega_P x (omega_P x n_des) + 2 omega_P x R ^P n_dot + R ^P n_ddot
//! ```
//!
//! and the world angles eta_des,i, alpha_des,i and their derivatives follow from [`super::spherical`].
//!
//! Tracking (Eq. 30), with s_i = eta_dot_des,i + k_eta (eta_des,i - eta_ref,i):
//!
//! ```text
//!   omega_hmn,i     = s_i n_xy,i + (alpha_dot_des,i + k_alpha (alpha_des,i - alpha_ref,i)) e3
//!   omega_dot_hmn,i = (eta_ddot_des,i + k_eta (eta_dot_des,i - eta_dot_ref,i)) n_xy,i + s_i n_dot_xy,i
//!                     + (alpha_ddot_des,i + k_alpha (alpha_dot_des,i - alpha_dot_ref,i)) e3
//! ```
//!
//! Two readings differ from Eq. 30 as printed:
//! - `n_xy,i = P_xy n_ref,i / ||P_xy n_ref,i|| = (n_y, -n_x, 0) / r`, the column product. The
//!   printed row product `n^T P_xy = (-n_y, n_x, 0)` is its opposite, and rotating about it
//!   *lowers* the elevation (`n_xy x n = -dn/d eta`), so positive feedback.
//! - The azimuth feedforward alpha_dot_des (and alpha_ddot_des in omega_dot): ^P alpha_des is
//!   constant, but alpha_des in F_W turns with the payload. Without payload rotation it is zero
//!   and this is Eq. 30.
//!
//! The azimuth error is wrapped into (-pi, pi]. N_ref is integrated on S^2 by rotation:
//! `n_ref(k+1) = exp([omega_ref T + omega_dot_ref T^2/2]_x) n_ref(k)`, renormalised, so it stays
//! unit length. In absence of obstacles the elevation and azimuth errors obey e_dot = -k e, so N_ref
//! converges to N_des.

use serde::{Deserialize, Serialize};

use nalgebra::{Matrix3, Vector3};

use super::spherical::{
    angle_accelerations, angle_rates, angles, d_direction_d_eta_sc, direction_sc, SinCos,
};
use crate::input_shaper::RangeSample;
use crate::model::kinematics::{n_ddot, n_dot};
use crate::model::rotation::wrap_angle;

/// Gains of Eq. 30 and the sample time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InternalMotionParams {
    /// k_eta (1/s).
    pub k_eta: f64,
    /// k_alpha (1/s).
    pub k_alpha: f64,
    /// T (s).
    pub t_s: f64,
}

impl Default for InternalMotionParams {
    fn default() -> Self {
        InternalMotionParams {
            k_eta: 2.0,
            k_alpha: 2.0,
            t_s: 1e-3,
        }
    }
}

/// The payload attitude the configuration is expressed against (the reference x_ref, F_W).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadAttitude {
    /// W R_P.
    pub r: Matrix3<f64>,
    /// omega_P (rad/s), F_W.
    pub omega: Vector3<f64>,
    /// omega_dot_P (rad/s^2), F_W.
    pub omega_dot: Vector3<f64>,
}

impl Default for PayloadAttitude {
    fn default() -> Self {
        PayloadAttitude {
            r: Matrix3::identity(),
            omega: Vector3::zeros(),
            omega_dot: Vector3::zeros(),
        }
    }
}

/// One cable at sample k: reference (Eq. 6-7, 29), desired, and the angles (rad) in F_W.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CableReference {
    /// n_ref,i, n_dot_ref,i, n_ddot_ref,i (unit, 1/s, 1/s^2), F_W.
    pub n: Vector3<f64>,
    pub n_dot: Vector3<f64>,
    pub n_ddot: Vector3<f64>,
    /// omega_ref,i = omega_obs,i + omega_hmn,i (rad/s) and its derivative, F_W.
    pub omega: Vector3<f64>,
    pub omega_dot: Vector3<f64>,
    /// n_des,i (unit), F_W.
    pub n_des: Vector3<f64>,
    /// eta_des,i, alpha_des,i, eta_ref,i, alpha_ref,i in F_W (rad).
    pub eta_des: f64,
    pub alpha_des: f64,
    pub eta_ref: f64,
    pub alpha_ref: f64,
    /// ^P eta_ref,i, ^P alpha_ref,i: the reference angles in F_P (rad).
    pub eta_ref_p: f64,
    pub alpha_ref_p: f64,
}

/// World-frame desired direction with its derivatives and angles.
struct Desired {
    n: Vector3<f64>,
    eta: (f64, f64, f64),
    alpha: (f64, f64, f64),
}

/// n_des and its derivatives in F_W for ^P eta (with rates; `eta_sc` the sine and cosine of
/// eta_des) and ^P alpha (constant; `alpha_sc` its sine and cosine).
fn desired(att: &PayloadAttitude, eta: &RangeSample, eta_sc: SinCos, alpha_sc: SinCos) -> Desired {
    let (e_dot, e_ddot) = (eta.eta_dot_des, eta.eta_ddot_des);
    let pn = direction_sc(eta_sc, alpha_sc);
    let dn = d_direction_d_eta_sc(eta_sc, alpha_sc);
    // d^2 n / d eta^2 = -(cos e cos a, cos e sin a, sin e) = -n.
    let pn_dot = dn * e_dot;
    let pn_ddot = dn * e_ddot - pn * (e_dot * e_dot);
    let (w, w_dot) = (&att.omega, &att.omega_dot);
    let n = att.r * pn;
    let r_pn_dot = att.r * pn_dot;
    let n_d = w.cross(&n) + r_pn_dot;
    let n_dd = w_dot.cross(&n) + w.cross(&w.cross(&n)) + w.cross(&r_pn_dot) * 2.0 + att.r * pn_ddot;
    let (eta_w, alpha_w) = angles(&n);
    let (eta_w_dot, alpha_w_dot) = angle_rates(&n, &n_d);
    let (eta_w_ddot, alpha_w_ddot) = angle_accelerations(&n, &n_d, &n_dd);
    Desired {
        n,
        eta: (eta_w, eta_w_dot, eta_w_ddot),
        alpha: (alpha_w, alpha_w_dot, alpha_w_ddot),
    }
}

/// n_xy = P_xy n / ||P_xy n|| = (n_y, -n_x, 0)/r and its derivative; zero near the vertical.
fn horizontal_axis(n: &Vector3<f64>, n_d: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let v = Vector3::new(n.y, -n.x, 0.0);
    let v_dot = Vector3::new(n_d.y, -n_d.x, 0.0);
    let r = v.norm();
    if r < super::spherical::MIN_HORIZONTAL {
        return (Vector3::zeros(), Vector3::zeros());
    }
    let u = v / r;
    (u, (v_dot - u * u.dot(&v_dot)) / r)
}

/// Eq. 30 for one cable: (omega_hmn, omega_dot_hmn) given omega_obs (needed for n_dot_ref).
fn tracking(
    p: &InternalMotionParams,
    n: &Vector3<f64>,
    des: &Desired,
    omega_obs: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>, f64, f64) {
    let (eta_ref, alpha_ref) = angles(n);
    let (eta_d, eta_d_dot, eta_d_ddot) = des.eta;
    let (alpha_d, alpha_d_dot, alpha_d_ddot) = des.alpha;
    let s = eta_d_dot + p.k_eta * (eta_d - eta_ref);
    let q = alpha_d_dot + p.k_alpha * wrap_angle(alpha_d - alpha_ref);
    let (n_xy, _) = horizontal_axis(n, &Vector3::zeros());
    let omega = n_xy * s + Vector3::z() * q;
    // n_dot_ref with the full omega_ref (Eq. 6), for eta_dot_ref, alpha_dot_ref and n_dot_xy.
    let n_d = n_dot(&(omega + omega_obs), n);
    let (eta_ref_dot, alpha_ref_dot) = angle_rates(n, &n_d);
    let (_, n_xy_dot) = horizontal_axis(n, &n_d);
    let s_dot = eta_d_ddot + p.k_eta * (eta_d_dot - eta_ref_dot);
    let q_dot = alpha_d_ddot + p.k_alpha * (alpha_d_dot - alpha_ref_dot);
    let omega_dot = n_xy * s_dot + n_xy_dot * s + Vector3::z() * q_dot;
    (omega, omega_dot, eta_ref, alpha_ref)
}

/// Rodrigues: `exp([phi]_x) n` for the rotation vector `phi` (rad).
fn rotate(n: &Vector3<f64>, phi: &Vector3<f64>) -> Vector3<f64> {
    let angle = phi.norm();
    if angle < 1e-12 {
        return n + phi.cross(n);
    }
    let k = phi / angle;
    let (s, c) = angle.sin_cos();
    n * c + k.cross(n) * s + k * (k.dot(n) * (1.0 - c))
}

/// Eq. 29-30 for m cables.
#[derive(Clone, Debug)]
pub struct InternalMotionGenerator {
    params: InternalMotionParams,
    /// sin and cos of ^P alpha_des,i (rad).
    alpha_sc: Vec<SinCos>,
    /// n_ref,i(k) (unit), F_W.
    n_ref: Vec<Vector3<f64>>,
    out: Vec<CableReference>,
}

impl InternalMotionGenerator {
    /// Starts from `n_0` (F_W, normalised here) with the constant desired azimuths `alpha_p`
    /// (^P alpha_des,i, rad), one per cable.
    pub fn new(
        params: InternalMotionParams,
        alpha_p: &[f64],
        n_0: &[Vector3<f64>],
    ) -> Result<Self, String> {
        let ok = |x: f64| x.is_finite() && x > 0.0;
        if !(ok(params.k_eta) && ok(params.k_alpha) && ok(params.t_s)) {
            return Err("internal motion: k_eta, k_alpha and T must be finite and > 0".into());
        }
        if alpha_p.len() != n_0.len() {
            return Err("internal motion: one azimuth per initial cable direction".into());
        }
        let n_ref = n_0
            .iter()
            .map(|n| {
                n.try_normalize(1e-9)
                    .ok_or("internal motion: zero initial cable direction")
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(InternalMotionGenerator {
            params,
            alpha_sc: alpha_p.iter().map(|a| a.sin_cos()).collect(),
            out: vec![CableReference::default(); n_ref.len()],
            n_ref,
        })
    }

    /// n_ref,i(k) of the next sample (F_W).
    pub fn n_ref(&self) -> &[Vector3<f64>] {
        &self.n_ref
    }

    /// Computes sample k for the payload attitude `att`, the shaped elevation `eta` (F_P, Eq. 49)
    /// and the obstacle terms (`omega_obs`, `omega_dot_obs`, F_W, one per cable; missing entries
    /// count as zero), then advances N_ref to k+1. Returns the m cables at sample k.
    pub fn step(
        &mut self,
        att: &PayloadAttitude,
        eta: &RangeSample,
        omega_obs: &[Vector3<f64>],
        omega_dot_obs: &[Vector3<f64>],
    ) -> &[CableReference] {
        let p = self.params;
        let zero = Vector3::zeros();
        let eta_sc = eta.eta_des.sin_cos();
        for (i, (n, out)) in self.n_ref.iter_mut().zip(self.out.iter_mut()).enumerate() {
            let alpha_sc = self.alpha_sc.get(i).copied().unwrap_or((0.0, 1.0));
            let w_obs = omega_obs.get(i).unwrap_or(&zero);
            let w_dot_obs = omega_dot_obs.get(i).unwrap_or(&zero);
            let des = desired(att, eta, eta_sc, alpha_sc);
            let (w_hmn, w_dot_hmn, eta_ref, alpha_ref) = tracking(&p, n, &des, w_obs);
            // Eq. 29, then Eq. 6-7.
            let omega = w_obs + w_hmn;
            let omega_dot = w_dot_obs + w_dot_hmn;
            let n_d = n_dot(&omega, n);
            let (eta_ref_p, alpha_ref_p) = angles(&(att.r.transpose() * *n));
            *out = CableReference {
                n: *n,
                n_dot: n_d,
                n_ddot: n_ddot(&omega_dot, &omega, n),
                omega,
                omega_dot,
                n_des: des.n,
                eta_des: des.eta.0,
                alpha_des: des.alpha.0,
                eta_ref,
                alpha_ref,
                eta_ref_p,
                alpha_ref_p,
            };
            let phi = omega * p.t_s + omega_dot * (0.5 * p.t_s * p.t_s);
            *n = rotate(n, &phi).try_normalize(1e-9).unwrap_or(*n);
        }
        &self.out
    }

    /// N_ref of the next sample and the cables of the last one, borrowed (for FMU states: the
    /// same bincode as the owned pair [`InternalMotionGenerator::set_state`] takes).
    pub fn state(&self) -> (&[Vector3<f64>], &[CableReference]) {
        (&self.n_ref, &self.out)
    }

    /// Restores an [`InternalMotionGenerator::state`] of a generator with as many cables.
    pub fn set_state(
        &mut self,
        (n_ref, out): (Vec<Vector3<f64>>, Vec<CableReference>),
    ) -> Result<(), String> {
        crate::state::check_len("N_ref", n_ref.len(), self.n_ref.len())?;
        crate::state::check_len("cable references", out.len(), self.out.len())?;
        self.n_ref = n_ref;
        self.out = out;
        Ok(())
    }

    /// Takes over N_ref and the last sample of `other` (a generator with as many cables) in the
    /// buffers this one has: for a block that computes a sample on a copy before committing it
    /// (`InternalMotion.fmu`); no allocation.
    pub fn copy_memory_from(&mut self, other: &InternalMotionGenerator) {
        self.n_ref.clone_from(&other.n_ref);
        self.out.clone_from(&other.out);
    }

    /// The cables of the last computed sample.
    pub fn cables(&self) -> &[CableReference] {
        &self.out
    }
}
