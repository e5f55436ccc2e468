//! The raw calls: each FMI function with valid arguments for the state, with NULL for the instance
//! or an array, with value references the FMU does not have, with extreme values, with bytes that
//! are not UTF-8.

use super::states::new_messages;
use super::{brought_to, judge, pick, step};
use co_sim_master::fmi2::ffi::{self, Fmi2Component, Fmi2FmuState};
use co_sim_master::fmi2::{Instance, Status};
use co_sim_master::fmu::Fmu;
use model_description::{BaseType, Causality, VariableKind};
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};

/// No FMU has this value reference (FMI value references are the FMU's to choose, but none of ours
/// and none of the usual exporters go this high).
const UNKNOWN_VR: u32 = 0xFFFF_FFF0;

/// Calls `function` on `c` with arguments valid for `state`; `None` if the FMU does not export it.
pub fn call(fmu: &Fmu, i: &mut Instance, function: &str, state: &str) -> Option<Status> {
    let c = i.component_ptr();
    let f = &fmu.library().functions;
    let md = &fmu.description;
    let read = |ty| pick(md, ty, None).unwrap_or(UNKNOWN_VR);
    let write = |ty| pick(md, ty, Some(state)).unwrap_or(UNKNOWN_VR);
    let start = |vr: u32| {
        md.variable_by_vr(BaseType::Real, vr)
            .and_then(|v| match &v.kind {
                VariableKind::Real { start, .. } => *start,
                _ => None,
            })
            .unwrap_or(0.0)
    };
    let (mut x, mut n, mut b) = (0.0f64, 0i32, 0i32);
    let mut s: ffi::Fmi2String = null();
    let text = CString::default();
    // SAFETY: every pointer is valid for the one element the call is told about; the calls are
    // the test, any status is an answer.
    let raw = unsafe {
        match function {
            "SetupExperiment" => f.setup_experiment?(c, 0, 0.0, 0.0, 0, 0.0),
            "EnterInitializationMode" => f.enter_initialization_mode?(c),
            "ExitInitializationMode" => f.exit_initialization_mode?(c),
            "Terminate" => f.terminate?(c),
            "Reset" => f.reset?(c),
            "CancelStep" => f.cancel_step?(c),
            "DoStep" => f.do_step?(c, 0.0, step(md), 1),
            "GetReal" => f.get_real?(c, &read(BaseType::Real), 1, &mut x),
            "GetInteger" => f.get_integer?(c, &read(BaseType::Integer), 1, &mut n),
            "GetBoolean" => f.get_boolean?(c, &read(BaseType::Boolean), 1, &mut b),
            "GetString" => f.get_string?(c, &read(BaseType::String), 1, &mut s),
            "SetReal" => {
                let vr = write(BaseType::Real);
                f.set_real?(c, &vr, 1, &start(vr))
            }
            "SetInteger" => f.set_integer?(c, &write(BaseType::Integer), 1, &0),
            "SetBoolean" => f.set_boolean?(c, &write(BaseType::Boolean), 1, &0),
            "SetString" => f.set_string?(c, &write(BaseType::String), 1, &text.as_ptr()),
            "GetFMUstate" => {
                let mut st: Fmi2FmuState = null_mut();
                let r = f.get_fmu_state?(c, &mut st);
                if !st.is_null() {
                    if let Some(free) = f.free_fmu_state {
                        free(c, &mut st);
                    }
                }
                r
            }
            "GetStatus" => {
                let mut v = 0;
                f.get_status?(c, ffi::FMI2_DO_STEP_STATUS, &mut v)
            }
            "GetRealStatus" => f.get_real_status?(c, ffi::FMI2_LAST_SUCCESSFUL_TIME, &mut x),
            "GetBooleanStatus" => f.get_boolean_status?(c, ffi::FMI2_TERMINATED, &mut b),
            "GetDirectionalDerivative" => {
                let (vr, seed) = (read(BaseType::Real), 1.0);
                f.get_directional_derivative?(c, &vr, 1, &vr, 1, &seed, &mut x)
            }
            "SetRealInputDerivatives" => {
                f.set_real_input_derivatives?(c, &write(BaseType::Real), 1, &1, &0.0)
            }
            "GetRealOutputDerivatives" => {
                f.get_real_output_derivatives?(c, &read(BaseType::Real), 1, &1, &mut x)
            }
            "SetDebugLogging" => f.set_debug_logging?(c, 1, 0, null()),
            _ => return None,
        }
    };
    Some(Status::from_raw(raw))
}

/// The status a failed call answered with (a call the master refused to make counts as fmi2Error).
fn answered(e: co_sim_master::fmi2::CallError) -> Status {
    e.status().unwrap_or(Status::Error)
}

/// Every function with a NULL instance: fmi2Error (there is no logger to say why), no crash.
pub fn null_instance(fmu: &Fmu, function: &str) -> Result<String, String> {
    // A live instance makes sure the library is initialised as it would be.
    let mut live = brought_to(fmu, "stepping")?;
    let f = &fmu.library().functions;
    let c: Fmi2Component = null_mut();
    let (mut x, mut n) = (0.0f64, 0i32);
    let vr = 0u32;
    // SAFETY: the FMU must check its instance before anything else; the rest is valid.
    let raw = unsafe {
        match function {
            "FreeInstance" => {
                if let Some(free) = f.free_instance {
                    free(c);
                }
                return Ok("returned".into());
            }
            "GetReal" => f.get_real.map(|g| g(c, &vr, 1, &mut x)),
            "SetReal" => f.set_real.map(|g| g(c, &vr, 1, &x)),
            "GetInteger" => f.get_integer.map(|g| g(c, &vr, 1, &mut n)),
            "DoStep" => f.do_step.map(|g| g(c, 0.0, 0.001, 1)),
            "GetFMUstate" => {
                let mut st: Fmi2FmuState = null_mut();
                f.get_fmu_state.map(|g| g(c, &mut st))
            }
            "SetFMUstate" => f.set_fmu_state.map(|g| g(c, null_mut())),
            _ => {
                let component_fn = match function {
                    "EnterInitializationMode" => f.enter_initialization_mode,
                    "ExitInitializationMode" => f.exit_initialization_mode,
                    "Terminate" => f.terminate,
                    "Reset" => f.reset,
                    "CancelStep" => f.cancel_step,
                    _ => return Err(format!("no NULL-instance case for {function}")),
                };
                component_fn.map(|g| g(c))
            }
        }
    };
    let _ = live.terminate();
    match raw.map(Status::from_raw) {
        None => Ok("not exported".into()),
        Some(Status::Error | Status::Fatal) => Ok("refused".into()),
        Some(s) => Err(format!("a NULL instance returned {s}")),
    }
}

/// Get/Set with a NULL value-reference or value array and n = 1: fmi2Error with a message.
pub fn null_array(fmu: &Fmu, function: &str, which: &str) -> Result<String, String> {
    let i = brought_to(fmu, "stepping")?;
    let before = i.log();
    let c = i.component_ptr();
    let f = &fmu.library().functions;
    let vr = 0u32;
    let vrs: *const u32 = if which == "vr" { null() } else { &vr };
    let (mut x, mut n) = (0.0f64, 0i32);
    let mut s: ffi::Fmi2String = null();
    let nullify = |p: *mut u8| if which == "values" { null_mut() } else { p };
    // SAFETY: one of the two arrays is NULL on purpose; the other is valid for one element.
    let raw = unsafe {
        match function {
            "GetReal" => f
                .get_real
                .map(|g| g(c, vrs, 1, nullify((&mut x as *mut f64).cast()).cast())),
            "SetReal" => f
                .set_real
                .map(|g| g(c, vrs, 1, nullify((&mut x as *mut f64).cast()).cast())),
            "GetInteger" => f
                .get_integer
                .map(|g| g(c, vrs, 1, nullify((&mut n as *mut i32).cast()).cast())),
            "SetInteger" => f
                .set_integer
                .map(|g| g(c, vrs, 1, nullify((&mut n as *mut i32).cast()).cast())),
            "GetBoolean" => f
                .get_boolean
                .map(|g| g(c, vrs, 1, nullify((&mut n as *mut i32).cast()).cast())),
            "SetBoolean" => f
                .set_boolean
                .map(|g| g(c, vrs, 1, nullify((&mut n as *mut i32).cast()).cast())),
            "GetString" => f.get_string.map(|g| {
                g(
                    c,
                    vrs,
                    1,
                    nullify((&mut s as *mut ffi::Fmi2String).cast()).cast(),
                )
            }),
            "SetString" => f.set_string.map(|g| {
                g(
                    c,
                    vrs,
                    1,
                    nullify((&mut s as *mut ffi::Fmi2String).cast()).cast(),
                )
            }),
            _ => return Err(format!("no NULL-array case for {function}")),
        }
    };
    let Some(raw) = raw else {
        return Ok("not exported".into());
    };
    judge(false, Status::from_raw(raw), new_messages(&i, &before))
}

/// Get/Set of a value reference the FMU does not have: fmi2Error with a message.
pub fn bad_vr(fmu: &Fmu, function: &str) -> Result<String, String> {
    let i = brought_to(fmu, "stepping")?;
    let before = i.log();
    let c = i.component_ptr();
    let f = &fmu.library().functions;
    let vr = UNKNOWN_VR;
    let (mut x, mut n) = (0.0f64, 0i32);
    let mut s: ffi::Fmi2String = null();
    let text = CString::default();
    // SAFETY: valid arrays of one element.
    let raw = unsafe {
        match function {
            "GetReal" => f.get_real.map(|g| g(c, &vr, 1, &mut x)),
            "SetReal" => f.set_real.map(|g| g(c, &vr, 1, &x)),
            "GetInteger" => f.get_integer.map(|g| g(c, &vr, 1, &mut n)),
            "SetInteger" => f.set_integer.map(|g| g(c, &vr, 1, &n)),
            "GetBoolean" => f.get_boolean.map(|g| g(c, &vr, 1, &mut n)),
            "SetBoolean" => f.set_boolean.map(|g| g(c, &vr, 1, &n)),
            "GetString" => f.get_string.map(|g| g(c, &vr, 1, &mut s)),
            "SetString" => f.set_string.map(|g| g(c, &vr, 1, &text.as_ptr())),
            _ => return Err(format!("no unknown-VR case for {function}")),
        }
    };
    let Some(raw) = raw else {
        return Ok("not exported".into());
    };
    judge(false, Status::from_raw(raw), new_messages(&i, &before))
}

/// NaN, +-Inf and 1e300 into a Real input (while stepping, then a step) or parameter (before
/// initialization, then initialization and a step), each in a fresh instance: any answer but a
/// crash, and a message with every failure.
pub fn extreme(fmu: &Fmu, variable: &str) -> Result<String, String> {
    let md = &fmu.description;
    let v = md
        .variable_by_name(variable)
        .ok_or_else(|| format!("no variable {variable}"))?;
    let input = v.causality() == Causality::Input;
    let mut answers = Vec::new();
    for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300] {
        let mut i = brought_to(fmu, if input { "stepping" } else { "instantiated" })?;
        let before = i.log();
        let set = i.set_real(&[v.value_reference], &[value]).map_err(answered);
        let mut then = || -> Result<Status, Status> {
            if !input {
                i.setup_experiment(None, 0.0, None).map_err(answered)?;
                i.enter_initialization_mode().map_err(answered)?;
                i.exit_initialization_mode().map_err(answered)?;
            }
            i.do_step(0.0, step(md), true).map_err(answered)
        };
        let status = match set {
            Err(s) => s,
            Ok(_) => then().unwrap_or_else(|s| s),
        };
        let logged = new_messages(&i, &before);
        judge(true, status, logged).map_err(|w| format!("{value:e}: {w}"))?;
        answers.push(format!("{value:e}: {status}"));
    }
    Ok(answers.join(", "))
}

/// Bytes that are not UTF-8 into a String parameter before initialization: any answer but a
/// crash, a message with a failure.
pub fn not_utf8(fmu: &Fmu, variable: &str) -> Result<String, String> {
    let v = fmu
        .description
        .variable_by_name(variable)
        .ok_or_else(|| format!("no variable {variable}"))?;
    let mut i = brought_to(fmu, "instantiated")?;
    let before = i.log();
    let bytes: [u8; 4] = [0xff, 0xfe, 0x80, 0];
    let text: *const c_char = bytes.as_ptr().cast();
    let f = fmu
        .library()
        .functions
        .set_string
        .ok_or("no fmi2SetString")?;
    // SAFETY: a NUL-terminated byte string, not UTF-8 on purpose.
    let raw = unsafe { f(i.component_ptr(), &v.value_reference, 1, &text) };
    let mut status = Status::from_raw(raw);
    if !matches!(status, Status::Error | Status::Fatal) {
        status = i
            .setup_experiment(None, 0.0, None)
            .and_then(|_| i.enter_initialization_mode())
            .and_then(|_| i.exit_initialization_mode())
            .unwrap_or_else(answered);
    }
    judge(true, status, new_messages(&i, &before))
}
