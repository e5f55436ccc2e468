//! Appendix A's saturation of the reference's roll and pitch (Section 5.1.2: "for rotational
//! commands the implemented input shaping imposes a saturation on the maximum roll and pitch
//! angles"): the bang-bang range limit of Eq. 49 applied to the roll phi and pitch theta of the
//! shaped attitude W R_P,ref, on top of the saturated tracking of Eq. 48 for omega_ref (F_W).
//!
//! The paper gives the range rule for the elevation only (Eq. 49) and says the rotational shaper
//! also limits roll and pitch; this is that rule, per angle, in the roll-pitch-yaw coordinates
//! v = (phi, theta, psi) of the reference (R = Rz(psi) Ry(theta) Rx(phi)):
//!
//! ```text
//!   omega       = E(v) v_dot,   omega_dot = E(v) v_ddot + E_dot(v, v_dot) v_dot
//!   v_dot       = E(v)^-1 omega_ref(k)
//!   v_ddot      = E(v)^-1 (a - E_dot v_dot)        a: the Eq. 48 acceleration sat(c) (F_W)
//!   phi_ddot   <- clip(phi_ddot,   lo_phi,   hi_phi)      range |phi|   <= phi_max   (Eq. 49)
//!   theta_ddot <- clip(theta_ddot, lo_theta, hi_theta)    range |theta| <= theta_max (Eq. 49)
//!   omega_dot_ref = E(v) v_ddot + E_dot v_dot           (psi_ddot unchanged: yaw is not limited)
//! ```
//!
//! with `(lo, hi)` the exact discrete bang-bang bounds of [`super::range_limit`] (braking with the
//! rotational acceleration limit A as `eta_ddot_max`, the corrected braking distance
//! `w^2 / (2 A)` of Eq. 49). While no angle is near its limit nothing changes: the reference is
//! Eq. 48's bit for bit. The limit has priority over Eq. 48's bounds: while braking both angles
//! with yaw accelerating, `||omega_dot_ref||` can reach about sqrt(3) A (the tests measure 1.78 A).
//!
//! The attitude is integrated on SO(3) with `omega_dot_ref` held over the sample, not `v_ddot`, so
//! the angle rates follow the braking rule only up to O(T^2) per sample: with both angles braking
//! at once the integration can pass a limit by about 1e-5 rad. [`project`] then puts the integrated
//! attitude back on the limit (roll and pitch clamped, yaw kept), so the bounds hold exactly
//! (fmu-controller/tests/tilt_limit.rs checks it over random commands). The pitch limit also keeps the
//! reference away from the roll-pitch-yaw singularity at theta = 90 deg (`theta_max` < 85 deg is
//! required).

use serde::{Deserialize, Serialize};

use nalgebra::{Matrix3, Vector3};

use super::range_limit::max_next_rate;

/// The roll and pitch limits (rad) of the shaped attitude.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TiltParams {
    /// `phi_max` (rad): |roll of W R_P,ref| <= phi_max.
    pub phi_max: f64,
    /// `theta_max` (rad): |pitch of W R_P,ref| <= theta_max.
    pub theta_max: f64,
}

/// The default limit, 15 deg on both angles: 3 deg above the paper's rotation task (12, 12) deg,
/// the largest tilt at which the shipped formation keeps a feasible tension distribution at every
/// roll/pitch combination with about 20 % of the weight sideways in reserve
/// (docs/formation-layout.md).
pub const DEFAULT_TILT_MAX: f64 = 15.0 * core::f64::consts::PI / 180.0;

/// Largest accepted `theta_max` (rad): keeps cos(theta) >= 0.087 in E(v)^-1.
pub const THETA_MAX_LIMIT: f64 = 85.0 * core::f64::consts::PI / 180.0;

impl Default for TiltParams {
    fn default() -> Self {
        TiltParams {
            phi_max: DEFAULT_TILT_MAX,
            theta_max: DEFAULT_TILT_MAX,
        }
    }
}

impl TiltParams {
    /// Both limits finite and > 0, `phi_max` <= pi, `theta_max` <= 85 deg.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.phi_max.is_finite()
            && self.phi_max > 0.0
            && self.phi_max <= core::f64::consts::PI)
        {
            return Err(format!(
                "input shaper: phi_max must be in (0, pi] rad, got {}",
                self.phi_max
            ));
        }
        if !(self.theta_max.is_finite()
            && self.theta_max > 0.0
            && self.theta_max <= THETA_MAX_LIMIT)
        {
            return Err(format!(
                "input shaper: theta_max must be in (0, {THETA_MAX_LIMIT}] rad, got {}",
                self.theta_max
            ));
        }
        Ok(())
    }
}

/// Roll-pitch-yaw v = (phi, theta, psi) (rad) of a rotation matrix, R = Rz Ry Rx.
fn rpy(r: &Matrix3<f64>) -> Vector3<f64> {
    let (phi, theta, psi) = nalgebra::Rotation3::from_matrix_unchecked(*r).euler_angles();
    Vector3::new(phi, theta, psi)
}

/// E(v): omega (F_W) = E(v) v_dot.
fn e_matrix(v: &Vector3<f64>) -> Matrix3<f64> {
    let (st, ct) = v.y.sin_cos();
    let (sp, cp) = v.z.sin_cos();
    Matrix3::new(cp * ct, -sp, 0.0, sp * ct, cp, 0.0, -st, 0.0, 1.0)
}

/// E(v)^-1 (needs cos(theta) != 0).
fn e_inverse(v: &Vector3<f64>) -> Matrix3<f64> {
    let (st, ct) = v.y.sin_cos();
    let (sp, cp) = v.z.sin_cos();
    Matrix3::new(
        cp / ct,
        sp / ct,
        0.0,
        -sp,
        cp,
        0.0,
        cp * st / ct,
        sp * st / ct,
        1.0,
    )
}

/// E_dot(v, v_dot) v_dot (rad/s^2, F_W): the part of omega_dot that v_ddot does not give.
fn e_dot_v_dot(v: &Vector3<f64>, w: &Vector3<f64>) -> Vector3<f64> {
    let (st, ct) = v.y.sin_cos();
    let (sp, cp) = v.z.sin_cos();
    let (phi_d, theta_d, psi_d) = (w.x, w.y, w.z);
    Vector3::new(
        (-sp * psi_d * ct - cp * st * theta_d) * phi_d - cp * psi_d * theta_d,
        (cp * psi_d * ct - sp * st * theta_d) * phi_d - sp * psi_d * theta_d,
        -ct * theta_d * phi_d,
    )
}

/// The acceleration bounds (lo, hi) (rad/s^2) of the range |x| <= x_max for an angle x moving at
/// w, braking with `a` (Eq. 49, exact discrete rule of [`super::range_limit`]).
fn range_bounds(x: f64, w: f64, x_max: f64, a: f64, t_s: f64) -> (f64, f64) {
    let up = max_next_rate(x_max - x, w, a, t_s);
    let down = -max_next_rate(x + x_max, -w, a, t_s);
    (((down - w) / t_s).min(a), ((up - w) / t_s).max(-a))
}

/// Clamps the roll and pitch of `r` to the limits, keeping its yaw; returns whether it did. The
/// SO(3) integration's O(T^2) excess over a limit (module docs) is removed here.
pub fn project(p: &TiltParams, r: &mut Matrix3<f64>) -> bool {
    let v = rpy(r);
    let (phi, theta) = (
        v.x.clamp(-p.phi_max, p.phi_max),
        v.y.clamp(-p.theta_max, p.theta_max),
    );
    if phi == v.x && theta == v.y {
        return false;
    }
    *r = nalgebra::Rotation3::from_euler_angles(phi, theta, v.z).into_inner();
    true
}

/// What the limit did at a sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TiltActivity {
    /// The roll (pitch) acceleration was clipped by its range rule.
    pub roll: bool,
    pub pitch: bool,
}

impl TiltActivity {
    /// Neither angle was limited.
    pub const NONE: TiltActivity = TiltActivity {
        roll: false,
        pitch: false,
    };

    pub fn any(&self) -> bool {
        self.roll || self.pitch
    }
}

/// Applies the roll/pitch range rule to the Eq. 48 angular acceleration `a` (rad/s^2, F_W) of a
/// reference at attitude `r` (W R_P) turning at `omega` (rad/s, F_W); braking deceleration
/// `a_brake` (rad/s^2), sample time `t_s` (s). Returns omega_dot_ref and what was limited.
pub fn limit_tilt(
    p: &TiltParams,
    r: &Matrix3<f64>,
    omega: &Vector3<f64>,
    a: &Vector3<f64>,
    a_brake: f64,
    t_s: f64,
) -> (Vector3<f64>, TiltActivity) {
    let v = rpy(r);
    if v.y.abs() >= THETA_MAX_LIMIT {
        // Outside the chart the rule is defined on (only from a start pose beyond 85 deg).
        return (*a, TiltActivity::NONE);
    }
    let v_dot = e_inverse(&v) * omega;
    let coriolis = e_dot_v_dot(&v, &v_dot);
    let mut v_ddot = e_inverse(&v) * (a - coriolis);
    let (lo_r, hi_r) = range_bounds(v.x, v_dot.x, p.phi_max, a_brake, t_s);
    let (lo_p, hi_p) = range_bounds(v.y, v_dot.y, p.theta_max, a_brake, t_s);
    // lo <= hi from any state inside the safe set; otherwise the upper limit wins (as Eq. 49).
    let roll = v_ddot.x.max(lo_r).min(hi_r);
    let pitch = v_ddot.y.max(lo_p).min(hi_p);
    let activity = TiltActivity {
        roll: roll != v_ddot.x,
        pitch: pitch != v_ddot.y,
    };
    if !activity.any() {
        return (*a, activity);
    }
    v_ddot.x = roll;
    v_ddot.y = pitch;
    (e_matrix(&v) * v_ddot + coriolis, activity)
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    #[test]
    fn e_and_its_inverse_and_derivative() {
        let v = Vector3::new(0.2, -0.3, 1.1);
        let e = e_matrix(&v);
        assert!((e * e_inverse(&v) - Matrix3::identity()).norm() < 1e-12);
        // E_dot v_dot against a central difference of E(v(t)) v_dot along v(t) = v + t v_dot.
        let w = Vector3::new(0.3, 0.2, -0.5);
        let h = 1e-6;
        let fd = (e_matrix(&(v + w * h)) - e_matrix(&(v - w * h))) * w / (2.0 * h);
        assert!((fd - e_dot_v_dot(&v, &w)).norm() < 1e-8);
    }

    #[test]
    fn far_from_the_limits_nothing_changes() {
        let p = TiltParams::default();
        let r = *Rotation3::from_euler_angles(0.05, -0.02, 0.7).matrix();
        let a = Vector3::new(0.1, -0.2, 0.3);
        let (out, act) = limit_tilt(&p, &r, &Vector3::new(0.01, 0.0, 0.2), &a, 0.5, 0.002);
        assert_eq!(out, a);
        assert!(!act.any());
    }

    #[test]
    fn refuses_bad_limits() {
        for (phi_max, theta_max) in [(0.0, 0.2), (0.2, 1.6), (f64::NAN, 0.2), (0.2, -0.1)] {
            assert!(TiltParams { phi_max, theta_max }.validate().is_err());
        }
        assert!(TiltParams::default().validate().is_ok());
    }
}
