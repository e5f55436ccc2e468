//! Counts contacts as they start: one per pair of colliders (payload, quadrotors, obstacles) that
//! begins touching.

use std::sync::atomic::{AtomicU64, Ordering};

use rapier3d_f64::prelude::*;

#[derive(Default)]
pub struct Counter(AtomicU64);

impl Counter {
    pub fn started(&self) -> u64 {
        self.0.load(Ordering::Relaxed)
    }
}

impl EventHandler for Counter {
    fn handle_collision_event(
        &self,
        _bodies: &RigidBodySet,
        _colliders: &ColliderSet,
        event: CollisionEvent,
        _contact_pair: Option<&ContactPair>,
    ) {
        if event.started() && !event.sensor() {
            self.0.fetch_add(1, Ordering::Relaxed);
        }
    }

    fn handle_contact_force_event(
        &self,
        _dt: Real,
        _bodies: &RigidBodySet,
        _colliders: &ColliderSet,
        _contact_pair: &ContactPair,
        _total_force_magnitude: Real,
    ) {
    }

    fn handle_soft_body_tear_event(&self, _soft_bodies: &SoftBodySet, _event: &SoftBodyTearEvent) {}
}
