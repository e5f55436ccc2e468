//! The passivity layer (PSPM, the paper's Section 4.4 and ref. [27]) between a command and the
//! HapticDevice of Eq. 45, both driven in Rust and through the export layer's FMI functions
//! (`fmi_export::harness`):
//!
//! - over random and adversarial command, hand-force and parameter sequences, the energy the layer
//!   delivers to the device never exceeds `E_0` plus what it harvested, and the device's kinetic
//!   energy never exceeds its start plus the hand's work plus `E_0`;
//! - a command that pumps energy (`tau = +k q_dot`), unstable on the bare device, is bounded;
//! - with budget to spare and a dissipative motion the rendered force is the command, bit for bit;
//! - the FMU: feedthrough in a Gauss-Seidel loop with the HapticDevice FMU, the two modes,
//!   refused parameters, bit-exact save/restore, no allocation per step.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_test_support::alloc::Counting;
use fmi_export::harness::{Harness, Step};
use fmu_controller::haptic_device::{
    advance, rendered_force, DeviceParams, DeviceState, HapticDeviceFmu,
};
use fmu_controller::passivity::{PassivityLayerFmu, PassivityParams, Pspm};
use nalgebra::Vector3;

// Counted per thread: the other tests of this binary run at the same time.
#[global_allocator]
static A: Counting = Counting;

/// The closed loop's communication step (s), the layer's default sample time.
const H: f64 = 0.002;

/// A small deterministic generator (SplitMix64), so that every failure is reproducible by seed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next() >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn vector(&mut self, r: f64) -> Vector3<f64> {
        Vector3::new(
            self.uniform(-r, r),
            self.uniform(-r, r),
            self.uniform(-r, r),
        )
    }
}

/// How the command is made from what the controller would see (device state, time).
#[derive(Clone, Copy, Debug)]
enum Command {
    /// Random forces, redrawn with probability `p` each step.
    Random { amplitude: f64, p: f64 },
    /// Positive velocity feedback `tau = +k q_dot` (an active, energy-pumping command).
    Pump { k: f64 },
    /// The largest force along the motion: maximal power into the device.
    AlongMotion,
    /// A negative spring `tau = +k q`, pushing the stylus away from the centre.
    NegativeSpring { k: f64 },
    /// Full force flipped every `n` steps (chatter at the hold's rate).
    BangBang { n: usize },
    /// A slow sinusoid, independent of the motion.
    Sine { amplitude: f64, hz: f64 },
}

impl Command {
    fn at(&self, rng: &mut Rng, last: &Vector3<f64>, x: &DeviceState, i: usize) -> Vector3<f64> {
        let t = i as f64 * H;
        match *self {
            Command::Random { amplitude, p } => {
                if rng.uniform(0.0, 1.0) < p {
                    rng.vector(amplitude)
                } else {
                    *last
                }
            }
            Command::Pump { k } => x.q_dot * k,
            Command::AlongMotion => {
                let n = x.q_dot.norm();
                if n > 0.0 {
                    x.q_dot * (3.3 / n)
                } else {
                    Vector3::new(3.3, 0.0, 0.0)
                }
            }
            Command::NegativeSpring { k } => x.q * k,
            Command::BangBang { n } => {
                let s = if (i / n).is_multiple_of(2) { 3.3 } else { -3.3 };
                Vector3::new(s, -s, 0.5 * s)
            }
            Command::Sine { amplitude, hz } => {
                let w = 2.0 * std::f64::consts::PI * hz;
                Vector3::new((w * t).sin(), (w * t).cos(), 0.3) * amplitude
            }
        }
    }
}

/// What the hand does over a run.
#[derive(Clone, Copy, Debug)]
enum Hand {
    None,
    /// A kick of `f` for the first `n` steps, then nothing.
    Kick {
        f: f64,
        n: usize,
    },
    /// Random forces up to `amplitude`, redrawn with probability `p`.
    Random {
        amplitude: f64,
        p: f64,
    },
    /// A sinusoid of `amplitude` (N) at `hz`.
    Sine {
        amplitude: f64,
        hz: f64,
    },
}

impl Hand {
    fn at(&self, rng: &mut Rng, last: &Vector3<f64>, i: usize) -> Vector3<f64> {
        match *self {
            Hand::None => Vector3::zeros(),
            Hand::Kick { f, n } => {
                if i < n {
                    Vector3::new(f, -0.5 * f, 0.25 * f)
                } else {
                    Vector3::zeros()
                }
            }
            Hand::Random { amplitude, p } => {
                if rng.uniform(0.0, 1.0) < p {
                    rng.vector(amplitude)
                } else {
                    *last
                }
            }
            Hand::Sine { amplitude, hz } => {
                let w = 2.0 * std::f64::consts::PI * hz * (i as f64 * H);
                Vector3::new(w.sin(), 0.5 * (0.7 * w).sin(), 0.2 * w.cos()) * amplitude
            }
        }
    }
}

/// What a run measured, computed by the test from the device's motion (not read from the layer).
#[derive(Debug, Default)]
struct Book {
    /// Exact work of the held layer force on the device, `sum tau_k . (q_(k+1) - q_k)` (J).
    work_exact: f64,
    /// The rectangle-rule estimate `sum tau_k . q_dot_(k+1) h` (J) and its own error bound
    /// `sum |tau_k| |dq_k - q_dot_(k+1) h|` (J).
    work_sampled: f64,
    work_sampled_error: f64,
    /// Exact work of the hand (J).
    work_hand: f64,
    /// Largest excess of the exact work over `E_0 + harvested` at any step (J; <= 0 is within).
    worst_excess: f64,
    /// Largest excess of the kinetic energy over `KE_0 + W_hand + E_0` at any step (J).
    worst_ke_excess: f64,
    /// Largest kinetic energy (J).
    ke_max: f64,
    /// The layer's own totals at the end.
    energy_out: f64,
    energy_in: f64,
    /// The layer's reservoir at its lowest (J).
    reservoir_min: f64,
    /// Steps the layer modulated.
    modulated: usize,
    /// Largest |rendered - command| over the run (N), and the layer's balance at the end (J).
    worst_mismatch: f64,
    balance: f64,
}

/// `n` steps of the device with the layer between `command` and the device (or without it).
fn run(
    seed: u64,
    lp: &PassivityParams,
    dp: &DeviceParams,
    command: Command,
    hand: Hand,
    n: usize,
    with_layer: bool,
) -> Book {
    let mut rng = Rng(seed);
    let mut x = DeviceState::at_rest(dp.q_0);
    let mut layer = Pspm::new(lp);
    let mut book = Book {
        reservoir_min: f64::INFINITY,
        ..Book::default()
    };
    let (mut cmd, mut f_hand) = (Vector3::zeros(), Vector3::zeros());
    let ke_0 = x.kinetic_energy(dp);
    for i in 0..n {
        cmd = command.at(&mut rng, &cmd, &x, i);
        f_hand = hand.at(&mut rng, &f_hand, i);
        let tau = if with_layer {
            let d = layer.step(lp, &x.q, &cmd, H);
            book.reservoir_min = book.reservoir_min.min(d.reservoir);
            book.modulated += usize::from(d.modulated);
            let (cmd_clamped, _) = rendered_force(&cmd, lp.tau_peak);
            book.worst_mismatch = book.worst_mismatch.max((d.tau - cmd_clamped).amax());
            d.tau
        } else {
            cmd
        };
        // The device renders what it is given, clamped to its own peak force.
        let (tau, _) = rendered_force(&tau, dp.tau_peak);
        let q_before = x.q;
        advance(dp, &mut x, &(f_hand + tau), H).unwrap();
        let dq = x.q - q_before;
        book.work_exact += tau.dot(&dq);
        book.work_sampled += tau.dot(&x.q_dot) * H;
        book.work_sampled_error += tau.norm() * (dq - x.q_dot * H).norm();
        book.work_hand += f_hand.dot(&dq);
        let ke = x.kinetic_energy(dp);
        book.ke_max = book.ke_max.max(ke);
        book.worst_ke_excess = book
            .worst_ke_excess
            .max(ke - (ke_0 + book.work_hand + lp.e_0));
        if with_layer {
            // The harvest of the step just ended is booked at the next sample.
            let next = layer.decide(lp, &x.q, &cmd);
            book.worst_excess = book
                .worst_excess
                .max(book.work_exact - (lp.e_0 + next.energy_in));
            book.energy_out = next.energy_out;
            book.energy_in = next.energy_in;
            book.balance = lp.e_0 + next.energy_in
                - next.energy_out
                - next.reservoir
                - next.spring
                - next.discarded;
        }
    }
    book
}

/// Rounding on sums of about 1e5 terms of at most 1e-2 J.
const ROUNDING: f64 = 1e-12;

fn check_bounds(what: &str, lp: &PassivityParams, b: &Book) {
    assert!(
        b.worst_excess <= ROUNDING,
        "{what}: delivered {} J exceeds E_0 + harvested by {} J",
        b.work_exact,
        b.worst_excess
    );
    assert!(
        b.worst_ke_excess <= ROUNDING,
        "{what}: kinetic energy exceeds KE_0 + W_hand + E_0 by {} J",
        b.worst_ke_excess
    );
    // The layer's own book is the test's.
    assert!(
        (b.energy_out - b.work_exact).abs() <= ROUNDING,
        "{what}: layer says {} J delivered, the motion {} J",
        b.energy_out,
        b.work_exact
    );
    assert!(
        b.balance.abs() <= ROUNDING,
        "{what}: balance {} J",
        b.balance
    );
    assert!(
        b.reservoir_min >= -ROUNDING,
        "{what}: reservoir {} J",
        b.reservoir_min
    );
    // The brief's form, with q_dot sampled at the end of each step: within the rectangle rule's
    // error, which the run measures itself.
    assert!(
        b.work_sampled <= lp.e_0 + b.energy_in + b.work_sampled_error + ROUNDING,
        "{what}: sum tau.q_dot h = {} J > E_0 + harvested {} J + rectangle error {} J",
        b.work_sampled,
        lp.e_0 + b.energy_in,
        b.work_sampled_error
    );
}

#[test]
fn over_random_and_adversarial_sequences_the_delivered_energy_stays_within_the_budget() {
    let dp = DeviceParams::default();
    let commands = [
        Command::Random {
            amplitude: 5.0,
            p: 0.05,
        },
        Command::Random {
            amplitude: 5.0,
            p: 1.0,
        },
        Command::Pump { k: 10.0 },
        Command::Pump { k: 200.0 },
        Command::AlongMotion,
        Command::NegativeSpring { k: 200.0 },
        Command::BangBang { n: 1 },
        Command::BangBang { n: 13 },
        Command::Sine {
            amplitude: 2.0,
            hz: 3.0,
        },
    ];
    let hands = [
        Hand::None,
        Hand::Kick { f: 2.0, n: 10 },
        Hand::Random {
            amplitude: 3.0,
            p: 0.02,
        },
        Hand::Random {
            amplitude: 3.0,
            p: 1.0,
        },
        Hand::Sine {
            amplitude: 1.0,
            hz: 4.0,
        },
    ];
    let mut rng = Rng(2010);
    let mut runs = 0;
    let mut modulated = 0;
    for command in commands {
        for hand in hands {
            for _ in 0..6 {
                // Parameters drawn too: any budget, stiffness, harvest (b up to the device's D).
                let e_0 = rng.uniform(0.0, 0.02);
                let lp = PassivityParams {
                    e_0,
                    e_max: e_0 + rng.uniform(0.0, 0.02),
                    k: rng.uniform(10.0, 5000.0),
                    b: rng.uniform(0.0, dp.d.x),
                    alpha: rng.uniform(0.0, 1.0),
                    ..PassivityParams::default()
                };
                let seed = rng.next();
                let what = format!("{command:?} / {hand:?} / {lp:?} / seed {seed}");
                let b = run(seed, &lp, &dp, command, hand, 1500, true);
                check_bounds(&what, &lp, &b);
                runs += 1;
                modulated += usize::from(b.modulated > 0);
            }
        }
    }
    // The sequences do test the modulation: most runs needed it.
    assert!(modulated * 2 > runs, "{modulated} of {runs} runs modulated");
}

#[test]
fn a_pumping_command_is_bounded_by_the_layer() {
    // tau = +10 q_dot against the device's D = 2 N.s/m: on the bare device the velocity grows at
    // (10 - 2) / 0.045 = 178 /s after a 20 ms kick, until the peak force and the walls stop it.
    let (lp, dp) = (PassivityParams::default(), DeviceParams::default());
    let command = Command::Pump { k: 10.0 };
    let hand = Hand::Kick { f: 0.2, n: 10 };
    let bare = run(1, &lp, &dp, command, hand, 2000, false);
    let layered = run(1, &lp, &dp, command, hand, 2000, true);
    check_bounds("pump", &lp, &layered);
    println!(
        "pump: kinetic energy peak {:.2} mJ bare, {:.3} mJ with the layer (E_0 = {} mJ); \
         delivered {:.3} mJ bare, {:.3} mJ with it (harvested {:.3} mJ)",
        bare.ke_max * 1e3,
        layered.ke_max * 1e3,
        lp.e_0 * 1e3,
        bare.work_exact * 1e3,
        layered.work_exact * 1e3,
        layered.energy_in * 1e3
    );
    // Without the layer the command is active: far more than E_0 goes in.
    assert!(
        bare.work_exact > 5.0 * lp.e_0,
        "bare: {} J delivered",
        bare.work_exact
    );
    assert!(bare.ke_max > lp.e_0, "bare: KE peak {} J", bare.ke_max);
    // With it, the kick's energy plus E_0 bounds the stylus.
    let kick = run(
        1,
        &lp,
        &dp,
        Command::Sine {
            amplitude: 0.0,
            hz: 1.0,
        },
        hand,
        10,
        false,
    );
    assert!(
        layered.ke_max <= kick.work_hand + lp.e_0 + ROUNDING,
        "layered: KE peak {} J > kick {} J + E_0",
        layered.ke_max,
        kick.work_hand
    );
    assert!(layered.modulated > 0);
}

#[test]
fn with_budget_to_spare_a_dissipative_command_is_rendered_exactly() {
    // A hand moving the stylus slowly (0.3 N at 0.5 Hz: about 0.15 m/s) and the damping part of
    // Eq. 47 plus a small information term: the rendered force is the command on every step.
    let (lp, dp) = (PassivityParams::default(), DeviceParams::default());
    for command in [
        Command::Pump { k: -0.5 },
        Command::Sine {
            amplitude: 0.2,
            hz: 0.5,
        },
    ] {
        let b = run(
            7,
            &lp,
            &dp,
            command,
            Hand::Sine {
                amplitude: 0.3,
                hz: 0.5,
            },
            5000,
            true,
        );
        assert_eq!(
            b.modulated, 0,
            "{command:?}: modulated on {} steps",
            b.modulated
        );
        assert_eq!(b.worst_mismatch, 0.0, "{command:?}");
        check_bounds("transparent", &lp, &b);
    }
}

// ---- the FMU ----

type Layer = Harness<PassivityLayerFmu>;
type Device = Harness<HapticDeviceFmu>;

fn layer() -> Layer {
    let mut l = Harness::instantiate("layer", None).unwrap();
    l.initialize(0.0, None).unwrap();
    l
}

fn device() -> Device {
    let mut d = Harness::instantiate("device", None).unwrap();
    d.initialize(0.0, None).unwrap();
    d
}

fn real(h: &mut Layer, name: &str) -> f64 {
    h.real(name).unwrap()
}

#[test]
fn the_fmu_starts_full_and_renders_a_command_at_once() {
    let mut l = layer();
    assert_eq!(real(&mut l, "passivity.energy"), 0.010);
    assert_eq!(real(&mut l, "haptic.tau[1]"), 0.0);
    l.set_real("haptic.tau_cmd[1]", 0.5).unwrap();
    l.set_real("haptic.tau_cmd[2]", -4.0).unwrap();
    // Feedthrough: the force is there before any step; the peak force limits axis 2.
    assert_eq!(real(&mut l, "haptic.tau[1]"), 0.5);
    assert_eq!(real(&mut l, "haptic.tau[2]"), -3.3);
    assert!(l.boolean("passivity.clamped").unwrap());
    assert!(!l.boolean("passivity.modulated").unwrap());
    let spring = (0.25 + 3.3 * 3.3) / 2000.0;
    assert!((real(&mut l, "passivity.energy_spring") - spring).abs() < 1e-15);
    assert!((real(&mut l, "passivity.energy") - (0.010 - spring)).abs() < 1e-15);
    // Torques are not rendered in mode 0, and are in mode 1.
    l.set_real("haptic.tau_cmd[6]", 0.7).unwrap();
    assert_eq!(real(&mut l, "haptic.tau[3]"), 0.0);
    l.set_integer("mode", 1).unwrap();
    assert_eq!(real(&mut l, "haptic.tau[1]"), 0.0);
    assert_eq!(real(&mut l, "haptic.tau[3]"), 0.0);
    assert_eq!(real(&mut l, "haptic.tau[6]"), 0.7);
}

/// Gauss-Seidel at `H`: the device's position and velocity into the command and the layer, the
/// layer's force into the device, then both step. Returns (KE peak, energy_out, energy_in).
fn gauss_seidel(l: &mut Layer, d: &mut Device, k_pump: f64, n: usize) -> (f64, f64, f64) {
    let mass = DeviceParams::default().b.x;
    let mut t = 0.0;
    let mut ke_max: f64 = 0.0;
    let shadow_params = PassivityParams {
        e_0: l.real("E_0").unwrap(),
        e_max: l.real("E_max").unwrap(),
        ..PassivityParams::default()
    };
    let mut shadow = Pspm::new(&shadow_params);
    for i in 0..n {
        let kick = if i < 10 { 0.2 } else { 0.0 };
        d.set_real("hand.f[1]", kick).unwrap();
        for k in 1..=3 {
            let q = d.real(&format!("q[{k}]")).unwrap();
            let v = d.real(&format!("haptic.q_dot[{k}]")).unwrap();
            l.set_real(&format!("haptic.q[{k}]"), q).unwrap();
            l.set_real(&format!("haptic.tau_cmd[{k}]"), k_pump * v)
                .unwrap();
        }
        let q = Vector3::from_fn(|k, _| d.real(&format!("q[{}]", k + 1)).unwrap());
        let v = Vector3::from_fn(|k, _| d.real(&format!("haptic.q_dot[{}]", k + 1)).unwrap());
        let expected = shadow.step(&shadow_params, &q, &(v * k_pump), H);
        for k in 1..=3 {
            let tau = l.real(&format!("haptic.tau[{k}]")).unwrap();
            assert_eq!(
                tau.to_bits(),
                expected.tau[k - 1].to_bits(),
                "step {i} axis {k}"
            );
            d.set_real(&format!("haptic.tau[{k}]"), tau).unwrap();
        }
        assert!(matches!(l.do_step(t, H).unwrap(), Step::Completed));
        assert!(matches!(d.do_step(t, H).unwrap(), Step::Completed));
        t += H;
        let v = Vector3::from_fn(|k, _| d.real(&format!("haptic.q_dot[{}]", k + 1)).unwrap());
        ke_max = ke_max.max(0.5 * mass * v.norm_squared());
    }
    // The book of the last step is read at the next sample's inputs.
    for k in 1..=3 {
        let q = d.real(&format!("q[{k}]")).unwrap();
        l.set_real(&format!("haptic.q[{k}]"), q).unwrap();
    }
    (
        ke_max,
        l.real("passivity.energy_out").unwrap(),
        l.real("passivity.energy_in").unwrap(),
    )
}

#[test]
fn the_fmu_between_a_pumping_command_and_the_device_fmu_bounds_its_energy() {
    let (mut l, mut d) = (layer(), device());
    let (ke_max, out, inn) = gauss_seidel(&mut l, &mut d, 10.0, 1500);
    let e_0 = 0.010;
    assert!(out <= e_0 + inn + ROUNDING, "{out} J > {e_0} + {inn} J");
    // The kick: 0.2 N for 20 ms on 45 g against 2 N.s/m gives well under 1 mJ.
    assert!(ke_max <= e_0 + 1e-3, "KE peak {ke_max} J");
    assert!(out > 0.5 * e_0, "the pump did draw on the budget: {out} J");
}

#[test]
fn parameters_the_scheme_cannot_run_with_are_refused() {
    for (name, value) in [
        ("K", 0.0),
        ("alpha", 1.5),
        ("E_max", 0.001),
        ("T", 0.0),
        ("tau_peak", -1.0),
    ] {
        let mut l: Layer = Harness::instantiate("layer", None).unwrap();
        let refused = l
            .set_real(name, value)
            .and_then(|()| l.initialize(0.0, None));
        assert!(refused.is_err(), "{name} = {value} was accepted");
    }
    let mut l = layer();
    let refused = l
        .set_integer("mode", 2)
        .and_then(|()| l.do_step(0.0, H).map(|_| ()));
    assert!(refused.is_err(), "mode 2 was accepted");
}

#[test]
fn a_restored_state_continues_bit_exactly() {
    let (mut l, mut d) = (layer(), device());
    gauss_seidel(&mut l, &mut d, 10.0, 40);
    let saved = l.get_state().unwrap();
    let bytes = l.serialize_state(&saved).unwrap();
    let names = [
        "haptic.tau[1]",
        "haptic.tau[2]",
        "passivity.energy",
        "passivity.energy_out",
        "passivity.energy_in",
    ];
    let trace = |l: &mut Layer| -> Vec<u64> {
        let mut out = Vec::new();
        let mut t = 40.0 * H;
        for i in 0..30 {
            let x = f64::from(i) * 1e-4;
            l.set_real("haptic.q[1]", x).unwrap();
            l.set_real("haptic.q[2]", -2.0 * x).unwrap();
            l.set_real("haptic.tau_cmd[1]", 100.0 * x).unwrap();
            l.set_real("haptic.tau_cmd[2]", 3.0).unwrap();
            out.extend(names.iter().map(|n| l.real(n).unwrap().to_bits()));
            l.do_step(t, H).unwrap();
            t += H;
        }
        out
    };
    let first = trace(&mut l);
    l.set_state(&saved).unwrap();
    assert_eq!(trace(&mut l), first, "restored in place");
    let mut other = layer();
    let state = other.deserialize_state(&bytes).unwrap();
    other.set_state(&state).unwrap();
    assert_eq!(
        trace(&mut other),
        first,
        "deserialized into another instance"
    );
}

#[test]
fn a_step_allocates_nothing() {
    let mut l = layer();
    let inputs = l
        .value_references(&[
            "haptic.q[1]",
            "haptic.q[2]",
            "haptic.tau_cmd[1]",
            "haptic.tau_cmd[5]",
        ])
        .unwrap();
    let outputs = l
        .value_references(&["haptic.tau[1]", "passivity.energy", "passivity.energy_out"])
        .unwrap();
    let mut state = l.get_state().unwrap();
    let mut out = [0.0; 3];
    let mut t = 0.0;
    let n = Counting::count_on_this_thread(|| {
        for i in 0..100 {
            let x = f64::from(i) * 1e-4;
            l.set_reals(&inputs, &[x, -x, 50.0 * x, 1.0]).unwrap();
            l.get_state_into(&mut state).unwrap();
            l.get_reals(&outputs, &mut out).unwrap();
            l.do_step(t, H).unwrap();
            t += H;
        }
    });
    assert_eq!(n, 0, "allocations in 100 steps");
    assert!(out.iter().all(|x| x.is_finite()));
}
