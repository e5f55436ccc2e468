//! The shared controller of Fig. 3 composed from the blocks of this crate, and its FMU.
//!
//! - [`params`]: every gain, limit and geometric quantity, with the paper's defaults where it gives them.
//! - [`references`]: human inputs (4.1.1), the payload trajectory generator (DIB output -> input
//!   shaper, 4.2.3 and App. A), the desired cable configuration (elevation shaper, Eq. 26, 49) and
//!   the anchor references chi_ref (Eq. 2, 4, 5).
//! - [`controller`]: one evaluation of the closed loop (task space Eq. 35 -> tension distribution
//!   Eq. 36-42 -> joint space Eq. 43-44) and the haptic feedback (Eq. 47).
//! - [`fmu`]: `SharedController.fmu` (FMI 2.0 Co-Simulation), names from `acts_interface::signals`.

pub mod controller;
pub mod fmu;
pub mod params;
pub mod references;

pub use controller::{Measured, Operator, SharedController};
pub use fmu::SharedControllerFmu;
pub use params::SharedParams;
