//! The artificial potential U(delta) of Eq. 27-28 (Fig. 4b): zero for delta >= delta_max, growing
//! without bound as delta -> delta_min from the right.
//!
//! ```text
//!   U(delta) = min(U_max, k (1/(delta - delta_min) - 1/(delta_max - delta_min))^2)   delta_min < delta < delta_max
//!   U(delta) = 0                                                                       delta >= delta_max
//!   U(delta) = U_max                                                                   delta <= delta_min
//! ```
//!
//! `delta` (m) is the clearance between a sphere of the system and an obstacle. U is a speed (m/s):
//! Eq. 27 uses `-U d` directly as the payload velocity. Below the saturation U is C1 everywhere,
//! also at delta_max, where both the bracket and the derivative
//! `U' = -2k (1/(delta - delta_min) - 1/(delta_max - delta_min)) / (delta - delta_min)^2` vanish.
//! The saturation at `U_max` keeps the command finite (the pole at delta_min is not numeric). It
//! must stay well above the speeds the rest of the loop uses: Eq. 28 averages over the |C_i|
//! spheres of a cable and competes with the configuration tracking of Eq. 30, so a low U_max lets
//! a quadrotor be pushed inside delta_min (with U_max = 1 m/s it was, in the wall test of
//! tests/reference.rs; with 10 m/s the system keeps 0.26 m). The payload's p_dot_obs is clipped to
//! the input shaper's V in any case.

use serde::{Deserialize, Serialize};

/// Parameters of U, SI units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Potential {
    /// `k` (m^3/s): gain; U(delta_min + x) ~ k / x^2 near the pole.
    pub k: f64,
    /// `delta_min` (m): clearance at which U would be infinite.
    pub delta_min: f64,
    /// `delta_max` (m): range of influence; U = 0 beyond it.
    pub delta_max: f64,
    /// `U_max` (m/s): saturation of U.
    pub u_max: f64,
}

impl Default for Potential {
    /// 0.1 m..1 m band, U(0.5 m) ~ 0.19 m/s, saturated at 10 m/s (reached 0.1 m from delta_min).
    fn default() -> Self {
        Potential {
            k: 0.1,
            delta_min: 0.1,
            delta_max: 1.0,
            u_max: 10.0,
        }
    }
}

impl Potential {
    /// Finite constants with k > 0, U_max > 0 and 0 <= delta_min < delta_max.
    pub fn validate(&self) -> Result<(), String> {
        let finite = [self.k, self.delta_min, self.delta_max, self.u_max]
            .iter()
            .all(|x| x.is_finite());
        if !finite || self.k <= 0.0 || self.u_max <= 0.0 {
            return Err("potential: k and U_max must be finite and > 0".into());
        }
        if !(self.delta_min >= 0.0 && self.delta_min < self.delta_max) {
            return Err(format!(
                "potential: need 0 <= delta_min < delta_max, got {} and {} m",
                self.delta_min, self.delta_max
            ));
        }
        Ok(())
    }

    /// U(delta) (m/s); NaN clearance gives U_max (treat the unknown as the worst case).
    pub fn value(&self, delta: f64) -> f64 {
        if delta >= self.delta_max {
            return 0.0;
        }
        let x = delta - self.delta_min;
        // NaN fails this test too: treat an unknown clearance as the worst case.
        if x.is_nan() || x <= 0.0 {
            return self.u_max;
        }
        let bracket = 1.0 / x - 1.0 / (self.delta_max - self.delta_min);
        (self.k * bracket * bracket).min(self.u_max)
    }

    /// dU/d delta (1/s), 0 where U is saturated or zero.
    pub fn derivative(&self, delta: f64) -> f64 {
        let x = delta - self.delta_min;
        if delta >= self.delta_max || x.is_nan() || x <= 0.0 || self.value(delta) >= self.u_max {
            return 0.0;
        }
        let bracket = 1.0 / x - 1.0 / (self.delta_max - self.delta_min);
        -2.0 * self.k * bracket / (x * x)
    }
}
