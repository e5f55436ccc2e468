//! Cable tension and geometry read back from the rope joints.

use rapier3d_f64::prelude::*;

use crate::math::vec3;

use super::Plant;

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
