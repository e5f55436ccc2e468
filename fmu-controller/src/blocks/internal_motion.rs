//! `InternalMotion.fmu`: the internal-motion generator of Section 4.2.1, Eq. 29-30, with its
//! desired configuration: the elevation shaper of Eq. 49 on the operator's ^P eta_dot_hmn gives
//! ^P eta_des, and every cable's desired direction is n_des,i = W R_P,ref ^P n(eta_des, alpha_i)
//! (Eq. 26); the reference configuration N_ref tracks it (Eq. 30) under the obstacles' rotations
//! (Eq. 29), integrated on S^2. Computed by [`crate::input_shaper::RangeLimiter::sample`] and
//! [`crate::reference::InternalMotionGenerator::step`], the calls the reference chain of
//! `SharedController` makes:
//!
//!   W_ref = W_obs + W_hmn                                                               (Eq. 29)
//!   omega_hmn,i = s_i n_xy,i + (alpha_dot_des,i + k_alpha (alpha_des,i - alpha_ref,i)) e3,
//!   s_i = eta_dot_des,i + k_eta (eta_des,i - eta_ref,i)                                 (Eq. 30)
//!   n_dot_ref,i = omega_i x n_ref,i,  n_ref,i(k+1) = exp([omega_i T + omega_dot_i T^2/2]_x) n_ref,i(k)
//!
//! (`fmu-controller/src/reference/internal_motion.rs` states the two readings of Eq. 30 taken.)
//!
//! Time (module [`super::sampled`]): on the grid s_k = t_0 + k T. N_ref(k) and ^P eta_des(k) are
//! the memory (they read no input at k); n_dot_ref, n_ddot_ref and N_des of sample k read the
//! payload reference attitude and the obstacle terms set at the communication point (direct
//! feedthrough); doStep(t, h) advances with the inputs set at t (eta_dot_hmn enters the shaper's
//! filter and shows from the next sample on).
//!
//! Parameters (fixed, the names `SharedController.fmu` gives them): `T` (s); `internal.k_eta`,
//! `internal.k_alpha` (1/s); the elevation shaper `eta_0`, `eta_min`, `eta_max` (rad),
//! `eta_dot_max` (rad/s), `eta_ddot_max` (rad/s2), `k_eta_shaper` (1/s), `tau_eta` (s);
//! `cable[i].alpha` ^P alpha_i (rad).
//!
//! Inputs: `eta_dot_hmn` (rad/s, F_P, `HumanInputs.fmu`); the payload reference of the sample
//! (`PayloadTrajectory.fmu`): `R_ref[r,c]`, `x_dot_ref[4..6]` omega_ref (rad/s), `x_ddot_ref[4..6]`
//! omega_dot_ref (rad/s2), F_W; `cable[i].omega_obs[1..3]` (rad/s), `cable[i].omega_dot_obs[1..3]`
//! (rad/s2), F_W (`ObstacleAvoidance.fmu`); the start `payload.q[1..4]` (w, x, y, z; F_P -> F_W), the
//! measured payload attitude, read in Initialization Mode only: N_ref(0) = R_0 ^P n(eta_0, alpha_i),
//! as in `SharedController`.
//!
//! Outputs: `cable[i].n_ref[1..3]` (unit vector), `cable[i].n_dot_ref[1..3]` (1/s),
//! `cable[i].n_ddot_ref[1..3]` (1/s2), `cable[i].n_des[1..3]` (unit vector), F_W; `eta_des` ^P
//! eta_des (rad, F_P). ModelStructure ([`derivative_inputs`]): n_ref and eta_des read nothing;
//! n_des[k] row k of R_ref; cable i's n_dot_ref R_ref, omega_ref and omega_obs,i, its n_ddot_ref
//! also omega_dot_ref and omega_dot_obs,i. FMU state: parameters, inputs, the shaper's and
//! N_ref's memory.

use acts_interface::M;
use fmi_export::table::{indexed, Table, NO_INPUTS};
use fmi_export::{place, Context, ModelInfo, StateReader, StateWriter, Variability, Variable};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use super::axis;
use super::sampled::{SampledBlock, SampledFmu};
use crate::input_shaper::{RangeLimiter, RangeSample, RangeState};
use crate::model::rotation::rotation_from_quaternion;
use crate::reference::internal_motion::PayloadAttitude;
use crate::reference::{CableReference, Formation, InitialState, InternalMotionGenerator};
use crate::shared::SharedParams;
use acts_interface::signals as sig;

/// The inputs: ^P eta_dot_hmn (rad/s), the payload attitude of the sample, omega_obs,i (rad/s) and
/// omega_dot_obs,i (rad/s2), F_W.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    pub eta_dot_hmn: f64,
    pub r_ref: Matrix3<f64>,
    pub omega_ref: Vector3<f64>,
    pub omega_dot_ref: Vector3<f64>,
    pub omega_obs: Vec<Vector3<f64>>,
    pub omega_dot_obs: Vec<Vector3<f64>>,
}

/// Eq. 49, 26, 29-30 with parameters, inputs, memory and outputs (see the module documentation).
pub struct InternalMotionBlock {
    /// The controller's parameters; this block reads Eq. 30's gains, the elevation shaper's, the
    /// azimuths, eta_0 and T.
    params: SharedParams,
    /// The start attitude, the raw (w, x, y, z) quaternion.
    q_0: [f64; 4],
    inputs: Inputs,
    /// The elevation shaper and N_ref after the last committed sample, and after the previewed one.
    elevation: RangeLimiter,
    elevation_next: RangeLimiter,
    memory: InternalMotionGenerator,
    next: InternalMotionGenerator,
    /// ^P eta_des of the previewed sample.
    eta: RangeSample,
}

/// `InternalMotion.fmu`'s model.
pub type InternalMotionFmu = SampledFmu<InternalMotionBlock>;
type Fmu = InternalMotionFmu;

/// The elevation shaper and N_ref at rest, as the reference chain builds them.
fn at_rest(
    params: &SharedParams,
    q_0: [f64; 4],
) -> Result<(RangeLimiter, InternalMotionGenerator), String> {
    params.validate()?;
    let formation = Formation {
        b_p: params.system.b.clone(),
        rho: params.system.rho.clone(),
        alpha_p: params.azimuths.clone(),
    };
    let r_0 = rotation_from_quaternion(q_0);
    let start = InitialState::at_pose(&formation, Vector3::zeros(), r_0, params.eta_0);
    let g = params.generator();
    let elevation = RangeLimiter::new(g.elevation, RangeState::at_rest(params.eta_0))?;
    let internal = InternalMotionGenerator::new(g.internal, &params.azimuths, &start.n)?;
    Ok((elevation, internal))
}

/// What cable i's n_dot_ref (`second` false) or n_ddot_ref (true) reads.
pub fn derivative_inputs(i: usize, second: bool) -> Vec<String> {
    let mut out: Vec<String> = (0..9)
        .map(|e| indexed("R_ref[#,#]", &[e / 3, e % 3]))
        .collect();
    out.extend((3..6).map(|k| indexed("x_dot_ref[#]", &[k])));
    out.extend((0..3).map(|k| indexed("cable[#].omega_obs[#]", &[i, k])));
    if second {
        out.extend((3..6).map(|k| indexed("x_ddot_ref[#]", &[k])));
        out.extend((0..3).map(|k| indexed("cable[#].omega_dot_obs[#]", &[i, k])));
    }
    out
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.push(Variable::real("T", |s: &Fmu| s.block.params.t_s).set_real(|s, x| s.block.params.set_sample_time(x)).parameter(Variability::Fixed).unit("s").describe("controller sample time T (the integration step of N_ref and of the shaper)")).min(0.0);
    t.fixed("internal.k_eta",   "1/s",    "Eq. 30 elevation gain k_eta",                             place!(s.block.params.internal.k_eta)).min(0.0);
    t.fixed("internal.k_alpha", "1/s",    "Eq. 30 azimuth gain k_alpha",                             place!(s.block.params.internal.k_alpha)).min(0.0);
    t.fixed("eta_0",            "rad",    "initial desired elevation ^P eta_des(t_0), every cable",  place!(s.block.params.eta_0)).shown_in("deg");
    t.fixed("eta_min",          "rad",    "lowest commanded elevation",                              place!(s.block.params.shaper_eta.eta_min)).shown_in("deg");
    t.fixed("eta_max",          "rad",    "highest commanded elevation",                             place!(s.block.params.shaper_eta.eta_max)).shown_in("deg");
    t.fixed("eta_dot_max",      "rad/s",  "elevation rate limit",                                    place!(s.block.params.shaper_eta.eta_dot_max)).min(0.0);
    t.fixed("eta_ddot_max",     "rad/s2", "elevation acceleration limit",                            place!(s.block.params.shaper_eta.eta_ddot_max)).min(0.0);
    t.fixed("k_eta_shaper",     "1/s",    "Eq. 49 gain",                                             place!(s.block.params.shaper_eta.k_eta)).min(0.0);
    t.fixed("tau_eta",          "s",      "low-pass time constant, elevation",                       place!(s.block.params.shaper_eta.tau)).min(0.0);
    for i in 0..M { t.fixed(indexed("cable[#].alpha", &[i]), "rad", "desired azimuth ^P alpha_i (Eq. 26), constant", place!(s.block.params.azimuths[i])).shown_in("deg"); }
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    t.input("eta_dot_hmn", "rad/s", "human elevation rate ^P eta_dot_hmn, F_P, every cable (the shaper's command)", place!(s.block.inputs.eta_dot_hmn));
    for r in 0..3 { for c in 0..3 { t.input(indexed("R_ref[#,#]", &[r, c]), "1", format!("payload reference attitude W R_P,ref, row {}, column {}", r + 1, c + 1), place!(s.block.inputs.r_ref[(r, c)])); } }
    for k in 0..3 { t.input(indexed("x_dot_ref[#]", &[k + 3]), "rad/s", format!("payload reference angular velocity omega_ref, {}, F_W", axis(k)), place!(s.block.inputs.omega_ref[k])); }
    for k in 0..3 { t.input(indexed("x_ddot_ref[#]", &[k + 3]), "rad/s2", format!("payload reference angular acceleration omega_dot_ref, {}, F_W", axis(k)), place!(s.block.inputs.omega_dot_ref[k])); }
    for i in 0..M {
        for k in 0..3 { t.input(indexed("cable[#].omega_obs[#]", &[i, k]), "rad/s", format!("obstacle angular velocity omega_obs,i (Eq. 28), {}, F_W", axis(k)), place!(s.block.inputs.omega_obs[i][k])); }
        for k in 0..3 { t.input(indexed("cable[#].omega_dot_obs[#]", &[i, k]), "rad/s2", format!("its derivative omega_dot_obs,i, {}, F_W", axis(k)), place!(s.block.inputs.omega_dot_obs[i][k])); }
    }
    for (k, c) in ["w", "x", "y", "z"].iter().enumerate() { t.input(sig::payload_quaternion(k), "1", format!("measured payload attitude quaternion {c}, F_P -> F_W, the start of N_ref (read in Initialization Mode only)"), place!(s.block.q_0[k])); }
}

/// Component k of a vector of cable i's sample; NaN where absent.
fn cable(s: &Fmu, i: usize, k: usize, field: fn(&CableReference) -> &Vector3<f64>) -> f64 {
    s.block
        .next
        .cables()
        .get(i)
        .and_then(|c| field(c).get(k))
        .copied()
        .unwrap_or(f64::NAN)
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    for i in 0..M {
        let (first, second) = (derivative_inputs(i, false), derivative_inputs(i, true));
        for k in 0..3 { t.output(indexed("cable[#].n_ref[#]", &[i, k]), "1", format!("reference cable direction n_ref,i, {}, F_W", axis(k)), NO_INPUTS, move |s: &Fmu| cable(s, i, k, |c| &c.n)); }
        for k in 0..3 { t.output(indexed("cable[#].n_dot_ref[#]", &[i, k]), "1/s", format!("its derivative n_dot_ref,i (Eq. 6 with W_ref, Eq. 29), {}, F_W", axis(k)), &first, move |s: &Fmu| cable(s, i, k, |c| &c.n_dot)); }
        for k in 0..3 { t.output(indexed("cable[#].n_ddot_ref[#]", &[i, k]), "1/s2", format!("its second derivative n_ddot_ref,i (Eq. 7), {}, F_W", axis(k)), &second, move |s: &Fmu| cable(s, i, k, |c| &c.n_ddot)); }
        for k in 0..3 {
            let row: Vec<String> = (0..3).map(|c| indexed("R_ref[#,#]", &[k, c])).collect();
            t.output(indexed("cable[#].n_des[#]", &[i, k]), "1", format!("desired cable direction n_des,i = R_ref ^P n(eta_des, alpha_i) (Eq. 26), {}, F_W", axis(k)), &row, move |s: &Fmu| cable(s, i, k, |c| &c.n_des));
        }
    }
    t.output("eta_des", "rad", "desired elevation ^P eta_des of every cable (Eq. 49), F_P", NO_INPUTS, |s: &Fmu| s.block.eta.eta_des).shown_in("deg");
}

impl SampledBlock for InternalMotionBlock {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "InternalMotion",
            format!(
                "Internal-motion generator of Masone & Stegagno (JIRS 2021), Eq. 29-30, for {M} \
                 cables: the elevation shaper (Eq. 49) on eta_dot_hmn gives ^P eta_des, n_des,i = \
                 R_ref ^P n(eta_des, alpha_i) (Eq. 26); N_ref tracks N_des with W_ref = W_obs + W_hmn \
                 (Eq. 29), omega_hmn,i = (eta_dot_des,i + k_eta (eta_des,i - eta_ref,i)) n_xy,i + \
                 (alpha_dot_des,i + k_alpha (alpha_des,i - alpha_ref,i)) e3 (Eq. 30), integrated on \
                 S^2; outputs N_ref with its derivatives and N_des, F_W"
            ),
            0.002
        )
    }

    fn variables(t: &mut Table<SampledFmu<Self>>) {
        parameters(t);
        inputs(t);
        outputs(t);
    }

    /// The controller's nominal parameters, the reference level at yaw 0, no obstacle terms.
    fn nominal(_ctx: &Context) -> Result<Self, String> {
        let params = SharedParams::nominal(M);
        let q_0 = [1.0, 0.0, 0.0, 0.0];
        let (elevation, memory) = at_rest(&params, q_0)?;
        let zeros = vec![Vector3::zeros(); M];
        let mut block = InternalMotionBlock {
            q_0,
            inputs: Inputs {
                eta_dot_hmn: 0.0,
                r_ref: Matrix3::identity(),
                omega_ref: Vector3::zeros(),
                omega_dot_ref: Vector3::zeros(),
                omega_obs: zeros.clone(),
                omega_dot_obs: zeros,
            },
            elevation,
            elevation_next: elevation,
            next: memory.clone(),
            memory,
            eta: RangeSample {
                eta_des: params.eta_0,
                eta_dot_des: 0.0,
                eta_ddot_des: 0.0,
                activity: crate::input_shaper::RangeActivity::Free,
            },
            params,
        };
        block.preview();
        Ok(block)
    }

    fn sample_time(&self) -> f64 {
        self.params.t_s
    }

    fn restart(&mut self) -> Result<(), String> {
        let (elevation, memory) = at_rest(&self.params, self.q_0)?;
        (self.elevation, self.elevation_next) = (elevation, elevation);
        self.next = memory.clone();
        self.memory = memory;
        Ok(())
    }

    fn preview(&mut self) {
        let x = &self.inputs;
        self.elevation_next = self.elevation;
        self.eta = self.elevation_next.sample(x.eta_dot_hmn);
        let att = PayloadAttitude {
            r: x.r_ref,
            omega: x.omega_ref,
            omega_dot: x.omega_dot_ref,
        };
        self.next.copy_memory_from(&self.memory);
        self.next
            .step(&att, &self.eta, &x.omega_obs, &x.omega_dot_obs);
    }

    fn commit(&mut self) {
        self.elevation = self.elevation_next;
        self.memory.copy_memory_from(&self.next);
    }

    fn save(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&self.params)?;
        out.put(&self.q_0)?;
        out.put(&self.inputs)?;
        out.put(&self.elevation)?;
        out.put(&self.memory.state())
    }

    fn load(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let params: SharedParams = input.get()?;
        let q_0: [f64; 4] = input.get()?;
        let inputs: Inputs = input.get()?;
        let elevation: RangeLimiter = input.get()?;
        let saved: (Vec<Vector3<f64>>, Vec<CableReference>) = input.get()?;
        crate::state::check_len("omega_obs", inputs.omega_obs.len(), M)?;
        crate::state::check_len("omega_dot_obs", inputs.omega_dot_obs.len(), M)?;
        let (_, mut memory) = at_rest(&params, q_0)?;
        memory.set_state(saved)?;
        (self.params, self.q_0, self.inputs) = (params, q_0, inputs);
        (self.elevation, self.elevation_next) = (elevation, elevation);
        self.next = memory.clone();
        self.memory = memory;
        Ok(())
    }
}
