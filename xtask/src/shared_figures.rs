//! The figures of the paper's shared-control experiments (Section 5.1) in a run's summary: when the
//! DIB blocked (Eq. 33-34), the payload's attitude error and final attitude, the peak force the
//! person felt, whether the task's goal was reached, and who operated (the modelled person or a
//! script).

use acts_interface::task::{angle_difference, Task};
use serde::Serialize;

use crate::loop_summary::Table;
use crate::Result;

/// The figures of one run.
#[derive(Debug, Serialize, Default)]
pub struct SharedFigures {
    /// "model" (Operator.fmu on HapticDevice.fmu) or "script" (an input CSV).
    pub operator: String,
    /// Every interval [start, end] (s) in which the DIB blocked translation or rotation.
    pub dib_active_intervals_s: Vec<[f64; 2]>,
    /// Largest |rpy - rpy_ref| per angle over the run (deg).
    pub orientation_max_error_deg: [f64; 3],
    /// Largest |rpy| per angle over the run (deg): the payload's tilt and yaw against level.
    pub orientation_max_deg: [f64; 3],
    /// Payload roll, pitch, yaw at the end (deg).
    pub final_rpy_deg: [f64; 3],
    /// Largest feedback force on the stylus (N): the rendered force if the device ran, else
    /// the controller's Eq. 47 command.
    pub haptic_force_peak_n: f64,
    /// Whether the payload ends inside the task's goal box (with its attitude); None without a task.
    pub goal_reached: Option<bool>,
}

/// Column `name` or, absent, None.
fn column<'a>(r: &'a Table, name: &str) -> Option<&'a [f64]> {
    r.get(name)
}

/// Intervals where any of `columns` is set (> 0.5), from the rows' times.
pub(crate) fn intervals(t: &[f64], columns: &[&[f64]]) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    let mut start: Option<f64> = None;
    for (j, &tj) in t.iter().enumerate() {
        let on = columns.iter().any(|c| c.get(j).is_some_and(|x| *x > 0.5));
        match (on, start) {
            (true, None) => start = Some(tj),
            (false, Some(s)) => {
                out.push([s, tj]);
                start = None;
            }
            _ => {}
        }
    }
    if let (Some(s), Some(end)) = (start, t.last()) {
        out.push([s, *end]);
    }
    out
}

/// Largest Euclidean norm of the 3-vector columns `pattern` (`#` = 1..3) over the rows.
fn peak_norm(r: &Table, pattern: &str) -> Option<f64> {
    let cols: Vec<&[f64]> = (1..=3)
        .map(|k| column(r, &pattern.replace('#', &k.to_string())))
        .collect::<Option<_>>()?;
    let n = cols.first().map_or(0, |c| c.len());
    Some(
        (0..n)
            .map(|j| {
                cols.iter()
                    .map(|c| c.get(j).map_or(0.0, |x| x * x))
                    .sum::<f64>()
                    .sqrt()
            })
            .fold(0.0, f64::max),
    )
}

/// The figures of run `r` flown by `operator` in a world with `task`.
pub fn figures(r: &Table, operator: &str, task: Option<&Task>) -> Result<SharedFigures> {
    let t = r.col("time")?;
    let blocked: Vec<&[f64]> = ["controller.dib.blocked_trn", "controller.dib.blocked_rot"]
        .iter()
        .filter_map(|n| column(r, n))
        .collect();
    let mut f = SharedFigures {
        operator: operator.to_string(),
        dib_active_intervals_s: intervals(t, &blocked),
        ..SharedFigures::default()
    };
    let deg = 180.0 / std::f64::consts::PI;
    let last = t.len().saturating_sub(1);
    let mut final_rpy = [0.0; 3];
    for k in 0..3 {
        let rpy = r.col(&format!("plant.truth.payload.rpy[{}]", k + 1))?;
        let rpy_ref = r.col(&format!("controller.ref.rpy[{}]", k + 1))?;
        // Row 0 is t_0, before any step.
        let err = rpy
            .iter()
            .zip(rpy_ref)
            .skip(1)
            .map(|(a, b)| angle_difference(*a, *b).abs())
            .fold(0.0, f64::max);
        let max = rpy.iter().skip(1).map(|a| a.abs()).fold(0.0, f64::max);
        let end = rpy.get(last).copied().unwrap_or(f64::NAN);
        if let (Some(e), Some(m), Some(x), Some(y)) = (
            f.orientation_max_error_deg.get_mut(k),
            f.orientation_max_deg.get_mut(k),
            f.final_rpy_deg.get_mut(k),
            final_rpy.get_mut(k),
        ) {
            (*e, *m, *x, *y) = (err * deg, max * deg, end * deg, end);
        }
    }
    f.haptic_force_peak_n = peak_norm(r, "device.tau_rendered[#]")
        .or_else(|| peak_norm(r, "controller.haptic.tau[#]"))
        .unwrap_or(0.0);
    f.goal_reached = match task {
        Some(task) => {
            let p = [1, 2, 3].map(|k| {
                column(r, &format!("plant.truth.payload.p[{k}]"))
                    .and_then(|c| c.get(last).copied())
                    .unwrap_or(f64::NAN)
            });
            Some(task.goal.reached(&p, &final_rpy))
        }
        None => None,
    };
    Ok(f)
}

/// The figures as (what, value) lines for the terminal.
pub fn report(f: &SharedFigures) -> Vec<(String, String)> {
    let v = |[a, b, c]: [f64; 3]| format!("({a:.3}, {b:.3}, {c:.3}) deg");
    let intervals: Vec<String> = f
        .dib_active_intervals_s
        .iter()
        .map(|[a, b]| format!("{a:.1}-{b:.1} s"))
        .collect();
    vec![
        ("operator".into(), f.operator.clone()),
        (
            "DIB active".into(),
            if intervals.is_empty() {
                "never".into()
            } else {
                intervals.join(", ")
            },
        ),
        (
            "max attitude error (r, p, y)".into(),
            v(f.orientation_max_error_deg),
        ),
        ("final attitude (r, p, y)".into(), v(f.final_rpy_deg)),
        (
            "peak force on the stylus".into(),
            format!("{:.3} N", f.haptic_force_peak_n),
        ),
        (
            "goal box reached".into(),
            f.goal_reached.map_or("no task".into(), |g| g.to_string()),
        ),
    ]
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn intervals_open_and_close_on_the_flags_and_close_at_the_end() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let a = [0.0, 1.0, 1.0, 0.0, 0.0, 1.0];
        let b = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
        assert_eq!(intervals(&t, &[&a]), vec![[1.0, 3.0], [5.0, 5.0]]);
        assert_eq!(intervals(&t, &[&a, &b]), vec![[1.0, 4.0], [5.0, 5.0]]);
        assert!(intervals(&t, &[]).is_empty());
    }
}
