//! Tests of the inputs provider (Section 4.1): human inputs, distances, the potential U and the
//! obstacle avoidance of Eq. 27-28.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use acts_interface::Obstacle;
use common::random::Lcg;
use fmu_controller::inputs::distance::ObstacleShape;
use fmu_controller::inputs::human::broadcast_elevation_rate;
use fmu_controller::inputs::{
    HumanCommand, ObstacleAvoidance, ObstacleParams, Potential, SphereModel, SphereParams,
};
use fmu_controller::model::rotation::rotation_from_rpy;
use nalgebra::{Matrix3, Rotation3, Vector3};

#[test]
fn rpy_rates_give_the_world_angular_velocity() {
    let mut rng = Lcg(1);
    for _ in 0..100 {
        let v = Vector3::new(rng.next(), 0.6 * rng.next(), 3.0 * rng.next());
        let v_dot = rng.vec3(1.0);
        let cmd = HumanCommand {
            p_dot: rng.vec3(1.0),
            v_dot,
            eta_dot: 0.1,
        };
        let inputs = cmd.to_inputs(&v);
        // omega from the rotation: [omega]_x = R_dot R^T.
        let h = 1e-6;
        let r_dot =
            (rotation_from_rpy(&(v + v_dot * h)) - rotation_from_rpy(&(v - v_dot * h))) / (2.0 * h);
        let s = r_dot * rotation_from_rpy(&v).transpose();
        let omega = Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)]);
        assert!(
            (omega - inputs.omega).norm() < 1e-7,
            "{omega} vs {}",
            inputs.omega
        );
        assert_eq!(inputs.p_dot, cmd.p_dot);
        assert_eq!(inputs.eta_dot, 0.1);
    }
}

#[test]
fn non_finite_commands_become_zero_and_the_elevation_rate_is_broadcast() {
    let cmd = HumanCommand {
        p_dot: Vector3::new(f64::NAN, 1.0, 0.0),
        v_dot: Vector3::new(0.0, f64::INFINITY, 0.0),
        eta_dot: f64::NAN,
    };
    let inputs = cmd.to_inputs(&Vector3::zeros());
    assert_eq!(inputs.p_dot, Vector3::new(0.0, 1.0, 0.0));
    assert_eq!(inputs.omega, Vector3::zeros());
    assert_eq!(inputs.eta_dot, 0.0);
    let mut rates = [0.0; 8];
    broadcast_elevation_rate(-0.1, &mut rates);
    assert!(rates.iter().all(|r| *r == -0.1));
}

#[test]
fn potential_is_zero_beyond_delta_max_unbounded_towards_delta_min_and_c1() {
    let u = Potential::default();
    u.validate().unwrap();
    assert_eq!(u.value(u.delta_max), 0.0);
    assert_eq!(u.value(u.delta_max + 1.0), 0.0);
    // Monotone decreasing in (delta_min, delta_max), saturated near delta_min and below it.
    let mut last = f64::INFINITY;
    for k in 1..1000 {
        let delta = u.delta_min + (u.delta_max - u.delta_min) * k as f64 / 1000.0;
        let value = u.value(delta);
        assert!(value <= last && value >= 0.0);
        last = value;
    }
    assert_eq!(u.value(u.delta_min), u.u_max);
    assert_eq!(u.value(u.delta_min - 0.5), u.u_max);
    assert_eq!(u.value(f64::NAN), u.u_max);
    // Without saturation it grows without bound: k / x^2 near the pole.
    let free = Potential {
        u_max: f64::MAX,
        ..u
    };
    assert!(free.value(u.delta_min + 1e-4) > 1e6);
    // C1 at delta_max: the slope vanishes from the left; and the derivative matches differences.
    assert!(u.derivative(u.delta_max - 1e-9).abs() < 1e-6);
    for delta in [0.35, 0.5, 0.7, 0.95] {
        let h = 1e-7;
        let fd = (u.value(delta + h) - u.value(delta - h)) / (2.0 * h);
        assert!(
            (fd - u.derivative(delta)).abs() < 1e-5 * (1.0 + fd.abs()),
            "{delta}: {fd}"
        );
    }
    assert!(Potential {
        delta_min: 1.0,
        delta_max: 0.5,
        ..u
    }
    .validate()
    .is_err());
}

fn shapes() -> Vec<ObstacleShape> {
    [
        Obstacle::Box {
            centre: [1.0, -2.0, 0.5],
            half_extents: [0.5, 1.0, 0.25],
            yaw: 0.7,
        },
        Obstacle::Cylinder {
            centre: [0.0, 1.0, 1.0],
            radius: 0.4,
            height: 2.0,
        },
        Obstacle::Sphere {
            centre: [-1.0, 0.0, 2.0],
            radius: 0.6,
        },
    ]
    .iter()
    .map(ObstacleShape::from)
    .collect()
}

#[test]
fn distances_are_exact_on_known_points() {
    let s = shapes();
    let unit_box = ObstacleShape::from(&Obstacle::Box {
        centre: [0.0, 0.0, 0.0],
        half_extents: [1.0, 2.0, 3.0],
        yaw: 0.0,
    });
    let p = unit_box.point_proximity(&Vector3::new(3.0, 0.0, 0.0));
    assert!((p.distance - 2.0).abs() < 1e-12 && (p.direction + Vector3::x()).norm() < 1e-12);
    let corner = unit_box.point_proximity(&Vector3::new(2.0, 3.0, 4.0));
    assert!((corner.distance - 3f64.sqrt()).abs() < 1e-12);
    assert!((corner.direction + Vector3::new(1.0, 1.0, 1.0) / 3f64.sqrt()).norm() < 1e-12);
    let inside = unit_box.point_proximity(&Vector3::new(0.5, 0.0, 2.9));
    assert!(
        (inside.distance + 0.1).abs() < 1e-12 && (inside.direction + Vector3::z()).norm() < 1e-12
    );
    // Yawed box: the distance is invariant when the point turns with the box.
    let yawed = ObstacleShape::from(&Obstacle::Box {
        centre: [0.0, 0.0, 0.0],
        half_extents: [1.0, 2.0, 3.0],
        yaw: 0.5,
    });
    let q = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.5) * Vector3::new(3.0, 0.0, 0.0);
    assert!((yawed.point_proximity(&q).distance - 2.0).abs() < 1e-12);
    // Cylinder: radial, above the top, beyond the rim edge.
    let cyl = &s[1];
    assert!((cyl.point_proximity(&Vector3::new(1.0, 1.0, 1.0)).distance - 0.6).abs() < 1e-12);
    assert!((cyl.point_proximity(&Vector3::new(0.0, 1.0, 2.5)).distance - 0.5).abs() < 1e-12);
    assert!((cyl.point_proximity(&Vector3::new(0.7, 1.0, 2.4)).distance - 0.5).abs() < 1e-12);
    // Sphere and the sphere query (clearance = distance - radius).
    let sph = &s[2];
    assert!((sph.point_proximity(&Vector3::new(-1.0, 0.0, 0.0)).distance - 1.4).abs() < 1e-12);
    assert!(
        (sph.sphere_proximity(&Vector3::new(-1.0, 0.0, 0.0), 0.4)
            .distance
            - 1.0)
            .abs()
            < 1e-12
    );
}

/// d = -grad s: checked against finite differences of the signed distance at random points.
#[test]
fn direction_is_minus_the_gradient_of_the_signed_distance() {
    let mut rng = Lcg(7);
    let h = 1e-6;
    for shape in shapes() {
        let mut checked = 0;
        for _ in 0..2000 {
            let c = rng.vec3(3.0) + Vector3::new(0.0, 0.0, 1.0);
            let prox = shape.point_proximity(&c);
            let grad = Vector3::from_fn(|i, _| {
                let e = Vector3::ith(i, h);
                (shape.point_proximity(&(c + e)).distance
                    - shape.point_proximity(&(c - e)).distance)
                    / (2.0 * h)
            });
            // Skip the medial set (kinks of the distance), where no gradient exists.
            if (grad.norm() - 1.0).abs() > 1e-6 {
                continue;
            }
            assert!(
                (grad + prox.direction).norm() < 1e-5,
                "{shape:?} at {c}: {grad} vs {}",
                prox.direction
            );
            assert!((prox.direction.norm() - 1.0).abs() < 1e-12);
            checked += 1;
        }
        assert!(checked > 1500, "{checked}");
    }
}

fn avoidance(obstacles: &[Obstacle], m: usize) -> (ObstacleAvoidance, Vec<Vector3<f64>>) {
    let params = fmu_controller::model::SystemParams::nominal(m);
    let oa = ObstacleAvoidance::new(ObstacleParams::default(), obstacles, &params.b, &params.rho)
        .unwrap();
    let geometry = acts_interface::Geometry::nominal(m);
    let n = geometry
        .azimuths
        .iter()
        .zip(&geometry.elevations)
        .map(|(a, e)| Vector3::from(acts_interface::geometry::cable_direction(*e, *a)))
        .collect();
    (oa, n)
}

#[test]
fn payload_velocity_points_away_and_vanishes_beyond_delta_max() {
    let wall = Obstacle::Box {
        centre: [0.0, 0.0, 0.0],
        half_extents: [0.2, 5.0, 5.0],
        yaw: 0.0,
    };
    let (mut oa, n) = avoidance(&[wall], 8);
    let r = Matrix3::identity();
    let u = Potential::default();
    let r_p = SphereParams::default().payload_radius;
    // The wall's face is at x = 0.2; the payload's sphere at clearance delta has its centre at 0.2 + r_P + delta.
    for delta in [0.15, 0.3, 0.6, 0.9] {
        let p = Vector3::new(0.2 + r_p + delta, 0.0, 0.0);
        oa.update(&p, &r, &n);
        let v = oa.p_dot_obs();
        assert!(v.x > 0.0 && v.y.abs() < 1e-12 && v.z.abs() < 1e-12, "{v}");
        assert!((v.x - u.value(delta)).abs() < 1e-12);
    }
    // Everything (payload, cables, quadrotors) beyond delta_max: no reaction at all.
    let far = Vector3::new(0.2 + 1.0 + 2.0 + u.delta_max + 0.01, 0.0, 0.0);
    oa.update(&far, &r, &n);
    assert_eq!(*oa.p_dot_obs(), Vector3::zeros());
    assert!(oa.omega_obs().iter().all(|w| *w == Vector3::zeros()));
    assert!(oa.min_clearance() > u.delta_max);
}

/// Eq. 28: each quadrotor near an obstacle is turned away from it (the sphere's velocity
/// omega x (l n) has a negative component along d), for every cable of the formation.
#[test]
fn cable_angular_velocities_turn_quadrotors_away() {
    let m = 8;
    let (oa0, n) = avoidance(&[], m);
    drop(oa0);
    let params = fmu_controller::model::SystemParams::nominal(m);
    let p = Vector3::new(0.0, 0.0, 2.0);
    let r = Matrix3::identity();
    for i in 0..m {
        // A small sphere obstacle 0.4 m beside quadrotor i, off the cable's line.
        let anchor = p + params.b[i] + n[i] * params.rho[i];
        let side = n[i].cross(&Vector3::z()).normalize();
        let centre = anchor + side * (0.25 + 0.4 + 0.1);
        let obstacle = Obstacle::Sphere {
            centre: centre.into(),
            radius: 0.1,
        };
        let (mut oa, _) = avoidance(&[obstacle], m);
        oa.update(&p, &r, &n);
        let w = oa.omega_obs()[i];
        let toward = (centre - anchor).normalize();
        let quad_velocity = w.cross(&(n[i] * params.rho[i]));
        assert!(
            quad_velocity.dot(&toward) < -1e-3,
            "cable {i}: {quad_velocity}"
        );
        // omega_obs is normal to the cable (it only turns it).
        assert!(w.dot(&n[i]).abs() < 1e-12);
        // Far cables are left alone.
        for (j, wj) in oa.omega_obs().iter().enumerate() {
            let aj = p + params.b[j] + n[j] * params.rho[j];
            if (aj - centre).norm() > 0.1 + 0.25 + 1.0 + 1.0 {
                assert_eq!(*wj, Vector3::zeros(), "cable {j}");
            }
        }
    }
}

/// The filtered derivatives track the derivative of a smoothly varying reaction.
#[test]
fn derivatives_follow_the_motion_towards_an_obstacle() {
    let obstacle = Obstacle::Sphere {
        centre: [0.0, 0.0, 0.0],
        radius: 0.5,
    };
    let (mut oa, n) = avoidance(&[obstacle], 6);
    let r = Matrix3::identity();
    let t_s = oa.params().t_s;
    let speed = -0.3; // m/s along x, towards the obstacle
    let x0 = 0.5 + 0.51 + 0.95;
    let mut history = Vec::new();
    let mut cables = Vec::new();
    for k in 0..1500 {
        let p = Vector3::new(x0 + speed * t_s * k as f64, 0.0, 0.0);
        oa.update(&p, &r, &n);
        history.push((*oa.p_dot_obs(), *oa.p_ddot_obs()));
        cables.push((oa.omega_obs().to_vec(), oa.omega_dot_obs().to_vec()));
    }
    assert!(history.last().unwrap().0.x > 0.1);
    // Compare with a central difference, allowing for the filter's lag tau_d.
    let lag = (oa.params().tau_d / t_s) as usize;
    for k in (400..1400).step_by(100) {
        let fd = (history[k + 1 - lag].0 - history[k - 1 - lag].0) / (2.0 * t_s);
        let est = history[k].1;
        assert!(
            (fd - est).norm() < 0.05 * fd.norm() + 1e-3,
            "k={k}: {fd} vs {est}"
        );
        // The cables on the obstacle's side are turned too, with the same filtered derivative.
        for i in 0..n.len() {
            let fd = (cables[k + 1 - lag].0[i] - cables[k - 1 - lag].0[i]) / (2.0 * t_s);
            let est = cables[k].1[i];
            assert!(
                (fd - est).norm() < 0.05 * fd.norm() + 1e-3,
                "k={k} i={i}: {fd} vs {est}"
            );
        }
    }
    let turned = cables
        .last()
        .unwrap()
        .0
        .iter()
        .filter(|w| w.norm() > 1e-3)
        .count();
    assert!(turned > 0 && turned < n.len(), "{turned}");
}

#[test]
fn sphere_model_covers_the_cable_and_puts_the_quadrotor_last() {
    let model = SphereModel::new(SphereParams::default()).unwrap();
    let spheres: Vec<_> = model.cable(Vector3::zeros(), Vector3::z(), 1.0).collect();
    assert_eq!(spheres.len(), model.cable_set_size());
    let last = spheres.last().unwrap();
    assert_eq!(last.lever, 1.0);
    assert_eq!(last.radius, SphereParams::default().quad_radius);
    assert!(spheres.windows(2).all(|w| w[0].lever < w[1].lever));
    assert!(SphereModel::new(SphereParams {
        cable_radius: -1.0,
        ..SphereParams::default()
    })
    .is_err());
}
