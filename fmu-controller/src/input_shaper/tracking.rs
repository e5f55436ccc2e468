//! Eq. 48: the saturated tracking controller of Appendix A for a 3-vector velocity-like signal
//! (the DIB output p_dot_DIB of Section 4.2.3), in the frame of its input (world frame F_W for the
//! payload translation).
//!
//! At every sample k (sample time `T`):
//!
//! ```text
//!   u(k)          = clip_V(v_cmd(k))                           command, clipped to ||u|| <= V
//!   v_LP, a_LP    = double low-pass filter of u                ([`super::lowpass`])
//!   c(k)          = a_LP(k) + k_r (v_LP(k) - v_ref(k))         unsaturated command of Eq. 48
//!   a_ref(k)      = sat(c(k)) = c(k) min(1, A/||c||, a_V/||c||)
//!   a_V           = (-v_ref.d + sqrt((v_ref.d)^2 - ||v_ref||^2 + V^2)) / T,   d = c/||c||
//!   v_ref(k+1)    = v_ref(k) + T a_ref(k)                      Euler forward, as in the paper
//!   x_ref(k+1)    = x_ref(k) + T v_ref(k) + T^2/2 a_ref(k)     exact for a_ref held over the sample
//! ```
//!
//! `a_V` is the paper's discrete-time velocity bound: the largest acceleration along `d` for which
//! `||v_ref(k+1)|| <= V`. (The paper's `v(k)` has `p_dot_LP` where `p_ddot_LP` is meant: `d` is the
//! direction of the unsaturated command.) It is evaluated in the cancellation-free form
//! `(V^2 - ||v_ref||^2) / (v_ref.d + sqrt(..))` when `v_ref.d > 0`. For `c = 0` the direction is
//! undefined and `a_ref = 0`.
//!
//! The clip of the command to the V-ball before the filter is not in the paper. Without it a command
//! beyond V whose direction turns by less than 60 degrees leaves `v_ref` frozen on the sphere
//! `||v_ref|| = V` (`c` points outward, so `a_V = 0`); with it the filtered target stays inside the
//! ball (the filter's impulse response is non-negative), the velocity bound becomes a safety net, and
//! the output converges to the clipped command. A command beyond V is unreachable in any case.
//!
//! Smoothness: per sample, `c` changes by at most `T J` with
//! `J = sup||v_ddot_LP|| + k_r (sup||v_dot_LP|| + A)` (the filter bounds of [`super::lowpass`] with
//! `U = V`), and the clip to the A-ball is a projection onto a convex set, which never enlarges a
//! difference. So while the velocity bound is inactive, `a_ref` is continuous with jerk at most `J`
//! and `x_ref` is C2. When the bound engages (`v_ref` reaches the sphere while `a_LP` still points
//! outward), `a_ref` steps to the bound, as with any hard saturation; the tests measure this as rare
//! (4 engagements in 48 random 12 s runs, each a step below 4 % of A).

use serde::{Deserialize, Serialize};

use nalgebra::Vector3;

use super::lowpass::{LowPass2, LowPassCoefficients};

/// Gains and limits of Eq. 48, SI units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackingParams {
    /// `k_r` (1/s): tracking gain of the velocity error.
    pub k_r: f64,
    /// `V` (m/s): bound on `||v_ref||`.
    pub v_max: f64,
    /// `A` (m/s^2): bound on `||a_ref||`.
    pub a_max: f64,
    /// `tau` (s): time constant of each of the two cascaded first-order filters.
    pub tau: f64,
    /// `T` (s): sample time of the discrete controller.
    pub t_s: f64,
}

impl Default for TrackingParams {
    fn default() -> Self {
        TrackingParams {
            k_r: 2.0,
            v_max: 0.5,
            a_max: 0.5,
            tau: 0.2,
            t_s: 1e-3,
        }
    }
}

impl TrackingParams {
    /// Checks that every constant is finite and > 0.
    pub fn validate(&self) -> Result<(), String> {
        for (name, x) in [
            ("k_r", self.k_r),
            ("V", self.v_max),
            ("A", self.a_max),
            ("tau_r", self.tau),
            ("T", self.t_s),
        ] {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!(
                    "input shaper: {name} must be finite and > 0, got {x}"
                ));
            }
        }
        Ok(())
    }
}

/// Internal state of Eq. 48 at sample k.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackingState {
    pub filter: LowPass2<Vector3<f64>>,
    /// `x_ref(k)` (m).
    pub x_ref: Vector3<f64>,
    /// `v_ref(k)` (m/s).
    pub v_ref: Vector3<f64>,
}

impl TrackingState {
    /// At rest at position `x_0` (m), the filter at equilibrium on a zero command.
    pub fn at_rest(x_0: Vector3<f64>) -> Self {
        TrackingState {
            filter: LowPass2::at_rest(Vector3::zeros(), Vector3::zeros()),
            x_ref: x_0,
            v_ref: Vector3::zeros(),
        }
    }
}

/// Which limit of `sat` shortened the command at a sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Saturation {
    None,
    /// `||a_ref|| = A`.
    Acceleration,
    /// The discrete velocity bound `a_V`: `||v_ref(k+1)|| = V`.
    Velocity,
}

/// The reference at sample k; between samples the acceleration is held ([`TrackingSample::at`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackingSample {
    pub x_ref: Vector3<f64>,
    pub v_ref: Vector3<f64>,
    pub a_ref: Vector3<f64>,
    pub saturation: Saturation,
}

impl TrackingSample {
    /// The reference `sigma` seconds after the sample (0 <= sigma <= T), `a_ref` held.
    pub fn at(&self, sigma: f64) -> Self {
        TrackingSample {
            x_ref: self.x_ref + self.v_ref * sigma + self.a_ref * (0.5 * sigma * sigma),
            v_ref: self.v_ref + self.a_ref * sigma,
            ..*self
        }
    }
}

/// Clips `u` to `||u|| <= max`, keeping its direction; a non-finite `u` becomes zero.
pub fn clip_norm(u: &Vector3<f64>, max: f64) -> Vector3<f64> {
    let n = u.norm();
    if !n.is_finite() {
        Vector3::zeros()
    } else if n > max {
        u * (max / n)
    } else {
        *u
    }
}

/// The paper's `a_V`: largest `s >= 0` with `||v + T s d|| <= V` for the unit vector `d` (m/s^2).
pub fn velocity_bound(v: &Vector3<f64>, d: &Vector3<f64>, v_max: f64, t_s: f64) -> f64 {
    let p = v.dot(d);
    let w = v_max * v_max - v.norm_squared();
    let root = (p * p + w).max(0.0).sqrt();
    let step = if p > 0.0 { w / (p + root) } else { root - p };
    step.max(0.0) / t_s
}

/// `sat` of Eq. 48: scales `c` along its direction to satisfy `||a|| <= A` and `||v + T a|| <= V`.
pub fn saturate(
    c: &Vector3<f64>,
    v: &Vector3<f64>,
    p: &TrackingParams,
) -> (Vector3<f64>, Saturation) {
    let n = c.norm();
    if !(n.is_finite() && n > 0.0) {
        return (Vector3::zeros(), Saturation::None);
    }
    let d = c / n;
    let a_v = velocity_bound(v, &d, p.v_max, p.t_s);
    if n <= p.a_max && n <= a_v {
        (*c, Saturation::None)
    } else if a_v < p.a_max {
        (d * a_v, Saturation::Velocity)
    } else {
        (d * p.a_max, Saturation::Acceleration)
    }
}

/// Eq. 48 with its filter: a discrete system run at the sample time `T`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tracker {
    params: TrackingParams,
    coefficients: LowPassCoefficients,
    state: TrackingState,
}

impl Tracker {
    pub fn new(params: TrackingParams, state: TrackingState) -> Result<Self, String> {
        params.validate()?;
        Ok(Tracker {
            params,
            coefficients: LowPassCoefficients::new(params.tau, params.t_s)?,
            state,
        })
    }

    pub fn params(&self) -> &TrackingParams {
        &self.params
    }

    pub fn state(&self) -> &TrackingState {
        &self.state
    }

    /// Computes sample k with the command `v_cmd` (m/s) held until k+1, then advances to k+1.
    /// The returned sample does not depend on `v_cmd` (the filter delays it by one sample).
    pub fn sample(&mut self, v_cmd: &Vector3<f64>) -> TrackingSample {
        self.sample_with(v_cmd, |_, a| *a)
    }

    /// [`Tracker::sample`] with a further limit on the acceleration: `limit(state, a)` gets the
    /// state at k and `a = sat(c)` and returns the acceleration to apply (the tilt limit of
    /// [`super::tilt_limit`]); the sample reports the returned one.
    pub fn sample_with(
        &mut self,
        v_cmd: &Vector3<f64>,
        limit: impl FnOnce(&TrackingState, &Vector3<f64>) -> Vector3<f64>,
    ) -> TrackingSample {
        let p = &self.params;
        let s = &mut self.state;
        let c = s.filter.v_dot_lp + (s.filter.v_lp - s.v_ref) * p.k_r;
        let (a_sat, saturation) = saturate(&c, &s.v_ref, p);
        let a_ref = limit(s, &a_sat);
        let out = TrackingSample {
            x_ref: s.x_ref,
            v_ref: s.v_ref,
            a_ref,
            saturation,
        };
        s.x_ref += s.v_ref * p.t_s + a_ref * (0.5 * p.t_s * p.t_s);
        s.v_ref += a_ref * p.t_s;
        s.filter.step(&self.coefficients, clip_norm(v_cmd, p.v_max));
        out
    }
}
