//! Builds the rapier world from a [`PlantConfig`]: payload box, m quadrotors, m rope cables and the
//! fixed obstacles, at rest in the initial configuration with every cable exactly taut.

use std::f64::consts::FRAC_PI_2;

use rapier3d_f64::prelude::*;

use acts_interface::Obstacle;

use crate::config::PlantConfig;
use crate::math::{quat_from_rpy, vec3};

use super::{Handles, Sets};

/// Initial pose of quadrotor i: its anchor at p + R_P P_b_i + (rho_i - slack0) n_i (Eq. 1; taut
/// when slack0 = 0),
/// its centre of mass the anchor offset above the anchor along its own body z.
pub fn initial_quad_pose(cfg: &PlantConfig, i: usize) -> Option<Pose> {
    let c = cfg.cables.get(i)?;
    let r_p = quat_from_rpy(cfg.payload.rpy0);
    let n = vec3(c.n0).normalize_or_zero();
    let anchor = vec3(cfg.payload.p0) + r_p * vec3(c.attachment) + (c.length - c.slack0) * n;
    let r_q = quat_from_rpy(c.quad_rpy0);
    Some(Pose::from_parts(
        anchor + r_q * (Vector::Z * cfg.quad.anchor_offset),
        r_q,
    ))
}

pub fn build(cfg: &PlantConfig, sets: &mut Sets) -> Result<Handles, String> {
    check(cfg)?;
    let payload = sets.bodies.insert(
        RigidBodyBuilder::dynamic()
            .pose(Pose::from_parts(
                vec3(cfg.payload.p0),
                quat_from_rpy(cfg.payload.rpy0),
            ))
            .can_sleep(false),
    );
    let [hx, hy, hz] = cfg.payload.half_extents;
    let payload_collider = sets.colliders.insert_with_parent(
        ColliderBuilder::cuboid(hx, hy, hz)
            .mass(cfg.payload.mass)
            .active_events(ActiveEvents::COLLISION_EVENTS),
        payload,
        &mut sets.bodies,
    );
    let q = &cfg.quad;
    let mut quads = Vec::with_capacity(cfg.m());
    let mut quad_colliders = Vec::with_capacity(cfg.m());
    let mut cables = Vec::with_capacity(cfg.m());
    for (i, c) in cfg.cables.iter().enumerate() {
        let pose0 = initial_quad_pose(cfg, i).ok_or("cable index")?;
        let body = sets.bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(pose0)
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    q.mass,
                    vec3(q.inertia),
                ))
                .can_sleep(false),
        );
        let collider = sets.colliders.insert_with_parent(
            quad_shape(q.half_height, q.radius)
                .density(0.0)
                .active_events(ActiveEvents::COLLISION_EVENTS),
            body,
            &mut sets.bodies,
        );
        let rope = RopeJointBuilder::new(c.length)
            .local_anchor1(vec3(c.attachment))
            .local_anchor2(Vector::new(0.0, 0.0, -q.anchor_offset))
            .build();
        cables.push(sets.impulse_joints.insert(payload, body, rope, true));
        quads.push(body);
        quad_colliders.push(collider);
    }
    // rapier would compute the bodies' mass properties (from colliders and the additional mass)
    // only in the first step: the elastic cables' softness needs them before it.
    for (_, body) in sets.bodies.iter_mut() {
        body.recompute_mass_properties_from_colliders(&sets.colliders);
    }
    let obstacles = cfg
        .obstacles
        .iter()
        .map(|o| sets.colliders.insert(obstacle_collider(o)))
        .collect();
    Ok(Handles {
        payload,
        payload_collider,
        quads,
        quad_colliders,
        cables,
        obstacles,
    })
}

/// The quadrotor's collision cylinder about body z (density 0: mass and inertia come only from
/// the measured values), wrapped in a one-part compound. Why: rapier recomputes every moving
/// collider's bounding box each step, and parry finds a cylinder's by six support-map queries
/// (5.6 % of a whole FMU step at m = 8), a compound's by transforming its cached local box. The
/// contact and distance geometry is still the exact cylinder; only the broad phase's box is the
/// rotated local box, which at hover tilts is as tight as the cylinder's along z.
fn quad_shape(half_height: f64, radius: f64) -> ColliderBuilder {
    // parry's cylinder axis is y: turn it onto body z.
    let part = Pose::from_parts(Vector::ZERO, Rotation::from_rotation_x(FRAC_PI_2));
    ColliderBuilder::compound(vec![(part, SharedShape::cylinder(half_height, radius))])
}

/// A fixed collider for a world obstacle; cylinders stand upright (axis along world z).
pub fn obstacle_collider(o: &Obstacle) -> Collider {
    let (builder, pose) = match *o {
        Obstacle::Box {
            centre,
            half_extents: [x, y, z],
            yaw,
        } => (
            ColliderBuilder::cuboid(x, y, z),
            Pose::from_parts(vec3(centre), Rotation::from_rotation_z(yaw)),
        ),
        Obstacle::Cylinder {
            centre,
            radius,
            height,
        } => (
            // parry's cylinder axis is y: turn it onto world z.
            ColliderBuilder::cylinder(0.5 * height, radius),
            Pose::from_parts(vec3(centre), Rotation::from_rotation_x(FRAC_PI_2)),
        ),
        Obstacle::Sphere { centre, radius } => (
            ColliderBuilder::ball(radius),
            Pose::from_translation(vec3(centre)),
        ),
    };
    builder
        .position(pose)
        .active_events(ActiveEvents::COLLISION_EVENTS)
        .build()
}

fn check(cfg: &PlantConfig) -> Result<(), String> {
    let p = &cfg.payload;
    if p.mass <= 0.0 || p.half_extents.iter().any(|h| *h <= 0.0) {
        return Err("payload mass and half extents must be > 0".into());
    }
    if cfg.quad.mass <= 0.0 || cfg.quad.inertia.iter().any(|j| *j <= 0.0) {
        return Err("quadrotor mass and inertia must be > 0".into());
    }
    // Pre-stretch (slack0 < 0) only for elastic cables, and far below the length.
    let min_slack = match cfg.cable_model {
        crate::config::CableModel::Rigid => 0.0,
        crate::config::CableModel::Elastic { .. } => -0.1,
    };
    let bad = |c: &crate::config::CableConfig| {
        c.length <= 0.0
            || !(min_slack * c.length..c.length).contains(&c.slack0)
            || vec3(c.n0).length() < 1e-9
    };
    if cfg.cables.iter().any(bad) {
        return Err(
            "cable lengths must be > 0, 0 <= slack0 < length (elastic: -0.1 length <= \
                    slack0), directions non-zero"
                .into(),
        );
    }
    if let crate::config::CableModel::Elastic { ea, damping } = cfg.cable_model {
        if !(ea > 0.0 && ea.is_finite() && damping >= 0.0 && damping.is_finite()) {
            return Err(format!(
                "elastic cables need EA > 0 and damping >= 0, got EA {ea} N, damping {damping} N.s/m"
            ));
        }
    }
    if cfg.substeps == 0 || cfg.solver_iterations == 0 || cfg.pgs_iterations == 0 {
        return Err("substeps, solver iterations and PGS iterations must be >= 1".into());
    }
    Ok(())
}
