//! `PassivityLayer.fmu`: passive set-position modulation (the paper's ref. [27]) between the
//! controller's Eq. 47 command and the haptic device, as an FMI 2.0 Co-Simulation model.
//!
//! Time: at a communication point the layer reads the device position `haptic.q[k]` and the
//! command `haptic.tau_cmd[k]`, books the step that just ended and decides the force `haptic.tau`
//! the device holds over the next step. The force and the energy book are functions of those inputs
//! at the same instant (they feed through): a master must pass the layer's outputs to the device at
//! the same communication point, as a Gauss-Seidel master ordered by the declared dependencies does
//! (`cosim`). Under a Jacobi master (libcosim) the device gets the force one step late, and the
//! exact bound of the module docs no longer holds. doStep(t, h) commits the decision taken at `t`
//! and records `h`, the length over which the force is held.
//!
//! The mode is an input, the device's (the person switches it): the rendered force leaves as the
//! matching part of `haptic.tau[1..6]` (1-3 in mode 0, 4-6 in mode 1, the rest 0), which the
//! device takes in the same mode.
//!
//! FMU state: parameters, mode, inputs and the layer's state as serde values; a restore checks the
//! parameters and the mode before it changes anything.

use fmi_export::table::{indexed, Table};
use fmi_export::{
    place, Context, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Variable,
};
use nalgebra::{Vector3, Vector6};
use serde::{Deserialize, Serialize};

use acts_interface::signals::haptic_force;

use super::{Decision, PassivityParams, Pspm};
use crate::haptic_device::Mode;

/// The model, as the tables name it.
type Fmu = PassivityLayerFmu;

/// Input names: the device position and the command.
fn position(k: usize) -> String {
    indexed("haptic.q[#]", &[k])
}
fn command(k: usize) -> String {
    indexed("haptic.tau_cmd[#]", &[k])
}

/// The inputs at the current communication point.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LayerInputs {
    /// Device position `q` (m), `F_HD`.
    pub q: Vector3<f64>,
    /// Eq. 47's `tau_HD`: force (N) then torque (N.m), as the controller outputs it.
    pub tau_cmd: Vector6<f64>,
}

/// The passivity layer of Section 4.4 as an FMU.
#[derive(Debug)]
pub struct PassivityLayerFmu {
    params: PassivityParams,
    mode: i32,
    inputs: LayerInputs,
    state: Pspm,
    /// The decision at the current inputs (outputs read it); recomputed before every get.
    pending: Decision,
}

/// Component `k` (0-based) of a 3-vector; NaN past the end, as an absent place reads.
fn at(v: &Vector3<f64>, k: usize) -> f64 {
    v.get(k).copied().unwrap_or(f64::NAN)
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.fixed("E_0", "J", "initial energy reservoir E_0 (the most the layer alone can give the device: 10 mJ, the 45 g stylus at 0.67 m/s)", place!(s.params.e_0)).min(0.0);
    t.fixed("E_max", "J", "reservoir cap E_max >= E_0 (harvest beyond it is discarded)", place!(s.params.e_max)).min(0.0);
    t.fixed("K", "N/m", "PSPM virtual spring stiffness (Phantom Omni: about 1 N/mm); rendered as min(K, 2 alpha b / T)", place!(s.params.k)).min(0.0);
    t.fixed("b", "N.s/m", "the device's viscous damping the layer harvests from (HapticDevice D); not more than the device's", place!(s.params.b)).min(0.0);
    t.fixed("alpha", "1", "fraction of the damping's dissipation harvested, in [0, 1]", place!(s.params.alpha)).min(0.0).max(1.0);
    t.fixed("T", "s", "sample time: the longest communication step the exact energy bound holds for", place!(s.params.t_s)).min(0.0);
    t.fixed("tau_peak", "N", "peak force per axis; the command is limited to it first (Phantom Omni: 3.3 N)", place!(s.params.tau_peak)).min(0.0);
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(position(k), "m", "haptic device tip position q, F_HD", place!(s.inputs.q[k])); }
    for k in 0..3 { t.input(command(k), "N", "Eq. 47 command tau_HD, force, F_HD (rendered in mode 0)", place!(s.inputs.tau_cmd[k])); }
    for k in 3..6 { t.input(command(k), "N.m", "Eq. 47 command tau_HD, torque (rendered in mode 1 on device axis k-3)", place!(s.inputs.tau_cmd[k])); }
    t.input("mode", "", "which part of Eq. 47 is rendered, as the device's mode (the person switches it): 0 = tau_HD[1..3] (translation), 1 = tau_HD[4..6] (rotation, 1 N per N.m); another value is refused at the step", place!(s.mode));
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    let all: Vec<String> = (0..3).map(position).chain((0..6).map(command)).chain(["mode".to_string()]).collect();
    let q: Vec<String> = (0..3).map(position).collect();
    for k in 0..3 { t.output(haptic_force(k), "N", "force for the device to render in mode 0, held over the step: the command, scaled down when the reservoir is short, F_HD (0 in mode 1)", &all, move |s: &Fmu| if s.mode == 0 { at(&s.pending.tau, k) } else { 0.0 }); }
    for k in 3..6 { t.output(haptic_force(k), "N.m", "the same in mode 1, on device axis k-3, 1 N per N.m (0 in mode 0)", &all, move |s: &Fmu| if s.mode == 1 { at(&s.pending.tau, k - 3) } else { 0.0 }); }
    t.output("passivity.energy", "J", "energy reservoir E after this sample's set-position jump", &all, |s: &Fmu| s.pending.reservoir);
    t.output("passivity.energy_spring", "J", "energy stored in the virtual spring |tau|^2 / (2 K_eff)", &all, |s: &Fmu| s.pending.spring);
    t.output("passivity.energy_out", "J", "energy delivered to the device so far, sum tau . dq (never above E_0 + energy_in)", &q, |s: &Fmu| s.pending.energy_out);
    t.output("passivity.energy_in", "J", "energy harvested from the device's damping so far, sum alpha b |dq|^2 / h", &q, |s: &Fmu| s.pending.energy_in);
    t.output("passivity.energy_discarded", "J", "harvest thrown away at the cap E_max so far", &q, |s: &Fmu| s.pending.discarded);
    t.output("passivity.modulated", "", "whether the reservoir scaled this sample's command down (or it was not finite)", &all, |s: &Fmu| s.pending.modulated);
    t.output("passivity.clamped", "", "whether the peak force limited an axis of this sample's command", &all, |s: &Fmu| s.pending.clamped);
}

impl PassivityLayerFmu {
    /// The three components of the command rendered in the current mode (an invalid mode,
    /// refused when set, renders nothing).
    fn selected(&self) -> Vector3<f64> {
        let c = &self.inputs.tau_cmd;
        match self.mode {
            0 => Vector3::new(c.x, c.y, c.z),
            1 => Vector3::new(c.w, c.a, c.b),
            _ => Vector3::zeros(),
        }
    }

    fn refresh(&mut self) {
        self.pending = self
            .state
            .decide(&self.params, &self.inputs.q, &self.selected());
    }

    fn restart(&mut self) -> Result<(), String> {
        self.params.validate()?;
        self.state = Pspm::new(&self.params);
        self.refresh();
        Ok(())
    }
}

impl Model for PassivityLayerFmu {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "PassivityLayer",
            "Passive set-position modulation (Lee and Huang 2010, ref. [27] of Masone & Stegagno, \
             JIRS 2021, Section 4.4) between the Eq. 47 haptic command and the haptic device: the \
             energy the device receives never exceeds the initial budget plus what its damping \
             dissipated",
            0.002
        )
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::new();
        parameters(&mut t);
        inputs(&mut t);
        outputs(&mut t);
        t.into_vec()
    }

    fn new(_ctx: &Context) -> Result<Self, String> {
        let params = PassivityParams::default();
        let state = Pspm::new(&params);
        let inputs = LayerInputs::default();
        let pending = state.decide(&params, &inputs.q, &Vector3::zeros());
        Ok(PassivityLayerFmu {
            params,
            mode: 0,
            inputs,
            state,
            pending,
        })
    }

    /// A full reservoir and nothing rendered yet, from the parameters as set.
    fn rebuild(&mut self, _ctx: &Context, _t: f64) -> Result<(), String> {
        self.restart()
    }

    fn initialize(&mut self, _ctx: &Context, _start_time: f64) -> Result<(), String> {
        self.restart()
    }

    fn update_outputs(&mut self, _t: f64) -> Result<(), String> {
        self.refresh();
        Ok(())
    }

    /// Commits the decision at `t` (the force held over `[t, t + h)`); the outputs then show the
    /// decision at `t + h` for the inputs as they are until the importer sets new ones.
    fn do_step(&mut self, _ctx: &Context, _t: f64, h: f64) -> Result<StepOutcome, String> {
        Mode::from_index(self.mode)?;
        if !self.inputs.q.iter().all(|x| x.is_finite()) {
            return Err(format!(
                "passivity layer: device position {:?} m is not finite",
                self.inputs.q
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("passivity layer: step h = {h} s must be > 0"));
        }
        self.refresh();
        self.state.commit(&self.pending, h);
        self.refresh();
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&(&self.params, &self.mode, &self.inputs, &self.state))
    }

    /// Nothing changes unless the parameters and the mode read are acceptable.
    fn load_state(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let (params, mode, inputs, state): (PassivityParams, i32, LayerInputs, Pspm) =
            input.get()?;
        params.validate()?;
        Mode::from_index(mode)?;
        let mut restored = PassivityLayerFmu {
            params,
            mode,
            inputs,
            state,
            pending: self.pending,
        };
        restored.refresh();
        *self = restored;
        Ok(())
    }
}
