//! FMU states (fmi2GetFMUstate / fmi2SetFMUstate, canSerializeFMUstate) of the composite FMUs.
//!
//! Each stateful block returns what it carries from one sample to the next as a plain serde struct
//! (`state()`) and takes it back (`set_state()`, which checks the sizes before it changes anything).
//! The FMUs write these structs with the export layer's `StateWriter`, which frames them (tag,
//! build identity, GUID, checksum; `fmi_export::fmu_state`) and refuses foreign, truncated or
//! corrupted buffers before a single field is read: what is left to check here is that a vector
//! has the length of the running block's.

/// `Err` naming `what` unless a saved vector has the length of the running block's.
pub fn check_len(what: &str, saved: usize, expected: usize) -> Result<(), String> {
    if saved == expected {
        Ok(())
    } else {
        Err(format!(
            "saved state: {what} has {saved} entries, this instance {expected}"
        ))
    }
}
