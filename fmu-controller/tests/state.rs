//! FMU states of `SharedController.fmu` (canGetAndSetFMUstate, canSerializeFMUstate), driven
//! through the export layer's FMI functions (`fmi_export::abi`, as the shared library exports them)
//! in a closed loop with a toy plant that follows the controller's own references with a lag and a
//! wobble, so every block (shapers, obstacle filters among the default world's obstacles, N_ref,
//! the tension distribution) keeps changing:
//!
//! - run N steps, save, run M more, restore, run M more: identical outputs, bit for bit;
//! - restoring into a fresh instance (parameters set, or not even those) reproduces them too;
//! - with the Clarabel tension solver and the LP reading of the DIB, a rollback in the same instance
//!   is exact as well;
//! - a truncated, corrupted, extended or foreign buffer is refused, and so is a well-framed state
//!   whose model part is cut, without changing the instance;
//! - update_outputs and do_step allocate nothing, before and after a restore;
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

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::collections::HashMap;
use std::ffi::{c_char, CString};

use acts_interface::{signals as sig, Geometry, World, M};
use fmi_export::ffi::*;
use fmi_export::{abi, Access, Causality, Context, LogLevel, Model, Variable};
use fmu_controller::reference::Reading;
use fmu_controller::shared::{
    Measured, Operator, SharedController, SharedControllerFmu, SharedParams,
};
use fmu_controller::tension::{Solver, TensionDistribution};
use nalgebra::{DMatrix, Rotation3, Vector3};

type Fmu = SharedControllerFmu;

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
type Saved = (Vec<c_char>, Plant, u64);

/// One instance behind the FMI functions, as an importer holds it (no logger: a refusal shows in
/// the status).
struct Harness {
    c: Fmi2Component,
    vars: Vec<Variable<Fmu>>,
    index: HashMap<String, u32>,
    plant: Plant,
    k: u64,
    /// Heap allocations inside update_outputs (the first get after the inputs) and do_step, after
    /// initialization.
    allocated: usize,
}

impl Drop for Harness {
    fn drop(&mut self) {
        unsafe { abi::free_instance::<Fmu>(self.c) }
    }
}

fn instantiate() -> Fmi2Component {
    let guid = CString::new(
        fmi_export::describe::model_description::<Fmu>()
            .unwrap()
            .guid,
    )
    .unwrap();
    let callbacks = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let c = unsafe {
        abi::instantiate::<Fmu>(
            c"state".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
            std::ptr::null(),
        )
    };
    assert!(!c.is_null());
    c
}

impl Harness {
    fn new() -> Self {
        let vars = Fmu::variables();
        let index = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), u32::try_from(i).unwrap()))
            .collect();
        // The plant starts where the inputs' start values put it (no get before initialization).
        let ctx = Context::new("state", None, &ignore);
        let start = Fmu::new(&ctx).unwrap();
        let mut h = Harness {
            c: instantiate(),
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
        let at = |name: String| match &h.vars[h.index[&name] as usize].access {
            Access::Real { get, .. } => get(&start),
            _ => panic!("{name} is not a Real"),
        };
        h.plant.p = [0, 1, 2].map(|k| at(sig::payload_position(k)));
        h.plant.a = (0..M)
            .map(|i| [0, 1, 2].map(|k| at(sig::quad_position(i, k))))
            .collect();
        h
    }

    fn vr(&self, name: &str) -> u32 {
        self.index[name]
    }

    fn get(&self, name: &str) -> f64 {
        self.get_vr(self.vr(name))
    }

    fn get_vr(&self, vr: u32) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(
            unsafe { abi::get_real::<Fmu>(self.c, &vr, 1, &mut x) },
            Fmi2Status::Ok
        );
        x
    }

    fn set(&mut self, name: &str, x: f64) {
        let vr = self.vr(name);
        assert_eq!(
            unsafe { abi::set_real::<Fmu>(self.c, &vr, 1, &x) },
            Fmi2Status::Ok
        );
    }

    fn set_int(&mut self, name: &str, x: i32) {
        let vr = self.vr(name);
        assert_eq!(
            unsafe { abi::set_integer::<Fmu>(self.c, &vr, 1, &x) },
            Fmi2Status::Ok
        );
    }

    fn set_string(&mut self, name: &str, x: &str) {
        let (vr, x) = (self.vr(name), CString::new(x).unwrap());
        let values = [x.as_ptr()];
        let status = unsafe { abi::set_string::<Fmu>(self.c, &vr, 1, values.as_ptr()) };
        assert_eq!(status, Fmi2Status::Ok);
    }

    /// Non-default parameters, so that a restore must bring them along, and a sphere next to the
    /// start, so that the obstacle avoidance acts.
    fn set_parameters(&mut self, clarabel: bool) {
        self.set_string("world", WORLD);
        self.set("shaper.V", 0.8);
        self.set("shaper.V_rot", 0.4);
        if clarabel {
            self.set_int("tension.solver", 1);
            self.set_int("dib.reading", 1);
        }
    }

    /// fmi2SetupExperiment at t = 0, fmi2EnterInitializationMode, fmi2ExitInitializationMode.
    fn initialize(&mut self) {
        unsafe {
            assert_eq!(
                abi::setup_experiment::<Fmu>(self.c, 0, 0.0, 0.0, 0, 0.0),
                Fmi2Status::Ok
            );
            assert_eq!(
                abi::enter_initialization_mode::<Fmu>(self.c),
                Fmi2Status::Ok
            );
            assert_eq!(abi::exit_initialization_mode::<Fmu>(self.c), Fmi2Status::Ok);
        }
    }

    /// Every output as bits (Reals) or value (Integers, Booleans), in value-reference order.
    fn outputs(&self) -> Vec<u64> {
        let outputs = self
            .vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output);
        outputs
            .map(|(vr, v)| {
                let vr = u32::try_from(vr).unwrap();
                let mut n = 0;
                match &v.access {
                    Access::Real { .. } => self.get_vr(vr).to_bits(),
                    Access::Integer { .. } => {
                        assert_eq!(
                            unsafe { abi::get_integer::<Fmu>(self.c, &vr, 1, &mut n) },
                            Fmi2Status::Ok
                        );
                        n as u64
                    }
                    Access::Boolean { .. } => {
                        assert_eq!(
                            unsafe { abi::get_boolean::<Fmu>(self.c, &vr, 1, &mut n) },
                            Fmi2Status::Ok
                        );
                        n as u64
                    }
                    Access::String { .. } => 0,
                }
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
        let first_output = self.vr(&sig::quad_thrust(0));
        let before = allocations();
        self.get_vr(first_output);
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
        let before = allocations();
        let status = unsafe { abi::do_step::<Fmu>(self.c, t, H, 1) };
        self.allocated += allocations() - before;
        assert_eq!(status, Fmi2Status::Ok);
        self.k += 1;
        out
    }

    fn run(&mut self, steps: usize) -> Vec<Vec<u64>> {
        (0..steps).map(|_| self.step()).collect()
    }

    /// fmi2GetFMUstate, then fmi2SerializeFMUstate of it.
    fn save(&self) -> Saved {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        let mut size = 0;
        let bytes = unsafe {
            assert_eq!(abi::get_fmu_state::<Fmu>(self.c, &mut s), Fmi2Status::Ok);
            assert_eq!(
                abi::serialized_fmu_state_size::<Fmu>(self.c, s, &mut size),
                Fmi2Status::Ok
            );
            let mut bytes = vec![0 as c_char; size];
            let status = abi::serialize_fmu_state::<Fmu>(self.c, s, bytes.as_mut_ptr(), size);
            assert_eq!(status, Fmi2Status::Ok);
            assert_eq!(abi::free_fmu_state::<Fmu>(self.c, &mut s), Fmi2Status::Ok);
            bytes
        };
        (bytes, self.plant.clone(), self.k)
    }

    /// fmi2DeSerializeFMUstate, then fmi2SetFMUstate: the status of the first that fails.
    fn load(&mut self, bytes: &[c_char]) -> Fmi2Status {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        unsafe {
            let status =
                abi::deserialize_fmu_state::<Fmu>(self.c, bytes.as_ptr(), bytes.len(), &mut s);
            if status != Fmi2Status::Ok {
                assert!(s.is_null());
                return status;
            }
            let status = abi::set_fmu_state::<Fmu>(self.c, s);
            assert_eq!(abi::free_fmu_state::<Fmu>(self.c, &mut s), Fmi2Status::Ok);
            status
        }
    }

    fn restore(&mut self, (bytes, plant, k): &Saved) {
        assert_eq!(self.load(bytes), Fmi2Status::Ok);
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
    let saved = h.save();
    let bytes: Vec<u8> = saved.0.iter().map(|b| *b as u8).collect();
    let mut flipped = bytes.clone();
    let middle = flipped.len() / 2;
    flipped[middle] ^= 0x10;
    let extended = [bytes.as_slice(), &[0u8]].concat();
    // An intact frame (checksum over what is left) around a model part one byte short: only the
    // model can tell, and must refuse it before it changes anything.
    let mut cut = bytes[..bytes.len() - 9].to_vec();
    let sum = fmi_export::fmu_state::checksum(&cut);
    cut.extend_from_slice(&sum.to_le_bytes());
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
        let b: Vec<c_char> = b.iter().map(|x| *x as c_char).collect();
        assert_eq!(h.load(&b), Fmi2Status::Error, "{what} buffer was accepted");
    }
    // The refusals left the instance as it was: it runs on as from the state saved before them.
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

/// The nominal formation at rest at `p`, yawed by `yaw` (rad).
fn at_rest(p: Vector3<f64>, yaw: f64) -> Measured {
    let mut measured = Measured::at_rest(M);
    let r = Rotation3::from_euler_angles(0.0, 0.0, yaw).into_inner();
    measured.payload.p = p;
    measured.payload.r = r;
    let anchors = Geometry::nominal(M).anchors_in_payload_frame();
    for (quad, a) in measured.quads.iter_mut().zip(anchors) {
        quad.a = p + r * Vector3::from(a);
    }
    measured
}

/// One controller period at t (s): the measurement follows the references with small errors, the
/// operator pushes and yaws; evaluate, then advance by T. Returns the outputs' bits.
fn period(c: &mut SharedController, t: f64) -> Vec<u8> {
    let reference = &c.references;
    let mut measured = at_rest(reference.payload.p, 0.0);
    measured.payload.p += Vector3::new(0.02, -0.01, 0.01) * (1.0 + 0.01 * (7.0 * t).sin());
    measured.payload.r =
        Rotation3::from_euler_angles(0.01, -0.01, 0.02).into_inner() * reference.payload.r;
    measured.payload.x_dot = reference.payload.x_dot * 0.9;
    for (i, (quad, cable)) in measured.quads.iter_mut().zip(&reference.cables).enumerate() {
        let e = 0.01 * (i as f64 + t).sin();
        quad.a = cable.uav.a + Vector3::new(e, -e, 0.5 * e);
        quad.a_dot = cable.uav.a_dot;
        quad.r = Rotation3::from_euler_angles(0.05 * e, -0.1, cable.uav.yaw).into_inner();
    }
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
        let start = at_rest(Vector3::new(15.0, 0.0, 4.0), 0.0);
        let mut restarted = SharedController::new(params.clone(), &obstacles, 0.0, &start).unwrap();
        // Every block's memory in use: the payload moving and turning, the commands changing.
        let t_s = params.t_s;
        for k in 0..400 {
            period(&mut restarted, k as f64 * t_s);
        }
        let (t_0, there) = (0.7, at_rest(Vector3::new(15.2, 0.3, 4.1), 0.3));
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
    let pose = |h: &mut Harness, dx: f64, yaw: f64| {
        let p = h.plant.p;
        h.set(&sig::payload_position(0), p[0] + dx);
        let q = [(0.5 * yaw).cos(), 0.0, 0.0, (0.5 * yaw).sin()];
        for (k, x) in q.into_iter().enumerate() {
            h.set(&sig::payload_quaternion(k), x);
        }
        h.set(&sig::hmn_velocity(0), 0.2);
    };
    let enter = |h: &mut Harness| unsafe {
        assert_eq!(
            abi::setup_experiment::<Fmu>(h.c, 0, 0.0, 0.0, 0, 0.0),
            Fmi2Status::Ok
        );
        assert_eq!(abi::enter_initialization_mode::<Fmu>(h.c), Fmi2Status::Ok);
    };
    let mut moved = Harness::new();
    moved.set_parameters(false);
    enter(&mut moved);
    pose(&mut moved, 0.05, 0.1);
    let first = moved.outputs();
    pose(&mut moved, -0.02, 0.2);
    let last = moved.outputs();
    let mut direct = Harness::new();
    direct.set_parameters(false);
    enter(&mut direct);
    pose(&mut direct, -0.02, 0.2);
    assert_ne!(first, last);
    assert_eq!(direct.outputs(), last);
    for h in [&mut moved, &mut direct] {
        assert_eq!(
            unsafe { abi::exit_initialization_mode::<Fmu>(h.c) },
            Fmi2Status::Ok
        );
    }
    assert_eq!(first_difference(&moved.run(100), &direct.run(100)), None);
}
