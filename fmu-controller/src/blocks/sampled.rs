//! The blocks of Fig. 5 with memory (shapers, integrators, derivative filters) as FMUs: each runs
//! its component on the controller's sample grid s_k = t_0 + k T, as `SharedController` runs the
//! same component inside its reference chain.
//!
//! At a communication point the outputs are those of the next sample, s_k >= t: computed from the
//! block's memory and the inputs set there, without advancing ([`SampledBlock::preview`]); where
//! the component's sample does not read its input at k (the shapers, the integrators) the outputs
//! declare no input. doStep(t, h) computes every sample with t <= s_k < t + h from the inputs set
//! at t, each becoming the memory ([`SampledBlock::commit`]), then previews the next one. With
//! h = T (the closed loop's step) a block computes exactly one sample per step, so a chain of
//! blocks wired output to input computes sample k at the communication point t_k in the master's
//! Gauss-Seidel order and commits it in the step from t_k, as the monolith's chain does.
//!
//! Start: until fmi2ExitInitializationMode a block is at rest at its start, rebuilt from the
//! parameters and its start inputs (the measured payload pose, for the blocks `SharedController`
//! starts there) whenever its outputs are computed ([`SampledBlock::restart`]), so that a master's
//! initialization fixed point carries the plant's start into the references; from then on the start
//! inputs are not read. ModelStructure's InitialUnknowns declare no dependencies (every input, in
//! FMI 2.0), its Outputs what a step reads.

use fmi_export::{
    Context, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Table, Variable,
};

/// A step longer than this many samples is refused rather than run for minutes.
const MAX_SAMPLES_PER_STEP: f64 = 1e8;

/// A block with memory on a sample grid: parameters, inputs, the component and its outputs.
pub trait SampledBlock: Send + Sized + 'static {
    /// Name, description and default step of the FMU.
    fn info() -> ModelInfo;
    /// Appends the block's variables (parameters, inputs, outputs with their exact dependencies).
    fn variables(t: &mut Table<SampledFmu<Self>>);
    /// The block at its start values: the nominal system of docs/interface.md.
    fn nominal(ctx: &Context) -> Result<Self, String>;
    /// The sample time T (s).
    fn sample_time(&self) -> f64;
    /// Reads what the fixed parameters name (files), then [`SampledBlock::restart`].
    fn rebuild(&mut self, ctx: &Context) -> Result<(), String> {
        let _ = ctx;
        self.restart()
    }
    /// Builds the component at rest at its start from the parameters and start inputs as set,
    /// refusing those it cannot run with.
    fn restart(&mut self) -> Result<(), String>;
    /// The outputs of the next sample from the memory and the inputs; the memory is unchanged.
    /// No allocation.
    fn preview(&mut self);
    /// The sample last previewed becomes the memory. No allocation.
    fn commit(&mut self);
    /// Writes the parameters, inputs and memory.
    fn save(&self, out: &mut StateWriter<'_>) -> Result<(), String>;
    /// Reads what [`SampledBlock::save`] wrote; nothing changes unless all of it is accepted.
    fn load(&mut self, ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String>;
}

/// A [`SampledBlock`] as an FMU (see the module documentation).
pub struct SampledFmu<B> {
    pub block: B,
    /// Time of sample 0 (s).
    t_0: f64,
    /// Samples committed so far.
    done: u64,
    /// fmi2ExitInitializationMode is done: the start is final.
    initialized: bool,
}

impl<B: SampledBlock> SampledFmu<B> {
    /// s_k (s).
    fn sample_time(&self, k: u64) -> f64 {
        self.t_0 + k as f64 * self.block.sample_time()
    }
}

impl<B: SampledBlock> Model for SampledFmu<B> {
    fn info() -> ModelInfo {
        B::info()
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::new();
        B::variables(&mut t);
        t.into_vec()
    }

    fn new(ctx: &Context) -> Result<Self, String> {
        let mut block = B::nominal(ctx)?;
        block.rebuild(ctx)?;
        block.preview();
        Ok(SampledFmu {
            block,
            t_0: 0.0,
            done: 0,
            initialized: false,
        })
    }

    fn rebuild(&mut self, ctx: &Context, _t: f64) -> Result<(), String> {
        self.block.rebuild(ctx)?;
        self.done = 0;
        self.block.preview();
        Ok(())
    }

    /// The block starts at rest here, at its start as the inputs now give it.
    fn initialize(&mut self, _ctx: &Context, start_time: f64) -> Result<(), String> {
        self.block.restart()?;
        (self.t_0, self.done, self.initialized) = (start_time, 0, true);
        self.block.preview();
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64) -> Result<(), String> {
        if !self.initialized {
            self.block.restart()?;
        }
        self.block.preview();
        Ok(())
    }

    fn do_step(&mut self, _ctx: &Context, t: f64, h: f64) -> Result<StepOutcome, String> {
        let (end, t_s) = (t + h, self.block.sample_time());
        // Samples within T*1e-9 of t + h belong to the next step (they see its inputs).
        let tol = 1e-9 * t_s;
        if (end - self.sample_time(self.done)) / t_s > MAX_SAMPLES_PER_STEP {
            return Err(format!(
                "step h = {h} s needs more than {MAX_SAMPLES_PER_STEP} samples of T = {t_s} s"
            ));
        }
        while self.sample_time(self.done) < end - tol {
            self.block.preview();
            self.block.commit();
            self.done += 1;
        }
        self.block.preview();
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&(self.t_0, self.done, self.initialized))?;
        self.block.save(out)
    }

    fn load_state(&mut self, ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let (t_0, done, initialized): (f64, u64, bool) = input.get()?;
        self.block.load(ctx, input)?;
        (self.t_0, self.done, self.initialized) = (t_0, done, initialized);
        self.block.preview();
        Ok(())
    }
}
