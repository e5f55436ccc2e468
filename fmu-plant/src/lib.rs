//! The rapier plant: payload, m quadrotors, rope cables and obstacles, exported as CablePlant.fmu.
//!
//! [`physics::Plant`] is the world (any m, for tests and benchmarks); [`truth`] reads the noise-free
//! state, [`sensors`] adds the measurement noise, [`clearance`] measures distances to obstacles.

pub mod clearance;
pub mod config;
pub mod math;
pub mod physics;
pub mod sensors;
pub mod truth;

pub use config::PlantConfig;
pub use physics::{Inputs, Plant};
