//! fmi2Instantiate, fmi2FreeInstance and the calls that move an instance through its states around
//! stepping: debug logging, experiment setup, initialization, terminate, reset.

use std::ffi::{c_int, c_void};

use std::panic::{catch_unwind, AssertUnwindSafe};

use super::{instance, ok, panic_message, slice, string, with_instance, Result};
use crate::ffi::*;
use crate::instance::{Instance, Instantiation};
use crate::model::Model;
use crate::resources;
use crate::state;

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
        super::saved_states::free_states_of(c);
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
