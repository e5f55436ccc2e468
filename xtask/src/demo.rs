//! `cargo xtask demo`: the project's main job for now. Packages every FMU, then simulates each for
//! 10 s with fmpy and with libcosimpy (through the project venv), writing `results/<model>_<tool>.csv`.

use crate::process::{phase, run};
use crate::python::Venv;
use crate::workspace::Workspace;
use crate::{dist, Result};

/// Simulated time of the demo, s.
const STOP_TIME: &str = "10";

pub fn demo() -> Result<()> {
    let ws = Workspace::load()?;
    phase("dist");
    let fmus = dist::dist(&ws)?;
    phase("python venv (target/py-venv)");
    let venv = Venv::ensure(&ws, true)?;
    phase("simulate with fmpy and libcosimpy");
    let results = ws.root.join("results");
    let script = ws.root.join("tests").join("python").join("simulate.py");
    run(venv
        .command()
        .arg(script)
        .args(["--stop", STOP_TIME, "--out"])
        .arg(results)
        .args(fmus))
}
