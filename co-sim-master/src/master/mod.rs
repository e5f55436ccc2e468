//! The master algorithms: fixed-step Jacobi and Gauss-Seidel on an integer time base, per-FMU step
//! multiples, initialization with a fixed-point pass, rollback after fmi2Discard.

mod build;
pub mod exit;
mod helper;
mod pacing;
mod run;
mod settings;
mod slot;
mod step;
mod table;

pub use build::{BuildError, Recording};
pub use run::{Recorder, Run};
pub use settings::{Algorithm, End, FmuSummary, RealTime, Settings, Summary};
pub use table::Table;
