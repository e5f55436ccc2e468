//! The C side of the export layer: every FMI 2.0 CS function as a generic `unsafe fn`, which
//! [`crate::export_fmu!`] exports under its C name for one model type.
//!
//! Each function checks the instance pointer, the state, NULL arrays and value references, turns
//! pointers into slices, runs the safe [`Instance`] method inside `catch_unwind`, and logs every error
//! through the importer's logger. No panic crosses the C boundary.

mod lifecycle;
mod saved_states;
mod stepping;
mod values;

pub use lifecycle::*;
pub use saved_states::*;
pub use stepping::*;
pub use values::*;

use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::ffi::*;
use crate::instance::{Instance, MAGIC};
use crate::model::Model;
use crate::state::{self, Modes};

pub(super) type Result<T> = std::result::Result<T, String>;

pub(super) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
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
pub(super) unsafe fn instance<'a, M: Model>(c: Fmi2Component) -> Option<&'a mut Instance<M>> {
    let inst = c.cast::<Instance<M>>();
    // SAFETY: the caller passes NULL or our own pointer; the magic check refuses freed instances.
    let inst = unsafe { inst.as_mut()? };
    (inst.magic == MAGIC).then_some(inst)
}

/// Runs `body` for a checked instance in an allowed state: the common frame of every function.
///
/// # Safety
/// As [`instance`].
pub(super) unsafe fn with_instance<M: Model>(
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

pub(super) fn ok(r: Result<()>) -> std::result::Result<Fmi2Status, (Fmi2Status, String)> {
    r.map(|()| Fmi2Status::Ok)
        .map_err(|m| (Fmi2Status::Error, m))
}

/// A slice from a C array, refusing NULL with n > 0.
///
/// # Safety
/// `p` must be NULL or point to `n` valid elements.
pub(super) unsafe fn slice<'a, T>(
    p: *const T,
    n: usize,
    function: &str,
    what: &str,
) -> Result<&'a [T]> {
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
pub(super) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    function: &str,
    what: &str,
) -> Result<&'a mut [T]> {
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
pub(super) unsafe fn string<'a>(p: *const c_char) -> Option<&'a str> {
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
