//! The system model of Section 3: kinematics (Eq. 1-15), payload dynamics (Eq. 16-21) and the
//! quadrotor model (Eq. 23-25), with the rotation conventions of docs/interface.md.

pub mod kinematics;
pub mod params;
pub mod payload;
pub mod quadrotor;
pub mod rotation;

pub use params::{PayloadParams, QuadParams, SystemParams};
