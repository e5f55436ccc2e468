//! Physics checks: free fall, single-quadrotor hover, slack and snap, clearance and contacts,
//! state save/restore.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use acts_interface::Obstacle;
use fmu_plant::clearance::{Clearance, NO_OBSTACLE};
use fmu_plant::config::CableConfig;
use fmu_plant::{Inputs, Plant, PlantConfig};

const H: f64 = 0.002;

/// One quadrotor on a vertical cable above the payload, which rests on a ground slab (top at z = 0).
fn single(length: f64) -> PlantConfig {
    let mut cfg = PlantConfig::default();
    cfg.payload.half_extents = [0.3, 0.2, 0.05];
    let hz = cfg.payload.half_extents[2];
    cfg.payload.p0 = [0.0, 0.0, hz];
    cfg.cables = vec![CableConfig {
        attachment: [0.0, 0.0, hz],
        length,
        n0: [0.0, 0.0, 1.0],
        quad_rpy0: [0.0; 3],
        slack0: 0.0,
    }];
    cfg.obstacles = vec![Obstacle::Box {
        centre: [0.0, 0.0, -0.5],
        half_extents: [2.0, 2.0, 0.5],
        yaw: 0.0,
    }];
    cfg
}

#[test]
fn free_fall_matches_g() {
    let mut plant = Plant::new(PlantConfig::default()).unwrap();
    let u = Inputs::zero(plant.m());
    let z0 = plant.payload().unwrap().translation().z;
    let n = 250;
    for _ in 0..n {
        plant.step(&u, H).unwrap();
    }
    let t = n as f64 * H;
    let g = plant.cfg.gravity;
    let vz = plant.payload().unwrap().linvel().z;
    assert!(
        (vz + g * t).abs() < 1e-9 * g * t,
        "payload vz {vz} vs {}",
        -g * t
    );
    for i in 0..plant.m() {
        let q = plant.quad(i).unwrap();
        assert!(
            (q.linvel().z + g * t).abs() < 1e-9 * g * t,
            "quad {i} vz {}",
            q.linvel().z
        );
        // Everything falls together: no tension, the cables neither stretch nor sag.
        let c = plant.cable(i).unwrap();
        assert!(c.tension < 1e-9, "cable {i} tension {}", c.tension);
        assert!(c.stretch.abs() < 1e-9, "cable {i} stretch {}", c.stretch);
    }
    // Semi-implicit Euler: z = z0 - g t^2 / 2 - g t dt / 2 (first-order in dt, exact in v).
    let dz = plant.payload().unwrap().translation().z - z0;
    // (rapier integrates positions per solver substep).
    let dt_sub = H / (plant.cfg.substeps * plant.cfg.solver_iterations) as f64;
    let expected = -0.5 * g * t * t - 0.5 * g * t * dt_sub;
    assert!((dz - expected).abs() < 1e-9, "dz {dz} vs {expected}");
}

#[test]
fn single_quadrotor_hovers_at_mg() {
    // 5 cm of slack: the payload on the slab does not pull on the quadrotor.
    let mut cfg = single(1.0);
    cfg.cables[0].slack0 = 0.05;
    let mut plant = Plant::new(cfg).unwrap();
    let mut u = Inputs::zero(1);
    u.thrust[0] = plant.cfg.quad.mass * plant.cfg.gravity;
    let a0 = plant.quad(0).unwrap().translation();
    for _ in 0..1000 {
        plant.step(&u, H).unwrap();
    }
    let q = plant.quad(0).unwrap();
    let drift = (q.translation() - a0).length();
    assert!(drift < 1e-9, "hovering quadrotor moved {drift} m");
    assert!(q.linvel().length() < 1e-9);
    assert_eq!(plant.cable(0).unwrap().tension, 0.0);
    assert!(plant.cable(0).unwrap().slack);
}

#[test]
fn slack_cable_reads_zero_and_snap_is_bounded() {
    let mut plant = Plant::new(single(1.0)).unwrap();
    let (mq, mp, g) = (
        plant.cfg.quad.mass,
        plant.cfg.payload.mass,
        plant.cfg.gravity,
    );
    let mut u = Inputs::zero(1);
    // Sink: the cable goes slack.
    u.thrust[0] = 0.9 * mq * g;
    for _ in 0..150 {
        plant.step(&u, H).unwrap();
    }
    let c = plant.cable(0).unwrap();
    assert!(
        c.slack,
        "sinking quadrotor: cable should be slack, stretch {}",
        c.stretch
    );
    assert_eq!(c.tension, 0.0);
    assert_eq!(c.tension_peak, 0.0);
    // Climb hard (below the 30 N thrust saturation): the cable snaps taut and lifts the payload.
    u.thrust[0] = 1.3 * (mq + mp) * g;
    let mut peak: f64 = 0.0;
    let mut v_rel: f64 = 0.0;
    for _ in 0..500 {
        if plant.cable(0).unwrap().slack {
            v_rel = plant.quad(0).unwrap().linvel().z - plant.payload().unwrap().linvel().z;
        }
        plant.step(&u, H).unwrap();
        peak = peak.max(plant.cable(0).unwrap().tension_peak);
    }
    // An inelastic snap transfers the momentum mu v_rel (reduced mass mu), at most within one
    // solver substep.
    let mu = mq * mp / (mq + mp);
    let dt_sub = H / (plant.cfg.substeps * plant.cfg.solver_iterations) as f64;
    let bound = mu * v_rel / dt_sub + 1.3 * (mq + mp) * g;
    println!("snap: v_rel {v_rel:.4} m/s, peak {peak:.2} N, bound {bound:.2} N");
    assert!(v_rel > 0.05, "cable never snapped (v_rel {v_rel})");
    assert!(
        peak.is_finite() && peak > mp * g && peak < bound,
        "peak {peak}, bound {bound}"
    );
    // Afterwards the payload is carried up with tension near mp (g + a).
    let c = plant.cable(0).unwrap();
    assert!(!c.slack && c.stretch.abs() < 1e-4, "stretch {}", c.stretch);
    let a = 0.3 * g;
    let expected = mp * (g + a);
    assert!(
        (c.tension - expected).abs() < 0.02 * expected,
        "carry tension {} vs {expected}",
        c.tension
    );
}

#[test]
fn clearance_next_to_box_and_cylinder() {
    let mut cfg = single(1.0);
    cfg.quad.radius = 0.2;
    // Lift the system off the ground slab and replace it by a box and a cylinder at known places.
    let hz = cfg.payload.half_extents[2];
    cfg.payload.p0 = [0.0, 0.0, 1.0];
    cfg.cables[0].attachment = [0.0, 0.0, hz];
    cfg.obstacles = vec![
        Obstacle::Box {
            centre: [0.9, 0.0, 1.0],
            half_extents: [0.2, 0.2, 0.2],
            yaw: 0.0,
        },
        Obstacle::Cylinder {
            centre: [0.0, -0.6, 2.1],
            radius: 0.1,
            height: 1.0,
        },
    ];
    let plant = Plant::new(cfg).unwrap();
    let mut c = Clearance::new(1);
    c.update(&plant);
    // Payload (half extents 0.3, 0.2, 0.05) to the box face at x = 0.7: 0.4.
    assert!((c.payload - 0.4).abs() < 1e-6, "payload {}", c.payload);
    // Quadrotor (radius 0.2 at z = 2.1) to the cylinder (axis y = -0.6, radius 0.1): 0.3.
    assert!((c.quads[0] - 0.3).abs() < 1e-6, "quad {}", c.quads[0]);
    // Cable (x = y = 0, z from 1.05 to 2.05) to the cylinder: 0.5.
    assert!((c.cables[0] - 0.5).abs() < 1e-6, "cable {}", c.cables[0]);
    assert!((c.min - 0.3).abs() < 1e-6);
    assert_eq!(plant.state.contacts.total, 0);

    let empty = Plant::new(PlantConfig::default()).unwrap();
    let mut c = Clearance::new(8);
    c.update(&empty);
    assert_eq!(c.min, NO_OBSTACLE);
}

#[test]
fn contacts_are_counted() {
    // The payload resting on the slab is one contact; a quadrotor dropped next to it adds one more
    // when it lands on the slab.
    let mut cfg = single(1.0);
    cfg.payload.p0[2] += 0.01;
    let mut plant = Plant::new(cfg).unwrap();
    let u = Inputs::zero(1);
    for _ in 0..100 {
        plant.step(&u, H).unwrap();
    }
    let mut c = Clearance::new(1);
    c.update(&plant);
    let c0 = plant.state.contacts;
    assert_eq!(
        (c0.total, c0.obstacles),
        (1, 1),
        "payload on the slab: {c0:?}"
    );
    assert!(c.payload < 1e-3, "payload clearance {}", c.payload);
    // Zero thrust: the quadrotor falls onto the payload (its cable slack), one more contact, and it
    // comes to rest on top of the box instead of passing through it.
    for _ in 0..1000 {
        plant.step(&u, H).unwrap();
    }
    let c1 = plant.state.contacts;
    assert_eq!(c1.total, 2, "quadrotor on the payload: {c1:?}");
    assert_eq!((c1.payload_quadrotor, c1.quadrotors), (1, 0), "{c1:?}");
    let top = plant.payload().unwrap().translation().z + plant.cfg.payload.half_extents[2];
    let z = plant.quad(0).unwrap().translation().z;
    let rest = top + plant.cfg.quad.half_height;
    assert!(
        (z - rest).abs() < 0.01,
        "quadrotor at z {z}, expected {rest}"
    );
    assert!(plant.quad(0).unwrap().linvel().length() < 1e-2);
}

#[test]
fn save_restore_reproduces_the_trajectory() {
    let mut cfg = PlantConfig::default();
    let t = common::static_tensions(&cfg);
    common::tilt_for_statics(&mut cfg, &t);
    let mut plant = Plant::new(cfg).unwrap();
    let hover = common::Hover::new(&plant, &t);
    let mut u = Inputs::zero(plant.m());
    u.f_payload = [0.5, -0.2, 0.0];
    for _ in 0..100 {
        hover.inputs(&plant, &mut u);
        plant.step(&u, H).unwrap();
    }
    let saved = bincode::serialize(&plant.state).unwrap();
    let run = |plant: &mut Plant, u: &mut Inputs| -> Vec<u64> {
        let mut out = vec![];
        for _ in 0..200 {
            hover.inputs(plant, u);
            plant.step(u, H).unwrap();
            let p = plant.payload().unwrap();
            out.extend(
                [
                    p.translation().x,
                    p.translation().z,
                    p.rotation().x,
                    p.linvel().y,
                ]
                .map(f64::to_bits),
            );
            out.push(plant.cable(3).unwrap().tension.to_bits());
        }
        out
    };
    let first = run(&mut plant, &mut u.clone());
    plant.restore(bincode::deserialize(&saved).unwrap());
    let second = run(&mut plant, &mut u.clone());
    assert_eq!(first, second, "restored run differs");
}

#[test]
fn clearance_to_a_sphere_exact_near_bounded_far() {
    let mut cfg = single(1.0);
    cfg.payload.p0 = [0.0, 0.0, 1.0];
    // Near: a sphere 0.5 m beside the payload's x face (x = 0.3); far: 5 m beyond it.
    cfg.obstacles = vec![Obstacle::Sphere {
        centre: [1.0, 0.0, 1.0],
        radius: 0.2,
    }];
    let near = Plant::new(cfg.clone()).unwrap();
    let mut c = Clearance::new(1);
    c.update(&near);
    assert!((c.payload - 0.5).abs() < 1e-9, "near {}", c.payload);
    cfg.obstacles = vec![Obstacle::Sphere {
        centre: [5.5, 3.0, 1.0],
        radius: 0.2,
    }];
    let far = Plant::new(cfg).unwrap();
    c.update(&far);
    // Exact: from the box edge (0.3, 0.2) to the centre, minus the radius.
    let exact = ((5.5f64 - 0.3).powi(2) + (3.0f64 - 0.2).powi(2)).sqrt() - 0.2;
    assert!(
        c.payload >= fmu_plant::clearance::EXACT_WITHIN && c.payload <= exact + 1e-9,
        "far {} vs {exact}",
        c.payload
    );
}
