//! The operator's hand and arm holding the stylus: a mass-spring-damper (the arm's endpoint
//! impedance about the position the person means to hold) coupled to the stylus through the grip
//! (a spring-damper: finger pads and skin).
//!
//! ```text
//!   m_h x_h_ddot = k_arm (q_d - x_h) - b_arm x_h_dot - f_grip
//!   f_grip       = k_grip (x_h - q) + b_grip (x_h_dot - q_dot)      (the force on the stylus)
//! ```
//!
//! `x_h`, `q_d`, `q` in m, `F_HD` (the device frame). Values (defaults) from the human-arm
//! literature, for a hand holding a stylus-based 3-axis device:
//!
//! | symbol | default | source |
//! |---|---|---|
//! | `m_h` | 0.55 kg | van Beek et al., Sci. Rep. 5:18004 (2015), arm endpoint at a HapticMaster: M = 0.554 kg, B = 6.45 N.s/m, K = 135 N/m (their Fig. 3 trial); Fu & Cavusoglu, ICRA 2010 (stylus on a 3-DoF Phantom) report the same orders |
//! | `b_arm` | 6.5 N.s/m | van Beek et al. 2015 |
//! | `k_arm` | 135 N/m | van Beek et al. 2015 (a relaxed posture; stiffer when co-contracting) |
//! | `k_grip` | 400 N/m | chosen in the range of pen-hold hand impedance (Israr, Choi & Tan, IROS 2006; Hasser & Cutkosky 2002, pinch grasp): a compliant pad, 2 mm of skin under 0.8 N |
//! | `b_grip` | 2 N.s/m | chosen: grip damping ratio about 0.4 against the 45 g stylus |

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The hand's impedance (fixed parameters).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HandParams {
    /// Hand and forearm mass at the endpoint `m_h` (kg).
    pub m_h: f64,
    /// Arm endpoint stiffness `k_arm` (N/m) about the intended position.
    pub k_arm: f64,
    /// Arm endpoint damping `b_arm` (N.s/m).
    pub b_arm: f64,
    /// Grip stiffness `k_grip` (N/m) between hand and stylus.
    pub k_grip: f64,
    /// Grip damping `b_grip` (N.s/m).
    pub b_grip: f64,
    /// Longest internal integration step (s).
    pub dt_max: f64,
}

impl Default for HandParams {
    /// The module table's values.
    fn default() -> Self {
        HandParams {
            m_h: 0.55,
            k_arm: 135.0,
            b_arm: 6.5,
            k_grip: 400.0,
            b_grip: 2.0,
            dt_max: 2.5e-4,
        }
    }
}

impl HandParams {
    pub fn validate(&self) -> Result<(), String> {
        let positive = [self.m_h, self.k_arm, self.k_grip, self.dt_max]
            .iter()
            .all(|x| x.is_finite() && *x > 0.0);
        let non_negative = [self.b_arm, self.b_grip]
            .iter()
            .all(|x| x.is_finite() && *x >= 0.0);
        if positive && non_negative {
            Ok(())
        } else {
            Err(format!("operator hand: need m_h, k_arm, k_grip, dt_max > 0 and b_arm, b_grip >= 0, got {self:?}"))
        }
    }
}

/// The hand's state: position (m) and velocity (m/s), `F_HD`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct HandState {
    pub x: Vector3<f64>,
    pub x_dot: Vector3<f64>,
}

impl HandState {
    /// The hand at rest holding the stylus at `q` without squeezing it.
    pub fn holding(q: Vector3<f64>) -> Self {
        HandState {
            x: q,
            x_dot: Vector3::zeros(),
        }
    }

    /// `f_grip` (N, `F_HD`): the force the hand applies to the stylus at `q` moving at `q_dot`.
    pub fn grip_force(
        &self,
        p: &HandParams,
        q: &Vector3<f64>,
        q_dot: &Vector3<f64>,
    ) -> Vector3<f64> {
        (self.x - q) * p.k_grip + (self.x_dot - q_dot) * p.b_grip
    }

    /// Advances the hand over `h` (s) towards `q_d` with the stylus at `q`, `q_dot` held;
    /// semi-implicit Euler in `ceil(h / dt_max)` steps (the arm and grip damping implicit).
    pub fn advance(
        &mut self,
        p: &HandParams,
        q_d: &Vector3<f64>,
        q: &Vector3<f64>,
        q_dot: &Vector3<f64>,
        h: f64,
    ) {
        if !(h.is_finite() && h > 0.0) {
            return;
        }
        // The same count for h = k dt_max whether the importer's h is a few ulps above it (libcosim's
        // integer nanoseconds) or not (fmpy's k h): 1e-9 of a substep is never a real remainder.
        let n = (h / p.dt_max - 1e-9).ceil().clamp(1.0, 1e6);
        let dt = h / n;
        // n <= 1e6: fits a u32.
        for _ in 0..(n as u32) {
            let spring = (q_d - self.x) * p.k_arm - (self.x - q) * p.k_grip + q_dot * p.b_grip;
            self.x_dot = (self.x_dot * p.m_h + spring * dt) / (p.m_h + dt * (p.b_arm + p.b_grip));
            self.x += self.x_dot * dt;
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn holding_a_fixed_stylus_the_hand_settles_on_the_series_springs() {
        let p = HandParams::default();
        let mut hand = HandState::holding(Vector3::zeros());
        let q_d = Vector3::new(0.08, 0.0, -0.02);
        for _ in 0..2000 {
            hand.advance(&p, &q_d, &Vector3::zeros(), &Vector3::zeros(), 2e-3);
        }
        // Series springs: f = k_arm k_grip / (k_arm + k_grip) q_d.
        let k = p.k_arm * p.k_grip / (p.k_arm + p.k_grip);
        let f = hand.grip_force(&p, &Vector3::zeros(), &Vector3::zeros());
        assert!((f - q_d * k).norm() < 1e-6, "{f}");
    }

    #[test]
    fn a_released_hand_comes_to_rest() {
        let p = HandParams::default();
        let mut hand = HandState {
            x: Vector3::new(0.05, 0.0, 0.0),
            x_dot: Vector3::new(0.0, 1.0, 0.0),
        };
        let q = Vector3::new(0.05, 0.0, 0.0);
        for _ in 0..5000 {
            hand.advance(&p, &q, &q, &Vector3::zeros(), 2e-3);
        }
        assert!(hand.x_dot.norm() < 1e-6 && (hand.x - q).norm() < 1e-6);
    }
}
