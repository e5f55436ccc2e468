//! fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate and (de)serialization: boxes around the
//! bytes of [`crate::fmu_state`], listed while they live so that foreign, freed and stale pointers
//! are refused without being read.

use super::{ok, slice, slice_mut, with_instance};
use crate::ffi::*;
use crate::fmu_state::{SavedState, STATE_MAGIC};
use crate::model::Model;
use crate::state;
use std::collections::BTreeMap;
use std::sync::{Mutex, MutexGuard};

/// Every state this library handed out and has not freed: its address -> the instance that made
/// it. A pointer not listed (another FMU's state, one freed, one of an instance freed since: FMI
/// 2.0 Section 2.1.8 frees an instance's states with it) is refused before it is dereferenced.
static LIVE: Mutex<BTreeMap<usize, usize>> = Mutex::new(BTreeMap::new());

fn live() -> MutexGuard<'static, BTreeMap<usize, usize>> {
    // A panic elsewhere while the lock was held leaves the map itself consistent.
    LIVE.lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// The saved state behind an fmi2FMUstate, if it is one of ours and alive.
///
/// # Safety
/// No other reference to the state is in use (the importer's contract: one call at a time per
/// state).
unsafe fn saved<'a>(s: Fmi2FmuState) -> Option<&'a mut SavedState> {
    if !live().contains_key(&(s as usize)) {
        return None;
    }
    // SAFETY: listed, so a live box made by `new_state`; the magic check is a second guard.
    let st = unsafe { s.cast::<SavedState>().as_mut()? };
    (st.magic == STATE_MAGIC).then_some(st)
}

/// A new state of instance `owner`, listed.
fn new_state(bytes: Vec<u8>, owner: Fmi2Component) -> Fmi2FmuState {
    let s: Fmi2FmuState = Box::into_raw(Box::new(SavedState {
        magic: STATE_MAGIC,
        bytes,
    }))
    .cast();
    live().insert(s as usize, owner as usize);
    s
}

/// Unlists and frees state `s` (listed, so a box of `new_state`).
///
/// # Safety
/// `s` was listed until now and nothing else refers to it.
unsafe fn drop_state(s: Fmi2FmuState) {
    // SAFETY: the caller's contract; the magic is cleared for importers that read it anyway.
    let mut st = unsafe { Box::from_raw(s.cast::<SavedState>()) };
    st.magic = 0;
}

/// Frees every state instance `c` made and did not free (fmi2FreeInstance frees all it allocated).
pub(crate) fn free_states_of(c: Fmi2Component) {
    let mine: Vec<usize> = {
        let mut map = live();
        let mine: Vec<usize> = map
            .iter()
            .filter(|(_, owner)| **owner == c as usize)
            .map(|(s, _)| *s)
            .collect();
        mine.iter().for_each(|s| {
            map.remove(s);
        });
        mine
    };
    for s in mine {
        // SAFETY: listed until just now, made by `new_state`; unlisted, so no one else frees it.
        unsafe { drop_state(s as Fmi2FmuState) };
    }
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
                *slot = new_state(bytes, c);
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
            let st = ours(
                s,
                F,
                "FMUstate (NULL, freed, foreign, or of a freed instance)",
            )?;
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
            ours(
                *slot,
                F,
                "*FMUstate (freed, foreign, or of a freed instance)",
            )?;
            live().remove(&(*slot as usize));
            drop_state(*slot);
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
                *slot = new_state(bytes.to_vec(), c);
            } else {
                let st = ours(*slot, F, "*FMUstate")?;
                st.bytes = bytes.to_vec();
            }
            Ok(Fmi2Status::Ok)
        })
    }
}
