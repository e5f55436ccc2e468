//! One evaluation of the shared controller's closed loop (Fig. 3), allocation-free:
//!
//! 1. measured cable directions n_i = (a_i - p - b_i) / |.| (Eq. 1, anchors at the centres of mass);
//! 2. task-space wrench f_r (Eq. 35) from the payload reference;
//! 3. reference tensions t_r (Eq. 36-42) with the wrench matrix of the measured configuration
//!    (Eq. 21); if infeasible, the last valid tensions (status reported);
//! 4. per quadrotor, thrust and torques (Eq. 43-44) tracking chi_ref with the feedforward n_i t_r,i;
//! 5. the haptic wrench (Eq. 47).

use serde::{Deserialize, Serialize};

use nalgebra::{DMatrix, Matrix3, Vector3, Vector6};

use super::params::SharedParams;
use super::references::{GeneratorState, ReferenceGenerator};
use acts_interface::Obstacle;

use crate::control::{
    JointSpaceController, PayloadState, TaskSpaceController, UavCommand, UavState,
};
use crate::inputs::HumanCommand;
use crate::model::kinematics::{cable_from_anchor, wrench_matrix_into};
use crate::tension::{TensionDistribution, TensionState};

/// The measured state (plant outputs), one entry per quadrotor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Measured {
    pub payload: PayloadState,
    pub quads: Vec<UavState>,
}

impl Measured {
    /// Everything at rest at the origin, m quadrotors.
    pub fn at_rest(m: usize) -> Self {
        let quad = UavState {
            a: Vector3::zeros(),
            a_dot: Vector3::zeros(),
            r: Matrix3::identity(),
            omega_b: Vector3::zeros(),
        };
        Measured {
            payload: PayloadState {
                p: Vector3::zeros(),
                r: Matrix3::identity(),
                x_dot: Vector6::zeros(),
            },
            quads: vec![quad; m],
        }
    }
}

/// The operator's commands and the haptic device velocity (Section 4.1.1, 4.4).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Operator {
    /// p_dot_hmn (m/s), F_W.
    pub p_dot: Vector3<f64>,
    /// nu_dot_hmn (rad/s), roll-pitch-yaw rates.
    pub rpy_rate: Vector3<f64>,
    /// ^P eta_dot_hmn (rad/s).
    pub eta_rate: f64,
    /// q_dot of the device.
    pub q_dot: Vector6<f64>,
}

/// The controller's outputs and diagnostics of one evaluation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub commands: Vec<UavCommand>,
    /// tau_HD (Eq. 47).
    pub haptic: Vector6<f64>,
    /// f_r (Eq. 35), N and N m, F_W.
    pub wrench: Vector6<f64>,
    /// t_r (N).
    pub tensions: Vec<f64>,
    /// Tension distribution status code (crate::tension::Status::code) and iterations.
    pub status: i32,
    pub iterations: usize,
    /// Measured n_i (F_W).
    pub n: Vec<Vector3<f64>>,
}

/// What a [`SharedController`] carries between steps, for FMU states: its parameters (the blocks
/// are built from them), the references, the tension distribution's memory and the outputs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    pub params: SharedParams,
    references: GeneratorState,
    tension: TensionState,
    out: Outputs,
}

/// The shared controller: parameters, reference generator, solvers and preallocated work space.
pub struct SharedController {
    pub params: SharedParams,
    pub references: ReferenceGenerator,
    task: TaskSpaceController,
    joint: JointSpaceController,
    tension: TensionDistribution,
    /// b_i in F_W, the wrench matrix (6 x m) and the bound vectors: work space.
    b_world: Vec<Vector3<f64>>,
    w: DMatrix<f64>,
    t_min: Vec<f64>,
    t_max: Vec<f64>,
    pub out: Outputs,
}

impl SharedController {
    /// A controller at rest at the measured payload pose at time t_0.
    pub fn new(
        params: SharedParams,
        obstacles: &[Obstacle],
        t_0: f64,
        measured: &Measured,
    ) -> Result<Self, String> {
        params.validate()?;
        let m = params.m();
        if measured.quads.len() != m {
            return Err(format!(
                "{m} cables but {} measured quadrotors",
                measured.quads.len()
            ));
        }
        let references = ReferenceGenerator::new(
            &params,
            obstacles,
            t_0,
            measured.payload.p,
            measured.payload.r,
        )?;
        let tension = TensionDistribution::new(m, params.solver)
            .map_err(|e| format!("tension distribution: {e:?}"))?;
        let s = &params.system;
        let task = TaskSpaceController {
            payload: s.payload.clone(),
            gains: params.task.clone(),
            g: s.g,
        };
        let joint = JointSpaceController {
            quad: s.quad.clone(),
            gains: params.joint.clone(),
            g: s.g,
        };
        let out = Outputs {
            commands: vec![UavCommand::default(); m],
            haptic: Vector6::zeros(),
            wrench: Vector6::zeros(),
            tensions: vec![0.0; m],
            status: 0,
            iterations: 0,
            n: vec![Vector3::z(); m],
        };
        let (t_min, t_max) = (vec![s.t_min; m], vec![s.t_max; m]);
        Ok(SharedController {
            params,
            references,
            task,
            joint,
            tension,
            b_world: vec![Vector3::zeros(); m],
            w: DMatrix::zeros(6, m),
            t_min,
            t_max,
            out,
        })
    }

    /// The state carried between steps (allocates: for saving an FMU state).
    pub fn state(&self) -> ControllerState {
        ControllerState {
            params: self.params.clone(),
            references: self.references.state(),
            tension: self.tension.state(),
            out: self.out.clone(),
        }
    }

    /// Restores a [`SharedController::state`] into a controller built from the same parameters
    /// up to the tunable gains (task, joint, haptic), which are taken from the state.
    pub fn set_state(&mut self, s: ControllerState) -> Result<(), String> {
        if !self.params.same_structure(&s.params) {
            return Err("saved controller state: built from other parameters".into());
        }
        let m = self.out.tensions.len();
        crate::state::check_len("commands", s.out.commands.len(), m)?;
        crate::state::check_len("tensions", s.out.tensions.len(), m)?;
        crate::state::check_len("cable directions", s.out.n.len(), m)?;
        self.references.set_state(s.references)?;
        self.tension.set_state(s.tension)?;
        self.params = s.params;
        self.out = s.out;
        self.refresh_gains();
        Ok(())
    }

    /// Copies tunable gains into the blocks (cheap; call after changing `params`).
    pub fn refresh_gains(&mut self) {
        self.task.gains = self.params.task.clone();
        self.joint.gains = self.params.joint.clone();
    }

    /// Computes every output from the measured state and the operator's commands at the current
    /// reference time.
    pub fn evaluate(&mut self, measured: &Measured, operator: &Operator) {
        let reference = &self.references;
        let payload = &measured.payload;
        for (i, (b, quad)) in self.b_world.iter_mut().zip(&measured.quads).enumerate() {
            *b = payload.r * self.params.attachment(i);
            let fallback = reference
                .cables
                .get(i)
                .map(|c| c.n)
                .unwrap_or_else(Vector3::z);
            let n = cable_from_anchor(&quad.a, &payload.p, b)
                .map(|(n, _)| n)
                .unwrap_or(fallback);
            if let Some(slot) = self.out.n.get_mut(i) {
                *slot = n;
            }
        }
        self.out.wrench = self.task.wrench(&reference.payload, payload);
        wrench_matrix_into(&self.out.n, &self.b_world, &mut self.w);
        let result = self.tension.solve(
            &self.w,
            self.out.wrench.as_slice(),
            &self.t_min,
            &self.t_max,
            self.params.alpha,
        );
        self.out.status = result.status.code();
        self.out.iterations = result.iterations;
        self.out.tensions.copy_from_slice(result.tensions);
        let cables = reference
            .cables
            .iter()
            .zip(&measured.quads)
            .zip(&self.out.n)
            .zip(&self.out.tensions);
        for (cmd, (((c, quad), n), t_r)) in self.out.commands.iter_mut().zip(cables) {
            *cmd = self.joint.command(&c.uav, quad, n, *t_r);
        }
        let omega_hmn = reference.omega_hmn(&operator.rpy_rate);
        let x_dot_hmn = Vector6::new(
            operator.p_dot.x,
            operator.p_dot.y,
            operator.p_dot.z,
            omega_hmn.x,
            omega_hmn.y,
            omega_hmn.z,
        );
        self.out.haptic = self
            .params
            .haptic
            .wrench(&operator.q_dot, &x_dot_hmn, &payload.x_dot);
    }

    /// Advances the references from t to t + h with the operator's commands held.
    pub fn step(&mut self, t: f64, h: f64, operator: &Operator) -> Result<(), String> {
        let cmd = HumanCommand {
            p_dot: operator.p_dot,
            v_dot: operator.rpy_rate,
            eta_dot: operator.eta_rate,
        };
        self.references.step(t, h, &cmd)
    }
}
