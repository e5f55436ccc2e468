//! Elevation eta and azimuth alpha of a unit cable direction (Eq. 26, in whichever frame n is
//! given), and the time derivatives of the angles given those of n.
//!
//! ```text
//!   n = [cos(eta) cos(alpha), cos(eta) sin(alpha), sin(eta)]                 (Eq. 26)
//!   eta_dot    = n_dot_z / cos(eta)
//!   eta_ddot   = (n_ddot_z + sin(eta) eta_dot^2) / cos(eta)
//!   alpha_dot  = (n_x n_dot_y - n_y n_dot_x) / r^2,               r^2 = n_x^2 + n_y^2
//!   alpha_ddot = (n_x n_ddot_y - n_y n_ddot_x) / r^2 - 2 alpha_dot (n_x n_dot_x + n_y n_dot_y) / r^2
//! ```
//!
//! Near the vertical (cos(eta) = r -> 0) the azimuth is undefined: below [`MIN_HORIZONTAL`] the
//! rates are reported as 0.

use nalgebra::Vector3;

/// Smallest horizontal norm r = cos(eta) for which the angle rates are computed.
pub const MIN_HORIZONTAL: f64 = 1e-6;

/// (sin, cos) of an angle: the constant azimuths' are computed once, the common elevation's once
/// per sample, instead of once per cable and use.
pub type SinCos = (f64, f64);

/// Eq. 26: the unit direction of elevation `eta` and azimuth `alpha` (rad).
pub fn direction(eta: f64, alpha: f64) -> Vector3<f64> {
    direction_sc(eta.sin_cos(), alpha.sin_cos())
}

/// Eq. 26 from the sines and cosines of eta and alpha.
pub fn direction_sc((se, ce): SinCos, (sa, ca): SinCos) -> Vector3<f64> {
    Vector3::new(ce * ca, ce * sa, se)
}

/// d n / d eta of Eq. 26.
pub fn d_direction_d_eta(eta: f64, alpha: f64) -> Vector3<f64> {
    d_direction_d_eta_sc(eta.sin_cos(), alpha.sin_cos())
}

/// d n / d eta of Eq. 26 from the sines and cosines of eta and alpha.
pub fn d_direction_d_eta_sc((se, ce): SinCos, (sa, ca): SinCos) -> Vector3<f64> {
    Vector3::new(-se * ca, -se * sa, ce)
}

/// (eta, alpha) (rad) of a direction (normalised here; eta in [-pi/2, pi/2], alpha in (-pi, pi]).
pub fn angles(n: &Vector3<f64>) -> (f64, f64) {
    let u = n.try_normalize(1e-300).unwrap_or_else(Vector3::z);
    (u.z.clamp(-1.0, 1.0).asin(), u.y.atan2(u.x))
}

/// (eta_dot, alpha_dot) (rad/s) for a unit `n` moving at `n_dot`.
pub fn angle_rates(n: &Vector3<f64>, n_dot: &Vector3<f64>) -> (f64, f64) {
    let r2 = n.x * n.x + n.y * n.y;
    if r2 < MIN_HORIZONTAL * MIN_HORIZONTAL {
        return (0.0, 0.0);
    }
    (n_dot.z / r2.sqrt(), (n.x * n_dot.y - n.y * n_dot.x) / r2)
}

/// (eta_ddot, alpha_ddot) (rad/s^2) for a unit `n` with derivatives `n_dot`, `n_ddot`.
pub fn angle_accelerations(
    n: &Vector3<f64>,
    n_dot: &Vector3<f64>,
    n_ddot: &Vector3<f64>,
) -> (f64, f64) {
    let r2 = n.x * n.x + n.y * n.y;
    if r2 < MIN_HORIZONTAL * MIN_HORIZONTAL {
        return (0.0, 0.0);
    }
    let (eta_dot, alpha_dot) = angle_rates(n, n_dot);
    let eta_ddot = (n_ddot.z + n.z * eta_dot * eta_dot) / r2.sqrt();
    let alpha_ddot = (n.x * n_ddot.y - n.y * n_ddot.x) / r2
        - 2.0 * alpha_dot * (n.x * n_dot.x + n.y * n_dot.y) / r2;
    (eta_ddot, alpha_ddot)
}
