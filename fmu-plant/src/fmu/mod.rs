//! CablePlant.fmu: the plant as an FMI 2.0 Co-Simulation model (its variables: `variables.rs`).
//!
//! Parameters are fixed: the export layer calls [`Model::rebuild`] once after any of them changed
//! before fmi2ExitInitializationMode (so outputs read in Initialization Mode already show the
//! initial state), and never after. Outputs at t + h depend on the state only (no direct
//! feedthrough): they are computed when the world is built and after every step, so
//! `update_outputs` has nothing to do. Noise is drawn once per communication point from the seeded
//! stream, so reading outputs twice gives the same values and a run is reproducible bit for bit.

mod broad_phase;
mod variables;

use std::path::Path;

use acts_interface::M;
use fmi_export::{Context, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Variable};

use crate::config::PlantConfig;
use crate::outputs::{Noise, Outputs};
use crate::params::Params;
use crate::physics::{Inputs, Plant, WorldState};
use crate::sensors::Gaussian;

pub struct CablePlantFmu {
    params: Params,
    /// Held over the next communication step.
    inputs: Inputs,
    plant: Plant,
    /// The measurement noise stream, and its sample held since the last communication point.
    rng: Gaussian,
    noise: Noise,
    out: Outputs,
}

/// What a saved FMU state holds, in this order. The pipeline and the clearance's cache are
/// scratch, rebuilt on restore.
type Snapshot = (Params, Inputs, PlantConfig, WorldState, Gaussian, Noise);

/// The world of `params`, its noise stream seeded afresh with the first sample drawn, and the
/// outputs at the start (a fresh clearance: it caches the obstacle boxes of one world).
fn build(
    params: &Params,
    resources: Option<&Path>,
) -> Result<(Plant, Gaussian, Noise, Outputs), String> {
    let cfg = params.config(resources)?;
    let mut rng = Gaussian::new(cfg.seed);
    let noise = Noise::sample(&mut rng, &cfg.noise);
    let plant = Plant::new(cfg)?;
    let mut out = Outputs::default();
    out.update(&plant, &noise)?;
    Ok((plant, rng, noise, out))
}

impl CablePlantFmu {
    /// A plant of these parameters, outside any FMI importer (tests, benchmarks): world files
    /// are absolute paths or the shipped ones (embedded copies).
    pub fn standalone(params: Params) -> Result<Self, String> {
        Self::with_resources(params, None)
    }

    /// A plant of these parameters whose world files resolve inside `resources`.
    fn with_resources(params: Params, resources: Option<&Path>) -> Result<Self, String> {
        let (plant, rng, noise, out) = build(&params, resources)?;
        Ok(CablePlantFmu {
            params,
            inputs: crate::hover::equilibrium_inputs(&plant),
            plant,
            rng,
            noise,
            out,
        })
    }

    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    pub fn outputs(&self) -> &Outputs {
        &self.out
    }

    pub fn inputs_mut(&mut self) -> &mut Inputs {
        &mut self.inputs
    }

    /// One communication step of the plant, then fresh noise and outputs at t + h.
    pub fn advance(&mut self, h: f64) -> Result<(), String> {
        self.plant.step(&self.inputs, h)?;
        let p = self.plant.payload().map(|b| b.translation());
        if !p.is_some_and(|p| p.is_finite()) {
            return Err("the plant diverged (non-finite payload position)".into());
        }
        self.noise = Noise::sample(&mut self.rng, &self.plant.cfg.noise);
        self.out.update(&self.plant, &self.noise)
    }
}

impl Model for CablePlantFmu {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "CablePlant",
            format!(
                "Rigid-body plant (rapier, f64) of the aerial cable transportation system of \
                 Masone & Stegagno (JIRS 2021): box payload, {M} quadrotors, rope cables, obstacles"
            ),
            0.002
        )
    }

    fn variables() -> Vec<Variable<Self>> {
        variables::all()
    }

    fn new(ctx: &Context) -> Result<Self, String> {
        // The default world comes from the FMU's own resources, as any other would.
        CablePlantFmu::with_resources(Params::default(), ctx.resources)
    }

    /// The world, the noise stream and the outputs anew from the parameters; the inputs stay.
    fn rebuild(&mut self, ctx: &Context, _t: f64) -> Result<(), String> {
        (self.plant, self.rng, self.noise, self.out) = build(&self.params, ctx.resources)?;
        Ok(())
    }

    fn real_outputs(&self) -> &[f64] {
        &self.out.reals
    }

    fn do_step(&mut self, _ctx: &Context, _t: f64, h: f64) -> Result<StepOutcome, String> {
        // No Discard: a failed step has already moved the world, a retry could not start from t.
        self.advance(h)?;
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;
    // 2: the cable model in the parameters and the configuration. 3: the obstacles as bincode
    // values, not JSON text.
    const STATE_FORMAT: u32 = 3;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&(
            &self.params,
            &self.inputs,
            &self.plant.cfg,
            &self.plant.state,
            &self.rng,
            &self.noise,
        ))
    }

    fn load_state(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let (params, inputs, cfg, state, rng, noise): Snapshot = input.get()?;
        input.at_end()?;
        broad_phase::check(&state.sets.broad_phase)?;
        let plant = Plant::with_state(cfg, state);
        let mut out = Outputs::default();
        out.update(&plant, &noise)?;
        *self = CablePlantFmu {
            params,
            inputs,
            plant,
            rng,
            noise,
            out,
        };
        Ok(())
    }
}
