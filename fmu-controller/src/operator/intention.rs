//! What the operator means to command: from the task of the world file ([`acts_interface::task`])
//! and the payload pose the person sees, the payload velocity or rotation rate it wants, the
//! device mode that commands it (Section 5: the three axes command translation or rotation), and
//! the stylus position that gives it through Eq. 46 (`q_d = lambda^-1 x_dot`).

use acts_interface::task::{angle_difference, Task, Waypoint};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// How the person steers (tunable).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Steering {
    /// Cruise speed `v_max` (m/s) of the payload the person asks for.
    pub v_max: f64,
    /// Approach gain (1/s): the asked speed is `min(v_max, k_p distance)`, so the person slows
    /// down near a waypoint instead of overshooting it.
    pub k_p: f64,
    /// Largest asked rotation rate (rad/s), per roll-pitch-yaw angle.
    pub omega_max: f64,
    /// Approach gain for attitude (1/s).
    pub k_rot: f64,
    /// The device's Eq. 46 scaling as the person has learned it: translation (1/s), rotation
    /// (rad/(m.s)); the stylus offset asked for is the wanted rate divided by it.
    pub lambda_trn: f64,
    pub lambda_rot: f64,
}

impl Default for Steering {
    /// `v_max` = 0.4 m/s: the device's widest deflection (80 mm) times `lambda_trn` = 5 1/s, the
    /// stylus held against its stop; `omega_max` = 0.15 rad/s (8.6 deg/s), three quarters of what
    /// the device can command, slow for a payload on cables; approach gains give a 1-3 s landing
    /// (k_rot = 1 1/s: the person keeps asking for the full rate until 8.6 deg from the attitude).
    fn default() -> Self {
        Steering {
            v_max: 0.4,
            k_p: 0.4,
            omega_max: 0.15,
            k_rot: 1.0,
            lambda_trn: 5.0,
            lambda_rot: 2.5,
        }
    }
}

impl Steering {
    pub fn validate(&self) -> Result<(), String> {
        let ok = [
            self.v_max,
            self.k_p,
            self.omega_max,
            self.k_rot,
            self.lambda_trn,
            self.lambda_rot,
        ]
        .iter()
        .all(|x| x.is_finite() && *x > 0.0);
        if ok {
            Ok(())
        } else {
            Err(format!(
                "operator steering: every value must be > 0, got {self:?}"
            ))
        }
    }
}

/// The person's wish at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Wish {
    /// Device mode: 0 translation, 1 rotation.
    pub mode: i32,
    /// Wanted payload velocity (m/s, F_W) in mode 0, roll-pitch-yaw rates (rad/s) in mode 1.
    pub rate: Vector3<f64>,
    /// The stylus position that commands it (m, `F_HD`), inside the device's workspace `q_max`.
    pub q_d: Vector3<f64>,
}

/// The wish for waypoint `w` seen from the payload at `p` (m) with attitude `rpy` (rad) and the
/// formation at elevation `eta` (rad): translate first while the waypoint's box is not reached,
/// then hold still until the formation has the waypoint's elevation, then rotate; a waypoint
/// without attitude is flown to its centre (the person settles the payload in the goal box).
pub fn wish(
    s: &Steering,
    w: &Waypoint,
    p: &[f64; 3],
    rpy: &[f64; 3],
    eta: f64,
    q_max: &Vector3<f64>,
) -> Wish {
    let pose_reached = w.inside(p);
    if pose_reached && w.rpy.is_some() && !w.shaped(eta) {
        return Wish {
            mode: 1,
            ..Wish::default()
        };
    }
    match (w.position, w.rpy) {
        (Some(goal), rpy_goal) if !pose_reached || rpy_goal.is_none() => {
            let e = Vector3::from(goal) - Vector3::from(*p);
            let speed = (s.k_p * e.norm()).min(s.v_max);
            let rate = if e.norm() > 0.0 {
                e * (speed / e.norm())
            } else {
                Vector3::zeros()
            };
            translate(s, rate, q_max)
        }
        (_, Some(goal)) => {
            let e = Vector3::from_fn(|k, _| {
                angle_difference(
                    goal.get(k).copied().unwrap_or(0.0),
                    rpy.get(k).copied().unwrap_or(0.0),
                )
            });
            let rate = e.map(|x| (s.k_rot * x).clamp(-s.omega_max, s.omega_max));
            let q_d = bounded(rate / s.lambda_rot, q_max);
            Wish { mode: 1, rate, q_d }
        }
        _ => translate(s, Vector3::zeros(), q_max),
    }
}

fn translate(s: &Steering, rate: Vector3<f64>, q_max: &Vector3<f64>) -> Wish {
    Wish {
        mode: 0,
        rate,
        q_d: bounded(rate / s.lambda_trn, q_max),
    }
}

/// `q` scaled down (direction kept) until it lies in the workspace box.
fn bounded(q: Vector3<f64>, q_max: &Vector3<f64>) -> Vector3<f64> {
    let worst = q
        .iter()
        .zip(q_max.iter())
        .map(|(x, m)| if *m > 0.0 { x.abs() / m } else { 0.0 })
        .fold(0.0, f64::max);
    if worst > 1.0 {
        q / worst
    } else {
        q
    }
}

/// The leg the person is on: the first not yet reached (pose, and elevation `eta` in rad), from `k` on (a reached waypoint is left
/// behind; the goal is never left).
pub fn current_leg(task: &Task, mut k: usize, p: &[f64; 3], rpy: &[f64; 3], eta: f64) -> usize {
    while k + 1 < task.legs()
        && task
            .leg(k)
            .is_some_and(|w| w.reached(p, rpy) && w.shaped(eta))
    {
        k += 1;
    }
    k
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use acts_interface::task::DEFAULT_RPY_TOLERANCE;

    /// A waypoint with a 0.5 m box and the default attitude tolerance.
    fn waypoint(
        position: Option<[f64; 3]>,
        rpy: Option<[f64; 3]>,
        elevation: Option<f64>,
    ) -> Waypoint {
        Waypoint {
            position,
            half_extents: [0.5; 3],
            rpy,
            rpy_tolerance: DEFAULT_RPY_TOLERANCE,
            elevation,
        }
    }

    fn q_max() -> Vector3<f64> {
        Vector3::new(0.08, 0.06, 0.035)
    }

    #[test]
    fn far_from_a_position_the_person_cruises_towards_it_with_the_stylus_in_the_workspace() {
        let w = waypoint(Some([-15.0, 5.0, 1.0]), None, None);
        let x = wish(
            &Steering::default(),
            &w,
            &[15.0, 0.0, 4.0],
            &[0.0; 3],
            0.785,
            &q_max(),
        );
        assert_eq!(x.mode, 0);
        assert!((x.rate.norm() - 0.4).abs() < 1e-12 && x.rate.x < 0.0);
        assert!(x
            .q_d
            .iter()
            .zip(q_max().iter())
            .all(|(q, m)| q.abs() <= *m + 1e-12));
        assert!(
            (x.q_d.normalize() - x.rate.normalize()).norm() < 1e-12,
            "direction kept"
        );
    }

    #[test]
    fn an_attitude_waypoint_asks_for_rotation_in_mode_1_bounded_per_angle() {
        let w = waypoint(None, Some([0.1, 0.0, 0.77]), None);
        let x = wish(
            &Steering::default(),
            &w,
            &[0.0; 3],
            &[0.0; 3],
            0.785,
            &q_max(),
        );
        assert_eq!(x.mode, 1);
        assert!(
            (x.rate.z - 0.15).abs() < 1e-12 && (x.rate.x - 0.1).abs() < 1e-12 && x.rate.y == 0.0
        );
    }

    #[test]
    fn an_attitude_waypoint_at_another_elevation_waits_for_the_formation() {
        let w = waypoint(None, Some([0.2, 0.2, 0.77]), Some(0.61));
        let x = wish(
            &Steering::default(),
            &w,
            &[0.0; 3],
            &[0.0; 3],
            0.785,
            &q_max(),
        );
        assert_eq!(
            (x.mode, x.rate),
            (1, Vector3::zeros()),
            "holds still while the formation changes"
        );
        let x = wish(
            &Steering::default(),
            &w,
            &[0.0; 3],
            &[0.0; 3],
            0.612,
            &q_max(),
        );
        assert!(x.rate.norm() > 0.1, "rotates once the elevation is there");
    }

    #[test]
    fn reached_waypoints_are_left_behind_but_not_the_goal() {
        let at = |x: f64| waypoint(Some([x, 0.0, 0.0]), None, None);
        let task = Task {
            waypoints: vec![at(0.0), at(5.0)],
            goal: at(10.0),
        };
        assert_eq!(current_leg(&task, 0, &[0.1, 0.0, 0.0], &[0.0; 3], 0.785), 1);
        assert_eq!(current_leg(&task, 0, &[3.0, 0.0, 0.0], &[0.0; 3], 0.785), 0);
        assert_eq!(
            current_leg(&task, 2, &[10.0, 0.0, 0.0], &[0.0; 3], 0.785),
            2
        );
    }
}
