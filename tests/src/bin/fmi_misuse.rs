//! One case of the FMI misuse suite (`tests/tests/misuse.rs`), in its own process so that a crash
//! counts as a crash: `fmi_misuse FMU.fmu CASE` (`fmi_misuse FMU.fmu --list` prints every case). Prints one line and exits 0 when the FMU answered as
//! FMI 2.0 asks (a refused call: fmi2Error with a log message; an allowed call: any status, with a
//! message if it failed), 1 when it answered wrongly. A crash or hang is the harness's to see.
//!
//! Cases: `state:<STATE>:<FUNCTION>` (STATE instantiated, init, stepping, terminated),
//! `null-instance:<FUNCTION>`, `null-array:<Get|Set><Type>:<vr|values>`, `bad-vr:<Get|Set><Type>`,
//! `extreme:<variable>` (NaN, +Inf, -Inf, 1e300 into a Real input or parameter, then a step),
//! `not-utf8:<variable>` (a String parameter), `free-without-terminate`, `threads:<steps>` (two
//! instances on two threads at once, equal to a run alone), `set-state:<foreign|freed|stale>`
//! (a state of another FMU beside this one, one freed, one of a freed instance), `cycles:<n>`
//! (memory flat).
#![allow(clippy::print_stdout, clippy::print_stderr)]

use co_sim_master::fmi2::{Instance, Status};
use co_sim_master::fmu::{Fmu, LoadOptions};
use model_description::{BaseType, Causality, ModelDescription, Variability};
use std::path::Path;
use std::process::ExitCode;

#[path = "fmi_misuse/calls.rs"]
mod calls;
#[path = "fmi_misuse/pairs.rs"]
mod pairs;
#[path = "fmi_misuse/states.rs"]
mod states;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (Some(path), Some(case)) = (args.get(1), args.get(2)) else {
        eprintln!("usage: fmi_misuse FMU.fmu CASE");
        return ExitCode::from(2);
    };
    let fmu = match Fmu::load(Path::new(path), &LoadOptions::default()) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    if case == "--list" {
        for c in cases(&fmu.description) {
            println!("{c}");
        }
        return ExitCode::SUCCESS;
    }
    match run(&fmu, Path::new(path), case) {
        Ok(note) => {
            println!("ok {case}: {note}");
            ExitCode::SUCCESS
        }
        Err(why) => {
            println!("WRONG {case}: {why}");
            ExitCode::from(1)
        }
    }
}

fn run(fmu: &Fmu, path: &Path, case: &str) -> Result<String, String> {
    let parts: Vec<&str> = case.split(':').collect();
    match parts.as_slice() {
        ["state", state, function] => states::in_state(fmu, state, function),
        ["null-instance", function] => calls::null_instance(fmu, function),
        ["null-array", function, which] => calls::null_array(fmu, function, which),
        ["bad-vr", function] => calls::bad_vr(fmu, function),
        ["extreme", variable] => calls::extreme(fmu, variable),
        ["not-utf8", variable] => calls::not_utf8(fmu, variable),
        ["free-without-terminate"] => states::free_without_terminate(fmu),
        ["threads", n] => pairs::threads(fmu, n.parse().map_err(|_| format!("{n}: not a count"))?),
        ["set-state", which] => pairs::set_state(fmu, path, which),
        ["cycles", n] => states::cycles(fmu, n.parse().map_err(|_| format!("{n}: not a count"))?),
        _ => Err(format!("unknown case {case:?}")),
    }
}

/// The functions called with a NULL instance.
const NULL_INSTANCE: &[&str] = &[
    "EnterInitializationMode",
    "ExitInitializationMode",
    "Terminate",
    "Reset",
    "CancelStep",
    "DoStep",
    "GetReal",
    "SetReal",
    "GetInteger",
    "GetFMUstate",
    "SetFMUstate",
    "FreeInstance",
];
/// The typed accessors, for NULL arrays and unknown value references.
const TYPED: &[&str] = &[
    "GetReal",
    "SetReal",
    "GetInteger",
    "SetInteger",
    "GetBoolean",
    "SetBoolean",
    "GetString",
    "SetString",
];

/// Every case of the suite for the FMU described by `md`.
fn cases(md: &ModelDescription) -> Vec<String> {
    let mut v = Vec::new();
    for s in states::STATES {
        for f in states::FUNCTIONS {
            v.push(format!("state:{s}:{f}"));
        }
    }
    v.extend(NULL_INSTANCE.iter().map(|f| format!("null-instance:{f}")));
    for f in TYPED {
        v.push(format!("null-array:{f}:vr"));
        v.push(format!("null-array:{f}:values"));
        v.push(format!("bad-vr:{f}"));
    }
    for var in &md.model_variables {
        let settable = matches!(var.causality(), Causality::Input | Causality::Parameter);
        match var.kind.base_type() {
            BaseType::Real if settable => v.push(format!("extreme:{}", var.name)),
            BaseType::String if var.causality() == Causality::Parameter => {
                v.push(format!("not-utf8:{}", var.name))
            }
            _ => {}
        }
    }
    v.push("free-without-terminate".into());
    v.push(format!("threads:{}", pairs::THREAD_STEPS));
    for which in ["foreign", "freed", "stale"] {
        v.push(format!("set-state:{which}"));
    }
    v.push("cycles:1000".into());
    v
}

/// A fresh instance, logging on.
pub fn instance(fmu: &Fmu) -> Result<Instance, String> {
    fmu.instantiate("misuse", true).map_err(|e| e.to_string())
}

/// The instance brought into `state` by the legal calls.
pub fn brought_to(fmu: &Fmu, state: &str) -> Result<Instance, String> {
    let mut i = instance(fmu)?;
    let e = |e: co_sim_master::fmi2::CallError| e.to_string();
    if state == "instantiated" {
        return Ok(i);
    }
    i.setup_experiment(None, 0.0, None).map_err(e)?;
    i.enter_initialization_mode().map_err(e)?;
    if state == "init" {
        return Ok(i);
    }
    i.exit_initialization_mode().map_err(e)?;
    if state == "stepping" {
        return Ok(i);
    }
    i.do_step(0.0, step(&fmu.description), true).map_err(e)?;
    i.terminate().map_err(e)?;
    Ok(i)
}

/// The FMU's own step (its DefaultExperiment's, else 1 ms).
pub fn step(md: &ModelDescription) -> f64 {
    md.default_experiment
        .as_ref()
        .and_then(|d| d.step_size)
        .unwrap_or(1e-3)
}

/// A variable of `ty` to read or write (for writes, one the state allows: an input, else a
/// parameter before initialization ends).
pub fn pick(md: &ModelDescription, ty: BaseType, write_state: Option<&str>) -> Option<u32> {
    md.model_variables
        .iter()
        .filter(|v| v.kind.base_type() == ty)
        .find(|v| match write_state {
            None => true,
            Some("stepping") => {
                v.causality() == Causality::Input
                    || (v.causality() == Causality::Parameter
                        && v.variability() == Variability::Tunable)
            }
            Some(_) => matches!(v.causality(), Causality::Input | Causality::Parameter),
        })
        .map(|v| v.value_reference)
}

/// The verdict on a call: `allowed` by the standard in this state or not.
pub fn judge(allowed: bool, status: Status, logged: usize) -> Result<String, String> {
    let failed = matches!(status, Status::Error | Status::Fatal);
    match (allowed, failed, logged > 0) {
        (false, true, true) | (true, false, _) | (true, true, true) => {
            Ok(format!("{status}, {logged} message(s)"))
        }
        (false, false, _) => Err(format!("not allowed here, but returned {status}")),
        (_, true, false) => Err(format!("returned {status} without a log message")),
    }
}
