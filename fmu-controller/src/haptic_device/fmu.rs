//! `HapticDevice.fmu`: the Phantom Omni of Section 5 as an FMI 2.0 Co-Simulation model: Eq. 45 on
//! the three actuated axes under the operator's hand force and the rendered feedback of Eq. 47,
//! Eq. 46 and the two buttons giving the operator's commands the controller reads.
//!
//! Time: doStep(t, h) integrates Eq. 45 over `h` with the inputs set at `t` held (sub-stepped at
//! `dt_max`), so `q`, `q_dot` and the Eq. 46 commands do not feed through from any input. The
//! button rate and the rendered force are functions of the inputs at the same instant: they do.
//!
//! The mode is an input (the person switches it, Section 5): the three axes command translation
//! (mode 0) or rotation (mode 1), and the device renders the matching part of Eq. 47 and reports
//! its velocity as the matching part of Eq. 47's `q_dot`.
//!
//! FMU state: parameters, scaling, inputs and the device state as serde values; a restore checks
//! the parameters before it changes anything.

use acts_interface::signals::{
    haptic_force, haptic_q_dot, hmn_rpy_rate, hmn_velocity, HMN_ELEVATION_RATE,
};
use fmi_export::table::{indexed, Table, NO_INPUTS};
use fmi_export::{
    place, Context, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Variable,
};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::{advance, rendered_force, DeviceParams, DeviceState, Mode, Scaling};

/// The model, as the tables name it.
type Fmu = HapticDeviceFmu;

const BUTTON_UP: &str = "button.up";
const BUTTON_DOWN: &str = "button.down";

/// The inputs, held over a step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DeviceInputs {
    /// The operator's hand force on the stylus `f_HD` (N), `F_HD`.
    pub f_hand: Vector3<f64>,
    /// The controller's feedback command `tau_HD` of Eq. 47, translational part (N), `F_HD`.
    pub tau_cmd: Vector3<f64>,
    /// Its rotational part (N.m), rendered on the same three axes in rotation mode.
    pub tau_cmd_rot: Vector3<f64>,
    /// Stylus buttons.
    pub up: bool,
    pub down: bool,
}

/// The haptic device of Section 4.4 / 5 as an FMU.
#[derive(Debug)]
pub struct HapticDeviceFmu {
    params: DeviceParams,
    scaling: Scaling,
    inputs: DeviceInputs,
    state: DeviceState,
}

/// Component `k` (0-based) of a 3-vector; NaN past the end, as an absent place reads.
fn at(v: &Vector3<f64>, k: usize) -> f64 {
    v.get(k).copied().unwrap_or(f64::NAN)
}

/// Eq. 45's parameters (fixed: changing one restarts the device at rest at `q_0`).
// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn device_parameters(t: &mut Table<Fmu>) {
    for k in 0..3 { t.fixed(indexed("B[#]", &[k]), "kg", "Eq. 45 apparent mass at the tip, diagonal of B_HD (Phantom Omni: about 45 g)", place!(s.params.b[k])).min(0.0); }
    for k in 0..3 { t.fixed(indexed("D[#]", &[k]), "N.s/m", "Eq. 45 viscous damping, diagonal (chosen: B/D = 22.5 ms)", place!(s.params.d[k])).min(0.0); }
    for k in 0..3 { t.fixed(indexed("q_max[#]", &[k]), "m", "workspace half-extent, F_HD (Phantom Omni: 160 W x 120 H x 70 D mm)", place!(s.params.q_max[k])).min(0.0); }
    t.fixed("tau_peak", "N", "peak rendered force per axis (Phantom Omni: 3.3 N)", place!(s.params.tau_peak)).min(0.0);
    t.fixed("dt_max", "s", "longest internal integration step (the Omni's 1 kHz servo loop)", place!(s.params.dt_max)).min(0.0);
    for k in 0..3 { t.fixed(indexed("q_0[#]", &[k]), "m", "initial tip position q(t_0), F_HD, inside the workspace", place!(s.params.q_0[k])); }
}

/// Eq. 46 and the buttons (tunable).
#[rustfmt::skip]
fn scaling_parameters(t: &mut Table<Fmu>) {
    for k in 0..3 { t.tunable(indexed("lambda_trn[#]", &[k]), "1/s", "Eq. 46 translation scaling: hmn.v = lambda_trn q (mode 0)", place!(s.scaling.lambda_trn[k])); }
    for k in 0..3 { t.tunable(indexed("lambda_rot[#]", &[k]), "rad/(m.s)", "Eq. 46 rotation scaling: hmn.rpy_rate = lambda_rot q (mode 1)", place!(s.scaling.lambda_rot[k])); }
    t.tunable("eta_rate_button", "rad/s", "elevation rate of a pressed stylus button (the paper's Section 5: 0.1 rad/s)", place!(s.scaling.eta_rate_button)).shown_in("deg/s");
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(indexed("hand.f[#]", &[k]), "N", "the operator's hand force on the stylus f_HD, F_HD", place!(s.inputs.f_hand[k])); }
    for k in 0..3 { t.input(haptic_force(k), "N", "Eq. 47 feedback command tau_HD, translational part: rendered on the three axes in mode 0", place!(s.inputs.tau_cmd[k])); }
    for k in 3..6 { t.input(haptic_force(k), "N.m", "Eq. 47 feedback command tau_HD, rotational part: rendered on the three axes in mode 1 (1 N per N.m)", place!(s.inputs.tau_cmd_rot[k - 3])); }
    t.input("mode", "", "what the three axes command: 0 = payload translation, 1 = payload rotation (Section 5); another value commands nothing and its step is refused", place!(s.scaling.mode));
    t.input(BUTTON_UP, "", "stylus button: elevation up", place!(s.inputs.up));
    t.input(BUTTON_DOWN, "", "stylus button: elevation down", place!(s.inputs.down));
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    let mut tau_in: Vec<String> = (0..6).map(haptic_force).collect();
    tau_in.push("mode".into());
    for k in 0..3 { t.output(indexed("q[#]", &[k]), "m", "tip position, F_HD", NO_INPUTS, move |s: &Fmu| at(&s.state.q, k)); }
    for k in 0..3 { t.output(indexed("q_dot[#]", &[k]), "m/s", "tip velocity, F_HD", NO_INPUTS, move |s: &Fmu| at(&s.state.q_dot, k)); }
    for k in 0..3 { t.output(haptic_q_dot(k), "m/s", "Eq. 47 q_dot, translational part: the tip velocity in mode 0, else 0", &["mode"], move |s: &Fmu| if s.scaling.mode == 0 { at(&s.state.q_dot, k) } else { 0.0 }); }
    for k in 3..6 { t.output(haptic_q_dot(k), "rad/s", "Eq. 47 q_dot, rotational part: in mode 1 the tip velocity, 1 rad/s per m/s (the three axes stand for the rotation; the Omni's wrist is passive), else 0", &["mode"], move |s: &Fmu| if s.scaling.mode == 1 { at(&s.state.q_dot, k - 3) } else { 0.0 }); }
    for k in 0..3 { t.output(hmn_velocity(k), "m/s", "Eq. 46 p_dot_hmn = lambda_trn q in mode 0, else 0", &["mode"], move |s: &Fmu| at(&s.scaling.command(&s.state.q).0, k)); }
    for k in 0..3 { t.output(hmn_rpy_rate(k), "rad/s", "Eq. 46 nu_dot_hmn = lambda_rot q in mode 1, else 0", &["mode"], move |s: &Fmu| at(&s.scaling.command(&s.state.q).1, k)); }
    t.output(HMN_ELEVATION_RATE, "rad/s", "^P eta_dot_hmn of the buttons: +-eta_rate_button, both or none 0", &[BUTTON_UP, BUTTON_DOWN], |s: &Fmu| s.scaling.eta_rate(s.inputs.up, s.inputs.down)).shown_in("deg/s");
    for k in 0..3 { t.output(indexed("tau_rendered[#]", &[k]), "N", "feedback force rendered: tau_HD clamped to +-tau_peak, F_HD", &tau_in, move |s: &Fmu| at(&s.rendered().0, k)); }
    t.output("tau_clamped", "", "whether the peak force clamped tau_HD on any axis", &tau_in, |s: &Fmu| s.rendered().1);
}

impl HapticDeviceFmu {
    /// The part of Eq. 47 that matches what the axes command (Section 5: "receiving back the
    /// corresponding feedback"), clamped to the peak force.
    fn rendered(&self) -> (Vector3<f64>, bool) {
        let tau = match self.scaling.mode {
            0 => self.inputs.tau_cmd,
            1 => self.inputs.tau_cmd_rot,
            _ => Vector3::zeros(),
        };
        rendered_force(&tau, self.params.tau_peak)
    }
}

impl Model for HapticDeviceFmu {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "HapticDevice",
            "Actuated input device of Masone & Stegagno (JIRS 2021), Section 4.4 and 5: a Phantom \
             Omni's three actuated axes (Eq. 45), the scaling to the operator's command (Eq. 46) \
             and the stylus buttons",
            0.01
        )
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::new();
        device_parameters(&mut t);
        scaling_parameters(&mut t);
        inputs(&mut t);
        outputs(&mut t);
        t.into_vec()
    }

    fn new(_ctx: &Context) -> Result<Self, String> {
        let params = DeviceParams::default();
        Ok(HapticDeviceFmu {
            params,
            scaling: Scaling::default(),
            inputs: DeviceInputs::default(),
            state: DeviceState::at_rest(params.q_0),
        })
    }

    /// The device at rest at `q_0`, from the parameters as set.
    fn rebuild(&mut self, _ctx: &Context, _t: f64) -> Result<(), String> {
        self.params.validate()?;
        self.state = DeviceState::at_rest(self.params.q_0);
        Ok(())
    }

    fn initialize(&mut self, _ctx: &Context, _start_time: f64) -> Result<(), String> {
        self.params.validate()?;
        self.state = DeviceState::at_rest(self.params.q_0);
        Ok(())
    }

    /// Eq. 45 under the hand force and the rendered feedback, both held over the step.
    fn do_step(&mut self, _ctx: &Context, _t: f64, h: f64) -> Result<StepOutcome, String> {
        Mode::from_index(self.scaling.mode)?;
        let f = self.inputs.f_hand + self.rendered().0;
        advance(&self.params, &mut self.state, &f, h)?;
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&(&self.params, &self.scaling, &self.inputs, &self.state))
    }

    /// Nothing changes unless the parameters and the mode read are acceptable.
    fn load_state(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let (params, scaling, inputs, state): (DeviceParams, Scaling, DeviceInputs, DeviceState) =
            input.get()?;
        params.validate()?;
        *self = HapticDeviceFmu {
            params,
            scaling,
            inputs,
            state,
        };
        Ok(())
    }
}
