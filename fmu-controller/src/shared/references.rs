//! The reference side of the shared controller: the inputs provider and the reference trajectory
//! generator of Fig. 3 and Fig. 5 ([`crate::reference::ReferenceChain`]: human inputs, obstacle
//! avoidance Eq. 27-28, elevation shaper Eq. 49, DIB Eq. 31-34, payload trajectory Eq. 48,
//! internal motions Eq. 29-30, anchor references Eq. 2, 4, 5), put on the controller's time grid.
//!
//! Time: samples s_k = t_0 + k T. A step from t to t + h computes every sample with
//! t <= s_k < t + h with the inputs set at t; between samples the references are the last
//! sample extrapolated with its acceleration held (positions, anchors, W R_P,ref). So no reference
//! depends on an input set at the same communication point.

use serde::{Deserialize, Serialize};

use acts_interface::Obstacle;
use nalgebra::{Matrix3, Rotation3, Vector3};

use super::params::SharedParams;
use crate::control::{PayloadReference, UavReference};
use crate::inputs::HumanCommand;
use crate::model::rotation::{rpy_from_rotation, world_omega_from_rpy_rates};
use crate::reference::{
    ChainSample, ChainState, ChainStateRef, Formation, InitialState, ObstacleSource, ReferenceChain,
};

/// A step longer than this many samples is refused.
const MAX_SAMPLES_PER_STEP: f64 = 1e7;

/// The references of one cable and its quadrotor, at the current time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CableReference {
    /// n_ref,i (F_W).
    pub n: Vector3<f64>,
    /// ^P eta_des,i, ^P alpha_des,i and ^P eta_ref,i, ^P alpha_ref,i (rad), payload frame.
    pub eta_des: f64,
    pub alpha_des: f64,
    pub eta_ref: f64,
    pub alpha_ref: f64,
    /// omega_obs,i (rad/s), F_W.
    pub omega_obs: Vector3<f64>,
    pub uav: UavReference,
}

/// Diagnostics of the last sample: DIB ratios and flags, obstacle terms.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Diagnostics {
    pub ratio_trn: f64,
    pub ratio_rot: f64,
    pub blocked_trn: bool,
    pub blocked_rot: bool,
    /// p_dot_obs (m/s), F_W.
    pub p_dot_obs: Vector3<f64>,
    /// Smallest distance between the system's spheres and the obstacles (m).
    pub min_clearance: f64,
}

/// What a [`ReferenceGenerator`] carries between steps, for FMU states: the chain, the grid
/// (t_0, samples done), the last sample and the outputs at the current time. Borrowed, so that
/// saving allocates nothing; [`GeneratorState`] is the owned twin it is read back as (same fields,
/// same order: a slice and a Vec, a `&T` and a `T` give the same bincode).
#[derive(Serialize)]
pub struct GeneratorStateRef<'a> {
    chain: ChainStateRef<'a>,
    t_0: f64,
    done: u64,
    last: &'a Option<ChainSample>,
    payload: &'a PayloadReference,
    cables: &'a [CableReference],
    diagnostics: &'a Diagnostics,
}

/// A [`GeneratorStateRef`] read back, for [`ReferenceGenerator::set_state`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GeneratorState {
    chain: ChainState,
    t_0: f64,
    done: u64,
    last: Option<ChainSample>,
    payload: PayloadReference,
    cables: Vec<CableReference>,
    diagnostics: Diagnostics,
}

/// The reference generator on the controller's grid, and its current output.
pub struct ReferenceGenerator {
    chain: ReferenceChain,
    t_0: f64,
    t_s: f64,
    /// Samples computed so far.
    done: u64,
    last: Option<ChainSample>,
    /// ^P alpha_des,i (rad), constant (Section 4.2.1).
    alpha_p: Vec<f64>,
    /// Output at the current time.
    pub payload: PayloadReference,
    /// Roll-pitch-yaw of `payload.r` (rad): derived, kept with it (not part of the state).
    rpy: Vector3<f64>,
    pub cables: Vec<CableReference>,
    pub diagnostics: Diagnostics,
}

impl ReferenceGenerator {
    /// At rest at the measured pose (p_0, R_0) at time t_0, cables at ^P eta_0, among `obstacles`.
    pub fn new(
        params: &SharedParams,
        obstacles: &[Obstacle],
        t_0: f64,
        p_0: Vector3<f64>,
        r_0: Matrix3<f64>,
    ) -> Result<Self, String> {
        params.validate()?;
        let formation = Formation {
            b_p: params.system.b.clone(),
            rho: params.system.rho.clone(),
            alpha_p: params.azimuths.clone(),
        };
        let yaw = rpy_from_rotation(&r_0).z;
        let start = InitialState::at_pose(&formation, p_0, r_0, params.eta_0);
        let chain = ReferenceChain::new(&params.generator(), formation, obstacles, &start)?;
        let rest = UavReference {
            a: p_0,
            a_dot: Vector3::zeros(),
            a_ddot: Vector3::zeros(),
            yaw,
        };
        let cable = CableReference {
            n: Vector3::z(),
            eta_des: params.eta_0,
            alpha_des: 0.0,
            eta_ref: params.eta_0,
            alpha_ref: 0.0,
            omega_obs: Vector3::zeros(),
            uav: rest,
        };
        let mut g = ReferenceGenerator {
            chain,
            t_0,
            t_s: params.t_s,
            done: 0,
            last: None,
            alpha_p: params.azimuths.clone(),
            payload: PayloadReference::hold(p_0, r_0),
            rpy: rpy_from_rotation(&r_0),
            cables: vec![cable; params.m()],
            diagnostics: Diagnostics {
                ratio_trn: 1.0,
                ratio_rot: 1.0,
                ..Diagnostics::default()
            },
        };
        // Sample 0 from rest, so that the references exist before the first step.
        g.advance(&HumanCommand::default());
        g.evaluate(t_0);
        Ok(g)
    }

    /// The state carried between steps, for saving an FMU state.
    pub fn state(&self) -> GeneratorStateRef<'_> {
        GeneratorStateRef {
            chain: self.chain.state(),
            t_0: self.t_0,
            done: self.done,
            last: &self.last,
            payload: &self.payload,
            cables: &self.cables,
            diagnostics: &self.diagnostics,
        }
    }

    /// Restores a [`ReferenceGenerator::state`] of a generator built with the same parameters.
    pub fn set_state(&mut self, s: GeneratorState) -> Result<(), String> {
        crate::state::check_len("cable references", s.cables.len(), self.cables.len())?;
        self.chain.set_state(s.chain)?;
        self.t_0 = s.t_0;
        self.done = s.done;
        self.last = s.last;
        self.payload = s.payload;
        self.rpy = rpy_from_rotation(&self.payload.r);
        self.cables = s.cables;
        self.diagnostics = s.diagnostics;
        Ok(())
    }

    fn sample_time(&self, k: u64) -> f64 {
        self.t_0 + k as f64 * self.t_s
    }

    /// omega_hmn (F_W) from the operator's roll-pitch-yaw rates, at the reference attitude (4.1.1).
    pub fn omega_hmn(&self, rpy_rate: &Vector3<f64>) -> Vector3<f64> {
        world_omega_from_rpy_rates(&self.rpy, rpy_rate)
    }

    /// Roll-pitch-yaw (Z-Y-X, rad) of the payload reference attitude at the current time.
    pub fn rpy(&self) -> &Vector3<f64> {
        &self.rpy
    }

    fn advance(&mut self, cmd: &HumanCommand) {
        self.last = Some(self.chain.sample(cmd, ObstacleSource::Reference));
        self.done += 1;
    }

    /// Advances from t to t + h with the operator's command held.
    pub fn step(&mut self, t: f64, h: f64, cmd: &HumanCommand) -> Result<(), String> {
        let end = t + h;
        if (h / self.t_s) > MAX_SAMPLES_PER_STEP {
            return Err(format!(
                "step h = {h} s is more than {MAX_SAMPLES_PER_STEP} samples of T"
            ));
        }
        // Half a nanosecond of slack so that s_k = t + h (up to round-off) goes to the next step.
        while self.sample_time(self.done) < end - 5e-10 {
            self.advance(cmd);
        }
        self.evaluate(end);
        Ok(())
    }

    /// The references at time t: the last sample, extrapolated over sigma = t - s_last.
    fn evaluate(&mut self, t: f64) {
        let Some(last) = self.last else { return };
        let sigma = (t - self.sample_time(self.done.saturating_sub(1))).max(0.0);
        let half = 0.5 * sigma * sigma;
        let x = &last.payload;
        let turn = Rotation3::new(x.omega * sigma + x.omega_dot * half);
        let r = (turn * Rotation3::from_matrix_unchecked(x.r)).into_inner();
        let omega = x.omega + x.omega_dot * sigma;
        let p_dot = x.p_dot + x.p_ddot * sigma;
        self.payload = PayloadReference {
            p: x.p + x.p_dot * sigma + x.p_ddot * half,
            r,
            x_dot: nalgebra::Vector6::new(p_dot.x, p_dot.y, p_dot.z, omega.x, omega.y, omega.z),
            x_ddot: x.x_ddot(),
        };
        self.rpy = rpy_from_rotation(&r);
        let yaw = self.rpy.z;
        let cables = self.chain.cables().iter().zip(self.chain.anchors());
        let omega_obs = self.chain.obstacles().omega_obs();
        for (i, (out, (c, a))) in self.cables.iter_mut().zip(cables).enumerate() {
            out.n = c.n;
            out.eta_ref = c.eta_ref_p;
            out.alpha_ref = c.alpha_ref_p;
            out.eta_des = last.eta.eta_des;
            out.alpha_des = self.alpha_p.get(i).copied().unwrap_or(0.0);
            out.omega_obs = omega_obs.get(i).copied().unwrap_or_else(Vector3::zeros);
            out.uav = UavReference {
                a: a.chi + a.chi_dot * sigma + a.chi_ddot * half,
                a_dot: a.chi_dot + a.chi_ddot * sigma,
                a_ddot: a.chi_ddot,
                yaw,
            };
        }
        let obstacles = self.chain.obstacles();
        self.diagnostics = Diagnostics {
            ratio_trn: last.dib.ratio_trn,
            ratio_rot: last.dib.ratio_rot,
            blocked_trn: last.dib.blocked_trn,
            blocked_rot: last.dib.blocked_rot,
            p_dot_obs: *obstacles.p_dot_obs(),
            min_clearance: obstacles.min_clearance(),
        };
    }
}
