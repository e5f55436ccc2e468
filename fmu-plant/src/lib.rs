//! The rapier plant: payload, m quadrotors, rope cables and obstacles, exported as CablePlant.fmu.
//!
//! [`physics::Plant`] is the world (any m, for tests and benchmarks); [`truth`] reads the noise-free
//! state, [`sensors`] adds the measurement noise, [`clearance`] measures distances to obstacles.

pub mod clearance;
pub mod config;
pub mod fmu;
pub mod hover;
pub mod math;
pub mod outputs;
pub mod params;
pub mod physics;
pub mod sensors;
pub mod truth;
pub mod ziggurat;

pub use config::PlantConfig;
pub use fmu::CablePlantFmu;
pub use physics::{Inputs, Plant};
