//! CablePlant.fmu: the plant as an FMI 2.0 Co-Simulation model (variables in [`crate::variables`]).
//!
//! Parameters are fixed: the world is rebuilt from them whenever one changes before
//! fmi2ExitInitializationMode (so outputs read in Initialization Mode already show the initial
//! state), and never after. Outputs at t + h depend on the state only (no direct feedthrough).
//! Noise is drawn once per communication point from the seeded stream, so reading outputs twice
//! gives the same values and a run is reproducible bit for bit.

use std::path::PathBuf;

use fmi_export::{Context, Model, ModelInfo, StepOutcome, Variable};

use crate::clearance::Clearance;
use crate::config::PlantConfig;
use crate::outputs::{Noise, Outputs};
use crate::params::Params;
use crate::physics::{Inputs, Plant, WorldState};
use crate::sensors::Gaussian;

pub struct CablePlantFmu {
    pub(crate) params: Params,
    /// A parameter changed since the world was built.
    pub(crate) dirty: bool,
    resources: Option<PathBuf>,
    pub(crate) inputs: Inputs,
    plant: Plant,
    rng: Gaussian,
    noise: Noise,
    pub(crate) out: Outputs,
}

impl CablePlantFmu {
    /// A plant of these parameters, outside any FMI importer (tests, benchmarks): scenario files
    /// are absolute paths or the shipped ones (embedded copies).
    pub fn standalone(params: Params) -> Result<Self, String> {
        Self::with_resources(params, None)
    }

    /// A plant of these parameters whose scenario files resolve inside `resources`.
    fn with_resources(params: Params, resources: Option<PathBuf>) -> Result<Self, String> {
        let cfg = params.config(resources.as_deref())?;
        let mut s = CablePlantFmu {
            params,
            dirty: false,
            resources,
            inputs: Inputs::zero(acts_interface::M),
            plant: Plant::new(cfg.clone())?,
            rng: Gaussian::new(cfg.seed),
            noise: Noise::default(),
            out: Outputs::default(),
        };
        s.rebuild()?;
        Ok(s)
    }

    fn rebuild(&mut self) -> Result<(), String> {
        let cfg = self.params.config(self.resources.as_deref())?;
        self.rng = Gaussian::new(cfg.seed);
        self.noise = Noise::sample(&mut self.rng, &cfg.noise);
        self.plant = Plant::new(cfg)?;
        // The clearance caches obstacle boxes: new world, new cache.
        self.out.clearance = Clearance::new(acts_interface::M);
        self.dirty = false;
        self.out.update(&self.plant, &self.noise)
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

type Snapshot = (Params, Inputs, PlantConfig, WorldState, Gaussian, Noise);

impl Model for CablePlantFmu {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "CablePlant".into(),
            model_identifier: "CablePlant".into(),
            description: format!(
                "Rigid-body plant (rapier, f64) of the aerial cable transportation system of \
                 Masone & Stegagno (JIRS 2021): box payload, {} quadrotors, rope cables, obstacles",
                acts_interface::M
            ),
            default_start_time: 0.0,
            default_stop_time: 10.0,
            default_step_size: 0.002,
            variable_step: true,
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        crate::variables::all()
    }

    fn new(ctx: &Context) -> Result<Self, String> {
        // The default scenario comes from the FMU's own resources, as any other would.
        CablePlantFmu::with_resources(
            Params::default(),
            ctx.resources.map(std::path::Path::to_path_buf),
        )
    }

    fn initialize(&mut self, _ctx: &Context, _start_time: f64) -> Result<(), String> {
        if self.dirty {
            self.rebuild()?;
        }
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64) -> Result<(), String> {
        if self.dirty {
            self.rebuild()?;
        }
        Ok(())
    }

    fn do_step(&mut self, _ctx: &Context, _t: f64, h: f64) -> Result<StepOutcome, String> {
        // No Discard: a failed step has already moved the world, a retry could not start from t.
        self.advance(h)?;
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    fn save_state(&self, out: &mut Vec<u8>) -> Result<(), String> {
        let snapshot = (
            &self.params,
            &self.inputs,
            &self.plant.cfg,
            &self.plant.state,
            &self.rng,
            &self.noise,
        );
        bincode::serialize_into(out, &snapshot).map_err(|e| format!("saving the plant: {e}"))
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let (params, inputs, cfg, state, rng, noise): Snapshot =
            bincode::deserialize(bytes).map_err(|e| format!("restoring the plant: {e}"))?;
        self.params = params;
        self.inputs = inputs;
        self.plant = Plant::with_state(cfg, state);
        self.out.clearance = Clearance::new(acts_interface::M);
        self.rng = rng;
        self.noise = noise;
        self.dirty = false;
        self.out.update(&self.plant, &self.noise)
    }
}
