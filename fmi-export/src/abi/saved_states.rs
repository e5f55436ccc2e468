//! fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate and (de)serialization: boxes around the
//! bytes of [`crate::fmu_state`], marked so that foreign pointers are refused.

use super::{ok, slice, slice_mut, with_instance};
use crate::ffi::*;
use crate::fmu_state::{SavedState, STATE_MAGIC};
use crate::model::Model;
use crate::state;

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

type Refusal = (Fmi2Status, String);

/// `*state_ptr`, the importer's slot for a state; refused when `state_ptr` is NULL.
///
/// # Safety
/// `state_ptr` is NULL or valid for writes.
unsafe fn slot<'a>(
    state_ptr: *mut Fmi2FmuState,
    function: &str,
) -> Result<&'a mut Fmi2FmuState, Refusal> {
    // SAFETY: the caller's contract.
    unsafe { state_ptr.as_mut() }
        .ok_or_else(|| (Fmi2Status::Error, format!("{function}: FMUstate is NULL")))
}

/// The state behind `s`, refused (naming `what` the importer passed) when it is not one of ours.
///
/// # Safety
/// As [`saved`].
unsafe fn ours<'a>(
    s: Fmi2FmuState,
    function: &str,
    what: &str,
) -> Result<&'a mut SavedState, Refusal> {
    // SAFETY: the caller's contract.
    unsafe { saved(s) }.ok_or_else(|| {
        (
            Fmi2Status::Error,
            format!("{function}: {what} is not a state of this FMU"),
        )
    })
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
            let slot = slot(state_ptr, F)?;
            if slot.is_null() {
                let mut bytes = Vec::new();
                inst.save_state(&mut bytes)
                    .map_err(|m| (Fmi2Status::Error, m))?;
                *slot = new_state(bytes);
            } else {
                // Saving over a state saved before reuses its buffer: no allocation per step.
                let st = ours(*slot, F, "*FMUstate")?;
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
            let st = ours(s, F, "FMUstate (NULL or foreign)")?;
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
            let slot = slot(state_ptr, F)?;
            if slot.is_null() {
                return Ok(Fmi2Status::Ok);
            }
            let st = ours(*slot, F, "*FMUstate")?;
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
            let st = ours(s, F, "FMUstate (NULL or foreign)")?;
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
            let st = ours(s, F, "FMUstate (NULL or foreign)")?;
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
            let slot = slot(state_ptr, F)?;
            if slot.is_null() {
                *slot = new_state(bytes.to_vec());
            } else {
                let st = ours(*slot, F, "*FMUstate")?;
                st.bytes = bytes.to_vec();
            }
            Ok(Fmi2Status::Ok)
        })
    }
}
