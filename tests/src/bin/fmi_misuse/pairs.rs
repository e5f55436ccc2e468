//! Cases with two instances: two threads stepping at once (each run equal, bit for bit, to a run
//! alone), and fmi2SetFMUstate given a state that is not the instance's to take: one of another
//! FMU (another model), one freed with fmi2FreeFMUstate, one of an instance freed since.

use super::states::new_messages;
use super::{brought_to, instance, judge, step};
use co_sim_master::fmi2::ffi::Fmi2FmuState;
use co_sim_master::fmi2::{Instance, Status};
use co_sim_master::fmu::{Fmu, LoadOptions};
use model_description::{BaseType, Causality};
use std::path::{Path, PathBuf};
use std::ptr::null_mut;
use std::sync::Barrier;

/// Steps of each run in the `threads` case.
pub const THREAD_STEPS: usize = 200;

/// Every Real output after each of `steps` steps, as bits; with `start`, both runs wait there
/// until the other is initialized too, so that they step at once.
fn run(fmu: &Fmu, steps: usize, start: Option<&Barrier>) -> Result<Vec<u64>, String> {
    let md = &fmu.description;
    let outputs: Vec<u32> = md
        .model_variables
        .iter()
        .filter(|v| v.kind.base_type() == BaseType::Real && v.causality() == Causality::Output)
        .map(|v| v.value_reference)
        .collect();
    let mut i = brought_to(fmu, "stepping")?;
    if let Some(b) = start {
        b.wait();
    }
    let h = step(md);
    let mut values = vec![0.0; outputs.len()];
    let mut trace = Vec::with_capacity(steps * outputs.len());
    let e = |e: co_sim_master::fmi2::CallError| e.to_string();
    for k in 0..steps {
        i.do_step(k as f64 * h, h, true).map_err(e)?;
        i.get_real(&outputs, &mut values).map_err(e)?;
        trace.extend(values.iter().map(|v| v.to_bits()));
    }
    Ok(trace)
}

/// Two instances on two threads stepping at once give what one instance alone gives.
pub fn threads(fmu: &Fmu, steps: usize) -> Result<String, String> {
    let alone = run(fmu, steps, None)?;
    let start = Barrier::new(2);
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| run(fmu, steps, Some(&start)));
        let b = s.spawn(|| run(fmu, steps, Some(&start)));
        (a.join(), b.join())
    });
    for (who, got) in [("first", a), ("second", b)] {
        let got = got.map_err(|_| format!("the {who} thread panicked"))??;
        if let Some(k) = alone.iter().zip(&got).position(|(x, y)| x != y) {
            return Err(format!(
                "the {who} thread's run differs from the run alone at output value #{k}"
            ));
        }
        if got.len() != alone.len() {
            return Err(format!("the {who} thread's run has another length"));
        }
    }
    Ok(format!(
        "{steps} steps on two threads at once, {} values each equal to the run alone",
        alone.len()
    ))
}

/// Another FMU beside `path` (another model), for a foreign state.
pub fn sibling(path: &Path, model_name: &str) -> Option<PathBuf> {
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(path.parent()?)
        .ok()?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.extension().is_some_and(|x| x == "fmu") && p.file_stem() != Some(model_name.as_ref())
        })
        .collect();
    fmus.sort();
    fmus.into_iter().next()
}

/// fmi2SetFMUstate on a live, stepping instance of `fmu` with `state`; must be refused.
fn set_refused(fmu: &Fmu, state: Fmi2FmuState, what: &str) -> Result<String, String> {
    let i = brought_to(fmu, "stepping")?;
    let set = fmu
        .library()
        .functions
        .set_fmu_state
        .ok_or("fmi2SetFMUstate not exported")?;
    let before = i.log();
    // SAFETY: a live instance; the state is the misuse (the FMU must refuse it unread).
    let status = Status::from_raw(unsafe { set(i.component_ptr(), state) });
    judge(false, status, new_messages(&i, &before)).map(|v| format!("{what}: {v}"))
}

/// A state saved by `i` (raw, so that the case decides when it is freed).
fn saved(fmu: &Fmu, i: &mut Instance) -> Result<Fmi2FmuState, String> {
    let get = fmu
        .library()
        .functions
        .get_fmu_state
        .ok_or("fmi2GetFMUstate not exported")?;
    let mut st: Fmi2FmuState = null_mut();
    // SAFETY: a live instance; a NULL slot asks for a new state.
    let status = Status::from_raw(unsafe { get(i.component_ptr(), &mut st) });
    if st.is_null() || matches!(status, Status::Error | Status::Fatal) {
        return Err(format!("fmi2GetFMUstate returned {status}"));
    }
    Ok(st)
}

/// `set-state:<foreign|freed|stale>`.
pub fn set_state(fmu: &Fmu, path: &Path, which: &str) -> Result<String, String> {
    if !fmu.can_get_and_set_state() {
        return Ok("canGetAndSetFMUstate=false".into());
    }
    match which {
        "foreign" => {
            let other_path =
                sibling(path, &fmu.description.model_name).ok_or("no other FMU beside this one")?;
            let other =
                Fmu::load(&other_path, &LoadOptions::default()).map_err(|e| e.to_string())?;
            if !other.can_get_and_set_state() {
                return Ok(format!(
                    "{} cannot save states",
                    other.description.model_name
                ));
            }
            let mut oi = brought_to(&other, "stepping")?;
            let st = saved(&other, &mut oi)?;
            let what = format!("a state of {}", other.description.model_name);
            let verdict = set_refused(fmu, st, &what);
            let mut slot = st;
            if let Some(free) = other.library().functions.free_fmu_state {
                // SAFETY: the other FMU's own live state, freed once by it.
                unsafe { free(oi.component_ptr(), &mut slot) };
            }
            verdict
        }
        "freed" => {
            let mut i = instance(fmu)?;
            let st = saved(fmu, &mut i)?;
            let mut slot = st;
            let free = fmu
                .library()
                .functions
                .free_fmu_state
                .ok_or("fmi2FreeFMUstate not exported")?;
            // SAFETY: the instance's own live state, freed once.
            unsafe { free(i.component_ptr(), &mut slot) };
            set_refused(fmu, st, "a state freed with fmi2FreeFMUstate")
        }
        "stale" => {
            let mut i = instance(fmu)?;
            let st = saved(fmu, &mut i)?;
            // fmi2FreeInstance frees what the instance allocated, its states too.
            drop(i);
            set_refused(fmu, st, "a state of an instance freed since")
        }
        _ => Err(format!("unknown set-state case {which:?}")),
    }
}
