//! Figures of a recorded closed-loop run (`results/closed-loop.csv`): how well the payload held,
//! tracked and arrived, and the cable tensions, against the operator's script.
//!
//! Positions in m (F_W), angles in rad; the payload's pose is the plant's noise-free `truth.` output,
//! the reference the controller's `ref.` diagnostics (x_ref of the trajectory generator, Fig. 5).
//! The commanded pose is the script integrated from the start pose: p_0 + int p_dot_hmn dt and
//! psi_0 + int psi_dot_hmn dt (trapezoids between the script's rows, exact for its piecewise-linear
//! signals).

use std::path::Path;

use serde::Serialize;

use crate::Result;

/// A CSV table in the cosim/fmpy convention: quoted header, `time` first, numbers.
pub struct Table {
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
}

impl Table {
    /// A table without columns (a run without a script).
    pub fn empty() -> Table {
        Table {
            names: Vec::new(),
            columns: Vec::new(),
        }
    }

    pub fn read(path: &Path) -> Result<Table> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or(format!("{}: empty", path.display()))?;
        let names: Vec<String> = header
            .split(',')
            .map(|n| n.trim().trim_matches('"').to_string())
            .collect();
        let mut columns = vec![Vec::new(); names.len()];
        for (row, line) in lines.enumerate() {
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != names.len() {
                return Err(format!(
                    "{}: row {} has {} cells",
                    path.display(),
                    row + 2,
                    cells.len()
                )
                .into());
            }
            for (c, cell) in columns.iter_mut().zip(cells) {
                c.push(
                    cell.trim()
                        .parse::<f64>()
                        .map_err(|e| format!("{}: row {}: {e}", path.display(), row + 2))?,
                );
            }
        }
        Ok(Table { names, columns })
    }

    /// The column of that name, if recorded.
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        let j = self.names.iter().position(|n| n == name)?;
        self.columns.get(j).map(Vec::as_slice)
    }

    pub fn col(&self, name: &str) -> Result<&[f64]> {
        self.get(name)
            .ok_or_else(|| format!("no column {name:?} in the results").into())
    }
}

/// What `results/closed-loop-summary.json` reports.
#[derive(Debug, Serialize)]
pub struct Summary {
    pub stop_time: f64,
    pub steps: usize,
    /// Max |p - p_0| while the script commands nothing (before its first command).
    pub hover_max_deviation_m: f64,
    /// Max |p - p_ref|, and its horizontal and vertical parts.
    pub tracking_max_error_m: f64,
    pub tracking_max_horizontal_error_m: f64,
    pub tracking_max_vertical_error_m: f64,
    /// Max |psi - psi_ref| (wrapped).
    pub tracking_max_yaw_error_rad: f64,
    pub commanded_final_position_m: [f64; 3],
    pub final_position_m: [f64; 3],
    pub final_position_error_m: f64,
    pub commanded_final_yaw_rad: f64,
    pub final_yaw_error_rad: f64,
    /// Cable tensions over every step after t_0: step means, and the largest in-step peak.
    pub tension_min_n: f64,
    pub tension_max_n: f64,
    pub tension_peak_max_n: f64,
    pub tensions_within_0_1_and_10_n: bool,
    pub contacts: f64,
    /// Smallest distance between the system and the obstacles over the run (m).
    pub clearance_min_m: f64,
    pub real_time_factor: f64,
    pub wall_seconds: f64,
    /// Mean time per communication step inside each FMU's calls (us), by component.
    pub fmu_us_per_step: Vec<(String, f64)>,
}

impl Summary {
    /// Sets where the operator meant the payload to end (m, F_W; a modelled person's goal rather
    /// than a script's integral) and the final error against it.
    pub fn set_commanded_final_position(&mut self, goal: [f64; 3]) {
        self.commanded_final_position_m = goal;
        self.final_position_error_m = goal
            .iter()
            .zip(self.final_position_m)
            .map(|(c, f)| (f - c).powi(2))
            .sum::<f64>()
            .sqrt();
    }

    /// Sets the yaw the operator meant the payload to end at (rad) and the final error against it.
    pub fn set_commanded_final_yaw(&mut self, psi: f64) {
        let final_yaw = self.commanded_final_yaw_rad + self.final_yaw_error_rad;
        self.commanded_final_yaw_rad = psi;
        self.final_yaw_error_rad = wrap(final_yaw - psi);
    }
}

fn wrap(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
}

/// int_0^T u dt of a script column (zero if absent), trapezoids between rows.
fn integral(script: &Table, name: &str) -> f64 {
    let (Some(t), Some(u)) = (script.get("time"), script.get(name)) else {
        return 0.0;
    };
    t.windows(2)
        .zip(u.windows(2))
        .map(|(t, u)| match (t, u) {
            ([t0, t1], [u0, u1]) => 0.5 * (u0 + u1) * (t1 - t0),
            _ => 0.0,
        })
        .sum()
}

/// Time at which the script first commands something non-zero (its end if never).
fn first_command(script: &Table) -> f64 {
    let Some(t) = script.get("time") else {
        return 0.0;
    };
    let end = t.last().copied().unwrap_or(0.0);
    script
        .names
        .iter()
        .zip(&script.columns)
        .filter(|(n, _)| n.as_str() != "time")
        .filter_map(|(_, c)| c.iter().zip(t).find(|(u, _)| **u != 0.0).map(|(_, t)| *t))
        .fold(end, f64::min)
}

/// Payload pose (x, y, z, yaw) of row j, truth and reference.
fn pose(r: &Table, prefix: &str, angle: &str, j: usize) -> Result<[f64; 4]> {
    let mut out = [0.0; 4];
    for (k, slot) in out.iter_mut().enumerate().take(3) {
        *slot = at(r.col(&format!("{prefix}p[{}]", k + 1))?, j)?;
    }
    if let Some(slot) = out.get_mut(3) {
        *slot = at(r.col(&format!("{prefix}{angle}[3]"))?, j)?;
    }
    Ok(out)
}

fn at(c: &[f64], j: usize) -> Result<f64> {
    c.get(j).copied().ok_or_else(|| "short column".into())
}

/// The figures of run `r` (cable count `m`) against `script`, with what the master measured.
pub fn summarize(r: &Table, script: &Table, m: usize, run: RunFigures) -> Result<Summary> {
    let t = r.col("time")?;
    let (truth, reference) = ("plant.truth.payload.", "controller.ref.");
    let p0 = pose(r, truth, "rpy", 0)?;
    let hover_end = first_command(script);
    let mut s = Summary {
        stop_time: t.last().copied().unwrap_or(0.0),
        steps: t.len().saturating_sub(1),
        hover_max_deviation_m: 0.0,
        tracking_max_error_m: 0.0,
        tracking_max_horizontal_error_m: 0.0,
        tracking_max_vertical_error_m: 0.0,
        tracking_max_yaw_error_rad: 0.0,
        commanded_final_position_m: [0.0; 3],
        final_position_m: [0.0; 3],
        final_position_error_m: 0.0,
        commanded_final_yaw_rad: 0.0,
        final_yaw_error_rad: 0.0,
        tension_min_n: f64::INFINITY,
        tension_max_n: 0.0,
        tension_peak_max_n: 0.0,
        tensions_within_0_1_and_10_n: false,
        contacts: r.col("plant.contacts")?.last().copied().unwrap_or(0.0),
        clearance_min_m: r
            .col("plant.clearance.min")?
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min),
        real_time_factor: run.real_time_factor,
        wall_seconds: run.wall_seconds,
        fmu_us_per_step: run.fmu_us_per_step,
    };
    for (j, &tj) in t.iter().enumerate() {
        let ([x, y, z, psi], [xr, yr, zr, psi_r]) =
            (pose(r, truth, "rpy", j)?, pose(r, reference, "rpy", j)?);
        let [x0, y0, z0, _] = p0;
        let (dx, dy, dz) = (x - xr, y - yr, z - zr);
        if tj <= hover_end {
            let d = ((x - x0).powi(2) + (y - y0).powi(2) + (z - z0).powi(2)).sqrt();
            s.hover_max_deviation_m = s.hover_max_deviation_m.max(d);
        }
        s.tracking_max_error_m = s
            .tracking_max_error_m
            .max((dx * dx + dy * dy + dz * dz).sqrt());
        s.tracking_max_horizontal_error_m = s.tracking_max_horizontal_error_m.max(dx.hypot(dy));
        s.tracking_max_vertical_error_m = s.tracking_max_vertical_error_m.max(dz.abs());
        s.tracking_max_yaw_error_rad = s.tracking_max_yaw_error_rad.max(wrap(psi - psi_r).abs());
    }
    let last = pose(r, truth, "rpy", t.len().saturating_sub(1))?;
    for k in 0..3 {
        let goal = p0.get(k).copied().unwrap_or(0.0)
            + integral(script, &format!("controller.hmn.v[{}]", k + 1));
        if let (Some(c), Some(f)) = (
            s.commanded_final_position_m.get_mut(k),
            s.final_position_m.get_mut(k),
        ) {
            *c = goal;
            *f = last.get(k).copied().unwrap_or(f64::NAN);
        }
    }
    s.final_position_error_m = s
        .commanded_final_position_m
        .iter()
        .zip(s.final_position_m)
        .map(|(c, f)| (f - c).powi(2))
        .sum::<f64>()
        .sqrt();
    let ([.., psi_0], [.., psi_last]) = (p0, last);
    s.commanded_final_yaw_rad = psi_0 + integral(script, "controller.hmn.rpy_rate[3]");
    s.final_yaw_error_rad = wrap(psi_last - s.commanded_final_yaw_rad);
    for i in 1..=m {
        // Row 0 is t_0, before any step: the plant has measured no tension yet.
        let mean = r.col(&format!("plant.cable[{i}].tension"))?;
        let peak = r.col(&format!("plant.cable[{i}].tension_peak"))?;
        for x in mean.iter().skip(1) {
            s.tension_min_n = s.tension_min_n.min(*x);
            s.tension_max_n = s.tension_max_n.max(*x);
        }
        for x in peak.iter().skip(1) {
            s.tension_peak_max_n = s.tension_peak_max_n.max(*x);
        }
    }
    s.tensions_within_0_1_and_10_n =
        s.tension_min_n >= 0.1 && s.tension_max_n.max(s.tension_peak_max_n) <= 10.0;
    Ok(s)
}

/// The master's run summary (`cosim run --summary`): wall time, real-time factor, and each FMU's
/// mean time per step in its own calls (us).
pub fn run_figures(path: &Path) -> Result<RunFigures> {
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path)?)?;
    let num = |v: &serde_json::Value, k: &str| {
        v.get(k)
            .and_then(serde_json::Value::as_f64)
            .unwrap_or(f64::NAN)
    };
    let per_step = v
        .get("fmus")
        .and_then(serde_json::Value::as_array)
        .map(|fmus| {
            fmus.iter()
                .map(|f| {
                    let name = f.get("name").and_then(serde_json::Value::as_str);
                    let us = 1e6 * num(f, "busy_seconds") / num(f, "steps");
                    (name.unwrap_or("?").to_string(), us)
                })
                .collect()
        })
        .unwrap_or_default();
    Ok(RunFigures {
        wall_seconds: num(&v, "wall_seconds"),
        real_time_factor: num(&v, "real_time_factor"),
        fmu_us_per_step: per_step,
    })
}

/// What the master measured of a run.
pub struct RunFigures {
    pub wall_seconds: f64,
    pub real_time_factor: f64,
    pub fmu_us_per_step: Vec<(String, f64)>,
}

/// The summary as (what, value) lines for the terminal.
pub fn report(s: &Summary) -> Vec<(String, String)> {
    let p = |[x, y, z]: [f64; 3]| format!("({x:.3}, {y:.3}, {z:.3})");
    let mut out: Vec<(String, String)> = Vec::new();
    let mut add = |k: &str, v: String| out.push((k.to_string(), v));
    add(
        "hover: max |p - p0|",
        format!("{:.4} m", s.hover_max_deviation_m),
    );
    add(
        "max tracking error |p - p_ref|",
        format!(
            "{:.4} m (horizontal {:.4}, vertical {:.4}); yaw {:.4} rad",
            s.tracking_max_error_m,
            s.tracking_max_horizontal_error_m,
            s.tracking_max_vertical_error_m,
            s.tracking_max_yaw_error_rad
        ),
    );
    add(
        "final position error",
        format!(
            "{:.4} m (at {} for {} commanded); yaw {:.4} rad",
            s.final_position_error_m,
            p(s.final_position_m),
            p(s.commanded_final_position_m),
            s.final_yaw_error_rad
        ),
    );
    add(
        "cable tensions",
        format!(
            "min {:.3} N, max {:.3} N (in-step peak {:.3} N): {} [0.1, 10] N",
            s.tension_min_n,
            s.tension_max_n,
            s.tension_peak_max_n,
            if s.tensions_within_0_1_and_10_n {
                "within"
            } else {
                "OUTSIDE"
            }
        ),
    );
    add(
        "contacts; closest obstacle",
        format!("{}; {:.2} m", s.contacts, s.clearance_min_m),
    );
    let costs: Vec<String> = s
        .fmu_us_per_step
        .iter()
        .map(|(name, us)| format!("{name} {us:.1} us"))
        .collect();
    add("time per step in each FMU", costs.join(", "));
    add(
        "real-time factor",
        format!(
            "{:.1}x ({:.3} s wall for {} s)",
            s.real_time_factor, s.wall_seconds, s.stop_time
        ),
    );
    out
}

/// The payload, the quadrotors and the cables during one window of a disturbance run (a sequence,
/// or the quiet interval after it). Displacements against the hover pose at t_hover.
#[derive(Debug, PartialEq, Serialize)]
pub struct Disturbed {
    /// Largest |p - p(t_hover)| (m).
    pub displacement: f64,
    /// Largest |roll| or |pitch| of the payload (rad).
    pub tilt: f64,
    /// Largest |roll| and largest |pitch| of the payload (rad).
    pub roll: f64,
    pub pitch: f64,
    /// Largest tilt of any quadrotor from vertical, acos of its body z's world z (deg); NaN when
    /// the quadrotors' attitudes were not recorded.
    pub quad_tilt_deg: f64,
    /// Share of the steps with a cable below t_min = 0.1 N (step mean).
    pub slack_fraction: f64,
    /// Smallest and largest step-mean tension (N).
    pub tension_min: f64,
    pub tension_max: f64,
    /// Largest in-step tension (N).
    pub peak: f64,
    /// Largest cable stretch |A_i - B_i| - rho_i (m); NaN when not recorded.
    pub stretch_max: f64,
    /// At the window's last row: |p - p(t_hover)| (m) and the largest of |roll|, |pitch| and
    /// |yaw - yaw(t_hover)| (rad).
    pub end_position_error: f64,
    pub end_attitude_error: f64,
}

/// The tilt from vertical of the quadrotor whose attitude quaternion (w, x, y, z) is `q`, deg:
/// the angle between its body z (R e3, world z component 1 - 2 (x^2 + y^2)) and world z.
pub fn tilt_deg(q: [f64; 4]) -> f64 {
    let [_, x, y, _] = q;
    (1.0 - 2.0 * (x * x + y * y))
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees()
}

/// The largest quadrotor tilt from vertical at row j (deg), NaN if the quaternions are absent.
pub fn quad_tilt_at(r: &Table, m: usize, j: usize) -> f64 {
    let mut worst = f64::NAN;
    for i in 1..=m {
        let mut q = [0.0; 4];
        for (k, slot) in q.iter_mut().enumerate() {
            let Some(c) = r.get(&format!("plant.truth.quad[{i}].q[{}]", k + 1)) else {
                return f64::NAN;
            };
            *slot = c.get(j).copied().unwrap_or(f64::NAN);
        }
        worst = worst.max(tilt_deg(q));
    }
    worst
}

/// [`Disturbed`] over the rows with t0 <= t < t1 of the run `r` (m cables).
pub fn disturbed(r: &Table, m: usize, t_hover: f64, t0: f64, t1: f64) -> Result<Disturbed> {
    let t = r.col("time")?;
    let j0 = t.iter().rposition(|x| *x <= t_hover).unwrap_or(0);
    let p0 = pose(r, "plant.truth.payload.", "rpy", j0)?;
    let mut w = Disturbed {
        displacement: 0.0,
        tilt: 0.0,
        roll: 0.0,
        pitch: 0.0,
        quad_tilt_deg: f64::NAN,
        slack_fraction: 0.0,
        tension_min: f64::INFINITY,
        tension_max: 0.0,
        peak: 0.0,
        stretch_max: f64::NAN,
        end_position_error: f64::NAN,
        end_attitude_error: f64::NAN,
    };
    let rows: Vec<usize> = (0..t.len())
        .filter(|j| t.get(*j).is_some_and(|x| t0 <= *x && *x < t1))
        .collect();
    let columns = |what: &str| -> Result<Vec<&[f64]>> {
        (1..=m)
            .map(|i| r.col(&format!("plant.cable[{i}].{what}")))
            .collect()
    };
    let (means, peaks) = (columns("tension")?, columns("tension_peak")?);
    let stretches: Option<Vec<&[f64]>> = (1..=m)
        .map(|i| r.get(&format!("plant.cable[{i}].stretch")))
        .collect();
    let [roll, pitch] = [
        r.col("plant.truth.payload.rpy[1]")?,
        r.col("plant.truth.payload.rpy[2]")?,
    ];
    let mut slack = 0usize;
    for &j in &rows {
        let p = pose(r, "plant.truth.payload.", "rpy", j)?;
        let d = ((p[0] - p0[0]).powi(2) + (p[1] - p0[1]).powi(2) + (p[2] - p0[2]).powi(2)).sqrt();
        w.displacement = w.displacement.max(d);
        let (phi, theta) = (at(roll, j)?.abs(), at(pitch, j)?.abs());
        w.roll = w.roll.max(phi);
        w.pitch = w.pitch.max(theta);
        w.tilt = w.roll.max(w.pitch);
        w.quad_tilt_deg = w.quad_tilt_deg.max(quad_tilt_at(r, m, j));
        w.end_position_error = d;
        w.end_attitude_error = phi.max(theta).max(wrap(p[3] - p0[3]).abs());
        let mut any = false;
        for (mean, peak) in means.iter().zip(&peaks) {
            let x = at(mean, j)?;
            any |= x < 0.1;
            w.tension_min = w.tension_min.min(x);
            w.tension_max = w.tension_max.max(x);
            w.peak = w.peak.max(at(peak, j)?);
        }
        for c in stretches.iter().flatten() {
            w.stretch_max = w.stretch_max.max(at(c, j)?);
        }
        slack += usize::from(any);
    }
    w.slack_fraction = slack as f64 / rows.len().max(1) as f64;
    Ok(w)
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod tests {
    use super::*;

    fn table(text: &str) -> Table {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        std::fs::write(&path, text).unwrap();
        Table::read(&path).unwrap()
    }

    #[test]
    fn the_script_integrates_to_the_commanded_pose() {
        let script = table(
            "\"time\",\"controller.hmn.v[1]\",\"controller.hmn.rpy_rate[3]\"\n\
             0,0,0\n3,0,0\n3,0.3,0\n8,0.3,0\n8,0,0.2\n12,0,0.2\n12,0,0\n20,0,0\n",
        );
        assert!((integral(&script, "controller.hmn.v[1]") - 1.5).abs() < 1e-12);
        assert!((integral(&script, "controller.hmn.rpy_rate[3]") - 0.8).abs() < 1e-12);
        assert_eq!(integral(&script, "controller.hmn.v[2]"), 0.0);
        assert_eq!(first_command(&script), 3.0);
    }

    #[test]
    fn a_ragged_row_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        std::fs::write(&path, "\"time\",\"u\"\n0,1\n1\n").unwrap();
        assert!(Table::read(&path).is_err());
    }
}
