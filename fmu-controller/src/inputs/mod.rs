//! The inputs provider of Section 4.1 (Fig. 3): the operator's commands (4.1.1) and the obstacle
//! avoidance of Eq. 27-28 (4.1.2).
//!
//! - [`human`]: 6-D velocity command with roll-pitch-yaw rates -> `p_dot_hmn`, `omega_hmn` (F_W),
//!   and the elevation rate `^P eta_dot_hmn` broadcast to all cables.
//! - [`spheres`]: the sphere approximation of payload, cables and quadrotors (Fig. 4a).
//! - [`distance`]: exact signed distance and direction from a point to a box, vertical cylinder or
//!   sphere obstacle.
//! - [`potential`]: the artificial potential `U(delta)` of Fig. 4b.
//! - [`obstacle`]: Eq. 27-28, `p_dot_obs` and `omega_obs_i` with their filtered derivatives.

pub mod distance;
pub mod human;
pub mod obstacle;
pub mod potential;
pub mod spheres;

pub use distance::{ObstacleShape, Proximity};
pub use human::{HumanCommand, HumanInputs};
pub use obstacle::{ObstacleAvoidance, ObstacleParams, ObstacleState};
pub use potential::Potential;
pub use spheres::{SphereModel, SphereParams};
