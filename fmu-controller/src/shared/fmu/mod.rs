//! `SharedController.fmu`: the shared controller as an FMI 2.0 Co-Simulation model.
//!
//! Inputs are the measured state and the operator's commands, outputs the quadrotor commands, the
//! haptic wrench and diagnostics; names, units and frames follow docs/interface.md
//! (`acts_interface::signals`). The actuator commands and the haptic wrench are direct feedthrough
//! of the measured state set at the same communication point (the references are states, advanced
//! in doStep); ModelStructure lists exactly the inputs each output reads. The variables are tables,
//! in value-reference order: modules `parameters`, then `signals` (inputs, commands), then
//! `diagnostics`.
//!
//! What is built when: the world file is read at instantiation and again only when the
//! `world` parameter changes; the blocks are built when a fixed parameter changed
//! ([`Model::rebuild`]); tunable gains are copied in ([`Model::retune`]). Until
//! fmi2ExitInitializationMode the outputs are those of the controller starting at the measured
//! pose ([`SharedController::restart`]). It can save, restore and serialize its state (module
//! `state`), so a master can roll the whole loop back after an fmi2Discard.

use std::path::Path;

use acts_interface::world::DEFAULT_WORLD;
use acts_interface::{Obstacle, World, M};
use fmi_export::table::Scalar;
use fmi_export::{
    Context, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Table, Variable,
};
use nalgebra::Vector3;

use super::controller::{Measured, Operator, SharedController};
use super::params::SharedParams;
use crate::model::rotation::rotation_from_quaternion;
use crate::reference::Reading;
use crate::tension::Solver;

mod diagnostics;
mod outputs;
mod parameters;
mod signals;
mod state;

/// The shared controller with its FMI inputs.
pub struct SharedControllerFmu {
    params: SharedParams,
    /// Tension solver as an FMI Integer: 0 active set, 1 Clarabel, 2 Clarabel reduced.
    solver_code: i32,
    measured: Measured,
    /// Raw (w, x, y, z) quaternions as set; normalised into `measured` before use.
    payload_q: [f64; 4],
    quad_q: Vec<[f64; 4]>,
    operator: Operator,
    /// The `world` parameter, resolved by [`World::resolve`] (default [`DEFAULT_WORLD`]).
    world: String,
    /// DIB reading of Eq. 32 as an FMI Integer: 0 box (as printed), 1 wrench-feasible LP.
    dib_reading: i32,
    /// Built among the obstacles of `built_world`, which it keeps.
    controller: SharedController,
    /// The world the controller's obstacles were read from.
    built_world: String,
    /// fmi2ExitInitializationMode is done: from here on the controller runs from its start.
    initialized: bool,
    /// The Real outputs by slot (`outputs::slot`), as of the last output computation.
    reals: Vec<f64>,
}

/// The obstacles named by the `world` parameter ([`World::resolve`]: the rule both FMUs share).
fn obstacles_of(world: &str, resources: Option<&Path>) -> Result<Vec<Obstacle>, String> {
    World::resolve(world, resources)
        .map(|s| s.obstacles)
        .map_err(|e| e.to_string())
}

fn solver_from(code: i32) -> Result<Solver, String> {
    match code {
        0 => Ok(Solver::ActiveSet),
        1 => Ok(Solver::Clarabel),
        2 => Ok(Solver::ClarabelReduced),
        _ => Err(format!("tension.solver = {code}: expected 0 (active set), 1 (Clarabel) or 2 (Clarabel reduced)")),
    }
}

/// The system at rest at the default world's start pose with the nominal formation: the inputs'
/// start values, so that the FMU run alone with constant inputs hovers clear of the obstacles.
fn nominal_measured(m: usize) -> Measured {
    let mut measured = Measured::at_rest(m);
    let start = World::default_world().map(|s| s.start).unwrap_or_default();
    let p = Vector3::from(start.position);
    measured.payload.p = p;
    let geometry = acts_interface::Geometry::nominal(m);
    for (quad, a) in measured
        .quads
        .iter_mut()
        .zip(geometry.anchors_in_payload_frame())
    {
        quad.a = p + Vector3::from(a);
    }
    measured
}

/// The reader of a [`place!`](fmi_export::place) path, for an output: where a value lives is
/// spelled one way whether it is written or only read (NaN, 0 or false where it is absent).
fn read<T: Scalar, G, S>(
    (get, _): (G, S),
) -> impl Fn(&SharedControllerFmu) -> T + Send + Sync + 'static
where
    G: for<'a> Fn(&'a SharedControllerFmu) -> Option<&'a T> + Send + Sync + 'static,
    S: for<'a> Fn(&'a mut SharedControllerFmu) -> Option<&'a mut T>,
{
    move |s| get(s).cloned().unwrap_or_else(T::missing)
}

impl SharedControllerFmu {
    /// Copies the raw quaternions into the measured rotations.
    fn sync_measured(&mut self) {
        self.measured.payload.r = rotation_from_quaternion(self.payload_q);
        for (quad, q) in self.measured.quads.iter_mut().zip(&self.quad_q) {
            quad.r = rotation_from_quaternion(*q);
        }
    }
}

impl Model for SharedControllerFmu {
    fn info() -> ModelInfo {
        let description = format!(
            "Shared controller of Masone & Stegagno (JIRS 2021) for {M} quadrotors: reference \
             generation, task-space control (Eq. 35), tension distribution (Eq. 38-42), joint-space \
             control (Eq. 43-44), haptic feedback (Eq. 47)"
        );
        let h = super::params::DEFAULT_SAMPLE_TIME;
        fmi_export::model_info!("SharedController", description, h)
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::new();
        parameters::physical(&mut t);
        parameters::tension(&mut t);
        parameters::shapers(&mut t);
        parameters::gains(&mut t);
        parameters::references(&mut t);
        signals::measured(&mut t);
        signals::operator(&mut t);
        signals::commands(&mut t);
        diagnostics::references(&mut t);
        diagnostics::closed_loop(&mut t);
        diagnostics::reference_chain(&mut t);
        t.into_vec()
    }

    fn new(ctx: &Context) -> Result<Self, String> {
        let params = SharedParams::nominal(M);
        let measured = nominal_measured(M);
        let obstacles = obstacles_of(DEFAULT_WORLD, ctx.resources)?;
        let mut controller = SharedController::new(params.clone(), &obstacles, 0.0, &measured)?;
        let operator = Operator::default();
        controller.evaluate(&measured, &operator);
        let mut fmu = SharedControllerFmu {
            params,
            solver_code: 0,
            measured,
            payload_q: [1.0, 0.0, 0.0, 0.0],
            quad_q: vec![[1.0, 0.0, 0.0, 0.0]; M],
            operator,
            world: DEFAULT_WORLD.to_string(),
            dib_reading: 0,
            controller,
            built_world: DEFAULT_WORLD.to_string(),
            initialized: false,
            reals: vec![f64::NAN; outputs::slot::REALS],
        };
        fmu.publish();
        Ok(fmu)
    }

    /// Builds the controller from the parameters as set, at the measured pose; reads the world
    /// only if it is not the one the running controller was built from. On error the running
    /// controller and the parameters stay as they were.
    fn rebuild(&mut self, ctx: &Context, t: f64) -> Result<(), String> {
        let mut params = self.params.clone();
        params.solver = solver_from(self.solver_code)?;
        params.dib.reading = Reading::from_code(self.dib_reading)?;
        self.sync_measured();
        let read;
        let obstacles = if self.world == self.built_world {
            self.controller.obstacles()
        } else {
            read = obstacles_of(&self.world, ctx.resources)?;
            &read
        };
        let controller = SharedController::new(params.clone(), obstacles, t, &self.measured)?;
        self.params = params;
        self.controller = controller;
        self.built_world.clone_from(&self.world);
        self.publish();
        Ok(())
    }

    fn retune(&mut self) -> Result<(), String> {
        self.controller.retune(&self.params);
        Ok(())
    }

    fn initialize(&mut self, _ctx: &Context, start_time: f64) -> Result<(), String> {
        self.sync_measured();
        self.controller.restart(start_time, &self.measured)?;
        self.initialized = true;
        self.update_outputs(start_time)
    }

    fn update_outputs(&mut self, t: f64) -> Result<(), String> {
        self.sync_measured();
        if !self.initialized {
            // Initialization Mode: the outputs of the controller that would start here and now.
            self.controller.restart(t, &self.measured)?;
        }
        self.controller.evaluate(&self.measured, &self.operator);
        self.publish();
        Ok(())
    }

    fn real_outputs(&self) -> &[f64] {
        &self.reals
    }

    fn do_step(&mut self, _ctx: &Context, t: f64, h: f64) -> Result<StepOutcome, String> {
        self.controller.step(t, h, &self.operator)?;
        self.sync_measured();
        self.controller.evaluate(&self.measured, &self.operator);
        self.publish();
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    /// 1 was the tagged, checksummed layout of before the export layer framed states.
    const STATE_FORMAT: u32 = 2;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        self.save(out)
    }

    fn load_state(&mut self, ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        self.load(ctx, input)?;
        self.publish();
        Ok(())
    }
}
