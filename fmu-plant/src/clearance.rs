//! Clearance: minimum distances between the obstacles and the system's parts (payload box,
//! quadrotor cylinders, cables as segments B_i-A_i), with parry's distance queries.
//!
//! Cables are not colliders (a rope joint has no shape), so a cable crossing an obstacle shows
//! here as clearance 0, not as a contact.
//!
//! Cost: GJK queries are dearer than a physics step, so each part first bounds its distance to
//! every obstacle by bounding boxes (obstacle boxes cached, part boxes from cheap closed forms) and
//! runs the exact query only where that bound is below both the best so far and [`EXACT_WITHIN`].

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
    /// Bounding boxes of the (fixed) obstacles, filled on the first update.
    obstacle_boxes: Vec<Aabb>,
}

impl Clearance {
    pub fn new(m: usize) -> Self {
        Clearance {
            payload: NO_OBSTACLE,
            quads: vec![NO_OBSTACLE; m],
            cables: vec![NO_OBSTACLE; m],
            min: NO_OBSTACLE,
            obstacle_boxes: Vec::new(),
        }
    }

    /// Recomputes every distance from the plant's current state (no allocation after the first).
    pub fn update(&mut self, plant: &Plant) {
        self.update_with(plant, |i| plant.cable(i).map(|c| (c.b, c.a)));
    }

    /// As [`Clearance::update`], with cable i's ends (B_i, A_i) in F_W from `cable_ends` (the
    /// outputs have them already: reading them again from the bodies cost 1.5 % of a step).
    pub fn update_with(
        &mut self,
        plant: &Plant,
        cable_ends: impl Fn(usize) -> Option<(Vector, Vector)>,
    ) {
        let colliders = &plant.state.sets.colliders;
        let handles = &plant.state.handles;
        if self.obstacle_boxes.len() != handles.obstacles.len() {
            self.obstacle_boxes = handles
                .obstacles
                .iter()
                .filter_map(|h| colliders.get(*h))
                .map(|o| o.compute_aabb())
                .collect();
        }
        let boxes = &self.obstacle_boxes;
        let to_obstacles = |pose: &Pose, shape: &dyn Shape, bound: &Aabb| -> f64 {
            handles
                .obstacles
                .iter()
                .zip(boxes)
                .fold(NO_OBSTACLE, |best, (h, obstacle_box)| {
                    let lower = aabb_distance(bound, obstacle_box);
                    if lower >= best {
                        return best;
                    }
                    if lower >= EXACT_WITHIN {
                        return lower;
                    }
                    colliders
                        .get(*h)
                        .and_then(|o| query::distance(pose, shape, o.position(), o.shape()).ok())
                        .map_or(best, |d| best.min(d.distance.max(0.0)))
                })
        };
        self.payload = colliders
            .get(handles.payload_collider)
            .map_or(NO_OBSTACLE, |c| {
                to_obstacles(c.position(), c.shape(), &c.compute_aabb())
            });
        self.min = self.payload;
        let q = &plant.cfg.quad;
        let radius = q.radius.hypot(q.half_height);
        for (d, h) in self.quads.iter_mut().zip(&handles.quad_colliders) {
            *d = colliders.get(*h).map_or(NO_OBSTACLE, |c| {
                let pose = c.position();
                let sphere = Aabb::from_half_extents(pose.translation, Vector::splat(radius));
                to_obstacles(pose, c.shape(), &sphere)
            });
            self.min = self.min.min(*d);
        }
        for (i, d) in self.cables.iter_mut().enumerate() {
            *d = cable_ends(i).map_or(NO_OBSTACLE, |(b, a)| {
                let bound = Aabb::new(b.min(a), b.max(a));
                to_obstacles(&Pose::IDENTITY, &Segment::new(b, a), &bound)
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
