//! `cargo xtask demo`: the project's main job. Packages every FMU (and the closed loop's SSP system),
//! runs the closed loop of SharedController.fmu and CablePlant.fmu through our master (`cosim`,
//! Gauss-Seidel, h = 2 ms) with each operator's script of [`SCRIPTS`]: `operator-scripts/translate-and-yaw.csv`
//! (20 s: `results/closed-loop.csv`, `results/closed-loop-summary.json`, the figure
//! `results/closed-loop.svg`) and `operator-scripts/narrow-passage.csv` (74 s, the paper's translation task:
//! `results/narrow-passage.*`), printing the figures; runs the same system under the paper's
//! disturbances D1-D4 (`results/disturbances.csv`, `results/disturbances.svg`); then simulates each FMU
//! alone for 10 s with fmpy and with libcosimpy (`results/<model>_<tool>.csv`).
use std::path::Path;
use std::process::Command;

use acts_interface::M;

use serde::Serialize;

use crate::closed_loop::{self, CONTROLLER, PLANT};
use crate::disturbance_run;
use crate::loop_plot::{self, Coordinate, ROTATION, TRANSLATION};
use crate::loop_summary::{self, Table};
use crate::person_loop::{self, DEVICE, OPERATOR, PASSIVITY};
use crate::process::{phase, run};
use crate::python::Venv;
use crate::workspace::Workspace;
use crate::{dist, replay, Result};
use crate::{paper_figures, shared_figures};

/// Simulated time of the single-FMU runs, s.
const STOP_TIME: &str = "10";
/// Who operates a run of the closed loop.
#[derive(Clone, Copy)]
enum Operator {
    /// An input table (relative to the workspace root) through `ClosedLoop.ssd`.
    Script(&'static str),
    /// Operator.fmu on HapticDevice.fmu through `PersonInTheLoop.ssd`, flying the world's task.
    Model,
}

/// One run of the closed loop.
struct Scripted {
    operator: Operator,
    /// results/<name>.csv, -summary.json, .svg.
    name: &'static str,
    stop_time: f64,
    /// The world both FMUs read instead of the system's `default.json`.
    world: Option<&'static str>,
    /// What the figure shows against the reference, besides the tensions.
    coordinates: [Coordinate; 3],
    /// The paper's figures of the experiment, `results/<name>-figures.svg`, if it is one.
    paper_layout: Option<paper_figures::Layout>,
}

/// The scripted translation and yaw, the paper's translation task through the narrow passage of
/// the default world to its goal (Section 5.1.1), and its rotation task among four columns
/// (Section 5.1.2).
const SCRIPTS: [Scripted; 4] = [
    Scripted {
        operator: Operator::Script("operator-scripts/translate-and-yaw.csv"),
        name: "closed-loop",
        stop_time: 20.0,
        world: None,
        coordinates: TRANSLATION,
        paper_layout: None,
    },
    Scripted {
        operator: Operator::Model,
        name: "narrow-passage",
        stop_time: 100.0,
        world: None,
        coordinates: TRANSLATION,
        paper_layout: Some(paper_figures::Layout::Translation),
    },
    Scripted {
        operator: Operator::Script("operator-scripts/narrow-passage.csv"),
        name: "narrow-passage-scripted",
        stop_time: 95.0,
        world: None,
        coordinates: TRANSLATION,
        paper_layout: None,
    },
    Scripted {
        operator: Operator::Model,
        name: "rotation-among-columns",
        stop_time: 40.0,
        world: Some("columns.json"),
        coordinates: ROTATION,
        paper_layout: Some(paper_figures::Layout::Rotation),
    },
];

pub fn demo() -> Result<()> {
    let ws = Workspace::load()?;
    phase("dist");
    let fmus = dist::dist(&ws)?;
    let results = ws.root.join("results");
    std::fs::create_dir_all(&results)?;
    for run in &SCRIPTS {
        phase(&match run.operator {
            Operator::Script(script) => {
                format!("closed loop: SharedController + CablePlant through cosim, {script}")
            }
            Operator::Model => format!(
                "person in the loop: Operator + HapticDevice + SharedController + CablePlant through cosim, {}",
                run.world.unwrap_or(closed_loop::WORLD)
            ),
        });
        closed_loop_run(&ws, &results, run)?;
    }
    phase("closed loop under the paper's disturbances D1-D4 (Section 5.2)");
    disturbance_run::run(&ws, &results)?;
    phase("python venv (target/py-venv)");
    let venv = Venv::ensure(&ws, true)?;
    phase("simulate each FMU alone with fmpy and libcosimpy");
    let script = ws.root.join("tests").join("python").join("simulate.py");
    run(venv
        .command()
        .arg(script)
        .args(["--stop", STOP_TIME, "--out"])
        .arg(results)
        .args(fmus))
}

/// The columns of `results/closed-loop.csv`: what the summary needs and what a plot wants.
fn recorded() -> Vec<String> {
    let mut v = Vec::new();
    for k in 1..=3 {
        for what in ["p", "rpy", "v"] {
            v.push(format!("{PLANT}.truth.payload.{what}[{k}]"));
            v.push(format!("{CONTROLLER}.ref.{what}[{k}]"));
        }
    }
    for i in 1..=M {
        for what in ["tension", "tension_peak"] {
            v.push(format!("{PLANT}.cable[{i}].{what}"));
        }
        v.push(format!("{CONTROLLER}.cable[{i}].t_ref"));
        v.push(format!("{CONTROLLER}.quad[{i}].thrust"));
    }
    v.push(format!("{PLANT}.contacts"));
    v.push(format!("{PLANT}.clearance.min"));
    v.push(format!("{CONTROLLER}.tension.status"));
    v.push(format!("{CONTROLLER}.dib.ratio_trn"));
    v.push(format!("{CONTROLLER}.dib.ratio_rot"));
    v.push(format!("{CONTROLLER}.dib.blocked_trn"));
    v.push(format!("{CONTROLLER}.dib.blocked_rot"));
    for k in 1..=3 {
        v.push(format!("{CONTROLLER}.obs.p_dot[{k}]"));
        v.push(format!("{CONTROLLER}.haptic.tau[{k}]"));
    }
    v.push(format!("{CONTROLLER}.cable[1].eta_ref"));
    replay::add_columns(&mut v, M);
    v
}

/// What a run with the modelled person records besides [`recorded`]: the person's command, the
/// force on the stylus, the buttons.
fn recorded_person() -> Vec<String> {
    let mut v = recorded();
    for k in 1..=3 {
        v.push(format!("{DEVICE}.tau_rendered[{k}]"));
        v.push(format!("{DEVICE}.hmn.v[{k}]"));
        v.push(format!("{DEVICE}.hmn.rpy_rate[{k}]"));
        v.push(format!("{OPERATOR}.hand.f[{k}]"));
    }
    for what in ["hmn.eta_rate", "mode"] {
        v.push(format!("{DEVICE}.{what}"));
    }
    for what in ["phase", "opposition", "leg", "goal_reached"] {
        v.push(format!("{OPERATOR}.{what}"));
    }
    for what in ["energy", "energy_out", "energy_in", "modulated"] {
        v.push(format!("{PASSIVITY}.passivity.{what}"));
    }
    // The paper's figures (paper_figures): the formation's angles, the shaped velocities.
    for i in 1..=M {
        for what in ["eta_des", "alpha_ref", "alpha_des"] {
            v.push(format!("{CONTROLLER}.cable[{i}].{what}"));
        }
        if i > 1 {
            v.push(format!("{CONTROLLER}.cable[{i}].eta_ref"));
        }
    }
    for k in 1..=3 {
        v.push(format!("{CONTROLLER}.ref.omega[{k}]"));
    }
    v
}

/// A run's summary file: the loop's figures and the shared-control experiment's.
#[derive(Serialize)]
struct RunSummary<'a> {
    #[serde(flatten)]
    summary: &'a loop_summary::Summary,
    #[serde(flatten)]
    shared: &'a shared_figures::SharedFigures,
}

/// Builds `cosim`, runs the system with the operator's script, writes results/<name>.csv, its
/// summary and figure, and prints the summary.
fn closed_loop_run(ws: &Workspace, results: &Path, scripted: &Scripted) -> Result<()> {
    let Scripted {
        operator,
        name,
        stop_time,
        world,
        coordinates,
        paper_layout,
    } = *scripted;
    // Both FMUs must read the same world (docs/interface.md, "World and start"): given once, for
    // every component that has the parameter ("*").
    let world_sets: Vec<String> = world
        .iter()
        .flat_map(|s| ["--set".to_string(), format!("*.world={s}")])
        .collect();
    let cosim = ws.build_cosim()?;
    let csv = results.join(format!("{name}.csv"));
    let run_json = ws.target_dir.join(format!("{name}-run.json"));
    let mut command = Command::new(&cosim);
    command.arg("run");
    let (script, who) = match operator {
        Operator::Script(script_name) => {
            let script = ws.root.join(script_name);
            command
                .arg(closed_loop::ssd_path(&ws.dist_dir()))
                .arg("--input")
                .arg(&script);
            (Table::read(&script)?, script_name.to_string())
        }
        Operator::Model => {
            command.arg(person_loop::ssd_path(&ws.dist_dir()));
            (
                Table::empty(),
                "the modelled person (Operator.fmu)".to_string(),
            )
        }
    };
    let columns = match operator {
        Operator::Script(_) => recorded(),
        Operator::Model => recorded_person(),
    };
    run(command
        .args(["--algorithm", "gauss-seidel", "--stop-time"])
        .arg(stop_time.to_string())
        .args(&world_sets)
        .arg("--output")
        .arg(&csv)
        .arg("--summary")
        .arg(&run_json)
        .arg("--output-variables")
        .arg(columns.join(",")))?;
    let figures = loop_summary::run_figures(&run_json)?;
    let table = Table::read(&csv)?;
    let world = replay::load_world(ws, world.unwrap_or(closed_loop::WORLD))?;
    replay::write(
        ws,
        &table,
        &world,
        name,
        &results.join(format!("{name}.html")),
    )?;
    let task = world.task;
    let mut summary = loop_summary::summarize(&table, &script, M, figures)?;
    if let (Operator::Model, Some(goal)) = (operator, task.as_ref().and_then(|t| t.goal.position)) {
        summary.set_commanded_final_position(goal);
    }
    if let (Operator::Model, Some([.., psi])) = (operator, task.as_ref().and_then(|t| t.goal.rpy)) {
        summary.set_commanded_final_yaw(psi);
    }
    let kind = match operator {
        Operator::Script(_) => "script",
        Operator::Model => "model",
    };
    let shared = shared_figures::figures(&table, kind, task.as_ref())?;
    let out = results.join(format!("{name}-summary.json"));
    std::fs::write(
        &out,
        serde_json::to_string_pretty(&RunSummary {
            summary: &summary,
            shared: &shared,
        })?,
    )?;
    let figure = results.join(format!("{name}.svg"));
    loop_plot::plot(&table, M, coordinates, &figure)?;
    if let Some(layout) = paper_layout {
        let paper = results.join(format!("{name}-figures.svg"));
        paper_figures::plot(&table, M, layout, &paper)?;
        println!("wrote {} (the paper's layout)", paper.display());
    }
    println!("closed loop, operated by {who}:");
    for (what, value) in loop_summary::report(&summary)
        .into_iter()
        .chain(shared_figures::report(&shared))
    {
        println!("  {what:<32} {value}");
    }
    println!(
        "wrote {}, {} and {}",
        csv.display(),
        out.display(),
        figure.display()
    );
    // Eq. 22's bounds hold in every run the person flies as the paper's experiments tell it
    // (tests/tests/{closed_loop,narrow_passage,rotation_task}.rs check the same runs).
    let bounded = ["closed-loop", "narrow-passage", "rotation-among-columns"];
    if bounded.contains(&name) && !summary.tensions_within_0_1_and_10_n {
        return Err(format!("a cable tension left [0.1, 10] N in {name}").into());
    }
    Ok(())
}
