//! Tests of the input shaper (paper Appendix A): the equations' guarantees (limits, range, C2
//! smoothness with a jerk bound that follows from the filter, convergence) checked over many random
//! inputs, and the FMU model driven directly through `fmi_export::Model` and, for its saved states,
//! through the export layer's FMI functions (`fmi_export::harness`).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use common::random::Rng;
use common::{reframed, refused, restore, serialized_state, step};
use fmi_export::harness::Harness;
use fmi_export::{Access, Causality, Context, LogLevel, Model, StepOutcome, Variable};
use fmu_controller::input_shaper::lowpass::{v_ddot_bound, v_dot_bound};
use fmu_controller::input_shaper::range_limit::max_next_rate;
use fmu_controller::input_shaper::{
    InputShaperFmu, RangeActivity, RangeLimiter, RangeParams, RangeState, Saturation, Tracker,
    TrackingParams, TrackingState,
};
use fmu_controller::tension::TensionDistributionFmu;
use nalgebra::Vector3;

/// A piecewise-constant command: random hold times, magnitudes up to 3 x `limit`, some zero, some
/// absurdly large (the DIB output is not bounded).
struct Command {
    value: Vector3<f64>,
    left: f64,
}

impl Command {
    fn new() -> Self {
        Command {
            value: Vector3::zeros(),
            left: 0.0,
        }
    }
    fn next(&mut self, rng: &mut Rng, limit: f64, dt: f64) -> Vector3<f64> {
        if self.left <= 0.0 {
            self.left = rng.uniform(0.02, 2.0);
            let magnitude = match rng.next_u64() % 8 {
                0 => 0.0,
                1 => 1e6 * limit,
                _ => rng.uniform(0.0, 3.0) * limit,
            };
            self.value = rng.unit_vector() * magnitude;
        }
        self.left -= dt;
        self.value
    }
}

fn random_tracking_params(rng: &mut Rng) -> TrackingParams {
    TrackingParams {
        k_r: rng.uniform(0.5, 5.0),
        v_max: rng.uniform(0.1, 2.0),
        a_max: rng.uniform(0.1, 3.0),
        tau: rng.uniform(0.05, 0.5),
        t_s: rng.pick(&[1e-3, 2e-3, 5e-3]),
    }
}

/// Jerk bound of Eq. 48 away from the velocity bound (m/s^3): with `c = a_LP + k_r (v_LP - v_ref)`,
/// `|dc/dt| <= sup|v_ddot_LP| + k_r (sup|v_dot_LP| + A)`, the filter bounds taken for `||u|| <= V`
/// (the clipped command), and the projection onto the A-ball does not increase differences.
fn tracking_jerk_bound(p: &TrackingParams) -> f64 {
    v_ddot_bound(p.v_max, p.tau) + p.k_r * (v_dot_bound(p.v_max, p.tau) + p.a_max)
}

#[test]
fn tracking_respects_v_and_a_and_is_c2_over_random_commands() {
    let mut velocity_engaged = 0usize;
    for seed in 0..48u64 {
        let mut rng = Rng(seed);
        let p = random_tracking_params(&mut rng);
        let x_0 = Vector3::new(rng.uniform(-5.0, 5.0), 0.0, 1.0);
        let mut tracker = Tracker::new(p, TrackingState::at_rest(x_0)).unwrap();
        let mut cmd = Command::new();
        let jerk = tracking_jerk_bound(&p);
        let mut prev: Option<(Vector3<f64>, Saturation)> = None;
        let n = (12.0 / p.t_s) as usize;
        for _ in 0..n {
            let s = tracker.sample(&cmd.next(&mut rng, p.v_max, p.t_s));
            assert!(
                s.v_ref.norm() <= p.v_max * (1.0 + 1e-12),
                "seed {seed}: |v| = {}",
                s.v_ref.norm()
            );
            assert!(
                s.a_ref.norm() <= p.a_max * (1.0 + 1e-12),
                "seed {seed}: |a| = {}",
                s.a_ref.norm()
            );
            assert!(s.x_ref.iter().all(|x| x.is_finite()));
            if let Some((a_prev, sat_prev)) = prev {
                let smooth =
                    sat_prev != Saturation::Velocity && s.saturation != Saturation::Velocity;
                let da: f64 = (s.a_ref - a_prev).norm();
                if smooth {
                    assert!(
                        da <= jerk * p.t_s * (1.0 + 1e-9) + 1e-12,
                        "seed {seed}: jerk {} > bound {jerk}",
                        da / p.t_s
                    );
                }
            }
            let engaged = s.saturation == Saturation::Velocity
                && prev.is_some_and(|(_, sat)| sat != Saturation::Velocity);
            velocity_engaged += usize::from(engaged);
            prev = Some((s.a_ref, s.saturation));
        }
        // Continuity between samples: the state at the end of one sample interval is the next one.
        let s = tracker.sample(&Vector3::zeros());
        let end = s.at(p.t_s);
        let next = tracker.sample(&Vector3::zeros());
        assert!((end.x_ref - next.x_ref).norm() < 1e-12);
        assert!((end.v_ref - next.v_ref).norm() < 1e-12);
    }
    // The clip before the filter makes the velocity bound a rare safety net, not the normal regime
    // (measured: 4 engagements in these 48 runs of 12 s, each a step in a_ref below 4 % of A).
    assert!(
        velocity_engaged <= 12,
        "velocity bound engaged {velocity_engaged} times"
    );
}

#[test]
fn tracking_converges_to_a_constant_command() {
    let p = TrackingParams::default();
    for u in [
        Vector3::new(0.3, -0.2, 0.1),
        Vector3::new(4.0, 3.0, 0.0), // beyond V: converges to V in its direction
        Vector3::zeros(),
    ] {
        let mut tracker = Tracker::new(p, TrackingState::at_rest(Vector3::zeros())).unwrap();
        let mut last = tracker.sample(&u);
        for _ in 0..(30.0 / p.t_s) as usize {
            last = tracker.sample(&u);
        }
        let target = if u.norm() > p.v_max {
            u * (p.v_max / u.norm())
        } else {
            u
        };
        assert!(
            (last.v_ref - target).norm() < 1e-9,
            "{u}: v_ref = {}",
            last.v_ref
        );
        assert!(last.a_ref.norm() < 1e-9);
        assert_eq!(last.saturation, Saturation::None);
        // The position ramps at the commanded velocity.
        let later = (0..1000).fold(last, |_, _| tracker.sample(&u));
        let travelled = later.x_ref - last.x_ref;
        assert!((travelled - target * (1000.0 * p.t_s)).norm() < 1e-9);
    }
}

#[test]
fn tracking_turns_at_full_speed_without_freezing() {
    // Commands beyond V that turn by 45 degrees: the paper's sat alone would leave v_ref stuck.
    let p = TrackingParams::default();
    let mut tracker = Tracker::new(p, TrackingState::at_rest(Vector3::zeros())).unwrap();
    let first = Vector3::new(3.0 * p.v_max, 0.0, 0.0);
    for _ in 0..10_000 {
        tracker.sample(&first);
    }
    let turned = Vector3::new(2.0, 2.0, 0.0) * p.v_max;
    let mut last = tracker.sample(&turned);
    for _ in 0..20_000 {
        last = tracker.sample(&turned);
    }
    let want = turned.normalize() * p.v_max;
    assert!((last.v_ref - want).norm() < 1e-6, "v_ref = {}", last.v_ref);
}

#[test]
fn tracking_handles_zero_and_non_finite_commands() {
    let p = TrackingParams::default();
    let mut tracker = Tracker::new(p, TrackingState::at_rest(Vector3::new(1.0, 2.0, 3.0))).unwrap();
    for u in [
        Vector3::zeros(),
        Vector3::new(f64::NAN, 0.0, 0.0),
        Vector3::repeat(f64::INFINITY),
    ] {
        for _ in 0..100 {
            let s = tracker.sample(&u);
            assert_eq!(s.x_ref, Vector3::new(1.0, 2.0, 3.0));
            assert_eq!(s.v_ref, Vector3::zeros());
            assert_eq!(s.a_ref, Vector3::zeros());
        }
    }
    let bad = TrackingParams { v_max: 0.0, ..p };
    assert!(Tracker::new(bad, TrackingState::at_rest(Vector3::zeros())).is_err());
}

fn random_range_params(rng: &mut Rng) -> RangeParams {
    let eta_min = rng.uniform(0.05, 0.6);
    RangeParams {
        k_eta: rng.uniform(0.5, 5.0),
        eta_min,
        eta_max: eta_min + rng.uniform(0.05, 0.9),
        eta_dot_max: rng.uniform(0.05, 1.0),
        eta_ddot_max: rng.uniform(0.05, 2.0),
        tau: rng.uniform(0.05, 0.5),
        t_s: rng.pick(&[1e-3, 2e-3, 5e-3]),
    }
}

/// The largest `eta` reached within one sample interval, the acceleration held.
fn peak_within(eta: f64, w: f64, a: f64, t_s: f64) -> (f64, f64) {
    let mut hi = eta.max(eta + w * t_s + 0.5 * a * t_s * t_s);
    let mut lo = eta.min(eta + w * t_s + 0.5 * a * t_s * t_s);
    if a != 0.0 {
        let t_turn = -w / a;
        if t_turn > 0.0 && t_turn < t_s {
            let turn = eta + w * t_turn + 0.5 * a * t_turn * t_turn;
            hi = hi.max(turn);
            lo = lo.min(turn);
        }
    }
    (lo, hi)
}

#[test]
fn range_limit_holds_range_rate_and_acceleration_over_random_commands() {
    for seed in 100..164u64 {
        let mut rng = Rng(seed);
        let p = random_range_params(&mut rng);
        let eta_0 = rng.uniform(p.eta_min, p.eta_max);
        let mut limiter = RangeLimiter::new(p, RangeState::at_rest(eta_0)).unwrap();
        let mut cmd = Command::new();
        let jerk = v_ddot_bound(p.eta_dot_max, p.tau)
            + p.k_eta * (v_dot_bound(p.eta_dot_max, p.tau) + p.eta_ddot_max);
        let mut prev: Option<(f64, bool)> = None;
        for _ in 0..(15.0 / p.t_s) as usize {
            let u = cmd.next(&mut rng, p.eta_dot_max, p.t_s).x;
            let s = limiter.sample(u);
            let (lo, hi) = peak_within(s.eta_des, s.eta_dot_des, s.eta_ddot_des, p.t_s);
            assert!(
                lo >= p.eta_min - 1e-12 && hi <= p.eta_max + 1e-12,
                "seed {seed}: eta in [{lo}, {hi}]"
            );
            assert!(s.eta_dot_des.abs() <= p.eta_dot_max * (1.0 + 1e-12));
            assert!(
                s.eta_ddot_des.abs() <= p.eta_ddot_max * (1.0 + 1e-12),
                "seed {seed}: {s:?} {p:?}"
            );
            // Away from the range limit and the rate bound, the output is as smooth as Eq. 48's.
            let next_rate = (s.eta_dot_des + p.t_s * s.eta_ddot_des).abs();
            let smooth =
                s.activity != RangeActivity::Range && next_rate < p.eta_dot_max * (1.0 - 1e-9);
            if let Some((a_prev, smooth_prev)) = prev {
                if smooth && smooth_prev {
                    let da = (s.eta_ddot_des - a_prev).abs();
                    assert!(
                        da <= jerk * p.t_s * (1.0 + 1e-9) + 1e-12,
                        "seed {seed}: jerk {}",
                        da / p.t_s
                    );
                }
            }
            prev = Some((s.eta_ddot_des, smooth));
        }
    }
}

/// Commanded into a bound at full speed: brakes bang-bang at -eta_ddot_max and stops at the bound,
/// without overshoot, reversal or chatter.
#[test]
fn range_limit_stops_before_the_bounds_at_full_speed() {
    let p = RangeParams::default();
    let mut limiter = RangeLimiter::new(p, RangeState::at_rest(p.eta_min)).unwrap();
    for (command, bound) in [(10.0_f64, p.eta_max), (-10.0, p.eta_min)] {
        let dir: f64 = command.signum();
        let (mut braking, mut full_brake, mut top_speed) = (0usize, 0usize, 0.0_f64);
        let mut last = limiter.sample(command);
        for _ in 0..(20.0 / p.t_s) as usize {
            let s = limiter.sample(command);
            assert!(
                dir * (s.eta_des - last.eta_des) >= -1e-15,
                "moved backwards"
            );
            assert!(
                dir * (s.eta_des - bound) <= 1e-12,
                "crossed the bound: {}",
                s.eta_des
            );
            assert!(dir * s.eta_dot_des >= -1e-12, "reversed: {}", s.eta_dot_des);
            top_speed = top_speed.max(s.eta_dot_des.abs());
            if s.activity == RangeActivity::Range {
                braking += 1;
                full_brake += usize::from((s.eta_ddot_des + dir * p.eta_ddot_max).abs() < 1e-9);
            }
            last = s;
        }
        assert!(
            (top_speed - p.eta_dot_max).abs() < 1e-9,
            "never reached full speed"
        );
        // Bang-bang: the braking phase is at full deceleration, eta_dot_max/eta_ddot_max long.
        let expected = (p.eta_dot_max / p.eta_ddot_max / p.t_s) as usize;
        assert!(
            full_brake + 2 >= expected,
            "{full_brake} full-brake samples, expected {expected}"
        );
        assert!(
            (last.eta_des - bound).abs() < 1e-9,
            "stopped at {} not at {bound}",
            last.eta_des
        );
        assert!(last.eta_dot_des.abs() < 1e-9 && last.eta_ddot_des.abs() < 1e-9);
        assert!(braking >= full_brake);
    }
}

#[test]
fn range_limit_converges_to_a_constant_rate_inside_the_range() {
    let p = RangeParams::default();
    let mut limiter = RangeLimiter::new(p, RangeState::at_rest(p.eta_min)).unwrap();
    let u = 0.5 * p.eta_dot_max;
    let mut s = limiter.sample(u);
    for _ in 0..3000 {
        s = limiter.sample(u);
    }
    assert!((s.eta_dot_des - u).abs() < 1e-6, "rate {}", s.eta_dot_des);
    assert_eq!(s.activity, RangeActivity::Free);
}

#[test]
fn max_next_rate_is_the_exact_discrete_stopping_rule() {
    // From rest with room for exactly one full-brake stop sequence of n steps: a T^2 n(n+1)/2.
    let (a, t) = (0.7, 1e-3);
    for n in 0..50u32 {
        let nf = f64::from(n);
        let room = a * t * t * (nf + 1.0) * (nf + 2.0) / 2.0;
        let q = max_next_rate(room, 0.0, a, t);
        assert!((q - (nf + 1.0) * a * t).abs() < 1e-12, "n={n}: {q}");
    }
    assert!(max_next_rate(0.0, 0.0, a, t).abs() < 1e-15);
    assert!(max_next_rate(-1e-3, 0.0, a, t) < 0.0);
    assert!(RangeLimiter::new(
        RangeParams {
            eta_min: 1.0,
            eta_max: 0.5,
            ..RangeParams::default()
        },
        RangeState::at_rest(0.7)
    )
    .is_err());
}

// ---- The FMU model, driven through fmi_export::Model ----

fn ignore(_: LogLevel, _: &str) {}

/// Drives the model as the export layer does: a set of a (fixed) parameter makes the model rebuild
/// once before it is initialized.
struct Driver {
    vars: Vec<Variable<InputShaperFmu>>,
    model: InputShaperFmu,
    rebuild_pending: bool,
}

impl Driver {
    fn new() -> Self {
        let ctx = Context::new("test", None, &ignore);
        Driver {
            vars: InputShaperFmu::variables(),
            model: InputShaperFmu::new(&ctx).unwrap(),
            rebuild_pending: false,
        }
    }
    fn var(&self, name: &str) -> &Variable<InputShaperFmu> {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }
    fn get(&self, name: &str) -> f64 {
        match &self.var(name).access {
            Access::Real { get, .. } => get(&self.model),
            _ => panic!("{name} is not Real"),
        }
    }
    fn set(&mut self, name: &str, x: f64) {
        let model = &mut self.model;
        let var = self.vars.iter().find(|v| v.name == name).unwrap();
        match &var.access {
            Access::Real { set: Some(set), .. } => set(model, x),
            _ => panic!("{name} is not a settable Real"),
        }
        self.rebuild_pending |= var.causality == Causality::Parameter;
    }
    fn initialize(&mut self, t_0: f64) -> Result<(), String> {
        let ctx = Context::new("test", None, &ignore);
        if self.rebuild_pending {
            self.model.rebuild(&ctx, t_0)?;
            self.rebuild_pending = false;
        }
        self.model.initialize(&ctx, t_0)
    }
    fn step(&mut self, t: f64, h: f64) {
        let ctx = Context::new("test", None, &ignore);
        assert_eq!(
            self.model.do_step(&ctx, t, h).unwrap(),
            StepOutcome::Completed
        );
    }
    fn outputs(&self) -> Vec<f64> {
        self.vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| self.get(&v.name))
            .collect()
    }
}

#[test]
fn fmu_declares_its_interface() {
    let info = InputShaperFmu::info();
    assert_eq!(info.model_name, "InputShaper");
    assert_eq!(info.model_identifier, "InputShaper");
    assert!(info.variable_step);
    let d = Driver::new();
    let names: Vec<_> = d.vars.iter().map(|v| v.name.as_str()).collect();
    for n in [
        "k_r",
        "V",
        "A",
        "tau_r",
        "T",
        "x_0[1]",
        "k_eta",
        "eta_min",
        "eta_max",
        "eta_dot_max",
        "eta_ddot_max",
        "tau_eta",
        "eta_0",
        "v_cmd[1]",
        "v_cmd[3]",
        "eta_dot_cmd",
        "x_ref[1]",
        "v_ref[2]",
        "a_ref[3]",
        "eta_des",
        "eta_dot_des",
        "eta_ddot_des",
    ] {
        assert!(names.contains(&n), "missing {n}");
    }
    let mut unique = names.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), names.len(), "duplicate names");
    for v in &d.vars {
        assert!(v.unit.is_some(), "{} has no unit", v.name);
        if v.causality == Causality::Output {
            assert_eq!(
                v.depends_on,
                Some(vec![]),
                "{} must not feed through",
                v.name
            );
        }
    }
    assert_eq!(d.var("eta_min").display_unit.as_deref(), Some("deg"));
    assert_eq!(d.outputs().len(), 12);
}

#[test]
fn fmu_matches_the_components_and_does_not_feed_through() {
    let mut d = Driver::new();
    d.set("x_0[2]", 1.5);
    d.set("eta_0", 0.5);
    d.initialize(0.0).unwrap();
    assert_eq!(d.get("x_ref[2]"), 1.5);
    assert_eq!(d.get("eta_des"), 0.5);

    let params = TrackingParams::default();
    let mut tracker =
        Tracker::new(params, TrackingState::at_rest(Vector3::new(0.0, 1.5, 0.0))).unwrap();
    let h = 0.01;
    let u = Vector3::new(0.2, -0.1, 0.4);
    let mut t = 0.0;
    let mut last = None;
    for k in 0..300 {
        let before = d.outputs();
        d.set("v_cmd[1]", u.x);
        d.set("v_cmd[2]", u.y);
        d.set("v_cmd[3]", u.z);
        d.set("eta_dot_cmd", 0.1);
        d.model.update_outputs(t).unwrap();
        for (x, y) in before.iter().zip(d.outputs()) {
            // Equal up to the rounding of t = (k+1) h against the step's own t + h.
            assert!(
                (x - y).abs() <= 1e-14 * (1.0 + x.abs()),
                "step {k}: outputs changed with the inputs"
            );
        }
        d.step(t, h);
        t = (k + 1) as f64 * h;
        for _ in 0..10 {
            last = Some(tracker.sample(&u));
        }
    }
    // Ten samples per step: the output at t is the last sample advanced by one T.
    let want = last.unwrap().at(params.t_s);
    for i in 0..3 {
        let n = i + 1;
        assert!((d.get(&format!("x_ref[{n}]")) - want.x_ref[i]).abs() < 1e-12);
        assert!((d.get(&format!("v_ref[{n}]")) - want.v_ref[i]).abs() < 1e-12);
        assert!((d.get(&format!("a_ref[{n}]")) - want.a_ref[i]).abs() < 1e-12);
    }
    assert!(d.get("eta_des") > 0.5 && d.get("eta_dot_des") > 0.0);
}

/// Outputs at common communication points do not depend on h, multiple of T or not.
#[test]
fn fmu_step_size_does_not_change_the_trajectory() {
    let run = |h: f64| {
        let mut d = Driver::new();
        d.initialize(0.0).unwrap();
        let mut out = Vec::new();
        let n = (2.0 / h).round() as usize;
        for k in 0..n {
            let t = k as f64 * h;
            // Inputs change every 0.5 s, a communication point of every h used below.
            let phase = (t / 0.5 + 1e-9).floor();
            d.set("v_cmd[1]", if phase as i64 % 2 == 0 { 0.4 } else { -0.3 });
            d.set("eta_dot_cmd", 0.2);
            d.step(t, h);
            let t_end = (k + 1) as f64 * h;
            if ((t_end / 0.1).round() * 0.1 - t_end).abs() < 1e-9 {
                out.push(d.outputs());
            }
        }
        out
    };
    let reference = run(0.1);
    for h in [0.01, 0.0125, 0.02, 0.05] {
        let other = run(h);
        assert_eq!(other.len(), reference.len());
        for (a, b) in reference.iter().zip(&other) {
            for (x, y) in a.iter().zip(b) {
                assert!((x - y).abs() < 1e-9, "h = {h}: {x} vs {y}");
            }
        }
    }
    // h = 0.0125 is not a multiple of T = 1 ms: the output between samples is exact too.
}

// ---- The FMU through the export layer's FMI functions, as an importer drives it ----

/// Every output, in value-reference order.
fn outputs(h: &mut Harness<InputShaperFmu>) -> Vec<f64> {
    let names: Vec<String> = InputShaperFmu::variables()
        .into_iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name)
        .collect();
    let vrs = h.value_references(&names).unwrap();
    let mut out = vec![f64::NAN; vrs.len()];
    h.get_reals(&vrs, &mut out).unwrap();
    out
}

/// Every f64 `from` in a state's model part replaced by `to`.
fn replace_f64(body: &mut [u8], from: f64, to: f64) {
    let mut replaced = 0;
    for at in 0..body.len() - 7 {
        if body[at..at + 8] == from.to_le_bytes() {
            body[at..at + 8].copy_from_slice(&to.to_le_bytes());
            replaced += 1;
        }
    }
    assert!(replaced > 0, "{from} is not in the state");
}

#[test]
fn fmu_state_round_trips() {
    let mut d = Harness::<InputShaperFmu>::instantiate("test", None).unwrap();
    d.set_real("V", 0.8).unwrap();
    d.initialize(0.0, None).unwrap();
    d.set_real("v_cmd[1]", 1.0).unwrap();
    d.set_real("eta_dot_cmd", -0.3).unwrap();
    for k in 0..50 {
        step(&mut d, k as f64 * 0.02, 0.02);
    }
    let saved = serialized_state(&mut d);
    let run_on = |d: &mut Harness<InputShaperFmu>| {
        d.set_real("v_cmd[2]", -0.5).unwrap();
        for k in 50..100 {
            step(d, k as f64 * 0.02, 0.02);
        }
        outputs(d)
    };
    let first = run_on(&mut d);
    restore(&mut d, &saved).unwrap();
    d.set_real("v_cmd[2]", 0.0).unwrap();
    let second = run_on(&mut d);
    assert_eq!(first, second);
    assert_eq!(d.real("V").unwrap(), 0.8);
    // Into a fresh instance too.
    let mut fresh = Harness::<InputShaperFmu>::instantiate("test", None).unwrap();
    restore(&mut fresh, &saved).unwrap();
    fresh.set_real("v_cmd[2]", 0.0).unwrap();
    assert_eq!(run_on(&mut fresh), first);
    // Foreign, short and long buffers are refused and leave the state alone.
    let before = outputs(&mut d);
    refused(&mut d, &saved[..saved.len() - 1], "truncated");
    refused(&mut d, &[saved.as_slice(), &[0u8]].concat(), "extended");
    refused(&mut d, b"not a state at all", "foreign");
    let mut other = Harness::<TensionDistributionFmu>::instantiate("test", None).unwrap();
    refused(&mut d, &serialized_state(&mut other), "other model's");
    // A well-framed state whose shapers the checked constructors refuse (T = -1 s; 2 ms restores).
    let t_s = TrackingParams::default().t_s;
    let negative = reframed(&saved, |b| replace_f64(b, t_s, -1.0));
    let said = refused(&mut d, &negative, "negative T");
    assert!(said.contains("T must be finite and > 0"), "{said}");
    assert_eq!(before, outputs(&mut d));
    assert_eq!(d.real("T").unwrap(), t_s);
    restore(&mut fresh, &reframed(&saved, |b| replace_f64(b, t_s, 2e-3))).unwrap();
    assert_eq!(fresh.real("T").unwrap(), 2e-3);
}

#[test]
fn fmu_refuses_bad_parameters_and_absurd_steps() {
    let mut d = Driver::new();
    d.set("eta_0", 1.5); // above the default eta_max of 75 deg
    assert!(d.initialize(0.0).unwrap_err().contains("eta_0"));
    let mut d = Driver::new();
    d.set("A", -1.0);
    assert!(d.initialize(0.0).is_err());
    let mut d = Driver::new();
    d.initialize(0.0).unwrap();
    let ctx = Context::new("test", None, &ignore);
    assert!(d.model.do_step(&ctx, 0.0, 1e9).is_err());
}
