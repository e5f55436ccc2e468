//! `cargo xtask montecarlo`: the paper's Monte Carlo of D3/D4 (Section 5.2; issue 14): the closed
//! loop of `dist/ClosedLoop/ClosedLoop.ssd` under D3 and D4 only (5 s hover, D3 15 s, 5 s, D4
//! 15 s, 5 s: 45 s) for 200 seeds of the sinusoids' frequencies and phases, as a sweep on a Dask
//! LocalCluster (`python -m sweeps run sweeps/specs/montecarlo-d3d4.json`). Writes
//! `results/montecarlo-d3d4/runs.csv` (one row per seed), `summary.json` (with the distribution's
//! statistics) and `distribution.svg` (histograms of the per-run figures), and prints the
//! statistics. Not part of `demo`: it takes longer than the demo's budget on this machine
//! (README, "Sweeps on Dask").
use crate::process::{phase, run};
use crate::python::Venv;
use crate::workspace::Workspace;
use crate::{dist, Result};

pub fn montecarlo() -> Result<()> {
    let ws = Workspace::load()?;
    phase("dist");
    dist::dist(&ws)?;
    phase("sweep tools (cosim, disturbances)");
    let (cosim, disturbances) = ws.build_sweep_tools()?;
    phase("python venv (target/py-venv)");
    let venv = Venv::ensure(&ws, true)?;
    phase("Monte Carlo of D3/D4 over 200 seeds (sweeps on a Dask LocalCluster)");
    let spec = ws
        .root
        .join("sweeps")
        .join("specs")
        .join("montecarlo-d3d4.json");
    let out = ws.root.join("results").join("montecarlo-d3d4");
    run(venv
        .command()
        .current_dir(&ws.root)
        .args(["-m", "sweeps", "run", "--quiet", "--out"])
        .arg(&out)
        .arg("--cosim")
        .arg(&cosim)
        .arg("--disturbances")
        .arg(&disturbances)
        .arg(&spec))
}
