//! `cargo xtask memcheck`: the whole loop and every FMU's lifecycle under valgrind's memcheck
//! (issue 15, item 4): `cosim` on `dist/ClosedLoop/ClosedLoop.ssd` for a short run, and for each
//! FMU of dist/ the misuse driver's 1000 instantiate / initialize / free cycles, its two threads
//! stepping at once and its three misplaced states (`tests/src/bin/fmi_misuse/`). Each run must
//! end with 0 errors (invalid reads and writes, uses of uninitialised values, bad frees) and 0
//! bytes definitely lost. Builds dist/ first, writes `results/memcheck.txt` (each run's summary).
//! Not part of `cargo xtask test`: about 15 minutes on this 2-core machine.
//! `cargo xtask memcheck NAME...` runs the FMU cases of the named FMUs of dist/ only (no loop), to
//! check FMUs added since a full run.

use std::path::Path;
use std::process::Command;

use crate::process::{cargo, describe, phase, run};
use crate::workspace::Workspace;
use crate::Result;

/// Simulated time of the closed loop under valgrind (s): 250 steps of 2 ms, both FMUs.
const LOOP_SECONDS: &str = "0.5";

/// The misuse cases run on every FMU.
const CASES: &[&str] = &[
    "cycles:1000",
    "threads:200",
    "set-state:foreign",
    "set-state:freed",
    "set-state:stale",
];

/// What memcheck said about one run.
struct Verdict {
    what: String,
    errors: u64,
    definitely_lost: u64,
    exit_ok: bool,
}

/// Everything, or with `only` the cases of the FMUs of dist/ of those names.
pub fn memcheck(only: &[&str]) -> Result<()> {
    let ws = Workspace::load()?;
    crate::dist::dist(&ws)?;
    let cosim = ws.build_cosim()?;
    run(cargo().current_dir(&ws.root).args([
        "build",
        "--release",
        "-p",
        "acts-tests",
        "--bin",
        "fmi_misuse",
    ]))?;
    let driver = ws.target_dir.join("release").join("fmi_misuse");
    let logs = ws.target_dir.join("memcheck");
    std::fs::create_dir_all(&logs)?;
    let mut verdicts = Vec::new();
    if only.is_empty() {
        phase("memcheck: the closed loop through cosim");
        let out = logs.join("closed-loop.csv");
        let mut c = Command::new(&cosim);
        c.arg("run")
            .arg(ws.dist_dir().join("ClosedLoop").join("ClosedLoop.ssd"))
            .args(["--stop-time", LOOP_SECONDS, "--output"])
            .arg(&out);
        verdicts.push(under_valgrind(
            c,
            "cosim run ClosedLoop.ssd",
            &logs.join("closed-loop.log"),
        )?);
    }
    let fmus = crate::files::with_extension(&ws.dist_dir(), "fmu")?;
    let names: Vec<String> = fmus
        .iter()
        .map(|f| {
            f.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
        })
        .collect();
    if let Some(unknown) = only.iter().find(|n| !names.iter().any(|m| m == *n)) {
        return Err(format!("no {unknown}.fmu in {}", ws.dist_dir().display()).into());
    }
    for (fmu, name) in fmus.iter().zip(&names) {
        if !only.is_empty() && !only.contains(&name.as_str()) {
            continue;
        }
        phase(&format!("memcheck: {name}"));
        for case in CASES {
            let mut c = Command::new(&driver);
            c.arg(fmu).arg(case);
            let log = logs.join(format!("{name}-{}.log", case.replace(':', "-")));
            verdicts.push(under_valgrind(c, &format!("{name} {case}"), &log)?);
        }
    }
    let report = report(&verdicts);
    print!("{report}");
    let results = ws.root.join("results");
    std::fs::create_dir_all(&results)?;
    std::fs::write(results.join("memcheck.txt"), &report)?;
    let bad: Vec<&str> = verdicts
        .iter()
        .filter(|v| v.errors > 0 || v.definitely_lost > 0 || !v.exit_ok)
        .map(|v| v.what.as_str())
        .collect();
    if bad.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "memcheck found problems in: {} (logs in {})",
            bad.join(", "),
            logs.display()
        )
        .into())
    }
}

/// Runs `cmd` under memcheck with its log in `log`; the run's own exit status must be 0.
fn under_valgrind(cmd: Command, what: &str, log: &Path) -> Result<Verdict> {
    let mut v = Command::new("valgrind");
    v.args([
        "--tool=memcheck",
        "--leak-check=full",
        "--show-leak-kinds=definite",
        "--errors-for-leak-kinds=definite",
        "--num-callers=30",
        // Memcheck keeps freed blocks from reuse (20 MB by default) to catch late uses; that much
        // resident memory fails the cycles case's 8 MiB bound (HapticFeedback, InputShaper,
        // PassivityLayer, QuadrotorController: 8-25 MiB of growth under the default, 0 errors).
        "--freelist-vol=2000000",
    ])
    .arg(format!("--log-file={}", log.display()))
    .arg(cmd.get_program())
    .args(cmd.get_args());
    println!("{}", describe(&v));
    let status = v
        .status()
        .map_err(|e| format!("cannot start valgrind (apt-get install valgrind): {e}"))?;
    let text = std::fs::read_to_string(log)?;
    Ok(Verdict {
        what: what.to_owned(),
        errors: number_after(&text, "ERROR SUMMARY:").unwrap_or(u64::MAX),
        definitely_lost: number_after(&text, "definitely lost:").unwrap_or(0),
        exit_ok: status.success(),
    })
}

/// The first number after the last `marker` in a valgrind log ("1,234" read as 1234).
fn number_after(text: &str, marker: &str) -> Option<u64> {
    let rest = text.get(text.rfind(marker)? + marker.len()..)?;
    let digits: String = rest
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || *c == ',')
        .filter(char::is_ascii_digit)
        .collect();
    digits.parse().ok()
}

fn report(verdicts: &[Verdict]) -> String {
    let mut s = String::from("run | memcheck errors | bytes definitely lost | exit\n");
    for v in verdicts {
        s.push_str(&format!(
            "{} | {} | {} | {}\n",
            v.what,
            v.errors,
            v.definitely_lost,
            if v.exit_ok { "0" } else { "failed" }
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_summary_lines() {
        let log = "==1== definitely lost: 1,024 bytes in 2 blocks\n==1== ERROR SUMMARY: 3 errors from 1 contexts";
        assert_eq!(number_after(log, "definitely lost:"), Some(1024));
        assert_eq!(number_after(log, "ERROR SUMMARY:"), Some(3));
        assert_eq!(number_after("", "ERROR SUMMARY:"), None);
    }
}
