//! The FMU state of `SharedController.fmu` (canGetAndSetFMUstate, canSerializeFMUstate): every
//! parameter and input as set, the raw quaternions, and the controller's state (references,
//! tension memory with the ActiveSet warm start, cached outputs), as serde values the export
//! layer frames. Restoring rebuilds the blocks only when the saved parameters or world differ
//! from those the running controller was built from; otherwise they keep their solvers, so a
//! rollback in the same instance is exact for every solver. Into a fresh instance it is exact for
//! the ActiveSet tension solver and the box reading of the DIB; Clarabel (tension.solver 1, 2 or
//! dib.reading 1) equilibrates with its first problem, so there it agrees to its tolerances.

use fmi_export::{Context, StateReader, StateWriter};
use serde::{Deserialize, Serialize};

use super::{obstacles_of, SharedControllerFmu};
use crate::shared::controller::{
    ControllerState, ControllerStateRef, Measured, Operator, SharedController,
};
use crate::shared::params::SharedParams;

/// What is saved, borrowed from the running FMU; [`Saved`] is the owned twin it is read back as
/// (same fields, same order: a `&str` and a `String`, a slice and a `Vec` give the same bincode).
#[derive(Serialize)]
struct SavedRef<'a> {
    params: &'a SharedParams,
    solver_code: i32,
    dib_reading: i32,
    world: &'a str,
    built_world: &'a str,
    measured: &'a Measured,
    payload_q: [f64; 4],
    quad_q: &'a [[f64; 4]],
    operator: &'a Operator,
    initialized: bool,
    controller: ControllerStateRef<'a>,
}

#[derive(Deserialize)]
struct Saved {
    params: SharedParams,
    solver_code: i32,
    dib_reading: i32,
    world: String,
    /// World the controller was built from (the parameter may have changed since, before init).
    built_world: String,
    measured: Measured,
    payload_q: [f64; 4],
    quad_q: Vec<[f64; 4]>,
    operator: Operator,
    initialized: bool,
    controller: ControllerState,
}

impl SharedControllerFmu {
    pub(super) fn save(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&SavedRef {
            params: &self.params,
            solver_code: self.solver_code,
            dib_reading: self.dib_reading,
            world: &self.world,
            built_world: &self.built_world,
            measured: &self.measured,
            payload_q: self.payload_q,
            quad_q: &self.quad_q,
            operator: &self.operator,
            initialized: self.initialized,
            controller: self.controller.state(),
        })
    }

    pub(super) fn load(
        &mut self,
        ctx: &Context,
        input: &mut StateReader<'_>,
    ) -> Result<(), String> {
        let s: Saved = input.get()?;
        let m = self.quad_q.len();
        crate::state::check_len("quadrotor quaternions", s.quad_q.len(), m)?;
        crate::state::check_len("measured quadrotors", s.measured.quads.len(), m)?;
        let same = self.controller.params.same_structure(&s.controller.params)
            && self.built_world == s.built_world;
        if same {
            self.controller.set_state(s.controller)?;
        } else {
            // Built at rest at any pose and time: set_state overwrites all that evolves.
            let params = s.controller.params.clone();
            let mut controller = if self.built_world == s.built_world {
                SharedController::new(params, self.controller.obstacles(), 0.0, &s.measured)?
            } else {
                let obstacles = obstacles_of(&s.built_world, ctx.resources)?;
                SharedController::new(params, &obstacles, 0.0, &s.measured)?
            };
            controller.set_state(s.controller)?;
            self.controller = controller;
            self.built_world = s.built_world;
        }
        self.params = s.params;
        self.solver_code = s.solver_code;
        self.dib_reading = s.dib_reading;
        self.world = s.world;
        self.measured = s.measured;
        self.payload_q = s.payload_q;
        self.quad_q = s.quad_q;
        self.operator = s.operator;
        self.initialized = s.initialized;
        Ok(())
    }
}
