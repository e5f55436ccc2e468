//! The trait a component implements to become an FMI 2.0 Co-Simulation FMU.
//!
//! The component stays small (like a Reference FMU's `model.c`): it states its variables, how to
//! construct itself, how to refresh outputs, and how to advance one communication step. The export
//! layer ([`crate::instance`], [`crate::export_fmu!`]) does everything else: the state machine, argument
//! checks, value-reference lookup, logging, panics, resource URIs and modelDescription.xml.

use std::path::Path;

use crate::fmu_state::{StateReader, StateWriter};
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
    /// Version, author, license and copyright: [`crate::provenance!`] in the model's crate.
    pub provenance: Provenance,
}

/// Who made a model and under which terms: the header attributes `version`, `author`, `license`
/// and `copyright` of modelDescription.xml. `generationDateAndTime` is not here: it is the time the
/// archive was packaged (`cargo xtask dist`, from the commit time), so that two builds of one
/// commit give the same bytes.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Provenance {
    pub version: String,
    pub author: String,
    pub license: String,
    pub copyright: String,
}

/// The [`ModelInfo`] of most models: `model_info!(name, description, step)` with
/// `modelIdentifier` = `name`, a default experiment of 0-10 s at `step` (s), any communication step
/// accepted, and the calling crate's [`Provenance`]. Change a field with struct update syntax:
/// `ModelInfo { default_stop_time: 1.0, ..model_info!(...) }`.
#[macro_export]
macro_rules! model_info {
    ($name:expr, $description:expr, $step:expr) => {
        $crate::ModelInfo {
            model_name: ::std::string::String::from($name),
            model_identifier: ::std::string::String::from($name),
            description: ::std::string::String::from($description),
            default_start_time: 0.0,
            default_stop_time: 10.0,
            default_step_size: $step,
            variable_step: true,
            provenance: $crate::provenance!(),
        }
    };
}

/// The [`Provenance`] of the calling crate, from its Cargo manifest (`version`, `authors`,
/// `license`; the workspace's for every crate of this project).
#[macro_export]
macro_rules! provenance {
    () => {
        $crate::Provenance {
            version: env!("CARGO_PKG_VERSION").to_string(),
            author: env!("CARGO_PKG_AUTHORS").replace(':', ", "),
            license: env!("CARGO_PKG_LICENSE").to_string(),
            copyright: format!("Copyright {}", env!("CARGO_PKG_AUTHORS").replace(':', ", ")),
        }
    };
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
///
/// When what is called, by the export layer ([`crate::instance`]):
///
/// - [`Model::new`] at fmi2Instantiate and fmi2Reset: every variable at its start value;
/// - [`Model::rebuild`] once after one or more *fixed* parameters were set, before anything reads the
///   model again: at fmi2EnterInitializationMode, fmi2ExitInitializationMode or the first get
///   after the change, whichever comes first;
/// - [`Model::retune`] once after one or more *tunable* parameters were set, before the next output
///   computation or step;
/// - [`Model::initialize`] at fmi2ExitInitializationMode, then [`Model::update_outputs`];
/// - [`Model::update_outputs`] before the first get after any set;
/// - [`Model::do_step`] at fmi2DoStep.
pub trait Model: Sized + Send + 'static {
    fn info() -> ModelInfo;

    /// The variables, in value-reference order. Must be the same list for every call.
    fn variables() -> Vec<Variable<Self>>;

    /// An instance with every variable at its start value.
    fn new(ctx: &Context) -> Result<Self, String>;

    /// Rebuilds what the model derives from its fixed parameters (solvers, worlds, files named by
    /// a parameter), after the importer changed any of them.
    fn rebuild(&mut self, _ctx: &Context, _t: f64) -> Result<(), String> {
        Ok(())
    }

    /// Takes in changed tunable parameters without rebuilding (gains copied into blocks).
    fn retune(&mut self) -> Result<(), String> {
        Ok(())
    }

    /// fmi2ExitInitializationMode: parameters and initial inputs are final from here on.
    fn initialize(&mut self, _ctx: &Context, _start_time: f64) -> Result<(), String> {
        Ok(())
    }

    /// Recomputes outputs from the current inputs and state at time `t`, without advancing.
    /// Called before the first get after any set, in Initialization Mode and between steps.
    fn update_outputs(&mut self, _t: f64) -> Result<(), String> {
        Ok(())
    }

    /// The Real outputs declared with [`crate::table::Table::output_slot`], by slot, as of the last
    /// [`Model::update_outputs`] or [`Model::do_step`]. fmi2GetReal copies them from this slice
    /// (one load a value) instead of calling a boxed getter a value: with hundreds of outputs the
    /// calls cost more than the model's own output computation. Default: none.
    fn real_outputs(&self) -> &[f64] {
        &[]
    }

    /// Advances from `t` to `t + h`, then leaves the outputs at `t + h`.
    fn do_step(&mut self, ctx: &Context, t: f64, h: f64) -> Result<StepOutcome, String>;

    /// Whether [`Model::save_state`] / [`Model::load_state`] work (canGetAndSetFMUstate and
    /// canSerializeFMUstate).
    const CAN_SAVE_STATE: bool = false;

    /// Version of what [`Model::save_state`] writes: bump it when that changes, so that states of
    /// the old layout are refused by name instead of misread.
    const STATE_FORMAT: u32 = 1;

    /// Writes the whole state (parameters, inputs and internal state) as serde values. The export
    /// layer frames them (tag, format, build identity, GUID, its own clock, checksum).
    fn save_state(&self, _out: &mut StateWriter<'_>) -> Result<(), String> {
        Err("this FMU cannot save its state".into())
    }

    /// Restores a state written by [`Model::save_state`], reading the values in the same order.
    /// Nothing may change unless the whole state is acceptable.
    fn load_state(&mut self, _ctx: &Context, _input: &mut StateReader<'_>) -> Result<(), String> {
        Err("this FMU cannot restore a state".into())
    }
}
