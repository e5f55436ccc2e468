//! The C side of the export layer: every FMI 2.0 CS function as a generic `unsafe fn`, which
//! [`crate::export_fmu!`] exports under its C name for one model type.
//!
//! Each function checks the instance pointer, the state, NULL arrays and value references, turns
//! pointers into slices, runs the safe [`Instance`] method inside `catch_unwind`, and logs every error
//! through the importer's logger. No panic crosses the C boundary.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::ffi::*;
use crate::fmu_state::{SavedState, STATE_MAGIC};
use crate::instance::{Instance, Instantiation, MAGIC};
use crate::model::Model;
use crate::resources;
use crate::state::{self, Modes};

type Result<T> = std::result::Result<T, String>;

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The instance behind `c`, if `c` is a live instance of this export layer.
///
/// # Safety
/// `c` must be NULL or a pointer returned by fmi2Instantiate of this library.
unsafe fn instance<'a, M: Model>(c: Fmi2Component) -> Option<&'a mut Instance<M>> {
    let inst = c.cast::<Instance<M>>();
    // SAFETY: the caller passes NULL or our own pointer; the magic check refuses freed instances.
    let inst = unsafe { inst.as_mut()? };
    (inst.magic == MAGIC).then_some(inst)
}

/// Runs `body` for a checked instance in an allowed state: the common frame of every function.
///
/// # Safety
/// As [`instance`].
unsafe fn with_instance<M: Model>(
    c: Fmi2Component,
    function: &str,
    allowed: Modes,
    body: impl FnOnce(&mut Instance<M>) -> std::result::Result<Fmi2Status, (Fmi2Status, String)>,
) -> Fmi2Status {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        eprintln!("{function}: invalid or NULL fmi2Component");
        return Fmi2Status::Error;
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        inst.log_call(function);
        inst.check_mode(function, allowed)
            .map_err(|m| (Fmi2Status::Error, m))
            .and_then(|()| body(inst))
    }));
    match outcome {
        Ok(Ok(status)) => status,
        Ok(Err((status, message))) => {
            let category = if status == Fmi2Status::Discard {
                "logStatusDiscard"
            } else {
                "logStatusError"
            };
            inst.logger.log(status, category, &message);
            status
        }
        Err(payload) => {
            inst.clock.mode = state::Mode::Error;
            inst.log_error(&format!(
                "{function}: internal error (panic): {}",
                panic_message(&*payload)
            ));
            Fmi2Status::Error
        }
    }
}

fn ok(r: Result<()>) -> std::result::Result<Fmi2Status, (Fmi2Status, String)> {
    r.map(|()| Fmi2Status::Ok)
        .map_err(|m| (Fmi2Status::Error, m))
}

/// A slice from a C array, refusing NULL with n > 0.
///
/// # Safety
/// `p` must be NULL or point to `n` valid elements.
unsafe fn slice<'a, T>(p: *const T, n: usize, function: &str, what: &str) -> Result<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{function}: {what} is NULL with {n} elements"));
    }
    // SAFETY: non-NULL, n elements per the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// As [`slice`], writable.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, function: &str, what: &str) -> Result<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{function}: {what} is NULL with {n} elements"));
    }
    // SAFETY: non-NULL, n elements per the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// # Safety
/// `p` must be NULL or a NUL-terminated string.
unsafe fn string<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: NUL-terminated per the caller's contract.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// fmi2Instantiate. `self_symbol` is any function of the FMU's library (to find `resources/` when
/// the importer passes no resource location).
///
/// # Safety
/// Pointers as the FMI standard defines them for fmi2Instantiate.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
    self_symbol: *const c_void,
) -> Fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the importer passes valid pointers or NULL.
        let callbacks = unsafe { functions.as_ref() }.copied();
        let Some(callbacks) = callbacks else {
            eprintln!("fmi2Instantiate: the callback functions are NULL");
            return std::ptr::null_mut();
        };
        // SAFETY: NUL-terminated strings or NULL.
        let (name, guid, location) = unsafe {
            (
                string(instance_name),
                string(guid),
                string(resource_location),
            )
        };
        let early = Instantiation {
            name: name.unwrap_or("?"),
            guid: "",
            resources: None,
            callbacks,
            logging_on: logging_on != 0,
        };
        match try_instantiate::<M>(name, fmu_type, guid, location, self_symbol, early) {
            Ok(inst) => Box::into_raw(Box::new(inst)).cast::<c_void>(),
            Err((logger, msg)) => {
                logger.log(Fmi2Status::Error, "logStatusError", &msg);
                std::ptr::null_mut()
            }
        }
    }));
    result.unwrap_or_else(|payload| {
        eprintln!(
            "fmi2Instantiate: internal error (panic): {}",
            panic_message(&*payload)
        );
        std::ptr::null_mut()
    })
}

fn try_instantiate<M: Model>(
    name: Option<&str>,
    fmu_type: c_int,
    guid: Option<&str>,
    location: Option<&str>,
    self_symbol: *const c_void,
    early: Instantiation<'_>,
) -> std::result::Result<Instance<M>, (crate::instance::Logger, String)> {
    let fail = |msg: String| {
        let logger = crate::instance::Logger::new(&early);
        Err((logger, msg))
    };
    let Some(name) = name.filter(|n| !n.is_empty()) else {
        return fail("fmi2Instantiate: the instance name is NULL or empty".into());
    };
    if fmu_type != FMI2_CO_SIMULATION {
        return fail(format!(
            "fmi2Instantiate: fmuType {fmu_type} is not supported: this FMU is Co-Simulation only (fmi2CoSimulation = 1)"
        ));
    }
    let Some(guid) = guid else {
        return fail("fmi2Instantiate: the GUID is NULL".into());
    };
    let resources = match location {
        Some(uri) => match resources::path_from_uri(uri) {
            Ok(p) => Some(p),
            Err(e) => return fail(format!("fmi2Instantiate: {e}")),
        },
        None => resources::resources_beside_library(self_symbol as usize),
    };
    Instance::new(Instantiation {
        name,
        guid,
        resources,
        ..early
    })
}

/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        if !c.is_null() {
            eprintln!("fmi2FreeInstance: invalid fmi2Component");
        }
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        inst.log_call("fmi2FreeInstance");
        inst.mark_freed();
        // SAFETY: `c` came from Box::into_raw in instantiate and is freed once (magic now FREED).
        drop(unsafe { Box::from_raw(c.cast::<Instance<M>>()) });
    }));
}

/// # Safety
/// Pointers as the FMI standard defines them.
pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    unsafe {
        with_instance::<M>(c, F, state::SET_DEBUG_LOGGING, |inst| {
            let ptrs =
                slice(categories, n, F, "categories[]").map_err(|m| (Fmi2Status::Error, m))?;
            let names = ptrs
                .iter()
                .map(|p| string(*p).ok_or_else(|| format!("{F}: a category is NULL or not UTF-8")))
                .collect::<Result<Vec<_>>>()
                .map_err(|m| (Fmi2Status::Error, m))?;
            ok(inst.set_debug_logging(logging_on != 0, &names))
        })
    }
}

/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", state::SETUP_EXPERIMENT, |inst| {
            ok(inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time)))
        })
    }
}

/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2EnterInitializationMode",
            state::ENTER_INITIALIZATION_MODE,
            |inst| ok(inst.enter_initialization_mode()),
        )
    }
}

/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            "fmi2ExitInitializationMode",
            state::EXIT_INITIALIZATION_MODE,
            |inst| ok(inst.exit_initialization_mode()),
        )
    }
}

/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2Terminate", state::TERMINATE, |inst| {
            ok(inst.terminate())
        })
    }
}

/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Fmi2Status {
    unsafe { with_instance::<M>(c, "fmi2Reset", state::RESET, |inst| ok(inst.reset())) }
}

/// Generates one get/set wrapper per FMI type around the matching `Instance` method. `$convert`
/// turns the C array `$v` into what the method takes: the slice itself for numbers (no allocation
/// per call: masters set inputs every step), owned strings for fmi2SetString.
macro_rules! value_access {
    ($get:ident, $set:ident, $c_get:literal, $c_set:literal, $t:ty, $in:ty,
     $inst_get:ident, $inst_set:ident, |$v:ident| $convert:expr) => {
        /// # Safety
        /// Pointers as the FMI standard defines them (arrays of `nvr` elements).
        pub unsafe fn $get<M: Model>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> Fmi2Status {
            unsafe {
                with_instance::<M>(c, $c_get, state::GET, |inst| {
                    let vrs = slice(vr, nvr, $c_get, "vr[]").map_err(|m| (Fmi2Status::Error, m))?;
                    let out = slice_mut(value, nvr, $c_get, "value[]")
                        .map_err(|m| (Fmi2Status::Error, m))?;
                    ok(inst.$inst_get(vrs, out))
                })
            }
        }

        /// # Safety
        /// Pointers as the FMI standard defines them (arrays of `nvr` elements).
        pub unsafe fn $set<M: Model>(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            nvr: usize,
            value: *const $in,
        ) -> Fmi2Status {
            unsafe {
                with_instance::<M>(c, $c_set, state::SET, |inst| {
                    let vrs = slice(vr, nvr, $c_set, "vr[]").map_err(|m| (Fmi2Status::Error, m))?;
                    let $v =
                        slice(value, nvr, $c_set, "value[]").map_err(|m| (Fmi2Status::Error, m))?;
                    let values = $convert.map_err(|m: String| (Fmi2Status::Error, m))?;
                    ok(inst.$inst_set(vrs, &values))
                })
            }
        }
    };
}

value_access!(
    get_real,
    set_real,
    "fmi2GetReal",
    "fmi2SetReal",
    f64,
    f64,
    get_real,
    set_real,
    |raw| Ok::<_, String>(raw)
);
value_access!(
    get_integer,
    set_integer,
    "fmi2GetInteger",
    "fmi2SetInteger",
    Fmi2Integer,
    Fmi2Integer,
    get_integer,
    set_integer,
    |raw| Ok::<_, String>(raw)
);
value_access!(
    get_boolean,
    set_boolean,
    "fmi2GetBoolean",
    "fmi2SetBoolean",
    Fmi2Boolean,
    Fmi2Boolean,
    get_boolean,
    set_boolean,
    |raw| Ok::<_, String>(raw)
);
value_access!(
    get_string,
    set_string,
    "fmi2GetString",
    "fmi2SetString",
    Fmi2String,
    Fmi2String,
    get_string,
    set_string,
    |raw| raw
        .iter()
        .map(|p| string(*p)
            .map(str::to_string)
            .ok_or_else(|| "fmi2SetString: a value is NULL or not UTF-8".to_string()))
        .collect::<Result<Vec<_>>>()
);

/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn do_step<M: Model>(
    c: Fmi2Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior: Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2DoStep", state::DO_STEP, |inst| {
            inst.do_step(current_communication_point, communication_step_size)
                .map(|()| Fmi2Status::Ok)
        })
    }
}

/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> Fmi2Status {
    // CANCEL_STEP is empty: doStep never returns fmi2Pending, so there is never a step to cancel.
    unsafe {
        with_instance::<M>(c, "fmi2CancelStep", state::CANCEL_STEP, |_| {
            Ok(Fmi2Status::Ok)
        })
    }
}

/// A function this FMU does not provide (its capability flag says so): fmi2Error with a message.
///
/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn unsupported<M: Model>(
    c: Fmi2Component,
    function: &'static str,
    allowed: Modes,
    why: &'static str,
) -> Fmi2Status {
    unsafe {
        with_instance::<M>(c, function, allowed, |_| {
            Err((
                Fmi2Status::Error,
                format!("{function}: not supported: {why}"),
            ))
        })
    }
}

/// fmi2GetStatus / fmi2GetIntegerStatus / fmi2GetStringStatus: nothing is ever pending.
///
/// # Safety
/// `c` is NULL or an instance of this library.
pub unsafe fn get_status_none<M: Model>(
    c: Fmi2Component,
    function: &'static str,
    kind: c_int,
) -> Fmi2Status {
    unsafe {
        with_instance::<M>(c, function, state::GET_STATUS, |_| {
            Err((
                Fmi2Status::Discard,
                format!("{function}: status kind {kind} is not available: doStep never returns fmi2Pending"),
            ))
        })
    }
}

/// # Safety
/// `value` is NULL or writable.
pub unsafe fn get_real_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    unsafe {
        with_instance::<M>(c, F, state::GET_STATUS, |inst| {
            let out = slice_mut(value, 1, F, "value").map_err(|m| (Fmi2Status::Error, m))?;
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return Err((
                    Fmi2Status::Discard,
                    format!("{F}: status kind {kind} is not available"),
                ));
            }
            if let Some(v) = out.first_mut() {
                *v = inst.clock.last_successful_time;
            }
            Ok(Fmi2Status::Ok)
        })
    }
}

/// # Safety
/// `value` is NULL or writable.
pub unsafe fn get_boolean_status<M: Model>(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    unsafe {
        with_instance::<M>(c, F, state::GET_STATUS, |inst| {
            let out = slice_mut(value, 1, F, "value").map_err(|m| (Fmi2Status::Error, m))?;
            if kind != FMI2_TERMINATED {
                return Err((
                    Fmi2Status::Discard,
                    format!("{F}: status kind {kind} is not available"),
                ));
            }
            if let Some(v) = out.first_mut() {
                *v = if inst.clock.terminated {
                    FMI2_TRUE
                } else {
                    FMI2_FALSE
                };
            }
            Ok(Fmi2Status::Ok)
        })
    }
}

/// The saved state behind an fmi2FMUstate, if it is one of ours.
///
/// # Safety
/// `s` is NULL or a state handed out by this library.
unsafe fn saved<'a>(s: Fmi2FmuState) -> Option<&'a mut SavedState> {
    // SAFETY: the magic check refuses foreign or freed states.
    let st = unsafe { s.cast::<SavedState>().as_mut()? };
    (st.magic == STATE_MAGIC).then_some(st)
}

fn new_state(bytes: Vec<u8>) -> Fmi2FmuState {
    Box::into_raw(Box::new(SavedState {
        magic: STATE_MAGIC,
        bytes,
    }))
    .cast()
}

/// # Safety
/// `state` is NULL or points to NULL or to a state of this library.
pub unsafe fn get_fmu_state<M: Model>(
    c: Fmi2Component,
    state_ptr: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    unsafe {
        with_instance::<M>(c, F, state::FMU_STATE, |inst| {
            let slot = state_ptr
                .as_mut()
                .ok_or_else(|| (Fmi2Status::Error, format!("{F}: FMUstate is NULL")))?;
            if slot.is_null() {
                let mut bytes = Vec::new();
                inst.save_state(&mut bytes)
                    .map_err(|m| (Fmi2Status::Error, m))?;
                *slot = new_state(bytes);
            } else {
                // Saving over a state saved before reuses its buffer: no allocation per step.
                let st = saved(*slot).ok_or_else(|| {
                    (
                        Fmi2Status::Error,
                        format!("{F}: *FMUstate is not a state of this FMU"),
                    )
                })?;
                inst.save_state(&mut st.bytes)
                    .map_err(|m| (Fmi2Status::Error, m))?;
            }
            Ok(Fmi2Status::Ok)
        })
    }
}

/// # Safety
/// `s` is a state of this library.
pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, s: Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    unsafe {
        with_instance::<M>(c, F, state::FMU_STATE, |inst| {
            let st = saved(s).ok_or_else(|| {
                (
                    Fmi2Status::Error,
                    format!("{F}: FMUstate is NULL or not a state of this FMU"),
                )
            })?;
            ok(inst.load_state(&st.bytes))
        })
    }
}

/// # Safety
/// `state_ptr` is NULL or points to NULL or to a state of this library.
pub unsafe fn free_fmu_state<M: Model>(
    c: Fmi2Component,
    state_ptr: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    unsafe {
        with_instance::<M>(c, F, state::FMU_STATE, |_| {
            let slot = state_ptr
                .as_mut()
                .ok_or_else(|| (Fmi2Status::Error, format!("{F}: FMUstate is NULL")))?;
            if slot.is_null() {
                return Ok(Fmi2Status::Ok);
            }
            let st = saved(*slot).ok_or_else(|| {
                (
                    Fmi2Status::Error,
                    format!("{F}: *FMUstate is not a state of this FMU"),
                )
            })?;
            st.magic = 0;
            drop(Box::from_raw(slot.cast::<SavedState>()));
            *slot = std::ptr::null_mut();
            Ok(Fmi2Status::Ok)
        })
    }
}

/// # Safety
/// Pointers as the FMI standard defines them.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi2Component,
    s: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    unsafe {
        with_instance::<M>(c, F, state::FMU_STATE, |_| {
            let st = saved(s).ok_or_else(|| {
                (
                    Fmi2Status::Error,
                    format!("{F}: FMUstate is NULL or not a state of this FMU"),
                )
            })?;
            let out = size
                .as_mut()
                .ok_or_else(|| (Fmi2Status::Error, format!("{F}: size is NULL")))?;
            *out = st.bytes.len();
            Ok(Fmi2Status::Ok)
        })
    }
}

/// # Safety
/// `buffer` holds `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi2Component,
    s: Fmi2FmuState,
    buffer: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    unsafe {
        with_instance::<M>(c, F, state::FMU_STATE, |_| {
            let st = saved(s).ok_or_else(|| {
                (
                    Fmi2Status::Error,
                    format!("{F}: FMUstate is NULL or not a state of this FMU"),
                )
            })?;
            if size < st.bytes.len() {
                return Err((
                    Fmi2Status::Error,
                    format!(
                        "{F}: buffer of {size} bytes is smaller than the state ({} bytes)",
                        st.bytes.len()
                    ),
                ));
            }
            let out = slice_mut(buffer.cast::<u8>(), st.bytes.len(), F, "serializedState[]")
                .map_err(|m| (Fmi2Status::Error, m))?;
            out.copy_from_slice(&st.bytes);
            Ok(Fmi2Status::Ok)
        })
    }
}

/// # Safety
/// `buffer` holds `size` readable bytes; `state_ptr` points to NULL or a state of this library.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi2Component,
    buffer: *const Fmi2Byte,
    size: usize,
    state_ptr: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    unsafe {
        with_instance::<M>(c, F, state::FMU_STATE, |inst| {
            if !M::CAN_SAVE_STATE {
                return Err((
                    Fmi2Status::Error,
                    format!("{F}: not supported: canSerializeFMUstate=false"),
                ));
            }
            let bytes = slice(buffer.cast::<u8>(), size, F, "serializedState[]")
                .map_err(|m| (Fmi2Status::Error, m))?;
            // Refuse garbage now rather than at fmi2SetFMUstate.
            inst.check_state(bytes)
                .map_err(|m| (Fmi2Status::Error, format!("{F}: {m}")))?;
            let slot = state_ptr
                .as_mut()
                .ok_or_else(|| (Fmi2Status::Error, format!("{F}: FMUstate is NULL")))?;
            if slot.is_null() {
                *slot = new_state(bytes.to_vec());
            } else {
                let st = saved(*slot).ok_or_else(|| {
                    (
                        Fmi2Status::Error,
                        format!("{F}: *FMUstate is not a state of this FMU"),
                    )
                })?;
                st.bytes = bytes.to_vec();
            }
            Ok(Fmi2Status::Ok)
        })
    }
}

/// `size_t fmiExportModelDescription(char *buffer, size_t size)`: the XML's length + 1; copies the
/// NUL-terminated XML into `buffer` when `size` is large enough. Used by `cargo xtask dist`.
///
/// # Safety
/// `buffer` is NULL or holds `size` writable bytes.
pub unsafe fn export_model_description<M: Model>(buffer: *mut c_char, size: usize) -> usize {
    let xml = catch_unwind(|| {
        crate::describe::model_description::<M>().map(|md| model_description::to_string(&md))
    });
    let xml = match xml {
        Ok(Ok(xml)) => xml,
        Ok(Err(e)) => {
            eprintln!("fmiExportModelDescription: {e}");
            return 0;
        }
        Err(_) => return 0,
    };
    let needed = xml.len() + 1;
    if !buffer.is_null() && size >= needed {
        // SAFETY: `buffer` holds at least `needed` bytes.
        unsafe {
            std::ptr::copy_nonoverlapping(xml.as_ptr(), buffer.cast::<u8>(), xml.len());
            *buffer.add(xml.len()) = 0;
        }
    }
    needed
}
