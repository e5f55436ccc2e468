//! The elastic cable model (`CableModel::Elastic`): statics, unilaterality, stability.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use fmu_plant::config::{CableConfig, CableModel};
use fmu_plant::{Inputs, Plant, PlantConfig};
use rapier3d_f64::prelude::JointAxis;

const H: f64 = 0.002;

/// The raw limit impulse of cable i's rope row in the last solver substep (N.s), unsigned.
fn impulse(plant: &Plant, i: usize) -> f64 {
    let h = plant.state.handles.cables[i];
    plant.state.sets.impulse_joints.get(h).unwrap().data.limits[JointAxis::LinX as usize].impulse
}

/// The nominal 8-quadrotor formation held by the reference hover, elastic cables pre-stretched by
/// the statics (as `Params::config` starts them): tensions and stretches over 3 s.
#[test]
fn static_hover_tension_and_stretch_match_statics() {
    for (name, model) in [
        ("default 1 mm UHMWPE", CableModel::DYNEEMA_1MM),
        // 2 mm 7x19 steel wire rope: EA ~ 2e5 N (ten times the cord's axial frequency squared).
        (
            "steel wire rope",
            CableModel::Elastic {
                ea: 2.0e5,
                damping: 10.0,
            },
        ),
    ] {
        let mut cfg = PlantConfig {
            cable_model: model,
            ..Default::default()
        };
        let t_static = common::static_tensions(&cfg);
        common::tilt_for_statics(&mut cfg, &t_static);
        for (c, t) in cfg.cables.iter_mut().zip(&t_static) {
            c.slack0 = -t / model.stiffness(c.length);
        }
        let p0 = fmu_plant::math::vec3(cfg.payload.p0);
        let mut plant = Plant::new(cfg).unwrap();
        let hover = common::Hover::new(&plant, &t_static);
        let m = plant.m();
        let mut u = Inputs::zero(m);
        let (mut sum, mut stretch) = (vec![0.0; m], vec![0.0; m]);
        let mut count = 0.0;
        for k in 0..1500 {
            hover.inputs(&plant, &mut u);
            plant.step(&u, H).unwrap();
            if k >= 250 {
                for i in 0..m {
                    let c = plant.cable(i).unwrap();
                    sum[i] += c.tension;
                    stretch[i] += c.stretch;
                }
                count += 1.0;
            }
        }
        for i in 0..m {
            let (t, x) = (sum[i] / count, stretch[i] / count);
            let k = model.stiffness(plant.cfg.cables[i].length);
            let rel_t = (t - t_static[i]).abs() / t_static[i];
            // Hooke: the mean stretch is the mean tension over k, within the solver's residual
            // (the rigid rope's stretch residual is 1.5e-6 m; README, "Solver settings").
            let rel_x = (x - t / k).abs() / (t / k);
            println!(
                "{name}, cable {i}: statics {:.4} N, measured {t:.4} N (rel {rel_t:.1e}); stretch {:.4} mm, t/k {:.4} mm (rel {rel_x:.1e})",
                t_static[i],
                1e3 * x,
                1e3 * t / k
            );
            assert!(rel_t < 0.01, "{name}: cable {i}: {t} vs {}", t_static[i]);
            assert!(
                (x - t / k).abs() < 0.01 * t / k + 1e-6,
                "{name}: cable {i}: stretch {x} vs {}",
                t / k
            );
        }
        let p = plant.payload().unwrap().translation();
        assert!((p - p0).length() < 1e-3, "{name}: payload drifted to {p:?}");
    }
}

/// One quadrotor above the payload on a vertical elastic cable, free in the air (no obstacles):
/// the quadrotor's thrust holds both against gravity.
fn single(model: CableModel) -> PlantConfig {
    let mut cfg = PlantConfig {
        cable_model: model,
        ..Default::default()
    };
    cfg.payload.half_extents = [0.3, 0.2, 0.05];
    let hz = cfg.payload.half_extents[2];
    cfg.payload.p0 = [0.0, 0.0, 4.0];
    cfg.cables = vec![CableConfig {
        attachment: [0.0, 0.0, hz],
        length: 1.0,
        n0: [0.0, 0.0, 1.0],
        quad_rpy0: [0.0; 3],
        slack0: 0.0,
    }];
    cfg
}

/// Mechanical energy of the single system: kinetic, gravitational and the cable's elastic energy
/// k x^2 / 2 while stretched (J).
fn energy(plant: &Plant) -> f64 {
    let g = plant.cfg.gravity;
    let k = plant.cfg.cable_model.stiffness(1.0);
    let body = |b: &rapier3d_f64::prelude::RigidBody| {
        let mass = b.mass();
        0.5 * mass * b.linvel().length_squared() + mass * g * b.translation().z
    };
    let x = plant.cable(0).unwrap().stretch.max(0.0);
    body(plant.payload().unwrap()) + body(plant.quad(0).unwrap()) + 0.5 * k * x * x
}

/// The payload released 5 cm below the quadrotor's cable end, both moving apart, the thrust
/// constant: the cable catches it, oscillates axially, and the energy (less the thrust's work)
/// never grows; the tension is never negative and is exactly zero while the cable is slack.
#[test]
fn elastic_cable_is_unilateral_and_does_not_gain_energy() {
    for (name, model) in [
        ("default 1 mm UHMWPE", CableModel::DYNEEMA_1MM),
        (
            "steel wire rope",
            CableModel::Elastic {
                ea: 2.0e5,
                damping: 10.0,
            },
        ),
        (
            "undamped cord",
            CableModel::Elastic {
                ea: 3.0e4,
                damping: 0.0,
            },
        ),
    ] {
        let mut cfg = single(model);
        cfg.cables[0].slack0 = 0.05;
        let mut plant = Plant::new(cfg).unwrap();
        let (mq, mp, g) = (
            plant.cfg.quad.mass,
            plant.cfg.payload.mass,
            plant.cfg.gravity,
        );
        let mut u = Inputs::zero(1);
        // Thrust above the whole weight: the quadrotor climbs away from the payload in free fall.
        u.thrust[0] = 1.2 * (mq + mp) * g;
        // rapier computes the bodies' mass properties in the first step: the energy from then on.
        plant.step(&u, H).unwrap();
        let e0 = energy(&plant);
        let mut work = 0.0;
        let (mut slack_steps, mut taut_steps, mut peak): (usize, usize, f64) = (0, 0, 0.0);
        let mut worst_gain: f64 = f64::NEG_INFINITY;
        for _ in 0..2000 {
            let dir = *plant.quad(0).unwrap().rotation() * rapier3d_f64::prelude::Vector::Z;
            let x0 = plant.quad(0).unwrap().translation();
            plant.step(&u, H).unwrap();
            // The thrust's work over the step: constant force along body z (level: vertical).
            work += u.thrust[0] * dir.dot(plant.quad(0).unwrap().translation() - x0);
            let c = plant.cable(0).unwrap();
            assert!(impulse(&plant, 0) >= 0.0, "{name}: the cable pushed");
            assert!(c.tension >= 0.0 && c.tension_peak >= c.tension, "{c:?}");
            if c.stretch < -1e-6 {
                // Shorter than rho and not catching within the step: no force at all.
                assert_eq!(c.tension_peak, 0.0, "{name}: slack but pulling: {c:?}");
                slack_steps += 1;
            } else {
                taut_steps += 1;
            }
            peak = peak.max(c.tension_peak);
            worst_gain = worst_gain.max(energy(&plant) - work - e0);
        }
        let c = plant.cable(0).unwrap();
        println!(
            "{name}: slack {slack_steps} steps, taut {taut_steps}, peak {peak:.2} N, largest energy gain {worst_gain:.2e} J, end tension {:.3} N stretch {:.4} mm",
            c.tension,
            1e3 * c.stretch
        );
        assert!(slack_steps > 10 && taut_steps > 1000, "{name}");
        // Energy: only the thrust puts any in; the solver's rounding is far below 1 uJ.
        assert!(worst_gain < 1e-6, "{name}: energy grew by {worst_gain} J");
        // Afterwards the payload is carried up: tension m_P (g + a), a = 0.2 g, stretch t / k.
        let expected = mp * 1.2 * g;
        assert!(
            (c.tension - expected).abs() < 0.02 * expected,
            "{name}: carry tension {} vs {expected}",
            c.tension
        );
        let k = model.stiffness(1.0);
        assert!(
            (c.stretch - c.tension / k).abs() < 0.05 * c.tension / k,
            "{name}: {c:?}"
        );
    }
}
