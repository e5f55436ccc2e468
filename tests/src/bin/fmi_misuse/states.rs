//! Every FMI 2.0 Co-Simulation function in every state of the standard's state machine (FMI 2.0
//! Section 4.2.4, the table of the functions each state allows), and the lifecycle cases.

use super::{brought_to, calls, instance, judge, step};
use co_sim_master::fmi2::{Instance, LogRecord};
use co_sim_master::fmu::Fmu;

/// The functions of the suite, as the cases name them.
pub const FUNCTIONS: &[&str] = &[
    "SetupExperiment",
    "EnterInitializationMode",
    "ExitInitializationMode",
    "Terminate",
    "Reset",
    "DoStep",
    "CancelStep",
    "GetReal",
    "GetInteger",
    "GetBoolean",
    "GetString",
    "SetReal",
    "SetInteger",
    "SetBoolean",
    "SetString",
    "GetFMUstate",
    "GetStatus",
    "GetRealStatus",
    "GetBooleanStatus",
    "GetDirectionalDerivative",
    "SetRealInputDerivatives",
    "GetRealOutputDerivatives",
    "SetDebugLogging",
];

/// The states the suite brings an instance to.
pub const STATES: &[&str] = &["instantiated", "init", "stepping", "terminated"];

/// Whether FMI 2.0 CS allows `function` in `state` (stepping = slaveInitialized, stepComplete).
pub fn allowed(function: &str, state: &str) -> bool {
    let any = |states: &[&str]| states.contains(&state);
    match function {
        "SetupExperiment" | "EnterInitializationMode" => any(&["instantiated"]),
        "ExitInitializationMode" => any(&["init"]),
        "DoStep" => any(&["stepping"]),
        // The standard allows stepComplete and stepFailed. Our export layer also takes it before
        // initialization ended, on purpose: libcosim terminates instances it never initialized
        // (fmi-export/src/state.rs, TERMINATE). The one leniency of the suite.
        "Terminate" => any(&["instantiated", "init", "stepping"]),
        "CancelStep" => false, // only in stepInProgress: never reached by a synchronous FMU
        "GetReal" | "GetInteger" | "GetBoolean" | "GetString" | "GetDirectionalDerivative" => {
            any(&["init", "stepping", "terminated"])
        }
        "SetReal" | "SetInteger" | "SetBoolean" | "SetString" | "SetRealInputDerivatives" => {
            any(&["instantiated", "init", "stepping"])
        }
        "GetStatus" | "GetRealStatus" | "GetBooleanStatus" | "GetRealOutputDerivatives" => {
            any(&["stepping", "terminated"])
        }
        "Reset" | "SetDebugLogging" | "GetFMUstate" => true,
        _ => false,
    }
}

/// Messages the instance logged since `before` was taken.
pub fn new_messages(i: &Instance, before: &[LogRecord]) -> usize {
    let after = i.log();
    if after.len() > before.len() {
        after.len() - before.len()
    } else {
        usize::from(after != before)
    }
}

pub fn in_state(fmu: &Fmu, state: &str, function: &str) -> Result<String, String> {
    if !STATES.contains(&state) || !FUNCTIONS.contains(&function) {
        return Err(format!("unknown state {state:?} or function {function:?}"));
    }
    let mut i = brought_to(fmu, state)?;
    let before = i.log();
    let Some(status) = calls::call(fmu, &mut i, function, state) else {
        return Ok("not exported (optional)".into());
    };
    judge(allowed(function, state), status, new_messages(&i, &before))
}

/// fmi2FreeInstance straight after a step, without fmi2Terminate.
pub fn free_without_terminate(fmu: &Fmu) -> Result<String, String> {
    let mut i = brought_to(fmu, "stepping")?;
    i.do_step(0.0, step(&fmu.description), true)
        .map_err(|e| e.to_string())?;
    drop(i);
    Ok("freed".into())
}

/// `n` instantiate/initialize/free cycles: the resident memory after the last tenth may not exceed
/// what it was after the first tenth by more than 8 MiB (a leak of a few hundred bytes a cycle
/// shows over 1000 cycles; allocator noise does not).
pub fn cycles(fmu: &Fmu, n: usize) -> Result<String, String> {
    let tenth = (n / 10).max(1);
    let mut rss_after_first = 0;
    for k in 0..n {
        let i = brought_to(fmu, "stepping")?;
        drop(i);
        if k + 1 == tenth {
            rss_after_first = rss_kib();
        }
    }
    drop(instance(fmu)?);
    let grown = rss_kib().saturating_sub(rss_after_first);
    if grown > 8 * 1024 {
        Err(format!("resident memory grew {grown} KiB over {n} cycles"))
    } else {
        Ok(format!(
            "{n} cycles, resident memory +{grown} KiB after the first {tenth}"
        ))
    }
}

/// Resident set size (KiB) from /proc/self/statm.
fn rss_kib() -> usize {
    let text = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: usize = text
        .split_whitespace()
        .nth(1)
        .and_then(|x| x.parse().ok())
        .unwrap_or(0);
    pages * 4
}
