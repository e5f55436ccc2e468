//! Counts contacts as they start: one per pair of colliders (payload, quadrotors, obstacles) that
//! begins touching, in total and by the kinds of the two parts.

use std::sync::atomic::{AtomicU64, Ordering};

use rapier3d_f64::prelude::*;
use serde::{Deserialize, Serialize};

/// Contacts started so far, by what touched what.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ContactCounts {
    /// Every pair of parts that began touching.
    pub total: u64,
    /// The payload or a quadrotor against an obstacle.
    pub obstacles: u64,
    /// Two quadrotors.
    pub quadrotors: u64,
    /// A quadrotor and the payload.
    pub payload_quadrotor: u64,
}

impl ContactCounts {
    pub fn add(&mut self, other: ContactCounts) {
        self.total += other.total;
        self.obstacles += other.obstacles;
        self.quadrotors += other.quadrotors;
        self.payload_quadrotor += other.payload_quadrotor;
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Part {
    Obstacle,
    Payload,
    Quadrotor,
}

/// The event handler of one rapier step (rapier calls it through a shared reference).
pub struct Counter {
    payload: RigidBodyHandle,
    total: AtomicU64,
    obstacles: AtomicU64,
    quadrotors: AtomicU64,
    payload_quadrotor: AtomicU64,
}

impl Counter {
    pub fn new(payload: RigidBodyHandle) -> Self {
        Counter {
            payload,
            total: AtomicU64::new(0),
            obstacles: AtomicU64::new(0),
            quadrotors: AtomicU64::new(0),
            payload_quadrotor: AtomicU64::new(0),
        }
    }

    pub fn counts(&self) -> ContactCounts {
        ContactCounts {
            total: self.total.load(Ordering::Relaxed),
            obstacles: self.obstacles.load(Ordering::Relaxed),
            quadrotors: self.quadrotors.load(Ordering::Relaxed),
            payload_quadrotor: self.payload_quadrotor.load(Ordering::Relaxed),
        }
    }

    /// Obstacles are the colliders without a body (build.rs inserts them fixed, parentless).
    fn part(&self, colliders: &ColliderSet, h: ColliderHandle) -> Part {
        match colliders.get(h).and_then(|c| c.parent()) {
            None => Part::Obstacle,
            Some(b) if b == self.payload => Part::Payload,
            Some(_) => Part::Quadrotor,
        }
    }
}

impl EventHandler for Counter {
    fn handle_collision_event(
        &self,
        _bodies: &RigidBodySet,
        colliders: &ColliderSet,
        event: CollisionEvent,
        _contact_pair: Option<&ContactPair>,
    ) {
        if !event.started() || event.sensor() {
            return;
        }
        self.total.fetch_add(1, Ordering::Relaxed);
        let parts = (
            self.part(colliders, event.collider1()),
            self.part(colliders, event.collider2()),
        );
        let kind = match parts {
            (Part::Obstacle, _) | (_, Part::Obstacle) => &self.obstacles,
            (Part::Quadrotor, Part::Quadrotor) => &self.quadrotors,
            _ => &self.payload_quadrotor,
        };
        kind.fetch_add(1, Ordering::Relaxed);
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
