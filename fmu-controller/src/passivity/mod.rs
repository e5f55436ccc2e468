//! The passivity layer between the controller's haptic command (Eq. 47) and the haptic device
//! (Eq. 45): passive set-position modulation (PSPM), the scheme the paper uses in Section 4.4, its
//! reference [27]: D.J. Lee and K. Huang, "Passive-set-position-modulation framework for
//! interactive robotic systems", IEEE T-RO 26(2), 354-369, 2010.
//!
//! # Why PSPM, and how a force command becomes a set-position
//!
//! PSPM couples the device to a *virtual spring* `f = K (y_bar - x)` whose set-position `y_bar` is
//! updated once a sample. The desired set-position `y_k` comes from whatever drives the device; the
//! update is *modulated*: `y_bar_k` is the point nearest to `y_k` for which the energy the jump
//! puts into the spring, `dP_k = K/2 |x_k - y_bar_k|^2 - K/2 |x_k - y_bar_(k-1)|^2`, is covered by
//! an energy reservoir `E`, which is replenished only by what the device's own damping dissipated.
//! Between samples the spring is lossless, so the energy it gives the device can never exceed the
//! initial reservoir plus what was harvested, whatever the command does.
//!
//! Eq. 47 is a force, so here the desired set-position is the one at which the spring renders that
//! force at the sampled position: `y_k = x_k + tau_cmd,k / K`. The constraint
//! `K/2 |x_k - y_bar|^2 <= K/2 |x_k - y_bar_(k-1)|^2 + E` is a ball about `x_k`, so the nearest
//! point to `y_k` lies on the ray from `x_k` to `y_k`: in force terms the rendered force is the
//! command itself when the reservoir allows it, else the command scaled down (same direction) to
//! the largest magnitude it allows. An energy tank (Franken et al. 2011) pays the work of a force
//! after the step, once the motion is known, and so can overdraw by one step's work; PSPM pays for
//! the spring's energy up front and cannot: the reason it is used here (it is also the paper's).
//!
//! # Sampled data: the zero-order hold
//!
//! A co-simulation holds the rendered force over the communication step `h`: the force is the
//! spring evaluated at `x_k`, not along the motion. Over `[t_k, t_k + h)` the held force
//! `tau_k = K (y_bar_k - x_k)` does the work `W_k = tau_k . dx_k` (exact: the device integrates
//! with the force held; `dx_k = x_(k+1) - x_k`), while the spring would have given
//! `P_k^+ - P_(k+1)^- = tau_k . dx_k - K/2 |dx_k|^2`. The hold thus gives `K/2 |dx_k|^2` more than
//! the spring, the leak of a sampled virtual wall (Colgate and Schenkel's `b > K T / 2`). The
//! reservoir pays it, and the harvest covers it: the device's viscous damping `b` dissipates at
//! least `b |dx_k|^2 / h` over the step (Cauchy-Schwarz on `int b |x_dot|^2 dt`), of which the layer
//! harvests a fraction `alpha`. With the spring's stiffness limited to
//! `K_eff = min(K, 2 alpha b / T)` and steps `h <= T`, harvest minus leak is `>= 0` every step, the
//! reservoir never goes negative, and by induction (see [`Pspm::decide`]) the energy the layer has
//! delivered to the device obeys, exactly up to rounding,
//!
//! `energy_out = E_0 + energy_in - E - P - discarded <= E_0 + energy_in`,
//!
//! with `P = |tau|^2 / (2 K_eff)` the spring's stored energy and `discarded` what the cap `E_max`
//! threw away. Since the harvest never exceeds what the device dissipated (`alpha <= 1`, `b` not
//! more than the device's damping), the device's kinetic energy under this layer alone never
//! exceeds its initial value plus `E_0`: the hand is the only other source.
//!
//! # Frames, units, what is rendered
//!
//! Forces in N and positions in m on the device's three actuated axes, frame `F_HD` (as the
//! HapticDevice FMU reports them). The layer takes all six components of Eq. 47's
//! `tau_HD = -k_1 q_dot - k_2 (x_dot_hmn - x_dot)` and renders three: in mode 0 (the device commands
//! payload translation) components 1..3 (N), in mode 1 (rotation) components 4..6, the rotational
//! mismatch, each N.m of it rendered as one N on the matching device axis (the paper's Section 4.4:
//! the operator receives "the corresponding feedback"; its gains are tuned on the device axes).
//! The wrist of the Omni is passive: nothing else is rendered. Each axis is first limited to the
//! device's peak force, so the device renders exactly what the layer accounts for.
//!
//! A non-finite command renders no force (and counts as modulated): a layer that exists to keep the
//! device safe does not pass NaN on. A non-finite position is refused.
//!
//! Parameters (fixed; [`PassivityParams::default`]):
//!
//! | symbol | default | reason |
//! |---|---|---|
//! | `K` | 1000 N/m | the Phantom Omni renders about 1 N/mm (1.02 N/mm on its softest axis): a stiffer virtual spring is not one the device could realise |
//! | `b` | 2 N.s/m | the HapticDevice's viscous damping `D` (its default); must not exceed the real device's |
//! | `alpha` | 0.9 | harvest 90 % of the lower bound on that dissipation: a 10 % margin for a device that damps less than `b` says; with `K`, `b` and `T` it still covers the hold's leak (`K <= 2 alpha b / T` = 1800 N/m) |
//! | `T` | 2 ms | the closed loop's communication step; longer steps void the exact bound (below) |
//! | `E_0` | 10 mJ | the stylus's 45 g cannot be driven above `sqrt(2 E_0 / B)` = 0.67 m/s by the layer alone, a brisk hand speed; enough to charge the spring from rest to the peak force on one axis (`3.3^2 / 2000` = 5.4 mJ) at once |
//! | `E_max` | 10 mJ | the reservoir never holds more than it starts with: a long dissipative motion cannot bank energy for a later burst larger than `E_0` |
//! | `tau_peak` | 3.3 N | the Omni's peak force (as the HapticDevice's `tau_peak`); its continuous 0.88 N is not enforced |
//!
//! A step longer than `T` is run (every FMU of this project is checked at 10 ms), but over it the
//! harvest `alpha b |dx|^2 / h` may fall short of the hold's leak `K_eff |dx|^2 / 2`: the bound then
//! holds only up to that shortfall, and [`Decision::reservoir`] may dip below zero by it.

mod fmu;

pub use fmu::PassivityLayerFmu;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// The layer's parameters (fixed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PassivityParams {
    /// Initial reservoir `E_0` (J).
    pub e_0: f64,
    /// Reservoir cap `E_max` (J): harvest beyond it is discarded.
    pub e_max: f64,
    /// Virtual spring stiffness `K` (N/m), the same on the three axes.
    pub k: f64,
    /// The device's viscous damping the layer may harvest from, `b` (N.s/m).
    pub b: f64,
    /// Fraction of the damping's (lower-bounded) dissipation harvested, `alpha` in [0, 1].
    pub alpha: f64,
    /// Sample time `T` (s): the longest step the exact bound is designed for.
    pub t_s: f64,
    /// Peak force per axis (N): each axis of the command is limited to `+-tau_peak` first.
    pub tau_peak: f64,
}

impl Default for PassivityParams {
    /// The Phantom Omni under the HapticDevice FMU's defaults, at the closed loop's 2 ms (module
    /// docs).
    fn default() -> Self {
        PassivityParams {
            e_0: 0.010,
            e_max: 0.010,
            k: 1000.0,
            b: 2.0,
            alpha: 0.9,
            t_s: 0.002,
            tau_peak: 3.3,
        }
    }
}

impl PassivityParams {
    /// Refuses parameters the scheme cannot run with, naming the first one.
    pub fn validate(&self) -> Result<(), String> {
        let nonneg = |x: f64| x.is_finite() && x >= 0.0;
        if !nonneg(self.e_0) {
            return Err(format!(
                "passivity layer: E_0 = {} J must be >= 0",
                self.e_0
            ));
        }
        if !(nonneg(self.e_max) && self.e_max >= self.e_0) {
            return Err(format!(
                "passivity layer: E_max = {} J must be >= E_0 = {} J",
                self.e_max, self.e_0
            ));
        }
        if !(self.k.is_finite() && self.k > 0.0) {
            return Err(format!("passivity layer: K = {} N/m must be > 0", self.k));
        }
        if !nonneg(self.b) {
            return Err(format!(
                "passivity layer: b = {} N.s/m must be >= 0",
                self.b
            ));
        }
        if !(nonneg(self.alpha) && self.alpha <= 1.0) {
            return Err(format!(
                "passivity layer: alpha = {} must lie in [0, 1]",
                self.alpha
            ));
        }
        if !(self.t_s.is_finite() && self.t_s > 0.0) {
            return Err(format!("passivity layer: T = {} s must be > 0", self.t_s));
        }
        if !nonneg(self.tau_peak) {
            return Err(format!(
                "passivity layer: tau_peak = {} N must be >= 0",
                self.tau_peak
            ));
        }
        Ok(())
    }

    /// The spring's stiffness over a sample, `K_eff = min(K, 2 alpha b / T)` (N/m): the stiffest
    /// zero-order-held spring whose leak the harvest covers. 0 when nothing is harvested (a held
    /// spring is then never passive, so nothing is rendered).
    pub fn stiffness(&self) -> f64 {
        self.k.min(2.0 * self.alpha * self.b / self.t_s)
    }
}

/// What was rendered over the last step: the start of the interval whose energy is booked at the
/// next sample.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Held {
    /// Device position `x_k` at the sample (m), `F_HD`.
    pub x: Vector3<f64>,
    /// The force held over the step `tau_k` (N), `F_HD`.
    pub tau: Vector3<f64>,
    /// The spring's stiffness over the step (N/m).
    pub k: f64,
    /// The step's length `h` (s).
    pub h: f64,
}

/// The layer's state between samples.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pspm {
    /// Reservoir `E` after the last sample's jump (J).
    pub reservoir: f64,
    /// The last sample, `None` before the first step.
    pub held: Option<Held>,
    /// Energy delivered to the device so far, `sum tau_k . dx_k` (J).
    pub energy_out: f64,
    /// Energy harvested so far, `sum alpha b |dx_k|^2 / h_k` (J).
    pub energy_in: f64,
    /// Harvest thrown away at the cap `E_max` so far (J).
    pub discarded: f64,
}

/// The layer's decision at one sample: the force to hold over the next step and the energy book
/// including the step just ended. A pure function of the state and the sample
/// ([`Pspm::decide`]); [`Pspm::commit`] makes it the state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Decision {
    /// Device position at the sample (m), `F_HD`.
    pub x: Vector3<f64>,
    /// Force to render over the next step (N), `F_HD`.
    pub tau: Vector3<f64>,
    /// The spring's stiffness over the next step (N/m).
    pub k: f64,
    /// Reservoir after the jump (J).
    pub reservoir: f64,
    /// Energy stored in the spring after the jump, `|tau|^2 / (2 k)` (J).
    pub spring: f64,
    /// Totals including the step just ended (J).
    pub energy_out: f64,
    pub energy_in: f64,
    pub discarded: f64,
    /// Whether the reservoir scaled the command down (or the command was not finite).
    pub modulated: bool,
    /// Whether the peak force limited any axis of the command.
    pub clamped: bool,
}

impl Pspm {
    /// A full reservoir `E_0`, nothing rendered yet.
    pub fn new(p: &PassivityParams) -> Self {
        Pspm {
            reservoir: p.e_0,
            held: None,
            energy_out: 0.0,
            energy_in: 0.0,
            discarded: 0.0,
        }
    }

    /// The sample at position `x` (m) under the command `tau_cmd` (N), both `F_HD`.
    ///
    /// 1. Books the step just ended: work `W = tau_(k-1) . dx`, harvest `H = alpha b |dx|^2 / h`,
    ///    the hold's leak `K/2 |dx|^2`; the spring, sampled at `x`, now holds
    ///    `P^- = |tau_(k-1) - K dx|^2 / (2 K)`; the reservoir `E' = min(E + H - leak, E_max)`.
    /// 2. The desired force `f_d`: the command limited to `+-tau_peak` per axis.
    /// 3. The jump (PSPM): `f = f_d` if `|f_d|^2 / (2 K_eff) <= P^- + E'`, else `f_d` scaled to
    ///    `|f| = sqrt(2 K_eff (P^- + E'))`; the reservoir is left with `E' + P^- - |f|^2 / (2 K_eff)`.
    ///
    /// Invariant (by the three steps, summed): `S = E + P` changes by `H - W` a step, minus what
    /// the cap discards, so `energy_out = E_0 + energy_in - E - P - discarded`. With
    /// `K_eff <= 2 alpha b / h`, `H >= leak` and so `E' + P^- >= 0`: the jump always finds a
    /// feasible force and `E >= 0`, `P >= 0` hold at every sample.
    pub fn decide(
        &self,
        p: &PassivityParams,
        x: &Vector3<f64>,
        tau_cmd: &Vector3<f64>,
    ) -> Decision {
        let mut e = self.reservoir;
        let (mut out, mut inn, mut discarded) = (self.energy_out, self.energy_in, self.discarded);
        let mut p_minus = 0.0;
        if let Some(held) = &self.held {
            let dx = x - held.x;
            let dx2 = dx.norm_squared();
            out += held.tau.dot(&dx);
            let harvest = if held.h > 0.0 {
                p.alpha * p.b * dx2 / held.h
            } else {
                0.0
            };
            inn += harvest;
            if held.k > 0.0 {
                let f_minus = held.tau - dx * held.k;
                p_minus = f_minus.norm_squared() / (2.0 * held.k);
                e += harvest - 0.5 * held.k * dx2;
            } else {
                // No spring was rendered (tau = 0): no leak, nothing stored.
                e += harvest;
            }
            if e > p.e_max {
                discarded += e - p.e_max;
                e = p.e_max;
            }
        }
        let finite = tau_cmd.iter().all(|v| v.is_finite());
        let f_d = if finite {
            tau_cmd.map(|v| v.max(-p.tau_peak).min(p.tau_peak))
        } else {
            Vector3::zeros()
        };
        let clamped = finite && tau_cmd.iter().any(|v| v.abs() > p.tau_peak);
        let k = p.stiffness();
        let budget = e + p_minus;
        let need = f_d.norm_squared();
        let (tau, modulated) = if k > 0.0 && budget >= 0.0 && need <= 2.0 * k * budget {
            (f_d, !finite)
        } else if k > 0.0 && budget > 0.0 {
            let f_max = (2.0 * k * budget).sqrt();
            (f_d * (f_max / need.sqrt()), true)
        } else {
            (Vector3::zeros(), need > 0.0 || !finite)
        };
        let spring = if k > 0.0 {
            tau.norm_squared() / (2.0 * k)
        } else {
            0.0
        };
        Decision {
            x: *x,
            tau,
            k,
            reservoir: budget - spring,
            spring,
            energy_out: out,
            energy_in: inn,
            discarded,
            modulated,
            clamped,
        }
    }

    /// Makes `d` the state, its force held over the step of length `h` (s) that follows.
    pub fn commit(&mut self, d: &Decision, h: f64) {
        self.reservoir = d.reservoir;
        self.energy_out = d.energy_out;
        self.energy_in = d.energy_in;
        self.discarded = d.discarded;
        self.held = Some(Held {
            x: d.x,
            tau: d.tau,
            k: d.k,
            h,
        });
    }

    /// One sample decided and committed: the force to hold over the next `h` (s).
    pub fn step(
        &mut self,
        p: &PassivityParams,
        x: &Vector3<f64>,
        tau_cmd: &Vector3<f64>,
        h: f64,
    ) -> Decision {
        let d = self.decide(p, x, tau_cmd);
        self.commit(&d, h);
        d
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::indexing_slicing)]
    use super::*;

    const H: f64 = 0.002;

    #[test]
    fn the_default_stiffness_is_the_omnis_and_the_hold_leak_is_covered() {
        let p = PassivityParams::default();
        p.validate().unwrap();
        assert_eq!(p.stiffness(), 1000.0);
        // 2 alpha b / T = 1800 N/m: K would be cut above it.
        let stiff = PassivityParams { k: 5000.0, ..p };
        assert!((stiff.stiffness() - 1800.0).abs() < 1e-9);
        let none = PassivityParams { alpha: 0.0, ..p };
        assert_eq!(none.stiffness(), 0.0);
    }

    #[test]
    fn a_command_within_the_budget_is_rendered_as_is_and_charges_the_spring() {
        let p = PassivityParams::default();
        let mut s = Pspm::new(&p);
        let cmd = Vector3::new(0.5, -0.3, 0.2);
        let d = s.step(&p, &Vector3::zeros(), &cmd, H);
        assert_eq!(d.tau, cmd);
        assert!(!d.modulated && !d.clamped);
        let spring = cmd.norm_squared() / 2000.0;
        assert!((d.spring - spring).abs() < 1e-18);
        assert!((d.reservoir - (p.e_0 - spring)).abs() < 1e-15);
        // Held still, the same command costs nothing more.
        let d = s.step(&p, &Vector3::zeros(), &cmd, H);
        assert_eq!(d.tau, cmd);
        assert!((d.reservoir - (p.e_0 - spring)).abs() < 1e-15);
    }

    #[test]
    fn a_command_beyond_the_budget_keeps_its_direction_and_empties_the_reservoir() {
        let p = PassivityParams {
            e_0: 0.001,
            e_max: 0.001,
            ..PassivityParams::default()
        };
        let mut s = Pspm::new(&p);
        let cmd = Vector3::new(3.0, 2.0, 0.0);
        let d = s.step(&p, &Vector3::zeros(), &cmd, H);
        assert!(d.modulated);
        // |f| = sqrt(2 K E_0) = sqrt(2) N, along the command.
        assert!((d.tau.norm() - 2.0_f64.sqrt()).abs() < 1e-12);
        assert!((d.tau.normalize() - cmd.normalize()).norm() < 1e-12);
        assert!(d.reservoir.abs() < 1e-15);
    }

    #[test]
    fn the_peak_force_limits_each_axis_first() {
        let p = PassivityParams::default();
        let s = Pspm::new(&p);
        let d = s.decide(&p, &Vector3::zeros(), &Vector3::new(5.0, -0.1, 0.0));
        assert!(d.clamped);
        assert_eq!(d.tau, Vector3::new(3.3, -0.1, 0.0));
    }

    #[test]
    fn a_non_finite_command_renders_nothing() {
        let p = PassivityParams::default();
        let s = Pspm::new(&p);
        let d = s.decide(&p, &Vector3::zeros(), &Vector3::new(f64::NAN, 0.1, 0.0));
        assert_eq!(d.tau, Vector3::zeros());
        assert!(d.modulated);
        assert_eq!(d.reservoir, p.e_0);
    }

    #[test]
    fn the_book_balances_over_a_motion() {
        // A motion the layer does not know in advance; the identity holds to rounding.
        let p = PassivityParams::default();
        let mut s = Pspm::new(&p);
        let mut d = s.decide(&p, &Vector3::zeros(), &Vector3::zeros());
        for i in 0..2000 {
            let t = f64::from(i) * H;
            let x = Vector3::new(0.03 * (7.0 * t).sin(), 0.01 * (3.0 * t).cos() - 0.01, 0.0);
            let cmd = Vector3::new(2.0 * (11.0 * t).cos(), -1.0, 0.4 * (5.0 * t).sin());
            d = s.step(&p, &x, &cmd, H);
            assert!(d.reservoir >= -1e-15, "step {i}: E = {}", d.reservoir);
        }
        let balance = p.e_0 + d.energy_in - d.energy_out - d.reservoir - d.spring - d.discarded;
        assert!(balance.abs() < 1e-13, "{balance} J");
        assert!(d.energy_out <= p.e_0 + d.energy_in);
    }

    #[test]
    fn refused_parameters() {
        let p = PassivityParams::default();
        for bad in [
            PassivityParams { k: 0.0, ..p },
            PassivityParams { alpha: 1.5, ..p },
            PassivityParams { e_max: 0.001, ..p },
            PassivityParams { t_s: 0.0, ..p },
            PassivityParams { b: f64::NAN, ..p },
        ] {
            assert!(bad.validate().is_err(), "{bad:?}");
        }
    }
}
