//! modelDescription.xml as the built FMU library serves it.
//!
//! Every cdylib made with `fmi_export::export_fmu!` exports
//! `size_t fmiExportModelDescription(char *buffer, size_t size)`: it returns the XML's length in bytes
//! plus one and, when `size` is at least that, copies the NUL-terminated XML into `buffer`. Asking the
//! library (instead of a second generator) guarantees the XML describes exactly the ABI that ships.

use std::ffi::c_char;
use std::path::Path;

use crate::Result;

/// The symbol every exported FMU library provides besides the FMI functions.
const SYMBOL: &[u8] = b"fmiExportModelDescription";

/// No real description comes near this; a larger answer means a broken library, not a big model.
const MAX_LEN: usize = 64 << 20;

type DescribeFn = unsafe extern "C" fn(*mut c_char, usize) -> usize;

/// Loads `library`, asks it for its modelDescription.xml (once with size 0 for the length) and unloads it.
pub fn model_description_xml(library: &Path) -> Result<String> {
    let shown = library.display();
    // SAFETY: loading runs the library's initialisers; our FMU libraries are Rust cdylibs without
    // load-time side effects beyond the Rust runtime's.
    let lib = unsafe { libloading::Library::new(library) }
        .map_err(|e| format!("cannot load {shown}: {e}"))?;
    // SAFETY: the signature is the one `export_fmu!` defines for this symbol.
    let describe: libloading::Symbol<DescribeFn> = unsafe { lib.get(SYMBOL) }.map_err(|e| {
        format!("{shown} does not export fmiExportModelDescription (made without fmi_export::export_fmu!?): {e}")
    })?;
    // SAFETY: size 0 means the function writes nothing and only reports the length.
    let needed = unsafe { describe(std::ptr::null_mut(), 0) };
    if needed == 0 || needed > MAX_LEN {
        return Err(format!(
            "{shown}: fmiExportModelDescription reports an implausible length {needed}"
        )
        .into());
    }
    let mut buffer = vec![0u8; needed];
    // SAFETY: the buffer holds `needed` bytes, as the function asked for.
    let written = unsafe { describe(buffer.as_mut_ptr().cast::<c_char>(), buffer.len()) };
    if written != needed {
        return Err(format!(
            "{shown}: fmiExportModelDescription changed its length ({needed}, then {written})"
        )
        .into());
    }
    match buffer.pop() {
        Some(0) => {}
        _ => return Err(format!("{shown}: the description is not NUL-terminated").into()),
    }
    if buffer.contains(&0) {
        return Err(format!("{shown}: the description has a NUL byte before its end").into());
    }
    Ok(String::from_utf8(buffer)
        .map_err(|e| format!("{shown}: the description is not UTF-8: {e}"))?)
}
