//! What the operator means to do in a world: the `task` of a world file, read by the Operator FMU
//! (its intention) and by the experiments (whether the goal was reached). Units: m, rad, F_W.
//!
//! ```json
//! "task": {
//!   "waypoints": [ { "position": [-6.0, 0.0, 4.0], "half_extents": [0.5, 0.5, 0.5] } ],
//!   "goal": { "position": [-15.0, 5.0, 1.0], "half_extents": [0.5, 0.5, 0.3] } }
//! ```
//!
//! The operator visits the waypoints in order, then the goal. A waypoint names a payload position
//! (the operator translates: device mode 0), a payload roll-pitch-yaw (it rotates: mode 1), or both
//! (position first, then attitude), and optionally the cables' elevation ^P eta (rad) to fly it at
//! (the operator sets it with the buttons first). A waypoint is reached when the payload is inside
//! its box, within `rpy_tolerance` of its attitude and, if it names one, at its elevation.

use serde::{Deserialize, Serialize};

/// Half-extents of a waypoint's box when the file does not give them (m).
pub const DEFAULT_HALF_EXTENTS: [f64; 3] = [0.3, 0.3, 0.3];
/// Attitude tolerance when the file does not give one (rad): 0.3 deg, the paper's accuracy.
pub const DEFAULT_RPY_TOLERANCE: f64 = 0.3 * std::f64::consts::PI / 180.0;
/// How close the formation's elevation must come to a waypoint's (rad): 0.5 deg, 0.05 s of a
/// button at the paper's 0.1 rad/s.
pub const ELEVATION_TOLERANCE: f64 = 0.5 * std::f64::consts::PI / 180.0;

fn default_half_extents() -> [f64; 3] {
    DEFAULT_HALF_EXTENTS
}

fn default_rpy_tolerance() -> f64 {
    DEFAULT_RPY_TOLERANCE
}

/// One pose the operator steers the payload to.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Waypoint {
    /// Payload position p (m), F_W; absent: the operator does not translate for this waypoint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position: Option<[f64; 3]>,
    /// Half-extents of the box around `position` that counts as reached (m).
    #[serde(default = "default_half_extents")]
    pub half_extents: [f64; 3],
    /// Payload roll, pitch, yaw (rad); absent: the operator does not rotate for this waypoint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rpy: Option<[f64; 3]>,
    /// Largest attitude error, per angle, that counts as reached (rad).
    #[serde(default = "default_rpy_tolerance")]
    pub rpy_tolerance: f64,
    /// The cables' elevation ^P eta (rad) to fly this leg at; absent: as it is.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub elevation: Option<f64>,
}

impl Waypoint {
    /// Whether the payload at `p` (m) is inside this waypoint's box (or it names no position).
    pub fn inside(&self, p: &[f64; 3]) -> bool {
        self.position.is_none_or(|c| {
            c.iter()
                .zip(p)
                .zip(&self.half_extents)
                .all(|((c, p), h)| (p - c).abs() <= *h)
        })
    }

    /// Whether the payload at `p` (m) with roll-pitch-yaw `rpy` (rad) is at this waypoint.
    pub fn reached(&self, p: &[f64; 3], rpy: &[f64; 3]) -> bool {
        let inside = self.inside(p);
        let aligned = self.rpy.is_none_or(|r| {
            r.iter()
                .zip(rpy)
                .all(|(r, a)| angle_difference(*r, *a).abs() <= self.rpy_tolerance)
        });
        inside && aligned
    }

    /// Whether the formation at elevation `eta` (rad) has this waypoint's elevation (or it names none).
    pub fn shaped(&self, eta: f64) -> bool {
        self.elevation
            .is_none_or(|e| (eta - e).abs() <= ELEVATION_TOLERANCE)
    }

    fn check(&self) -> Result<(), String> {
        if !self
            .elevation
            .is_none_or(|e| e.is_finite() && e > 0.0 && e < std::f64::consts::FRAC_PI_2)
        {
            return Err(format!(
                "elevation {:?} rad must be in (0, pi/2)",
                self.elevation
            ));
        }
        if self.position.is_none() && self.rpy.is_none() {
            return Err("names neither a position nor an rpy".into());
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !self.position.is_none_or(|p| finite(&p)) || !self.rpy.is_none_or(|r| finite(&r)) {
            return Err("position and rpy must be finite numbers".into());
        }
        if !self.half_extents.iter().all(|h| h.is_finite() && *h > 0.0) {
            return Err(format!(
                "half_extents {:?} m must be > 0",
                self.half_extents
            ));
        }
        if !(self.rpy_tolerance.is_finite() && self.rpy_tolerance > 0.0) {
            return Err(format!(
                "rpy_tolerance {} rad must be > 0",
                self.rpy_tolerance
            ));
        }
        Ok(())
    }
}

/// `a - b` wrapped to (-pi, pi] (rad).
pub fn angle_difference(a: f64, b: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    let d = (a - b).rem_euclid(two_pi);
    if d > std::f64::consts::PI {
        d - two_pi
    } else {
        d
    }
}

/// The operator's task: waypoints in order, then the goal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Task {
    #[serde(default)]
    pub waypoints: Vec<Waypoint>,
    pub goal: Waypoint,
}

impl Task {
    /// Waypoint `k` of the whole sequence (the goal last), `None` past the goal.
    pub fn leg(&self, k: usize) -> Option<&Waypoint> {
        match k.cmp(&self.waypoints.len()) {
            std::cmp::Ordering::Less => self.waypoints.get(k),
            std::cmp::Ordering::Equal => Some(&self.goal),
            std::cmp::Ordering::Greater => None,
        }
    }

    /// How many legs (waypoints and the goal).
    pub fn legs(&self) -> usize {
        self.waypoints.len() + 1
    }

    /// Checks every waypoint; the error names the first bad one (`goal` or `waypoint k`, 0-based).
    pub fn validate(&self) -> Result<(), String> {
        for (k, w) in self.waypoints.iter().enumerate() {
            w.check().map_err(|e| format!("waypoint {k}: {e}"))?;
        }
        self.goal.check().map_err(|e| format!("goal: {e}"))
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn at(p: [f64; 3]) -> Waypoint {
        Waypoint {
            position: Some(p),
            half_extents: [0.5, 0.5, 0.3],
            rpy: None,
            rpy_tolerance: DEFAULT_RPY_TOLERANCE,
            elevation: None,
        }
    }

    #[test]
    fn a_position_is_reached_inside_its_box_only() {
        let w = at([-15.0, 5.0, 1.0]);
        assert!(w.reached(&[-14.6, 5.4, 1.2], &[0.0; 3]));
        assert!(!w.reached(&[-14.4, 5.0, 1.0], &[0.0; 3]));
        assert!(!w.reached(&[-15.0, 5.0, 1.31], &[0.0; 3]));
    }

    #[test]
    fn an_attitude_is_reached_within_its_tolerance_across_the_wrap() {
        let w = Waypoint {
            position: None,
            rpy: Some([0.0, 0.0, std::f64::consts::PI]),
            ..at([0.0; 3])
        };
        assert!(w.reached(
            &[100.0, 0.0, 0.0],
            &[0.001, -0.001, -std::f64::consts::PI + 0.002]
        ));
        assert!(!w.reached(&[0.0; 3], &[0.01, 0.0, std::f64::consts::PI]));
    }

    #[test]
    fn legs_run_through_the_waypoints_to_the_goal() {
        let t = Task {
            waypoints: vec![at([1.0, 0.0, 0.0])],
            goal: at([2.0, 0.0, 0.0]),
        };
        assert_eq!(t.legs(), 2);
        assert_eq!(t.leg(0).unwrap().position, Some([1.0, 0.0, 0.0]));
        assert_eq!(t.leg(1).unwrap().position, Some([2.0, 0.0, 0.0]));
        assert!(t.leg(2).is_none());
    }

    #[test]
    fn bad_waypoints_are_named() {
        let mut t = Task {
            waypoints: vec![at([1.0, 0.0, 0.0])],
            goal: at([2.0, 0.0, 0.0]),
        };
        assert!(t.validate().is_ok());
        t.waypoints[0].half_extents[1] = 0.0;
        assert!(t.validate().unwrap_err().starts_with("waypoint 0"));
        t.waypoints.clear();
        t.goal.position = None;
        assert!(t.validate().unwrap_err().starts_with("goal"));
    }
}
