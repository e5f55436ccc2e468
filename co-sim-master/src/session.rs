//! Everything between a described system and a finished run: load its FMUs, resolve and check the
//! wiring, pick the experiment, build and execute the run.

use crate::fmu::{Fmu, LoadError, LoadOptions};
use crate::master::exit::Failure;
use crate::master::{BuildError, Recording, Run, Settings, Summary};
use crate::system::System;
use crate::wiring::{self, Problem, Wiring};

/// What can stop a run before its first step.
#[derive(Debug, thiserror::Error)]
pub enum SessionError {
    #[error(transparent)]
    Load(#[from] LoadError),
    #[error("{} problem(s) in the system:\n  {}", .0.len(), .0.iter().map(ToString::to_string).collect::<Vec<_>>().join("\n  "))]
    System(Vec<Problem>),
    #[error(transparent)]
    Build(#[from] BuildError),
}

impl SessionError {
    /// `cosim`'s exit code and message for it: 3 an FMU refused, 6 an FMU failed to instantiate, 1 the
    /// result file, 4 the system.
    pub fn failure(&self) -> Failure {
        let code = match self {
            SessionError::Load(_) => 3,
            SessionError::Build(BuildError::Call(_)) => 6,
            SessionError::Build(BuildError::Output { .. }) => 1,
            SessionError::System(_) | SessionError::Build(BuildError::Setup(_)) => 4,
        };
        Failure::new(code, self.to_string())
    }
}

/// Loads every component's FMU.
pub fn load_fmus(system: &System, options: &LoadOptions) -> Result<Vec<Fmu>, LoadError> {
    system
        .components
        .iter()
        .map(|c| Fmu::load(&c.source, options))
        .collect()
}

/// One short line for an algebraic loop, however many variables it runs through: the first few,
/// how many in all, and what usually removes it.
fn loop_warning(l: &[String]) -> String {
    const SHOWN: usize = 4;
    let head: Vec<&str> = l.iter().take(SHOWN).map(String::as_str).collect();
    let more = if l.len() > SHOWN {
        format!(" -> ... ({} variables in all)", l.len())
    } else {
        String::new()
    };
    format!(
        "algebraic loop, broken by a one-step delay: {}{more}; if these outputs do not depend on \
         this step's inputs, declare dependencies=\"\" for them in ModelStructure/Outputs",
        head.join(" -> ")
    )
}

/// Checks the system against its FMUs; algebraic loops are logged as warnings.
pub fn check(system: &System, fmus: &[Fmu]) -> Result<Wiring, SessionError> {
    let wiring = wiring::resolve(system, fmus).map_err(SessionError::System)?;
    for l in &wiring.algebraic_loops {
        log::warn!("{}", loop_warning(l));
    }
    Ok(wiring)
}

/// The experiment the way fmpy picks it: `start`/`stop` if given, else the DefaultExperiment of the
/// system (or of the single FMU), else 0 and start + 1; the step from the SSP annotations or the FMU's
/// DefaultExperiment, else 10^(round(log10(stop - start)) - 3).
pub fn default_settings(
    system: &System,
    fmus: &[Fmu],
    start: Option<f64>,
    stop: Option<f64>,
) -> Settings {
    let mut s = Settings::default();
    let mut e = system.experiment;
    if let [fmu] = fmus {
        if let Some(de) = &fmu.description.default_experiment {
            e.start_time = e.start_time.or(de.start_time);
            e.stop_time = e.stop_time.or(de.stop_time);
            e.step_size = e.step_size.or(de.step_size);
            s.tolerance = de.tolerance;
        }
    }
    s.start_time = start.or(e.start_time).unwrap_or(0.0);
    s.stop_time = stop.or(e.stop_time).unwrap_or(s.start_time + 1.0);
    s.step_size = e
        .step_size
        .unwrap_or_else(|| fmpy_step(s.stop_time - s.start_time));
    s
}

/// fmpy's default step for a run of `span` seconds.
pub fn fmpy_step(span: f64) -> f64 {
    if span > 0.0 {
        10f64.powf(span.log10().round() - 3.0)
    } else {
        1e-3
    }
}

/// Builds and executes the run; `progress` sees each recorded time.
pub fn execute(
    system: &System,
    fmus: &[Fmu],
    wiring: &Wiring,
    settings: Settings,
    recording: &Recording<'_>,
    progress: &mut dyn FnMut(f64),
) -> Result<Summary, SessionError> {
    let mut run = Run::build(system, fmus, wiring, settings, recording)?;
    let mut summary = run.execute(&wiring.starts, progress);
    summary.algebraic_loops = wiring.algebraic_loops.clone();
    Ok(summary)
}
