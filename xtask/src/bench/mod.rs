//! `cargo xtask bench`: issue 11's benchmark. Every master runs the closed loop of
//! `dist/ClosedLoop/ClosedLoop.ssd` (10 s, h = 2 ms) in its own process: cosim in five
//! configurations, libcosim and two fmpy masters ([`contenders`]), and cosim at the other m of the
//! growth table ([`scaling`]). The rounds interleave every run (each round in another order), so a
//! noisy minute on the shared machine hits every contender; ratios are taken round by round
//! ([`figures`]). Writes `results/bench.json` and the README's blocks ([`readme`]). Not part of
//! `cargo xtask test`: it measures, it does not check behaviour, except that every master must
//! end the run where the reference run ends ([`same_loop`]) and every run at another m must hold
//! the payload at the start ([`scaling::holds_the_start`]). `--only scaling [--m 12,16]` runs the
//! growth table alone (m = 8's reference run and every other m, or those listed), into
//! `results/bench-scaling.json` and the README's growth block.

mod contenders;
mod figures;
mod goals;
mod readme;
mod scaling;
mod stats;

use std::collections::BTreeMap;
use std::path::Path;

use contenders::{Contender, Sample, Tools};

use crate::closed_loop;
use crate::process::phase;
use crate::python::Venv;
use crate::workspace::Workspace;
use crate::{dist, Result};

/// Rounds of every run: 5 keep the rounds near 2 minutes here (load 6 on 2 cores).
const ROUNDS: usize = 5;

/// How far a master's final payload position (m) and cable tensions (N) may be from the reference
/// run's ([`contenders::SIGNALS`]): Jacobi and libcosim step the controller on the plant's previous
/// outputs and differ from Gauss-Seidel by about 1e-7 m and 0.03 N after 10 s.
const SAME_POSITION_M: f64 = 1e-3;
const SAME_TENSION_N: f64 = 0.1;

/// Which part of the benchmark runs.
#[derive(Clone, Debug, PartialEq)]
pub enum Part {
    /// Everything: the m = 8 table and the growth table.
    All,
    /// The growth table only (`--only scaling [--m 12,16]`): m = 8's reference run and each of
    /// these m (each must be one of [`scaling::MEASURED`]; all of them when not given), so that
    /// a new m is measured without building every other.
    Scaling(Vec<usize>),
}

impl Part {
    /// `--only scaling [--m <list>]`, after `bench`.
    pub fn parse(args: &[&str]) -> Result<Part> {
        let chosen = match args {
            [] => return Ok(Part::All),
            ["--only", "scaling"] => scaling::MEASURED.to_vec(),
            ["--only", "scaling", "--m", list] => list
                .split(',')
                .map(|x| x.trim().parse::<usize>())
                .collect::<std::result::Result<Vec<_>, _>>()
                .map_err(|e| format!("--m {list}: {e}"))?,
            _ => return Err("bench takes [--only scaling [--m <m,m,...>]]".into()),
        };
        if let Some(m) = chosen.iter().find(|m| !scaling::MEASURED.contains(m)) {
            let all = scaling::MEASURED;
            return Err(format!("--m: {m} is not one of the growth table's {all:?}").into());
        }
        Ok(Part::Scaling(chosen))
    }
}

pub fn bench(part: Part) -> Result<()> {
    if acts_interface::M != 8 {
        let m = acts_interface::M;
        return Err(format!(
            "issue 11's table is at m = 8: this xtask is built for m = {m} (unset ACTS_QUADROTORS)"
        )
        .into());
    }
    let ws = Workspace::load()?;
    phase("dist");
    dist::dist(&ws)?;
    let cosim = ws.build_cosim()?;
    let venv = Venv::ensure(&ws, true)?;
    let ssd = closed_loop::ssd_path(&ws.dist_dir());
    let runs = all_contenders(&ws, &ssd, &part)?;
    let work = ws.target_dir.join("bench");
    std::fs::create_dir_all(&work)?;
    let tools = Tools {
        cosim: &cosim,
        python: &venv.python(),
        scripts: &ws.root.join("xtask").join("python"),
        work: &work,
    };
    let load_before = load_average();
    let samples = rounds(&runs, &tools)?;
    let machine = figures::Machine {
        cores: std::thread::available_parallelism().map_or(0, usize::from),
        load_before,
        load_after: load_average(),
    };
    if part != Part::All {
        let growth = figures::Growth::new(&runs, &samples)?;
        return write_growth(&ws, &growth, machine);
    }
    let relative = ssd.strip_prefix(&ws.root).unwrap_or(&ssd);
    let system = relative.display().to_string();
    let report = figures::Report::new(&system, &runs, &samples, ROUNDS, machine)?;
    write(&ws, &report)
}

/// Issue 11's table at m = 8 on `ssd` (for [`Part::Scaling`] only its reference run, which the
/// growth table's m = 8 row is), and the loop at every other m of [`scaling::MEASURED`] (built
/// first).
fn all_contenders(ws: &Workspace, ssd: &Path, part: &Part) -> Result<Vec<Contender>> {
    let mut runs = contenders::at_m8(ssd);
    let chosen = match part {
        Part::All => scaling::MEASURED.to_vec(),
        Part::Scaling(chosen) => {
            runs.retain(|k| k.id == contenders::SIGNALS);
            chosen.clone()
        }
    };
    for m in chosen {
        if m == acts_interface::M {
            continue;
        }
        phase(&format!("dist at m = {m} (target/bench-m{m})"));
        let system = scaling::system(ws, m)?;
        scaling::check_m(&system, m)?;
        runs.push(contenders::at_m(m, &system));
    }
    Ok(runs)
}

/// results/bench.json, and the README's blocks regenerated.
fn write(ws: &Workspace, report: &figures::Report) -> Result<()> {
    let json = write_json(ws, "bench.json", report)?;
    let block = readme::render(report);
    let growth = readme::render_growth(
        &report.growth,
        report.stop_time_s,
        report.step_s,
        report.rounds,
        &report.machine,
    );
    edit_readme(ws, |text| {
        readme::splice_growth(&readme::splice(text, &block)?, &growth)
    })?;
    println!("{block}\n{growth}");
    println!("wrote {} and README.md", json.display());
    Ok(())
}

/// results/bench-scaling.json, and the README's growth block regenerated.
fn write_growth(ws: &Workspace, growth: &figures::Growth, machine: figures::Machine) -> Result<()> {
    let report = figures::GrowthReport {
        schema: figures::SCHEMA,
        stop_time_s: contenders::STOP_TIME,
        step_s: closed_loop::STEP,
        rounds: ROUNDS,
        machine,
        growth: growth.clone(),
    };
    let json = write_json(ws, "bench-scaling.json", &report)?;
    let block = readme::render_growth(
        growth,
        report.stop_time_s,
        report.step_s,
        report.rounds,
        &report.machine,
    );
    edit_readme(ws, |text| readme::splice_growth(text, &block))?;
    println!("{block}");
    println!("wrote {} and README.md", json.display());
    Ok(())
}

/// `results/<name>`, pretty JSON.
fn write_json(ws: &Workspace, name: &str, x: &impl serde::Serialize) -> Result<std::path::PathBuf> {
    let results = ws.root.join("results");
    std::fs::create_dir_all(&results)?;
    let json = results.join(name);
    std::fs::write(&json, serde_json::to_string_pretty(x)? + "\n")?;
    Ok(json)
}

/// README.md through `edit`.
fn edit_readme(
    ws: &Workspace,
    edit: impl Fn(&str) -> std::result::Result<String, String>,
) -> Result<()> {
    let path = ws.root.join("README.md");
    let text = std::fs::read_to_string(&path)?;
    std::fs::write(&path, edit(&text)?)?;
    Ok(())
}

/// [`ROUNDS`] rounds of every contender, round r starting at contender r (so no contender always
/// runs first or after the same one); `samples[id][round]`.
fn rounds(runs: &[Contender], tools: &Tools) -> Result<BTreeMap<String, Vec<Sample>>> {
    let mut samples: BTreeMap<String, Vec<Sample>> = BTreeMap::new();
    for round in 0..ROUNDS {
        phase(&format!("round {} of {ROUNDS}", round + 1));
        let mut this_round = BTreeMap::new();
        for k in runs
            .iter()
            .cycle()
            .skip(round % runs.len())
            .take(runs.len())
        {
            let sample = k.run(tools)?;
            println!(
                "{:<24} {:>8.3} s wall  {:>6.1}x real time",
                k.id,
                sample.wall_s,
                contenders::STOP_TIME / sample.wall_s
            );
            this_round.insert(k.id.clone(), sample);
        }
        same_loop(runs, &this_round)?;
        for k in runs.iter().filter(|k| k.m != 8) {
            if let Some(s) = this_round.get(&k.id) {
                scaling::holds_the_start(&k.id, k.m, &s.final_values)?;
            }
        }
        for (id, s) in this_round {
            samples.entry(id).or_default().push(s);
        }
    }
    Ok(samples)
}

/// The 1-minute load average of /proc/loadavg (Linux), if there is one.
fn load_average() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/loadavg").ok()?;
    text.split_whitespace().next()?.parse().ok()
}

/// Fails unless every run at m = 8 that recorded the signals ended where the reference run
/// ([`contenders::SIGNALS`]) ended: a master that simulated another loop is not a contender.
fn same_loop(runs: &[Contender], round: &BTreeMap<String, Sample>) -> Result<()> {
    let reference = round
        .get(contenders::SIGNALS)
        .ok_or("no reference run this round")?;
    let at_m8 = runs.iter().filter(|k| k.m == 8);
    for (id, s) in at_m8.filter_map(|k| Some((&k.id, round.get(&k.id)?))) {
        for (name, x) in &s.final_values {
            let Some(r) = reference.final_values.get(name) else {
                continue;
            };
            let bound = if name.contains("tension") {
                SAME_TENSION_N
            } else {
                SAME_POSITION_M
            };
            if (x - r).abs() > bound || x.is_nan() {
                return Err(format!(
                    "{id} ends with {name} = {x}, the reference run with {r}: not the same loop"
                )
                .into());
            }
        }
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn the_parts_of_the_command_line() {
        assert_eq!(Part::parse(&[]).unwrap(), Part::All);
        let all = Part::Scaling(scaling::MEASURED.to_vec());
        assert_eq!(Part::parse(&["--only", "scaling"]).unwrap(), all);
        let some = Part::parse(&["--only", "scaling", "--m", "8,16"]).unwrap();
        assert_eq!(some, Part::Scaling(vec![8, 16]));
        assert!(Part::parse(&["--only", "scaling", "--m", "4"]).is_err());
        assert!(Part::parse(&["--only", "scaling", "--m", "x"]).is_err());
        assert!(Part::parse(&["--only", "m8"]).is_err());
    }
}
