//! Parameters of the shared controller. Defaults: the paper's Section 5 where it gives a value
//! (masses, controller inertia, tension bounds, alpha = 0.5), acts_interface's nominal formation for
//! the geometry, and our own tuning for the gains it does not give.

use serde::{Deserialize, Serialize};

use acts_interface::geometry as nominal;
use nalgebra::Vector3;

use crate::control::{JointSpaceGains, TaskSpaceGains};
use crate::haptic::HapticController;
use crate::input_shaper::{RangeParams, TiltParams, TrackingParams};
use crate::inputs::ObstacleParams;
use crate::model::SystemParams;
use crate::reference::{DibParams, GeneratorParams, InternalMotionParams, PayloadTrajectoryParams};
use crate::tension::{Solver, DEFAULT_ALPHA};

/// Everything the importer may set before initialisation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SharedParams {
    pub system: SystemParams,
    /// ^P alpha_i (rad): azimuths of the desired configuration N_des (constant, Section 4.2.1).
    pub azimuths: Vec<f64>,
    /// ^P eta_des(t_0) (rad): initial desired elevation of every cable.
    pub eta_0: f64,
    /// alpha of Eq. 39.
    pub alpha: f64,
    pub solver: Solver,
    pub task: TaskSpaceGains,
    pub joint: JointSpaceGains,
    pub haptic: HapticController,
    /// Eq. 48 for the translational channel (V in m/s, A in m/s^2).
    pub shaper_trn: TrackingParams,
    /// Eq. 48 for the rotational channel (V in rad/s, A in rad/s^2).
    pub shaper_rot: TrackingParams,
    /// Appendix A's roll/pitch saturation of the rotational reference (phi_max, theta_max, rad).
    pub shaper_tilt: TiltParams,
    /// Eq. 49 for the elevation channel.
    pub shaper_eta: RangeParams,
    /// Obstacle avoidance (Eq. 27-28): potential, sphere model, derivative filter.
    pub obstacles: ObstacleParams,
    /// DIB (Eq. 31-34): eps_trn, eps_rot, reading of Eq. 32.
    pub dib: DibParams,
    /// Internal motions (Eq. 30): k_eta, k_alpha.
    pub internal: InternalMotionParams,
    /// Controller sample time T (s): the grid of every reference block.
    pub t_s: f64,
}

/// Default controller sample time (s): 500 Hz, the plant's step (../shared/NOTES.md).
pub const DEFAULT_SAMPLE_TIME: f64 = 0.002;

impl SharedParams {
    /// The nominal system with m cables.
    pub fn nominal(m: usize) -> Self {
        let t_s = DEFAULT_SAMPLE_TIME;
        SharedParams {
            system: SystemParams::nominal(m),
            azimuths: (0..m).map(|i| nominal::nominal_azimuth(i, m)).collect(),
            eta_0: nominal::ELEVATION_NOMINAL,
            alpha: DEFAULT_ALPHA,
            solver: Solver::ActiveSet,
            task: TaskSpaceGains::default(),
            joint: JointSpaceGains::default(),
            haptic: HapticController::default(),
            // A = 0.25 m/s^2 rather than the shaper's 0.5: when the DIB releases a formation
            // deformed by the passage's walls (issue 10's translation task), 0.5 m/s^2 of
            // acceleration towards the gap slackens a front cable to 0.07 N for 0.4 s; 0.25 keeps
            // every tension above 0.22 N (measured: results/narrow-passage-summary.json).
            shaper_trn: TrackingParams {
                t_s,
                a_max: 0.25,
                ..TrackingParams::default()
            },
            shaper_rot: TrackingParams {
                v_max: 0.3,
                a_max: 0.5,
                t_s,
                ..TrackingParams::default()
            },
            shaper_tilt: TiltParams::default(),
            shaper_eta: RangeParams {
                eta_min: nominal::ELEVATION_MIN,
                eta_max: nominal::ELEVATION_MAX,
                t_s,
                ..RangeParams::default()
            },
            obstacles: ObstacleParams {
                t_s,
                ..ObstacleParams::default()
            },
            dib: DibParams::nominal(
                nominal::PAYLOAD_MASS,
                nominal::GRAVITY,
                nominal::TENSION_MIN,
                nominal::TENSION_MAX,
            ),
            internal: InternalMotionParams {
                t_s,
                ..InternalMotionParams::default()
            },
            t_s,
        }
    }

    /// The parameters of the reference chain (Fig. 5), consistent with the system's.
    pub fn generator(&self) -> GeneratorParams {
        let s = &self.system;
        let mut dib = self.dib;
        let fresh = DibParams::nominal(s.payload.mass, s.g, s.t_min, s.t_max);
        dib.t_min = s.t_min;
        dib.t_max = s.t_max;
        dib.hover_wrench = fresh.hover_wrench;
        GeneratorParams {
            obstacles: self.obstacles,
            dib,
            payload: PayloadTrajectoryParams {
                translation: self.shaper_trn,
                rotation: self.shaper_rot,
                tilt: self.shaper_tilt,
            },
            elevation: self.shaper_eta,
            internal: self.internal,
        }
    }

    /// Number of cables m.
    pub fn m(&self) -> usize {
        self.system.m()
    }

    /// Checks what the blocks would otherwise silently misuse.
    pub fn validate(&self) -> Result<(), String> {
        let m = self.m();
        if self.system.rho.len() != m || self.azimuths.len() != m {
            return Err(format!(
                "shared controller: {m} cables but {} lengths and {} azimuths",
                self.system.rho.len(),
                self.azimuths.len()
            ));
        }
        if !(self.t_s.is_finite() && self.t_s > 0.0) {
            return Err(format!(
                "shared controller: sample time T must be > 0, got {}",
                self.t_s
            ));
        }
        if !(0.0..=1.0).contains(&self.alpha) {
            return Err(format!(
                "tension distribution: alpha must be in [0, 1], got {}",
                self.alpha
            ));
        }
        let s = &self.system;
        if !(0.0 <= s.t_min && s.t_min < s.t_max) {
            return Err(format!(
                "tension bounds: need 0 <= t_min < t_max, got {} and {} N",
                s.t_min, s.t_max
            ));
        }
        if !(s.payload.mass > 0.0 && s.quad.mass > 0.0) || s.quad.inertia.min() <= 0.0 {
            return Err("masses and quadrotor inertia must be > 0".into());
        }
        if s.rho.iter().any(|r| !(r.is_finite() && *r > 0.0)) {
            return Err("cable lengths must be > 0".into());
        }
        if !(self.shaper_eta.eta_min <= self.eta_0 && self.eta_0 <= self.shaper_eta.eta_max) {
            return Err(format!(
                "eta_0 = {} rad is outside [eta_min, eta_max]",
                self.eta_0
            ));
        }
        self.shaper_trn.validate()?;
        self.shaper_rot.validate()?;
        self.shaper_tilt.validate()?;
        self.shaper_eta.validate()
    }

    /// Whether a controller built from `self` has the blocks of one built from `other`: equal up
    /// to the gains a running controller takes over (task, joint, haptic).
    pub fn same_structure(&self, other: &SharedParams) -> bool {
        let mut gains_equal = other.clone();
        gains_equal.task = self.task.clone();
        gains_equal.joint = self.joint.clone();
        gains_equal.haptic = self.haptic.clone();
        gains_equal == *self
    }

    /// Sets the sample time of every shaper with the controller's.
    pub fn set_sample_time(&mut self, t_s: f64) {
        self.t_s = t_s;
        self.shaper_trn.t_s = t_s;
        self.shaper_rot.t_s = t_s;
        self.shaper_eta.t_s = t_s;
        self.obstacles.t_s = t_s;
        self.internal.t_s = t_s;
    }

    /// ^P b_i as stored (m).
    pub fn attachment(&self, i: usize) -> Vector3<f64> {
        self.system.b.get(i).copied().unwrap_or_else(Vector3::zeros)
    }
}
