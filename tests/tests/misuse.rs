//! The FMI misuse suite: every FMU in dist/ answers every misuse with fmi2Error and a log message
//! (or, where the standard allows the call, any status with a message if it failed), never a crash
//! or a hang. Each case runs in its own process (`src/bin/fmi_misuse.rs`), so a crash counts as a
//! crash: every FMI 2.0 CS function in every state of the standard's state machine, NULL instance,
//! NULL arrays, unknown value references, NaN / +-Inf / 1e300 into every Real input and parameter,
//! bytes that are not UTF-8 into every String parameter, free without terminate, two instances on
//! two threads stepping at once (equal to a run alone, bit for bit), fmi2SetFMUstate with a state of
//! another FMU, a freed state and a state of a freed instance, and 1000 instantiate / initialize /
//! free cycles with flat resident memory.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::print_stdout)]

use acts_test_support::dist;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// How long one case may take before it counts as a hang.
const TIMEOUT: Duration = Duration::from_secs(60);

/// The driver's cases for one FMU (`fmi_misuse FMU.fmu --list`).
fn cases(driver: &Path, fmu: &Path) -> Vec<String> {
    let out = Command::new(driver)
        .arg(fmu)
        .arg("--list")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(str::to_owned)
        .collect()
}

/// Runs one case in its own process: `None` if the FMU answered as it should, else what went wrong.
fn run(driver: &Path, fmu: &Path, case: &str) -> Option<String> {
    let mut child = Command::new(driver)
        .arg(fmu)
        .arg(case)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start fmi_misuse");
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let out = child.wait_with_output().unwrap();
            let text = String::from_utf8_lossy(&out.stdout).trim().to_owned();
            return match status.code() {
                Some(0) => None,
                Some(_) => Some(format!(
                    "{text} {}",
                    String::from_utf8_lossy(&out.stderr).trim()
                )),
                None => Some(format!("{case}: crashed ({status})")),
            };
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            return Some(format!("{case}: hung (killed after {TIMEOUT:?})"));
        }
        std::thread::sleep(Duration::from_millis(2));
    }
}

#[test]
fn every_fmu_answers_every_misuse_without_crashing() {
    let driver = PathBuf::from(env!("CARGO_BIN_EXE_fmi_misuse"));
    let mut counts = Vec::new();
    let failures = Mutex::new(Vec::new());
    for fmu in dist::fmus() {
        let (md, _, _unpacked) =
            co_sim_master::fmu::inspect(&fmu, &Default::default()).expect("readable FMU");
        let all = cases(&driver, &fmu);
        let next = Mutex::new(0usize);
        std::thread::scope(|s| {
            for _ in 0..2 {
                s.spawn(|| loop {
                    let k = {
                        let mut n = next.lock().unwrap();
                        *n += 1;
                        *n - 1
                    };
                    let Some(case) = all.get(k) else { break };
                    if let Some(why) = run(&driver, &fmu, case) {
                        failures
                            .lock()
                            .unwrap()
                            .push(format!("{}: {why}", md.model_name));
                    }
                });
            }
        });
        counts.push((md.model_name.clone(), all.len()));
    }
    for (name, n) in &counts {
        println!("misuse suite: {name}: {n} cases");
    }
    let failures = failures.into_inner().unwrap();
    assert!(
        failures.is_empty(),
        "{} wrong answers:\n{}",
        failures.len(),
        failures.join("\n")
    );
    for shipped in ["CablePlant", "SharedController", "Operator", "HapticDevice"] {
        assert!(
            counts.iter().any(|(n, _)| n == shipped),
            "{shipped} missing: {counts:?}"
        );
    }
    assert!(
        counts.iter().all(|(_, n)| *n >= 100),
        "hundreds of cases per FMU: {counts:?}"
    );
}
