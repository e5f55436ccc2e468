//! The reference trajectory generator of Section 4.2 (Fig. 5).
//!
//! - [`spherical`]: elevation/azimuth of a cable direction (Eq. 26) and their time derivatives.
//! - [`internal_motion`]: Eq. 29-30, the reference cable configuration N_ref and its derivatives.
//! - [`attainable`]: Eq. 32, the attainable force f(d, N) and torque tau(d, N) (box bound and the
//!   wrench-feasible LP).
//! - [`dib`]: Eq. 31, 33-34, the dynamic input boundary.
//! - [`payload_trajectory`]: DIB output -> input shaper (Appendix A) -> x_ref, x_dot_ref, x_ddot_ref.
//! - [`anchors`]: chi_ref, chi_dot_ref, chi_ddot_ref (Eq. 2, 4, 5).
//! - [`generator`]: all of the above with the inputs provider, in order, one sample at a time.
//!
//! Every block is a discrete-time system at sample time T whose `step`/`sample` computes sample k
//! and advances to k+1 without heap allocation (storage is sized at construction for m cables).

pub mod anchors;
pub mod attainable;
pub mod dib;
pub mod generator;
pub mod internal_motion;
pub mod payload_trajectory;
pub mod spherical;

pub use anchors::{anchor_reference, anchors_into, AnchorReference};
pub use attainable::{AttainableLp, Axis, Reading};
pub use dib::{Dib, DibOutput, DibParams};
pub use generator::{
    ChainSample, ChainState, ChainStateRef, Formation, GeneratorParams, InitialState,
    ObstacleSource, ReferenceChain,
};
pub use internal_motion::{CableReference, InternalMotionGenerator, InternalMotionParams};
pub use payload_trajectory::{PayloadReference, PayloadTrajectory, PayloadTrajectoryParams};
