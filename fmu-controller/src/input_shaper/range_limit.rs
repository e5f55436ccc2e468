//! Eq. 49: the input shaper of the elevation channel `P_eta` (Section 4.2.1), which adds the range
//! limit `eta_min <= eta_des <= eta_max` to the saturated tracking of Eq. 48. Angles in rad, in the
//! payload frame F_P.
//!
//! At every sample k (sample time `T`), with `w = eta_dot_des(k)`:
//!
//! ```text
//!   u(k)           = clip(eta_dot_cmd(k), -eta_dot_max, eta_dot_max)
//!   eta_dot_LP, eta_ddot_LP = double low-pass filter of u
//!   c(k)           = eta_ddot_LP + k_eta (eta_dot_LP - w)              "otherwise" branch of Eq. 49
//!   eta_ddot_des   = min(hi, max(lo, c)),
//!   hi             = min(eta_ddot_max, (eta_dot_max - w)/T, b_max),
//!   lo             = max(-eta_ddot_max, (-eta_dot_max - w)/T, b_min),
//!   eta_dot_des(k+1) = w + T eta_ddot_des,   eta_des(k+1) = eta_des + T w + T^2/2 eta_ddot_des.
//! ```
//!
//! `b_max`, `b_min` are the bang-bang range limit. Eq. 49 brakes with `-eta_ddot_max` once `eta_des`
//! is within the braking distance of the bound. As printed, Eq. 49 compares upward motion against
//! `eta_min` and uses the braking distance `eta_dot^2 / (2 eta_min)`, which is dimensionally wrong
//! (rad/s^2 needed, rad given); the standard bang-bang stopping rule, implemented here, brakes upward
//! motion before `eta_max` with the braking distance `eta_dot^2 / (2 eta_ddot_max)` (and downward
//! motion before `eta_min`, symmetrically).
//!
//! On the sampled system the rule is applied exactly, so that the bound holds at every sample and
//! between samples, instead of overshooting by up to `T eta_dot` when the test fires between two
//! samples: `b_max` is the largest acceleration after which the state can still stop before `eta_max`
//! by braking with at most `eta_ddot_max`. The discrete braking distance from velocity `q` (full
//! steps of `-eta_ddot_max`, then one partial step to rest) is, with `s = q/(eta_ddot_max T)` and
//! `n = floor(s)`,
//!
//! ```text
//!   D_T(q) = eta_ddot_max T^2 (n (s - n/2) + (s - n)/2),
//!   q^2 / (2 eta_ddot_max) <= D_T(q) <= q^2 / (2 eta_ddot_max) + eta_ddot_max T^2 / 8,
//! ```
//!
//! so as `T -> 0` it is the (corrected) braking distance of Eq. 49. `b_max = (q_max - w)/T` with
//! `q_max` the largest next velocity for which `T (w + q)/2 + D_T(q) <= eta_max - eta_des`. While
//! braking `b_max = -eta_ddot_max` (the bang-bang phase); the last step brings the velocity exactly to
//! zero, so the limit neither reverses the motion nor chatters at the bound.

use serde::{Deserialize, Serialize};

use super::lowpass::{LowPass2, LowPassCoefficients};

/// Gains and limits of Eq. 49, SI units (angles in rad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RangeParams {
    /// `k_eta` (1/s): tracking gain of the rate error.
    pub k_eta: f64,
    /// `eta_min`, `eta_max` (rad): the range of `eta_des`.
    pub eta_min: f64,
    pub eta_max: f64,
    /// `eta_dot_max` (rad/s): bound on `|eta_dot_des|`.
    pub eta_dot_max: f64,
    /// `eta_ddot_max` (rad/s^2): bound on `|eta_ddot_des|`, also the braking deceleration.
    pub eta_ddot_max: f64,
    /// `tau` (s): time constant of each of the two cascaded first-order filters.
    pub tau: f64,
    /// `T` (s): sample time.
    pub t_s: f64,
}

impl Default for RangeParams {
    fn default() -> Self {
        RangeParams {
            k_eta: 2.0,
            eta_min: 15f64.to_radians(),
            eta_max: 75f64.to_radians(),
            eta_dot_max: 20f64.to_radians(),
            eta_ddot_max: 40f64.to_radians(),
            tau: 0.2,
            t_s: 1e-3,
        }
    }
}

impl RangeParams {
    /// Positive finite gains and limits, a non-empty range, and `T eta_ddot_max <= eta_dot_max`
    /// (one sample of full braking must not exceed the rate limit).
    pub fn validate(&self) -> Result<(), String> {
        for (name, x) in [
            ("k_eta", self.k_eta),
            ("eta_dot_max", self.eta_dot_max),
            ("eta_ddot_max", self.eta_ddot_max),
            ("tau_eta", self.tau),
            ("T", self.t_s),
        ] {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!(
                    "input shaper: {name} must be finite and > 0, got {x}"
                ));
            }
        }
        if !(self.eta_min.is_finite() && self.eta_max.is_finite() && self.eta_min < self.eta_max) {
            return Err(format!(
                "input shaper: need eta_min < eta_max, got {} and {} rad",
                self.eta_min, self.eta_max
            ));
        }
        if self.t_s * self.eta_ddot_max > self.eta_dot_max {
            return Err("input shaper: T * eta_ddot_max must not exceed eta_dot_max".into());
        }
        Ok(())
    }
}

/// Internal state of Eq. 49 at sample k.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RangeState {
    pub filter: LowPass2<f64>,
    /// `eta_des(k)` (rad).
    pub eta: f64,
    /// `eta_dot_des(k)` (rad/s).
    pub eta_dot: f64,
}

impl RangeState {
    /// At rest at `eta_0` (rad), the filter at equilibrium on a zero command.
    pub fn at_rest(eta_0: f64) -> Self {
        RangeState {
            filter: LowPass2::at_rest(0.0, 0.0),
            eta: eta_0,
            eta_dot: 0.0,
        }
    }
}

/// Which limit decided `eta_ddot_des` at a sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum RangeActivity {
    /// The "otherwise" branch of Eq. 49, unsaturated.
    Free,
    /// `sat`: the rate or acceleration limit.
    Saturated,
    /// The range limit (bang-bang braking or the final stop).
    Range,
}

/// The desired elevation at sample k; between samples the acceleration is held.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RangeSample {
    pub eta_des: f64,
    pub eta_dot_des: f64,
    pub eta_ddot_des: f64,
    pub activity: RangeActivity,
}

impl RangeSample {
    /// The reference `sigma` seconds after the sample (0 <= sigma <= T), acceleration held.
    pub fn at(&self, sigma: f64) -> Self {
        RangeSample {
            eta_des: self.eta_des
                + self.eta_dot_des * sigma
                + 0.5 * self.eta_ddot_des * sigma * sigma,
            eta_dot_des: self.eta_dot_des + self.eta_ddot_des * sigma,
            ..*self
        }
    }
}

/// The largest next velocity `q` (rad/s) after which a state at distance `room = eta_max - eta`
/// (rad) moving at `w` can still stop before the bound (see the module docs), for braking
/// deceleration `a` and sample time `t_s`.
pub fn max_next_rate(room: f64, w: f64, a: f64, t_s: f64) -> f64 {
    // Room left after the coming step, as a multiple rho of a T^2:
    //   T(w+q)/2 + D_T(q) <= room  <=>  (n+1)(s - n/2) <= rho,  s = q/(aT), for q >= 0.
    let rest = room - 0.5 * t_s * w;
    if rest <= 0.0 {
        return 2.0 * rest / t_s;
    }
    let rho = rest / (a * t_s * t_s);
    // n: the triangular bracket n(n+1)/2 <= rho < (n+1)(n+2)/2, guarded against rounding.
    let mut n = (((8.0 * rho + 1.0).sqrt() - 1.0) / 2.0).floor().max(0.0);
    if n * (n + 1.0) / 2.0 > rho {
        n -= 1.0;
    } else if (n + 1.0) * (n + 2.0) / 2.0 <= rho {
        n += 1.0;
    }
    let s = rho / (n + 1.0) + n / 2.0;
    s * a * t_s
}

/// Eq. 49 with its filter: a discrete system run at the sample time `T`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RangeLimiter {
    params: RangeParams,
    coefficients: LowPassCoefficients,
    state: RangeState,
}

impl RangeLimiter {
    pub fn new(params: RangeParams, state: RangeState) -> Result<Self, String> {
        params.validate()?;
        Ok(RangeLimiter {
            params,
            coefficients: LowPassCoefficients::new(params.tau, params.t_s)?,
            state,
        })
    }

    pub fn params(&self) -> &RangeParams {
        &self.params
    }

    pub fn state(&self) -> &RangeState {
        &self.state
    }

    /// The acceleration bounds `(lo, hi)` of the range limit alone (rad/s^2).
    fn range_bounds(&self) -> (f64, f64) {
        let (p, s) = (&self.params, &self.state);
        let (a, t) = (p.eta_ddot_max, p.t_s);
        let up = max_next_rate(p.eta_max - s.eta, s.eta_dot, a, t);
        // The lower bound is the upper one of the mirrored channel -eta.
        let down = -max_next_rate(s.eta - p.eta_min, -s.eta_dot, a, t);
        // Inside the safe set full braking is always admissible, so the bounds never pass
        // -/+ eta_ddot_max in exact arithmetic; the clamp removes rounding (of order ulp/T).
        (
            ((down - s.eta_dot) / t).min(a),
            ((up - s.eta_dot) / t).max(-a),
        )
    }

    /// Computes sample k with the command `eta_dot_cmd` (rad/s) held until k+1, then advances.
    /// The returned sample does not depend on `eta_dot_cmd`.
    pub fn sample(&mut self, eta_dot_cmd: f64) -> RangeSample {
        let (range_lo, range_hi) = self.range_bounds();
        let p = &self.params;
        let s = &mut self.state;
        let w = s.eta_dot;
        let c = s.filter.v_dot_lp + p.k_eta * (s.filter.v_lp - w);
        let sat_hi = p.eta_ddot_max.min((p.eta_dot_max - w) / p.t_s);
        let sat_lo = (-p.eta_ddot_max).max((-p.eta_dot_max - w) / p.t_s);
        let (lo, hi) = (sat_lo.max(range_lo), sat_hi.min(range_hi));
        // lo <= hi from any state inside the safe set; otherwise the upper limit wins.
        let a = c.max(lo).min(hi);
        let activity = if a == c {
            RangeActivity::Free
        } else if (c > hi && range_hi < sat_hi) || (c < lo && range_lo > sat_lo) {
            RangeActivity::Range
        } else {
            RangeActivity::Saturated
        };
        let out = RangeSample {
            eta_des: s.eta,
            eta_dot_des: w,
            eta_ddot_des: a,
            activity,
        };
        s.eta += w * p.t_s + 0.5 * a * p.t_s * p.t_s;
        s.eta_dot = w + a * p.t_s;
        let u = if eta_dot_cmd.is_finite() {
            eta_dot_cmd.max(-p.eta_dot_max).min(p.eta_dot_max)
        } else {
            0.0
        };
        s.filter.step(&self.coefficients, u);
        out
    }
}
