//! One FMI 2.0 Co-Simulation export layer for every FMU of this project.
//!
//! A component implements [`Model`]; one line, `fmi_export::export_fmu!(MyModel);`, in a `cdylib` crate
//! exports every FMI 2.0 CS function (including the ones FMI Library insists on:
//! fmi2SetRealInputDerivatives, fmi2GetRealOutputDerivatives, fmi2CancelStep, fmi2Get*Status) with the
//! state machine ([`state`]), argument checks, logging and panic catching of this crate.
//! [`describe::model_description`] generates modelDescription.xml from the same declarations the ABI
//! serves.
//!
//! The split follows the Reference FMUs: this crate is their `fmi2Functions.c`, a component is their
//! `model.c`.

pub mod abi;
pub mod describe;
mod export;
pub mod harness;
/// The FMI 2.0 C types, shared with the importer (`co-sim-master`).
pub use fmi2_abi as ffi;
pub mod fmu_state;
mod instance;
pub mod model;
pub mod resources;
mod set_rules;
pub mod state;
pub mod table;
pub mod units;
pub mod variable;

pub use fmu_state::{StateReader, StateWriter};
pub use model::{Context, LogLevel, Model, ModelInfo, Provenance, StepOutcome};
pub use model_description::{Causality, Initial, Variability};
pub use table::Table;
pub use variable::{Access, Variable};
