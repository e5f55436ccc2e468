//! `AnchorReferences.fmu`: the anchor (quadrotor) references of Section 3.1 with constant cable
//! lengths (Assumption 2), Eq. 2, 4, 5, for the m = [`acts_interface::M`] cables of this build:
//!
//!   a_ref,i      = p_ref + b_i + n_ref,i rho_i                                               (Eq. 2)
//!   a_dot_ref,i  = p_dot_ref + omega_ref x b_i + n_dot_ref,i rho_i                            (Eq. 4)
//!   a_ddot_ref,i = p_ddot_ref + omega_dot_ref x b_i + omega_ref x (omega_ref x b_i)
//!                  + n_ddot_ref,i rho_i                                                       (Eq. 5)
//!
//! with b_i = R_ref ^P b_i, computed by [`crate::reference::anchors_into`], the call the reference
//! chain of `SharedController` makes. One FMU for all cables, unlike `QuadrotorController`: the
//! parameters are the formation's (`cable[i].b[k]`, `cable.length`, the names
//! `SharedController.fmu` uses) and the payload reference is shared by every cable, so the block
//! is the formation's, with m fixed at build time (`ACTS_QUADROTORS`); ModelStructure still says
//! that anchor i reads only cable i's direction.
//!
//! Parameters (fixed): `cable[i].b[1..3]` the attachment point ^P b_i (m, F_P), `cable.length`
//! rho_i (m, every cable).
//!
//! Inputs (the payload reference of the trajectory generator, the same names as
//! `TaskSpaceController.fmu`'s, and N_ref of the internal motions, Eq. 29-30):
//! - `p_ref[1..3]` (m), F_W; `R_ref[r,c]` W R_P,ref (unit-less, row r, column c);
//!   `x_dot_ref[1..6]` [p_dot_ref; omega_ref] (m/s, rad/s), `x_ddot_ref[1..6]`
//!   [p_ddot_ref; omega_dot_ref] (m/s2, rad/s2), F_W;
//! - `cable[i].n_ref[1..3]` (unit-less), `cable[i].n_dot_ref[1..3]` (1/s),
//!   `cable[i].n_ddot_ref[1..3]` (1/s2): the reference cable direction and its derivatives, F_W.
//!
//! Outputs, per quadrotor (the names `QuadrotorController.fmu` reads): `quad[i].a_ref[1..3]` (m),
//! `quad[i].a_dot_ref[1..3]` (m/s), `quad[i].a_ddot_ref[1..3]` (m/s2), F_W. Static: component k of
//! anchor i reads component k of the translational reference and of cable i's direction (or its
//! derivative), the rows of R_ref and the components of omega_ref, omega_dot_ref the cross
//! products reach ([`anchor_inputs`]). FMU state: parameters and inputs.

use acts_interface::geometry::{attachment_point, CABLE_LENGTH};
use acts_interface::M;
use fmi_export::table::{indexed, Table};
use fmi_export::{place, ModelInfo, Variability, Variable};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::{axis, StaticBlock, StaticFmu};
use crate::input_shaper::Saturation;
use crate::reference::{anchors_into, AnchorReference, CableReference, PayloadReference};

/// Eq. 2, 4, 5 for every cable with its inputs and outputs (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnchorReferences {
    /// ^P b_i (m), F_P, one per cable.
    pub b_p: Vec<Vector3<f64>>,
    /// rho_i (m), one per cable.
    pub rho: Vec<f64>,
    /// The payload reference, F_W (its roll-pitch-yaw and saturation flags are not read).
    pub payload: PayloadReference,
    /// N_ref: n_ref,i and its derivatives, F_W (the other fields are not read).
    pub cables: Vec<CableReference>,
    /// a_ref,i and its derivatives (m, m/s, m/s2), F_W.
    pub anchors: Vec<AnchorReference>,
}

/// `AnchorReferences.fmu`'s model.
pub type AnchorReferencesFmu = StaticFmu<AnchorReferences>;
type Fmu = AnchorReferencesFmu;

/// What derivative order `d` (0 position, 1 velocity, 2 acceleration) is called in names.
const ORDERS: [&str; 3] = ["", "_dot", "_ddot"];

fn order(d: usize) -> &'static str {
    ORDERS.get(d).copied().unwrap_or("?")
}

/// What component k of anchor i's derivative `d` reads (Eq. 2, 4, 5 written out per component):
/// component k of the translational reference and of n_ref,i's derivative d; R_ref rows l != k
/// and omega_ref (or omega_dot_ref) components l != k for a cross product omega x b (d >= 1:
/// ([w]x b)_k reads w_l, b_l for l != k); every row of R_ref and every omega_ref component for
/// omega x (omega x b) (d = 2).
pub fn anchor_inputs(i: usize, d: usize, k: usize) -> Vec<String> {
    let translation = ["p_ref[#]", "x_dot_ref[#]", "x_ddot_ref[#]"];
    let mut out = vec![
        indexed(translation.get(d).copied().unwrap_or("?"), &[k]),
        indexed(&format!("cable[#].n{}_ref[#]", order(d)), &[i, k]),
    ];
    let rows: Vec<usize> = match d {
        0 => vec![k],
        1 => (0..3).filter(|l| *l != k).collect(),
        _ => (0..3).collect(),
    };
    out.extend(
        rows.iter()
            .flat_map(|r| (0..3).map(move |c| indexed("R_ref[#,#]", &[*r, c]))),
    );
    let others = (0..3).filter(move |l| *l != k);
    match d {
        0 => {}
        1 => out.extend(others.map(|l| indexed("x_dot_ref[#]", &[l + 3]))),
        _ => {
            out.extend(others.map(|l| indexed("x_ddot_ref[#]", &[l + 3])));
            out.extend((3..6).map(|l| indexed("x_dot_ref[#]", &[l])));
        }
    }
    out
}

/// `cable.length` reads the first cable's rho_i (m).
fn cable_length(s: &Fmu) -> f64 {
    s.block.rho.first().copied().unwrap_or(f64::NAN)
}

/// `cable.length` is one length for every cable: a set writes all.
fn set_cable_length(s: &mut Fmu, x: f64) {
    s.block.rho.iter_mut().for_each(|r| *r = x)
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.push(Variable::real("cable.length", cable_length).set_real(set_cable_length).parameter(Variability::Fixed).unit("m").describe("cable length rho_i (all cables)")).min(0.0);
    for i in 0..M { for k in 0..3 { t.fixed(indexed("cable[#].b[#]", &[i, k]), "m", "attachment point ^P b_i on the payload, F_P", place!(s.block.b_p[i][k])); } }
}

#[rustfmt::skip]
fn reference_inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(indexed("p_ref[#]", &[k]), "m", format!("payload reference position p_ref, {}, F_W", axis(k)), place!(s.block.payload.p[k])); }
    for r in 0..3 { for c in 0..3 { t.input(indexed("R_ref[#,#]", &[r, c]), "1", format!("payload reference attitude W R_P,ref, row {}, column {}", r + 1, c + 1), place!(s.block.payload.r[(r, c)])); } }
    for k in 0..3 { t.input(indexed("x_dot_ref[#]", &[k]), "m/s", format!("payload reference velocity p_dot_ref, {}, F_W", axis(k)), place!(s.block.payload.p_dot[k])); }
    for k in 0..3 { t.input(indexed("x_dot_ref[#]", &[k + 3]), "rad/s", format!("payload reference angular velocity omega_ref, {}, F_W", axis(k)), place!(s.block.payload.omega[k])); }
    for k in 0..3 { t.input(indexed("x_ddot_ref[#]", &[k]), "m/s2", format!("payload reference acceleration p_ddot_ref, {}, F_W", axis(k)), place!(s.block.payload.p_ddot[k])); }
    for k in 0..3 { t.input(indexed("x_ddot_ref[#]", &[k + 3]), "rad/s2", format!("payload reference angular acceleration omega_dot_ref, {}, F_W", axis(k)), place!(s.block.payload.omega_dot[k])); }
}

#[rustfmt::skip]
fn cable_inputs(t: &mut Table<Fmu>) {
    for i in 0..M {
        for k in 0..3 { t.input(indexed("cable[#].n_ref[#]", &[i, k]),      "1",    format!("reference cable direction n_ref,i, {}, F_W", axis(k)),      place!(s.block.cables[i].n[k])); }
        for k in 0..3 { t.input(indexed("cable[#].n_dot_ref[#]", &[i, k]),  "1/s",  format!("its derivative n_dot_ref,i, {}, F_W", axis(k)),          place!(s.block.cables[i].n_dot[k])); }
        for k in 0..3 { t.input(indexed("cable[#].n_ddot_ref[#]", &[i, k]), "1/s2", format!("its second derivative n_ddot_ref,i, {}, F_W", axis(k)), place!(s.block.cables[i].n_ddot[k])); }
    }
}

/// Component k of derivative d of anchor i; NaN where absent.
fn anchor(s: &Fmu, i: usize, d: usize, k: usize) -> f64 {
    let a = match s.block.anchors.get(i) {
        Some(a) => a,
        None => return f64::NAN,
    };
    let v = match d {
        0 => &a.chi,
        1 => &a.chi_dot,
        _ => &a.chi_ddot,
    };
    v.get(k).copied().unwrap_or(f64::NAN)
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    let units = ["m", "m/s", "m/s2"];
    let what = ["anchor reference a_ref,i (Eq. 2)", "anchor reference velocity a_dot_ref,i (Eq. 4)", "anchor reference acceleration a_ddot_ref,i (Eq. 5)"];
    for i in 0..M {
        for (d, (unit, what)) in units.iter().zip(what).enumerate() {
            for k in 0..3 { t.output(indexed(&format!("quad[#].a{}_ref[#]", order(d)), &[i, k]), unit, format!("{what}, {}, F_W", axis(k)), &anchor_inputs(i, d, k), move |s: &Fmu| anchor(s, i, d, k)); }
        }
    }
}

impl StaticBlock for AnchorReferences {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "AnchorReferences",
            format!(
            "Anchor references of Masone & Stegagno (JIRS 2021), Eq. 2, 4, 5, for {M} cables: the \
             quadrotor positions, velocities and accelerations that realise the payload reference \
             and the reference cable directions with constant cable lengths: a_ref,i = p_ref + b_i \
             + n_ref,i rho_i (Eq. 2), a_dot_ref,i = p_dot_ref + omega_ref x b_i + n_dot_ref,i rho_i \
             (Eq. 4), a_ddot_ref,i = p_ddot_ref + omega_dot_ref x b_i + omega_ref x (omega_ref x \
             b_i) + n_ddot_ref,i rho_i (Eq. 5), b_i = R_ref ^P b_i, F_W"),
            0.002
        )
    }

    fn variables(t: &mut Table<StaticFmu<Self>>) {
        parameters(t);
        reference_inputs(t);
        cable_inputs(t);
        outputs(t);
    }

    /// The nominal formation (docs/interface.md), the payload held at the origin, every cable
    /// vertical.
    fn nominal() -> Self {
        let zero = Vector3::zeros();
        let payload = PayloadReference {
            p: zero,
            p_dot: zero,
            p_ddot: zero,
            r: Matrix3::identity(),
            rpy: zero,
            omega: zero,
            omega_dot: zero,
            saturation_trn: Saturation::None,
            saturation_rot: Saturation::None,
        };
        let vertical = CableReference {
            n: Vector3::z(),
            ..CableReference::default()
        };
        AnchorReferences {
            b_p: (0..M)
                .map(|i| Vector3::from(attachment_point(i, M)))
                .collect(),
            rho: vec![CABLE_LENGTH; M],
            payload,
            cables: vec![vertical; M],
            anchors: vec![AnchorReference::default(); M],
        }
    }

    fn check(&self) -> Result<(), String> {
        let lengths = [
            self.b_p.len(),
            self.rho.len(),
            self.cables.len(),
            self.anchors.len(),
        ];
        if lengths.iter().any(|n| *n != M) {
            return Err(format!(
                "{M} cables, but the block holds {lengths:?} (b, rho, N_ref, anchors)"
            ));
        }
        match self.rho.iter().find(|r| r.is_nan() || **r <= 0.0) {
            Some(r) => Err(format!("Eq. 2 needs cable.length > 0, got {r} m")),
            None => Ok(()),
        }
    }

    fn evaluate(&mut self) {
        anchors_into(
            &self.payload,
            &self.b_p,
            &self.rho,
            &self.cables,
            &mut self.anchors,
        );
    }
}
