//! One FMU instance: the `fmi2Component` with the callbacks and log it was created with.
//!
//! Calls return `Ok(status)` for OK, Warning, Discard and Pending, and `Err` for Error and Fatal (after
//! which the standard allows only fmi2FreeInstance, or fmi2Terminate/fmi2Reset after Error).

use super::ffi::{self, Fmi2Component, Fmi2FmuState};
use super::library::Library;
use super::logger::{LogEnv, LogRecord};
use super::status::{CallError, Status};
use std::collections::HashSet;
use std::ffi::{c_char, CStr, CString};
use std::ptr::NonNull;
use std::sync::{Arc, Mutex};

/// GUIDs of FMUs with canBeInstantiatedOnlyOncePerProcess that have a live instance.
static ONCE_PER_PROCESS: Mutex<Option<HashSet<String>>> = Mutex::new(None);

fn claim_once(guid: &str) -> bool {
    let mut set = ONCE_PER_PROCESS.lock().unwrap_or_else(|p| p.into_inner());
    set.get_or_insert_with(HashSet::new).insert(guid.to_owned())
}

fn release_once(guid: &str) {
    let mut set = ONCE_PER_PROCESS.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(s) = set.as_mut() {
        s.remove(guid);
    }
}

/// What `fmi2Instantiate` needs besides the library.
pub struct InstantiateArgs<'a> {
    pub instance_name: &'a str,
    pub guid: &'a str,
    /// `file:///...` URI of the unpacked `resources` directory.
    pub resource_uri: &'a str,
    pub visible: bool,
    pub logging_on: bool,
    pub only_once_per_process: bool,
}

/// A saved FMU state (fmi2FMUstate). Free it with [`Instance::free_state`]; it belongs to its instance.
pub struct FmuState(Fmi2FmuState);

// SAFETY: an opaque pointer owned by the FMU; it moves with its instance (which is Send).
unsafe impl Send for FmuState {}

/// An FMU instance. `Send`, not `Sync`: FMI 2.0 lets an instance be called from any thread, one call at a
/// time, and different instances concurrently.
pub struct Instance {
    component: NonNull<std::ffi::c_void>,
    library: Arc<Library>,
    name: String,
    once_guid: Option<String>,
    // The FMU may keep pointers to both for its whole life: boxed, and dropped after fmi2FreeInstance.
    _callbacks: Box<ffi::Fmi2CallbackFunctions>,
    env: Box<LogEnv>,
}

// SAFETY: the component pointer is only used through `&mut self`/`&self` of one Instance at a time (no
// Sync), which is the FMI 2.0 threading contract; the log environment is behind a Mutex.
unsafe impl Send for Instance {}

fn c_string(instance: &str, function: &'static str, s: &str) -> Result<CString, CallError> {
    CString::new(s).map_err(|_| CallError::Usage {
        instance: instance.to_owned(),
        function,
        message: format!("string {s:?} contains a NUL byte"),
    })
}

impl Instance {
    /// Calls fmi2Instantiate for Co-Simulation.
    pub fn new(library: Arc<Library>, args: &InstantiateArgs<'_>) -> Result<Instance, CallError> {
        let name = args.instance_name;
        let f = library
            .functions
            .instantiate
            .ok_or_else(|| missing(name, "fmi2Instantiate"))?;
        let once_guid = if args.only_once_per_process {
            if !claim_once(args.guid) {
                return Err(CallError::Usage {
                    instance: name.to_owned(),
                    function: "fmi2Instantiate",
                    message: "the FMU has canBeInstantiatedOnlyOncePerProcess and is already instantiated"
                        .into(),
                });
            }
            Some(args.guid.to_owned())
        } else {
            None
        };
        let release = |e: CallError| {
            if let Some(g) = &once_guid {
                release_once(g);
            }
            e
        };
        let c_name = c_string(name, "fmi2Instantiate", name).map_err(release)?;
        let c_guid = c_string(name, "fmi2Instantiate", args.guid).map_err(release)?;
        let c_uri = c_string(name, "fmi2Instantiate", args.resource_uri).map_err(release)?;
        let mut env = LogEnv::new(name);
        let env_ptr: *mut LogEnv = &mut *env;
        let callbacks = Box::new(ffi::Fmi2CallbackFunctions {
            logger: Some(ffi::cosim_fmi2_logger),
            allocate_memory: Some(libc::calloc),
            free_memory: Some(libc::free),
            step_finished: None,
            component_environment: env_ptr.cast(),
        });
        // SAFETY: all strings are NUL-terminated and outlive the call; callbacks and env outlive the
        // instance (they are dropped after fmi2FreeInstance in Drop).
        let component = unsafe {
            f(
                c_name.as_ptr(),
                ffi::FMI2_CO_SIMULATION,
                c_guid.as_ptr(),
                c_uri.as_ptr(),
                &*callbacks,
                i32::from(args.visible),
                i32::from(args.logging_on),
            )
        };
        let Some(component) = NonNull::new(component) else {
            return Err(release(CallError::Usage {
                instance: name.to_owned(),
                function: "fmi2Instantiate",
                message: "returned NULL".into(),
            }));
        };
        Ok(Instance {
            component,
            library,
            name: name.to_owned(),
            once_guid,
            _callbacks: callbacks,
            env,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU's recent log messages (last [`super::logger::KEPT_RECORDS`]).
    pub fn log(&self) -> Vec<LogRecord> {
        self.env.records()
    }

    fn raw(&self) -> Fmi2Component {
        self.component.as_ptr()
    }

    /// The fmi2Component, for tools that call the FMU's functions directly (the misuse suite of
    /// `tests/`: NULL arrays, lying sizes, calls out of order). Calls made through it bypass every
    /// check of this type; the instance stays owned here and is freed on drop.
    pub fn component_ptr(&self) -> Fmi2Component {
        self.raw()
    }

    fn check(&self, function: &'static str, raw: ffi::Fmi2StatusRaw) -> Result<Status, CallError> {
        let status = Status::from_raw(raw);
        if status.is_failure() {
            Err(CallError::Failed {
                instance: self.name.clone(),
                function,
                status,
                reason: self.env.reason(),
            })
        } else {
            Ok(status)
        }
    }

    fn lengths(&self, function: &'static str, a: usize, b: usize) -> Result<(), CallError> {
        if a == b {
            Ok(())
        } else {
            Err(CallError::Usage {
                instance: self.name.clone(),
                function,
                message: format!("{a} value references but {b} values"),
            })
        }
    }

    pub fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[&str],
    ) -> Result<Status, CallError> {
        const F: &str = "fmi2SetDebugLogging";
        let f = self
            .library
            .functions
            .set_debug_logging
            .ok_or_else(|| missing(&self.name, F))?;
        let owned = categories
            .iter()
            .map(|c| c_string(&self.name, F, c))
            .collect::<Result<Vec<_>, _>>()?;
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: ptrs holds ptrs.len() valid C strings that outlive the call.
        let raw = unsafe { f(self.raw(), i32::from(on), ptrs.len(), ptrs.as_ptr()) };
        self.check(F, raw)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Status, CallError> {
        const F: &str = "fmi2SetupExperiment";
        let f = self
            .library
            .functions
            .setup_experiment
            .ok_or_else(|| missing(&self.name, F))?;
        // SAFETY: plain values.
        let raw = unsafe {
            f(
                self.raw(),
                i32::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start_time,
                i32::from(stop_time.is_some()),
                stop_time.unwrap_or(0.0),
            )
        };
        self.check(F, raw)
    }

    fn component_call(
        &mut self,
        function: &'static str,
        f: Option<ffi::ComponentFn>,
    ) -> Result<Status, CallError> {
        let f = f.ok_or_else(|| missing(&self.name, function))?;
        // SAFETY: a live component.
        let raw = unsafe { f(self.raw()) };
        self.check(function, raw)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<Status, CallError> {
        let f = self.library.functions.enter_initialization_mode;
        self.component_call("fmi2EnterInitializationMode", f)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<Status, CallError> {
        let f = self.library.functions.exit_initialization_mode;
        self.component_call("fmi2ExitInitializationMode", f)
    }

    pub fn terminate(&mut self) -> Result<Status, CallError> {
        let f = self.library.functions.terminate;
        self.component_call("fmi2Terminate", f)
    }

    pub fn reset(&mut self) -> Result<Status, CallError> {
        let f = self.library.functions.reset;
        self.component_call("fmi2Reset", f)
    }

    pub fn cancel_step(&mut self) -> Result<Status, CallError> {
        let f = self.library.functions.cancel_step;
        self.component_call("fmi2CancelStep", f)
    }

    /// fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint).
    pub fn do_step(&mut self, t: f64, h: f64, no_set_prior: bool) -> Result<Status, CallError> {
        const F: &str = "fmi2DoStep";
        let f = self
            .library
            .functions
            .do_step
            .ok_or_else(|| missing(&self.name, F))?;
        // SAFETY: plain values.
        let raw = unsafe { f(self.raw(), t, h, i32::from(no_set_prior)) };
        self.check(F, raw)
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<Status, CallError> {
        const F: &str = "fmi2GetReal";
        self.lengths(F, vrs.len(), values.len())?;
        let f = self
            .library
            .functions
            .get_real
            .ok_or_else(|| missing(&self.name, F))?;
        // SAFETY: both slices have vrs.len() elements.
        let raw = unsafe { f(self.raw(), vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check(F, raw)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, CallError> {
        const F: &str = "fmi2SetReal";
        self.lengths(F, vrs.len(), values.len())?;
        let f = self
            .library
            .functions
            .set_real
            .ok_or_else(|| missing(&self.name, F))?;
        // SAFETY: both slices have vrs.len() elements.
        let raw = unsafe { f(self.raw(), vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(F, raw)
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<Status, CallError> {
        const F: &str = "fmi2GetInteger";
        self.lengths(F, vrs.len(), values.len())?;
        let f = self
            .library
            .functions
            .get_integer
            .ok_or_else(|| missing(&self.name, F))?;
        // SAFETY: both slices have vrs.len() elements.
        let raw = unsafe { f(self.raw(), vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check(F, raw)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, CallError> {
        const F: &str = "fmi2SetInteger";
        self.lengths(F, vrs.len(), values.len())?;
        let f = self
            .library
            .functions
            .set_integer
            .ok_or_else(|| missing(&self.name, F))?;
        // SAFETY: both slices have vrs.len() elements.
        let raw = unsafe { f(self.raw(), vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(F, raw)
    }

    /// Booleans as fmi2Boolean ints (0 false, else true): no conversion buffer, for the hot path.
    pub fn get_boolean_raw(
        &mut self,
        vrs: &[u32],
        values: &mut [i32],
    ) -> Result<Status, CallError> {
        const F: &str = "fmi2GetBoolean";
        self.lengths(F, vrs.len(), values.len())?;
        let f = self
            .library
            .functions
            .get_boolean
            .ok_or_else(|| missing(&self.name, F))?;
        // SAFETY: both slices have vrs.len() elements.
        let raw = unsafe { f(self.raw(), vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check(F, raw)
    }

    pub fn set_boolean_raw(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, CallError> {
        const F: &str = "fmi2SetBoolean";
        self.lengths(F, vrs.len(), values.len())?;
        let f = self
            .library
            .functions
            .set_boolean
            .ok_or_else(|| missing(&self.name, F))?;
        // SAFETY: both slices have vrs.len() elements.
        let raw = unsafe { f(self.raw(), vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(F, raw)
    }

    /// Booleans as Rust bools (allocates a conversion buffer; see [`Self::get_boolean_raw`]).
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<Status, CallError> {
        let mut ints = vec![0; values.len()];
        let status = self.get_boolean_raw(vrs, &mut ints)?;
        for (v, i) in values.iter_mut().zip(&ints) {
            *v = *i != 0;
        }
        Ok(status)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<Status, CallError> {
        let ints: Vec<i32> = values.iter().map(|b| i32::from(*b)).collect();
        self.set_boolean_raw(vrs, &ints)
    }

    /// Strings are copied out at once: the FMU's pointers are valid only until its next call.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<(Status, Vec<String>), CallError> {
        const F: &str = "fmi2GetString";
        let f = self
            .library
            .functions
            .get_string
            .ok_or_else(|| missing(&self.name, F))?;
        let mut ptrs: Vec<*const c_char> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: both buffers have vrs.len() elements.
        let raw = unsafe { f(self.raw(), vrs.as_ptr(), vrs.len(), ptrs.as_mut_ptr()) };
        let status = self.check(F, raw)?;
        let strings = ptrs
            .iter()
            .map(|p| {
                if p.is_null() {
                    String::new()
                } else {
                    // SAFETY: the FMU returned NUL-terminated strings valid until its next call.
                    unsafe { CStr::from_ptr(*p) }.to_string_lossy().into_owned()
                }
            })
            .collect();
        Ok((status, strings))
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<Status, CallError> {
        const F: &str = "fmi2SetString";
        self.lengths(F, vrs.len(), values.len())?;
        let f = self
            .library
            .functions
            .set_string
            .ok_or_else(|| missing(&self.name, F))?;
        let owned = values
            .iter()
            .map(|s| c_string(&self.name, F, s))
            .collect::<Result<Vec<_>, _>>()?;
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: both buffers have vrs.len() elements; the strings outlive the call.
        let raw = unsafe { f(self.raw(), vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) };
        self.check(F, raw)
    }

    /// fmi2GetFMUstate. Pass the previous state to have the FMU overwrite it in place (no allocation).
    pub fn get_state(&mut self, reuse: Option<FmuState>) -> Result<FmuState, CallError> {
        const F: &str = "fmi2GetFMUstate";
        let f = self
            .library
            .functions
            .get_fmu_state
            .ok_or_else(|| missing(&self.name, F))?;
        let mut state = reuse.map_or(std::ptr::null_mut(), |s| s.0);
        // SAFETY: state is NULL or a state this instance returned earlier.
        let raw = unsafe { f(self.raw(), &mut state) };
        self.check(F, raw)?;
        Ok(FmuState(state))
    }

    pub fn set_state(&mut self, state: &FmuState) -> Result<Status, CallError> {
        const F: &str = "fmi2SetFMUstate";
        let f = self
            .library
            .functions
            .set_fmu_state
            .ok_or_else(|| missing(&self.name, F))?;
        // SAFETY: a state this instance returned.
        let raw = unsafe { f(self.raw(), state.0) };
        self.check(F, raw)
    }

    pub fn free_state(&mut self, state: FmuState) -> Result<Status, CallError> {
        const F: &str = "fmi2FreeFMUstate";
        let f = self
            .library
            .functions
            .free_fmu_state
            .ok_or_else(|| missing(&self.name, F))?;
        let mut s = state.0;
        // SAFETY: a state this instance returned; the FMU sets it to NULL.
        let raw = unsafe { f(self.raw(), &mut s) };
        self.check(F, raw)
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): the FMU asks to end the simulation.
    pub fn terminated(&mut self) -> Result<bool, CallError> {
        const F: &str = "fmi2GetBooleanStatus";
        let f = self
            .library
            .functions
            .get_boolean_status
            .ok_or_else(|| missing(&self.name, F))?;
        let mut value = 0;
        // SAFETY: one int out-parameter.
        let raw = unsafe { f(self.raw(), ffi::FMI2_TERMINATED, &mut value) };
        self.check(F, raw)?;
        Ok(value != 0)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&mut self) -> Result<f64, CallError> {
        const F: &str = "fmi2GetRealStatus";
        let f = self
            .library
            .functions
            .get_real_status
            .ok_or_else(|| missing(&self.name, F))?;
        let mut value = f64::NAN;
        // SAFETY: one double out-parameter.
        let raw = unsafe { f(self.raw(), ffi::FMI2_LAST_SUCCESSFUL_TIME, &mut value) };
        self.check(F, raw)?;
        Ok(value)
    }
}

fn missing(instance: &str, function: &'static str) -> CallError {
    CallError::Missing {
        instance: instance.to_owned(),
        function,
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if let Some(f) = self.library.functions.free_instance {
            // SAFETY: the component is live and freed exactly once; callbacks/env outlive this call.
            unsafe { f(self.raw()) };
            log::debug!("{}: fmi2FreeInstance", self.name);
        }
        if let Some(g) = &self.once_guid {
            release_once(g);
        }
    }
}
