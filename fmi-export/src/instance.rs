//! One FMU instance: the state machine, value-reference checks and logging around a [`Model`].
//!
//! Everything here is safe Rust on slices; [`crate::abi`] turns C pointers into these calls.

use std::ffi::{c_char, CString};
use std::path::PathBuf;

use model_description::{Causality, Initial, Variability};

use crate::describe;
use crate::ffi::{Fmi2CallbackFunctions, Fmi2Status};
use crate::fmu_state::{self, Frame, StateReader, StateWriter};
use crate::model::{Context, LogLevel, Model, StepOutcome};
use crate::set_rules::{Effect, RealRules};
use crate::state::{Clock, Mode, Modes};
use crate::variable::{Access, Variable};

/// Marks a live instance, so that a stale or foreign pointer is refused instead of used.
pub(crate) const MAGIC: u64 = 0x4143_5453_464d_4932; // "ACTSFMI2"
const FREED: u64 = 0xdead_dead_dead_dead;

/// Which log categories the importer enabled with fmi2SetDebugLogging (index into LOG_CATEGORIES).
#[derive(Clone, Copy)]
struct Categories(u8);

/// Logging back to the importer: its callback, its environment pointer and our instance name.
pub(crate) struct Logger {
    callbacks: Fmi2CallbackFunctions,
    instance_name: CString,
    logging_on: bool,
    categories: Categories,
}

impl Logger {
    pub(crate) fn new(args: &Instantiation<'_>) -> Logger {
        Logger {
            callbacks: args.callbacks,
            instance_name: CString::new(args.name.replace('\0', " ")).unwrap_or_default(),
            logging_on: args.logging_on,
            categories: Categories(u8::MAX),
        }
    }

    fn category_index(name: &str) -> Option<usize> {
        describe::LOG_CATEGORIES
            .iter()
            .position(|(n, _)| *n == name)
    }

    fn enabled(&self, category: &str) -> bool {
        self.logging_on
            && Self::category_index(category).is_some_and(|i| self.categories.0 & (1 << i) != 0)
    }

    /// Errors, discards and warnings always reach the importer; other categories only when enabled.
    pub(crate) fn log(&self, status: Fmi2Status, category: &str, message: &str) {
        let always = matches!(
            status,
            Fmi2Status::Warning | Fmi2Status::Discard | Fmi2Status::Error | Fmi2Status::Fatal
        );
        if !(always || self.enabled(category)) {
            return;
        }
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let message = CString::new(message.replace('\0', " ")).unwrap_or_default();
        let category = CString::new(category).unwrap_or_default();
        // SAFETY: the importer's logger is variadic; "%s" makes it read exactly one C string,
        // and every pointer passed lives until the call returns.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.instance_name.as_ptr(),
                status as std::ffi::c_int,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }

    fn model_log(&self, level: LogLevel, message: &str) {
        match level {
            LogLevel::Info => self.log(Fmi2Status::Ok, "logEvents", message),
            LogLevel::Warning => self.log(Fmi2Status::Warning, "logStatusWarning", message),
            LogLevel::Error => self.log(Fmi2Status::Error, "logStatusError", message),
        }
    }
}

pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) logger: Logger,
    vars: Vec<Variable<M>>,
    /// By value reference: the slot in `Model::real_outputs` of a slotted Real output, else
    /// [`NO_SLOT`] (fmi2GetReal's fast path, without touching the variable).
    real_slots: Vec<u32>,
    /// fmi2SetReal's fast path (`set_rules`).
    real_rules: RealRules,
    pub(crate) guid: String,
    resources: Option<PathBuf>,
    pub(crate) model: M,
    pub(crate) clock: Clock,
    /// Inputs or parameters changed since outputs were last computed.
    pub(crate) dirty: bool,
    /// A fixed parameter was set since [`Model::rebuild`] last ran.
    rebuild_pending: bool,
    /// A tunable parameter was set since [`Model::retune`] last ran.
    retune_pending: bool,
    /// [`crate::fmu_state::identity`] of `M`, written into and checked in every FMU state.
    identity: String,
    /// Strings handed out by the last fmi2GetString (valid until the next call).
    strings: Vec<CString>,
    /// The model's values before the last fmi2SetFMUstate, put back if the layer refuses the
    /// state after the model read it (kept to reuse its capacity).
    undo: Vec<u8>,
}

pub(crate) type Result<T> = std::result::Result<T, String>;

/// `real_slots` of a variable without a slot.
const NO_SLOT: u32 = u32::MAX;

/// What instantiation needs besides the model type.
pub(crate) struct Instantiation<'a> {
    pub name: &'a str,
    pub guid: &'a str,
    pub resources: Option<PathBuf>,
    pub callbacks: Fmi2CallbackFunctions,
    pub logging_on: bool,
}

impl<M: Model> Instance<M> {
    /// Builds an instance, or returns the message explaining why not (logged by the caller).
    pub(crate) fn new(args: Instantiation<'_>) -> std::result::Result<Self, (Logger, String)> {
        let logger = Logger::new(&args);
        let vars = M::variables();
        let built = {
            let log = |level: LogLevel, msg: &str| logger.model_log(level, msg);
            let ctx = Context::new(args.name, args.resources.as_deref(), &log);
            M::new(&ctx).and_then(|model| Ok((describe::describe(&model, &vars)?, model)))
        };
        let (md, model) = match built {
            Ok(x) => x,
            Err(e) => return Err((logger, format!("fmi2Instantiate: {e}"))),
        };
        if md.guid != args.guid {
            let msg = format!(
                "fmi2Instantiate: GUID '{}' does not match this FMU's GUID '{}'",
                args.guid, md.guid
            );
            return Err((logger, msg));
        }
        let real_slots = vars
            .iter()
            .map(|v| match (&v.access, v.slot) {
                (Access::Real { .. }, Some(s)) => u32::try_from(s).unwrap_or(NO_SLOT),
                _ => NO_SLOT,
            })
            .collect();
        let real_rules = RealRules::new(&vars);
        Ok(Instance {
            magic: MAGIC,
            logger,
            vars,
            real_slots,
            real_rules,
            guid: md.guid,
            resources: args.resources,
            model,
            clock: Clock::at(M::info().default_start_time),
            dirty: true,
            rebuild_pending: false,
            retune_pending: false,
            identity: crate::fmu_state::identity::<M>(),
            strings: Vec::new(),
            undo: Vec::new(),
        })
    }

    pub(crate) fn mark_freed(&mut self) {
        self.magic = FREED;
    }

    pub(crate) fn log_error(&self, message: &str) {
        self.logger
            .log(Fmi2Status::Error, "logStatusError", message);
    }

    pub(crate) fn log_call(&self, message: &str) {
        self.logger.log(Fmi2Status::Ok, "logCalls", message);
    }

    /// Refuses a call made in a state where `function` is not allowed.
    pub(crate) fn check_mode(&self, function: &str, allowed: Modes) -> Result<()> {
        if allowed.contains(self.clock.mode) {
            Ok(())
        } else {
            Err(format!(
                "{function}: Illegal call sequence: not allowed in state {:?}",
                self.clock.mode
            ))
        }
    }

    /// Runs `f` with a [`Context`] borrowing this instance's logger, and the model mutably.
    fn with_model<T>(&mut self, f: impl FnOnce(&mut M, &Context) -> T) -> T {
        let logger = &self.logger;
        let log = |level: LogLevel, msg: &str| logger.model_log(level, msg);
        let name = logger.instance_name.to_str().unwrap_or_default();
        let ctx = Context::new(name, self.resources.as_deref(), &log);
        f(&mut self.model, &ctx)
    }

    pub(crate) fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<()> {
        let mut mask = if categories.is_empty() { u8::MAX } else { 0 };
        for name in categories {
            let i = Logger::category_index(name)
                .ok_or_else(|| format!("fmi2SetDebugLogging: unknown log category '{name}'"))?;
            mask |= 1 << i;
        }
        self.logger.logging_on = on;
        self.logger.categories = Categories(mask);
        Ok(())
    }

    pub(crate) fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        if !start.is_finite() || stop.is_some_and(|s| !(s.is_finite() && s >= start)) {
            return Err(format!(
                "fmi2SetupExperiment: invalid times start={start} stop={stop:?}"
            ));
        }
        self.clock.start_time = start;
        self.clock.stop_time = stop;
        self.clock.time = start;
        self.clock.last_successful_time = start;
        Ok(())
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> Result<()> {
        self.apply_parameters("fmi2EnterInitializationMode")?;
        self.clock.mode = Mode::InitializationMode;
        self.dirty = true;
        Ok(())
    }

    pub(crate) fn exit_initialization_mode(&mut self) -> Result<()> {
        const F: &str = "fmi2ExitInitializationMode";
        self.apply_parameters(F)?;
        let t0 = self.clock.start_time;
        self.with_model(|m, ctx| m.initialize(ctx, t0).and_then(|()| m.update_outputs(t0)))
            .map_err(|e| format!("{F}: {e}"))?;
        self.dirty = false;
        self.clock.mode = Mode::StepComplete;
        Ok(())
    }

    /// Runs [`Model::rebuild`] and [`Model::retune`] once each if parameters of their kind were
    /// set since they last ran: the one place that knows when a model must take in parameters.
    fn apply_parameters(&mut self, function: &str) -> Result<()> {
        if self.rebuild_pending {
            let t = self.clock.time;
            self.with_model(|m, ctx| m.rebuild(ctx, t))
                .map_err(|e| format!("{function}: {e}"))?;
            self.rebuild_pending = false;
            self.dirty = true;
        }
        if self.retune_pending {
            self.model
                .retune()
                .map_err(|e| format!("{function}: {e}"))?;
            self.retune_pending = false;
            self.dirty = true;
        }
        Ok(())
    }

    pub(crate) fn terminate(&mut self) -> Result<()> {
        self.clock.mode = Mode::Terminated;
        Ok(())
    }

    /// fmi2Reset: a fresh model with start values, state Instantiated.
    pub(crate) fn reset(&mut self) -> Result<()> {
        let fresh = self.with_model(|_, ctx| M::new(ctx));
        self.model = fresh.map_err(|e| format!("fmi2Reset: {e}"))?;
        self.clock = Clock::at(M::info().default_start_time);
        self.dirty = true;
        self.rebuild_pending = false;
        self.retune_pending = false;
        Ok(())
    }

    fn variable(&self, function: &str, vr: u32) -> Result<&Variable<M>> {
        usize::try_from(vr)
            .ok()
            .and_then(|i| self.vars.get(i))
            .ok_or_else(|| format!("{function}: unknown value reference {vr}"))
    }

    /// Brings outputs up to date before a get, when inputs changed since they were computed.
    fn refresh(&mut self, function: &str) -> Result<()> {
        let live = matches!(
            self.clock.mode,
            Mode::InitializationMode | Mode::StepComplete
        );
        if live {
            self.apply_parameters(function)?;
        }
        if self.dirty && live {
            let t = self.clock.time;
            self.model
                .update_outputs(t)
                .map_err(|e| format!("{function}: {e}"))?;
            self.dirty = false;
        }
        Ok(())
    }

    /// May the importer write `v` in the current state? (FMI 2.0, Section 4.2.4 and 2.2.7.)
    fn check_settable(&self, function: &str, vr: u32, v: &Variable<M>) -> Result<()> {
        check_settable(function, vr, v, self.clock.mode)
    }

    pub(crate) fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        self.refresh("fmi2GetReal")?;
        let slotted = self.model.real_outputs();
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let fast = usize::try_from(*vr)
                .ok()
                .and_then(|i| self.real_slots.get(i))
                .and_then(|s| slotted.get(usize::try_from(*s).ok()?));
            if let Some(x) = fast {
                *slot = *x;
                continue;
            }
            match &self.variable("fmi2GetReal", *vr)?.access {
                Access::Real { get, .. } => *slot = get(&self.model),
                _ => return Err(format!("fmi2GetReal: value reference {vr} is not a Real")),
            }
        }
        Ok(())
    }

    pub(crate) fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        self.refresh("fmi2GetInteger")?;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            match &self.variable("fmi2GetInteger", *vr)?.access {
                Access::Integer { get, .. } => *slot = get(&self.model),
                _ => {
                    return Err(format!(
                        "fmi2GetInteger: value reference {vr} is not an Integer"
                    ))
                }
            }
        }
        Ok(())
    }

    pub(crate) fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        self.refresh("fmi2GetBoolean")?;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            match &self.variable("fmi2GetBoolean", *vr)?.access {
                Access::Boolean { get, .. } => *slot = i32::from(get(&self.model)),
                _ => {
                    return Err(format!(
                        "fmi2GetBoolean: value reference {vr} is not a Boolean"
                    ))
                }
            }
        }
        Ok(())
    }

    /// Returns pointers valid until the next fmi2GetString on this instance.
    pub(crate) fn get_string(&mut self, vrs: &[u32], out: &mut [*const c_char]) -> Result<()> {
        self.refresh("fmi2GetString")?;
        let mut strings = Vec::with_capacity(vrs.len());
        for vr in vrs {
            match &self.variable("fmi2GetString", *vr)?.access {
                Access::String { get, .. } => strings
                    .push(CString::new(get(&self.model).replace('\0', " ")).unwrap_or_default()),
                _ => {
                    return Err(format!(
                        "fmi2GetString: value reference {vr} is not a String"
                    ))
                }
            }
        }
        self.strings = strings;
        for (slot, s) in out.iter_mut().zip(&self.strings) {
            *slot = s.as_ptr();
        }
        Ok(())
    }

    /// The frame of every fmi2Set*: nothing is written unless every value is acceptable, then the
    /// outputs are marked stale.
    fn set_values<T>(
        &mut self,
        function: &str,
        vrs: &[u32],
        values: &[T],
        check: impl Fn(&Variable<M>, u32, &T) -> Result<()>,
        apply: impl Fn(&Access<M>, &mut M, &T),
    ) -> Result<()> {
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.variable(function, *vr)?;
            self.check_settable(function, *vr, v)?;
            check(v, *vr, x)?;
        }
        for (vr, x) in vrs.iter().zip(values) {
            if let Some(v) = usize::try_from(*vr).ok().and_then(|i| self.vars.get(i)) {
                apply(&v.access, &mut self.model, x);
                match (v.causality, v.variability) {
                    (Causality::Parameter, Variability::Tunable) => self.retune_pending = true,
                    (Causality::Parameter, _) => self.rebuild_pending = true,
                    _ => {}
                }
            }
        }
        self.dirty = true;
        Ok(())
    }

    pub(crate) fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        if self.set_real_fast(vrs, values) {
            return Ok(());
        }
        let check = |v: &Variable<M>, vr: u32, x: &f64| check_real_value(v, vr, *x);
        self.set_values("fmi2SetReal", vrs, values, check, |a, m, x| {
            if let Access::Real { set: Some(set), .. } = a {
                set(m, *x);
            }
        })
    }

    /// Sets `values` if every one passes its precomputed rule (`set_rules`), all or none as the
    /// full check does; false when the full check must judge them.
    fn set_real_fast(&mut self, vrs: &[u32], values: &[f64]) -> bool {
        let initialized = !matches!(
            self.clock.mode,
            Mode::Instantiated | Mode::InitializationMode
        );
        let mut effects = (false, false);
        for (vr, x) in vrs.iter().zip(values) {
            match self.real_rules.accepts(*vr, *x, initialized) {
                Some(Effect::None) => {}
                Some(Effect::Retune) => effects.0 = true,
                Some(Effect::Rebuild) => effects.1 = true,
                None => return false,
            }
        }
        for (vr, x) in vrs.iter().zip(values) {
            let v = usize::try_from(*vr).ok().and_then(|i| self.vars.get(i));
            if let Some(Access::Real { set: Some(set), .. }) = v.map(|v| &v.access) {
                set(&mut self.model, *x);
            }
        }
        self.retune_pending |= effects.0;
        self.rebuild_pending |= effects.1;
        self.dirty = true;
        true
    }

    pub(crate) fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        let check = |v: &Variable<M>, vr: u32, _: &i32| match v.access {
            Access::Integer { .. } => Ok(()),
            _ => Err(format!(
                "fmi2SetInteger: value reference {vr} is not an Integer"
            )),
        };
        self.set_values("fmi2SetInteger", vrs, values, check, |a, m, x| {
            if let Access::Integer { set: Some(set), .. } = a {
                set(m, *x);
            }
        })
    }

    /// `values` are fmi2Boolean ints: 0 is false, anything else true.
    pub(crate) fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        let check = |v: &Variable<M>, vr: u32, _: &i32| match v.access {
            Access::Boolean { .. } => Ok(()),
            _ => Err(format!(
                "fmi2SetBoolean: value reference {vr} is not a Boolean"
            )),
        };
        self.set_values("fmi2SetBoolean", vrs, values, check, |a, m, x| {
            if let Access::Boolean { set: Some(set), .. } = a {
                set(m, *x != 0);
            }
        })
    }

    pub(crate) fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Result<()> {
        let check = |v: &Variable<M>, vr: u32, _: &String| match v.access {
            Access::String { .. } => Ok(()),
            _ => Err(format!(
                "fmi2SetString: value reference {vr} is not a String"
            )),
        };
        self.set_values("fmi2SetString", vrs, values, check, |a, m, x| {
            if let Access::String { set: Some(set), .. } = a {
                set(m, x.clone());
            }
        })
    }

    /// fmi2DoStep from `t` over `h` (both in s).
    pub(crate) fn do_step(
        &mut self,
        t: f64,
        h: f64,
    ) -> std::result::Result<(), (Fmi2Status, String)> {
        let err = |m: String| (Fmi2Status::Error, m);
        if !(h > 0.0 && h.is_finite()) {
            return Err(err(format!(
                "fmi2DoStep: communicationStepSize must be > 0, got {h}"
            )));
        }
        let expected = self.clock.time;
        if !t.is_finite() || (t - expected).abs() > 1e-9 * expected.abs().max(h).max(1e-3) {
            return Err(err(format!(
                "fmi2DoStep: currentCommunicationPoint {t} does not match the current time {expected}"
            )));
        }
        if let Some(stop) = self.clock.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(h) {
                return Err(err(format!(
                    "fmi2DoStep: step to {} goes past the stop time {stop}",
                    t + h
                )));
            }
        }
        self.apply_parameters("fmi2DoStep").map_err(err)?;
        // Adopt the importer's time: it owns the time base (t = t0 + k h), we never accumulate.
        let outcome = self.with_model(|m, ctx| m.do_step(ctx, t, h));
        self.dirty = false;
        match outcome {
            Ok(StepOutcome::Completed) => {
                self.clock.time = t + h;
                self.clock.last_successful_time = t + h;
                Ok(())
            }
            Ok(StepOutcome::Discard(reason)) => {
                self.clock.mode = Mode::StepFailed;
                self.clock.last_successful_time = t;
                Err((
                    Fmi2Status::Discard,
                    format!("fmi2DoStep: discarded at t={t}: {reason}"),
                ))
            }
            Ok(StepOutcome::Terminate { at, reason }) => {
                self.clock.mode = Mode::StepFailed;
                self.clock.terminated = true;
                self.clock.last_successful_time = at;
                Err((
                    Fmi2Status::Discard,
                    format!("fmi2DoStep: the model ended at t={at}: {reason}"),
                ))
            }
            Err(e) => {
                self.clock.mode = Mode::Error;
                Err(err(format!("fmi2DoStep: {e}")))
            }
        }
    }

    fn frame(&self) -> Frame {
        Frame {
            clock: self.clock,
            dirty: self.dirty,
            rebuild_pending: self.rebuild_pending,
            retune_pending: self.retune_pending,
        }
    }

    /// Writes a saved FMU state into `out` (its capacity reused): the layer's frame around the
    /// model's serde values ([`crate::fmu_state`]).
    pub(crate) fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        if !M::CAN_SAVE_STATE {
            return Err(
                "fmi2GetFMUstate: this FMU cannot save its state (canGetAndSetFMUstate=false)"
                    .into(),
            );
        }
        let frame = self.frame();
        fmu_state::write(out, &self.identity, &self.guid, &frame, |w| {
            self.model.save_state(w)
        })
        .map_err(|e| format!("fmi2GetFMUstate: {e}"))
    }

    /// Checks a state's frame without restoring it (fmi2DeSerializeFMUstate refuses garbage early).
    pub(crate) fn check_state(&self, bytes: &[u8]) -> Result<()> {
        fmu_state::read(bytes, &self.identity, &self.guid).map(|_| ())
    }

    pub(crate) fn load_state(&mut self, bytes: &[u8]) -> Result<()> {
        const F: &str = "fmi2SetFMUstate";
        if !M::CAN_SAVE_STATE {
            return Err(format!(
                "{F}: this FMU cannot restore a state (canGetAndSetFMUstate=false)"
            ));
        }
        let (frame, mut reader) =
            fmu_state::read(bytes, &self.identity, &self.guid).map_err(|e| format!("{F}: {e}"))?;
        // Bytes left after the model's last value show only once the model has taken its values
        // (`Model::load_state` commits when its reads succeed): so that a refused state changes
        // nothing, the model's own values are kept first and put back then.
        let mut undo = std::mem::take(&mut self.undo);
        undo.clear();
        let kept = self.model.save_state(&mut StateWriter::unframed(&mut undo));
        let loaded = kept
            .and_then(|()| self.with_model(|m, ctx| m.load_state(ctx, &mut reader)))
            .map(|()| reader.finish());
        let restored = match loaded {
            Ok(Err(leftover)) => {
                let mut back = StateReader::unframed(&undo);
                let put_back = self.with_model(|m, ctx| m.load_state(ctx, &mut back));
                Err(match put_back {
                    Ok(()) => leftover,
                    Err(e) => format!("{leftover}; and the model's own values did not return: {e}"),
                })
            }
            Ok(Ok(())) => Ok(()),
            Err(e) => Err(e),
        };
        self.undo = undo;
        restored.map_err(|e| format!("{F}: {e}"))?;
        self.clock = frame.clock;
        self.dirty = frame.dirty;
        self.rebuild_pending = frame.rebuild_pending;
        self.retune_pending = frame.retune_pending;
        Ok(())
    }
}

/// Whether `v` may be set in `mode` (FMI 2.0, Table 2 of section 4.2.4): the full check.
pub(crate) fn check_settable<M: 'static>(
    function: &str,
    vr: u32,
    v: &Variable<M>,
    mode: Mode,
) -> Result<()> {
    let what = || format!("{function}: variable '{}' (value reference {vr})", v.name);
    if !v.is_settable() || v.variability == Variability::Constant {
        return Err(format!("{} cannot be set: it is {:?}", what(), v.causality));
    }
    match mode {
        Mode::Instantiated | Mode::InitializationMode => {
            let has_start = matches!(v.causality, Causality::Input | Causality::Parameter)
                || (v.causality == Causality::Local
                    && matches!(v.initial, Some(Initial::Exact | Initial::Approx)));
            if has_start {
                Ok(())
            } else {
                Err(format!("{} has no start value and cannot be set", what()))
            }
        }
        _ => match (v.causality, v.variability) {
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => Ok(()),
            (Causality::Parameter, _) => Err(format!(
                "{} is a fixed parameter and cannot be set after initialization",
                what()
            )),
            _ => Err(format!("{} can only be set before initialization", what())),
        },
    }
}

/// fmi2SetReal's check of one value: a Real, finite, within its bounds.
pub(crate) fn check_real_value<M>(v: &Variable<M>, vr: u32, x: f64) -> Result<()> {
    if !matches!(v.access, Access::Real { .. }) {
        return Err(format!("fmi2SetReal: value reference {vr} is not a Real"));
    }
    if !x.is_finite() {
        return Err(format!(
            "fmi2SetReal: value {x} for '{}' is not finite",
            v.name
        ));
    }
    if v.min.is_some_and(|min| x < min) || v.max.is_some_and(|max| x > max) {
        return Err(format!(
            "fmi2SetReal: value {x} for '{}' is outside [{}, {}]",
            v.name,
            v.min.unwrap_or(f64::NEG_INFINITY),
            v.max.unwrap_or(f64::INFINITY)
        ));
    }
    Ok(())
}
