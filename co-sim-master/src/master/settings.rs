//! Run settings and the run summary.

use crate::fmi2::LogRecord;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// All FMUs read their inputs from the outputs at t_k, then all step (parallelisable).
    Jacobi,
    /// FMUs step one after the other in dependency order; each reads the newest outputs.
    GaussSeidel,
}

#[derive(Clone, Debug, Serialize)]
pub struct Settings {
    pub start_time: f64,
    pub stop_time: f64,
    /// Base communication step h (s); t_k = start_time + k h.
    pub step_size: f64,
    pub algorithm: Algorithm,
    /// A result row every `output_every` base steps (and at the end).
    pub output_every: u64,
    /// Step-halving retries after fmi2Discard, when every FMU can get and set its state (0 = never,
    /// the default). Opt-in: retries need every FMU's state saved before every step, which costs
    /// time and changes the results of third-party FMUs whose fmi2GetFMUstate is not side-effect
    /// free; without it a run gives the results fmpy and libcosim give.
    pub max_retries: u32,
    /// Step independent FMUs on threads (Jacobi only).
    pub parallel: bool,
    pub tolerance: Option<f64>,
    /// fmi2Instantiate's loggingOn.
    pub fmu_logging: bool,
    /// Bound on the passes of the fixed-point iteration over connections in Initialization Mode.
    pub init_iterations: u32,
    /// Real-time pacing: simulated seconds per wall-clock second the loop keeps to (1.0: real time;
    /// `None`, the default: as fast as it goes). See `pacing.rs`.
    pub real_time: Option<f64>,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 1e-3,
            algorithm: Algorithm::Jacobi,
            output_every: 1,
            max_retries: 0,
            parallel: false,
            tolerance: None,
            fmu_logging: false,
            init_iterations: 20,
            real_time: None,
        }
    }
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum End {
    /// Reached the stop time.
    Completed,
    /// An FMU returned fmi2Discard with fmi2Terminated = true: a normal end at its last successful time.
    TerminatedByModel { instance: String, time: f64 },
    /// fmi2Discard that could not be resolved (no FMU-state support, or retries exhausted).
    Discarded {
        instance: String,
        time: f64,
        reason: String,
    },
    /// fmi2Error or fmi2Fatal.
    Failed {
        instance: String,
        function: String,
        status: String,
        /// The FMU's own reason: its last error (or warning) log message before it failed.
        reason: Option<Box<str>>,
        time: f64,
        log: Vec<LogRecord>,
    },
    /// The result file could not be written.
    OutputError { message: String, time: f64 },
    /// SIGINT or SIGTERM: the run stopped at the step boundary `time` (s), FMUs terminated.
    Interrupted { signal: String, time: f64 },
    /// The caller's progress callback stopped the run ([`super::Run::execute_until`]).
    Cancelled { time: f64, reason: String },
}

impl End {
    pub fn is_success(&self) -> bool {
        matches!(self, End::Completed | End::TerminatedByModel { .. })
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct FmuSummary {
    pub name: String,
    /// Seconds spent in this FMU's set/doStep/get calls.
    pub busy_seconds: f64,
    pub steps: u64,
}

/// The JSON run summary.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub settings: Settings,
    pub end: End,
    /// Base steps completed.
    pub steps: u64,
    /// Step halvings after fmi2Discard.
    pub retries: u64,
    /// Steps whose FMUs stepped on two threads at once (Jacobi `--parallel`; the others, when the
    /// helper thread had no core in time, stepped in turn).
    pub parallel_steps: u64,
    pub rows: u64,
    pub final_time: f64,
    pub wall_seconds: f64,
    /// Simulated seconds per wall-clock second.
    pub real_time_factor: f64,
    pub fmus: Vec<FmuSummary>,
    pub algebraic_loops: Vec<Vec<String>>,
    /// How the loop kept to the wall clock (`--real-time` runs only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub real_time: Option<RealTime>,
}

/// The real-time pacing of a run: a step overran when it ended after its wall-clock deadline
/// start + (t - t0) / factor (wall instants from the start of the first step).
#[derive(Clone, Debug, Serialize)]
pub struct RealTime {
    /// Simulated seconds per wall-clock second.
    pub factor: f64,
    /// Steps that ended after their deadline.
    pub overruns: u64,
    /// The largest lag behind a deadline (s of wall time).
    pub max_lag_seconds: f64,
}

/// More steps than this and the run is probably a mistake (a warning, not a refusal).
pub const MANY_STEPS: u64 = 100_000_000;
/// The time base t_k = t0 + k h counts k exactly in f64 only up to 2^53.
pub const MAX_STEPS: f64 = 9_007_199_254_740_992.0;

impl Settings {
    /// Whether the experiment can run on the integer time base: finite times, stop >= start, a
    /// positive step the f64 times can resolve, a step count f64 can count. `Ok(Some(warning))`
    /// for an absurd but possible number of steps.
    pub fn check(&self) -> Result<Option<String>, String> {
        let (t0, t1, h) = (self.start_time, self.stop_time, self.step_size);
        if !t0.is_finite() || !t1.is_finite() {
            return Err(format!(
                "start time {} and stop time {} must be finite",
                num(t0),
                num(t1)
            ));
        }
        if t1 < t0 {
            return Err(format!(
                "stop time {} is before the start time {}",
                num(t1),
                num(t0)
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("the step {} must be a positive number", num(h)));
        }
        if let Some(f) = self.real_time.filter(|f| !(f.is_finite() && *f > 0.0)) {
            return Err(format!(
                "the real-time factor {} must be a positive number",
                num(f)
            ));
        }
        let resolution = t0.abs().max(t1.abs()) * 4.0 * f64::EPSILON;
        if h < resolution {
            return Err(format!(
                "the step {} is below what f64 times near {} can resolve ({resolution:e}): t0 + h would equal t0",
                num(h),
                num(t0.abs().max(t1.abs()))
            ));
        }
        let n = ((t1 - t0) / h).ceil();
        if n > MAX_STEPS {
            return Err(format!(
                "{n:e} steps from {} to {} at h = {}: more than 2^53, which the integer time base cannot count",
                num(t0),
                num(t1),
                num(h)
            ));
        }
        Ok((n > MANY_STEPS as f64).then(|| {
            format!(
                "{n:e} steps from {} to {} at h = {}: is the step or the stop time a mistake?",
                num(t0),
                num(t1),
                num(h)
            )
        }))
    }
}

/// A time or step for a message: plain, or in exponent notation when very large or small.
fn num(x: f64) -> String {
    if x != 0.0 && !(1e-4..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
