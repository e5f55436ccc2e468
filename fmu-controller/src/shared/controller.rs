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
use super::references::{GeneratorState, GeneratorStateRef, ReferenceGenerator};
use acts_interface::Obstacle;

use crate::control::{
    JointSpaceController, PayloadState, TaskSpaceController, UavCommand, UavState,
};
use crate::inputs::HumanCommand;
use crate::model::kinematics::{cable_from_anchor, wrench_matrix_into};
use crate::tension::{Solver, TensionDistribution, TensionState, TensionStateRef};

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
/// Borrowed, since saving runs every step and must not allocate; [`ControllerState`] is the
/// owned twin it is read back as (same fields, same order, so the same bincode).
#[derive(Serialize)]
pub struct ControllerStateRef<'a> {
    params: &'a SharedParams,
    references: GeneratorStateRef<'a>,
    tension: TensionStateRef<'a>,
    out: &'a Outputs,
}

/// A [`ControllerStateRef`] read back, for [`SharedController::set_state`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    pub params: SharedParams,
    references: GeneratorState,
    tension: TensionState,
    out: Outputs,
}

/// The shared controller: parameters, obstacles, reference generator, solvers and preallocated
/// work space.
pub struct SharedController {
    pub params: SharedParams,
    /// The obstacles the references avoid (Eq. 27-28), F_W.
    obstacles: Vec<Obstacle>,
    pub references: ReferenceGenerator,
    task: TaskSpaceController,
    joint: JointSpaceController,
    tension: TensionDistribution,
    /// The tension distribution's memory as built (no valid tensions, no warm start).
    tension_at_rest: TensionState,
    /// b_i in F_W, the wrench matrix (6 x m) and the bound vectors: work space.
    b_world: Vec<Vector3<f64>>,
    w: DMatrix<f64>,
    t_min: Vec<f64>,
    t_max: Vec<f64>,
    pub out: Outputs,
}

impl Outputs {
    /// Before the first evaluation: no commands, no wrench, zero tensions, cables vertical.
    fn at_rest(m: usize) -> Self {
        Outputs {
            commands: vec![UavCommand::default(); m],
            haptic: Vector6::zeros(),
            wrench: Vector6::zeros(),
            tensions: vec![0.0; m],
            status: 0,
            iterations: 0,
            n: vec![Vector3::z(); m],
        }
    }
}

/// `Err` unless `measured` has one quadrotor per cable.
fn check_quads(m: usize, measured: &Measured) -> Result<(), String> {
    if measured.quads.len() == m {
        Ok(())
    } else {
        Err(format!(
            "{m} cables but {} measured quadrotors",
            measured.quads.len()
        ))
    }
}

impl SharedController {
    /// A controller at rest at the measured payload pose at time t_0 (s), among `obstacles`.
    pub fn new(
        params: SharedParams,
        obstacles: &[Obstacle],
        t_0: f64,
        measured: &Measured,
    ) -> Result<Self, String> {
        params.validate()?;
        let m = params.m();
        check_quads(m, measured)?;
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
        let (t_min, t_max) = (vec![s.t_min; m], vec![s.t_max; m]);
        Ok(SharedController {
            obstacles: obstacles.to_vec(),
            references,
            task,
            joint,
            tension_at_rest: tension.state().owned(),
            tension,
            b_world: vec![Vector3::zeros(); m],
            w: DMatrix::zeros(6, m),
            t_min,
            t_max,
            out: Outputs::at_rest(m),
            params,
        })
    }

    /// Makes this controller, bit for bit, the one [`SharedController::new`] builds from its
    /// parameters and obstacles at the measured pose at time t_0 (s), without rebuilding its
    /// solvers: the references start afresh there (a new chain: its blocks are cheap to build and
    /// the DIB builds its LP at its first use) and the tension distribution forgets its memory.
    /// Clarabel's memory is its equilibration of the first problem, which only a new solver
    /// forgets, so the Clarabel tension solvers are built anew.
    pub fn restart(&mut self, t_0: f64, measured: &Measured) -> Result<(), String> {
        let m = self.params.m();
        check_quads(m, measured)?;
        let p = &measured.payload;
        let references = ReferenceGenerator::new(&self.params, &self.obstacles, t_0, p.p, p.r)?;
        match self.params.solver {
            Solver::ActiveSet => self.tension.set_state(self.tension_at_rest.clone())?,
            solver => {
                self.tension = TensionDistribution::new(m, solver)
                    .map_err(|e| format!("tension distribution: {e:?}"))?;
            }
        }
        self.references = references;
        self.out = Outputs::at_rest(m);
        Ok(())
    }

    /// The obstacles the controller was built among.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The state carried between steps, borrowed: saving an FMU state allocates nothing.
    pub fn state(&self) -> ControllerStateRef<'_> {
        ControllerStateRef {
            params: &self.params,
            references: self.references.state(),
            tension: self.tension.state(),
            out: &self.out,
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

    /// Takes over the tunable gains of `params` (task Eq. 35, joint Eq. 43-44, haptic Eq. 47):
    /// cheap, no block is rebuilt.
    pub fn retune(&mut self, params: &SharedParams) {
        self.params.task = params.task.clone();
        self.params.joint = params.joint.clone();
        self.params.haptic = params.haptic.clone();
        self.refresh_gains();
    }

    /// Copies the tunable gains of `self.params` into the blocks that hold their own copy.
    fn refresh_gains(&mut self) {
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
        // Every quadrotor's yaw reference is the payload's: its sine and cosine once.
        let mut yaw = (f64::NAN, (0.0, 1.0));
        for (cmd, (((c, quad), n), t_r)) in self.out.commands.iter_mut().zip(cables) {
            if c.uav.yaw.to_bits() != yaw.0.to_bits() {
                yaw = (c.uav.yaw, c.uav.yaw.sin_cos());
            }
            *cmd = self.joint.command_at_yaw(&c.uav, quad, n, *t_r, yaw.1);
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
