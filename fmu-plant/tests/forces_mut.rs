//! The vendored rapier's force-only accessor (`RigidBodySet::get_forces_mut`, third-party/README.md):
//! forces set through it move the bodies exactly as forces set through `get_mut` do, bit for bit,
//! while the solver keeps its joint assembly; and a force that wakes a sleeping body up still brings
//! it back into the simulation.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use rapier3d_f64::prelude::*;

/// A payload hanging from `n` bodies by rope joints, all dynamic, gravity along -z: the plant's
/// shape.
struct World {
    w: PhysicsWorld,
    payload: RigidBodyHandle,
    carriers: Vec<RigidBodyHandle>,
}

impl World {
    fn new(n: usize, can_sleep: bool) -> Self {
        let mut w = PhysicsWorld::new();
        w.gravity = Vector::new(0.0, 0.0, -9.81);
        let body = || RigidBodyBuilder::dynamic().can_sleep(can_sleep);
        let (payload, _) = w.insert(body(), ColliderBuilder::cuboid(0.2, 0.2, 0.1));
        let carriers = (0..n)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / n as f64;
                let at = Vector::new(a.cos(), a.sin(), 1.0);
                let (h, _) = w.insert(body().translation(at), ColliderBuilder::ball(0.1));
                w.insert_impulse_joint(payload, h, RopeJointBuilder::new(at.length()));
                h
            })
            .collect();
        World {
            w,
            payload,
            carriers,
        }
    }

    /// Every body's pose and velocity, as bits.
    fn bits(&self) -> Vec<u64> {
        let mut out = Vec::new();
        for h in std::iter::once(&self.payload).chain(&self.carriers) {
            let b = &self.w.bodies[*h];
            let (p, q, v, w) = (b.translation(), *b.rotation(), b.linvel(), b.angvel());
            for x in [
                p.x, p.y, p.z, q.x, q.y, q.z, q.w, v.x, v.y, v.z, w.x, w.y, w.z,
            ] {
                out.push(x.to_bits());
            }
        }
        out
    }
}

/// Step k's lift on carrier i: a little more than its share of the weight, varying with k and
/// turned along the carrier's own attitude, so the forces change every step.
fn lift(k: usize, i: usize, b: &RigidBody) -> (Vector, Vector) {
    let f = 4.0 + 0.5 * ((k + 3 * i) as f64 * 0.07).sin();
    let r = *b.rotation();
    (
        r * Vector::new(0.0, 0.0, f),
        r * Vector::new(0.01, -0.02, 0.005 * i as f64),
    )
}

#[test]
fn forces_through_the_accessor_match_get_mut_bit_for_bit() {
    let mut by_get_mut = World::new(8, false);
    let mut by_accessor = World::new(8, false);
    for k in 0..300 {
        for (i, h) in by_get_mut.carriers.clone().iter().enumerate() {
            let b = by_get_mut.w.bodies.get_mut(*h).unwrap();
            let (f, t) = lift(k, i, b);
            b.reset_forces(false);
            b.reset_torques(false);
            b.add_force(f, false);
            b.add_torque(t, false);
        }
        for (i, h) in by_accessor.carriers.clone().iter().enumerate() {
            let mut b = by_accessor.w.bodies.get_forces_mut(*h).unwrap();
            let (f, t) = lift(k, i, b.body());
            b.reset_forces(false);
            b.reset_torques(false);
            b.add_force(f, false);
            b.add_torque(t, false);
        }
        by_get_mut.w.step();
        by_accessor.w.step();
        assert_eq!(by_get_mut.bits(), by_accessor.bits(), "step {k}");
    }
    // The system moved: the comparison is not of two worlds at rest.
    let z = by_accessor.w.bodies[by_accessor.payload].translation().z;
    assert!(z.abs() > 1e-3, "payload z {z}");
}

#[test]
fn a_force_that_wakes_a_sleeping_body_brings_it_back() {
    // Without gravity the formation rests, and falls asleep as rapier decides (its sleep timer).
    let mut world = World::new(3, true);
    world.w.gravity = Vector::ZERO;
    let h = world.carriers[0];
    for _ in 0..600 {
        world.w.step();
    }
    assert!(world.w.bodies[h].is_sleeping());
    assert!(world.w.bodies[world.payload].is_sleeping());
    let z0 = world.w.bodies[h].translation().z;

    // Without waking, a force on a sleeping body changes nothing: it stays asleep, unmoved.
    world
        .w
        .bodies
        .get_forces_mut(h)
        .unwrap()
        .add_force(Vector::new(0.0, 0.0, 50.0), false);
    world.w.step();
    assert!(world.w.bodies[h].is_sleeping());
    assert_eq!(world.w.bodies[h].translation().z, z0);

    // Waking: the island manager must put it (and what it is tied to) back in the active set.
    world
        .w
        .bodies
        .get_forces_mut(h)
        .unwrap()
        .add_force(Vector::new(0.0, 0.0, 50.0), true);
    for _ in 0..10 {
        world.w.step();
    }
    assert!(!world.w.bodies[h].is_sleeping());
    assert!(
        world.w.bodies[h].translation().z > z0 + 1e-3,
        "did not rise"
    );
}
