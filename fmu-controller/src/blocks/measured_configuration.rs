//! `MeasuredConfiguration.fmu`: the measured cable configuration and its wrench matrix, the first
//! step of `SharedController`'s closed loop (Fig. 3), for the m = [`acts_interface::M`] cables:
//!
//!   b_i = W R_P ^P b_i,   n_i = (a_i - p - b_i) / ||a_i - p - b_i||                       (Eq. 1)
//!   W = [n_1 ... n_m; b_1 x n_1 ... b_m x n_m]                                            (Eq. 21)
//!
//! with the anchors at the quadrotors' centres of mass (Assumption 1), computed by
//! [`crate::model::kinematics::cable_from_anchor`] and
//! [`crate::model::kinematics::wrench_matrix_into`], the calls `SharedController::evaluate` makes.
//! A cable of zero length (a quadrotor at its attachment point) takes its reference direction
//! n_ref,i, as in `SharedController`.
//!
//! Parameters (fixed, the names `SharedController.fmu` gives them): `cable[i].b[1..3]` ^P b_i (m,
//! F_P).
//!
//! Inputs: the measured state (docs/interface.md) `payload.p[1..3]` (m, F_W), `payload.q[1..4]`
//! (w, x, y, z; F_P -> F_W, normalised before use), `quad[i].p[1..3]` (m, F_W); `cable[i].n_ref[1..3]`
//! (F_W, `InternalMotion.fmu`), read only for a cable of zero length.
//!
//! Outputs: `cable[i].n[1..3]` n_i (unit vector, F_W; what `QuadrotorController.fmu` reads as
//! `n[1..3]`) and `W[r,c]` (rows 1-3 unit-less, rows 4-6 in m; the input of
//! `TensionDistribution.fmu`). Static: cable i's direction and column i of W read the payload's
//! position and attitude and quadrotor i's position (and n_ref,i); ModelStructure says so
//! ([`column_inputs`]). FMU state: parameters and inputs.

use acts_interface::geometry::attachment_point;
use acts_interface::signals as sig;
use acts_interface::M;
use fmi_export::table::{indexed, Table};
use fmi_export::{place, ModelInfo};
use nalgebra::{DMatrix, Vector3};
use serde::{Deserialize, Serialize};

use super::{axis, StaticBlock, StaticFmu};
use crate::model::kinematics::{cable_from_anchor, wrench_matrix_into};
use crate::model::rotation::rotation_from_quaternion;

/// Eq. 1 and 21 with inputs and outputs (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeasuredConfiguration {
    /// ^P b_i (m), F_P.
    pub b_p: Vec<Vector3<f64>>,
    /// p (m), the raw (w, x, y, z) quaternion, a_i (m), n_ref,i: F_W.
    pub p: Vector3<f64>,
    pub q: [f64; 4],
    pub a: Vec<Vector3<f64>>,
    pub n_ref: Vec<Vector3<f64>>,
    /// n_i, b_i in F_W and W (6 x m).
    pub n: Vec<Vector3<f64>>,
    pub b_world: Vec<Vector3<f64>>,
    pub w: DMatrix<f64>,
}

/// `MeasuredConfiguration.fmu`'s model.
pub type MeasuredConfigurationFmu = StaticFmu<MeasuredConfiguration>;
type Fmu = MeasuredConfigurationFmu;

/// What cable i's direction and column i of W read.
pub fn column_inputs(i: usize) -> Vec<String> {
    let mut out: Vec<String> = (0..3).map(sig::payload_position).collect();
    out.extend((0..4).map(sig::payload_quaternion));
    out.extend((0..3).map(|k| sig::quad_position(i, k)));
    out.extend((0..3).map(|k| indexed("cable[#].n_ref[#]", &[i, k])));
    out
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn variables(t: &mut Table<Fmu>) {
    for i in 0..M { for k in 0..3 { t.fixed(indexed("cable[#].b[#]", &[i, k]), "m", "attachment point ^P b_i on the payload, F_P", place!(s.block.b_p[i][k])); } }
    for k in 0..3 { t.input(sig::payload_position(k), "m", format!("payload position p (origin of F_P), {}, F_W", axis(k)), place!(s.block.p[k])); }
    for (k, c) in ["w", "x", "y", "z"].iter().enumerate() { t.input(sig::payload_quaternion(k), "1", format!("payload attitude quaternion {c}, F_P -> F_W (normalised before use)"), place!(s.block.q[k])); }
    for i in 0..M { for k in 0..3 { t.input(sig::quad_position(i, k), "m", format!("quadrotor position a_i (anchor at its centre of mass), {}, F_W", axis(k)), place!(s.block.a[i][k])); } }
    for i in 0..M { for k in 0..3 { t.input(indexed("cable[#].n_ref[#]", &[i, k]), "1", format!("reference cable direction n_ref,i (used for a cable of zero length), {}, F_W", axis(k)), place!(s.block.n_ref[i][k])); } }
    for i in 0..M {
        let deps = column_inputs(i);
        for k in 0..3 { t.output(indexed("cable[#].n[#]", &[i, k]), "1", format!("measured cable direction n_i (Eq. 1), {}, F_W", axis(k)), &deps, move |s: &Fmu| s.block.n.get(i).and_then(|n| n.get(k)).copied().unwrap_or(f64::NAN)); }
    }
    for c in 0..M {
        let deps = column_inputs(c);
        for r in 0..6 {
            let (unit, what) = if r < 3 { ("1", "n_i") } else { ("m", "b_i x n_i") };
            t.output(indexed("W[#,#]", &[r, c]), unit, format!("wrench matrix W (Eq. 21), row {} ({what}), column {} (cable), F_W", r + 1, c + 1), &deps, move |s: &Fmu| s.block.w.get((r, c)).copied().unwrap_or(f64::NAN));
        }
    }
}

impl StaticBlock for MeasuredConfiguration {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "MeasuredConfiguration",
            format!(
                "Measured cable configuration of Masone & Stegagno (JIRS 2021) for {M} cables: \
                 n_i = (a_i - p - b_i) / ||a_i - p - b_i||, b_i = R ^P b_i (Eq. 1, anchors at the \
                 quadrotors' centres of mass), and the wrench matrix W = [n_i; b_i x n_i] (Eq. 21), F_W"
            ),
            0.002
        )
    }

    fn variables(t: &mut Table<StaticFmu<Self>>) {
        variables(t);
    }

    /// The nominal formation, the payload level at the origin, every quadrotor above its
    /// attachment point.
    fn nominal() -> Self {
        let b_p: Vec<Vector3<f64>> = (0..M)
            .map(|i| Vector3::from(attachment_point(i, M)))
            .collect();
        MeasuredConfiguration {
            a: b_p.iter().map(|b| b + Vector3::z()).collect(),
            b_p,
            p: Vector3::zeros(),
            q: [1.0, 0.0, 0.0, 0.0],
            n_ref: vec![Vector3::z(); M],
            n: vec![Vector3::z(); M],
            b_world: vec![Vector3::zeros(); M],
            w: DMatrix::zeros(6, M),
        }
    }

    fn check(&self) -> Result<(), String> {
        let lengths = [
            self.b_p.len(),
            self.a.len(),
            self.n_ref.len(),
            self.n.len(),
            self.b_world.len(),
        ];
        if lengths.iter().any(|n| *n != M) || self.w.shape() != (6, M) {
            return Err(format!(
                "{M} cables, but the block holds {lengths:?} (b, a, n_ref, n, b_world)"
            ));
        }
        Ok(())
    }

    fn evaluate(&mut self) {
        let r = rotation_from_quaternion(self.q);
        let cables = self
            .b_world
            .iter_mut()
            .zip(&self.b_p)
            .zip(&self.a)
            .zip(&self.n_ref);
        for ((((b, b_p), a), n_ref), n) in cables.zip(self.n.iter_mut()) {
            *b = r * b_p;
            *n = cable_from_anchor(a, &self.p, b)
                .map(|(n, _)| n)
                .unwrap_or(*n_ref);
        }
        wrench_matrix_into(&self.n, &self.b_world, &mut self.w);
    }
}
