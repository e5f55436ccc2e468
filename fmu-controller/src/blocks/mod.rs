//! The blocks of the paper's Fig. 5 as FMI 2.0 Co-Simulation models of their own, each a thin
//! model over the Rust component [`crate::shared::SharedController`] calls, so that a block FMU and
//! the monolith compute the same numbers from the same inputs:
//!
//! - [`haptic_feedback`]: `HapticFeedback.fmu`, Eq. 47 ([`crate::haptic::HapticController`]);
//! - [`quadrotor_controller`]: `QuadrotorController.fmu`, Eq. 43-44 for one quadrotor
//!   ([`crate::control::JointSpaceController`]);
//! - [`task_space_controller`]: `TaskSpaceController.fmu`, Eq. 35
//!   ([`crate::control::TaskSpaceController`]);
//! - [`anchor_references`]: `AnchorReferences.fmu`, Eq. 2, 4, 5 for all m cables
//!   ([`crate::reference::anchors_into`]);
//! - [`dynamic_input_boundary`]: `DynamicInputBoundary.fmu`, Eq. 31-34, both readings of Eq. 32
//!   ([`crate::reference::Dib::filter`]);
//! - [`human_inputs`]: `HumanInputs.fmu`, Sec. 4.1.1 ([`crate::inputs::HumanCommand::to_inputs`]);
//! - [`measured_configuration`]: `MeasuredConfiguration.fmu`, Eq. 1 and 21 (the measured cable
//!   directions and wrench matrix `SharedController::evaluate` computes first);
//! - [`payload_trajectory`]: `PayloadTrajectory.fmu`, Sec. 4.2.3 and App. A
//!   ([`crate::reference::PayloadTrajectory`]);
//! - [`internal_motion`]: `InternalMotion.fmu`, Eq. 29-30 with the elevation shaper of Eq. 49
//!   ([`crate::reference::InternalMotionGenerator`]);
//! - [`obstacle_avoidance`]: `ObstacleAvoidance.fmu`, Eq. 27-28
//!   ([`crate::inputs::ObstacleAvoidance`]).
//!
//! The static blocks (no memory: every output is a function of the parameters and of the inputs
//! at the same instant) share one model, [`StaticFmu`], and state only what differs: their
//! variables and their evaluation ([`StaticBlock`]). The blocks with memory share
//! [`sampled::SampledFmu`]: the controller's sample grid, one sample per step at h = T.

use fmi_export::{
    Context, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Table, Variable,
};
use serde::de::DeserializeOwned;
use serde::Serialize;

pub mod anchor_references;
pub mod dynamic_input_boundary;
pub mod haptic_feedback;
pub mod human_inputs;
pub mod internal_motion;
pub mod measured_configuration;
pub mod obstacle_avoidance;
pub mod payload_trajectory;
pub mod quadrotor_controller;
pub mod sampled;
pub mod task_space_controller;

/// A block without memory: parameters, inputs and outputs in one serde value (its FMU state).
pub trait StaticBlock: Serialize + DeserializeOwned + Send + 'static {
    /// Name, description and default step of the FMU.
    fn info() -> ModelInfo;
    /// Appends the block's variables (parameters, inputs, outputs with their exact dependencies).
    fn variables(t: &mut Table<StaticFmu<Self>>);
    /// The block at its start values: the nominal system of docs/interface.md.
    fn nominal() -> Self;
    /// Refuses parameters the block's equation cannot be evaluated with.
    fn check(&self) -> Result<(), String>;
    /// Builds what the block derives from its fixed parameters (solvers, work space): at
    /// instantiation, after a fixed parameter changed and after a restore.
    fn rebuild(&mut self) -> Result<(), String> {
        Ok(())
    }
    /// Recomputes every output from the parameters and inputs. No allocation.
    fn evaluate(&mut self);
}

/// A [`StaticBlock`] as an FMU: outputs recomputed whenever the importer reads after a set
/// (direct feedthrough) and in every doStep with the inputs held, so any h > 0 works; the FMU
/// state is the block itself.
pub struct StaticFmu<B> {
    pub block: B,
}

impl<B: StaticBlock> Model for StaticFmu<B> {
    fn info() -> ModelInfo {
        B::info()
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::new();
        B::variables(&mut t);
        t.into_vec()
    }

    fn new(_ctx: &Context) -> Result<Self, String> {
        let mut block = B::nominal();
        block.rebuild()?;
        block.evaluate();
        Ok(StaticFmu { block })
    }

    fn rebuild(&mut self, _ctx: &Context, _t: f64) -> Result<(), String> {
        self.block.rebuild()
    }

    fn initialize(&mut self, _ctx: &Context, _start_time: f64) -> Result<(), String> {
        self.block.check()?;
        self.block.evaluate();
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64) -> Result<(), String> {
        self.block.evaluate();
        Ok(())
    }

    fn do_step(&mut self, _ctx: &Context, _t: f64, _h: f64) -> Result<StepOutcome, String> {
        // The inputs are held over the step: the outputs at t + h are those of the inputs at t.
        self.block.evaluate();
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&self.block)
    }

    fn load_state(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let mut block: B = input.get()?;
        block.check()?;
        block.rebuild()?;
        self.block = block;
        Ok(())
    }
}

/// Names of the components of a 3-vector, for descriptions.
const AXES: [&str; 3] = ["x", "y", "z"];

/// The axis name of component k of a 3- or 6-vector (x, y, z, x, y, z).
pub(crate) fn axis(k: usize) -> &'static str {
    AXES.get(k % 3).copied().unwrap_or("?")
}

/// The unit of component k of a twist: linear (`linear`), then angular (`angular`).
pub(crate) fn split_unit(k: usize, linear: &'static str, angular: &'static str) -> &'static str {
    if k < 3 {
        linear
    } else {
        angular
    }
}
