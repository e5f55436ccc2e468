//! `InputShaper.fmu`: the shapers of Eq. 48 (3-vector, `v_cmd` -> `x_ref, v_ref, a_ref`) and Eq. 49
//! (elevation, `eta_dot_cmd` -> `eta_des` and its derivatives) as one FMI 2.0 Co-Simulation model.
//!
//! Time: both shapers run on their own sample grid `s_k = t_0 + k T` (parameter `T`), independent of
//! the communication step `h`, so any `h > 0` works (`canHandleVariableCommunicationStepSize`).
//! doStep(t, h) computes every sample with `t <= s_k < t + h` using the inputs set at `t`; the outputs
//! at `t + h` are the shaped trajectory evaluated between samples with the last sample's acceleration
//! held, which is exact for the sampled system. A sample at `s_k = t + h` belongs to the next step,
//! so no output at a communication point depends on the input set there: no direct feedthrough.
//!
//! FMU state: parameters, inputs, both shapers' parameters and state, the sample clock and the
//! samples, as serde values; a restore rebuilds the shapers through their checked constructors.

use fmi_export::table::{indexed, Table, NO_INPUTS};
use fmi_export::{
    place, Context, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Variability, Variable,
};
use nalgebra::Vector3;

use super::range_limit::{RangeActivity, RangeLimiter, RangeParams, RangeSample, RangeState};
use super::tracking::{Saturation, Tracker, TrackingParams, TrackingSample, TrackingState};

/// The model, as the tables name it.
type Fmu = InputShaperFmu;

/// A step longer than this many samples is refused rather than run for minutes.
const MAX_SAMPLES_PER_STEP: f64 = 1e8;

/// The input shaper of Appendix A as an FMU.
#[derive(Debug)]
pub struct InputShaperFmu {
    // Parameters (fixed), as set by the importer.
    tracking: TrackingParams,
    range: RangeParams,
    /// `x_ref(t_0)` (m), world frame.
    x_0: Vector3<f64>,
    /// `eta_des(t_0)` (rad).
    eta_0: f64,
    // Inputs.
    /// Velocity command (m/s), world frame.
    v_cmd: Vector3<f64>,
    /// Elevation rate command (rad/s).
    eta_dot_cmd: f64,
    // The running shapers, built from the parameters in `rebuild`.
    tracker: Tracker,
    limiter: RangeLimiter,
    /// Time of sample 0 (s).
    t_0: f64,
    /// Samples computed so far; the last one is `done - 1`.
    done: u64,
    last_track: TrackingSample,
    last_range: RangeSample,
    // Outputs at the current time.
    out_track: TrackingSample,
    out_range: RangeSample,
}

fn rest_samples(x_0: Vector3<f64>, eta_0: f64) -> (TrackingSample, RangeSample) {
    let track = TrackingSample {
        x_ref: x_0,
        v_ref: Vector3::zeros(),
        a_ref: Vector3::zeros(),
        saturation: Saturation::None,
    };
    let range = RangeSample {
        eta_des: eta_0,
        eta_dot_des: 0.0,
        eta_ddot_des: 0.0,
        activity: RangeActivity::Free,
    };
    (track, range)
}

impl InputShaperFmu {
    /// `s_k` (s).
    fn sample_time(&self, k: u64) -> f64 {
        self.t_0 + k as f64 * self.tracker.params().t_s
    }
}

/// Component `i` (0-based) of a 3-vector; NaN past the end, as an absent place reads.
fn at(v: &Vector3<f64>, i: usize) -> f64 {
    v.get(i).copied().unwrap_or(f64::NAN)
}

/// Parameters of Eq. 48 and the start position; `T` sets the sample time of both shapers.
// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn tracking_parameters(t: &mut Table<Fmu>) {
    // k_r, V, A, tau_r, T: zero is caught by TrackingParams::validate, negatives already here.
    t.fixed("k_r",   "1/s",  "Eq. 48 tracking gain k_r",                                    place!(s.tracking.k_r)).min(0.0);
    t.fixed("V",     "m/s",  "velocity limit V: ||v_ref|| <= V",                            place!(s.tracking.v_max)).min(0.0);
    t.fixed("A",     "m/s2", "acceleration limit A: ||a_ref|| <= A",                        place!(s.tracking.a_max)).min(0.0);
    t.fixed("tau_r", "s",    "time constant of each first-order stage of the v_cmd filter", place!(s.tracking.tau)).min(0.0);
    t.push(Variable::real("T", |s: &Fmu| s.tracking.t_s).set_real(set_sample_time).parameter(Variability::Fixed).unit("s").describe("internal sample time of both shapers")).min(0.0);
    for i in 0..3 { t.fixed(indexed("x_0[#]", &[i]), "m", "initial shaped position x_ref(t_0)", place!(s.x_0[i])); }
}

/// `T` is the grid of both shapers.
fn set_sample_time(s: &mut Fmu, x: f64) {
    s.tracking.t_s = x;
    s.range.t_s = x;
}

/// Parameters of Eq. 49 and the start elevation; angles in [0, 90] deg.
#[rustfmt::skip]
fn range_parameters(t: &mut Table<Fmu>) {
    use core::f64::consts::FRAC_PI_2 as RIGHT;
    t.fixed("k_eta",        "1/s",    "Eq. 49 tracking gain k_eta",                                 place!(s.range.k_eta)).min(0.0);
    t.fixed("eta_min",      "rad",    "lower elevation limit",                                      place!(s.range.eta_min)).shown_in("deg").min(0.0).max(RIGHT);
    t.fixed("eta_max",      "rad",    "upper elevation limit",                                      place!(s.range.eta_max)).shown_in("deg").min(0.0).max(RIGHT);
    t.fixed("eta_dot_max",  "rad/s",  "elevation rate limit",                                       place!(s.range.eta_dot_max)).shown_in("deg/s").min(0.0);
    t.fixed("eta_ddot_max", "rad/s2", "elevation acceleration limit, also the braking deceleration", place!(s.range.eta_ddot_max)).shown_in("deg/s2").min(0.0);
    t.fixed("tau_eta",      "s",      "time constant of each first-order stage of the eta filter",  place!(s.range.tau)).min(0.0);
    t.fixed("eta_0",        "rad",    "initial desired elevation eta_des(t_0)",                     place!(s.eta_0)).shown_in("deg").min(0.0).max(RIGHT);
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for i in 0..3 { t.input(indexed("v_cmd[#]", &[i]), "m/s", "velocity command (the DIB output), world frame", place!(s.v_cmd[i])); }
    t.input("eta_dot_cmd", "rad/s", "elevation rate command of the operator", place!(s.eta_dot_cmd)).shown_in("deg/s");
}

/// The shaped references; none feeds through (see the module docs).
#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    for i in 0..3 {
        t.output(indexed("x_ref[#]", &[i]), "m",    "shaped position",     NO_INPUTS, move |s: &Fmu| at(&s.out_track.x_ref, i));
        t.output(indexed("v_ref[#]", &[i]), "m/s",  "shaped velocity",     NO_INPUTS, move |s: &Fmu| at(&s.out_track.v_ref, i));
        t.output(indexed("a_ref[#]", &[i]), "m/s2", "shaped acceleration", NO_INPUTS, move |s: &Fmu| at(&s.out_track.a_ref, i));
    }
    t.output("eta_des",      "rad",    "desired elevation",              NO_INPUTS, |s: &Fmu| s.out_range.eta_des).shown_in("deg");
    t.output("eta_dot_des",  "rad/s",  "desired elevation rate",         NO_INPUTS, |s: &Fmu| s.out_range.eta_dot_des).shown_in("deg/s");
    t.output("eta_ddot_des", "rad/s2", "desired elevation acceleration", NO_INPUTS, |s: &Fmu| s.out_range.eta_ddot_des).shown_in("deg/s2");
}

impl Model for InputShaperFmu {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "InputShaper",
            "Input shaper of Masone & Stegagno (JIRS 2021), Appendix A: double low-pass \
                          filter, saturated tracking (Eq. 48) and bang-bang range limit (Eq. 49)",
            0.01
        )
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::new();
        tracking_parameters(&mut t);
        range_parameters(&mut t);
        inputs(&mut t);
        outputs(&mut t);
        t.into_vec()
    }

    fn new(_ctx: &Context) -> Result<Self, String> {
        let (tracking, range) = (TrackingParams::default(), RangeParams::default());
        let (x_0, eta_0) = (Vector3::zeros(), 40f64.to_radians());
        let (track, range_out) = rest_samples(x_0, eta_0);
        Ok(InputShaperFmu {
            tracking,
            range,
            x_0,
            eta_0,
            v_cmd: Vector3::zeros(),
            eta_dot_cmd: 0.0,
            tracker: Tracker::new(tracking, TrackingState::at_rest(x_0))?,
            limiter: RangeLimiter::new(range, RangeState::at_rest(eta_0))?,
            t_0: 0.0,
            done: 0,
            last_track: track,
            last_range: range_out,
            out_track: track,
            out_range: range_out,
        })
    }

    /// Both shapers at rest at the start values, from the parameters as set.
    fn rebuild(&mut self, _ctx: &Context, _t: f64) -> Result<(), String> {
        let (lo, hi) = (self.range.eta_min, self.range.eta_max);
        if !(lo <= self.eta_0 && self.eta_0 <= hi) {
            return Err(format!(
                "input shaper: eta_0 = {} rad is outside [eta_min, eta_max] = [{lo}, {hi}] rad",
                self.eta_0
            ));
        }
        self.tracker = Tracker::new(self.tracking, TrackingState::at_rest(self.x_0))?;
        self.limiter = RangeLimiter::new(self.range, RangeState::at_rest(self.eta_0))?;
        self.done = 0;
        Ok(())
    }

    /// The shapers are as `rebuild` left them (the layer calls it first if a parameter changed).
    fn initialize(&mut self, _ctx: &Context, start_time: f64) -> Result<(), String> {
        self.t_0 = start_time;
        self.update_outputs(start_time)
    }

    fn update_outputs(&mut self, t: f64) -> Result<(), String> {
        match self.done.checked_sub(1) {
            // Before the first sample: at rest at the (possibly just set) initial values.
            None => (self.out_track, self.out_range) = rest_samples(self.x_0, self.eta_0),
            Some(last) => {
                let t_s = self.tracker.params().t_s;
                let sigma = (t - self.sample_time(last)).max(0.0).min(t_s);
                self.out_track = self.last_track.at(sigma);
                self.out_range = self.last_range.at(sigma);
            }
        }
        Ok(())
    }

    fn do_step(&mut self, _ctx: &Context, t: f64, h: f64) -> Result<StepOutcome, String> {
        let t_end = t + h;
        let t_s = self.tracker.params().t_s;
        // Samples within T*1e-9 of t + h belong to the next step (they see its inputs).
        let tol = 1e-9 * t_s;
        if (t_end - self.sample_time(self.done)) / t_s > MAX_SAMPLES_PER_STEP {
            return Err(format!(
                "input shaper: step h = {h} s needs more than {MAX_SAMPLES_PER_STEP} samples of T = {t_s} s"
            ));
        }
        while self.sample_time(self.done) < t_end - tol {
            self.last_track = self.tracker.sample(&self.v_cmd);
            self.last_range = self.limiter.sample(self.eta_dot_cmd);
            self.done += 1;
        }
        self.update_outputs(t_end)?;
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    /// The parameters as set and the shapers' own: they differ while a rebuild is pending.
    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&(&self.tracking, &self.range, &self.x_0, self.eta_0))?;
        out.put(&(&self.v_cmd, self.eta_dot_cmd))?;
        out.put(&(self.tracker.params(), self.tracker.state()))?;
        out.put(&(self.limiter.params(), self.limiter.state()))?;
        out.put(&(self.t_0, self.done))?;
        out.put(&(&self.last_track, &self.last_range))?;
        out.put(&(&self.out_track, &self.out_range))
    }

    /// Reads what `save_state` wrote, pair by pair; nothing changes unless both shapers accept
    /// their parameters.
    fn load_state(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let (tracking, range, x_0, eta_0) = input.get()?;
        let (v_cmd, eta_dot_cmd) = input.get()?;
        let (tracker_params, tracker_state) = input.get()?;
        let (limiter_params, limiter_state) = input.get()?;
        let (t_0, done) = input.get()?;
        let (last_track, last_range) = input.get()?;
        let (out_track, out_range) = input.get()?;
        *self = InputShaperFmu {
            tracking,
            range,
            x_0,
            eta_0,
            v_cmd,
            eta_dot_cmd,
            tracker: Tracker::new(tracker_params, tracker_state)?,
            limiter: RangeLimiter::new(limiter_params, limiter_state)?,
            t_0,
            done,
            last_track,
            last_range,
            out_track,
            out_range,
        };
        Ok(())
    }
}
