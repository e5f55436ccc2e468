//! fmi2DoStep, fmi2CancelStep, the status queries, and the functions this layer does not support.

use std::ffi::c_int;

use super::{slice_mut, with_instance};
use crate::ffi::*;
use crate::model::Model;
use crate::state::{self, Modes};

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
