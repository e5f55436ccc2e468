//! The FMI 2.0 C types and function signatures (fmi2TypesPlatform.h, fmi2FunctionTypes.h), Co-Simulation
//! subset plus the functions every FMI 2.0 binary exports.

use std::ffi::{c_char, c_int, c_void};

pub type Fmi2Component = *mut c_void;
pub type Fmi2ComponentEnvironment = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2ValueReference = u32;
pub type Fmi2Real = f64;
pub type Fmi2Integer = c_int;
/// `fmi2Boolean` is an int: 0 = false, 1 = true.
pub type Fmi2Boolean = c_int;
pub type Fmi2String = *const c_char;
pub type Fmi2Byte = c_char;

pub const FMI2_TRUE: Fmi2Boolean = 1;
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// `fmi2Status` as the C enum's int value.
pub type Fmi2StatusRaw = c_int;

/// `fmi2Type`: fmi2ModelExchange = 0, fmi2CoSimulation = 1.
pub const FMI2_COSIMULATION: c_int = 1;

/// `fmi2StatusKind`.
pub const FMI2_DO_STEP_STATUS: c_int = 0;
pub const FMI2_PENDING_STATUS: c_int = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
pub const FMI2_TERMINATED: c_int = 3;

/// `fmi2CallbackLogger`: variadic in C; we only ever hand the FMU the C shim (csrc/logger.c).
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

/// `fmi2CallbackFunctions`; the FMU may keep the pointer, so it lives as long as the instance.
#[repr(C)]
pub struct Fmi2CallbackFunctions {
    pub logger: Option<Fmi2CallbackLogger>,
    pub allocate_memory: Option<Fmi2CallbackAllocateMemory>,
    pub free_memory: Option<Fmi2CallbackFreeMemory>,
    pub step_finished: Option<Fmi2StepFinished>,
    pub component_environment: Fmi2ComponentEnvironment,
}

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

unsafe extern "C" {
    /// The variadic logger from csrc/logger.c; its environment must start with a [`super::logger`] sink.
    pub fn cosim_fmi2_logger(
        env: Fmi2ComponentEnvironment,
        instance: Fmi2String,
        status: Fmi2StatusRaw,
        category: Fmi2String,
        message: Fmi2String,
        ...
    );
}
