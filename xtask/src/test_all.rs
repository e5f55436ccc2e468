//! `cargo xtask test`: every test of the project, on a fresh machine, in one command.
//!
//! Phases: the Python venv; `dist`, then the same libraries packaged again to check that the archives
//! are reproducible; the wheel of the Python package, installed alone with numpy into a fresh venv; the third-party FMUs (pythonfmu builds of `tests/python/thirdparty/*.py` into
//! `target/thirdparty-fmus/`) and their descriptions rewritten by our reader and writer
//! (`target/thirdparty-fmus/roundtrip/`); `cargo test --workspace` (the system tests of `tests/`
//! among them, the in-process loop of both FMUs too); Debian's chromium (installed when missing) and the
//! 3D replay page of a short run (`browser_test`); pytest on `tests/python`. The test phases get
//! `ACTS_DIST`, `ACTS_PYTHON`, `ACTS_THIRDPARTY_FMUS` and `ACTS_REPLAY_PAGE`, and each runs even when an
//! earlier one fails, so one run reports every failure.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::process::{cargo, phase, run};
use crate::python::Venv;
use crate::workspace::Workspace;
use crate::{browser_test, dist, files, roundtrip, wheel, Result};

/// Each phase's name and outcome, in the order they ran.
type Outcomes = Vec<(&'static str, Result<()>)>;

/// The paths the tests find the built artifacts by.
struct TestEnv {
    dist: PathBuf,
    python: PathBuf,
    thirdparty: PathBuf,
    /// The replay page of the browser test, if it could be made (tests/python/test_replay.py).
    replay_page: Option<PathBuf>,
    /// The binaries the sweeps run (tests/python/test_sweeps.py).
    sweep_tools: (PathBuf, PathBuf),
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
            .env("ACTS_COSIM", &self.sweep_tools.0)
            .env("ACTS_DISTURBANCES", &self.sweep_tools.1);
        if let Some(page) = &self.replay_page {
            cmd.env("ACTS_REPLAY_PAGE", page);
        }
        cmd
    }
}

pub fn test_all(fast: bool) -> Result<()> {
    let started = Instant::now();
    let ws = Workspace::load()?;
    let (venv, env, setup_outcomes) = prepare(&ws, fast)?;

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
    let mut outcomes = setup_outcomes;
    outcomes.push(("cargo test", cargo_outcome));
    outcomes.push(("pytest", pytest_outcome));
    let failed = report(outcomes);
    println!("total time {:.0} s", started.elapsed().as_secs_f64());
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!("failed: {}", failed.join(", ")).into())
    }
}

/// Everything the test suites need: the venv, `dist/`, the wheel in a fresh venv, the third-party
/// FMUs, chromium and the replay page, the sweep tools. A dist, wheel or replay setup that fails (one
/// FMU refused, packaging not reproducible, a link error) is reported with the suites rather than
/// stopping them.
fn prepare(ws: &Workspace, fast: bool) -> Result<(Venv, TestEnv, Outcomes)> {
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
    // Like dist, a failure here is reported with the suites (the browser test then fails too).
    phase("chromium for the replay's browser test (apt-get install when missing)");
    let chromium = browser_test::ensure_chromium();
    phase("3D replay page of a short closed-loop run");
    let page = browser_test::replay_page(ws);
    phase("sweep tools (cosim, disturbances)");
    let sweep_tools = ws.build_sweep_tools()?;
    let env = TestEnv {
        dist: ws.dist_dir(),
        python: venv.python(),
        thirdparty,
        replay_page: page.as_ref().ok().cloned(),
        sweep_tools,
        wheel,
    };
    let outcomes = vec![
        ("dist", dist_outcome),
        ("wheel", wheel_outcome),
        (
            "replay test setup (chromium, page)",
            chromium.and(page.map(drop)),
        ),
    ];
    Ok((venv, env, outcomes))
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
fn report(outcomes: Outcomes) -> Vec<&'static str> {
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
