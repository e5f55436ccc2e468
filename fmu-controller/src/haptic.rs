//! Haptic controller, Section 4.4, Eq. 47:
//!
//!   tau_HD = -k_1 q_dot - k_2 ([p_dot_hmn; omega_hmn] - [p_dot; omega])
//!
//! with k_1 >= 0 (damping, small for transparency) and k_2 > 0 (the information term: the mismatch
//! between commanded and executed payload velocity, F_W). tau_HD components 0-2 are forces (N),
//! 3-5 torques (N m) on the device.

use serde::{Deserialize, Serialize};

use nalgebra::Vector6;

/// Eq. 47 with its gains.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HapticController {
    /// k_1 >= 0 (N s/m on the device axes).
    pub k1: f64,
    /// k_2 > 0 (N s/m per unit of payload velocity mismatch).
    pub k2: f64,
}

impl Default for HapticController {
    fn default() -> Self {
        HapticController { k1: 0.1, k2: 2.0 }
    }
}

impl HapticController {
    /// tau_HD from the device velocity q_dot, the operator's command x_dot_hmn and the measured
    /// payload velocity x_dot = [p_dot; omega].
    pub fn wrench(
        &self,
        q_dot: &Vector6<f64>,
        x_dot_hmn: &Vector6<f64>,
        x_dot: &Vector6<f64>,
    ) -> Vector6<f64> {
        -q_dot * self.k1 - (x_dot_hmn - x_dot) * self.k2
    }
}
