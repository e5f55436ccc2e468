//! The closed-loop controller of Section 4.3: the task-space controller (Eq. 35) gives the wrench
//! on the payload, the tension distribution (crate::tension, Eq. 36-42) the cable tensions, and one
//! joint-space controller per quadrotor (Eq. 43-44) its thrust and torques.

pub mod joint_space;
pub mod task_space;

pub use joint_space::{JointSpaceController, JointSpaceGains, UavCommand, UavReference, UavState};
pub use task_space::{PayloadReference, PayloadState, TaskSpaceController, TaskSpaceGains};
