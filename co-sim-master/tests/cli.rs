//! The `cosim` command line: help with exit codes, info, validate, --strict, --input, output interval
//! and variables, non-Real variables in the CSV.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use acts_test_support::table::Table;
use acts_test_support::thirdparty;
use common::{c_fmu, run_cosim, CFmu};
use std::ffi::OsStr;
use std::path::Path;

#[test]
fn help_documents_the_exit_codes() {
    let out = common::cosim(false).arg("--help").output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    for code in [
        "0  success",
        "3  FMU refused",
        "4  system description refused",
        "5  run stopped on fmi2Discard",
        "6  an FMU returned fmi2Error",
        "130  run, run-single: interrupted by SIGINT",
        "143  the same for SIGTERM",
    ] {
        assert!(text.contains(code), "{code} missing in --help:\n{text}");
    }
}

#[test]
fn info_and_validate() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Clean", &CFmu::default());
    let out = common::cosim(false).arg("info").arg(&fmu).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success());
    assert!(
        text.contains("modelIdentifier cosim_test_fmu") && text.contains("t_event"),
        "{text}"
    );
    let (code, stderr) = run_cosim(false, &[OsStr::new("validate"), fmu.as_os_str()]);
    assert_eq!(code, 0, "our test FMU is valid: {stderr}");
    // pythonfmu's descriptions lack InitialUnknowns: a problem, so validate and --strict fail.
    let py = thirdparty::fmu("SpringMass");
    let (code, stderr) = run_cosim(false, &[OsStr::new("validate"), py.as_os_str()]);
    assert_eq!(code, 3, "{stderr}");
    let (code, stderr) = run_cosim(
        true,
        &[
            OsStr::new("run-single"),
            py.as_os_str(),
            "--strict".as_ref(),
        ],
    );
    assert_eq!(code, 3, "{stderr}");
    assert!(stderr.contains("--strict"), "{stderr}");
}

#[test]
fn input_file_output_interval_and_variables() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Pass", &CFmu::default());
    let input = dir.path().join("in.csv");
    std::fs::write(&input, "\"time\",\"u\"\n0,0\n1,10\n").unwrap();
    let csv = dir.path().join("o.csv");
    let (code, stderr) = run_cosim(
        false,
        &[
            OsStr::new("run-single"),
            fmu.as_os_str(),
            "--stop-time".as_ref(),
            "1".as_ref(),
            "--step".as_ref(),
            "0.01".as_ref(),
            "--output-interval".as_ref(),
            "0.05".as_ref(),
            "--output-variables".as_ref(),
            "y".as_ref(),
            "--input".as_ref(),
            input.as_os_str(),
            "-o".as_ref(),
            csv.as_os_str(),
        ],
    );
    assert_eq!(code, 0, "{stderr}");
    let r = Table::read_text_as_nan(&csv);
    assert_eq!(r.names(), vec!["time", "y"]);
    let (t, y) = (r.col("time"), r.col("y"));
    assert_eq!(t.len(), 21, "a row every 5 steps: {t:?}");
    // The input is applied at t_k for the step to t_k+1 (as fmpy does); y = u.
    for k in 1..t.len() {
        assert!(
            (y[k] - 10.0 * (t[k] - 0.01)).abs() < 1e-9,
            "row {k}: t {} y {}",
            t[k],
            y[k]
        );
    }
}

#[test]
fn integer_boolean_string_columns() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("t.csv");
    let fmu = thirdparty::fmu("Types");
    let (code, stderr) = run_cosim(
        true,
        &[
            OsStr::new("run-single"),
            fmu.as_os_str(),
            "--stop-time".as_ref(),
            "0.003".as_ref(),
            "--step".as_ref(),
            "0.001".as_ref(),
            "--set".as_ref(),
            "i_in=3".as_ref(),
            "--set".as_ref(),
            "b_in=true".as_ref(),
            "--set".as_ref(),
            "s_in=a \"quoted\", text".as_ref(),
            "-o".as_ref(),
            csv.as_os_str(),
        ],
    );
    assert_eq!(code, 0, "{stderr}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "\"time\",\"count\",\"i_out\",\"b_out\",\"s_out\"");
    assert_eq!(lines[3], "0.002,2,8,0,\"a \"\"quoted\"\", text!!\"");
    let (code, stderr) = run_cosim(
        true,
        &[
            OsStr::new("run-single"),
            fmu.as_os_str(),
            "--set".as_ref(),
            "i_in=x".as_ref(),
        ],
    );
    assert_eq!(code, 4, "{stderr}");
    assert!(stderr.contains("\"x\" is not an Integer"), "{stderr}");
}

#[test]
fn no_progress_bar_when_piped() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Quiet", &CFmu::default());
    let (code, stderr) = run_cosim(
        false,
        &[OsStr::new("run-single"), fmu.as_os_str(), "-q".as_ref()],
    );
    assert_eq!(code, 0);
    assert!(
        stderr.is_empty(),
        "piped and -q: nothing on stderr, got {stderr:?}"
    );
}

/// `cosim compare`: 0 inside the tube, 1 outside or missing, 4 unreadable; the JUnit XML names each
/// signal, with a failure element for those outside.
#[test]
fn compare_exits_by_verdict_and_writes_junit() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let reference = write("ref.csv", "\"time\",\"a\",\"b\"\n0,1,2\n0.5,1.5,2\n1,2,2\n");
    let same = write(
        "same.csv",
        "\"time\",\"a\",\"b\",\"c\"\n0,1,2,9\n0.25,1.25,2,9\n1,2,2,9\n",
    );
    let off = write("off.csv", "\"time\",\"a\",\"b\"\n0,1,2\n0.5,1.6,2\n1,2,2\n");
    let missing = write("missing.csv", "\"time\",\"a\"\n0,1\n1,2\n");
    let junit = dir.path().join("report.xml");
    let run = |result: &Path, extra: &[&str]| {
        let mut args: Vec<&OsStr> = vec![
            "compare".as_ref(),
            result.as_os_str(),
            reference.as_os_str(),
            "--junit".as_ref(),
            junit.as_os_str(),
        ];
        args.extend(extra.iter().map(OsStr::new));
        run_cosim(false, &args)
    };
    assert_eq!(run(&same, &[]).0, 0, "another grid, an extra column");
    let (code, stderr) = run(&off, &[]);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("1 of 2 signal(s) outside their tubes"),
        "{stderr}"
    );
    let xml = std::fs::read_to_string(&junit).unwrap();
    assert!(xml.contains("tests=\"2\" failures=\"1\""), "{xml}");
    assert!(xml.contains("a: leaves its tube at t = 0.5 s"), "{xml}");
    assert_eq!(run(&off, &["--rel-tol", "0.1"]).0, 0, "a wider tube");
    assert_eq!(run(&missing, &[]).0, 1);
    let (code, stderr) = run(&dir.path().join("none.csv"), &[]);
    assert_eq!(code, 4, "{stderr}");
}

/// A pythonfmu FMU runs without `--preload`: cosim sees the binary want the Python C API, finds
/// libpython through the interpreter ($COSIM_PYTHON here, python3 on PATH by default) and loads it;
/// when none is found the error names the option and the variables to set.
#[test]
fn pythonfmu_fmus_find_their_libpython() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = thirdparty::fmu("SpringMass");
    let csv = dir.path().join("out.csv");
    let args = [
        OsStr::new("run-single"),
        fmu.as_os_str(),
        "--stop-time".as_ref(),
        "0.1".as_ref(),
        "-o".as_ref(),
        csv.as_os_str(),
    ];
    let out = common::cosim(false)
        .args(args)
        .env("COSIM_PYTHON", thirdparty::python())
        .env_remove("COSIM_LIBPYTHON")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("needs the Python C API (pythonfmu); preloading"),
        "{stderr}"
    );
    assert!(Table::read(&csv).col("time").len() > 10, "rows written");
    let out = common::cosim(false)
        .args(args)
        .env("COSIM_LIBPYTHON", dir.path().join("no-libpython.so"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(
        stderr.contains("a pythonfmu FMU, it needs libpython loaded first")
            && stderr.contains("pass --preload /path/to/libpython3.X.so.1.0"),
        "{stderr}"
    );
}

/// Times are numbers the master judges: a negative stop time is read (not refused by the parser as
/// an unknown argument), negative start times run, a step the f64 time base cannot resolve is
/// refused, and an absurd step count is warned about before the run starts.
#[test]
fn times_are_read_as_numbers_and_judged_by_the_masters_rules() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = c_fmu(dir.path(), "Times", &CFmu::default());
    let csv = dir.path().join("out.csv");
    let run = |extra: &[&str]| {
        let mut args: Vec<&OsStr> = vec![
            "run-single".as_ref(),
            fmu.as_os_str(),
            "-o".as_ref(),
            csv.as_os_str(),
        ];
        args.extend(extra.iter().map(OsStr::new));
        run_cosim(false, &args)
    };
    let (code, stderr) = run(&["--stop-time", "-1"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("stop time -1 is before the start time 0"),
        "{stderr}"
    );
    let (code, stderr) = run(&["--start-time", "-2", "--stop-time", "-1", "--step", "0.5"]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(
        Table::read(&csv).col("time").to_vec(),
        vec![-2.0, -1.5, -1.0]
    );
    let (code, stderr) = run(&["--stop-time", "1e300", "--step", "1"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("below what f64 times near 1e300 can resolve"),
        "{stderr}"
    );
    let (code, stderr) = run(&["--step", "-0.1"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("the step -0.1 must be a positive number"),
        "{stderr}"
    );
    // 1e10 steps: warned before the first step, then (here) stopped.
    let mut child = common::cosim(false)
        .args([
            "run-single".as_ref(),
            fmu.as_os_str(),
            "-o".as_ref(),
            csv.as_os_str(),
        ])
        .args(["--step", "1e-300", "--stop-time", "1e-290"])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    std::io::BufRead::read_line(
        &mut std::io::BufReader::new(child.stderr.take().unwrap()),
        &mut first,
    )
    .unwrap();
    let _ = child.kill();
    let _ = child.wait();
    assert!(
        first.contains(
            "1e10 steps from 0 to 1e-290 at h = 1e-300: is the step or the stop time a mistake?"
        ),
        "{first}"
    );
}
