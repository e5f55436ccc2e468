//! `DynamicInputBoundary.fmu`: the dynamic input boundary of Section 4.2.3 (Eq. 31-34) for the
//! m = [`acts_interface::M`] cables of this build, over [`crate::reference::Dib::filter`], the call
//! the reference chain of `SharedController` makes:
//!
//!   d_trn = (p_dot_hmn + p_dot_obs) / ||.||,  d_rot = omega_hmn / ||.||                   (Eq. 31)
//!   r_trn = f(d_trn, N_ref) / f(d_trn, N_des),  r_rot = tau(d_rot, N_ref) / tau(d_rot, N_des)
//!   p_dot_DIB = 0 if r_trn <= eps_trn, else p_dot_hmn + p_dot_obs                       (Eq. 33)
//!   omega_DIB = 0 if r_rot <= eps_rot, else omega_hmn                                   (Eq. 34)
//!
//! f and tau (Eq. 32) in the reading the `dib.reading` parameter selects: 0 the box bound as
//! printed (tensions in [t_min, t_max], no equilibrium), 1 the wrench-feasible LP that also keeps
//! the gravity balance of the hover wrench [0, 0, m_P g, 0, 0, 0] (Clarabel). A ratio is 1 where it
//! is undefined (zero command, nothing attainable in N_des).
//!
//! Parameters (fixed, the names `SharedController.fmu` uses): `dib.eps_trn`, `dib.eps_rot` in
//! (0, 1); `dib.reading`; `tension.t_min`, `tension.t_max` (N, Eq. 22); `payload.mass` (kg) and `g`
//! (m/s2) of the hover wrench; `cable[i].b[1..3]` ^P b_i (m, F_P).
//!
//! Inputs: `p_dot_hmn[1..3]` (m/s), `p_dot_obs[1..3]` (m/s, Eq. 28), `omega_hmn[1..3]` (rad/s),
//! F_W; `R_ref[r,c]` W R_P,ref (b_i = R_ref ^P b_i, as the chain does); `cable[i].n_ref[1..3]` the
//! reference and `cable[i].n_des[1..3]` the desired cable directions (unit-less), F_W.
//!
//! Outputs: `p_dot_DIB[1..3]` (m/s), `omega_DIB[1..3]` (rad/s), F_W; `ratio_trn`, `ratio_rot`
//! (Eq. 33-34); `blocked_trn`, `blocked_rot`. Static: the translational outputs read every input
//! but `omega_hmn`, the rotational ones every input but `p_dot_hmn`, `p_dot_obs`
//! (ModelStructure says so; the box reading of f reads no b_i, the LP does).
//!
//! The LP reading's solvers keep state between solves (Clarabel), so its ratios depend in the last
//! bits on the problems solved before, as in `SharedController`: the block solves once per
//! distinct input (a doStep without a set in between reuses the outputs), which gives the library
//! DIB's numbers on the same sequence of inputs.
//!
//! FMU state: parameters, inputs and outputs as one serde value. The LP solvers are rebuilt from
//! the parameters ([`StaticBlock::rebuild`]), not restored, so in the LP reading a restored instance may differ from an
//! uninterrupted one in the last bits; the box reading has no such memory.

use acts_interface::geometry::{attachment_point, GRAVITY, PAYLOAD_MASS, TENSION_MAX, TENSION_MIN};
use acts_interface::M;
use fmi_export::table::{indexed, Table};
use fmi_export::{place, ModelInfo};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::{axis, StaticBlock, StaticFmu};
use crate::reference::{Dib, DibOutput, DibParams, Reading};

/// Eq. 31-34 with its parameters, inputs and outputs (see the module documentation); the LP
/// solvers and the work space are built by [`StaticBlock::rebuild`], not saved.
#[derive(Serialize, Deserialize)]
pub struct DynamicInputBoundary {
    eps_trn: f64,
    eps_rot: f64,
    /// 0 box, 1 LP.
    reading_code: i32,
    /// t_min, t_max (N); m_P (kg), g (m/s2) of the hover wrench.
    t_min: f64,
    t_max: f64,
    payload_mass: f64,
    g: f64,
    /// ^P b_i (m), F_P.
    b_p: Vec<Vector3<f64>>,
    inputs: Inputs,
    out: DibOutput,
    #[serde(skip)]
    dib: Option<Dib>,
    /// b_i = R_ref ^P b_i (m), F_W: work space.
    #[serde(skip)]
    b_world: Vec<Vector3<f64>>,
    /// The inputs of the last evaluation since the DIB was built: the same inputs are not solved
    /// again (see [`StaticBlock::evaluate`] below).
    #[serde(skip)]
    evaluated: Option<Inputs>,
}

/// The inputs: p_dot_hmn, p_dot_obs (m/s), omega_hmn (rad/s), W R_P,ref, N_ref, N_des (unit
/// vectors, one per cable), F_W.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    pub p_dot_hmn: Vector3<f64>,
    pub p_dot_obs: Vector3<f64>,
    pub omega_hmn: Vector3<f64>,
    pub r_ref: Matrix3<f64>,
    pub n_ref: Vec<Vector3<f64>>,
    pub n_des: Vec<Vector3<f64>>,
}

/// `DynamicInputBoundary.fmu`'s model.
pub type DynamicInputBoundaryFmu = StaticFmu<DynamicInputBoundary>;
type Fmu = DynamicInputBoundaryFmu;

impl Inputs {
    /// `self = x.clone()` in the buffers `self` has (a derived `clone_from` would allocate).
    fn copy_from(&mut self, x: &Inputs) {
        self.p_dot_hmn = x.p_dot_hmn;
        self.p_dot_obs = x.p_dot_obs;
        self.omega_hmn = x.omega_hmn;
        self.r_ref = x.r_ref;
        self.n_ref.clone_from(&x.n_ref);
        self.n_des.clone_from(&x.n_des);
    }
}

impl DynamicInputBoundary {
    /// The DIB's parameters as `SharedParams::generator` makes them from the same quantities.
    fn params(&self) -> Result<DibParams, String> {
        let fresh = DibParams::nominal(self.payload_mass, self.g, self.t_min, self.t_max);
        Ok(DibParams {
            eps_trn: self.eps_trn,
            eps_rot: self.eps_rot,
            reading: Reading::from_code(self.reading_code)?,
            ..fresh
        })
    }
}

// ---- variables ----

const READING: &str =
    "Eq. 32 reading: 0 box bound as printed, 1 wrench-feasible LP keeping the gravity balance";

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.fixed("dib.eps_trn",   "1",    "Eq. 33 threshold eps_trn",                        place!(s.block.eps_trn)).min(0.0).max(1.0);
    t.fixed("dib.eps_rot",   "1",    "Eq. 34 threshold eps_rot",                        place!(s.block.eps_rot)).min(0.0).max(1.0);
    t.fixed("dib.reading",   "",     READING,                                           place!(s.block.reading_code));
    t.fixed("tension.t_min", "N",    "lower tension bound (Eq. 22)",                    place!(s.block.t_min)).min(0.0);
    t.fixed("tension.t_max", "N",    "upper tension bound (Eq. 22)",                    place!(s.block.t_max)).min(0.0);
    t.fixed("payload.mass",  "kg",   "payload mass m_P (the LP's hover wrench m_P g)",  place!(s.block.payload_mass)).min(0.0);
    t.fixed("g",             "m/s2", "gravity",                                         place!(s.block.g)).min(0.0);
    for i in 0..M { for k in 0..3 { t.fixed(indexed("cable[#].b[#]", &[i, k]), "m", "attachment point ^P b_i on the payload, F_P", place!(s.block.b_p[i][k])); } }
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(indexed("p_dot_hmn[#]", &[k]), "m/s",   format!("operator's commanded payload velocity, {}, F_W", axis(k)),         place!(s.block.inputs.p_dot_hmn[k])); }
    for k in 0..3 { t.input(indexed("p_dot_obs[#]", &[k]), "m/s",   format!("obstacle avoidance velocity p_dot_obs (Eq. 28), {}, F_W", axis(k)), place!(s.block.inputs.p_dot_obs[k])); }
    for k in 0..3 { t.input(indexed("omega_hmn[#]", &[k]), "rad/s", format!("operator's commanded payload angular velocity, {}, F_W", axis(k)), place!(s.block.inputs.omega_hmn[k])); }
    for r in 0..3 { for c in 0..3 { t.input(indexed("R_ref[#,#]", &[r, c]), "1", format!("payload reference attitude W R_P,ref, row {}, column {}", r + 1, c + 1), place!(s.block.inputs.r_ref[(r, c)])); } }
    for i in 0..M {
        for k in 0..3 { t.input(indexed("cable[#].n_ref[#]", &[i, k]), "1", format!("reference cable direction n_ref,i, {}, F_W", axis(k)), place!(s.block.inputs.n_ref[i][k])); }
        for k in 0..3 { t.input(indexed("cable[#].n_des[#]", &[i, k]), "1", format!("desired cable direction n_des,i, {}, F_W", axis(k)),   place!(s.block.inputs.n_des[i][k])); }
    }
}

/// The inputs every output reads: R_ref (b_i), N_ref, N_des; then the command of one channel.
fn channel_inputs(command: &[&str]) -> Vec<String> {
    let mut out: Vec<String> = (0..3)
        .flat_map(|r| (0..3).map(move |c| indexed("R_ref[#,#]", &[r, c])))
        .collect();
    for i in 0..M {
        out.extend((0..3).map(|k| indexed("cable[#].n_ref[#]", &[i, k])));
        out.extend((0..3).map(|k| indexed("cable[#].n_des[#]", &[i, k])));
    }
    for pattern in command {
        out.extend((0..3).map(|k| indexed(pattern, &[k])));
    }
    out
}

fn at(v: &Vector3<f64>, k: usize) -> f64 {
    v.get(k).copied().unwrap_or(f64::NAN)
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    let trn = channel_inputs(&["p_dot_hmn[#]", "p_dot_obs[#]"]);
    let rot = channel_inputs(&["omega_hmn[#]"]);
    for k in 0..3 { t.output(indexed("p_dot_DIB[#]", &[k]), "m/s",   format!("payload velocity command after Eq. 33, {}, F_W", axis(k)),         &trn, move |s: &Fmu| at(&s.block.out.p_dot, k)); }
    for k in 0..3 { t.output(indexed("omega_DIB[#]", &[k]), "rad/s", format!("payload angular velocity command after Eq. 34, {}, F_W", axis(k)), &rot, move |s: &Fmu| at(&s.block.out.omega, k)); }
    t.output("ratio_trn",   "1", "r_trn of Eq. 33 (1 when undefined)",        &trn, |s: &Fmu| s.block.out.ratio_trn);
    t.output("ratio_rot",   "1", "r_rot of Eq. 34 (1 when undefined)",        &rot, |s: &Fmu| s.block.out.ratio_rot);
    t.output("blocked_trn", "",  "Eq. 33 blocked the translational command", &trn, |s: &Fmu| s.block.out.blocked_trn);
    t.output("blocked_rot", "",  "Eq. 34 blocked the rotational command",    &rot, |s: &Fmu| s.block.out.blocked_rot);
}

// ---- the model ----

impl StaticBlock for DynamicInputBoundary {
    fn info() -> ModelInfo {
        fmi_export::model_info!("DynamicInputBoundary", format!(
            "Dynamic input boundary of Masone & Stegagno (JIRS 2021), Eq. 31-34, for {M} cables: the \
             operator's velocity command (plus obstacle avoidance) passes unless the reference \
             formation N_ref attains at most eps of what the desired N_des attains along it: \
             p_dot_DIB = 0 if f(d_trn, N_ref) / f(d_trn, N_des) <= eps_trn, omega_DIB = 0 if \
             tau(d_rot, N_ref) / tau(d_rot, N_des) <= eps_rot; f, tau of Eq. 32 as a box bound or an LP"), 0.002)
    }

    fn variables(t: &mut Table<StaticFmu<Self>>) {
        parameters(t);
        inputs(t);
        outputs(t);
    }

    /// The nominal system (docs/interface.md), the paper's thresholds, the box reading; every cable
    /// vertical in both configurations, no command.
    fn nominal() -> Self {
        let dib = DibParams::nominal(PAYLOAD_MASS, GRAVITY, TENSION_MIN, TENSION_MAX);
        let zero = Vector3::zeros();
        let inputs = Inputs {
            p_dot_hmn: zero,
            p_dot_obs: zero,
            omega_hmn: zero,
            r_ref: Matrix3::identity(),
            n_ref: vec![Vector3::z(); M],
            n_des: vec![Vector3::z(); M],
        };
        let out = DibOutput {
            p_dot: zero,
            omega: zero,
            ratio_trn: 1.0,
            ratio_rot: 1.0,
            blocked_trn: false,
            blocked_rot: false,
        };
        DynamicInputBoundary {
            eps_trn: dib.eps_trn,
            eps_rot: dib.eps_rot,
            reading_code: 0,
            t_min: TENSION_MIN,
            t_max: TENSION_MAX,
            payload_mass: PAYLOAD_MASS,
            g: GRAVITY,
            b_p: (0..M)
                .map(|i| Vector3::from(attachment_point(i, M)))
                .collect(),
            inputs,
            out,
            dib: None,
            b_world: Vec::new(),
            evaluated: None,
        }
    }

    fn check(&self) -> Result<(), String> {
        let x = &self.inputs;
        let lengths = [self.b_p.len(), x.n_ref.len(), x.n_des.len()];
        if lengths.iter().any(|n| *n != M) {
            return Err(format!(
                "{M} cables, but the block holds {lengths:?} (b, N_ref, N_des)"
            ));
        }
        self.params()?.validate()
    }

    /// Builds the DIB (and its LPs) from the parameters; Dib::new validates them.
    fn rebuild(&mut self) -> Result<(), String> {
        self.dib = Some(Dib::new(self.params()?, M)?);
        self.b_world = vec![Vector3::zeros(); M];
        self.evaluated = None;
        Ok(())
    }

    /// Eq. 31-34 for the current inputs, unless they are those of the last evaluation: the LP
    /// reading's Clarabel solvers keep state between solves, so solving the same problem again
    /// (doStep after a get, with no set between) could change the last bits; solving once per
    /// distinct input gives the numbers the library's DIB gives on the same sequence of inputs.
    /// No allocation ([`Inputs::copy_from`] reuses the buffers).
    fn evaluate(&mut self) {
        let Some(dib) = self.dib.as_mut() else { return };
        let x = &self.inputs;
        if self.evaluated.as_ref() == Some(x) {
            return;
        }
        for (bw, b) in self.b_world.iter_mut().zip(&self.b_p) {
            *bw = x.r_ref * b;
        }
        let v = x.p_dot_hmn + x.p_dot_obs;
        self.out = dib.filter(&v, &x.omega_hmn, &x.n_ref, &x.n_des, &self.b_world);
        match self.evaluated.as_mut() {
            Some(last) => last.copy_from(x),
            None => self.evaluated = Some(x.clone()),
        }
    }
}
