//! What the benchmark runs: every master on the same SSD, each run a separate process, and what one
//! run measured.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use acts_interface::signals;
use serde::Deserialize;

use crate::closed_loop::{self, PLANT};
use crate::loop_summary::{self, Table};
use crate::process::describe;
use crate::Result;

/// Simulated time of every run (s), at the SSD's step [`closed_loop::STEP`].
pub const STOP_TIME: f64 = 10.0;

/// The signals every light run records (issue 11's "11 signals" at m = 8): payload position p[1..3]
/// (m, F_W) and every cable tension (N), as `plant.<variable>`.
pub fn signals_of(m: usize) -> Vec<String> {
    let p = (0..3).map(signals::payload_position);
    let t = (0..m).map(signals::cable_tension);
    p.chain(t).map(|v| format!("{PLANT}.{v}")).collect()
}

/// How one contender is started.
#[derive(Clone, Debug)]
pub enum Master {
    /// `cosim run <ssd> <args>`, writing the CSV of `recording`; its `--summary` gives the wall and
    /// per-FMU busy times.
    Cosim {
        args: Vec<String>,
        recording: Recording,
    },
    /// A script of `xtask/python/` run by the pinned venv's python, printing a [`ScriptRun`].
    Python {
        script: &'static str,
        args: Vec<String>,
    },
}

/// What a cosim run writes to its result CSV.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Recording {
    /// Every output (cosim's default).
    Every,
    /// [`signals_of`] only.
    Signals,
    /// No CSV at all.
    Nothing,
}

/// One configuration of one master at one m.
#[derive(Clone, Debug)]
pub struct Contender {
    /// Key in results/bench.json.
    pub id: String,
    /// What the README row says.
    pub label: String,
    /// Quadrotors of the build it runs.
    pub m: usize,
    pub ssd: PathBuf,
    pub master: Master,
}

/// What one run measured.
#[derive(Clone, Debug, Default)]
pub struct Sample {
    /// The master's own wall time from initialization to the last step (s).
    pub wall_s: f64,
    /// Busy time per step of each FMU (us), where the master reports it (cosim).
    pub fmu_step_us: Vec<(String, f64)>,
    /// The recorded [`signals_of`] at the stop time: the check that every master ran the same loop.
    pub final_values: BTreeMap<String, f64>,
}

/// The JSON line of xtask/python/bench_*.py.
#[derive(Deserialize)]
struct ScriptRun {
    wall_seconds: f64,
    steps: u64,
    #[serde(rename = "final")]
    final_values: BTreeMap<String, f64>,
}

/// The programs the contenders run.
pub struct Tools<'a> {
    pub cosim: &'a Path,
    pub python: &'a Path,
    pub scripts: &'a Path,
    /// Where the runs write their CSVs and summaries (overwritten each round).
    pub work: &'a Path,
}

impl Contender {
    /// Runs once; fails when the master fails or does not finish the whole run.
    pub fn run(&self, tools: &Tools) -> Result<Sample> {
        match &self.master {
            Master::Cosim { args, recording } => self.run_cosim(tools, args, *recording),
            Master::Python { script, args } => self.run_script(tools, script, args),
        }
    }

    fn run_cosim(&self, tools: &Tools, args: &[String], recording: Recording) -> Result<Sample> {
        let summary = tools.work.join(format!("{}-summary.json", self.id));
        let csv = tools.work.join(format!("{}.csv", self.id));
        let mut cmd = Command::new(tools.cosim);
        cmd.arg("run")
            .arg(&self.ssd)
            .args(["--quiet", "--stop-time"])
            .arg(STOP_TIME.to_string())
            .arg("--summary")
            .arg(&summary)
            .args(args);
        let signals = signals_of(self.m);
        if recording != Recording::Nothing {
            cmd.arg("--output").arg(&csv);
        }
        if recording == Recording::Signals {
            cmd.arg("--output-variables").arg(signals.join(","));
        }
        output_of(&mut cmd)?;
        let figures = loop_summary::run_figures(&summary)?;
        let mut final_values = BTreeMap::new();
        if recording != Recording::Nothing {
            let table = Table::read(&csv)?;
            for name in &signals {
                if let Some(&x) = table.col(name)?.last() {
                    final_values.insert(name.clone(), x);
                }
            }
        }
        Ok(Sample {
            wall_s: figures.wall_seconds,
            fmu_step_us: figures.fmu_us_per_step,
            final_values,
        })
    }

    fn run_script(&self, tools: &Tools, script: &str, args: &[String]) -> Result<Sample> {
        let mut cmd = Command::new(tools.python);
        cmd.arg(tools.scripts.join(script))
            .arg(&self.ssd)
            .arg("--stop-time")
            .arg(STOP_TIME.to_string())
            .arg("--step")
            .arg(closed_loop::STEP.to_string())
            .arg("--record")
            .arg(signals_of(self.m).join(","))
            .args(args);
        let out = output_of(&mut cmd)?;
        let line = out.lines().last().unwrap_or_default();
        let run: ScriptRun = serde_json::from_str(line)
            .map_err(|e| format!("{}: not a run summary ({e}): {line}", describe(&cmd)))?;
        let wanted = (STOP_TIME / closed_loop::STEP).round() as u64;
        if run.steps != wanted {
            return Err(format!("{}: {} steps, not {wanted}", self.id, run.steps).into());
        }
        Ok(Sample {
            wall_s: run.wall_seconds,
            fmu_step_us: Vec::new(),
            final_values: run.final_values,
        })
    }
}

/// Runs `cmd` with stdout captured; fails with its stderr when it exits non-zero.
fn output_of(cmd: &mut Command) -> Result<String> {
    let out = cmd
        .output()
        .map_err(|e| format!("cannot start {}: {e}", describe(cmd)))?;
    if !out.status.success() {
        let stderr = String::from_utf8_lossy(&out.stderr);
        return Err(format!("{} failed ({}):\n{stderr}", describe(cmd), out.status).into());
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Issue 11's table at m = 8 on `ssd`, plus cosim's candidates for its best configuration.
pub fn at_m8(ssd: &Path) -> Vec<Contender> {
    let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let cosim = |id: &str, label: &str, extra: &[&str], recording| Contender {
        id: id.to_string(),
        label: label.to_string(),
        m: 8,
        ssd: ssd.to_path_buf(),
        master: Master::Cosim {
            args: args(extra),
            recording,
        },
    };
    let gs = ["--algorithm", "gauss-seidel"];
    let script = |id: &str, label: &str, script: &'static str, extra: &[&str]| Contender {
        id: id.to_string(),
        label: label.to_string(),
        m: 8,
        ssd: ssd.to_path_buf(),
        master: Master::Python {
            script,
            args: args(extra),
        },
    };
    vec![
        cosim(
            DEFAULTS,
            "cosim, every output recorded (Gauss-Seidel)",
            &gs,
            Recording::Every,
        ),
        cosim(
            SIGNALS,
            "cosim, the 11 signals (Gauss-Seidel)",
            &gs,
            Recording::Signals,
        ),
        cosim(
            JACOBI,
            "cosim, the 11 signals, Jacobi",
            &[],
            Recording::Signals,
        ),
        cosim(
            JACOBI_PARALLEL,
            "cosim, the 11 signals, Jacobi `--parallel`",
            &["--parallel"],
            Recording::Signals,
        ),
        cosim(
            NOTHING,
            "cosim, nothing recorded (Gauss-Seidel)",
            &gs,
            Recording::Nothing,
        ),
        script(
            LIBCOSIM,
            "libcosim (libcosimpy), the 11 signals observed",
            "bench_libcosim.py",
            &[],
        ),
        script(
            FMPY,
            "fmpy master (getReal/setReal per link), the 11 signals",
            "bench_fmpy.py",
            &[],
        ),
        script(
            FMPY_RAW,
            "fmpy master (raw fmi2GetReal/fmi2SetReal on prebuilt buffers), the 11 signals",
            "bench_fmpy.py",
            &["--calls", "raw"],
        ),
    ]
}

/// The loop at another m: Gauss-Seidel, recording payload position and the m tensions (as
/// [`SIGNALS`] does at m = 8).
pub fn at_m(m: usize, ssd: &Path) -> Contender {
    let id = format!("cosim-m{m}");
    Contender {
        label: format!("cosim, p and {m} tensions (Gauss-Seidel), m = {m}"),
        m,
        ssd: ssd.to_path_buf(),
        master: Master::Cosim {
            args: vec!["--algorithm".into(), "gauss-seidel".into()],
            recording: Recording::Signals,
        },
        id,
    }
}

/// Ids the report refers to.
pub const DEFAULTS: &str = "cosim-defaults";
pub const SIGNALS: &str = "cosim-signals";
pub const NOTHING: &str = "cosim-nothing";
pub const JACOBI: &str = "cosim-jacobi";
pub const JACOBI_PARALLEL: &str = "cosim-jacobi-parallel";
pub const LIBCOSIM: &str = "libcosim";
pub const FMPY: &str = "fmpy";
pub const FMPY_RAW: &str = "fmpy-raw";
/// cosim's candidates for its best configuration: those recording the same signals as libcosim.
pub const BEST_CANDIDATES: [&str; 3] = [SIGNALS, JACOBI, JACOBI_PARALLEL];
