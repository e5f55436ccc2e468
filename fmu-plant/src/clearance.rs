//! Clearance: minimum distances between the obstacles and the system's parts (payload box,
//! quadrotor cylinders, cables as segments B_i-A_i), with parry's distance queries.
//!
//! Cables are not colliders (a rope joint has no shape), so a cable crossing an obstacle shows
//! here as clearance 0, not as a contact.

use rapier3d_f64::parry::bounding_volume::Aabb;
use rapier3d_f64::parry::query;
use rapier3d_f64::parry::shape::{Segment, Shape};
use rapier3d_f64::prelude::*;

use crate::physics::Plant;

/// Reported when there is no obstacle, m (finite, so that CSV results and plots stay usable).
pub const NO_OBSTACLE: f64 = 1.0e3;

/// Distances are exact below this, m; farther away they are the bounding-box distance, a lower
/// bound that is itself at least this large.
pub const EXACT_WITHIN: f64 = 1.0;

/// Distances in m; 0 when touching or overlapping.
#[derive(Clone, Debug, PartialEq)]
pub struct Clearance {
    pub payload: f64,
    pub quads: Vec<f64>,
    pub cables: Vec<f64>,
    /// The smallest of all of the above.
    pub min: f64,
}

impl Clearance {
    pub fn new(m: usize) -> Self {
        Clearance {
            payload: NO_OBSTACLE,
            quads: vec![NO_OBSTACLE; m],
            cables: vec![NO_OBSTACLE; m],
            min: NO_OBSTACLE,
        }
    }

    /// Recomputes every distance from the plant's current state (no allocation).
    pub fn update(&mut self, plant: &Plant) {
        let colliders = &plant.state.sets.colliders;
        let handles = &plant.state.handles;
        // Exact distances only to obstacles whose bounding box is nearer than both the best so
        // far and EXACT_WITHIN (GJK queries are most of the cost of a step).
        let to_obstacles = |pose: &Pose, shape: &dyn Shape| -> f64 {
            let aabb = shape.compute_aabb(pose);
            handles
                .obstacles
                .iter()
                .filter_map(|h| colliders.get(*h))
                .fold(NO_OBSTACLE, |best, o| {
                    let lower = aabb_distance(&aabb, &o.compute_aabb());
                    if lower >= best {
                        return best;
                    }
                    if lower >= EXACT_WITHIN {
                        return lower;
                    }
                    query::distance(pose, shape, o.position(), o.shape())
                        .map_or(best, |d| best.min(d.distance.max(0.0)))
                })
        };
        let of_collider = |h: ColliderHandle| {
            colliders
                .get(h)
                .map_or(NO_OBSTACLE, |c| to_obstacles(c.position(), c.shape()))
        };
        self.payload = of_collider(handles.payload_collider);
        self.min = self.payload;
        for (d, h) in self.quads.iter_mut().zip(&handles.quad_colliders) {
            *d = of_collider(*h);
            self.min = self.min.min(*d);
        }
        for (i, d) in self.cables.iter_mut().enumerate() {
            *d = plant.cable(i).map_or(NO_OBSTACLE, |c| {
                to_obstacles(&Pose::IDENTITY, &Segment::new(c.b, c.a))
            });
            self.min = self.min.min(*d);
        }
    }
}

/// Distance between two axis-aligned boxes (0 when they overlap): a lower bound of the distance
/// between the shapes they enclose.
fn aabb_distance(a: &Aabb, b: &Aabb) -> f64 {
    let gap = (b.mins - a.maxs).max(a.mins - b.maxs).max(Vector::ZERO);
    gap.length()
}
