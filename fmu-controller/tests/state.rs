//! FMU states of `SharedController.fmu` (canGetAndSetFMUstate, canSerializeFMUstate), driven
//! through fmi_export::Model in a closed loop with a toy plant that follows the controller's own
//! references with a lag and a wobble, so every block (shapers, obstacle filters among the default
//! scenario's obstacles, N_ref, the tension distribution) keeps changing:
//!
//! - run N steps, save, run M more, restore, run M more: identical outputs, bit for bit;
//! - restoring into a fresh instance (parameters set, or not even those) reproduces them too;
//! - with the Clarabel tension solver and the LP reading of the DIB, a rollback in the same instance
//!   is exact as well;
//! - a truncated, corrupted, extended or foreign buffer is refused;
//! - update_outputs and do_step allocate nothing, before and after a restore;
//! - the tension distribution's state carries the ActiveSet warm start.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::collections::HashMap;

use acts_interface::{signals as sig, M};
use fmi_export::{Access, Causality, Context, LogLevel, Model, StepOutcome, Variable};
use fmu_controller::shared::SharedControllerFmu;
use fmu_controller::tension::{Solver, TensionDistribution};
use nalgebra::DMatrix;

// ---- allocation counter (per thread, so parallel tests do not disturb each other) ----

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

/// Communication step (s): not a multiple of the controller's T = 2 ms, so saved states fall
/// between samples and the extrapolated references matter.
const H: f64 = 0.003;

/// Steps before the save: by then a tension bound is active (the ActiveSet warm start is not
/// empty) and the sphere of [`SCENARIO`] is within delta_max of the cables.
const SAVE_AT: usize = 780;

/// The default start with a sphere 0.6 m beside the payload's path (+y).
const SCENARIO: &str = r#"{"start": {"position": [15.0, 0.0, 4.0], "yaw": 0.0},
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

struct Harness {
    fmu: SharedControllerFmu,
    vars: Vec<Variable<SharedControllerFmu>>,
    index: HashMap<String, usize>,
    plant: Plant,
    k: u64,
    /// Heap allocations inside update_outputs and do_step (after initialization).
    allocated: usize,
}

impl Harness {
    fn new() -> Self {
        let ctx = Context::new("state", None, &ignore);
        let vars = SharedControllerFmu::variables();
        let index = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        let mut h = Harness {
            fmu: SharedControllerFmu::new(&ctx).unwrap(),
            vars,
            index,
            plant: Plant {
                p: [0.0; 3],
                yaw: 0.0,
                a: vec![[0.0; 3]; M],
            },
            k: 0,
            allocated: 0,
        };
        h.plant.p = [0, 1, 2].map(|k| h.get(&sig::payload_position(k)));
        h.plant.a = (0..M)
            .map(|i| [0, 1, 2].map(|k| h.get(&sig::quad_position(i, k))))
            .collect();
        h
    }

    fn get(&self, name: &str) -> f64 {
        match &self.vars[self.index[name]].access {
            Access::Real { get, .. } => get(&self.fmu),
            _ => panic!("{name} is not a Real"),
        }
    }

    fn set(&mut self, name: &str, x: f64) {
        match &self.vars[self.index[name]].access {
            Access::Real { set: Some(set), .. } => set(&mut self.fmu, x),
            _ => panic!("{name} is not a settable Real"),
        }
    }

    fn set_int(&mut self, name: &str, x: i32) {
        match &self.vars[self.index[name]].access {
            Access::Integer { set: Some(set), .. } => set(&mut self.fmu, x),
            _ => panic!("{name} is not a settable Integer"),
        }
    }

    fn set_string(&mut self, name: &str, x: &str) {
        match &self.vars[self.index[name]].access {
            Access::String { set: Some(set), .. } => set(&mut self.fmu, x.to_string()),
            _ => panic!("{name} is not a settable String"),
        }
    }

    /// Non-default parameters, so that a restore must bring them along, and a sphere next to the
    /// start, so that the obstacle avoidance acts.
    fn set_parameters(&mut self, clarabel: bool) {
        self.set_string("scenario", SCENARIO);
        self.set("shaper.V", 0.8);
        self.set("shaper.V_rot", 0.4);
        if clarabel {
            self.set_int("tension.solver", 1);
            self.set_int("dib.reading", 1);
        }
    }

    fn initialize(&mut self) {
        let ctx = Context::new("state", None, &ignore);
        self.fmu.initialize(&ctx, 0.0).unwrap();
    }

    /// Every output as bits (Reals) or value (Integers), in value-reference order.
    fn outputs(&self) -> Vec<u64> {
        self.vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| match &v.access {
                Access::Real { get, .. } => get(&self.fmu).to_bits(),
                Access::Integer { get, .. } => get(&self.fmu) as u64,
                Access::Boolean { get, .. } => u64::from(get(&self.fmu)),
                Access::String { .. } => 0,
            })
            .collect()
    }

    /// Operator commands and measured state at t, outputs refreshed (as on the first get after a
    /// set), the plant moved on them, then doStep(t, H). Returns the outputs at t.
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
        let before = allocations();
        self.fmu.update_outputs(t).unwrap();
        self.allocated += allocations() - before;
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
        let ctx = Context::new("state", None, &ignore);
        let before = allocations();
        let outcome = self.fmu.do_step(&ctx, t, H).unwrap();
        self.allocated += allocations() - before;
        assert_eq!(outcome, StepOutcome::Completed);
        self.k += 1;
        out
    }

    fn run(&mut self, steps: usize) -> Vec<Vec<u64>> {
        (0..steps).map(|_| self.step()).collect()
    }

    fn save(&self) -> (Vec<u8>, Plant, u64) {
        let mut bytes = Vec::new();
        self.fmu.save_state(&mut bytes).unwrap();
        (bytes, self.plant.clone(), self.k)
    }

    fn restore(&mut self, (bytes, plant, k): &(Vec<u8>, Plant, u64)) {
        self.fmu.load_state(bytes).unwrap();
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

/// An initialized harness run for `n` steps.
fn running(n: usize, clarabel: bool) -> Harness {
    let mut h = Harness::new();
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

    let mut fresh = Harness::new();
    fresh.set_parameters(false);
    fresh.initialize();
    fresh.restore(&saved);
    assert_eq!(first_difference(&reference, &fresh.run(300)), None);

    // Not even initialized, default parameters: the state brings parameters and mode along.
    let mut bare = Harness::new();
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
    let mut h = Harness::new();
    h.set_parameters(false);
    let saved = h.save();
    let mut fresh = Harness::new();
    fresh.restore(&saved);
    fresh.initialize();
    h.initialize();
    assert_eq!(first_difference(&h.run(200), &fresh.run(200)), None);
    assert_eq!(fresh.get("shaper.V"), 0.8);
}

#[test]
fn truncated_corrupted_or_foreign_buffers_are_refused() {
    let mut h = running(50, false);
    let (bytes, _, _) = h.save();
    let mut flipped = bytes.clone();
    let middle = flipped.len() / 2;
    flipped[middle] ^= 0x10;
    let extended = [bytes.as_slice(), &[0u8]].concat();
    let bad: [(&str, &[u8]); 6] = [
        ("empty", &[]),
        ("truncated by one byte", &bytes[..bytes.len() - 1]),
        ("cut in half", &bytes[..middle]),
        ("one byte flipped", &flipped),
        ("one byte appended", &extended),
        ("foreign", b"SharedCtrl\0st001 but not a state"),
    ];
    for (what, b) in bad {
        assert!(h.fmu.load_state(b).is_err(), "{what} buffer was accepted");
    }
    // The refusals left the instance as it was: it still restores and runs.
    let saved = h.save();
    let first = h.run(20);
    h.restore(&saved);
    assert_eq!(first_difference(&first, &h.run(20)), None);
}

#[test]
fn steps_allocate_nothing_before_or_after_a_restore() {
    let mut h = running(SAVE_AT, false);
    assert_eq!(h.allocated, 0, "update_outputs/do_step allocated");
    let saved = h.save();
    h.restore(&saved);
    h.run(100);
    assert_eq!(
        h.allocated, 0,
        "update_outputs/do_step allocated after a restore"
    );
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
    b.set_state(a.state()).unwrap();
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
    assert!(b.set_state(four.state()).is_err());
}
