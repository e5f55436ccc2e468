//! The shared controller component library (paper Sections 3-4, Appendices A-B).
pub mod blocks;
pub mod control;
pub mod haptic;
pub mod haptic_device;
pub mod input_shaper;
pub mod inputs;
pub mod model;
pub mod operator;
pub mod passivity;
pub mod reference;
pub mod shared;
pub mod state;
pub mod tension;
