//! A Rust FMI 2.0 co-simulation master.
//!
//! - Loading: [`archive`] (safe unzip), [`fmu`] (description + binary), [`fmi2`] (C ABI, logger shim,
//!   the `Send` instance handle), [`uri`] (resource location).
//! - Describing a system: [`system`] (components, connections, start values), [`ssp`] (SSP 1.0 reader),
//!   [`wiring`] (checks with file and line, Gauss-Seidel order, algebraic loops), [`graph`] (SCCs).
//! - Running: [`master`] (Jacobi / Gauss-Seidel, integer time base, step multiples, initialization,
//!   rollback, real-time pacing), [`input`] (input CSV), [`output`] (result CSV), [`session`] (load ->
//!   check -> run), [`interrupt`] (SIGINT/SIGTERM end a run at a step boundary).
//!
//! The `cosim` binary (src/bin/cosim.rs) is a thin CLI over [`session`].

pub mod archive;
pub mod compare;
pub mod contract;
pub mod fmi2;
pub mod fmu;
pub mod graph;
pub mod input;
pub mod interrupt;
pub mod master;
pub mod output;
pub mod session;
pub mod ssp;
pub mod system;
pub mod threads;
pub mod uri;
pub mod wiring;

pub use fmu::{Fmu, LoadError, LoadOptions};
