//! The double low-pass filter of Appendix A (Fig. 21): it turns a piecewise-continuous velocity-like
//! command `u` into a signal `v_LP` with a continuous derivative `v_dot_LP`, i.e. the position
//! `x_LP = ∫ v_LP dt` is C2 with bounded jerk.
//!
//! Choice: two cascaded first-order low-pass filters with the same time constant `tau`, which is the
//! critically damped second-order filter
//!
//! ```text
//!   V_LP(s) / U(s) = 1 / (tau s + 1)^2,    v_ddot_LP = (u - v_LP) / tau^2 - 2 v_dot_LP / tau.
//! ```
//!
//! Its impulse response `h(t) = t e^(-t/tau) / tau^2` is non-negative, so `||v_LP|| <= sup ||u||` for
//! any norm-bounded vector input (no overshoot), and the signals it produces are bounded by
//! (for `||u|| <= U`, starting at rest or at an equilibrium inside the ball):
//!
//! ```text
//!   ||v_dot_LP||  <= ∫|h'| U = 2 U / (e tau)
//!   ||v_ddot_LP|| <= 2 U / tau^2 + 2 ||v_dot_LP|| / tau <= (2 + 4/e) U / tau^2
//! ```
//!
//! The filter is discretized exactly for an input held constant over each sample `T` (zero-order hold):
//! with the error `e = v_LP - u`, `[e, v_dot_LP]` evolves by `Phi = exp(F T)`, where for the double
//! pole `-1/tau`
//!
//! ```text
//!   Phi = e^(-T/tau) [ 1 + T/tau      T     ]
//!                    [ -T/tau^2    1 - T/tau ]
//! ```
//!
//! so the discrete filter is stable for every `T > 0` and the bounds above hold sample by sample.

use serde::{Deserialize, Serialize};

use core::ops::{Add, Mul, Sub};

/// The transition matrix `Phi` of the filter for one sample (dimensionless, 1/s and s entries).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LowPassCoefficients {
    phi_11: f64,
    phi_12: f64,
    phi_21: f64,
    phi_22: f64,
}

impl LowPassCoefficients {
    /// `Phi` for time constant `tau` (s) and sample time `t_s` (s); both must be finite and > 0.
    pub fn new(tau: f64, t_s: f64) -> Result<Self, String> {
        if !(tau.is_finite() && tau > 0.0) {
            return Err(format!(
                "filter time constant must be finite and > 0 s, got {tau}"
            ));
        }
        if !(t_s.is_finite() && t_s > 0.0) {
            return Err(format!("sample time must be finite and > 0 s, got {t_s}"));
        }
        let r = t_s / tau;
        let decay = (-r).exp();
        Ok(LowPassCoefficients {
            phi_11: decay * (1.0 + r),
            phi_12: decay * t_s,
            phi_21: -decay * r / tau,
            phi_22: decay * (1.0 - r),
        })
    }
}

/// State of the double low-pass filter for a signal of type `S` (`f64` or a nalgebra vector).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LowPass2<S> {
    /// `v_LP`, in the unit of the input.
    pub v_lp: S,
    /// `v_dot_LP`, in the unit of the input per second.
    pub v_dot_lp: S,
}

impl<S> LowPass2<S>
where
    S: Copy + Add<Output = S> + Sub<Output = S> + Mul<f64, Output = S>,
{
    /// At equilibrium on `v`: `v_LP = v`, `v_dot_LP = 0` (`zero` is the zero of `S`).
    pub fn at_rest(v: S, zero: S) -> Self {
        LowPass2 {
            v_lp: v,
            v_dot_lp: zero,
        }
    }

    /// Advances one sample with the input `u` held over it.
    pub fn step(&mut self, c: &LowPassCoefficients, u: S) {
        let e = self.v_lp - u;
        let a = self.v_dot_lp;
        self.v_lp = u + e * c.phi_11 + a * c.phi_12;
        self.v_dot_lp = e * c.phi_21 + a * c.phi_22;
    }
}

/// Bound on `||v_dot_LP||` for inputs with `||u|| <= u_max` (see the module docs).
pub fn v_dot_bound(u_max: f64, tau: f64) -> f64 {
    2.0 * u_max / (core::f64::consts::E * tau)
}

/// Bound on `||v_ddot_LP||` for inputs with `||u|| <= u_max` (see the module docs).
pub fn v_ddot_bound(u_max: f64, tau: f64) -> f64 {
    (2.0 + 4.0 / core::f64::consts::E) * u_max / (tau * tau)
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

    /// The exact discretization must match a fine explicit integration of the ODE.
    #[test]
    fn matches_the_ode() {
        let (tau, t_s) = (0.2, 0.01);
        let c = LowPassCoefficients::new(tau, t_s).unwrap();
        let mut f = LowPass2::at_rest(0.0, 0.0);
        let (mut v, mut a) = (0.0_f64, 0.0_f64);
        let n_fine = 10_000;
        let dt = t_s / f64::from(n_fine);
        for k in 0..100 {
            let u = if k < 50 { 1.0 } else { -0.5 };
            f.step(&c, u);
            for _ in 0..n_fine {
                let j = (u - v) / (tau * tau) - 2.0 * a / tau;
                v += dt * a;
                a += dt * j;
            }
            assert!((f.v_lp - v).abs() < 1e-5, "k={k}: {} vs {v}", f.v_lp);
            assert!(
                (f.v_dot_lp - a).abs() < 1e-4,
                "k={k}: {} vs {a}",
                f.v_dot_lp
            );
        }
    }

    #[test]
    fn step_response_has_no_overshoot_and_respects_bounds() {
        let (tau, t_s) = (0.1, 0.001);
        let c = LowPassCoefficients::new(tau, t_s).unwrap();
        let mut f = LowPass2::at_rest(0.0, 0.0);
        let mut peak_a: f64 = 0.0;
        for _ in 0..5000 {
            f.step(&c, 1.0);
            assert!(f.v_lp <= 1.0 + 1e-12);
            peak_a = peak_a.max(f.v_dot_lp.abs());
        }
        // The step response's peak rate is 1/(e tau), half of the worst case over all inputs.
        assert!((peak_a - 1.0 / (core::f64::consts::E * tau)).abs() < 1e-2 * peak_a);
        assert!(peak_a <= v_dot_bound(1.0, tau));
        assert!((f.v_lp - 1.0).abs() < 1e-12);
    }

    #[test]
    fn refuses_bad_constants() {
        assert!(LowPassCoefficients::new(0.0, 0.001).is_err());
        assert!(LowPassCoefficients::new(0.1, f64::NAN).is_err());
    }
}
