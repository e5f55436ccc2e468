//! Loading an FMU's shared library and resolving its FMI 2.0 functions.
//!
//! Every function is looked up; the ones a Co-Simulation run needs (and the FMU-state functions when the
//! FMU declares `canGetAndSetFMUstate`) are mandatory, and all missing mandatory ones are listed in a
//! single error. The rest stay `None` and fail with [`super::CallError::Missing`] if ever called.

use super::ffi;
use std::path::{Path, PathBuf};

macro_rules! function_table {
    ($($field:ident: $ty:ident = $symbol:literal,)*) => {
        /// The resolved FMI 2.0 functions of one shared library.
        #[derive(Clone, Copy, Default)]
        pub struct Functions {
            $(pub $field: Option<ffi::$ty>,)*
        }

        impl Functions {
            /// Looks every function up by its `fmi2` name (no prefix: FMI 2.0 Section 2.1.1 default).
            ///
            /// # Safety
            /// `lib` must be an FMI 2.0 binary, so that each symbol has the declared signature.
            unsafe fn resolve(lib: &libloading::Library) -> Functions {
                Functions {
                    $($field: unsafe { lib.get::<ffi::$ty>($symbol.as_bytes()) }.ok().map(|s| *s),)*
                }
            }

            /// (C name, present?) for every function in the table.
            pub fn presence(&self) -> Vec<(&'static str, bool)> {
                vec![$((
                    $symbol.trim_end_matches('\0'),
                    self.$field.is_some(),
                ),)*]
            }
        }
    };
}

function_table! {
    get_types_platform: GetTypesPlatform = "fmi2GetTypesPlatform\0",
    get_version: GetVersion = "fmi2GetVersion\0",
    set_debug_logging: SetDebugLogging = "fmi2SetDebugLogging\0",
    instantiate: Instantiate = "fmi2Instantiate\0",
    free_instance: FreeInstance = "fmi2FreeInstance\0",
    setup_experiment: SetupExperiment = "fmi2SetupExperiment\0",
    enter_initialization_mode: ComponentFn = "fmi2EnterInitializationMode\0",
    exit_initialization_mode: ComponentFn = "fmi2ExitInitializationMode\0",
    terminate: ComponentFn = "fmi2Terminate\0",
    reset: ComponentFn = "fmi2Reset\0",
    get_real: GetReal = "fmi2GetReal\0",
    get_integer: GetInteger = "fmi2GetInteger\0",
    get_boolean: GetInteger = "fmi2GetBoolean\0",
    get_string: GetString = "fmi2GetString\0",
    set_real: SetReal = "fmi2SetReal\0",
    set_integer: SetInteger = "fmi2SetInteger\0",
    set_boolean: SetInteger = "fmi2SetBoolean\0",
    set_string: SetString = "fmi2SetString\0",
    get_fmu_state: GetFmuState = "fmi2GetFMUstate\0",
    set_fmu_state: SetFmuState = "fmi2SetFMUstate\0",
    free_fmu_state: GetFmuState = "fmi2FreeFMUstate\0",
    serialized_fmu_state_size: SerializedFmuStateSize = "fmi2SerializedFMUstateSize\0",
    serialize_fmu_state: SerializeFmuState = "fmi2SerializeFMUstate\0",
    de_serialize_fmu_state: DeSerializeFmuState = "fmi2DeSerializeFMUstate\0",
    get_directional_derivative: GetDirectionalDerivative = "fmi2GetDirectionalDerivative\0",
    set_real_input_derivatives: SetRealInputDerivatives = "fmi2SetRealInputDerivatives\0",
    get_real_output_derivatives: GetRealOutputDerivatives = "fmi2GetRealOutputDerivatives\0",
    do_step: DoStep = "fmi2DoStep\0",
    cancel_step: ComponentFn = "fmi2CancelStep\0",
    get_status: GetStatus = "fmi2GetStatus\0",
    get_real_status: GetRealStatus = "fmi2GetRealStatus\0",
    get_integer_status: GetIntegerStatus = "fmi2GetIntegerStatus\0",
    get_boolean_status: GetIntegerStatus = "fmi2GetBooleanStatus\0",
    get_string_status: GetStringStatus = "fmi2GetStringStatus\0",
}

/// Functions a Co-Simulation master cannot do without.
const CORE: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Mandatory when the description says `canGetAndSetFMUstate="true"`.
const STATE: &[&str] = &["fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate"];

#[derive(Debug, thiserror::Error)]
pub enum LibraryError {
    #[error("cannot load {path}: {message}")]
    Open { path: PathBuf, message: String },
    #[error("{path} lacks mandatory FMI 2.0 functions: {}", missing.join(", "))]
    MissingFunctions {
        path: PathBuf,
        missing: Vec<&'static str>,
    },
}

/// A loaded FMU binary. Instances keep it alive through an `Arc`.
pub struct Library {
    pub functions: Functions,
    pub path: PathBuf,
    // Dropped last: the function pointers above point into it.
    _lib: libloading::Library,
}

impl Library {
    /// Loads `path` and resolves the functions; `needs_state` adds the FMU-state functions to the
    /// mandatory set.
    ///
    /// RTLD_LOCAL keeps two FMUs' `fmi2DoStep` apart. RTLD_NODELETE keeps the code mapped until the
    /// process exits: FMUs with process-wide runtimes do not survive being unloaded while another FMU
    /// still uses that runtime (a pythonfmu FMU finalises the embedded interpreter on unload, and the
    /// next pythonfmu FMU then crashes).
    pub fn open(path: &Path, needs_state: bool) -> Result<Library, LibraryError> {
        use libloading::os::unix::{Library as UnixLibrary, RTLD_LAZY, RTLD_LOCAL};
        // SAFETY: loading runs the library's initialisers; an FMU binary is trusted code by definition
        // of what a co-simulation master does.
        let lib =
            unsafe { UnixLibrary::open(Some(path), RTLD_LAZY | RTLD_LOCAL | libc::RTLD_NODELETE) }
                .map(libloading::Library::from)
                .map_err(|e| LibraryError::Open {
                    path: path.to_path_buf(),
                    message: e.to_string(),
                })?;
        // SAFETY: the symbols are the FMI 2.0 functions with the signatures in ffi.rs.
        let functions = unsafe { Functions::resolve(&lib) };
        let missing = missing_mandatory(&functions, needs_state);
        if !missing.is_empty() {
            return Err(LibraryError::MissingFunctions {
                path: path.to_path_buf(),
                missing,
            });
        }
        Ok(Library {
            functions,
            path: path.to_path_buf(),
            _lib: lib,
        })
    }
}

/// The mandatory functions `functions` lacks, in FMI header order.
pub fn missing_mandatory(functions: &Functions, needs_state: bool) -> Vec<&'static str> {
    functions
        .presence()
        .into_iter()
        .filter(|(name, present)| {
            !present && (CORE.contains(name) || (needs_state && STATE.contains(name)))
        })
        .map(|(name, _)| name)
        .collect()
}

/// Makes a shared library's symbols global (RTLD_NOW | RTLD_GLOBAL) for the rest of the process.
///
/// pythonfmu binaries do not link libpython: they expect the host process to provide the Python C API,
/// as a Python interpreter does. A Rust master provides it by preloading libpython this way.
pub fn preload_global(path: &Path) -> Result<(), LibraryError> {
    use libloading::os::unix::{Library as UnixLibrary, RTLD_GLOBAL, RTLD_NOW};
    // SAFETY: as for `Library::open`: loading runs trusted initialisers.
    let lib = unsafe { UnixLibrary::open(Some(path), RTLD_NOW | RTLD_GLOBAL) }.map_err(|e| {
        LibraryError::Open {
            path: path.to_path_buf(),
            message: e.to_string(),
        }
    })?;
    // Never unloaded: its symbols must stay resolvable for every FMU loaded later.
    std::mem::forget(lib);
    Ok(())
}
