//! The operator's actuated input device of Section 4.4 and 5 (a SensAble/Geomagic Phantom Omni):
//! its dynamics (Eq. 45), the direct scaling of its configuration to the operator's command
//! (Eq. 46), and the two stylus buttons of Section 5 (`eta_dot_hmn = +-0.1 rad/s`).
//!
//! Frames: `q` is the stylus tip in the device frame `F_HD`, about the centre of the workspace box
//! (x right, y up, z towards the operator, as the Omni reports it). Eq. 46 maps axis k of `F_HD` to
//! component k of the command; any rotation between `F_HD` and `F_W` belongs to the wiring.
//!
//! Eq. 45 reduced to the three actuated axes: `B q_ddot + D q_dot = f_hand + tau_fb` with constant
//! diagonal `B_HD = B` and a viscous `D` in place of `C_HD`: with a constant inertia the Coriolis
//! matrix is `C_HD = 0`, and `D` is the device's damping (plus whatever the servo renders). The
//! wrist (components 4..6 of the paper's `q`) is passive on the Omni: it is neither rendered nor
//! simulated, and its rates read 0.
//!
//! Parameters and their sources (Geomagic Touch / Phantom Omni specifications):
//!
//! | symbol | default | source / reason |
//! |---|---|---|
//! | workspace `2 q_max` | 160 W x 120 H x 70 D mm | nominal workspace of the Omni |
//! | peak force `tau_peak` | 3.3 N | maximum exertable force at the nominal position |
//! | continuous force | 0.88 N | specification; not enforced (only the peak is a hard limit) |
//! | apparent tip inertia `B` | 0.045 kg | about 45 g at the stylus tip |
//! | backdrive friction | ~0.26 N | specification; not modelled (Eq. 45 has no Coulomb term) |
//! | position resolution | 0.055 mm | specification; `q` is not quantized |
//! | damping `D` | 2 N.s/m | chosen: `B/D` = 22.5 ms, a light stylus that settles within a human reaction time (~0.1 s); the continuous 0.88 N moves it at 0.44 m/s, a brisk hand motion |
//! | `lambda_trn` | 5 1/s | chosen: uniform (keeps the direction of `q`); the widest deflection, 80 mm, commands 0.4 m/s, under the shaper's V = 0.5 m/s, so the Eq. 47 feedback reports the shaper's lag rather than its saturation |
//! | `lambda_rot` | 2.5 rad/(m.s) | chosen: the widest deflection commands 0.2 rad/s (11 deg/s), slow enough for a suspended payload |
//! | `eta_rate_button` | 0.1 rad/s | the paper's Section 5 |
//! | `dt_max` | 1 ms | the Omni's 1 kHz servo loop |

mod fmu;

pub use fmu::HapticDeviceFmu;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// A step longer than this many internal steps is refused rather than run for minutes.
const MAX_SUBSTEPS: f64 = 1e8;

/// The device's physical parameters (fixed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DeviceParams {
    /// Diagonal of `B_HD` (kg): the apparent mass at the tip, per axis of `F_HD`.
    pub b: Vector3<f64>,
    /// Diagonal viscous damping `D` (N.s/m), per axis of `F_HD`.
    pub d: Vector3<f64>,
    /// Half-extents of the workspace box (m): `|q_k| <= q_max_k`.
    pub q_max: Vector3<f64>,
    /// Peak force the device renders on each axis (N): `|tau_fb,k| <= tau_peak`.
    pub tau_peak: f64,
    /// Longest internal integration step (s); a longer communication step is sub-stepped.
    pub dt_max: f64,
    /// Initial tip position `q(t_0)` (m), `F_HD`; must lie in the workspace box.
    pub q_0: Vector3<f64>,
}

impl Default for DeviceParams {
    /// The Phantom Omni (module docs).
    fn default() -> Self {
        DeviceParams {
            b: Vector3::repeat(0.045),
            d: Vector3::repeat(2.0),
            q_max: Vector3::new(0.080, 0.060, 0.035),
            tau_peak: 3.3,
            dt_max: 1e-3,
            q_0: Vector3::zeros(),
        }
    }
}

impl DeviceParams {
    /// Refuses parameters the dynamics cannot run with, naming the first one.
    pub fn validate(&self) -> Result<(), String> {
        let positive = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite() && *x > 0.0);
        if !positive(&self.b) {
            return Err(format!("haptic device: B = {:?} kg must be > 0", self.b));
        }
        if !self.d.iter().all(|x| x.is_finite() && *x >= 0.0) {
            return Err(format!(
                "haptic device: D = {:?} N.s/m must be >= 0",
                self.d
            ));
        }
        if !positive(&self.q_max) {
            return Err(format!(
                "haptic device: q_max = {:?} m must be > 0",
                self.q_max
            ));
        }
        if !(self.tau_peak.is_finite() && self.tau_peak >= 0.0) {
            return Err(format!(
                "haptic device: tau_peak = {} N must be >= 0",
                self.tau_peak
            ));
        }
        if !(self.dt_max.is_finite() && self.dt_max > 0.0) {
            return Err(format!(
                "haptic device: dt_max = {} s must be > 0",
                self.dt_max
            ));
        }
        let inside = self
            .q_0
            .iter()
            .zip(self.q_max.iter())
            .all(|(q, m)| q.abs() <= *m);
        if !inside {
            return Err(format!(
                "haptic device: q_0 = {:?} m is outside the workspace +-{:?} m",
                self.q_0, self.q_max
            ));
        }
        Ok(())
    }
}

/// The device's state: tip position (m) and velocity (m/s), `F_HD`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DeviceState {
    pub q: Vector3<f64>,
    pub q_dot: Vector3<f64>,
}

impl DeviceState {
    pub fn at_rest(q: Vector3<f64>) -> Self {
        DeviceState {
            q,
            q_dot: Vector3::zeros(),
        }
    }

    /// Kinetic energy `1/2 q_dot^T B q_dot` (J).
    pub fn kinetic_energy(&self, p: &DeviceParams) -> f64 {
        0.5 * self.q_dot.component_mul(&p.b).dot(&self.q_dot)
    }
}

/// The feedback force the device renders (N), `F_HD`: the command of Eq. 47 clamped to the peak
/// force on each axis, and whether any axis was clamped.
pub fn rendered_force(tau_cmd: &Vector3<f64>, tau_peak: f64) -> (Vector3<f64>, bool) {
    // max/min rather than clamp: clamp panics on a negative or NaN bound, and a get may read a
    // refused tau_peak. A NaN command renders NaN and is not reported as clamped.
    let tau = tau_cmd.map(|x| x.max(-tau_peak).min(tau_peak));
    let clamped = tau_cmd.iter().any(|x| x.abs() > tau_peak);
    (tau, clamped)
}

/// Advances Eq. 45 over `h` (s) under the total force `f` (N, hand plus rendered feedback, held),
/// in `ceil(h / dt_max)` equal internal steps.
pub fn advance(
    p: &DeviceParams,
    x: &mut DeviceState,
    f: &Vector3<f64>,
    h: f64,
) -> Result<(), String> {
    if !(h.is_finite() && h >= 0.0) {
        return Err(format!(
            "haptic device: step h = {h} s must be finite and >= 0"
        ));
    }
    // The same count for h = k dt_max whether the importer's h is a few ulps above it (libcosim's
    // integer nanoseconds) or not: 1e-9 of a substep is never a real remainder.
    let n = (h / p.dt_max - 1e-9).ceil().max(1.0);
    if n > MAX_SUBSTEPS {
        return Err(format!(
            "haptic device: step h = {h} s needs more than {MAX_SUBSTEPS} steps of dt_max = {} s",
            p.dt_max
        ));
    }
    let dt = h / n;
    // n <= 1e8 (checked): the count fits a u64.
    for _ in 0..(n as u64) {
        substep(p, x, f, dt);
    }
    Ok(())
}

/// One semi-implicit Euler step of Eq. 45: the damping implicit (stable for any `dt`, the velocity
/// relaxes to `f / D` without overshoot and decays monotonically when `f = 0`), then the position
/// with the new velocity, then the workspace walls.
fn substep(p: &DeviceParams, x: &mut DeviceState, f: &Vector3<f64>, dt: f64) {
    for k in 0..3 {
        let (Some(b), Some(d), Some(f), Some(q_max)) =
            (p.b.get(k), p.d.get(k), f.get(k), p.q_max.get(k))
        else {
            continue;
        };
        let (Some(q), Some(q_dot)) = (x.q.get(k).copied(), x.q_dot.get(k).copied()) else {
            continue;
        };
        let v = (b * q_dot + dt * f) / (b + dt * d);
        let (q, v) = wall(q + dt * v, v, *q_max);
        if let Some(slot) = x.q.get_mut(k) {
            *slot = q;
        }
        if let Some(slot) = x.q_dot.get_mut(k) {
            *slot = v;
        }
    }
}

/// The workspace limit as a wall: the position is held on it and the velocity into it is zeroed
/// (an inelastic stop; moving away from the wall is free).
fn wall(q: f64, v: f64, q_max: f64) -> (f64, f64) {
    if q > q_max {
        (q_max, v.min(0.0))
    } else if q < -q_max {
        (-q_max, v.max(0.0))
    } else {
        (q, v)
    }
}

/// Which payload motion the three actuated axes command (Section 5: two separate runs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Mode 0: `p_dot_hmn = lambda_trn q`, `nu_dot_hmn = 0`.
    Translation,
    /// Mode 1: `nu_dot_hmn = lambda_rot q`, `p_dot_hmn = 0`.
    Rotation,
}

impl Mode {
    pub fn from_index(mode: i32) -> Result<Mode, String> {
        match mode {
            0 => Ok(Mode::Translation),
            1 => Ok(Mode::Rotation),
            _ => Err(format!(
                "haptic device: mode = {mode}; 0 = translation, 1 = rotation"
            )),
        }
    }
}

/// The scaling of Eq. 46 and the buttons (tunable).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Scaling {
    /// Diagonal of `lambda_HD` for translation (1/s): `p_dot_hmn,k = lambda_trn,k q_k`.
    pub lambda_trn: Vector3<f64>,
    /// Diagonal of `lambda_HD` for rotation (rad/(m.s)): `nu_dot_hmn,k = lambda_rot,k q_k`.
    pub lambda_rot: Vector3<f64>,
    /// 0 = translation, 1 = rotation ([`Mode`]).
    pub mode: i32,
    /// Elevation rate of a pressed button (rad/s): up gives `+`, down `-`.
    pub eta_rate_button: f64,
}

impl Default for Scaling {
    /// Module docs.
    fn default() -> Self {
        Scaling {
            lambda_trn: Vector3::repeat(5.0),
            lambda_rot: Vector3::repeat(2.5),
            mode: 0,
            eta_rate_button: 0.1,
        }
    }
}

impl Scaling {
    /// Eq. 46: `(p_dot_hmn (m/s), nu_dot_hmn (rad/s))` from `q` (m), the other one zero.
    /// An invalid mode (refused when set) commands nothing.
    pub fn command(&self, q: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        // Matched on the index, not through Mode::from_index: its error message would allocate
        // on every get.
        match self.mode {
            0 => (self.lambda_trn.component_mul(q), Vector3::zeros()),
            1 => (Vector3::zeros(), self.lambda_rot.component_mul(q)),
            _ => (Vector3::zeros(), Vector3::zeros()),
        }
    }

    /// `^P eta_dot_hmn` (rad/s) of the two buttons: one pressed gives `+-eta_rate_button`, both
    /// or none 0.
    pub fn eta_rate(&self, up: bool, down: bool) -> f64 {
        match (up, down) {
            (true, false) => self.eta_rate_button,
            (false, true) => -self.eta_rate_button,
            _ => 0.0,
        }
    }
}
