//! The input shaper of Appendix A (Fig. 21): a piecewise-continuous, possibly unbounded
//! velocity-like command becomes a smooth reference that respects velocity, acceleration and (for
//! the elevation channel) range limits.
//!
//! - [`lowpass`]: the double low-pass filter that makes the command C1 (its integral C2).
//! - [`tracking`]: Eq. 48, saturated tracking of the filtered 3-vector (DIB output, Section 4.2.3)
//!   with the discrete-time velocity bound; outputs `x_ref, v_ref, a_ref`.
//! - [`range_limit`]: Eq. 49, the elevation channel (Section 4.2.1) with the bang-bang range limit;
//!   outputs `eta_des, eta_dot_des, eta_ddot_des`.
//! - [`InputShaperFmu`]: both, as `InputShaper.fmu`.
//!
//! The components are plain discrete-time systems with sample time `T`; one call of `sample`
//! computes one sample and allocates nothing.

mod fmu;
pub mod lowpass;
pub mod range_limit;
pub mod tracking;

pub use fmu::InputShaperFmu;
pub use range_limit::{RangeActivity, RangeLimiter, RangeParams, RangeSample, RangeState};
pub use tracking::{Saturation, Tracker, TrackingParams, TrackingSample, TrackingState};
