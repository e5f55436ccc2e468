//! [`Harness`]: a model driven in process through the real export layer, as an importer drives the
//! FMU: the [`crate::abi`] functions on a real `fmi2Component`, so tests see exactly the layer's
//! call semantics (state machine, argument checks, rebuild and retune after parameter sets, outputs
//! refreshed on the first get after a set, FMU states framed and checked) without packaging a
//! shared library. Errors are the messages the layer logged.
//!
//! Values go by variable name (value references looked up once, at instantiation) or, for a loop
//! that exchanges many signals every step, by value-reference slices ([`Harness::value_references`],
//! [`Harness::get_reals`], [`Harness::set_reals`]), which allocate nothing.

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::marker::PhantomData;
use std::path::Path;
use std::sync::Mutex;

use crate::abi;
use crate::ffi::*;
use crate::model::Model;
use crate::variable::Access;

type Result<T> = std::result::Result<T, String>;

/// One message the layer logged through the importer's logger.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Message {
    /// The `fmi2Status` it was logged with (0 = fmi2OK ... 4 = fmi2Fatal).
    pub status: Fmi2StatusRaw,
    /// The log category (`logStatusError`, `logEvents`, ...).
    pub category: String,
    pub text: String,
}

/// The FMI base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
}

/// What fmi2DoStep did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Step {
    /// fmi2OK (or fmi2Warning): the instance is at t + h.
    Completed,
    /// fmi2Discard, with what the layer logged: retry with a smaller step, or the model ended
    /// ([`Harness::terminated`]).
    Discarded(String),
}

/// A saved FMU state (fmi2FMUstate) of one [`Harness`]; freed with it at the latest.
#[derive(Debug)]
pub struct FmuState {
    ptr: Fmi2FmuState,
}

/// Where the logger callback collects messages; boxed, so that its address (the callbacks'
/// `componentEnvironment`) stays put while the harness moves.
#[derive(Default)]
struct Sink {
    messages: Mutex<Vec<Message>>,
}

impl Sink {
    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<Message>> {
        self.messages.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The texts of the messages logged since the first `from`, joined.
    fn since(&self, from: usize) -> String {
        let messages = self.lock();
        let texts: Vec<&str> = messages
            .get(from..)
            .unwrap_or_default()
            .iter()
            .map(|m| m.text.as_str())
            .collect();
        texts.join("; ")
    }
}

/// The logger the layer calls as `logger(env, instance, status, category, "%s", message)`.
///
/// # Safety
/// `env` is the [`Sink`] of a live harness; the strings are NULL or NUL-terminated.
unsafe extern "C" fn record(
    env: *mut c_void,
    _instance: Fmi2String,
    status: c_int,
    category: Fmi2String,
    format: Fmi2String,
    message: Fmi2String,
) {
    let read = |p: Fmi2String| {
        // SAFETY: NULL or NUL-terminated, per the contract.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    // With another format than "%s" the arguments are unknown: keep the format itself.
    let text = match read(format).as_deref() {
        Some("%s") => read(message),
        other => other.map(str::to_owned),
    };
    // SAFETY: `env` is the harness's boxed Sink, alive while its instance is.
    if let Some(sink) = unsafe { env.cast::<Sink>().as_ref() } {
        sink.lock().push(Message {
            status,
            category: read(category).unwrap_or_default(),
            text: text.unwrap_or_default(),
        });
    }
}

/// [`record`] as the variadic `fmi2CallbackLogger`: stable Rust cannot define a C-variadic
/// function, but where variadic arguments travel exactly like fixed ones (x86_64, and aarch64
/// outside Apple's ABI), a six-argument function receives the layer's call unchanged. Elsewhere the
/// harness logs nothing and errors name only the function and status.
fn logger() -> Option<Fmi2CallbackLogger> {
    #[cfg(any(
        target_arch = "x86_64",
        all(target_arch = "aarch64", not(target_vendor = "apple"))
    ))]
    {
        type Fixed = unsafe extern "C" fn(
            *mut c_void,
            Fmi2String,
            c_int,
            Fmi2String,
            Fmi2String,
            Fmi2String,
        );
        // SAFETY: on these ABIs a call through the variadic type with six pointer/int arguments
        // passes them where the fixed signature reads them (see above).
        Some(unsafe { std::mem::transmute::<Fixed, Fmi2CallbackLogger>(record) })
    }
    #[cfg(not(any(
        target_arch = "x86_64",
        all(target_arch = "aarch64", not(target_vendor = "apple"))
    )))]
    {
        None
    }
}

/// A `file:` URI for `dir`, percent-encoded (what an importer passes as fmuResourceLocation).
fn file_uri(dir: &Path) -> Result<String> {
    let dir = std::path::absolute(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut uri = String::from("file://");
    for b in dir.as_os_str().as_encoded_bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => {
                uri.push(char::from(*b))
            }
            _ => uri.push_str(&format!("%{b:02X}")),
        }
    }
    Ok(uri)
}

fn c_string(what: &str, s: &str) -> Result<CString> {
    CString::new(s).map_err(|_| format!("{what} {s:?} contains a NUL byte"))
}

fn type_of<M>(access: &Access<M>) -> Type {
    match access {
        Access::Real { .. } => Type::Real,
        Access::Integer { .. } => Type::Integer,
        Access::Boolean { .. } => Type::Boolean,
        Access::String { .. } => Type::String,
    }
}

/// One instance of `M` behind the export layer's C functions.
pub struct Harness<M: Model> {
    /// Non-NULL, from `abi::instantiate::<M>`; freed once, in `Drop`.
    component: Fmi2Component,
    /// Outlives the instance: `Drop` frees the instance before the fields drop.
    sink: Box<Sink>,
    /// Kept alive as long as the instance, as the standard asks of importers.
    _callbacks: Box<Fmi2CallbackFunctions>,
    /// Name -> (value reference, type), from `M::variables()` (the order that numbers them).
    names: HashMap<String, (Fmi2ValueReference, Type)>,
    /// States handed out and not yet freed.
    states: Vec<Fmi2FmuState>,
    model: PhantomData<fn() -> M>,
}

impl<M: Model> Harness<M> {
    /// fmi2Instantiate (Co-Simulation, not visible, debug logging off) as `name`, with `resources`
    /// as the resource location if given (else none: a harness has no unpacked FMU).
    pub fn instantiate(name: &str, resources: Option<&Path>) -> Result<Self> {
        let guid = crate::describe::model_description::<M>()?.guid;
        let mut names = HashMap::new();
        for (vr, v) in M::variables().iter().enumerate() {
            let vr = Fmi2ValueReference::try_from(vr).map_err(|e| e.to_string())?;
            names.insert(v.name.clone(), (vr, type_of(&v.access)));
        }
        let (name, guid) = (c_string("name", name)?, c_string("GUID", &guid)?);
        let uri = match resources {
            Some(dir) => Some(c_string("resource location", &file_uri(dir)?)?),
            None => None,
        };
        let sink = Box::<Sink>::default();
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger: logger(),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::from_ref::<Sink>(&sink).cast_mut().cast(),
        });
        let location = uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr());
        // SAFETY: NUL-terminated strings (or NULL) and callbacks alive for the instance's life.
        let component = unsafe {
            abi::instantiate::<M>(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                location,
                &*callbacks,
                FMI2_FALSE,
                FMI2_FALSE,
                std::ptr::null(),
            )
        };
        if component.is_null() {
            return Err(format!("fmi2Instantiate failed: {}", sink.since(0)));
        }
        Ok(Harness {
            component,
            sink,
            _callbacks: callbacks,
            names,
            states: Vec::new(),
            model: PhantomData,
        })
    }

    /// Runs one layer call; fmi2OK and fmi2Warning are success, any other status an error carrying
    /// what the layer logged meanwhile.
    fn call(&mut self, function: &str, f: impl FnOnce(Fmi2Component) -> Fmi2Status) -> Result<()> {
        let from = self.sink.lock().len();
        match f(self.component) {
            Fmi2Status::Ok | Fmi2Status::Warning => Ok(()),
            status => Err(self.failure(function, status, from)),
        }
    }

    fn failure(&self, function: &str, status: Fmi2Status, from: usize) -> String {
        let logged = self.sink.since(from);
        if logged.is_empty() {
            format!("{function} returned {status:?} (nothing logged)")
        } else {
            logged
        }
    }

    /// fmi2SetDebugLogging for every category: with `on`, calls and events are logged too.
    pub fn set_debug_logging(&mut self, on: bool) -> Result<()> {
        let on = if on { FMI2_TRUE } else { FMI2_FALSE };
        // SAFETY: a live instance; no categories.
        self.call("fmi2SetDebugLogging", |c| unsafe {
            abi::set_debug_logging::<M>(c, on, 0, std::ptr::null())
        })
    }

    /// fmi2SetupExperiment from `start` (s), with a stop time (s) if given; no tolerance.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        let defined = if stop.is_some() {
            FMI2_TRUE
        } else {
            FMI2_FALSE
        };
        let stop = stop.unwrap_or(0.0);
        // SAFETY: a live instance.
        self.call("fmi2SetupExperiment", |c| unsafe {
            abi::setup_experiment::<M>(c, FMI2_FALSE, 0.0, start, defined, stop)
        })
    }

    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: a live instance.
        self.call("fmi2EnterInitializationMode", |c| unsafe {
            abi::enter_initialization_mode::<M>(c)
        })
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: a live instance.
        self.call("fmi2ExitInitializationMode", |c| unsafe {
            abi::exit_initialization_mode::<M>(c)
        })
    }

    /// Setup, enter and exit initialization with the inputs and parameters set so far.
    pub fn initialize(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        self.setup_experiment(start, stop)?;
        self.enter_initialization_mode()?;
        self.exit_initialization_mode()
    }

    /// fmi2DoStep from `t` over `h` (s).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Step> {
        let from = self.sink.lock().len();
        // SAFETY: a live instance.
        match unsafe { abi::do_step::<M>(self.component, t, h, FMI2_TRUE) } {
            Fmi2Status::Ok | Fmi2Status::Warning => Ok(Step::Completed),
            Fmi2Status::Discard => Ok(Step::Discarded(self.sink.since(from))),
            status => Err(self.failure("fmi2DoStep", status, from)),
        }
    }

    pub fn terminate(&mut self) -> Result<()> {
        // SAFETY: a live instance.
        self.call("fmi2Terminate", |c| unsafe { abi::terminate::<M>(c) })
    }

    /// fmi2Reset: start values, state Instantiated (saved states stay valid handles).
    pub fn reset(&mut self) -> Result<()> {
        // SAFETY: a live instance.
        self.call("fmi2Reset", |c| unsafe { abi::reset::<M>(c) })
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): whether the model ended the run.
    pub fn terminated(&mut self) -> Result<bool> {
        let mut v = FMI2_FALSE;
        // SAFETY: a live instance; one writable value.
        self.call("fmi2GetBooleanStatus", |c| unsafe {
            abi::get_boolean_status::<M>(c, FMI2_TERMINATED, &mut v)
        })?;
        Ok(v != FMI2_FALSE)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime), in s.
    pub fn last_successful_time(&mut self) -> Result<f64> {
        let mut v = f64::NAN;
        // SAFETY: a live instance; one writable value.
        self.call("fmi2GetRealStatus", |c| unsafe {
            abi::get_real_status::<M>(c, FMI2_LAST_SUCCESSFUL_TIME, &mut v)
        })?;
        Ok(v)
    }

    /// The value reference of the variable `name`, which must be of type `ty`.
    fn reference(&self, name: &str, ty: Type) -> Result<Fmi2ValueReference> {
        match self.names.get(name) {
            Some((vr, t)) if *t == ty => Ok(*vr),
            Some((_, t)) => Err(format!("{name} is a {t:?}, not a {ty:?}")),
            None => Err(format!("no variable {name}")),
        }
    }

    /// The value references of these Real variables, for [`Harness::get_reals`] and
    /// [`Harness::set_reals`].
    pub fn value_references<S: AsRef<str>>(&self, names: &[S]) -> Result<Vec<Fmi2ValueReference>> {
        names
            .iter()
            .map(|n| self.reference(n.as_ref(), Type::Real))
            .collect()
    }

    /// fmi2GetReal of `vrs` into `out` (the same length).
    pub fn get_reals(&mut self, vrs: &[Fmi2ValueReference], out: &mut [f64]) -> Result<()> {
        if vrs.len() != out.len() {
            return Err(format!("{} values for {} references", out.len(), vrs.len()));
        }
        // SAFETY: a live instance; both arrays hold vrs.len() elements.
        self.call("fmi2GetReal", |c| unsafe {
            abi::get_real::<M>(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        })
    }

    /// fmi2SetReal of `values` into `vrs` (the same length).
    pub fn set_reals(&mut self, vrs: &[Fmi2ValueReference], values: &[f64]) -> Result<()> {
        if vrs.len() != values.len() {
            return Err(format!(
                "{} values for {} references",
                values.len(),
                vrs.len()
            ));
        }
        // SAFETY: a live instance; both arrays hold vrs.len() elements.
        self.call("fmi2SetReal", |c| unsafe {
            abi::set_real::<M>(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    /// The Real variable `name`.
    pub fn real(&mut self, name: &str) -> Result<f64> {
        let vr = self.reference(name, Type::Real)?;
        let mut v = [f64::NAN];
        self.get_reals(&[vr], &mut v)?;
        Ok(v.first().copied().unwrap_or(f64::NAN))
    }

    pub fn set_real(&mut self, name: &str, value: f64) -> Result<()> {
        let vr = self.reference(name, Type::Real)?;
        self.set_reals(&[vr], &[value])
    }

    pub fn integer(&mut self, name: &str) -> Result<i32> {
        let vr = self.reference(name, Type::Integer)?;
        let mut v = 0;
        // SAFETY: a live instance; one reference, one writable value.
        self.call("fmi2GetInteger", |c| unsafe {
            abi::get_integer::<M>(c, &vr, 1, &mut v)
        })?;
        Ok(v)
    }

    pub fn set_integer(&mut self, name: &str, value: i32) -> Result<()> {
        let vr = self.reference(name, Type::Integer)?;
        // SAFETY: a live instance; one reference, one value.
        self.call("fmi2SetInteger", |c| unsafe {
            abi::set_integer::<M>(c, &vr, 1, &value)
        })
    }

    pub fn boolean(&mut self, name: &str) -> Result<bool> {
        let vr = self.reference(name, Type::Boolean)?;
        let mut v = FMI2_FALSE;
        // SAFETY: a live instance; one reference, one writable value.
        self.call("fmi2GetBoolean", |c| unsafe {
            abi::get_boolean::<M>(c, &vr, 1, &mut v)
        })?;
        Ok(v != FMI2_FALSE)
    }

    pub fn set_boolean(&mut self, name: &str, value: bool) -> Result<()> {
        let vr = self.reference(name, Type::Boolean)?;
        let v = if value { FMI2_TRUE } else { FMI2_FALSE };
        // SAFETY: a live instance; one reference, one value.
        self.call("fmi2SetBoolean", |c| unsafe {
            abi::set_boolean::<M>(c, &vr, 1, &v)
        })
    }

    pub fn string(&mut self, name: &str) -> Result<String> {
        let vr = self.reference(name, Type::String)?;
        let mut p: Fmi2String = std::ptr::null();
        // SAFETY: a live instance; one reference, one writable pointer.
        self.call("fmi2GetString", |c| unsafe {
            abi::get_string::<M>(c, &vr, 1, &mut p)
        })?;
        if p.is_null() {
            return Err(format!("fmi2GetString: {name} came back NULL"));
        }
        // SAFETY: the layer's string, valid until its next fmi2GetString: copied at once.
        Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }

    pub fn set_string(&mut self, name: &str, value: &str) -> Result<()> {
        let vr = self.reference(name, Type::String)?;
        let value = c_string(name, value)?;
        let p: *const c_char = value.as_ptr();
        // SAFETY: a live instance; one reference, one NUL-terminated string.
        self.call("fmi2SetString", |c| unsafe {
            abi::set_string::<M>(c, &vr, 1, &p)
        })
    }

    /// fmi2GetFMUstate into a new state.
    pub fn get_state(&mut self) -> Result<FmuState> {
        let mut ptr: Fmi2FmuState = std::ptr::null_mut();
        // SAFETY: a live instance; a NULL slot asks for a new state.
        self.call("fmi2GetFMUstate", |c| unsafe {
            abi::get_fmu_state::<M>(c, &mut ptr)
        })?;
        self.states.push(ptr);
        Ok(FmuState { ptr })
    }

    /// fmi2GetFMUstate over a state saved before (its buffer reused: no allocation).
    pub fn get_state_into(&mut self, state: &mut FmuState) -> Result<()> {
        let mut ptr = self.own(state)?;
        // SAFETY: a live instance; the slot holds one of its live states.
        self.call("fmi2GetFMUstate", |c| unsafe {
            abi::get_fmu_state::<M>(c, &mut ptr)
        })
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&mut self, state: &FmuState) -> Result<()> {
        let ptr = self.own(state)?;
        // SAFETY: a live instance and one of its live states.
        self.call("fmi2SetFMUstate", |c| unsafe {
            abi::set_fmu_state::<M>(c, ptr)
        })
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&mut self, state: FmuState) -> Result<()> {
        let mut ptr = self.own(&state)?;
        self.states.retain(|s| *s != ptr);
        // SAFETY: a live instance and one of its live states, freed once (no longer listed).
        self.call("fmi2FreeFMUstate", |c| unsafe {
            abi::free_fmu_state::<M>(c, &mut ptr)
        })
    }

    /// fmi2SerializedFMUstateSize and fmi2SerializeFMUstate: the state's bytes.
    pub fn serialize_state(&mut self, state: &FmuState) -> Result<Vec<u8>> {
        let ptr = self.own(state)?;
        let mut size = 0;
        // SAFETY: a live instance and one of its live states; one writable size.
        self.call("fmi2SerializedFMUstateSize", |c| unsafe {
            abi::serialized_fmu_state_size::<M>(c, ptr, &mut size)
        })?;
        let mut bytes = vec![0u8; size];
        // SAFETY: as above; `bytes` holds `size` writable bytes.
        self.call("fmi2SerializeFMUstate", |c| unsafe {
            abi::serialize_fmu_state::<M>(c, ptr, bytes.as_mut_ptr().cast(), size)
        })?;
        Ok(bytes)
    }

    /// fmi2DeSerializeFMUstate into a new state.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuState> {
        let mut ptr: Fmi2FmuState = std::ptr::null_mut();
        // SAFETY: a live instance; `bytes` readable; a NULL slot asks for a new state.
        self.call("fmi2DeSerializeFMUstate", |c| unsafe {
            abi::deserialize_fmu_state::<M>(c, bytes.as_ptr().cast(), bytes.len(), &mut ptr)
        })?;
        self.states.push(ptr);
        Ok(FmuState { ptr })
    }

    /// The state's pointer, if this harness handed it out and it is not freed.
    fn own(&self, state: &FmuState) -> Result<Fmi2FmuState> {
        if self.states.contains(&state.ptr) {
            Ok(state.ptr)
        } else {
            Err("not a live FMU state of this instance".into())
        }
    }

    /// Every message logged so far.
    pub fn log(&self) -> Vec<Message> {
        self.sink.lock().clone()
    }

    /// Every message logged so far, removed from the log.
    pub fn take_log(&mut self) -> Vec<Message> {
        std::mem::take(&mut *self.sink.lock())
    }
}

impl<M: Model> Drop for Harness<M> {
    fn drop(&mut self) {
        for mut ptr in std::mem::take(&mut self.states) {
            // SAFETY: a live instance and one of its live states, each freed once.
            unsafe { abi::free_fmu_state::<M>(self.component, &mut ptr) };
        }
        // SAFETY: our instance, freed once, before the sink its logger writes into.
        unsafe { abi::free_instance::<M>(self.component) };
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_decode_to_the_directory() {
        for dir in ["/tmp/x y/resources", "/tmp/a%b/ü", "/r"] {
            let uri = file_uri(Path::new(dir)).unwrap();
            assert!(uri.is_ascii(), "{uri}");
            assert_eq!(
                crate::resources::path_from_uri(&uri).unwrap(),
                Path::new(dir)
            );
        }
    }
}
