//! The FMI 2.0 C API (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`): types, constants and the
//! signatures of the functions every FMI 2.0 Co-Simulation binary exports, declared once for both sides
//! of the boundary: `fmi-export` (the FMUs) implements them, `co-sim-master` (the importer) calls them.
//!
//! Statuses cross the boundary as [`Fmi2StatusRaw`] in the signatures, because an importer must accept
//! whatever int a foreign FMU returns; an exporter returns the [`Fmi2Status`] enum, which has the same
//! ABI (`#[repr(C)]`, values 0..=5).
#![no_std]

use core::ffi::{c_char, c_int, c_uint, c_void};

pub type Fmi2Component = *mut c_void;
pub type Fmi2ComponentEnvironment = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2ValueReference = c_uint;
pub type Fmi2Real = f64;
pub type Fmi2Integer = c_int;
/// `fmi2Boolean` is an `int`: 0 is false, anything else true.
pub type Fmi2Boolean = c_int;
pub type Fmi2String = *const c_char;
pub type Fmi2Byte = c_char;

pub const FMI2_TRUE: Fmi2Boolean = 1;
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// `fmi2Status`, as an exporter returns it.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Fmi2Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// `fmi2Status` as the C enum's int value, as an importer receives it (any int may come back).
pub type Fmi2StatusRaw = c_int;

/// `fmi2Type`.
pub const FMI2_MODEL_EXCHANGE: c_int = 0;
pub const FMI2_CO_SIMULATION: c_int = 1;

/// `fmi2StatusKind`.
pub const FMI2_DO_STEP_STATUS: c_int = 0;
pub const FMI2_PENDING_STATUS: c_int = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
pub const FMI2_TERMINATED: c_int = 3;

/// `fmi2CallbackLogger`: variadic in C. The exporter calls it as
/// `logger(env, instance, status, category, "%s", message)`, so no message text is read as a format.
pub type Fmi2CallbackLogger = unsafe extern "C" fn(
    Fmi2ComponentEnvironment,
    Fmi2String,
    Fmi2StatusRaw,
    Fmi2String,
    Fmi2String,
    ...
);
pub type Fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type Fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
pub type Fmi2StepFinished = unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2StatusRaw);

/// `fmi2CallbackFunctions`; the FMU may keep the pointer, so the importer keeps it alive as long as
/// the instance.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    pub logger: Option<Fmi2CallbackLogger>,
    pub allocate_memory: Option<Fmi2CallbackAllocateMemory>,
    pub free_memory: Option<Fmi2CallbackFreeMemory>,
    pub step_finished: Option<Fmi2StepFinished>,
    pub component_environment: Fmi2ComponentEnvironment,
}

// The functions an FMI 2.0 Co-Simulation binary exports (`fmi2<Name>`), Model Exchange excluded.

pub type GetTypesPlatform = unsafe extern "C" fn() -> *const c_char;
pub type GetVersion = unsafe extern "C" fn() -> *const c_char;
pub type SetDebugLogging =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, usize, *const Fmi2String) -> Fmi2StatusRaw;
pub type Instantiate = unsafe extern "C" fn(
    Fmi2String,
    c_int,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
pub type FreeInstance = unsafe extern "C" fn(Fmi2Component);
pub type SetupExperiment = unsafe extern "C" fn(
    Fmi2Component,
    Fmi2Boolean,
    Fmi2Real,
    Fmi2Real,
    Fmi2Boolean,
    Fmi2Real,
) -> Fmi2StatusRaw;
pub type ComponentFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2StatusRaw;
pub type GetReal = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2Real,
) -> Fmi2StatusRaw;
pub type GetInteger = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2Integer,
) -> Fmi2StatusRaw;
pub type GetString = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2String,
) -> Fmi2StatusRaw;
pub type SetReal = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Real,
) -> Fmi2StatusRaw;
pub type SetInteger = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Integer,
) -> Fmi2StatusRaw;
pub type SetString = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2String,
) -> Fmi2StatusRaw;
pub type GetFmuState = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2StatusRaw;
pub type SetFmuState = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> Fmi2StatusRaw;
pub type SerializedFmuStateSize =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> Fmi2StatusRaw;
pub type SerializeFmuState =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut Fmi2Byte, usize) -> Fmi2StatusRaw;
pub type DeSerializeFmuState =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2Byte, usize, *mut Fmi2FmuState) -> Fmi2StatusRaw;
pub type GetDirectionalDerivative = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Real,
    *mut Fmi2Real,
) -> Fmi2StatusRaw;
pub type SetRealInputDerivatives = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Integer,
    *const Fmi2Real,
) -> Fmi2StatusRaw;
pub type GetRealOutputDerivatives = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Integer,
    *mut Fmi2Real,
) -> Fmi2StatusRaw;
pub type DoStep =
    unsafe extern "C" fn(Fmi2Component, Fmi2Real, Fmi2Real, Fmi2Boolean) -> Fmi2StatusRaw;
pub type GetStatus =
    unsafe extern "C" fn(Fmi2Component, c_int, *mut Fmi2StatusRaw) -> Fmi2StatusRaw;
pub type GetRealStatus = unsafe extern "C" fn(Fmi2Component, c_int, *mut Fmi2Real) -> Fmi2StatusRaw;
pub type GetIntegerStatus =
    unsafe extern "C" fn(Fmi2Component, c_int, *mut Fmi2Integer) -> Fmi2StatusRaw;
pub type GetStringStatus =
    unsafe extern "C" fn(Fmi2Component, c_int, *mut Fmi2String) -> Fmi2StatusRaw;
