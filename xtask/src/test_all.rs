//! `cargo xtask test`: every test of the project, on a fresh machine, in one command.
//!
//! Phases: the Python venv; `dist`, then the same libraries packaged again to check that the archives
//! are reproducible; the wheel of the Python package, installed alone with numpy into a fresh venv; the third-party FMUs (pythonfmu builds of `tests/python/thirdparty/*.py` into
//! `target/thirdparty-fmus/`) and their descriptions rewritten by our reader and writer
//! (`target/thirdparty-fmus/roundtrip/`); `cargo test --workspace` (the system tests of `tests/`
//! among them, the in-process loop of both FMUs too); pytest on `tests/python`. The test phases get
//! `ACTS_DIST`, `ACTS_PYTHON` and `ACTS_THIRDPARTY_FMUS`, and each runs even when an earlier one
//! fails, so one run reports every failure.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::process::{cargo, phase, run};
use crate::python::Venv;
use crate::workspace::Workspace;
use crate::{dist, files, roundtrip, wheel, Result};

/// The paths the tests find the built artifacts by.
struct TestEnv {
    dist: PathBuf,
    python: PathBuf,
    thirdparty: PathBuf,
    /// The wheel, the interpreter of a fresh venv holding only it and numpy, and `cosim`, for
    /// `tests/python/test_wheel.py` (unset when they could not be built: those tests then fail).
    wheel: Option<(PathBuf, PathBuf, PathBuf)>,
}

impl TestEnv {
    fn apply<'a>(&self, cmd: &'a mut Command) -> &'a mut Command {
        if let Some((wheel, python, cosim)) = &self.wheel {
            cmd.env("ACTS_WHEEL", wheel)
                .env("ACTS_WHEEL_PYTHON", python)
                .env("ACTS_COSIM", cosim);
        }
        cmd.env("ACTS_DIST", &self.dist)
            .env("ACTS_PYTHON", &self.python)
            .env("ACTS_THIRDPARTY_FMUS", &self.thirdparty)
    }
}

pub fn test_all(fast: bool) -> Result<()> {
    let started = Instant::now();
    let ws = Workspace::load()?;
    let (venv, env, dist_outcome, wheel_outcome) = prepare(&ws, fast)?;

    // Release, like dist: one build of every dependency serves both (the suite's biggest cost in CI),
    // and the physics and solver tests run at the speed users see.
    phase("cargo test --workspace --release");
    let mut cargo_test = cargo();
    cargo_test
        .current_dir(&ws.root)
        .args(["test", "--workspace", "--release", "--no-fail-fast"]);
    let cargo_outcome = run(env.apply(&mut cargo_test));

    phase("pytest tests/python");
    let mut pytest = venv.command();
    pytest.current_dir(&ws.root).args([
        "-m",
        "pytest",
        "-p",
        "no:cacheprovider",
        "-ra",
        "tests/python",
    ]);
    // pytest exits 5 when it collected no tests: a failure here, like every non-zero exit.
    let pytest_outcome = run(env.apply(&mut pytest));

    phase("summary");
    let outcomes = [
        ("dist", dist_outcome),
        ("wheel", wheel_outcome),
        ("cargo test", cargo_outcome),
        ("pytest", pytest_outcome),
    ];
    let failed = report(outcomes);
    println!("total time {:.0} s", started.elapsed().as_secs_f64());
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!("failed: {}", failed.join(", ")).into())
    }
}

/// Everything the test suites need: the venv, `dist/`, the wheel in a fresh venv and the third-party
/// FMUs. A dist or wheel that fails (one FMU refused, packaging not reproducible, a link error) is
/// reported with the suites rather than stopping them.
fn prepare(ws: &Workspace, fast: bool) -> Result<(Venv, TestEnv, Result<()>, Result<()>)> {
    phase("python venv (target/py-venv)");
    let venv = Venv::ensure(ws, fast)?;
    phase("dist");
    let dist_outcome = dist::dist(ws).and_then(|_| {
        phase("dist reproducibility: package the same libraries again, byte for byte");
        check_reproducible(ws)
    });
    if let Err(e) = &dist_outcome {
        println!("dist FAILED (the suites run on what was packaged): {e}");
    }
    phase("wheel (co-sim-python), installed alone with numpy into target/wheel-venv");
    let wheel = wheel::build(ws, &venv).and_then(|whl| {
        let python = wheel::fresh_venv(ws, &whl)?;
        Ok((whl, python, ws.build_cosim()?))
    });
    let (wheel, wheel_outcome) = match wheel {
        Ok(w) => (Some(w), Ok(())),
        Err(e) => {
            println!("wheel FAILED (its tests will fail): {e}");
            (None, Err(e))
        }
    };
    phase("third-party FMUs (pythonfmu)");
    let thirdparty = ws.target_dir.join("thirdparty-fmus");
    build_thirdparty(&ws.root, &venv, &thirdparty)?;
    phase("third-party descriptions through our reader and writer");
    let rewritten = roundtrip::rewrite_descriptions(&thirdparty)?;
    let shown = thirdparty.join("roundtrip");
    println!(
        "{} description(s) rewritten into {}",
        rewritten.len(),
        shown.display()
    );
    let env = TestEnv {
        dist: ws.dist_dir(),
        python: venv.python(),
        thirdparty,
        wheel,
    };
    Ok((venv, env, dist_outcome, wheel_outcome))
}

/// Packages the built libraries again and compares with what `dist` wrote.
fn check_reproducible(ws: &Workspace) -> Result<()> {
    let (archives, _) = dist::package_all(ws);
    for archive in &archives {
        if std::fs::read(&archive.path)? != archive.bytes {
            let shown = archive.path.display();
            return Err(format!("packaging is not reproducible: {shown} differs").into());
        }
    }
    println!("{} archive(s) identical", archives.len());
    Ok(())
}

/// Prints one line per suite; returns the names of those that failed.
fn report<const N: usize>(outcomes: [(&'static str, Result<()>); N]) -> Vec<&'static str> {
    let mut failed = Vec::new();
    for (name, outcome) in outcomes {
        match outcome {
            Ok(()) => println!("{name}: ok"),
            Err(e) => {
                println!("{name}: FAILED: {e}");
                failed.push(name);
            }
        }
    }
    failed
}

/// Builds every `tests/python/thirdparty/*.py` slave with pythonfmu into `out`, replacing old builds.
fn build_thirdparty(root: &Path, venv: &Venv, out: &Path) -> Result<()> {
    if out.exists() {
        std::fs::remove_dir_all(out)?;
    }
    std::fs::create_dir_all(out)?;
    let slaves =
        files::with_extension(&root.join("tests").join("python").join("thirdparty"), "py")?;
    for slave in &slaves {
        let mut build = venv.script("pythonfmu");
        run(build.arg("build").arg("-f").arg(slave).arg("-d").arg(out))?;
    }
    println!("{} third-party FMU(s) in {}", slaves.len(), out.display());
    Ok(())
}
