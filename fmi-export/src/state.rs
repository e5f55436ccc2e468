//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4, Section 4.2.4): the states and, for each function,
//! the set of states in which it may be called.

/// A state of the Co-Simulation state machine. `stepInProgress` never occurs: doStep is synchronous.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
}

impl Mode {
    const fn bit(self) -> u8 {
        1 << (self as u8)
    }

    pub(crate) fn to_byte(self) -> u8 {
        self as u8
    }

    pub(crate) fn from_byte(b: u8) -> Option<Mode> {
        use Mode::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ]
        .into_iter()
        .find(|m| m.to_byte() == b)
    }
}

/// The part of an instance's state that lives in the export layer (saved with FMU states): where
/// the state machine is and the instance's time base.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Clock {
    pub mode: Mode,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// The current communication point: where the next doStep must start, in s.
    pub time: f64,
    /// Set when doStep returned fmi2Discard because the model ended (fmi2Terminated status).
    pub terminated: bool,
    /// fmi2LastSuccessfulTime, in s.
    pub last_successful_time: f64,
}

impl Clock {
    /// A fresh instance's clock: Instantiated, at `start` (s), no stop time.
    pub(crate) fn at(start: f64) -> Clock {
        Clock {
            mode: Mode::Instantiated,
            start_time: start,
            stop_time: None,
            time: start,
            terminated: false,
            last_successful_time: start,
        }
    }
}

/// A set of states, as a bit mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Modes(u8);

impl Modes {
    // `i < modes.len()` bounds the index; `get` is not usable in a const fn loop like this.
    #[allow(clippy::indexing_slicing)]
    pub const fn of(modes: &[Mode]) -> Modes {
        let mut bits = 0;
        let mut i = 0;
        while i < modes.len() {
            bits |= modes[i].bit();
            i += 1;
        }
        Modes(bits)
    }

    pub fn contains(self, mode: Mode) -> bool {
        self.0 & mode.bit() != 0
    }
}

use Mode::*;

/// Every state an instance can be in.
pub const ANY: Modes = Modes::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
pub const SET_DEBUG_LOGGING: Modes = ANY;
pub const FREE_INSTANCE: Modes = ANY;
pub const RESET: Modes = ANY;
pub const SETUP_EXPERIMENT: Modes = Modes::of(&[Instantiated]);
pub const ENTER_INITIALIZATION_MODE: Modes = Modes::of(&[Instantiated]);
pub const EXIT_INITIALIZATION_MODE: Modes = Modes::of(&[InitializationMode]);
/// The standard allows stepComplete and stepFailed; libcosim also terminates instances it never
/// initialized, so Instantiated and InitializationMode are accepted too (nothing to clean up there).
pub const TERMINATE: Modes = Modes::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
]);
pub const GET: Modes = Modes::of(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
pub const SET: Modes = Modes::of(&[Instantiated, InitializationMode, StepComplete]);
pub const FMU_STATE: Modes = ANY;
pub const DIRECTIONAL_DERIVATIVE: Modes = GET;
pub const SET_REAL_INPUT_DERIVATIVES: Modes =
    Modes::of(&[Instantiated, InitializationMode, StepComplete]);
pub const GET_REAL_OUTPUT_DERIVATIVES: Modes =
    Modes::of(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
pub const DO_STEP: Modes = Modes::of(&[StepComplete]);
/// cancelStep is only legal in stepInProgress, which this synchronous export layer never enters.
pub const CANCEL_STEP: Modes = Modes::of(&[]);
pub const GET_STATUS: Modes = Modes::of(&[StepComplete, StepFailed, StepCanceled, Terminated]);
