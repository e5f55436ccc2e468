//! The controller <-> plant interface of the aerial cooperative transportation system (ACTS) of
//! Masone & Stegagno (JIRS 2021): one source for the controller FMU, the plant FMU and the SSP wiring.
//!
//! - [`M`]: the number of quadrotors of this build (`ACTS_QUADROTORS`, default 8, 6..=16).
//! - [`geometry`]: nominal physical parameters (paper Section 5) and the default cable formation.
//! - [`signals`]: FMI structured variable names with units and frames of every exchanged signal.
//! - [`world`]: the obstacle world file format (JSON) and its parser; [`task`]: the operator's
//!   waypoints and goal in a world.
//! - [`disturbances`]: the external forces of the paper's robustness test (Section 5.2, D1-D4).
//!
//! Conventions (see docs/interface.md): world frame F_W with z up and gravity along -z; payload frame
//! F_P at the payload's centre of mass; quadrotor body frames north-west-up (x forward, y left, z up,
//! thrust along +z); quaternions ordered (w, x, y, z), rotating body coordinates into world
//! coordinates; roll-pitch-yaw angles (phi, theta, psi) with R = Rz(psi) Ry(theta) Rx(phi).

include!(concat!(env!("OUT_DIR"), "/quadrotors.rs"));

pub mod disturbances;
pub mod geometry;
pub mod signals;
pub mod task;
pub mod world;

pub use geometry::Geometry;
pub use signals::Signal;
pub use task::{Task, Waypoint};
pub use world::{Obstacle, Start, World, WorldError};
