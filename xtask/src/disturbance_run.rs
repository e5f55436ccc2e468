//! The paper's disturbance test (Section 5.2) in `cargo xtask demo`: the closed loop hovers
//! without operator commands while the plant's disturbance inputs follow the table of `cargo xtask
//! dist` (D1-D4, `acts_interface::disturbances`), once with each cable model of the plant
//! (`plant.cable.model` 0: rigid rapier ropes, as the system binds it; 1: elastic cables, set with
//! `--set`). Writes per model `results/disturbances[-elastic].csv` and `.svg`, and for both
//! `results/disturbances-summary.json`: per sequence the payload's largest displacement and
//! roll/pitch, the quadrotors' largest tilt (and the nominal hover tilt), the slack fraction, the
//! tension range and in-step peaks, the largest stretch, and the recovery at the end of the pause
//! that follows it. Prints the table of the README's "The paper's disturbance test".
use std::path::Path;
use std::process::Command;

use acts_interface::disturbances::{self, Schedule};
use acts_interface::{signals, M};
use serde::Serialize;

use crate::closed_loop::{self, CONTROLLER, PLANT};
use crate::loop_plot;
use crate::loop_summary::{self, Disturbed, Table};
use crate::process;
use crate::shared_figures::{self, SharedFigures};
use crate::workspace::Workspace;
use crate::{replay, Result};

/// One cable model of the plant, and where its run goes.
struct CableRun {
    /// "rigid" or "elastic" (the summary's key and the figure's label).
    name: &'static str,
    /// results/<file>.csv and .svg.
    file: &'static str,
    /// The plant's `cable.model`; `None`: as the system binds it (the FMU's default, rigid).
    cable_model: Option<i32>,
}

const RUNS: [CableRun; 2] = [
    CableRun {
        name: "rigid",
        file: "disturbances",
        cable_model: None,
    },
    CableRun {
        name: "elastic",
        file: "disturbances-elastic",
        cable_model: Some(1),
    },
];

/// `results/disturbances-summary.json`.
#[derive(Serialize)]
struct Summary {
    stop_time_s: f64,
    /// The hover pose the displacements are measured from is the one at this time.
    hover_time_s: f64,
    /// The schedule's sequences: name, start and end (s).
    sequences: Vec<(String, f64, f64)>,
    /// The paper's figures (Sec. 5.2, Figs. 19-20) to compare with.
    paper: Paper,
    models: Vec<ModelSummary>,
}

#[derive(Serialize)]
struct Paper {
    quadrotor_tilt_nominal_deg: f64,
    quadrotor_tilt_max_deg: f64,
    cables: &'static str,
}

#[derive(Serialize)]
struct ModelSummary {
    model: &'static str,
    csv: String,
    /// The quadrotors' largest tilt from vertical in the hover before D1 (deg).
    quadrotor_tilt_nominal_deg: f64,
    /// Over the hover before D1.
    hover: Disturbed,
    sequences: Vec<SequenceSummary>,
    contacts: f64,
    real_time_factor: f64,
    /// The experiments' common figures (operator, DIB intervals, attitude, feedback force).
    #[serde(flatten)]
    shared: SharedFigures,
}

#[derive(Serialize)]
struct SequenceSummary {
    name: &'static str,
    start_s: f64,
    end_s: f64,
    during: Disturbed,
    /// The pause after the sequence, to the next one's start (or the run's end): its
    /// `end_position_error` and `end_attitude_error` are the recovery.
    after: Disturbed,
}

/// The columns of `results/disturbances*.csv`.
fn recorded() -> Vec<String> {
    let mut v = Vec::new();
    for k in 1..=3 {
        for what in ["p", "rpy"] {
            v.push(format!("{PLANT}.truth.payload.{what}[{k}]"));
        }
        v.push(format!("{PLANT}.{}", signals::payload_disturbance(k - 1)));
    }
    for i in 1..=M {
        for what in ["tension", "tension_peak", "stretch"] {
            v.push(format!("{PLANT}.cable[{i}].{what}"));
        }
        for k in 1..=4 {
            v.push(format!("{PLANT}.truth.quad[{i}].q[{k}]"));
        }
    }
    v.push(format!("{PLANT}.contacts"));
    // The experiments' common figures (shared_figures).
    for k in 1..=3 {
        v.push(format!("{CONTROLLER}.ref.rpy[{k}]"));
        v.push(format!("{CONTROLLER}.haptic.tau[{k}]"));
    }
    for what in ["blocked_trn", "blocked_rot"] {
        v.push(format!("{CONTROLLER}.dib.{what}"));
    }
    replay::add_columns(&mut v, M);
    v
}

/// Runs the system under D1-D4 with each cable model, writes the tables, figures and the summary,
/// and prints the comparison.
pub fn run(ws: &Workspace, results: &Path) -> Result<()> {
    let cosim = ws.build_cosim()?;
    let schedule = Schedule::paper(M, disturbances::SEED);
    let sequences = schedule.sequences();
    let spans: Vec<(f64, f64)> = sequences.iter().map(|s| (s.start, s.end)).collect();
    let t_hover = spans.first().map_or(0.0, |s| s.0);
    let mut models = Vec::new();
    for cable_run in &RUNS {
        let csv = results.join(format!("{}.csv", cable_run.file));
        let run_json = ws.target_dir.join(format!("{}-run.json", cable_run.file));
        let sets: Vec<String> = cable_run
            .cable_model
            .iter()
            .flat_map(|x| ["--set".to_string(), format!("{PLANT}.cable.model={x}")])
            .collect();
        process::run(
            Command::new(&cosim)
                .arg("run")
                .arg(closed_loop::ssd_path(&ws.dist_dir()))
                .args(["--algorithm", "gauss-seidel", "--stop-time"])
                .arg(schedule.stop_time().to_string())
                .args(&sets)
                .arg("--input")
                .arg(closed_loop::disturbances_path(&ws.dist_dir()))
                .arg("--output")
                .arg(&csv)
                .arg("--summary")
                .arg(&run_json)
                .arg("--output-variables")
                .arg(recorded().join(",")),
        )?;
        let figures = loop_summary::run_figures(&run_json)?;
        let table = Table::read(&csv)?;
        let world = replay::load_world(ws, closed_loop::WORLD)?;
        let page = results.join(format!("{}.html", cable_run.file));
        replay::write(ws, &table, &world, cable_run.file, &page)?;
        let figure = results.join(format!("{}.svg", cable_run.file));
        loop_plot::plot_disturbances(&table, M, &spans, t_hover, cable_run.name, &figure)?;
        // From the first step on: at t = 0 the plant has measured no tension yet.
        let hover = loop_summary::disturbed(&table, M, t_hover, closed_loop::STEP, t_hover)?;
        let mut per_sequence = Vec::new();
        for (n, s) in sequences.iter().enumerate() {
            let quiet_end = sequences
                .get(n + 1)
                .map_or(schedule.stop_time() + 1e-9, |x| x.start);
            per_sequence.push(SequenceSummary {
                name: s.name,
                start_s: s.start,
                end_s: s.end,
                during: loop_summary::disturbed(&table, M, t_hover, s.start, s.end)?,
                after: loop_summary::disturbed(&table, M, t_hover, s.end, quiet_end)?,
            });
        }
        let t = table.col("time")?;
        let j_hover = t.iter().rposition(|x| *x <= t_hover).unwrap_or(0);
        models.push(ModelSummary {
            model: cable_run.name,
            csv: csv.display().to_string(),
            quadrotor_tilt_nominal_deg: loop_summary::quad_tilt_at(&table, M, j_hover),
            hover,
            sequences: per_sequence,
            contacts: table
                .col(&format!("{PLANT}.contacts"))?
                .last()
                .copied()
                .unwrap_or(f64::NAN),
            real_time_factor: figures.real_time_factor,
            // The operator's table commands nothing: the forces are the plant's inputs; no goal.
            shared: shared_figures::figures(&table, "script", None)?,
        });
        println!("wrote {} and {}", csv.display(), figure.display());
    }
    let summary = Summary {
        stop_time_s: schedule.stop_time(),
        hover_time_s: t_hover,
        sequences: sequences
            .iter()
            .map(|s| (s.name.to_string(), s.start, s.end))
            .collect(),
        paper: Paper {
            quadrotor_tilt_nominal_deg: 15.0,
            quadrotor_tilt_max_deg: 35.0,
            cables: "ideal (SimScape), never slack",
        },
        models,
    };
    let out = results.join("disturbances-summary.json");
    std::fs::write(&out, serde_json::to_string_pretty(&summary)?)?;
    report(&summary);
    println!("wrote {}", out.display());
    Ok(())
}

/// The comparison table, one row per sequence and model.
fn report(s: &Summary) {
    println!(
        "disturbances D1-D4 (paper Section 5.2), displacement from the hover pose at {} s; \
         recovery at the end of the pause after each sequence:",
        s.hover_time_s
    );
    println!(
        "  {:<3} {:<7} {:>8} {:>14} {:>17} {:>6} {:>17} {:>17} {:>18}",
        "",
        "cables",
        "displ.",
        "roll/pitch",
        "MAV tilt",
        "slack",
        "tension mean",
        "peak during/pause",
        "recovery"
    );
    for m in &s.models {
        for q in &m.sequences {
            let w = &q.during;
            println!(
                "  {:<3} {:<7} {:>6.3} m {:>5.3}/{:>5.3} rad {:>5.1} deg (nom {:>4.1}) {:>5.0}% {:>5.2}-{:>5.2} N {:>6.1}/{:>5.1} N {:>8.1} mm, {:>5.3} rad",
                q.name,
                m.model,
                w.displacement,
                w.roll,
                w.pitch,
                w.quad_tilt_deg,
                m.quadrotor_tilt_nominal_deg,
                100.0 * w.slack_fraction,
                w.tension_min,
                w.tension_max,
                w.peak,
                q.after.peak,
                1e3 * q.after.end_position_error,
                q.after.end_attitude_error
            );
        }
        let stretch = m
            .sequences
            .iter()
            .map(|q| q.during.stretch_max)
            .fold(f64::NAN, f64::max);
        println!(
            "  {:<3} {:<7} largest stretch {:.3} mm; hover before D1: stretch {:.3} mm, tensions {:.2}-{:.2} N; contacts {}; {:.1}x real time",
            "",
            m.model,
            1e3 * stretch,
            1e3 * m.hover.stretch_max,
            m.hover.tension_min,
            m.hover.tension_max,
            m.contacts,
            m.real_time_factor
        );
    }
}
