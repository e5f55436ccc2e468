//! The plant's rigid-body world (rapier, f64): payload, quadrotors, rope cables, obstacles.
//!
//! One communication step of length h is `substeps` rapier steps of dt = h / substeps; each rapier
//! step runs `solver_iterations` solver substeps. Quadrotor forces are re-applied before every rapier
//! step (thrust follows the body's z axis as it turns; rapier keeps user forces until reset).

mod build;
mod cable;
mod contacts;

use rapier3d_f64::prelude::*;
use serde::{Deserialize, Serialize};

use crate::config::PlantConfig;
use crate::math::vec3;

pub use build::initial_quad_pose;
pub use cable::CableReading;
pub use contacts::ContactCounts;

/// Continuous collision detection off (rapier's default, 1, sweeps every fast dynamic body each
/// step). Nothing here can tunnel: at 2 ms a quadrotor at 10 m/s moves 2 cm, less than its
/// collider's 6 cm thickness, and obstacles are decimetres thick. Off, rapier skips the per-body
/// motion test and the sweep bookkeeping of every step.
pub const MAX_CCD_SUBSTEPS: usize = 0;

/// rapier's unbiased stabilization sweeps after each solver substep. Rigid ropes: rapier's default
/// 1 (it removes the position drift after contacts and snaps). Elastic cables: 0, because the
/// spring of an elastic cable is its row's bias term (`cable.rs`): a sweep without bias would
/// solve the row as if unstretched and undo the spring's impulse after every substep.
fn stabilization_iterations(model: crate::config::CableModel) -> usize {
    match model {
        crate::config::CableModel::Rigid => {
            IntegrationParameters::default().num_internal_stabilization_iterations
        }
        crate::config::CableModel::Elastic { .. } => 0,
    }
}

/// The inputs held over one communication step.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Inputs {
    /// tau_i: thrust along body z of quadrotor i, N (saturated to [thrust_min, thrust_max]).
    pub thrust: Vec<f64>,
    /// zeta_i: body torque of quadrotor i in F_Qi, N m (saturated per axis).
    pub torque: Vec<[f64; 3]>,
    /// External disturbance force on the payload's centre of mass, F_W, N.
    pub f_payload: [f64; 3],
    /// External disturbance force on each quadrotor's centre of mass, F_W, N.
    pub f_quad: Vec<[f64; 3]>,
}

impl Inputs {
    pub fn zero(m: usize) -> Self {
        Inputs {
            thrust: vec![0.0; m],
            torque: vec![[0.0; 3]; m],
            f_payload: [0.0; 3],
            f_quad: vec![[0.0; 3]; m],
        }
    }
}

/// Everything rapier needs to continue a simulation (all serializable; the pipeline is scratch).
#[derive(Clone, Default, Serialize, Deserialize)]
pub struct Sets {
    pub islands: IslandManager,
    pub broad_phase: DefaultBroadPhase,
    pub narrow_phase: NarrowPhase,
    pub bodies: RigidBodySet,
    pub colliders: ColliderSet,
    pub impulse_joints: ImpulseJointSet,
    pub multibody_joints: MultibodyJointSet,
    pub soft_bodies: SoftBodySet,
    pub ccd: CCDSolver,
}

/// Handles of the plant's parts, in cable order.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Handles {
    pub payload: RigidBodyHandle,
    pub payload_collider: ColliderHandle,
    pub quads: Vec<RigidBodyHandle>,
    pub quad_colliders: Vec<ColliderHandle>,
    pub cables: Vec<ImpulseJointHandle>,
    pub obstacles: Vec<ColliderHandle>,
}

/// The serializable state of the plant world.
#[derive(Clone, Serialize, Deserialize)]
pub struct WorldState {
    pub sets: Sets,
    pub params: IntegrationParameters,
    pub handles: Handles,
    /// Contacts started so far (rapier collision-start events between any two parts/obstacles).
    pub contacts: ContactCounts,
    /// Per cable, over the last communication step: mean and peak tension, N.
    pub tension_mean: Vec<f64>,
    pub tension_peak: Vec<f64>,
}

/// The plant: a world and the pipeline that steps it.
pub struct Plant {
    pub cfg: PlantConfig,
    pub state: WorldState,
    pipeline: PhysicsPipeline,
}

impl Plant {
    pub fn new(cfg: PlantConfig) -> Result<Self, String> {
        let mut sets = Sets::default();
        let handles = build::build(&cfg, &mut sets)?;
        let params = IntegrationParameters {
            num_solver_iterations: cfg.solver_iterations,
            num_internal_pgs_iterations: cfg.pgs_iterations,
            num_internal_stabilization_iterations: stabilization_iterations(cfg.cable_model),
            max_ccd_substeps: MAX_CCD_SUBSTEPS,
            ..IntegrationParameters::default()
        };
        let m = cfg.m();
        Ok(Plant {
            cfg,
            state: WorldState {
                sets,
                params,
                handles,
                contacts: ContactCounts::default(),
                tension_mean: vec![0.0; m],
                tension_peak: vec![0.0; m],
            },
            pipeline: PhysicsPipeline::new(),
        })
    }

    /// A plant continuing from `state` (saved from a plant built from `cfg`).
    pub fn with_state(cfg: PlantConfig, state: WorldState) -> Self {
        Plant {
            cfg,
            state,
            pipeline: PhysicsPipeline::new(),
        }
    }

    /// Replaces the world state (from [`Plant::state`] of a plant with the same configuration).
    pub fn restore(&mut self, state: WorldState) {
        self.state = state;
        // The pipeline holds only scratch buffers, but start it afresh so that a restored run
        // takes exactly the code path of the run that saved the state.
        self.pipeline = PhysicsPipeline::new();
    }

    pub fn m(&self) -> usize {
        self.cfg.m()
    }

    /// Advances the world by h seconds with `inputs` held.
    pub fn step(&mut self, inputs: &Inputs, h: f64) -> Result<(), String> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!("communication step {h} must be > 0"));
        }
        let n = self.cfg.substeps.max(1);
        let dt = h / n as f64;
        self.state.params.dt = dt;
        let gravity = Vector::new(0.0, 0.0, -self.cfg.gravity);
        let counter = contacts::Counter::new(self.state.handles.payload);
        self.state.tension_mean.iter_mut().for_each(|t| *t = 0.0);
        self.state.tension_peak.iter_mut().for_each(|t| *t = 0.0);
        for _ in 0..n {
            self.apply_forces(inputs);
            cable::set_elastic_softness(self);
            let s = &mut self.state.sets;
            self.pipeline.step(
                gravity,
                &self.state.params,
                &mut s.islands,
                &mut s.broad_phase,
                &mut s.narrow_phase,
                &mut s.bodies,
                &mut s.colliders,
                &mut s.impulse_joints,
                &mut s.multibody_joints,
                &mut s.soft_bodies,
                &mut s.ccd,
                &(),
                &counter,
            );
            self.accumulate_tensions(n);
        }
        self.state.contacts.add(counter.counts());
        Ok(())
    }

    /// Thrust tau_i R_Qi e3 and torque R_Qi zeta_i (both saturated) plus the disturbances (Eq. 23-24).
    ///
    /// Through `get_forces_mut` (the vendored rapier's patch, third-party/README.md), not `get_mut`:
    /// a body reached by `get_mut` counts as changed in every way, and rapier then rebuilds the
    /// joint assembly of all m cables every step.
    fn apply_forces(&mut self, inputs: &Inputs) {
        let q = &self.cfg.quad;
        let bodies = &mut self.state.sets.bodies;
        if let Some(mut b) = bodies.get_forces_mut(self.state.handles.payload) {
            b.reset_forces(false);
            b.add_force(vec3(inputs.f_payload), false);
        }
        for (i, h) in self.state.handles.quads.iter().enumerate() {
            let Some(mut b) = bodies.get_forces_mut(*h) else {
                continue;
            };
            let tau = inputs.thrust.get(i).copied().unwrap_or(0.0);
            let tau = tau.clamp(q.thrust_min, q.thrust_max);
            let zeta = inputs.torque.get(i).copied().unwrap_or([0.0; 3]);
            let zeta = Vector::new(
                zeta[0].clamp(-q.torque_max[0], q.torque_max[0]),
                zeta[1].clamp(-q.torque_max[1], q.torque_max[1]),
                zeta[2].clamp(-q.torque_max[2], q.torque_max[2]),
            );
            let f_ext = vec3(inputs.f_quad.get(i).copied().unwrap_or([0.0; 3]));
            let r = *b.body().rotation();
            b.reset_forces(false);
            b.reset_torques(false);
            b.add_force(r * (Vector::Z * tau) + f_ext, false);
            b.add_torque(r * zeta, false);
        }
    }

    fn accumulate_tensions(&mut self, n: usize) {
        let dt_sub = self.state.params.dt / self.state.params.num_solver_iterations.max(1) as f64;
        let s = &mut self.state;
        for (k, h) in s.handles.cables.iter().enumerate() {
            let t = cable::tension(&s.sets.impulse_joints, *h, dt_sub);
            if let Some(mean) = s.tension_mean.get_mut(k) {
                *mean += t / n as f64;
            }
            if let Some(peak) = s.tension_peak.get_mut(k) {
                *peak = peak.max(t);
            }
        }
    }

    /// Rigid body by handle (the handles are the plant's own, so this only fails on a bad state).
    pub fn body(&self, h: RigidBodyHandle) -> Option<&RigidBody> {
        self.state.sets.bodies.get(h)
    }

    pub fn payload(&self) -> Option<&RigidBody> {
        self.body(self.state.handles.payload)
    }

    pub fn quad(&self, i: usize) -> Option<&RigidBody> {
        self.state.handles.quads.get(i).and_then(|h| self.body(*h))
    }

    /// Cable i's geometry and tension at the end of the last step.
    pub fn cable(&self, i: usize) -> Option<CableReading> {
        cable::reading(self, i)
    }
}
