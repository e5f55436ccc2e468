//! `InputShaper.fmu`: the shapers of Eq. 48 (3-vector, `v_cmd` -> `x_ref, v_ref, a_ref`) and Eq. 49
//! (elevation, `eta_dot_cmd` -> `eta_des` and its derivatives) as one FMI 2.0 Co-Simulation model.
//!
//! Time: both shapers run on their own sample grid `s_k = t_0 + k T` (parameter `T`), independent of
//! the communication step `h`, so any `h > 0` works (`canHandleVariableCommunicationStepSize`).
//! doStep(t, h) computes every sample with `t <= s_k < t + h` using the inputs set at `t`; the outputs
//! at `t + h` are the shaped trajectory evaluated between samples with the last sample's acceleration
//! held, which is exact for the sampled system. A sample at `s_k = t + h` belongs to the next step,
//! so no output at a communication point depends on the input set there: no direct feedthrough.

use fmi_export::{Context, Model, ModelInfo, StepOutcome, Variability, Variable};
use nalgebra::Vector3;

use super::range_limit::{RangeActivity, RangeLimiter, RangeParams, RangeSample, RangeState};
use super::snapshot::{self, Loader, Saver, Visitor};
use super::tracking::{Saturation, Tracker, TrackingParams, TrackingSample, TrackingState};

/// A step longer than this many samples is refused rather than run for minutes.
const MAX_SAMPLES_PER_STEP: f64 = 1e8;

/// The input shaper of Appendix A as an FMU.
#[derive(Clone, Copy, Debug)]
pub struct InputShaperFmu {
    // Parameters (fixed), as set by the importer.
    tracking: TrackingParams,
    range: RangeParams,
    x_0: Vector3<f64>,
    eta_0: f64,
    // Inputs.
    v_cmd: Vector3<f64>,
    eta_dot_cmd: f64,
    // The running shapers, built from the parameters in initialize().
    tracker: Tracker,
    limiter: RangeLimiter,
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
    fn build(&mut self) -> Result<(), String> {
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

    /// `s_k` (s).
    fn sample_time(&self, k: u64) -> f64 {
        self.t_0 + k as f64 * self.tracker.params().t_s
    }

    /// Every field of the state, parameters included, for save/load.
    fn visit(&mut self, v: &mut dyn Visitor) -> Result<(), String> {
        visit_tracking_params(v, &mut self.tracking);
        visit_range_params(v, &mut self.range);
        snapshot::vector3(v, &mut self.x_0);
        v.real(&mut self.eta_0);
        snapshot::vector3(v, &mut self.v_cmd);
        v.real(&mut self.eta_dot_cmd);
        let (mut tp, mut ts) = (*self.tracker.params(), *self.tracker.state());
        visit_tracking_params(v, &mut tp);
        snapshot::vector3(v, &mut ts.filter.v_lp);
        snapshot::vector3(v, &mut ts.filter.v_dot_lp);
        snapshot::vector3(v, &mut ts.x_ref);
        snapshot::vector3(v, &mut ts.v_ref);
        let (mut rp, mut rs) = (*self.limiter.params(), *self.limiter.state());
        visit_range_params(v, &mut rp);
        for x in [
            &mut rs.filter.v_lp,
            &mut rs.filter.v_dot_lp,
            &mut rs.eta,
            &mut rs.eta_dot,
        ] {
            v.real(x);
        }
        v.real(&mut self.t_0);
        v.count(&mut self.done);
        for s in [&mut self.last_track, &mut self.out_track] {
            visit_tracking_sample(v, s);
        }
        for s in [&mut self.last_range, &mut self.out_range] {
            visit_range_sample(v, s);
        }
        self.tracker = Tracker::new(tp, ts)?;
        self.limiter = RangeLimiter::new(rp, rs)?;
        Ok(())
    }
}

fn visit_tracking_params(v: &mut dyn Visitor, p: &mut TrackingParams) {
    for x in [
        &mut p.k_r,
        &mut p.v_max,
        &mut p.a_max,
        &mut p.tau,
        &mut p.t_s,
    ] {
        v.real(x);
    }
}

fn visit_range_params(v: &mut dyn Visitor, p: &mut RangeParams) {
    let RangeParams {
        k_eta,
        eta_min,
        eta_max,
        eta_dot_max,
        eta_ddot_max,
        tau,
        t_s,
    } = p;
    for x in [k_eta, eta_min, eta_max, eta_dot_max, eta_ddot_max, tau, t_s] {
        v.real(x);
    }
}

fn visit_tracking_sample(v: &mut dyn Visitor, s: &mut TrackingSample) {
    snapshot::vector3(v, &mut s.x_ref);
    snapshot::vector3(v, &mut s.v_ref);
    snapshot::vector3(v, &mut s.a_ref);
    let mut code = match s.saturation {
        Saturation::None => 0,
        Saturation::Acceleration => 1,
        Saturation::Velocity => 2,
    };
    v.count(&mut code);
    s.saturation = match code {
        1 => Saturation::Acceleration,
        2 => Saturation::Velocity,
        _ => Saturation::None,
    };
}

fn visit_range_sample(v: &mut dyn Visitor, s: &mut RangeSample) {
    for x in [&mut s.eta_des, &mut s.eta_dot_des, &mut s.eta_ddot_des] {
        v.real(x);
    }
    let mut code = match s.activity {
        RangeActivity::Free => 0,
        RangeActivity::Saturated => 1,
        RangeActivity::Range => 2,
    };
    v.count(&mut code);
    s.activity = match code {
        1 => RangeActivity::Saturated,
        2 => RangeActivity::Range,
        _ => RangeActivity::Free,
    };
}

/// A fixed Real parameter.
fn parameter(
    name: &str,
    unit: &str,
    text: &str,
    get: impl Fn(&InputShaperFmu) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut InputShaperFmu, f64) + Send + Sync + 'static,
) -> Variable<InputShaperFmu> {
    Variable::real(name, get)
        .set_real(set)
        .parameter(Variability::Fixed)
        .unit(unit)
        .describe(text)
}

/// An output without direct feedthrough.
fn output(
    name: &str,
    unit: &str,
    text: &str,
    get: impl Fn(&InputShaperFmu) -> f64 + Send + Sync + 'static,
) -> Variable<InputShaperFmu> {
    Variable::real(name, get)
        .output(&[])
        .unit(unit)
        .describe(text)
}

/// Component `i` (0-based) of a vector; `get` cannot fail for i < 3.
fn at(v: &Vector3<f64>, i: usize) -> f64 {
    v.get(i).copied().unwrap_or(f64::NAN)
}

fn set_at(v: &mut Vector3<f64>, i: usize, x: f64) {
    if let Some(c) = v.get_mut(i) {
        *c = x;
    }
}

fn tracking_parameters() -> Vec<Variable<InputShaperFmu>> {
    let mut vars = vec![
        parameter(
            "k_r",
            "1/s",
            "Eq. 48 tracking gain k_r",
            |m| m.tracking.k_r,
            |m, x| m.tracking.k_r = x,
        ),
        parameter(
            "V",
            "m/s",
            "velocity limit V: ||v_ref|| <= V",
            |m| m.tracking.v_max,
            |m, x| m.tracking.v_max = x,
        ),
        parameter(
            "A",
            "m/s2",
            "acceleration limit A: ||a_ref|| <= A",
            |m| m.tracking.a_max,
            |m, x| m.tracking.a_max = x,
        ),
        parameter(
            "tau_r",
            "s",
            "time constant of each first-order stage of the v_cmd filter",
            |m| m.tracking.tau,
            |m, x| m.tracking.tau = x,
        ),
        parameter(
            "T",
            "s",
            "internal sample time of both shapers",
            |m| m.tracking.t_s,
            |m, x| {
                m.tracking.t_s = x;
                m.range.t_s = x;
            },
        ),
    ];
    for i in 0..3 {
        vars.push(parameter(
            &format!("x_0[{}]", i + 1),
            "m",
            "initial shaped position x_ref(t_0)",
            move |m| at(&m.x_0, i),
            move |m, x| set_at(&mut m.x_0, i, x),
        ));
    }
    // k_r, V, A, tau_r, T: zero is caught by TrackingParams::validate, negatives already here.
    for v in vars.iter_mut().take(5) {
        v.min = Some(0.0);
    }
    vars
}

fn range_parameters() -> Vec<Variable<InputShaperFmu>> {
    let angle = |v: Variable<InputShaperFmu>| {
        v.display_unit("deg")
            .bounds(Some(0.0), Some(core::f64::consts::FRAC_PI_2))
    };
    vec![
        parameter(
            "k_eta",
            "1/s",
            "Eq. 49 tracking gain k_eta",
            |m| m.range.k_eta,
            |m, x| m.range.k_eta = x,
        )
        .bounds(Some(0.0), None),
        angle(parameter(
            "eta_min",
            "rad",
            "lower elevation limit",
            |m| m.range.eta_min,
            |m, x| m.range.eta_min = x,
        )),
        angle(parameter(
            "eta_max",
            "rad",
            "upper elevation limit",
            |m| m.range.eta_max,
            |m, x| m.range.eta_max = x,
        )),
        parameter(
            "eta_dot_max",
            "rad/s",
            "elevation rate limit",
            |m| m.range.eta_dot_max,
            |m, x| m.range.eta_dot_max = x,
        )
        .display_unit("deg/s")
        .bounds(Some(0.0), None),
        parameter(
            "eta_ddot_max",
            "rad/s2",
            "elevation acceleration limit, also the braking deceleration",
            |m| m.range.eta_ddot_max,
            |m, x| m.range.eta_ddot_max = x,
        )
        .display_unit("deg/s2")
        .bounds(Some(0.0), None),
        parameter(
            "tau_eta",
            "s",
            "time constant of each first-order stage of the eta filter",
            |m| m.range.tau,
            |m, x| m.range.tau = x,
        )
        .bounds(Some(0.0), None),
        angle(parameter(
            "eta_0",
            "rad",
            "initial desired elevation eta_des(t_0)",
            |m| m.eta_0,
            |m, x| m.eta_0 = x,
        )),
    ]
}

fn inputs() -> Vec<Variable<InputShaperFmu>> {
    let mut vars: Vec<_> = (0..3)
        .map(|i| {
            Variable::real(format!("v_cmd[{}]", i + 1), move |m: &InputShaperFmu| {
                at(&m.v_cmd, i)
            })
            .set_real(move |m, x| set_at(&mut m.v_cmd, i, x))
            .input()
            .unit("m/s")
            .describe("velocity command (the DIB output), world frame")
        })
        .collect();
    vars.push(
        Variable::real("eta_dot_cmd", |m: &InputShaperFmu| m.eta_dot_cmd)
            .set_real(|m, x| m.eta_dot_cmd = x)
            .input()
            .unit("rad/s")
            .display_unit("deg/s")
            .describe("elevation rate command of the operator"),
    );
    vars
}

fn outputs() -> Vec<Variable<InputShaperFmu>> {
    let mut vars = Vec::new();
    for i in 0..3 {
        let n = i + 1;
        vars.push(output(
            &format!("x_ref[{n}]"),
            "m",
            "shaped position",
            move |m| at(&m.out_track.x_ref, i),
        ));
        vars.push(output(
            &format!("v_ref[{n}]"),
            "m/s",
            "shaped velocity",
            move |m| at(&m.out_track.v_ref, i),
        ));
        vars.push(output(
            &format!("a_ref[{n}]"),
            "m/s2",
            "shaped acceleration",
            move |m| at(&m.out_track.a_ref, i),
        ));
    }
    vars.push(
        output("eta_des", "rad", "desired elevation", |m| {
            m.out_range.eta_des
        })
        .display_unit("deg"),
    );
    vars.push(
        output("eta_dot_des", "rad/s", "desired elevation rate", |m| {
            m.out_range.eta_dot_des
        })
        .display_unit("deg/s"),
    );
    vars.push(
        output(
            "eta_ddot_des",
            "rad/s2",
            "desired elevation acceleration",
            |m| m.out_range.eta_ddot_des,
        )
        .display_unit("deg/s2"),
    );
    vars
}

impl Model for InputShaperFmu {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "InputShaper".into(),
            model_identifier: "InputShaper".into(),
            description:
                "Input shaper of Masone & Stegagno (JIRS 2021), Appendix A: double low-pass \
                          filter, saturated tracking (Eq. 48) and bang-bang range limit (Eq. 49)"
                    .into(),
            default_start_time: 0.0,
            default_stop_time: 10.0,
            default_step_size: 0.01,
            variable_step: true,
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut vars = tracking_parameters();
        vars.extend(range_parameters());
        vars.extend(inputs());
        vars.extend(outputs());
        vars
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

    fn initialize(&mut self, _ctx: &Context, start_time: f64) -> Result<(), String> {
        self.build()?;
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

    fn save_state(&self, out: &mut Vec<u8>) -> Result<(), String> {
        let mut copy = *self;
        copy.visit(&mut Saver::new(out))
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut copy = *self;
        let mut loader = Loader::new(bytes)?;
        let visited = copy.visit(&mut loader);
        loader.finish()?;
        visited?;
        *self = copy;
        Ok(())
    }
}
