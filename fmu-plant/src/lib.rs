//! The rapier plant.
