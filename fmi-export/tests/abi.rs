//! Drives the export layer through its C-level functions, as an importer would, with a small model:
//! dx/dt = k u (fixed k), y = x, z = g u (tunable g, direct feedthrough), plus one variable of each
//! other type.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

use acts_test_support::alloc::Counting;
use fmi_export::abi;
use fmi_export::ffi::*;
use fmi_export::table::{Table, NO_INPUTS};
use fmi_export::{
    place, Context, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Variable,
};

#[derive(Clone, serde::Serialize, serde::Deserialize)]
struct Integrator {
    k: f64,
    g: f64,
    u: f64,
    x: f64,
    z: f64,
    steps: i32,
    flag: bool,
    label: String,
    /// How often the layer called rebuild and retune (parameters taken in).
    rebuilds: i32,
    retunes: i32,
}

impl Model for Integrator {
    fn info() -> ModelInfo {
        ModelInfo {
            default_stop_time: 1.0,
            ..fmi_export::model_info!("Integrator", "test model", 0.1)
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::<Self>::new();
        t.fixed("k", "1/s", "gain of the integrator", place!(m.k))
            .min(0.0)
            .max(100.0);
        t.tunable("g", "1", "feedthrough gain", place!(m.g));
        t.input("u", "1", "input", place!(m.u));
        t.output("y", "1", "state", NO_INPUTS, |m: &Self| m.x);
        t.output("z", "1", "g u", &["u"], |m: &Self| m.z);
        t.output("steps", "", "steps taken", NO_INPUTS, |m: &Self| m.steps);
        t.input("flag", "", "ends the run at t >= 0.5", place!(m.flag));
        t.fixed("label", "", "a string parameter", place!(m.label));
        t.output("rebuilds", "", "calls of rebuild", NO_INPUTS, |m: &Self| {
            m.rebuilds
        });
        t.output("retunes", "", "calls of retune", NO_INPUTS, |m: &Self| {
            m.retunes
        });
        t.into_vec()
    }

    fn new(_ctx: &Context) -> Result<Self, String> {
        Ok(Integrator {
            k: 1.0,
            g: 2.0,
            u: 0.0,
            x: 0.0,
            z: 0.0,
            steps: 0,
            flag: false,
            label: "a".into(),
            rebuilds: 0,
            retunes: 0,
        })
    }

    fn rebuild(&mut self, _ctx: &Context, _t: f64) -> Result<(), String> {
        self.rebuilds += 1;
        Ok(())
    }

    fn retune(&mut self) -> Result<(), String> {
        self.retunes += 1;
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64) -> Result<(), String> {
        self.z = self.g * self.u;
        Ok(())
    }

    fn do_step(&mut self, _ctx: &Context, t: f64, h: f64) -> Result<StepOutcome, String> {
        if self.u > 1e6 {
            return Err("input too large".into());
        }
        if self.u < -1e6 {
            panic!("deliberate panic");
        }
        if self.flag && t >= 0.5 {
            return Ok(StepOutcome::Terminate {
                at: t,
                reason: "flag set".into(),
            });
        }
        self.x += self.k * self.u * h;
        self.steps += 1;
        self.update_outputs(t + h)?;
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(self)
    }

    fn load_state(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        *self = input.get()?;
        Ok(())
    }
}

type M = Integrator;

/// Messages logged through the callback: (status, category, message).
static LOG: Mutex<Vec<(i32, String, String)>> = Mutex::new(Vec::new());
/// Tests share LOG, so they run one at a time.
static SERIAL: Mutex<()> = Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

/// The logger is variadic in C; the layer always calls it as `(env, name, status, category, "%s", msg)`,
/// so on the System V x86_64 ABI a fixed six-argument function receives exactly those arguments
/// (defining a variadic function is not stable Rust; the Python suite tests the same through ctypes).
unsafe extern "C" fn logger6(
    _env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    fmt: *const c_char,
    msg: *const c_char,
) {
    assert_eq!(unsafe { CStr::from_ptr(fmt) }.to_str().unwrap(), "%s");
    let msg = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    let cat = unsafe { CStr::from_ptr(category) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push((status, cat, msg));
}

fn callbacks() -> Fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    // SAFETY: see logger6.
    let logger = unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                c_int,
                *const c_char,
                *const c_char,
                ...
            ),
        >(logger6)
    };
    Fmi2CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

fn guid() -> CString {
    CString::new(fmi_export::describe::model_description::<M>().unwrap().guid).unwrap()
}

fn instantiate(name: &str) -> Fmi2Component {
    let name = CString::new(name).unwrap();
    let cb = callbacks();
    unsafe {
        abi::instantiate::<M>(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid().as_ptr(),
            c"file:///tmp/x%20y/resources".as_ptr(),
            &cb,
            0,
            0,
            std::ptr::null(),
        )
    }
}

/// Clears the log, runs `f`, and returns the messages it logged.
fn logged<T>(f: impl FnOnce() -> T) -> (T, Vec<(i32, String, String)>) {
    LOG.lock().unwrap().clear();
    let r = f();
    (r, std::mem::take(&mut *LOG.lock().unwrap()))
}

fn assert_error(status: Fmi2Status, log: &[(i32, String, String)], function: &str, needle: &str) {
    assert_eq!(status, Fmi2Status::Error, "{function}: {log:?}");
    let (st, cat, msg) = log
        .last()
        .unwrap_or_else(|| panic!("{function}: nothing logged"));
    assert_eq!(*st, Fmi2Status::Error as i32);
    assert_eq!(cat, "logStatusError");
    assert!(msg.contains(function), "{msg}");
    assert!(msg.contains(needle), "'{msg}' lacks '{needle}'");
}

const K: u32 = 0;
const G: u32 = 1;
const U: u32 = 2;
const Y: u32 = 3;
const Z: u32 = 4;
const STEPS: u32 = 5;
const FLAG: u32 = 6;
const LABEL: u32 = 7;
const REBUILDS: u32 = 8;
const RETUNES: u32 = 9;

unsafe fn get_integer(c: Fmi2Component, vr: u32) -> i32 {
    let mut v = -1;
    assert_eq!(
        unsafe { abi::get_integer::<M>(c, &vr, 1, &mut v) },
        Fmi2Status::Ok
    );
    v
}

unsafe fn get_real(c: Fmi2Component, vr: u32) -> f64 {
    let mut v = f64::NAN;
    assert_eq!(
        unsafe { abi::get_real::<M>(c, &vr, 1, &mut v) },
        Fmi2Status::Ok
    );
    v
}

unsafe fn init(c: Fmi2Component) {
    unsafe {
        assert_eq!(
            abi::setup_experiment::<M>(c, 0, 0.0, 0.0, 1, 1.0),
            Fmi2Status::Ok
        );
        assert_eq!(abi::enter_initialization_mode::<M>(c), Fmi2Status::Ok);
        assert_eq!(abi::exit_initialization_mode::<M>(c), Fmi2Status::Ok);
    }
}

#[test]
fn legal_sequence_computes_and_reports() {
    let _serial = serial();
    let c = instantiate("legal");
    assert!(!c.is_null());
    unsafe {
        assert_eq!(abi::set_real::<M>(c, &K, 1, &3.0), Fmi2Status::Ok);
        assert_eq!(
            abi::setup_experiment::<M>(c, 0, 0.0, 0.0, 1, 1.0),
            Fmi2Status::Ok
        );
        assert_eq!(abi::enter_initialization_mode::<M>(c), Fmi2Status::Ok);
        assert_eq!(abi::set_real::<M>(c, &U, 1, &2.0), Fmi2Status::Ok);
        // Outputs are computed on get inside Initialization Mode (libcosim relies on it).
        assert_eq!(get_real(c, Z), 4.0);
        assert_eq!(abi::exit_initialization_mode::<M>(c), Fmi2Status::Ok);
        for k in 0..5 {
            let t = f64::from(k) * 0.1;
            assert_eq!(abi::do_step::<M>(c, t, 0.1, 1), Fmi2Status::Ok);
        }
        assert!((get_real(c, Y) - 3.0).abs() < 1e-12);
        // Tunable parameter and input between steps; feedthrough output follows at once.
        assert_eq!(abi::set_real::<M>(c, &G, 1, &5.0), Fmi2Status::Ok);
        assert_eq!(get_real(c, Z), 10.0);
        let mut n = 0;
        assert_eq!(abi::get_integer::<M>(c, &STEPS, 1, &mut n), Fmi2Status::Ok);
        assert_eq!(n, 5);
        assert_eq!(abi::set_boolean::<M>(c, &FLAG, 1, &1), Fmi2Status::Ok);
        let mut b = 0;
        assert_eq!(abi::get_boolean::<M>(c, &FLAG, 1, &mut b), Fmi2Status::Ok);
        assert_eq!(b, 1);
        let mut s: *const c_char = std::ptr::null();
        assert_eq!(abi::get_string::<M>(c, &LABEL, 1, &mut s), Fmi2Status::Ok);
        assert_eq!(CStr::from_ptr(s).to_str().unwrap(), "a");
        // The model ends itself: Discard with fmi2Terminated = true at the given time.
        let (st, log) = logged(|| abi::do_step::<M>(c, 0.5, 0.1, 1));
        assert_eq!(st, Fmi2Status::Discard);
        assert!(log
            .iter()
            .any(|(_, cat, m)| cat == "logStatusDiscard" && m.contains("ended")));
        let mut terminated = 0;
        assert_eq!(
            abi::get_boolean_status::<M>(c, FMI2_TERMINATED, &mut terminated),
            Fmi2Status::Ok
        );
        assert_eq!(terminated, 1);
        let mut last = 0.0;
        assert_eq!(
            abi::get_real_status::<M>(c, FMI2_LAST_SUCCESSFUL_TIME, &mut last),
            Fmi2Status::Ok
        );
        assert_eq!(last, 0.5);
        assert_eq!(abi::terminate::<M>(c), Fmi2Status::Ok);
        assert_eq!(abi::reset::<M>(c), Fmi2Status::Ok);
        init(c);
        assert_eq!(get_real(c, Y), 0.0);
        abi::free_instance::<M>(c);
    }
}

#[test]
fn illegal_calls_return_error_and_say_why() {
    let _serial = serial();
    let c = instantiate("illegal");
    unsafe {
        let (st, log) = logged(|| abi::do_step::<M>(c, 0.0, 0.1, 1));
        assert_error(st, &log, "fmi2DoStep", "Illegal call sequence");
        let (st, log) = logged(|| abi::get_real::<M>(c, &Y, 1, std::ptr::null_mut()));
        assert_error(st, &log, "fmi2GetReal", "Illegal call sequence");
        let (st, log) = logged(|| abi::set_real::<M>(c, &Y, 1, &1.0));
        assert_error(st, &log, "fmi2SetReal", "cannot be set");
        let (st, log) = logged(|| abi::set_real::<M>(c, &99, 1, &1.0));
        assert_error(st, &log, "fmi2SetReal", "unknown value reference 99");
        let (st, log) = logged(|| abi::set_real::<M>(c, std::ptr::null(), 2, &1.0));
        assert_error(st, &log, "fmi2SetReal", "vr[] is NULL");
        let (st, log) = logged(|| abi::set_real::<M>(c, &U, 1, &f64::NAN));
        assert_error(st, &log, "fmi2SetReal", "not finite");
        let (st, log) = logged(|| abi::set_real::<M>(c, &K, 1, &1000.0));
        assert_error(st, &log, "fmi2SetReal", "outside");
        let (st, log) = logged(|| abi::set_integer::<M>(c, &U, 1, &1));
        assert_error(st, &log, "fmi2SetInteger", "not an Integer");
        init(c);
        let (st, log) = logged(|| abi::set_real::<M>(c, &K, 1, &2.0));
        assert_error(st, &log, "fmi2SetReal", "fixed parameter");
        let (st, log) = logged(|| abi::do_step::<M>(c, 0.3, 0.1, 1));
        assert_error(st, &log, "fmi2DoStep", "does not match");
        let (st, log) = logged(|| abi::do_step::<M>(c, 0.0, 0.0, 1));
        assert_error(st, &log, "fmi2DoStep", "must be > 0");
        let (st, log) = logged(|| abi::do_step::<M>(c, 0.0, 2.0, 1));
        assert_error(st, &log, "fmi2DoStep", "stop time");
        let (st, log) = logged(|| abi::cancel_step::<M>(c));
        assert_error(st, &log, "fmi2CancelStep", "Illegal call sequence");
        let (st, log) = logged(|| {
            abi::unsupported::<M>(
                c,
                "fmi2GetDirectionalDerivative",
                fmi_export::state::DIRECTIONAL_DERIVATIVE,
                "x",
            )
        });
        assert_error(st, &log, "fmi2GetDirectionalDerivative", "not supported");
        // None of these changed the state: a legal step still works.
        assert_eq!(abi::do_step::<M>(c, 0.0, 0.1, 1), Fmi2Status::Ok);
        assert_eq!(abi::terminate::<M>(c), Fmi2Status::Ok);
        let (st, log) = logged(|| abi::do_step::<M>(c, 0.1, 0.1, 1));
        assert_error(st, &log, "fmi2DoStep", "Illegal call sequence");
        let (st, log) = logged(|| abi::terminate::<M>(c));
        assert_error(st, &log, "fmi2Terminate", "Illegal call sequence");
        abi::free_instance::<M>(c);
        // NULL instance: an error, not a crash.
        assert_eq!(
            abi::do_step::<M>(std::ptr::null_mut(), 0.0, 0.1, 1),
            Fmi2Status::Error
        );
        abi::free_instance::<M>(std::ptr::null_mut());
    }
}

#[test]
fn instantiate_refuses_bad_arguments() {
    let _serial = serial();
    let cb = callbacks();
    let g = guid();
    unsafe {
        let (c, log) = logged(|| {
            abi::instantiate::<M>(
                c"x".as_ptr(),
                FMI2_CO_SIMULATION,
                c"{wrong}".as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
                std::ptr::null(),
            )
        });
        assert!(c.is_null());
        assert!(log.last().unwrap().2.contains("GUID"), "{log:?}");
        let (c, log) = logged(|| {
            abi::instantiate::<M>(
                c"".as_ptr(),
                FMI2_CO_SIMULATION,
                g.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
                std::ptr::null(),
            )
        });
        assert!(c.is_null());
        assert!(log.last().unwrap().2.contains("instance name"), "{log:?}");
        let (c, log) = logged(|| {
            abi::instantiate::<M>(
                c"x".as_ptr(),
                FMI2_MODEL_EXCHANGE,
                g.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
                std::ptr::null(),
            )
        });
        assert!(c.is_null());
        assert!(log.last().unwrap().2.contains("fmuType"), "{log:?}");
        let (c, log) = logged(|| {
            abi::instantiate::<M>(
                c"x".as_ptr(),
                FMI2_CO_SIMULATION,
                g.as_ptr(),
                c"http://host/r".as_ptr(),
                &cb,
                0,
                0,
                std::ptr::null(),
            )
        });
        assert!(c.is_null());
        assert!(log.last().unwrap().2.contains("file:"), "{log:?}");
        let c = abi::instantiate::<M>(
            c"x".as_ptr(),
            FMI2_CO_SIMULATION,
            g.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
            std::ptr::null(),
        );
        assert!(c.is_null());
    }
}

#[test]
fn model_errors_and_panics_become_fmi2_error() {
    unsafe {
        for (u, needle) in [(2e6, "input too large"), (-2e6, "panic")] {
            let c = instantiate("faulty");
            init(c);
            assert_eq!(abi::set_real::<M>(c, &U, 1, &u), Fmi2Status::Ok);
            let (st, log) = logged(|| abi::do_step::<M>(c, 0.0, 0.1, 1));
            assert_error(st, &log, "fmi2DoStep", needle);
            // Error state: only get, reset and free remain legal.
            let (st, _) = logged(|| abi::do_step::<M>(c, 0.0, 0.1, 1));
            assert_eq!(st, Fmi2Status::Error);
            assert_eq!(abi::reset::<M>(c), Fmi2Status::Ok);
            abi::free_instance::<M>(c);
        }
    }
}

#[test]
fn fmu_state_round_trips_in_memory_and_serialized() {
    let _serial = serial();
    let c = stepped_once("state");
    unsafe {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(abi::get_fmu_state::<M>(c, &mut s), Fmi2Status::Ok);
        for k in 1..4 {
            assert_eq!(
                abi::do_step::<M>(c, f64::from(k) * 0.1, 0.1, 1),
                Fmi2Status::Ok
            );
        }
        let y_after = get_real(c, Y);
        assert_eq!(abi::set_fmu_state::<M>(c, s), Fmi2Status::Ok);
        assert!((get_real(c, Y) - 0.1).abs() < 1e-12);
        for k in 1..4 {
            assert_eq!(
                abi::do_step::<M>(c, f64::from(k) * 0.1, 0.1, 1),
                Fmi2Status::Ok
            );
        }
        assert_eq!(get_real(c, Y), y_after);
        let mut size = 0;
        assert_eq!(
            abi::serialized_fmu_state_size::<M>(c, s, &mut size),
            Fmi2Status::Ok
        );
        let mut buf = vec![0 as c_char; size];
        assert_eq!(
            abi::serialize_fmu_state::<M>(c, s, buf.as_mut_ptr(), size),
            Fmi2Status::Ok
        );
        let (st, log) = logged(|| abi::serialize_fmu_state::<M>(c, s, buf.as_mut_ptr(), size - 1));
        assert_error(st, &log, "fmi2SerializeFMUstate", "smaller");
        let mut s2: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            abi::deserialize_fmu_state::<M>(c, buf.as_ptr(), size, &mut s2),
            Fmi2Status::Ok
        );
        assert_eq!(abi::set_fmu_state::<M>(c, s2), Fmi2Status::Ok);
        assert!((get_real(c, Y) - 0.1).abs() < 1e-12);
        buf[0] = 0;
        let (st, log) = logged(|| abi::deserialize_fmu_state::<M>(c, buf.as_ptr(), size, &mut s2));
        assert_error(st, &log, "fmi2DeSerializeFMUstate", "not an FMU state");
        let (st, log) = logged(|| abi::set_fmu_state::<M>(c, std::ptr::null_mut()));
        assert_error(st, &log, "fmi2SetFMUstate", "NULL");
        assert_eq!(abi::free_fmu_state::<M>(c, &mut s), Fmi2Status::Ok);
        assert!(s.is_null());
        assert_eq!(abi::free_fmu_state::<M>(c, &mut s2), Fmi2Status::Ok);
        abi::free_instance::<M>(c);
    }
}

#[test]
fn two_instances_are_independent() {
    let _serial = serial();
    let a = instantiate("a");
    let b = instantiate("b");
    unsafe {
        init(a);
        init(b);
        assert_eq!(abi::set_real::<M>(a, &U, 1, &1.0), Fmi2Status::Ok);
        assert_eq!(abi::set_real::<M>(b, &U, 1, &-1.0), Fmi2Status::Ok);
        assert_eq!(abi::do_step::<M>(a, 0.0, 0.1, 1), Fmi2Status::Ok);
        assert!((get_real(a, Y) - 0.1).abs() < 1e-12);
        assert_eq!(get_real(b, Y), 0.0);
        assert_eq!(abi::do_step::<M>(b, 0.0, 0.1, 1), Fmi2Status::Ok);
        assert!((get_real(b, Y) + 0.1).abs() < 1e-12);
        assert!((get_real(a, Y) - 0.1).abs() < 1e-12);
        abi::free_instance::<M>(a);
        abi::free_instance::<M>(b);
    }
}

#[test]
fn description_matches_the_abi() {
    let _serial = serial();
    let md = fmi_export::describe::model_description::<M>().unwrap();
    let names: Vec<_> = md.model_variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(
        names,
        ["k", "g", "u", "y", "z", "steps", "flag", "label", "rebuilds", "retunes"]
    );
    // Metadata from the workspace's Cargo manifest.
    assert_eq!(md.version.as_deref(), Some(env!("CARGO_PKG_VERSION")));
    assert_eq!(md.license.as_deref(), Some("MIT OR Apache-2.0"));
    assert!(md.author.is_some() && md.copyright.is_some());
    // A dimensionless Real declares no unit; "1/s" is declared.
    assert_eq!(md.unit_definitions.len(), 1);
    assert_eq!(md.model_variables[0].value_reference, K);
    // z depends on u (index 3), y on nothing.
    let deps: Vec<_> = md
        .model_structure
        .outputs
        .iter()
        .map(|o| (o.index, o.dependencies.clone()))
        .collect();
    assert_eq!(
        deps,
        [
            (4, Some(vec![])),
            (5, Some(vec![3])),
            (6, Some(vec![])),
            (9, Some(vec![])),
            (10, Some(vec![]))
        ]
    );
    // The GUID is a function of the interface: stable across calls.
    assert_eq!(
        md.guid,
        fmi_export::describe::model_description::<M>().unwrap().guid
    );
}

#[test]
fn parameters_are_taken_in_once_when_needed() {
    let _serial = serial();
    let c = instantiate("rebuild");
    unsafe {
        let label = CString::new("b").unwrap();
        let labels = [label.as_ptr()];
        // Three fixed-parameter sets before initialization: one rebuild, at the first read.
        assert_eq!(abi::set_real::<M>(c, &K, 1, &2.0), Fmi2Status::Ok);
        assert_eq!(abi::set_real::<M>(c, &K, 1, &3.0), Fmi2Status::Ok);
        assert_eq!(
            abi::set_string::<M>(c, &LABEL, 1, labels.as_ptr()),
            Fmi2Status::Ok
        );
        assert_eq!(abi::enter_initialization_mode::<M>(c), Fmi2Status::Ok);
        assert_eq!(get_integer(c, REBUILDS), 1);
        assert_eq!(get_integer(c, REBUILDS), 1);
        // Inputs alone rebuild nothing; a fixed parameter in Initialization Mode once more.
        assert_eq!(abi::set_real::<M>(c, &U, 1, &1.0), Fmi2Status::Ok);
        assert_eq!(get_integer(c, REBUILDS), 1);
        assert_eq!(abi::set_real::<M>(c, &K, 1, &4.0), Fmi2Status::Ok);
        assert_eq!(abi::exit_initialization_mode::<M>(c), Fmi2Status::Ok);
        assert_eq!(get_integer(c, REBUILDS), 2);
        assert_eq!(get_integer(c, RETUNES), 0);
        // A tunable parameter between steps: retuned once, before the step, never rebuilt.
        assert_eq!(abi::set_real::<M>(c, &G, 1, &5.0), Fmi2Status::Ok);
        assert_eq!(abi::set_real::<M>(c, &G, 1, &6.0), Fmi2Status::Ok);
        assert_eq!(abi::do_step::<M>(c, 0.0, 0.1, 1), Fmi2Status::Ok);
        assert_eq!(get_integer(c, RETUNES), 1);
        assert_eq!(get_integer(c, REBUILDS), 2);
        assert!((get_real(c, Z) - 6.0).abs() < 1e-12);
        abi::free_instance::<M>(c);
    }
}

/// An instance initialized and stepped once from 0 to 0.1 s with u = 1.
fn stepped_once(name: &str) -> Fmi2Component {
    let c = instantiate(name);
    unsafe {
        init(c);
        assert_eq!(abi::set_real::<M>(c, &U, 1, &1.0), Fmi2Status::Ok);
        assert_eq!(abi::do_step::<M>(c, 0.0, 0.1, 1), Fmi2Status::Ok);
    }
    c
}

/// A saved, serialized state of a fresh instance after one step.
unsafe fn serialized_state(c: Fmi2Component) -> Vec<c_char> {
    unsafe {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(abi::get_fmu_state::<M>(c, &mut s), Fmi2Status::Ok);
        let mut size = 0;
        assert_eq!(
            abi::serialized_fmu_state_size::<M>(c, s, &mut size),
            Fmi2Status::Ok
        );
        let mut buf = vec![0 as c_char; size];
        assert_eq!(
            abi::serialize_fmu_state::<M>(c, s, buf.as_mut_ptr(), size),
            Fmi2Status::Ok
        );
        assert_eq!(abi::free_fmu_state::<M>(c, &mut s), Fmi2Status::Ok);
        buf
    }
}

#[test]
fn damaged_or_foreign_states_are_refused_by_name() {
    let _serial = serial();
    let c = stepped_once("damaged");
    unsafe {
        let good = serialized_state(c);
        let refused = |bytes: &[c_char], needle: &str| {
            let mut s: Fmi2FmuState = std::ptr::null_mut();
            let (st, log) =
                logged(|| abi::deserialize_fmu_state::<M>(c, bytes.as_ptr(), bytes.len(), &mut s));
            assert_error(st, &log, "fmi2DeSerializeFMUstate", needle);
            assert!(s.is_null());
        };
        refused(&good[..good.len() - 1], "checksum");
        refused(&good[..20], "checksum");
        refused(&good[..4], "not an FMU state");
        let mut flipped = good.clone();
        let mid = flipped.len() / 2;
        flipped[mid] ^= 0x10;
        refused(&flipped, "corrupt");
        let mut longer = good.clone();
        longer.insert(good.len() - 8, 0);
        refused(&longer, "checksum");
        // Another build of the model (the identity names model, version, state format, layout):
        // re-frame the same payload with another identity and a valid checksum.
        let bytes: Vec<u8> = good.iter().map(|b| *b as u8).collect();
        let other = bytes
            .windows(11)
            .position(|w| w == b"Integrator ")
            .map(|at| {
                let mut v = bytes.clone();
                v[at] = b'J';
                let n = v.len() - 8;
                let sum = fmi_export::fmu_state::checksum(&v[..n]);
                v[n..].copy_from_slice(&sum.to_le_bytes());
                v
            })
            .unwrap();
        let other: Vec<c_char> = other.iter().map(|b| *b as c_char).collect();
        refused(&other, "another build");
        // The state still restores after all that.
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            abi::deserialize_fmu_state::<M>(c, good.as_ptr(), good.len(), &mut s),
            Fmi2Status::Ok
        );
        assert_eq!(abi::set_fmu_state::<M>(c, s), Fmi2Status::Ok);
        assert!((get_real(c, Y) - 0.1).abs() < 1e-12);
        assert_eq!(abi::free_fmu_state::<M>(c, &mut s), Fmi2Status::Ok);
        abi::free_instance::<M>(c);
    }
}

/// A well-framed state with a byte after the model's values: the model takes its values before the
/// layer sees the byte left over, and the state is refused, so the layer puts the model's own values
/// back (the fuzzer's find: the instance had taken the refused state, while its clock had not).
#[test]
fn a_state_refused_after_the_model_read_it_changes_nothing() {
    let _serial = serial();
    let c = stepped_once("leftover");
    unsafe {
        let mut older: Vec<u8> = serialized_state(c).iter().map(|b| *b as u8).collect();
        assert_eq!(abi::do_step::<M>(c, 0.1, 0.1, 1), Fmi2Status::Ok);
        let now = serialized_state(c);
        let n = older.len() - 8;
        older.insert(n, 0);
        let sum = fmi_export::fmu_state::checksum(&older[..=n]);
        older[n + 1..].copy_from_slice(&sum.to_le_bytes());
        let older: Vec<c_char> = older.iter().map(|b| *b as c_char).collect();
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            abi::deserialize_fmu_state::<M>(c, older.as_ptr(), older.len(), &mut s),
            Fmi2Status::Ok
        );
        let (st, log) = logged(|| abi::set_fmu_state::<M>(c, s));
        assert_error(st, &log, "fmi2SetFMUstate", "did not read");
        assert_eq!(abi::free_fmu_state::<M>(c, &mut s), Fmi2Status::Ok);
        assert!((get_real(c, Y) - 0.2).abs() < 1e-12);
        assert_eq!(
            serialized_state(c),
            now,
            "the refused state changed the instance"
        );
        abi::free_instance::<M>(c);
    }
}

// Allocations counted on the measuring thread only, so that the tests running beside it do not
// disturb the count.
#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn a_step_of_set_do_step_get_does_not_allocate() {
    let _serial = serial();
    let c = instantiate("alloc");
    unsafe {
        init(c);
        let (mut y, mut flag) = (0.0, 0);
        // Saving over a state saved before reuses its buffer: rollback costs no allocation.
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        abi::get_fmu_state::<M>(c, &mut s);
        let allocations = Counting::count_on_this_thread(|| {
            for k in 0..1000 {
                let t = f64::from(k) * 1e-3;
                assert_eq!(abi::get_fmu_state::<M>(c, &mut s), Fmi2Status::Ok);
                abi::set_real::<M>(c, &U, 1, &1.0);
                abi::set_boolean::<M>(c, &FLAG, 1, &0);
                abi::do_step::<M>(c, t, 1e-3, 1);
                abi::get_real::<M>(c, &Y, 1, &mut y);
                abi::get_boolean::<M>(c, &FLAG, 1, &mut flag);
            }
        });
        assert_eq!(allocations, 0);
        assert!((y - 1.0).abs() < 1e-9, "y = {y}");
        abi::free_fmu_state::<M>(c, &mut s);
        abi::free_instance::<M>(c);
    }
}

// ---- fmi_export::harness: the same layer, driven safely by variable name ----

mod harness {
    use super::{Counting, M};
    use fmi_export::harness::{Harness, Step};

    fn initialized(name: &str) -> Harness<M> {
        let mut h = Harness::<M>::instantiate(name, None).unwrap();
        h.initialize(0.0, Some(1.0)).unwrap();
        h
    }

    #[test]
    fn drives_the_legal_sequence_through_the_layer() {
        let mut h = Harness::<M>::instantiate("legal", None).unwrap();
        h.set_real("k", 3.0).unwrap();
        h.setup_experiment(0.0, Some(1.0)).unwrap();
        h.enter_initialization_mode().unwrap();
        h.set_real("u", 2.0).unwrap();
        // Outputs are computed on get inside Initialization Mode, as through the C functions.
        assert_eq!(h.real("z").unwrap(), 4.0);
        h.exit_initialization_mode().unwrap();
        for k in 0..5 {
            assert_eq!(h.do_step(f64::from(k) * 0.1, 0.1).unwrap(), Step::Completed);
        }
        assert!((h.real("y").unwrap() - 3.0).abs() < 1e-12);
        h.set_real("g", 5.0).unwrap();
        assert_eq!(h.real("z").unwrap(), 10.0);
        assert_eq!(h.integer("steps").unwrap(), 5);
        h.set_boolean("flag", true).unwrap();
        assert!(h.boolean("flag").unwrap());
        assert_eq!(h.string("label").unwrap(), "a");
        // The model ends itself: Discard, fmi2Terminated, the time it ended at.
        match h.do_step(0.5, 0.1).unwrap() {
            Step::Discarded(why) => assert!(why.contains("ended"), "{why}"),
            other => panic!("{other:?}"),
        }
        assert!(h.terminated().unwrap());
        assert_eq!(h.last_successful_time().unwrap(), 0.5);
        h.terminate().unwrap();
        h.reset().unwrap();
        h.initialize(0.0, None).unwrap();
        assert_eq!(h.real("y").unwrap(), 0.0);
    }

    #[test]
    fn debug_logging_switches_the_call_log_on_and_off() {
        let mut h = initialized("logging");
        h.take_log();
        h.do_step(0.0, 0.1).unwrap();
        let calls = |h: &mut Harness<M>| {
            h.take_log()
                .iter()
                .filter(|m| m.category == "logCalls")
                .count()
        };
        assert_eq!(calls(&mut h), 0, "no call log unless the importer asks");
        h.set_debug_logging(true).unwrap();
        h.do_step(0.1, 0.1).unwrap();
        assert!(
            calls(&mut h) >= 1,
            "fmi2DoStep is logged once logging is on"
        );
        h.set_debug_logging(false).unwrap();
        h.take_log();
        h.do_step(0.2, 0.1).unwrap();
        assert_eq!(calls(&mut h), 0);
    }

    #[test]
    fn errors_carry_what_the_layer_logged() {
        let mut h = Harness::<M>::instantiate("errors", None).unwrap();
        let error = |r: Result<(), String>, needle: &str| {
            let e = r.unwrap_err();
            assert!(e.contains(needle), "'{e}' lacks '{needle}'");
        };
        error(h.do_step(0.0, 0.1).map(drop), "Illegal call sequence");
        error(h.set_real("y", 1.0), "cannot be set");
        error(h.set_real("k", 1000.0), "outside");
        error(h.set_real("u", f64::NAN), "not finite");
        error(h.set_real("nobody", 1.0), "no variable nobody");
        error(h.set_integer("u", 1), "u is a Real");
        error(h.set_string("label", "a\0b"), "NUL");
        h.initialize(0.0, Some(1.0)).unwrap();
        error(h.set_real("k", 2.0), "fixed parameter");
        error(h.do_step(0.3, 0.1).map(drop), "does not match");
        error(h.do_step(0.0, 2.0).map(drop), "stop time");
        assert_eq!(h.do_step(0.0, 0.1).unwrap(), Step::Completed);
        for (u, needle) in [(2e6, "input too large"), (-2e6, "panic")] {
            let mut h = initialized("faulty");
            h.set_real("u", u).unwrap();
            error(h.do_step(0.0, 0.1).map(drop), needle);
            error(h.do_step(0.0, 0.1).map(drop), "Illegal call sequence");
        }
        let refused = Harness::<M>::instantiate("", None).map(drop).unwrap_err();
        assert!(refused.contains("instance name"), "{refused}");
        assert!(h.log().iter().all(|m| !m.text.is_empty()));
        assert!(!h.take_log().is_empty() && h.log().is_empty());
    }

    #[test]
    fn parameters_are_taken_in_as_the_layer_decides() {
        let mut h = Harness::<M>::instantiate("rebuild", None).unwrap();
        h.set_real("k", 2.0).unwrap();
        h.set_real("k", 3.0).unwrap();
        h.set_string("label", "b").unwrap();
        h.enter_initialization_mode().unwrap();
        assert_eq!(h.integer("rebuilds").unwrap(), 1);
        assert_eq!(h.string("label").unwrap(), "b");
        h.set_real("u", 1.0).unwrap();
        assert_eq!(h.integer("rebuilds").unwrap(), 1);
        h.set_real("k", 4.0).unwrap();
        h.exit_initialization_mode().unwrap();
        assert_eq!(h.integer("rebuilds").unwrap(), 2);
        h.set_real("g", 5.0).unwrap();
        h.set_real("g", 6.0).unwrap();
        h.do_step(0.0, 0.1).unwrap();
        assert_eq!(h.integer("retunes").unwrap(), 1);
        assert_eq!(h.integer("rebuilds").unwrap(), 2);
        assert!((h.real("z").unwrap() - 6.0).abs() < 1e-12);
    }

    #[test]
    fn states_round_trip_and_foreign_ones_are_refused() {
        let mut h = initialized("state");
        h.set_real("u", 1.0).unwrap();
        h.do_step(0.0, 0.1).unwrap();
        let s = h.get_state().unwrap();
        for k in 1..4 {
            h.do_step(f64::from(k) * 0.1, 0.1).unwrap();
        }
        let y_after = h.real("y").unwrap();
        h.set_state(&s).unwrap();
        assert!((h.real("y").unwrap() - 0.1).abs() < 1e-12);
        for k in 1..4 {
            h.do_step(f64::from(k) * 0.1, 0.1).unwrap();
        }
        assert_eq!(h.real("y").unwrap(), y_after);
        let bytes = h.serialize_state(&s).unwrap();
        let s2 = h.deserialize_state(&bytes).unwrap();
        h.set_state(&s2).unwrap();
        assert!((h.real("y").unwrap() - 0.1).abs() < 1e-12);
        let e = h.deserialize_state(&bytes[..bytes.len() - 1]).unwrap_err();
        assert!(e.contains("checksum"), "{e}");
        // A state of another instance, or a freed one, is refused before the layer sees it.
        let mut other = initialized("other");
        let foreign = other.get_state().unwrap();
        assert!(h
            .set_state(&foreign)
            .unwrap_err()
            .contains("not a live FMU state"));
        h.free_state(s2).unwrap();
        let mut s = s;
        h.get_state_into(&mut s).unwrap();
        h.free_state(s).unwrap();
        // `foreign` is freed with `other`.
    }

    #[test]
    fn a_step_through_the_harness_does_not_allocate() {
        let mut h = initialized("alloc");
        let (u, y) = (
            h.value_references(&["u"]).unwrap(),
            h.value_references(&["y"]).unwrap(),
        );
        let mut s = h.get_state().unwrap();
        let mut out = [0.0];
        let allocations = Counting::count_on_this_thread(|| {
            for k in 0..1000 {
                h.get_state_into(&mut s).unwrap();
                h.set_reals(&u, &[1.0]).unwrap();
                h.do_step(f64::from(k) * 1e-3, 1e-3).unwrap();
                h.get_reals(&y, &mut out).unwrap();
            }
        });
        assert_eq!(allocations, 0);
        assert!((out[0] - 1.0).abs() < 1e-9, "y = {}", out[0]);
    }
}
