//! `PayloadTrajectory.fmu`: the payload trajectory generator of Section 4.2.3 (Fig. 5), the
//! reference generator's payload part: the DIB output [p_dot_DIB; omega_DIB] through the input
//! shaper of Appendix A (Eq. 48, once for the translation, once for the rotation) gives the
//! payload reference x_ref, x_dot_ref, x_ddot_ref, computed by
//! [`crate::reference::PayloadTrajectory::sample`], the call the reference chain of
//! `SharedController` makes:
//!
//!   a_ref(k) = sat(v_dot_lp(k) + k_r (v_lp(k) - v_ref(k)))                            (Eq. 48)
//!   x_ref(k+1) = x_ref(k) + v_ref(k) T + a_ref(k) T^2 / 2,  v_ref(k+1) = v_ref(k) + a_ref(k) T
//!   R_ref(k+1) = exp([omega_ref(k) T + omega_dot_ref(k) T^2 / 2]_x) R_ref(k)
//!
//! with v_lp the command through the shaper's double low-pass filter, the rotational shaper's
//! acceleration limited so that |roll_ref| <= phi_max and |pitch_ref| <= theta_max (Appendix A).
//!
//! Time (module [`super::sampled`]): on the grid s_k = t_0 + k T; the outputs at a communication
//! point are sample k, s_k >= t, which reads no input at k (the shaper's sample is its state), so
//! no output declares an input; doStep(t, h) advances with the inputs set at t.
//!
//! Parameters (fixed, the names `SharedController.fmu` gives them): `T` (s); `shaper.k_r` (1/s),
//! `shaper.V` (m/s), `shaper.A` (m/s2), `shaper.tau` (s) of the translation; `shaper.k_r_rot`
//! (1/s), `shaper.V_rot` (rad/s), `shaper.A_rot` (rad/s2), `shaper.tau_rot` (s) of the rotation;
//! `shaper.phi_max`, `shaper.theta_max` (rad).
//!
//! Inputs: `p_dot_DIB[1..3]` (m/s), `omega_DIB[1..3]` (rad/s), F_W: the DIB's output names; the start
//! `payload.p[1..3]` (m, F_W) and `payload.q[1..4]` (w, x, y, z; F_P -> F_W), the measured payload
//! pose, read in Initialization Mode only: the reference starts at rest there, as in
//! `SharedController`.
//!
//! Outputs (the names `TaskSpaceController.fmu` and `AnchorReferences.fmu` read): `p_ref[1..3]`
//! (m), `R_ref[r,c]` W R_P,ref (unit-less, row r, column c), `x_dot_ref[1..6]` [p_dot_ref;
//! omega_ref] (m/s, rad/s), `x_ddot_ref[1..6]` [p_ddot_ref; omega_dot_ref] (m/s2, rad/s2), F_W;
//! `rpy_ref[1..3]` its roll-pitch-yaw angles (rad, Z-Y-X; the yaw is `QuadrotorController.fmu`'s
//! `yaw_ref`). FMU state: parameters, inputs and both shapers' memory.

use acts_interface::M;
use fmi_export::table::{indexed, Table, NO_INPUTS};
use fmi_export::{place, Context, ModelInfo, StateReader, StateWriter, Variability, Variable};
use nalgebra::Vector3;

use super::sampled::{SampledBlock, SampledFmu};
use super::{axis, split_unit};
use crate::model::rotation::rotation_from_quaternion;
use crate::reference::{PayloadReference, PayloadTrajectory};
use crate::shared::SharedParams;
use acts_interface::signals as sig;

/// Eq. 48 twice with its parameters, inputs, memory and outputs (see the module documentation).
pub struct PayloadTrajectoryBlock {
    /// The controller's parameters; this block reads the shapers' and T.
    params: SharedParams,
    /// The start pose, at rest: p_0 (m, F_W) and the raw (w, x, y, z) quaternion.
    p_0: Vector3<f64>,
    q_0: [f64; 4],
    /// p_dot_DIB (m/s), omega_DIB (rad/s), F_W.
    p_dot_dib: Vector3<f64>,
    omega_dib: Vector3<f64>,
    /// The shapers after the last committed sample, and after the one previewed.
    memory: PayloadTrajectory,
    next: PayloadTrajectory,
    /// Sample k (F_W).
    out: PayloadReference,
}

/// `PayloadTrajectory.fmu`'s model.
pub type PayloadTrajectoryFmu = SampledFmu<PayloadTrajectoryBlock>;
type Fmu = PayloadTrajectoryFmu;

impl PayloadTrajectoryBlock {
    /// The shapers at rest at the start pose, as the reference chain builds them.
    fn at_rest(
        params: &SharedParams,
        p_0: Vector3<f64>,
        q_0: [f64; 4],
    ) -> Result<PayloadTrajectory, String> {
        params.validate()?;
        let r_0 = rotation_from_quaternion(q_0);
        PayloadTrajectory::new(params.generator().payload, p_0, r_0)
    }
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.push(Variable::real("T", |s: &Fmu| s.block.params.t_s).set_real(|s, x| s.block.params.set_sample_time(x)).parameter(Variability::Fixed).unit("s").describe("controller sample time T (the shapers' grid)")).min(0.0);
    t.fixed("shaper.k_r",     "1/s",    "Eq. 48 gain, translation",            place!(s.block.params.shaper_trn.k_r)).min(0.0);
    t.fixed("shaper.V",       "m/s",    "payload speed limit V",               place!(s.block.params.shaper_trn.v_max)).min(0.0);
    t.fixed("shaper.A",       "m/s2",   "payload acceleration limit A",        place!(s.block.params.shaper_trn.a_max)).min(0.0);
    t.fixed("shaper.tau",     "s",      "low-pass time constant, translation", place!(s.block.params.shaper_trn.tau)).min(0.0);
    t.fixed("shaper.k_r_rot", "1/s",    "Eq. 48 gain, rotation",               place!(s.block.params.shaper_rot.k_r)).min(0.0);
    t.fixed("shaper.V_rot",   "rad/s",  "payload angular speed limit",         place!(s.block.params.shaper_rot.v_max)).min(0.0);
    t.fixed("shaper.A_rot",   "rad/s2", "payload angular acceleration limit",  place!(s.block.params.shaper_rot.a_max)).min(0.0);
    t.fixed("shaper.tau_rot", "s",      "low-pass time constant, rotation",    place!(s.block.params.shaper_rot.tau)).min(0.0);
    t.fixed("shaper.phi_max",   "rad",  "App. A roll limit of the reference: |roll_ref| <= phi_max",    place!(s.block.params.shaper_tilt.phi_max)).shown_in("deg").min(0.0).max(core::f64::consts::PI);
    t.fixed("shaper.theta_max", "rad",  "App. A pitch limit of the reference: |pitch_ref| <= theta_max", place!(s.block.params.shaper_tilt.theta_max)).shown_in("deg").min(0.0).max(crate::input_shaper::tilt_limit::THETA_MAX_LIMIT);
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(indexed("p_dot_DIB[#]", &[k]), "m/s", format!("DIB output p_dot_DIB (Eq. 33), the translation command, {}, F_W", axis(k)), place!(s.block.p_dot_dib[k])); }
    for k in 0..3 { t.input(indexed("omega_DIB[#]", &[k]), "rad/s", format!("DIB output omega_DIB (Eq. 34), the rotation command, {}, F_W", axis(k)), place!(s.block.omega_dib[k])); }
    for k in 0..3 { t.input(sig::payload_position(k), "m", format!("measured payload position, the reference's start (read in Initialization Mode only), {}, F_W", axis(k)), place!(s.block.p_0[k])); }
    for (k, c) in ["w", "x", "y", "z"].iter().enumerate() { t.input(sig::payload_quaternion(k), "1", format!("measured payload attitude quaternion {c}, F_P -> F_W, the reference's start (read in Initialization Mode only)"), place!(s.block.q_0[k])); }
}

/// Component k of [p; q] (6-vectors of two 3-vectors).
fn stacked(p: &Vector3<f64>, q: &Vector3<f64>, k: usize) -> f64 {
    let v = if k < 3 { p } else { q };
    v.get(k % 3).copied().unwrap_or(f64::NAN)
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.output(indexed("p_ref[#]", &[k]), "m", format!("payload reference position p_ref, {}, F_W", axis(k)), NO_INPUTS, move |s: &Fmu| s.block.out.p.get(k).copied().unwrap_or(f64::NAN)); }
    for r in 0..3 { for c in 0..3 { t.output(indexed("R_ref[#,#]", &[r, c]), "1", format!("payload reference attitude W R_P,ref, row {}, column {}", r + 1, c + 1), NO_INPUTS, move |s: &Fmu| s.block.out.r.get((r, c)).copied().unwrap_or(f64::NAN)); } }
    for k in 0..6 {
        let (v, a) = if k < 3 { ("velocity p_dot_ref", "acceleration p_ddot_ref") } else { ("angular velocity omega_ref", "angular acceleration omega_dot_ref (Eq. 48, tilt-limited)") };
        t.output(indexed("x_dot_ref[#]", &[k]),  split_unit(k, "m/s", "rad/s"),   format!("payload reference {v}, {}, F_W", axis(k)), NO_INPUTS, move |s: &Fmu| stacked(&s.block.out.p_dot, &s.block.out.omega, k));
        t.output(indexed("x_ddot_ref[#]", &[k]), split_unit(k, "m/s2", "rad/s2"), format!("payload reference {a}, {}, F_W", axis(k)), NO_INPUTS, move |s: &Fmu| stacked(&s.block.out.p_ddot, &s.block.out.omega_dot, k));
    }
    for (k, a) in ["roll", "pitch", "yaw"].iter().enumerate() { t.output(indexed("rpy_ref[#]", &[k]), "rad", format!("{a} of W R_P,ref (Z-Y-X), the quadrotors' yaw_ref"), NO_INPUTS, move |s: &Fmu| s.block.out.rpy.get(k).copied().unwrap_or(f64::NAN)).shown_in("deg"); }
}

impl SampledBlock for PayloadTrajectoryBlock {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "PayloadTrajectory",
            "Payload trajectory generator of Masone & Stegagno (JIRS 2021), Section 4.2.3 and \
             Appendix A: the DIB output [p_dot_DIB; omega_DIB] through the input shaper (Eq. 48, \
             translation and rotation): a_ref(k) = sat(v_dot_lp + k_r (v_lp - v_ref)), x_ref(k+1) = \
             x_ref + v_ref T + a_ref T^2/2, R_ref(k+1) = exp([omega_ref T + omega_dot_ref T^2/2]x) \
             R_ref, roll and pitch of R_ref limited to phi_max, theta_max; outputs the payload \
             reference of the next sample, F_W",
            0.002
        )
    }

    fn variables(t: &mut Table<SampledFmu<Self>>) {
        parameters(t);
        inputs(t);
        outputs(t);
    }

    /// The controller's nominal shapers, the reference at rest at the origin.
    fn nominal(_ctx: &Context) -> Result<Self, String> {
        let params = SharedParams::nominal(M);
        let q_0 = [1.0, 0.0, 0.0, 0.0];
        let memory = Self::at_rest(&params, Vector3::zeros(), q_0)?;
        let mut next = memory;
        let out = next.sample(&Vector3::zeros(), &Vector3::zeros());
        Ok(PayloadTrajectoryBlock {
            params,
            p_0: Vector3::zeros(),
            q_0,
            p_dot_dib: Vector3::zeros(),
            omega_dib: Vector3::zeros(),
            memory,
            next,
            out,
        })
    }

    fn sample_time(&self) -> f64 {
        self.params.t_s
    }

    fn restart(&mut self) -> Result<(), String> {
        self.memory = Self::at_rest(&self.params, self.p_0, self.q_0)?;
        Ok(())
    }

    fn preview(&mut self) {
        self.next = self.memory;
        self.out = self.next.sample(&self.p_dot_dib, &self.omega_dib);
    }

    fn commit(&mut self) {
        self.memory = self.next;
    }

    fn save(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&self.params)?;
        out.put(&(&self.p_0, &self.q_0))?;
        out.put(&(&self.p_dot_dib, &self.omega_dib))?;
        out.put(&self.memory)
    }

    fn load(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let params: SharedParams = input.get()?;
        let (p_0, q_0): (Vector3<f64>, [f64; 4]) = input.get()?;
        let (p_dot_dib, omega_dib) = input.get()?;
        let memory: PayloadTrajectory = input.get()?;
        // The saved parameters must build the shapers, and the memory be a state of those shapers.
        memory.check_restored(&Self::at_rest(&params, p_0, q_0)?)?;
        let finite = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
        if !(finite(&p_dot_dib) && finite(&omega_dib)) {
            return Err("payload trajectory: the state's DIB output is not finite".into());
        }
        (self.params, self.p_0, self.q_0) = (params, p_0, q_0);
        (self.p_dot_dib, self.omega_dib, self.memory) = (p_dot_dib, omega_dib, memory);
        Ok(())
    }
}
