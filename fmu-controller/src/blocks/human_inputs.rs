//! `HumanInputs.fmu`: the human inputs of Section 4.1.1, the operator's command as the reference
//! generator uses it, computed by [`crate::inputs::HumanCommand::to_inputs`], the call the
//! reference chain of `SharedController` makes:
//!
//!   omega_hmn = E(v_ref) v_dot_hmn,   E(v) = [ cos(psi) cos(theta)  -sin(psi)  0 ]
//!                                            [ sin(psi) cos(theta)   cos(psi)  0 ]
//!                                            [ -sin(theta)           0         1 ]
//!
//! with v_ref = (phi, theta, psi) the roll-pitch-yaw angles (Z-Y-X) of the payload's reference
//! attitude W R_P,ref (the command moves the reference), p_dot_hmn passed on, and ^P eta_dot_hmn
//! the elevation rate of every cable (the broadcast of Section 4.1.1). A non-finite command
//! component becomes zero, so that a broken device cannot inject NaN into the references.
//!
//! No parameters. Inputs (the operator's command, the names of docs/interface.md and
//! `SharedController.fmu`): `hmn.v[1..3]` p_dot_hmn (m/s, F_W), `hmn.rpy_rate[1..3]` v_dot_hmn
//! (rad/s, roll-pitch-yaw rates), `hmn.eta_rate` ^P eta_dot_hmn (rad/s, F_P); `R_ref[r,c]` W R_P,ref
//! (unit-less, row r, column c: the output of `PayloadTrajectory.fmu`).
//!
//! Outputs (the names `DynamicInputBoundary.fmu`, `HapticFeedback.fmu` and `InternalMotion.fmu`
//! read): `p_dot_hmn[1..3]` (m/s), `omega_hmn[1..3]` (rad/s), F_W; `eta_dot_hmn` (rad/s, F_P).
//! Static: `p_dot_hmn[k]` reads `hmn.v[k]`, `eta_dot_hmn` `hmn.eta_rate`, `omega_hmn[k]` the rates
//! and the entries of R_ref its row of E(v) reads ([`omega_inputs`]: theta from R_ref[3,1], psi from
//! R_ref[2,1] and R_ref[1,1]). FMU state: the inputs.

use fmi_export::table::{indexed, Table};
use fmi_export::{place, ModelInfo};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::{axis, StaticBlock, StaticFmu};
use crate::inputs::{HumanCommand, HumanInputs as Converted};
use crate::model::rotation::rpy_from_rotation;
use acts_interface::signals as sig;

/// Section 4.1.1 with its inputs and outputs (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HumanInputs {
    /// p_dot_hmn (m/s, F_W), v_dot_hmn (rad/s), ^P eta_dot_hmn (rad/s).
    pub p_dot: Vector3<f64>,
    pub rpy_rate: Vector3<f64>,
    pub eta_rate: f64,
    /// W R_P,ref.
    pub r_ref: Matrix3<f64>,
    pub out: Converted,
}

/// `HumanInputs.fmu`'s model.
pub type HumanInputsFmu = StaticFmu<HumanInputs>;
type Fmu = HumanInputsFmu;

/// What omega_hmn[k] reads: the rates with a non-zero entry in row k of E(v), and the entries of
/// R_ref that nalgebra's Z-Y-X angles read for theta (R[3,1]) and, in rows 1-2, psi (R[2,1], R[1,1]).
pub fn omega_inputs(k: usize) -> Vec<String> {
    let rate = |j: usize| sig::hmn_rpy_rate(j);
    let entry = |r: usize, c: usize| indexed("R_ref[#,#]", &[r, c]);
    match k {
        0 | 1 => vec![rate(0), rate(1), entry(0, 0), entry(1, 0), entry(2, 0)],
        _ => vec![rate(0), rate(2), entry(2, 0)],
    }
}

fn at(v: &Vector3<f64>, k: usize) -> f64 {
    v.get(k).copied().unwrap_or(f64::NAN)
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(sig::hmn_velocity(k), "m/s", format!("operator's commanded payload velocity p_dot_hmn, {}, F_W", axis(k)), place!(s.block.p_dot[k])); }
    for (k, a) in ["roll", "pitch", "yaw"].iter().enumerate() { t.input(sig::hmn_rpy_rate(k), "rad/s", format!("operator's commanded payload {a} rate v_dot_hmn (Z-Y-X)"), place!(s.block.rpy_rate[k])); }
    t.input(sig::HMN_ELEVATION_RATE, "rad/s", "operator's commanded elevation rate ^P eta_dot_hmn, F_P, every cable", place!(s.block.eta_rate));
    for r in 0..3 { for c in 0..3 { t.input(indexed("R_ref[#,#]", &[r, c]), "1", format!("payload reference attitude W R_P,ref, row {}, column {}", r + 1, c + 1), place!(s.block.r_ref[(r, c)])); } }
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.output(indexed("p_dot_hmn[#]", &[k]), "m/s", format!("human translation input p_dot_hmn, {}, F_W", axis(k)), &[sig::hmn_velocity(k)], move |s: &Fmu| at(&s.block.out.p_dot, k)); }
    for k in 0..3 { t.output(indexed("omega_hmn[#]", &[k]), "rad/s", format!("human rotation input omega_hmn = E(v_ref) v_dot_hmn, {}, F_W", axis(k)), &omega_inputs(k), move |s: &Fmu| at(&s.block.out.omega, k)); }
    t.output("eta_dot_hmn", "rad/s", "human elevation rate ^P eta_dot_hmn, F_P, every cable", &[sig::HMN_ELEVATION_RATE], |s: &Fmu| s.block.out.eta_dot);
}

impl StaticBlock for HumanInputs {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "HumanInputs",
            "Human inputs of Masone & Stegagno (JIRS 2021), Section 4.1.1: the operator's command \
             [p_dot_hmn; v_dot_hmn] and ^P eta_dot_hmn as the reference generator uses them: \
             omega_hmn = E(v_ref) v_dot_hmn at the roll-pitch-yaw angles v_ref of the payload \
             reference W R_P,ref, E(v) = [c(psi) c(theta), -s(psi), 0; s(psi) c(theta), c(psi), 0; \
             -s(theta), 0, 1]; p_dot_hmn (F_W) and the elevation rate (F_P, every cable) passed on",
            0.002
        )
    }

    fn variables(t: &mut Table<StaticFmu<Self>>) {
        inputs(t);
        outputs(t);
    }

    /// No command, the reference level.
    fn nominal() -> Self {
        HumanInputs {
            p_dot: Vector3::zeros(),
            rpy_rate: Vector3::zeros(),
            eta_rate: 0.0,
            r_ref: Matrix3::identity(),
            out: Converted::default(),
        }
    }

    fn check(&self) -> Result<(), String> {
        Ok(())
    }

    fn evaluate(&mut self) {
        let cmd = HumanCommand {
            p_dot: self.p_dot,
            v_dot: self.rpy_rate,
            eta_dot: self.eta_rate,
        };
        self.out = cmd.to_inputs(&rpy_from_rotation(&self.r_ref));
    }
}
