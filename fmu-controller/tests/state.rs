//! FMU states of `SharedController.fmu` (canGetAndSetFMUstate, canSerializeFMUstate), driven
//! through the export layer's FMI functions as the shared library exports them
//! (`fmi_export::harness`), in a closed loop with a toy plant that follows the controller's own
//! references with a lag and a wobble, so every block (shapers, obstacle filters among the default
//! world's obstacles, N_ref, the tension distribution) keeps changing:
//!
//! - run N steps, save, run M more, restore, run M more: identical outputs, bit for bit;
//! - restoring into a fresh instance (parameters set, or not even those) reproduces them too;
//! - with the Clarabel tension solver and the LP reading of the DIB, a rollback in the same instance
//!   is exact as well;
//! - a truncated, corrupted, extended or foreign buffer is refused, and so is a well-framed state
//!   whose model part is cut, without changing the instance;
//! - update_outputs, do_step and saving over a saved state (a master's rollback state) allocate
//!   nothing, before and after a restore;
//! - the tension distribution's state carries the ActiveSet warm start;
//! - Initialization Mode restarts the controller at the measured pose instead of rebuilding it:
//!   `SharedController::restart` is `SharedController::new` bit for bit, and the outputs read
//!   there are those of an instance that saw only the last inputs.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use acts_interface::{signals as sig, World, M};
use acts_test_support::alloc::Counting;
use common::measured::{at_rest, follow};
use common::{reframed, refused, restore, serialized_state};
use fmi_export::harness::{FmuState, Harness, Step, Type};
use fmi_export::{Access, Causality, Context, LogLevel, Model};
use fmu_controller::reference::Reading;
use fmu_controller::shared::{
    Measured, Operator, SharedController, SharedControllerFmu, SharedParams,
};
use fmu_controller::tension::{Solver, TensionDistribution};
use nalgebra::{DMatrix, Vector3};

type Fmu = SharedControllerFmu;

// Counted per thread: the other tests of this binary run at the same time.
#[global_allocator]
static A: Counting = Counting;

/// Communication step (s): not a multiple of the controller's T = 2 ms, so saved states fall
/// between samples and the extrapolated references matter.
const H: f64 = 0.003;

/// Steps before the save: by then a tension bound is active (the ActiveSet warm start is not
/// empty) and the sphere of [`WORLD`] is within delta_max of the cables.
const SAVE_AT: usize = 780;

/// The default start with a sphere 0.6 m beside the payload's path (+y).
const WORLD: &str = r#"{"start": {"position": [15.0, 0.0, 4.0], "yaw": 0.0},
    "obstacles": [{"type": "sphere", "centre": [15.0, 2.6, 4.5], "radius": 0.5}]}"#;

fn ignore(_: LogLevel, _: &str) {}

/// The toy plant: payload position and yaw lag the references, quadrotors sit at a_ref with a
/// wobble. Its state is the previous outputs, so a wrong restore shows up in every later step.
#[derive(Clone, Debug, PartialEq)]
struct Plant {
    p: [f64; 3],
    yaw: f64,
    a: Vec<[f64; 3]>,
}

/// A serialized FMU state (fmi2SerializeFMUstate), with the plant and the step it belongs to.
type Saved = (Vec<u8>, Plant, u64);

/// One instance behind the export layer's FMI functions, as an importer drives it, closed with
/// the toy plant.
struct Loop {
    fmu: Harness<Fmu>,
    /// Every output's name and type, in value-reference order.
    outputs: Vec<(String, Type)>,
    /// The value reference of the first output: the first get after the inputs computes them.
    first_output: Vec<u32>,
    plant: Plant,
    k: u64,
    /// Heap allocations inside update_outputs (the first get after the inputs) and do_step, after
    /// initialization.
    allocated: usize,
}

impl Loop {
    fn new() -> Self {
        let fmu = Harness::<Fmu>::instantiate("state", None).unwrap();
        let vars = Fmu::variables();
        let outputs = vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| {
                let ty = match v.access {
                    Access::Real { .. } => Type::Real,
                    Access::Integer { .. } => Type::Integer,
                    Access::Boolean { .. } => Type::Boolean,
                    Access::String { .. } => Type::String,
                };
                (v.name.clone(), ty)
            })
            .collect();
        let first_output = fmu.value_references(&[sig::quad_thrust(0)]).unwrap();
        // The plant starts where the inputs' start values put it (no get before initialization).
        let ctx = Context::new("state", None, &ignore);
        let start = Fmu::new(&ctx).unwrap();
        let at = |name: String| match &vars.iter().find(|v| v.name == name).unwrap().access {
            Access::Real { get, .. } => get(&start),
            _ => panic!("{name} is not a Real"),
        };
        let plant = Plant {
            p: [0, 1, 2].map(|k| at(sig::payload_position(k))),
            yaw: 0.0,
            a: (0..M)
                .map(|i| [0, 1, 2].map(|k| at(sig::quad_position(i, k))))
                .collect(),
        };
        Loop {
            fmu,
            outputs,
            first_output,
            plant,
            k: 0,
            allocated: 0,
        }
    }

    fn get(&mut self, name: &str) -> f64 {
        self.fmu.real(name).unwrap()
    }

    fn set(&mut self, name: &str, x: f64) {
        self.fmu.set_real(name, x).unwrap();
    }

    /// Non-default parameters, so that a restore must bring them along, and a sphere next to the
    /// start, so that the obstacle avoidance acts.
    fn set_parameters(&mut self, clarabel: bool) {
        self.fmu.set_string("world", WORLD).unwrap();
        self.set("shaper.V", 0.8);
        self.set("shaper.V_rot", 0.4);
        if clarabel {
            self.fmu.set_integer("tension.solver", 1).unwrap();
            self.fmu.set_integer("dib.reading", 1).unwrap();
        }
    }

    /// fmi2SetupExperiment at t = 0, fmi2EnterInitializationMode, fmi2ExitInitializationMode.
    fn initialize(&mut self) {
        self.fmu.initialize(0.0, None).unwrap();
    }

    /// Every output as bits (Reals) or value (Integers, Booleans), in value-reference order.
    fn outputs(&mut self) -> Vec<u64> {
        let fmu = &mut self.fmu;
        self.outputs
            .iter()
            .map(|(name, ty)| match ty {
                Type::Real => fmu.real(name).unwrap().to_bits(),
                Type::Integer => fmu.integer(name).unwrap() as u64,
                Type::Boolean => u64::from(fmu.boolean(name).unwrap()),
                Type::String => 0,
            })
            .collect()
    }

    /// Operator commands and measured state at t, outputs read (the first get after the sets
    /// refreshes them), the plant moved on them, then doStep(t, H). Returns the outputs at t.
    fn step(&mut self) -> Vec<u64> {
        let t = self.k as f64 * H;
        let s = 0.4 * t;
        let inputs = [
            (sig::hmn_velocity(0), 0.3 * s.sin()),
            (sig::hmn_velocity(1), 0.2),
            (sig::hmn_velocity(2), 0.1 * s.cos()),
            (sig::hmn_rpy_rate(2), 0.15),
            (sig::HMN_ELEVATION_RATE.to_string(), 0.05 * (2.0 * s).sin()),
            (sig::haptic_q_dot(0), 0.01 * s.cos()),
        ];
        for (name, x) in inputs {
            self.set(&name, x);
        }
        let plant = self.plant.clone();
        for k in 0..3 {
            self.set(&sig::payload_position(k), plant.p[k]);
            self.set(&sig::payload_velocity(k), 0.01 * (t + k as f64).sin());
            for (i, a) in plant.a.iter().enumerate() {
                self.set(&sig::quad_position(i, k), a[k]);
            }
        }
        let q = [(0.5 * plant.yaw).cos(), 0.0, 0.0, (0.5 * plant.yaw).sin()];
        for (k, x) in q.into_iter().enumerate() {
            self.set(&sig::payload_quaternion(k), x);
        }
        let mut thrust = [f64::NAN];
        self.allocated += Counting::count_on_this_thread(|| {
            self.fmu.get_reals(&self.first_output, &mut thrust).unwrap();
        });
        let out = self.outputs();
        for k in 0..3 {
            let p_ref = self.get(&format!("ref.p[{}]", k + 1));
            self.plant.p[k] += 0.3 * (p_ref - self.plant.p[k]);
            for i in 0..M {
                let a_ref = self.get(&format!("quad[{}].a_ref[{}]", i + 1, k + 1));
                self.plant.a[i][k] = a_ref + 1e-3 * (7.0 * t + (i + k) as f64).sin();
            }
        }
        self.plant.yaw += 0.3 * (self.get("ref.rpy[3]") - self.plant.yaw);
        let mut step = None;
        self.allocated += Counting::count_on_this_thread(|| step = Some(self.fmu.do_step(t, H)));
        assert_eq!(step.unwrap().unwrap(), Step::Completed);
        self.k += 1;
        out
    }

    fn run(&mut self, steps: usize) -> Vec<Vec<u64>> {
        (0..steps).map(|_| self.step()).collect()
    }

    /// fmi2GetFMUstate, then fmi2SerializeFMUstate of it.
    fn save(&mut self) -> Saved {
        (serialized_state(&mut self.fmu), self.plant.clone(), self.k)
    }

    fn restore(&mut self, (bytes, plant, k): &Saved) {
        restore(&mut self.fmu, bytes).unwrap();
        self.plant = plant.clone();
        self.k = *k;
    }
}

fn first_difference(a: &[Vec<u64>], b: &[Vec<u64>]) -> Option<(usize, usize)> {
    a.iter()
        .zip(b)
        .enumerate()
        .find_map(|(step, (x, y))| x.iter().zip(y).position(|(u, v)| u != v).map(|j| (step, j)))
}

/// An initialized loop run for `n` steps.
fn running(n: usize, clarabel: bool) -> Loop {
    let mut h = Loop::new();
    h.set_parameters(clarabel);
    h.initialize();
    h.run(n);
    h
}

#[test]
fn rollback_in_the_same_instance_reproduces_the_run_bit_for_bit() {
    let mut h = running(SAVE_AT, false);
    let saved = h.save();
    let first = h.run(300);
    h.restore(&saved);
    let second = h.run(300);
    assert_eq!(first_difference(&first, &second), None);
    // The run did move: the references and tensions changed over the M steps.
    assert_ne!(first[0], first[299]);
}

#[test]
fn restore_into_a_fresh_instance_reproduces_the_run() {
    let mut h = running(SAVE_AT, false);
    let saved = h.save();
    let reference = h.run(300);

    let mut fresh = Loop::new();
    fresh.set_parameters(false);
    fresh.initialize();
    fresh.restore(&saved);
    assert_eq!(first_difference(&reference, &fresh.run(300)), None);

    // Not even initialized, default parameters: the state brings parameters and mode along.
    let mut bare = Loop::new();
    bare.restore(&saved);
    assert_eq!(first_difference(&reference, &bare.run(300)), None);
}

#[test]
fn rollback_with_the_clarabel_solvers_is_exact_in_the_same_instance() {
    let mut h = running(100, true);
    let saved = h.save();
    let first = h.run(100);
    h.restore(&saved);
    assert_eq!(first_difference(&first, &h.run(100)), None);
}

#[test]
fn a_state_saved_before_initialization_restores_the_parameters() {
    let mut h = Loop::new();
    h.set_parameters(false);
    let saved = h.save();
    let mut fresh = Loop::new();
    fresh.restore(&saved);
    fresh.initialize();
    h.initialize();
    assert_eq!(first_difference(&h.run(200), &fresh.run(200)), None);
    assert_eq!(fresh.get("shaper.V"), 0.8);
}

#[test]
fn truncated_corrupted_or_foreign_buffers_are_refused() {
    let mut h = running(50, false);
    let saved = h.save();
    let bytes = &saved.0;
    let mut flipped = bytes.clone();
    let middle = flipped.len() / 2;
    flipped[middle] ^= 0x10;
    let extended = [bytes.as_slice(), &[0u8]].concat();
    // An intact frame (checksum over what is left) around a model part one byte short: only the
    // model can tell, and must refuse it before it changes anything.
    let cut = reframed(bytes, |b| b.truncate(b.len() - 1));
    let bad: [(&str, &[u8]); 7] = [
        ("empty", &[]),
        ("truncated by one byte", &bytes[..bytes.len() - 1]),
        ("cut in half", &bytes[..middle]),
        ("one byte flipped", &flipped),
        ("one byte appended", &extended),
        ("foreign", b"SharedCtrl\0st001 but not a state"),
        ("model part cut in an intact frame", &cut),
    ];
    for (what, b) in bad {
        let said = refused(&mut h.fmu, b, what);
        // The layer refuses what its frame tells; the cut model part only the model can see.
        let by_the_model = said.contains("fmi2SetFMUstate: restoring the state");
        assert_eq!(
            by_the_model,
            what.starts_with("model part"),
            "{what}: {said}"
        );
    }
    // The refusals left the instance as it was: it runs on as from the state saved before them.
    let first = h.run(20);
    h.restore(&saved);
    assert_eq!(first_difference(&first, &h.run(20)), None);
}

/// fmi2GetFMUstate over `state` after every one of `steps` steps, as a master keeping a rollback
/// state does: the heap allocations of each save.
fn saves_over(h: &mut Loop, state: &mut FmuState, steps: usize) -> Vec<usize> {
    (0..steps)
        .map(|_| {
            h.step();
            Counting::count_on_this_thread(|| h.fmu.get_state_into(state).unwrap())
        })
        .collect()
}

#[test]
fn steps_and_saves_over_a_saved_state_allocate_nothing_before_or_after_a_restore() {
    // Clarabel's solves allocate (its steps are not checked), its saves must not.
    for clarabel in [false, true] {
        let mut h = running(SAVE_AT, clarabel);
        let steps_checked = !clarabel;
        assert!(
            !steps_checked || h.allocated == 0,
            "update_outputs/do_step allocated"
        );
        // The ActiveSet warm start is not empty by SAVE_AT: its slice is saved too.
        let mut state = h.fmu.get_state().unwrap();
        let per_save = saves_over(&mut h, &mut state, 100);
        assert!(
            per_save.iter().all(|&n| n == 0),
            "allocations per save: {per_save:?}"
        );
        let saved = h.save();
        h.restore(&saved);
        h.run(100);
        let per_save = saves_over(&mut h, &mut state, 100);
        assert!(
            per_save.iter().all(|&n| n == 0),
            "allocations per save after a restore: {per_save:?}"
        );
        assert!(
            !steps_checked || h.allocated == 0,
            "update_outputs/do_step allocated after a restore"
        );
        h.fmu.free_state(state).unwrap();
    }
}

#[test]
fn the_tension_state_carries_the_active_set_warm_start() {
    // One task row (sum of tensions = w_r) and three cables, two of them held at t_max = 2 N.
    let w = DMatrix::from_row_slice(1, 3, &[1.0, 1.0, 1.0]);
    let (t_min, t_max) = ([0.0; 3], [2.0, 2.0, 10.0]);
    let mut a = TensionDistribution::with_task_dim(1, 3, Solver::ActiveSet).unwrap();
    let t = a.solve(&w, &[11.0], &t_min, &t_max, 0.5).tensions.to_vec();
    for (t_i, expected) in t.iter().zip([2.0, 2.0, 7.0]) {
        assert!((t_i - expected).abs() < 1e-12, "t_r = {t:?}");
    }
    assert_eq!(a.active_set().len(), 2);
    let mut b = TensionDistribution::with_task_dim(1, 3, Solver::ActiveSet).unwrap();
    b.set_state(a.state().owned()).unwrap();
    assert_eq!(b.state(), a.state());
    assert_eq!(b.active_set(), a.active_set());
    let next = |d: &mut TensionDistribution| {
        let r = d.solve(&w, &[10.5], &t_min, &t_max, 0.5);
        (
            r.tensions.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            r.iterations,
        )
    };
    assert_eq!(next(&mut a), next(&mut b));
    // A state for more cables is refused.
    let four = TensionDistribution::with_task_dim(1, 4, Solver::ActiveSet).unwrap();
    assert!(b.set_state(four.state().owned()).is_err());
}

/// One controller period at t (s): the measurement follows the references with small errors, the
/// operator pushes and yaws; evaluate, then advance by T. Returns the outputs' bits.
fn period(c: &mut SharedController, t: f64) -> Vec<u8> {
    let mut measured = Measured::at_rest(M);
    follow(&mut measured, c, t);
    let operator = Operator {
        p_dot: Vector3::new(0.2, 0.3 * (0.5 * t).sin(), 0.05),
        rpy_rate: Vector3::new(0.0, 0.0, 0.1),
        eta_rate: 0.05 * t.cos(),
        ..Operator::default()
    };
    c.evaluate(&measured, &operator);
    let t_s = c.params.t_s;
    c.step(t, t_s, &operator).unwrap();
    bincode::serialize(&c.out).unwrap()
}

#[test]
fn restart_is_new_bit_for_bit() {
    let obstacles = World::from_json(WORLD).unwrap().obstacles;
    let solvers = [
        (Solver::ActiveSet, Reading::Box),
        (Solver::Clarabel, Reading::Lp),
        (Solver::ClarabelReduced, Reading::Box),
    ];
    for (solver, reading) in solvers {
        let mut params = SharedParams::nominal(M);
        params.solver = solver;
        params.dib.reading = reading;
        let start = at_rest(M, Vector3::new(15.0, 0.0, 4.0), 0.0);
        let mut restarted = SharedController::new(params.clone(), &obstacles, 0.0, &start).unwrap();
        // Every block's memory in use: the payload moving and turning, the commands changing.
        let t_s = params.t_s;
        for k in 0..400 {
            period(&mut restarted, k as f64 * t_s);
        }
        let (t_0, there) = (0.7, at_rest(M, Vector3::new(15.2, 0.3, 4.1), 0.3));
        restarted.restart(t_0, &there).unwrap();
        let mut fresh = SharedController::new(params, &obstacles, t_0, &there).unwrap();
        let state = |c: &SharedController| bincode::serialize(&c.state()).unwrap();
        let same = state(&restarted) == state(&fresh);
        assert!(same, "{solver:?}, {reading:?}: states differ");
        for k in 0..300 {
            let t = t_0 + k as f64 * t_s;
            let (a, b) = (period(&mut restarted, t), period(&mut fresh, t));
            assert!(
                a == b,
                "{solver:?}, {reading:?}: outputs differ at period {k}"
            );
        }
        assert!(state(&restarted) == state(&fresh));
    }
}

#[test]
fn initialization_mode_outputs_are_those_of_the_last_inputs() {
    // A master's fixed point moves the measured pose between reads; what it reads last must be
    // what an instance that saw only the last pose gives, and so must the run from there.
    let pose = |h: &mut Loop, dx: f64, yaw: f64| {
        let p = h.plant.p;
        h.set(&sig::payload_position(0), p[0] + dx);
        let q = [(0.5 * yaw).cos(), 0.0, 0.0, (0.5 * yaw).sin()];
        for (k, x) in q.into_iter().enumerate() {
            h.set(&sig::payload_quaternion(k), x);
        }
        h.set(&sig::hmn_velocity(0), 0.2);
    };
    let enter = |h: &mut Loop| {
        h.fmu.setup_experiment(0.0, None).unwrap();
        h.fmu.enter_initialization_mode().unwrap();
    };
    let mut moved = Loop::new();
    moved.set_parameters(false);
    enter(&mut moved);
    pose(&mut moved, 0.05, 0.1);
    let first = moved.outputs();
    pose(&mut moved, -0.02, 0.2);
    let last = moved.outputs();
    let mut direct = Loop::new();
    direct.set_parameters(false);
    enter(&mut direct);
    pose(&mut direct, -0.02, 0.2);
    assert_ne!(first, last);
    assert_eq!(direct.outputs(), last);
    for h in [&mut moved, &mut direct] {
        h.fmu.exit_initialization_mode().unwrap();
    }
    assert_eq!(first_difference(&moved.run(100), &direct.run(100)), None);
}
