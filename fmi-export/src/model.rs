//! The trait a component implements to become an FMI 2.0 Co-Simulation FMU.
//!
//! The component stays small (like a Reference FMU's `model.c`): it states its variables, how to
//! construct itself, how to refresh outputs, and how to advance one communication step. The export
//! layer ([`crate::instance`], [`crate::export_fmu!`]) does everything else: the state machine, argument
//! checks, value-reference lookup, logging, panics, resource URIs and modelDescription.xml.

use std::path::Path;

use crate::variable::Variable;

/// Static facts about a component that go into modelDescription.xml.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    /// `modelName`, also the base name of the `.fmu` archive.
    pub model_name: String,
    /// `modelIdentifier`: the shared library's file name without extension; a C identifier.
    pub model_identifier: String,
    pub description: String,
    /// `DefaultExperiment` (start, stop, step size) in s.
    pub default_start_time: f64,
    pub default_stop_time: f64,
    pub default_step_size: f64,
    /// Whether doStep accepts any h > 0 (`canHandleVariableCommunicationStepSize`).
    pub variable_step: bool,
}

/// What the export layer gives a component when it is built or stepped.
pub struct Context<'a> {
    /// Name given to fmi2Instantiate.
    pub instance_name: &'a str,
    /// The FMU's unpacked `resources/` directory, when it can be found (borrowed: building a
    /// context for every doStep must not allocate).
    pub resources: Option<&'a Path>,
    pub(crate) logger: &'a dyn Fn(LogLevel, &str),
}

impl<'a> Context<'a> {
    /// A context for driving a [`Model`] directly (tests, benchmarks, composite models).
    pub fn new(
        instance_name: &'a str,
        resources: Option<&'a Path>,
        logger: &'a dyn Fn(LogLevel, &str),
    ) -> Self {
        Context {
            instance_name,
            resources,
            logger,
        }
    }

    /// Sends a message to the importer's logger (category chosen from the level).
    pub fn log(&self, level: LogLevel, message: &str) {
        (self.logger)(level, message);
    }
}

/// Levels a component may log at; each maps to one of the FMU's LogCategories.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogLevel {
    /// Category `logEvents`, status fmi2OK: only when the importer enabled it.
    Info,
    /// Category `logStatusWarning`, status fmi2Warning.
    Warning,
    /// Category `logStatusError`, status fmi2Error.
    Error,
}

/// Result of one communication step.
#[derive(Clone, Debug, PartialEq)]
pub enum StepOutcome {
    /// The step was computed up to t + h.
    Completed,
    /// The step could not be computed (fmi2Discard); the importer may retry with a smaller h.
    Discard(String),
    /// The model has reached its end (fmi2Discard with fmi2Terminated = true) at the given time.
    Terminate { at: f64, reason: String },
}

/// A component exported as an FMI 2.0 Co-Simulation FMU.
///
/// All times are in s. Every method returns `Err(message)` on failure; the export layer turns it into
/// fmi2Error and logs the message.
pub trait Model: Sized + Send + 'static {
    fn info() -> ModelInfo;

    /// The variables, in value-reference order. Must be the same list for every call.
    fn variables() -> Vec<Variable<Self>>;

    /// An instance with every variable at its start value.
    fn new(ctx: &Context) -> Result<Self, String>;

    /// fmi2ExitInitializationMode: parameters and initial inputs are final from here on.
    fn initialize(&mut self, _ctx: &Context, _start_time: f64) -> Result<(), String> {
        Ok(())
    }

    /// Recomputes outputs from the current inputs and state at time `t`, without advancing.
    /// Called before the first get after any set, in Initialization Mode and between steps.
    fn update_outputs(&mut self, _t: f64) -> Result<(), String> {
        Ok(())
    }

    /// Advances from `t` to `t + h`, then leaves the outputs at `t + h`.
    fn do_step(&mut self, ctx: &Context, t: f64, h: f64) -> Result<StepOutcome, String>;

    /// Whether [`Model::save_state`] / [`Model::load_state`] work (canGetAndSetFMUstate and
    /// canSerializeFMUstate).
    const CAN_SAVE_STATE: bool = false;

    /// Appends the whole state (parameters, inputs and internal state) to `out`.
    fn save_state(&self, _out: &mut Vec<u8>) -> Result<(), String> {
        Err("this FMU cannot save its state".into())
    }

    /// Restores a state written by [`Model::save_state`].
    fn load_state(&mut self, _bytes: &[u8]) -> Result<(), String> {
        Err("this FMU cannot restore a state".into())
    }
}
