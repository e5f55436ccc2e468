//! The whole reference trajectory generator of Fig. 5 with the inputs provider of Fig. 3, one
//! sample at a time: what the shared controller runs before its closed-loop controller.
//!
//! Sample k, from the state at k (every block's sample-k output is independent of its sample-k
//! input, so the order below is causal):
//!
//! 1. human inputs (4.1.1) at the reference attitude v_ref(k);
//! 2. obstacle avoidance (Eq. 27-28) on the reference system (p_ref(k), W R_P,ref(k), N_ref(k)) or
//!    on a measured one ([`ObstacleSource`]);
//! 3. elevation shaper (Eq. 49) -> ^P eta_des(k), and N_des(k) = W R_P,ref(k) ^P n(eta_des, alpha_i);
//! 4. DIB (Eq. 31-34) on p_dot_hmn + p_dot_obs and omega_hmn with N_ref(k), N_des(k);
//! 5. payload trajectory (Eq. 48, twice) -> x_ref(k), then advanced with the DIB output;
//! 6. internal motions (Eq. 29-30) -> N_ref(k) and derivatives, then advanced;
//! 7. anchor references (Eq. 2, 4, 5).
//!
//! Storage is sized for m cables at construction; a sample allocates nothing (box reading of the
//! DIB; the LP reading calls Clarabel four times).

use serde::{Deserialize, Serialize};

use acts_interface::{geometry, Geometry, Obstacle};
use nalgebra::{Matrix3, Vector3};

use super::anchors::{anchors_into, AnchorReference};
use super::dib::{Dib, DibOutput, DibParams};
use super::internal_motion::{
    CableReference, InternalMotionGenerator, InternalMotionParams, PayloadAttitude,
};
use super::payload_trajectory::{PayloadReference, PayloadTrajectory, PayloadTrajectoryParams};
use super::spherical::{direction, direction_sc, SinCos};
use crate::input_shaper::{RangeLimiter, RangeParams, RangeSample, RangeState};
use crate::inputs::obstacle::ObstacleStateRef;
use crate::inputs::{HumanCommand, HumanInputs, ObstacleAvoidance, ObstacleParams, ObstacleState};
use crate::model::rotation::{rotation_from_rpy, rpy_from_rotation};
use crate::model::SystemParams;

/// Parameters of every block (all at the same sample time T).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeneratorParams {
    pub obstacles: ObstacleParams,
    pub dib: DibParams,
    pub payload: PayloadTrajectoryParams,
    pub elevation: RangeParams,
    pub internal: InternalMotionParams,
}

impl GeneratorParams {
    /// Defaults of every block, the DIB with the paper's thresholds for the system `sys`.
    pub fn nominal(sys: &SystemParams) -> Self {
        GeneratorParams {
            obstacles: ObstacleParams::default(),
            dib: DibParams::nominal(sys.payload.mass, sys.g, sys.t_min, sys.t_max),
            payload: PayloadTrajectoryParams::default(),
            elevation: RangeParams {
                eta_min: geometry::ELEVATION_MIN,
                eta_max: geometry::ELEVATION_MAX,
                ..RangeParams::default()
            },
            internal: InternalMotionParams::default(),
        }
    }
}

/// The formation: ^P b_i (m), rho_i (m), ^P alpha_des,i (rad), one per cable.
#[derive(Clone, Debug, PartialEq)]
pub struct Formation {
    pub b_p: Vec<Vector3<f64>>,
    pub rho: Vec<f64>,
    pub alpha_p: Vec<f64>,
}

impl Formation {
    /// The nominal formation of acts_interface::geometry for m cables.
    pub fn nominal(m: usize) -> Self {
        let g = Geometry::nominal(m);
        Formation {
            b_p: g
                .attachment_points
                .iter()
                .map(|b| Vector3::from(*b))
                .collect(),
            rho: g.cable_lengths,
            alpha_p: g.azimuths,
        }
    }
}

/// The initial state: payload pose, ^P eta_des(0), and N_ref(0) (F_W).
#[derive(Clone, Debug, PartialEq)]
pub struct InitialState {
    pub p: Vector3<f64>,
    pub r: Matrix3<f64>,
    pub eta: f64,
    pub n: Vec<Vector3<f64>>,
}

impl InitialState {
    /// At rest at `p` with yaw `psi` (rad), every cable at the elevation `eta` (F_P) and its
    /// formation azimuth: N_ref(0) = N_des(0).
    pub fn at_rest(formation: &Formation, p: Vector3<f64>, psi: f64, eta: f64) -> Self {
        Self::at_pose(
            formation,
            p,
            rotation_from_rpy(&Vector3::new(0.0, 0.0, psi)),
            eta,
        )
    }

    /// At rest at `p` with attitude `r` (W R_P), every cable at the elevation `eta` (F_P) and its
    /// formation azimuth: N_ref(0) = N_des(0) = R ^P n(eta, alpha_i).
    pub fn at_pose(formation: &Formation, p: Vector3<f64>, r: Matrix3<f64>, eta: f64) -> Self {
        InitialState {
            p,
            r,
            eta,
            n: formation
                .alpha_p
                .iter()
                .map(|a| r * direction(eta, *a))
                .collect(),
        }
    }
}

/// Which system the obstacle avoidance looks at.
#[derive(Clone, Copy, Debug)]
pub enum ObstacleSource<'a> {
    /// The reference system (p_ref, W R_P,ref, N_ref) of this sample.
    Reference,
    /// A measured system: payload position (m), attitude, cable directions (F_W).
    Measured {
        p: &'a Vector3<f64>,
        r: &'a Matrix3<f64>,
        n: &'a [Vector3<f64>],
    },
}

/// The scalar and 3-vector results of sample k; per-cable results are in
/// [`ReferenceChain::cables`] and [`ReferenceChain::anchors`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChainSample {
    pub human: HumanInputs,
    pub dib: DibOutput,
    pub payload: PayloadReference,
    /// ^P eta_des and its derivatives (F_P).
    pub eta: RangeSample,
}

/// What a [`ReferenceChain`] carries from one sample to the next, for FMU states: the obstacle
/// filters, the payload trajectory integrator (both input shapers, attitude), the elevation shaper,
/// N_ref with its derivatives, and the anchor references of the last sample. The DIB keeps nothing
/// between samples (its LPs are solved from scratch); b_world and n_des are work space.
/// Read back: the owned twin of [`ChainStateRef`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChainState {
    obstacles: ObstacleState,
    payload: PayloadTrajectory,
    elevation: RangeLimiter,
    internal: (Vec<Vector3<f64>>, Vec<CableReference>),
    anchors: Vec<AnchorReference>,
}

/// [`ChainState`] borrowed from the running chain, so that saving allocates nothing: same fields,
/// same order, so the same bincode (a `&T` serializes as `T`, a slice as a `Vec`).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ChainStateRef<'a> {
    obstacles: ObstacleStateRef<'a>,
    payload: &'a PayloadTrajectory,
    elevation: &'a RangeLimiter,
    internal: (&'a [Vector3<f64>], &'a [CableReference]),
    anchors: &'a [AnchorReference],
}

/// Fig. 5 (with the inputs provider) for m cables.
pub struct ReferenceChain {
    formation: Formation,
    obstacles: ObstacleAvoidance,
    dib: Dib,
    payload: PayloadTrajectory,
    elevation: RangeLimiter,
    internal: InternalMotionGenerator,
    b_world: Vec<Vector3<f64>>,
    n_des: Vec<Vector3<f64>>,
    anchors: Vec<AnchorReference>,
    /// sin and cos of ^P alpha_des,i: constants of the formation.
    alpha_sc: Vec<SinCos>,
}

impl ReferenceChain {
    pub fn new(
        params: &GeneratorParams,
        formation: Formation,
        obstacles: &[Obstacle],
        start: &InitialState,
    ) -> Result<Self, String> {
        let m = formation.b_p.len();
        if formation.rho.len() != m || formation.alpha_p.len() != m || start.n.len() != m {
            return Err(
                "reference chain: b_p, rho, alpha_p and n must have one entry per cable".into(),
            );
        }
        Ok(ReferenceChain {
            obstacles: ObstacleAvoidance::new(
                params.obstacles,
                obstacles,
                &formation.b_p,
                &formation.rho,
            )?,
            dib: Dib::new(params.dib, m)?,
            payload: PayloadTrajectory::new(params.payload, start.p, start.r)?,
            elevation: RangeLimiter::new(params.elevation, RangeState::at_rest(start.eta))?,
            internal: InternalMotionGenerator::new(params.internal, &formation.alpha_p, &start.n)?,
            b_world: vec![Vector3::zeros(); m],
            n_des: vec![Vector3::zeros(); m],
            anchors: vec![AnchorReference::default(); m],
            alpha_sc: formation.alpha_p.iter().map(|a| a.sin_cos()).collect(),
            formation,
        })
    }

    /// Computes sample k with the operator's command `cmd`, then advances every block to k+1.
    pub fn sample(&mut self, cmd: &HumanCommand, source: ObstacleSource<'_>) -> ChainSample {
        let r = *self.payload.attitude();
        let p = self.payload.position();
        let human = cmd.to_inputs(&rpy_from_rotation(&r));
        match source {
            ObstacleSource::Reference => self.obstacles.update(&p, &r, self.internal.n_ref()),
            ObstacleSource::Measured { p, r, n } => self.obstacles.update(p, r, n),
        }
        let eta = self.elevation.sample(human.eta_dot);
        let eta_sc = eta.eta_des.sin_cos();
        for (((bw, b), nd), a) in self
            .b_world
            .iter_mut()
            .zip(&self.formation.b_p)
            .zip(self.n_des.iter_mut())
            .zip(&self.alpha_sc)
        {
            *bw = r * b;
            *nd = r * direction_sc(eta_sc, *a);
        }
        let v = human.p_dot + self.obstacles.p_dot_obs();
        let dib = self.dib.filter(
            &v,
            &human.omega,
            self.internal.n_ref(),
            &self.n_des,
            &self.b_world,
        );
        let payload = self.payload.sample(&dib.p_dot, &dib.omega);
        let att = PayloadAttitude {
            r: payload.r,
            omega: payload.omega,
            omega_dot: payload.omega_dot,
        };
        let cables = self.internal.step(
            &att,
            &eta,
            self.obstacles.omega_obs(),
            self.obstacles.omega_dot_obs(),
        );
        anchors_into(
            &payload,
            &self.formation.b_p,
            &self.formation.rho,
            cables,
            &mut self.anchors,
        );
        ChainSample {
            human,
            dib,
            payload,
            eta,
        }
    }

    /// The state carried between samples, borrowed (for saving an FMU state without allocating).
    pub fn state(&self) -> ChainStateRef<'_> {
        ChainStateRef {
            obstacles: self.obstacles.state(),
            payload: &self.payload,
            elevation: &self.elevation,
            internal: self.internal.state(),
            anchors: &self.anchors,
        }
    }

    /// Restores a [`ReferenceChain::state`] of a chain built with the same parameters.
    pub fn set_state(&mut self, s: ChainState) -> Result<(), String> {
        crate::state::check_len("anchor references", s.anchors.len(), self.anchors.len())?;
        self.obstacles.set_state(s.obstacles)?;
        self.internal.set_state(s.internal)?;
        self.payload = s.payload;
        self.elevation = s.elevation;
        self.anchors = s.anchors;
        Ok(())
    }

    /// N_ref(k) and derivatives, desired and reference angles, of the last sample.
    pub fn cables(&self) -> &[CableReference] {
        self.internal.cables()
    }

    /// chi_ref(k) and derivatives of the last sample, one per quadrotor.
    pub fn anchors(&self) -> &[AnchorReference] {
        &self.anchors
    }

    /// The obstacle avoidance (p_dot_obs, omega_obs,i and derivatives, clearance) of the last sample.
    pub fn obstacles(&self) -> &ObstacleAvoidance {
        &self.obstacles
    }
}
