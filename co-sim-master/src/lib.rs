//! A Rust FMI 2.0 co-simulation master: loads any Co-Simulation FMU safely ([`archive`], [`fmu`],
//! [`fmi2`]), wires FMUs into a system described by SSP 1.0 ([`ssp`], [`system`], [`wiring`]), runs it
//! with fixed-step Jacobi or Gauss-Seidel ([`master`]) and writes results as the run goes ([`output`]).

pub mod archive;
pub mod fmi2;
pub mod fmu;
pub mod graph;
pub mod output;
pub mod system;
pub mod uri;
pub mod wiring;

pub use fmu::{Fmu, LoadError, LoadOptions};
pub mod input;
pub mod master;
pub mod session;
pub mod ssp;
