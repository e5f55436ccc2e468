//! The 3D replay of a run: `results/<run>.html`, one self-contained page (the viewer of `replay/`,
//! bundled, and the run's data inlined) showing the payload, the quadrotors, the cables coloured by
//! tension, the world's obstacles and goal, the DIB state and the haptic force, with play/pause and a
//! time slider. `cargo xtask demo` writes one per run; `cargo xtask replay RESULT.csv [--world W.json]
//! [--out X.html]` one for any result that recorded the columns of [`add_columns`].
//!
//! The page carries the run decimated to [`FRAME_RATE`] and only the columns the scene needs, rounded
//! to what a screen shows (0.1 mm, 1e-4 of a quaternion, 1 mN), so a 100 s run stays a few MB.

use std::path::{Path, PathBuf};

use acts_interface::geometry::{self, PAYLOAD_SIZE, QUAD_ANCHOR_OFFSET, TENSION_MAX, TENSION_MIN};
use acts_interface::World;
use serde::Serialize;

use crate::closed_loop::{CONTROLLER, PLANT};
use crate::loop_summary::Table;
use crate::replay_bundle;
use crate::workspace::Workspace;
use crate::Result;

/// Frames per second of the page (the runs record every 2 ms step).
pub const FRAME_RATE: f64 = 50.0;
/// CablePlant's hull of a quadrotor (its defaults, fmu-plant/src/config.rs), m: drawn, not simulated.
const QUAD_RADIUS: f64 = 0.15;
const QUAD_HALF_HEIGHT: f64 = 0.03;
/// The top of the tension colour scale, N: above Eq. 22's t_max so that the bound shows on it.
const TENSION_SCALE: f64 = 12.0;
/// The controller's DIB outputs a replay shows: Eq. 33-34's ratios and the blocked flags.
const DIB: [&str; 4] = ["blocked_trn", "blocked_rot", "ratio_trn", "ratio_rot"];

/// Adds to `columns` the outputs a replay shows that are not in it yet: the plant's payload and
/// quadrotor poses (noise-free `truth.`) and cable tensions for m quadrotors, the controller's DIB
/// state and haptic force.
pub fn add_columns(columns: &mut Vec<String>, m: usize) {
    let mut wanted: Vec<String> = (1..=3)
        .map(|k| format!("{PLANT}.truth.payload.p[{k}]"))
        .chain((1..=4).map(|k| format!("{PLANT}.truth.payload.q[{k}]")))
        .collect();
    for i in 1..=m {
        wanted.extend((1..=3).map(|k| format!("{PLANT}.truth.quad[{i}].p[{k}]")));
        wanted.extend((1..=4).map(|k| format!("{PLANT}.truth.quad[{i}].q[{k}]")));
        wanted.push(format!("{PLANT}.cable[{i}].tension"));
    }
    for what in DIB {
        wanted.push(format!("{CONTROLLER}.dib.{what}"));
    }
    wanted.extend((1..=3).map(|k| format!("{CONTROLLER}.haptic.tau[{k}]")));
    for name in wanted {
        if !columns.contains(&name) {
            columns.push(name);
        }
    }
}

/// What the viewer reads (`replay/src/main.js`, `<script id="replay-data">`).
#[derive(Serialize)]
struct Data<'a> {
    run: &'a str,
    world: &'a World,
    geometry: Geometry,
    /// Full width of the haptic force's bar, N: the run's largest |tau_HD|, at least 1 N.
    haptic_scale: f64,
    frames: Frames,
}

/// Sizes in m (F_P for the attachment points ^P b_i, F_Qi for the anchor offset), tensions in N.
#[derive(Serialize)]
struct Geometry {
    payload_size: [f64; 3],
    attachments: Vec<[f64; 3]>,
    quad_radius: f64,
    quad_half_height: f64,
    quad_anchor_offset: [f64; 3],
    tension_scale: f64,
    tension_bounds: [f64; 2],
}

/// One entry per frame (flat: 3 or 4 per body and frame, body index fastest). Positions in m (F_W),
/// quaternions (w, x, y, z) from body to world, tensions in N, the haptic force in N.
#[derive(Serialize)]
struct Frames {
    t: Vec<f64>,
    payload_p: Vec<f64>,
    payload_q: Vec<f64>,
    quad_p: Vec<f64>,
    quad_q: Vec<f64>,
    tension: Vec<f64>,
    /// The DIB's flags (1 blocked) and ratios, each one a frame, if the run recorded them all.
    dib: Option<Dib>,
    haptic: Option<Vec<f64>>,
}

#[derive(Serialize)]
struct Dib {
    blocked_trn: Vec<f64>,
    blocked_rot: Vec<f64>,
    ratio_trn: Vec<f64>,
    ratio_rot: Vec<f64>,
}

/// Writes the replay page of `table` (a run in `world`) to `out`.
pub fn write(ws: &Workspace, table: &Table, world: &World, run: &str, out: &Path) -> Result<()> {
    let script = replay_bundle::viewer_script(ws)?;
    let template_path = ws.root.join("replay").join("src").join("page.html");
    let template = std::fs::read_to_string(&template_path)
        .map_err(|e| format!("cannot read {}: {e}", template_path.display()))?;
    let data = serde_json::to_string(&data(table, world, run)?)?;
    // JSON inside <script>: "</" must not end the element ("<\/" is the same JSON string).
    let data = data.replace("</", "<\\/");
    let page = fill(
        &template,
        &[
            ("{{TITLE}}", &html_text(run)),
            ("{{DATA}}", &data),
            ("{{SCRIPT}}", script),
        ],
    )?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(out, &page).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    println!(
        "wrote {} (3D replay, {:.1} MB)",
        out.display(),
        page.len() as f64 / 1e6
    );
    Ok(())
}

/// `cargo xtask replay RESULT.csv [--world W.json] [--out X.html]`: the world a path or a shipped
/// world's name (default: the closed loop's, `default.json`), the page beside the result by default.
pub fn cli(args: &[&str]) -> Result<()> {
    let usage = "usage: cargo xtask replay RESULT.csv [--world W.json] [--out X.html]";
    let (csv, mut world, mut out) = match args {
        [csv, ..] => (PathBuf::from(csv), None, None),
        [] => return Err(usage.into()),
    };
    let mut rest = args.iter().skip(1);
    while let Some(flag) = rest.next() {
        let value = rest.next().ok_or(usage)?;
        match *flag {
            "--world" => world = Some(*value),
            "--out" => out = Some(PathBuf::from(value)),
            _ => return Err(usage.into()),
        }
    }
    let ws = Workspace::load()?;
    let world = load_world(&ws, world.unwrap_or(crate::closed_loop::WORLD))?;
    let table = Table::read(&csv)?;
    let out = out.unwrap_or_else(|| csv.with_extension("html"));
    let run = csv
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    write(&ws, &table, &world, &run, &out)
}

/// A world file by path, else a shipped world by name (interface/worlds/).
pub fn load_world(ws: &Workspace, spec: &str) -> Result<World> {
    let path = Path::new(spec);
    if path.is_file() {
        let text = std::fs::read_to_string(path)?;
        return World::from_json(&text).map_err(|e| format!("{spec}: {e}").into());
    }
    World::resolve(spec, Some(&ws.root.join("interface").join("worlds")))
        .map_err(|e| e.to_string().into())
}

/// The page's data: every row at or after the next multiple of 1 / [`FRAME_RATE`], and the last.
fn data<'a>(table: &Table, world: &'a World, run: &'a str) -> Result<Data<'a>> {
    let t = table.col("time")?;
    let rows = frame_rows(t);
    let m = (1..)
        .take_while(|i| column(table, PLANT, &format!("truth.quad[{i}].p[1]")).is_some())
        .count();
    if m == 0 {
        return Err("no column plant.truth.quad[1].p[1]: the run did not record the quadrotors' poses (xtask/src/replay.rs, add_columns)".into());
    }
    let pick = |names: &[String], unit: f64| -> Result<Vec<f64>> {
        let cols = names
            .iter()
            .map(|n| required(table, n))
            .collect::<Result<Vec<_>>>()?;
        Ok(interleave(&cols, &rows, unit))
    };
    let per_quad =
        |what: &dyn Fn(usize) -> Vec<String>| -> Vec<String> { (1..=m).flat_map(what).collect() };
    let xyz = |prefix: String, n: usize| -> Vec<String> {
        (1..=n).map(|k| format!("{prefix}[{k}]")).collect()
    };
    let haptic = optional(table, CONTROLLER, &xyz("haptic.tau".into(), 3), &rows, 1e-3);
    let haptic_scale = haptic.as_ref().map_or(1.0, |h| {
        h.chunks(3)
            .map(|f| f.iter().map(|x| x * x).sum::<f64>().sqrt())
            .fold(1.0, f64::max)
    });
    let layout = geometry::layout(m);
    Ok(Data {
        run,
        world,
        geometry: Geometry {
            payload_size: PAYLOAD_SIZE,
            attachments: (0..m).map(|i| layout.attachment_point(i, m)).collect(),
            quad_radius: QUAD_RADIUS,
            quad_half_height: QUAD_HALF_HEIGHT,
            quad_anchor_offset: QUAD_ANCHOR_OFFSET,
            tension_scale: TENSION_SCALE,
            tension_bounds: [TENSION_MIN, TENSION_MAX],
        },
        haptic_scale,
        frames: Frames {
            t: rows
                .iter()
                .filter_map(|&r| t.get(r))
                .map(|x| round(*x, 1e-4))
                .collect(),
            payload_p: pick(&xyz("truth.payload.p".into(), 3), 1e-4)?,
            payload_q: pick(&xyz("truth.payload.q".into(), 4), 1e-4)?,
            quad_p: pick(&per_quad(&|i| xyz(format!("truth.quad[{i}].p"), 3)), 1e-4)?,
            quad_q: pick(&per_quad(&|i| xyz(format!("truth.quad[{i}].q"), 4)), 1e-4)?,
            tension: pick(&per_quad(&|i| vec![format!("cable[{i}].tension")]), 1e-3)?,
            dib: dib(table, &rows),
            haptic,
        },
    })
}

/// The rows of the frames: the first at or after each multiple of 1 / FRAME_RATE, and the last row.
fn frame_rows(t: &[f64]) -> Vec<usize> {
    let period = 1.0 / FRAME_RATE;
    let mut rows = Vec::new();
    let mut next = f64::NEG_INFINITY;
    for (r, &time) in t.iter().enumerate() {
        // Half a microsecond of slack: the recorded times are sums of 2 ms steps.
        if time >= next - 5e-7 {
            rows.push(r);
            next = (time / period).round() * period + period;
        }
    }
    if let (Some(last), Some(&kept)) = (t.len().checked_sub(1), rows.last()) {
        if kept != last {
            rows.push(last);
        }
    }
    rows
}

/// The plant's (or controller's) column `name`, with the component's prefix or without (a result of
/// the FMU alone).
fn column<'t>(table: &'t Table, component: &str, name: &str) -> Option<&'t [f64]> {
    table
        .get(&format!("{component}.{name}"))
        .or_else(|| table.get(name))
}

fn required<'t>(table: &'t Table, name: &str) -> Result<&'t [f64]> {
    column(table, PLANT, name).ok_or_else(|| {
        format!("no column {PLANT}.{name} in the result: the replay needs it").into()
    })
}

/// The component's columns `names` interleaved at `rows`, if all were recorded.
fn optional(
    table: &Table,
    component: &str,
    names: &[String],
    rows: &[usize],
    unit: f64,
) -> Option<Vec<f64>> {
    let cols = names
        .iter()
        .map(|n| column(table, component, n))
        .collect::<Option<Vec<_>>>()?;
    Some(interleave(&cols, rows, unit))
}

/// The DIB's columns at `rows`, if the run recorded all of them.
fn dib(table: &Table, rows: &[usize]) -> Option<Dib> {
    let col = |what: &str| optional(table, CONTROLLER, &[format!("dib.{what}")], rows, 1e-4);
    Some(Dib {
        blocked_trn: col("blocked_trn")?,
        blocked_rot: col("blocked_rot")?,
        ratio_trn: col("ratio_trn")?,
        ratio_rot: col("ratio_rot")?,
    })
}

/// For each row, every column's value there, rounded to `unit`.
fn interleave(cols: &[&[f64]], rows: &[usize], unit: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(cols.len() * rows.len());
    for &r in rows {
        out.extend(
            cols.iter()
                .filter_map(|c| c.get(r))
                .map(|x| round(*x, unit)),
        );
    }
    out
}

/// `x` to a multiple of `unit` (so that the JSON prints few digits).
fn round(x: f64, unit: f64) -> f64 {
    let steps = (x / unit).round();
    if unit < 1.0 {
        // Dividing by the reciprocal's round number prints the shortest decimal.
        steps / (1.0 / unit).round()
    } else {
        steps * unit
    }
}

/// Replaces each placeholder of the template, which must occur exactly once, in one pass (a value
/// that happens to contain another placeholder stays as it is).
fn fill(template: &str, values: &[(&str, &str)]) -> Result<String> {
    let mut out =
        String::with_capacity(template.len() + values.iter().map(|(_, v)| v.len()).sum::<usize>());
    let mut rest = template;
    loop {
        let next = values
            .iter()
            .filter_map(|(key, value)| rest.find(key).map(|at| (at, *key, *value)))
            .min_by_key(|(at, ..)| *at);
        let Some((at, key, value)) = next else {
            out.push_str(rest);
            break;
        };
        out.push_str(rest.get(..at).unwrap_or_default());
        out.push_str(value);
        rest = rest.get(at + key.len()..).unwrap_or_default();
    }
    for (key, _) in values {
        if template.matches(key).count() != 1 {
            return Err(format!("the page template must hold {key} once").into());
        }
    }
    Ok(out)
}

fn html_text(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn frames_every_20_ms_and_the_last_row() {
        let t: Vec<f64> = (0..=1001).map(|k| k as f64 * 0.002).collect();
        let rows = frame_rows(&t);
        assert_eq!(rows.get(..3), Some(&[0, 10, 20][..]));
        assert_eq!(rows.len(), 102); // 0, 0.02, ..., 2.0 and 2.002
        assert_eq!(rows.last(), Some(&1001));
    }

    #[test]
    fn fill_replaces_each_placeholder_once_in_one_pass() {
        let page = fill("<a>{{A}}</a>{{B}}", &[("{{A}}", "{{B}}"), ("{{B}}", "b")]).unwrap();
        assert_eq!(page, "<a>{{B}}</a>b");
        assert!(fill("{{A}}{{A}}", &[("{{A}}", "x")]).is_err());
    }

    /// A run of `rows` 2 ms steps recording `columns` (every value the row number).
    fn table(columns: &[String], rows: usize) -> Table {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.csv");
        let mut text = format!("\"time\",{}\n", columns.join(","));
        for r in 0..rows {
            let cells = vec![r.to_string(); columns.len()].join(",");
            text.push_str(&format!("{},{cells}\n", r as f64 * 0.002));
        }
        std::fs::write(&path, text).unwrap();
        Table::read(&path).unwrap()
    }

    #[test]
    fn a_run_becomes_frames_of_every_body_at_50_per_second() {
        let mut columns = Vec::new();
        add_columns(&mut columns, 6);
        let before = columns.len();
        add_columns(&mut columns, 6); // no column twice
        assert_eq!(columns.len(), before);
        let world = World::resolve("default.json", None).unwrap();
        let d = data(&table(&columns, 101), &world, "run").unwrap();
        let f = &d.frames;
        assert_eq!(
            f.t,
            [0.0, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.14, 0.16, 0.18, 0.2]
        );
        assert_eq!((f.payload_p.len(), f.payload_q.len()), (3 * 11, 4 * 11));
        assert_eq!((f.quad_p.len(), f.quad_q.len()), (3 * 6 * 11, 4 * 6 * 11));
        assert_eq!(f.tension.len(), 6 * 11);
        // Frame k holds row 10 k: the decimated rows, not the first ones.
        assert_eq!(f.quad_p.get(3 * 6 * 10), Some(&100.0));
        assert_eq!(d.geometry.attachments.len(), 6);
        assert!(f.dib.is_some() && f.haptic.is_some());
    }

    #[test]
    fn a_run_without_the_poses_is_refused_by_name() {
        let columns = vec!["plant.truth.payload.p[1]".to_string()];
        let world = World::resolve("default.json", None).unwrap();
        let error = data(&table(&columns, 3), &world, "run")
            .err()
            .unwrap()
            .to_string();
        assert!(error.contains("plant.truth.quad[1].p[1]"), "{error}");
    }

    #[test]
    fn rounds_to_the_unit() {
        assert_eq!(round(15.123_456, 1e-4), 15.1235);
        assert_eq!(round(-0.000_04, 1e-4), -0.0);
        assert_eq!(round(2.6, 1.0), 3.0);
    }
}
