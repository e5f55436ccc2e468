//! `cargo xtask test`: every test of the project, on a fresh machine, in one command.
//!
//! Phases: the Python venv, `dist` (twice, to check the archives are reproducible), the third-party FMUs (pythonfmu builds of
//! `tests/python/thirdparty/*.py` into `target/thirdparty-fmus/`) and their descriptions rewritten by our
//! reader and writer (`target/thirdparty-fmus/roundtrip/`), `cargo test --workspace` and pytest
//! on `tests/python`. The last two get `ACTS_DIST`, `ACTS_PYTHON` and `ACTS_THIRDPARTY_FMUS` and both run
//! even when the first fails, so one run reports every failure.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::process::{cargo, phase, run};
use crate::python::Venv;
use crate::workspace::Workspace;
use crate::{dist, roundtrip, Result};

/// The paths the tests find the built artifacts by.
struct TestEnv {
    dist: PathBuf,
    python: PathBuf,
    thirdparty: PathBuf,
}

impl TestEnv {
    fn apply(&self, cmd: &mut Command) {
        cmd.env("ACTS_DIST", &self.dist)
            .env("ACTS_PYTHON", &self.python)
            .env("ACTS_THIRDPARTY_FMUS", &self.thirdparty);
    }
}

pub fn test_all(fast: bool) -> Result<()> {
    let started = Instant::now();
    let ws = Workspace::load()?;
    phase("python venv (target/py-venv)");
    let venv = Venv::ensure(&ws, fast)?;
    phase("dist");
    let first = read_all(&dist::dist(&ws)?)?;
    phase("dist again: the archives must be byte-identical");
    let second = read_all(&dist::dist(&ws)?)?;
    if first != second {
        return Err("two dist runs wrote different archives: packaging is not reproducible".into());
    }
    println!("{} archive(s) identical", first.len());
    phase("third-party FMUs (pythonfmu)");
    let thirdparty = ws.target_dir.join("thirdparty-fmus");
    build_thirdparty(&ws.root, &venv, &thirdparty)?;
    phase("third-party descriptions through our reader and writer");
    let rewritten = roundtrip::rewrite_descriptions(&thirdparty)?;
    println!(
        "{} description(s) rewritten into {}",
        rewritten.len(),
        thirdparty.join("roundtrip").display()
    );
    let env = TestEnv {
        dist: ws.dist_dir(),
        python: venv.python(),
        thirdparty,
    };

    phase("cargo test --workspace");
    let mut cargo_test = cargo();
    cargo_test
        .current_dir(&ws.root)
        .args(["test", "--workspace", "--no-fail-fast"]);
    env.apply(&mut cargo_test);
    let cargo_outcome = run(&mut cargo_test);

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
    env.apply(&mut pytest);
    // pytest exits 5 when it collected no tests: a failure here, like every non-zero exit.
    let pytest_outcome = run(&mut pytest);

    phase("summary");
    let mut failed = Vec::new();
    for (name, outcome) in [("cargo test", cargo_outcome), ("pytest", pytest_outcome)] {
        match outcome {
            Ok(()) => println!("{name}: ok"),
            Err(e) => {
                println!("{name}: FAILED: {e}");
                failed.push(name);
            }
        }
    }
    println!("total time {:.0} s", started.elapsed().as_secs_f64());
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!("failed: {}", failed.join(", ")).into())
    }
}

fn read_all(paths: &[PathBuf]) -> Result<Vec<(PathBuf, Vec<u8>)>> {
    paths
        .iter()
        .map(|p| Ok((p.clone(), std::fs::read(p)?)))
        .collect()
}

/// Builds every `tests/python/thirdparty/*.py` slave with pythonfmu into `out`, replacing old builds.
fn build_thirdparty(root: &Path, venv: &Venv, out: &Path) -> Result<()> {
    if out.exists() {
        std::fs::remove_dir_all(out)?;
    }
    std::fs::create_dir_all(out)?;
    let sources = root.join("tests").join("python").join("thirdparty");
    let mut slaves: Vec<PathBuf> = match std::fs::read_dir(&sources) {
        Ok(dir) => dir
            .map(|e| e.map(|e| e.path()))
            .collect::<std::io::Result<Vec<_>>>()?
            .into_iter()
            .filter(|p| p.extension().is_some_and(|x| x == "py"))
            .collect(),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Vec::new(),
        Err(e) => return Err(format!("cannot read {}: {e}", sources.display()).into()),
    };
    slaves.sort();
    for slave in &slaves {
        run(venv
            .script("pythonfmu")
            .arg("build")
            .arg("-f")
            .arg(slave)
            .arg("-d")
            .arg(out))?;
    }
    println!("{} third-party FMU(s) in {}", slaves.len(), out.display());
    Ok(())
}
