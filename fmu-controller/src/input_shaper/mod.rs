//! The input shaper of Appendix A (Fig. 21): a piecewise-continuous, possibly unbounded
//! velocity-like command becomes a smooth reference that respects velocity, acceleration and (for
//! the elevation channel) range limits.
//!
//! - [`lowpass`]: the double low-pass filter that makes the command C1 (its integral C2).
//! - [`tracking`]: Eq. 48, saturated tracking of the filtered 3-vector (DIB output, Section 4.2.3)
//!   with the discrete-time velocity bound; outputs `x_ref, v_ref, a_ref`.
//! - [`range_limit`]: Eq. 49, the elevation channel (Section 4.2.1) with the bang-bang range limit;
//!   outputs `eta_des, eta_dot_des, eta_ddot_des`.
//! - [`tilt_limit`]: Appendix A's roll/pitch saturation of the rotational reference (Section
//!   5.1.2): Eq. 49's range rule on the roll and pitch of the attitude shaped by Eq. 48.
//! - [`InputShaperFmu`]: the translational and elevation channels, as `InputShaper.fmu`.
//!
//! The components are plain discrete-time systems with sample time `T`; one call of `sample`
//! computes one sample and allocates nothing.

mod fmu;
pub mod lowpass;
pub mod range_limit;
pub mod tilt_limit;
pub mod tracking;

pub use fmu::InputShaperFmu;
pub use range_limit::{RangeActivity, RangeLimiter, RangeParams, RangeSample, RangeState};
pub use tilt_limit::{limit_tilt, project as project_tilt, TiltActivity, TiltParams};
pub use tracking::{Saturation, Tracker, TrackingParams, TrackingSample, TrackingState};
