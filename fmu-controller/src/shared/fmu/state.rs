//! The FMU state of `SharedController.fmu` (canGetAndSetFMUstate, canSerializeFMUstate): every
//! parameter and input as set, the raw quaternions, and the controller's [`ControllerState`]
//! (references, tension memory with the ActiveSet warm start, cached outputs), packed by
//! [`crate::state`]. Restoring rebuilds the blocks only when the saved parameters or scenario differ
//! from those the running controller was built from; otherwise they keep their solvers, so a
//! rollback in the same instance is exact for every solver. Into a fresh instance it is exact for
//! the ActiveSet tension solver and the box reading of the DIB; Clarabel (tension.solver 1, 2 or
//! dib.reading 1) equilibrates with its first problem, so there it agrees to its tolerances.

use serde::{Deserialize, Serialize};

use super::SharedControllerFmu;
use crate::shared::controller::{ControllerState, Measured, Operator, SharedController};
use crate::shared::params::SharedParams;

/// Tag of the model's part of the state; bump the version when [`Saved`] changes.
const TAG: &[u8; 16] = b"SharedCtrl\0st001";

#[derive(Serialize, Deserialize)]
struct Saved {
    params: SharedParams,
    solver_code: i32,
    dib_reading: i32,
    scenario: String,
    /// Scenario the controller was built from (the parameter may have changed since, before init).
    built_scenario: String,
    measured: Measured,
    payload_q: [f64; 4],
    quad_q: Vec<[f64; 4]>,
    operator: Operator,
    initialized: bool,
    controller: ControllerState,
}

impl SharedControllerFmu {
    pub(super) fn save(&self, out: &mut Vec<u8>) -> Result<(), String> {
        let saved = Saved {
            params: self.params.clone(),
            solver_code: self.solver_code,
            dib_reading: self.dib_reading,
            scenario: self.scenario.clone(),
            built_scenario: self.built_scenario.clone(),
            measured: self.measured.clone(),
            payload_q: self.payload_q,
            quad_q: self.quad_q.clone(),
            operator: self.operator.clone(),
            initialized: self.initialized,
            controller: self.controller.state(),
        };
        crate::state::encode(TAG, &saved, out)
    }

    pub(super) fn load(&mut self, bytes: &[u8]) -> Result<(), String> {
        let s: Saved = crate::state::decode(TAG, bytes)?;
        let m = self.quad_q.len();
        crate::state::check_len("quadrotor quaternions", s.quad_q.len(), m)?;
        crate::state::check_len("measured quadrotors", s.measured.quads.len(), m)?;
        let same = self.controller.params.same_structure(&s.controller.params)
            && self.built_scenario == s.built_scenario;
        if !same {
            // Built at rest at any pose and time: set_state overwrites all that evolves.
            let obstacles = super::obstacles_of(&s.built_scenario, self.resources.as_deref())?;
            let params = s.controller.params.clone();
            self.controller = SharedController::new(params, &obstacles, 0.0, &s.measured)?;
            self.built_scenario = s.built_scenario;
        }
        self.controller.set_state(s.controller)?;
        self.params = s.params;
        self.solver_code = s.solver_code;
        self.dib_reading = s.dib_reading;
        self.scenario = s.scenario;
        self.measured = s.measured;
        self.payload_q = s.payload_q;
        self.quad_q = s.quad_q;
        self.operator = s.operator;
        self.initialized = s.initialized;
        Ok(())
    }
}
