//! `HapticFeedback.fmu`: the haptic controller of Section 4.4, Eq. 47, alone:
//!
//!   tau_HD = -k_1 q_dot - k_2 ([p_dot_hmn; omega_hmn] - [p_dot; omega])
//!
//! the wrench the haptic device renders: damping of the device's own motion (k_1, small for
//! transparency) plus the mismatch between the payload velocity the operator commands and the one
//! the payload executes (k_2), which tells the operator what the autonomy changed (the DIB slowing
//! the payload, obstacle avoidance pushing it).
//!
//! Parameters (tunable, the names `SharedController.fmu` uses): `haptic.k1` = k_1 >= 0 (N.s/m),
//! `haptic.k2` = k_2 > 0 (N.s/m).
//!
//! Inputs:
//! - `haptic.q_dot[1..6]`: device velocity q_dot, tip linear (m/s, 1-3) then angular (rad/s, 4-6);
//! - `p_dot_hmn[1..3]`: the operator's commanded payload velocity (m/s), F_W;
//! - `omega_hmn[1..3]`: the operator's commanded payload angular velocity (rad/s), F_W (the
//!   roll-pitch-yaw rates of Sec. 4.1.1 mapped into F_W at the reference attitude, as
//!   `SharedController` does before Eq. 47);
//! - `payload.v[1..3]`, `payload.omega[1..3]`: the measured payload twist [p_dot; omega] (m/s,
//!   rad/s), F_W (docs/interface.md).
//!
//! Outputs: `haptic.tau[1..6]` = tau_HD, force (N, 1-3) then torque (N.m, 4-6) on the device.
//! Static: every output depends directly on q_dot, the command and the measured twist of the same
//! component (ModelStructure lists exactly those three inputs). FMU state: gains and inputs.

use fmi_export::table::{indexed, Table};
use fmi_export::{place, ModelInfo};
use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use super::{axis, split_unit, StaticBlock, StaticFmu};
use crate::haptic::HapticController;
use acts_interface::signals as sig;

/// Eq. 47 with its inputs and output (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HapticFeedback {
    /// k_1, k_2 of Eq. 47.
    pub gains: HapticController,
    /// q_dot of the device (m/s, rad/s).
    pub q_dot: Vector6<f64>,
    /// [p_dot_hmn; omega_hmn] (m/s, rad/s), F_W.
    pub x_dot_hmn: Vector6<f64>,
    /// [p_dot; omega] measured (m/s, rad/s), F_W.
    pub x_dot: Vector6<f64>,
    /// tau_HD (N, N.m).
    pub tau: Vector6<f64>,
}

/// `HapticFeedback.fmu`'s model.
pub type HapticFeedbackFmu = StaticFmu<HapticFeedback>;
type Fmu = HapticFeedbackFmu;

/// The name of component k (0-based) of the commanded twist [p_dot_hmn; omega_hmn].
fn command_name(k: usize) -> String {
    match k {
        0..=2 => indexed("p_dot_hmn[#]", &[k]),
        _ => indexed("omega_hmn[#]", &[k - 3]),
    }
}

/// The name of component k (0-based) of the measured twist [p_dot; omega].
fn twist_name(k: usize) -> String {
    match k {
        0..=2 => sig::payload_velocity(k),
        _ => sig::payload_angular_velocity(k - 3),
    }
}

fn command_text(k: usize) -> String {
    let what = if k < 3 {
        "velocity p_dot_hmn"
    } else {
        "angular velocity omega_hmn"
    };
    format!(
        "operator's commanded payload {what}, {}, F_W (Eq. 47)",
        axis(k)
    )
}

fn twist_text(k: usize) -> String {
    let what = if k < 3 {
        "velocity p_dot"
    } else {
        "angular velocity omega"
    };
    format!("measured payload {what}, {}, F_W (Eq. 47)", axis(k))
}

fn tau_text(k: usize) -> String {
    let what = if k < 3 { "force" } else { "torque" };
    format!("haptic wrench tau_HD (Eq. 47), {what} {}", axis(k))
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn variables(t: &mut Table<Fmu>) {
    t.tunable("haptic.k1", "N.s/m", "Eq. 47 damping k_1 >= 0",      place!(s.block.gains.k1)).min(0.0);
    t.tunable("haptic.k2", "N.s/m", "Eq. 47 mismatch gain k_2 > 0", place!(s.block.gains.k2)).min(0.0);
    for k in 0..6 { t.input(sig::haptic_q_dot(k), split_unit(k, "m/s", "rad/s"), format!("haptic device tip velocity q_dot[{}] (Eq. 47)", k + 1), place!(s.block.q_dot[k])); }
    for k in 0..6 { t.input(command_name(k), split_unit(k, "m/s", "rad/s"), command_text(k), place!(s.block.x_dot_hmn[k])); }
    for k in 0..6 { t.input(twist_name(k), split_unit(k, "m/s", "rad/s"), twist_text(k), place!(s.block.x_dot[k])); }
    for k in 0..6 {
        let deps = [sig::haptic_q_dot(k), command_name(k), twist_name(k)];
        t.output(sig::haptic_force(k), split_unit(k, "N", "N.m"), tau_text(k), &deps, move |s: &Fmu| s.block.tau.get(k).copied().unwrap_or(f64::NAN));
    }
}

impl StaticBlock for HapticFeedback {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "HapticFeedback",
            "Haptic feedback of Masone & Stegagno (JIRS 2021), Eq. 47: the device wrench tau_HD \
             from its velocity and the mismatch between commanded and measured payload twist: \
             tau_HD = -k_1 q_dot - k_2 ([p_dot_hmn; omega_hmn] - [p_dot; omega]), F_W",
            0.002
        )
    }

    fn variables(t: &mut Table<StaticFmu<Self>>) {
        variables(t)
    }

    fn nominal() -> Self {
        HapticFeedback {
            gains: HapticController::default(),
            q_dot: Vector6::zeros(),
            x_dot_hmn: Vector6::zeros(),
            x_dot: Vector6::zeros(),
            tau: Vector6::zeros(),
        }
    }

    fn check(&self) -> Result<(), String> {
        let HapticController { k1, k2 } = self.gains;
        if k1 >= 0.0 && k2 > 0.0 {
            Ok(())
        } else {
            Err(format!(
                "Eq. 47 needs k_1 >= 0 and k_2 > 0, got haptic.k1 = {k1}, haptic.k2 = {k2}"
            ))
        }
    }

    fn evaluate(&mut self) {
        self.tau = self.gains.wrench(&self.q_dot, &self.x_dot_hmn, &self.x_dot);
    }
}
