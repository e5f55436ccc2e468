//! One FMI 2.0 Co-Simulation export layer for every FMU of this project.
//!
//! A component implements [`Model`]; one line, `fmi_export::export_fmu!(MyModel);`, in a `cdylib` crate
//! exports every FMI 2.0 CS function (including the ones FMI Library insists on) with the state
//! machine, argument checks, logging and panic catching of this crate. [`describe::model_description`]
//! generates modelDescription.xml from the same declarations the ABI serves.

pub mod model;
pub mod variable;

pub use model::{Context, LogLevel, Model, ModelInfo, StepOutcome};
pub use model_description::{Causality, Initial, Variability};
pub use variable::{Access, Variable};
