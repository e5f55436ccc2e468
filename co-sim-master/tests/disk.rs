//! A result file the disk stops taking mid-run (a file-size limit, a full tmpfs) or cannot take at
//! all (/dev/full): exit code 1, an error naming the file, the FMUs terminated and freed, every row
//! written before the error kept whole (the row the disk had no room for cut off). The packaged
//! closed loop of `$ACTS_DIST`, every output recorded (about 9.4 kB a row).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use common::process::{self, Files};
use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::Command;

/// Checks a run the disk stopped: `csv` is the file as it was left, `named` the path the error must
/// name, `reason` the system's words for it.
fn check_stopped(files: &Files, code: Option<i32>, csv: &Path, named: &Path, reason: &str) {
    let stderr = files.stderr();
    assert_eq!(code, Some(1), "{stderr}");
    let named = named.display().to_string();
    assert!(
        stderr.contains("error: writing results at t = ") && stderr.contains(&named),
        "the error names {named}:\n{stderr}"
    );
    assert!(stderr.contains(reason), "{reason}:\n{stderr}");
    process::assert_terminated_and_freed(&stderr, &process::COMPONENTS);
    let summary = files.summary();
    assert_eq!(summary["end"]["kind"], "output-error", "{summary}");
    assert!(summary["end"]["message"].as_str().unwrap().contains(&named));

    // The rows before the error, whole and without a gap from t = 0 (a row every step h).
    let h = summary["settings"]["step_size"].as_f64().unwrap();
    let (times, cut) = process::check_rows(csv);
    assert!(cut.is_empty(), "a cut last row: {} bytes", cut.len());
    assert!(times.len() > 100, "{} rows", times.len());
    for (k, t) in times.iter().enumerate() {
        assert!((t - k as f64 * h).abs() < 1e-9, "row {k} at t = {t}");
    }
    eprintln!(
        "{reason}: {} whole rows kept (to t = {} s), {} bytes",
        times.len(),
        times.last().unwrap(),
        std::fs::metadata(csv).unwrap().len()
    );
}

#[test]
fn a_file_size_limit_mid_run_is_a_clean_error_naming_the_file() {
    // Above the largest file the run unpacks (CablePlant.so, 5.8 MB), below the result file's 10 s.
    const LIMIT: u64 = 8 << 20;
    let dir = tempfile::tempdir().unwrap();
    let files = Files::in_dir(dir.path());
    let mut c = process::command(
        false,
        &process::closed_loop(),
        &files,
        &["--stop-time", "10"],
    );
    // SAFETY: setrlimit is async-signal-safe; SIGXFSZ is left at its default (kill): cosim must
    // ignore it itself for the write to fail with EFBIG instead.
    unsafe {
        c.pre_exec(|| {
            let limit = libc::rlimit {
                rlim_cur: LIMIT,
                rlim_max: LIMIT,
            };
            match libc::setrlimit(libc::RLIMIT_FSIZE, &limit) {
                0 => Ok(()),
                _ => Err(std::io::Error::last_os_error()),
            }
        });
    }
    let status = c.status().unwrap();
    check_stopped(
        &files,
        status.code(),
        &files.csv,
        &files.csv,
        "File too large",
    );
    assert!(std::fs::metadata(&files.csv).unwrap().len() <= LIMIT);
}

#[test]
fn a_full_disk_mid_run_is_a_clean_error_naming_the_file() {
    // A 2 MiB tmpfs in a mount namespace of our own (unshare -rm: user namespaces, no root needed).
    if !Command::new("unshare")
        .args(["-rm", "true"])
        .status()
        .is_ok_and(|s| s.success())
    {
        eprintln!("skipped: `unshare -rm` is not available here (the file-size limit test covers the error path)");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let mount = dir.path().join("tmpfs");
    std::fs::create_dir(&mount).unwrap();
    let mut files = Files::in_dir(dir.path());
    files.csv = mount.join("out.csv");
    let kept = dir.path().join("kept.csv");
    let args = process::arguments(
        false,
        &process::closed_loop(),
        &files,
        &["--stop-time", "10"],
    );
    // The mount ends with the namespace: the file is copied out as cosim left it.
    let script = r#"mount -t tmpfs -o size=2m tmpfs "$1" || exit 99
cosim="$2"; mount="$1"; kept="$3"; shift 3
"$cosim" "$@"; code=$?
cp "$mount/out.csv" "$kept"; exit $code"#;
    let mut c = Command::new("unshare");
    c.args(["-rm", "sh", "-c", script, "sh"])
        .arg(&mount)
        .arg(env!("CARGO_BIN_EXE_cosim"))
        .arg(&kept)
        .args(args);
    process::redirect(&mut c, &files);
    let status = c.status().unwrap();
    check_stopped(
        &files,
        status.code(),
        &kept,
        &files.csv,
        "No space left on device",
    );
}

#[test]
fn a_result_file_that_takes_nothing_is_refused_before_the_first_step() {
    let dir = tempfile::tempdir().unwrap();
    let mut files = Files::in_dir(dir.path());
    files.csv = "/dev/full".into();
    let status = process::command(false, &process::closed_loop(), &files, &[])
        .status()
        .unwrap();
    let stderr = files.stderr();
    assert_eq!(status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("cannot write /dev/full: No space left on device"),
        "{stderr}"
    );
    // Instantiated, never initialized: freed (fmi2Terminate is for initialized instances).
    for c in process::COMPONENTS {
        assert!(
            stderr.contains(&format!("{c}: fmi2FreeInstance")),
            "{stderr}"
        );
    }
    assert!(!stderr.contains("fmi2Terminate"), "{stderr}");
}
