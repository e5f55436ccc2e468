//! Cable tension and geometry read back from the rope joints, and the elastic cable model.
//!
//! Both cable models are the same rapier rope joint: a one-sided (impulse >= 0) limit row on the
//! distance |A_i - B_i| <= rho_i. Rigid: the row is rapier's default stiff joint (1 MHz), the rope
//! snaps taut. Elastic: the row's softness is set before every rapier step so that it is the
//! unilateral spring-damper t_i = k_i x_i + c x_i_dot (x_i the stretch), solved implicitly.
//!
//! Why the limit row and not a joint motor: rapier's motor on the rope's free (distance) axis is a
//! spring-damper too, but bilateral (its impulse bounds are symmetric), so it pushes when a cable
//! unloads faster than it can follow; the limit row's impulse is clamped to >= 0 inside the solver's
//! projected Gauss-Seidel sweeps, which is exactly the cable's unilateral complementarity.
//!
//! The softness equals a spring in N/m: rapier builds the row as
//! s + erp_inv_dt x = cfm_gain lambda (s the stretch rate at the end of the substep, lambda >= 0
//! the impulse), with erp_inv_dt = w / (dt w + 2 zeta) and cfm_gain = w_J / (dt w (dt w + 2 zeta))
//! for natural frequency w = 2 pi f, damping ratio zeta and the row's inverse effective mass
//! w_J = J M^-1 J^T. With w = sqrt(k w_J) and zeta = c sqrt(w_J / k) / 2 this is
//! erp_inv_dt = k / (dt k + c), cfm_gain = 1 / (dt^2 k + dt c), i.e.
//! lambda / dt = k (x + dt s) + c s: implicit Euler of t = k x + c x_dot (unconditionally stable,
//! and dissipative at the cable's own axial frequency, where w dt ~ 0.4-0.7 at h = 2 ms).
//! When the cable is slack the same row is rapier's speculative limit: it acts only if the
//! free motion would stretch the cable within the substep.

use rapier3d_f64::prelude::*;

use crate::config::CableModel;
use crate::math::vec3;

use super::Plant;

/// Relative change of a cable's natural frequency below which its softness is left as it is:
/// the stiffness is then off by at most 2e-4 relative (k = w^2 / w_J), and rapier does not
/// re-stage its joints on steps where nothing changed.
const SOFTNESS_TOLERANCE: f64 = 1e-4;

/// J M^-1 J^T of the rope row between body `b1` (anchor `a1`, F_W) and body `b2` (anchor `a2`):
/// the inverse of the mass the cable sees along its own direction, 1/kg.
fn inverse_effective_mass(b1: &RigidBody, a1: Vector, b2: &RigidBody, a2: Vector) -> f64 {
    let n = (a2 - a1).normalize_or_zero();
    let part = |b: &RigidBody, a: Vector| {
        let mp = b.mass_properties();
        let rn = (a - mp.world_com).cross(n);
        n.dot(mp.effective_inv_mass * n) + rn.dot(mp.effective_world_inv_inertia * rn)
    };
    part(b1, a1) + part(b2, a2)
}

/// Sets the softness of every elastic cable's rope row for the coming rapier step (nothing for
/// rigid ropes): natural frequency sqrt(k_i w_J) / (2 pi) and damping ratio c sqrt(w_J / k_i) / 2,
/// from the current poses (the row is built from the same poses).
pub fn set_elastic_softness(plant: &mut Plant) {
    let CableModel::Elastic { ea, damping } = plant.cfg.cable_model else {
        return;
    };
    let s = &mut plant.state;
    let anchor2 = Vector::new(0.0, 0.0, -plant.cfg.quad.anchor_offset);
    let Some(payload) = s.sets.bodies.get(s.handles.payload) else {
        return;
    };
    for ((c, q), h) in plant
        .cfg
        .cables
        .iter()
        .zip(&s.handles.quads)
        .zip(&s.handles.cables)
    {
        let Some(quad) = s.sets.bodies.get(*q) else {
            continue;
        };
        let a1 = payload.position() * vec3(c.attachment);
        let a2 = quad.position() * anchor2;
        let w_j = inverse_effective_mass(payload, a1, quad, a2);
        let k = ea / c.length;
        if !(w_j > 0.0 && k > 0.0) {
            continue;
        }
        let omega = (k * w_j).sqrt();
        let target = SpringCoefficients::new(
            omega / std::f64::consts::TAU,
            0.5 * damping * (w_j / k).sqrt(),
        );
        let current = s.sets.impulse_joints.get(*h).map(|j| j.data.softness);
        let close = |a: f64, b: f64| (a - b).abs() <= SOFTNESS_TOLERANCE * b.abs();
        if current.is_some_and(|c| {
            close(c.natural_frequency, target.natural_frequency)
                && close(c.damping_ratio, target.damping_ratio)
        }) {
            continue;
        }
        if let Some(j) = s.sets.impulse_joints.get_mut(*h, false) {
            j.data.softness = target;
        }
    }
}

/// One cable's state, F_W.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CableReading {
    /// B_i on the payload and the anchor A_i below quadrotor i, m.
    pub b: Vector,
    pub a: Vector,
    /// |A_i - B_i| - rho_i, m (positive: stretched by the solver's residual).
    pub stretch: f64,
    /// Mean and peak tension over the last communication step, N.
    pub tension: f64,
    pub tension_peak: f64,
    /// No tension in the last step and the rope shorter than rho_i.
    pub slack: bool,
}

/// Tension in N of the rope joint `h` in the last solver substep: rapier stores the limit impulse of
/// one substep in `limits[LinX].impulse`, so t_i = impulse / (dt / num_solver_iterations) (NOTES.md).
pub fn tension(joints: &ImpulseJointSet, h: ImpulseJointHandle, dt_sub: f64) -> f64 {
    let impulse = joints
        .get(h)
        .and_then(|j| j.data.limits.get(JointAxis::LinX as usize))
        .map_or(0.0, |l| l.impulse);
    if dt_sub > 0.0 {
        impulse.abs() / dt_sub
    } else {
        0.0
    }
}

/// Slack tolerance on the rope length, m: far below any visible sag, above the solver's residual.
const SLACK_TOLERANCE: f64 = 1e-6;

pub fn reading(plant: &Plant, i: usize) -> Option<CableReading> {
    let c = plant.cfg.cables.get(i)?;
    let payload = plant.payload()?;
    let quad = plant.quad(i)?;
    let b = payload.position() * vec3(c.attachment);
    let a = quad.position() * Vector::new(0.0, 0.0, -plant.cfg.quad.anchor_offset);
    let stretch = (a - b).length() - c.length;
    let tension = plant.state.tension_mean.get(i).copied().unwrap_or(0.0);
    let tension_peak = plant.state.tension_peak.get(i).copied().unwrap_or(0.0);
    Some(CableReading {
        b,
        a,
        stretch,
        tension,
        tension_peak,
        slack: tension_peak <= 0.0 && stretch < -SLACK_TOLERANCE,
    })
}
