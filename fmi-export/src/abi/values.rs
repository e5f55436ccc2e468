//! fmi2Get* and fmi2Set* for every FMI type: one wrapper each around the matching `Instance` method.

use super::{ok, slice, slice_mut, string, with_instance, Result};
use crate::ffi::*;
use crate::model::Model;
use crate::state;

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
