//! Does a result stay within a tube around a reference? `cosim compare` for CI, in the manner of the
//! Modelica Association's csv-compare and the FMI Cross-Check rules.
//!
//! For every signal of the reference, the tube at a result time t is the band the reference spans
//! over the window [t - dt, t + dt] (its samples inside the window and its values interpolated at
//! the window's ends), widened by dy = max(abs, rel * range) with range = max - min of the
//! reference signal. A result sample outside that band leaves the tube. The time tolerance dt lets a
//! step or an event move by a little without failing; rel scales with the signal's swing, not its
//! value, so signals that cross zero are judged fairly. The result must cover the reference's time
//! span (to within dt); columns it has beyond the reference are ignored.

pub mod junit;

use crate::input::{InputError, InputTable};
use std::path::Path;

/// How much a result may differ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// dy at least this (signal units).
    pub abs: f64,
    /// dy at least this fraction of the reference signal's range.
    pub rel: f64,
    /// dt (s): how far in time the reference may be shifted.
    pub time: f64,
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance {
            abs: 1e-6,
            rel: 1e-3,
            time: 0.0,
        }
    }
}

/// One signal's verdict.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Inside its tube everywhere; the largest |deviation from the band| / dy seen (0..=1).
    Pass { worst: f64 },
    /// Left its tube first at `time` with `value`, the tube there [`low`, `high`].
    Left {
        time: f64,
        value: f64,
        low: f64,
        high: f64,
    },
    /// The result has no such column.
    Missing,
    /// A signal asked for (`--signals`) that the reference does not have.
    NoReference,
    /// The result does not cover the reference's span [start, end] (s).
    Short { start: f64, end: f64 },
}

/// The comparison of one signal.
#[derive(Clone, Debug, PartialEq)]
pub struct SignalReport {
    pub name: String,
    pub verdict: Verdict,
}

impl SignalReport {
    pub fn passed(&self) -> bool {
        matches!(self.verdict, Verdict::Pass { .. })
    }
}

impl std::fmt::Display for SignalReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.verdict {
            Verdict::Pass { worst } => write!(
                f,
                "pass  {}: inside its tube (closest approach {:.0} % of the tolerance)",
                self.name,
                100.0 * worst
            ),
            Verdict::Left {
                time,
                value,
                low,
                high,
            } => write!(
                f,
                "FAIL  {}: leaves its tube at t = {time} s ({value} outside [{low}, {high}])",
                self.name
            ),
            Verdict::Missing => write!(f, "FAIL  {}: missing in the result", self.name),
            Verdict::NoReference => write!(f, "FAIL  {}: not in the reference", self.name),
            Verdict::Short { start, end } => write!(
                f,
                "FAIL  {}: the result does not cover the reference's [{start}, {end}] s",
                self.name
            ),
        }
    }
}

/// Compares every signal of `reference` (or only `signals`) in `result`.
pub fn compare(
    result: &InputTable,
    reference: &InputTable,
    tol: &Tolerance,
    signals: Option<&[String]>,
) -> Vec<SignalReport> {
    let mut reports: Vec<SignalReport> = reference
        .names
        .iter()
        .enumerate()
        .filter(|(_, n)| signals.is_none_or(|s| s.contains(n)))
        .map(|(j, name)| SignalReport {
            name: name.clone(),
            verdict: match result.names.iter().position(|n| n == name) {
                None => Verdict::Missing,
                Some(k) => signal(result, k, reference, j, tol),
            },
        })
        .collect();
    for name in signals.unwrap_or(&[]) {
        if !reference.names.contains(name) {
            reports.push(SignalReport {
                name: name.clone(),
                verdict: Verdict::NoReference,
            });
        }
    }
    reports
}

/// Reads both files and compares them.
pub fn compare_files(
    result: &Path,
    reference: &Path,
    tol: &Tolerance,
    signals: Option<&[String]>,
) -> Result<Vec<SignalReport>, InputError> {
    let (res, reference) = (InputTable::read(result)?, InputTable::read(reference)?);
    Ok(compare(&res, &reference, tol, signals))
}

fn signal(
    res: &InputTable,
    k: usize,
    reference: &InputTable,
    j: usize,
    tol: &Tolerance,
) -> Verdict {
    let empty = Vec::new();
    let (y_ref, y_res) = (
        reference.columns.get(j).unwrap_or(&empty),
        res.columns.get(k).unwrap_or(&empty),
    );
    let (t0, t1) = match (reference.times.first(), reference.times.last()) {
        (Some(a), Some(b)) => (*a, *b),
        _ => return Verdict::Pass { worst: 0.0 },
    };
    let covered = res.times.first().is_some_and(|a| *a <= t0 + tol.time)
        && res.times.last().is_some_and(|b| *b >= t1 - tol.time);
    if !covered {
        return Verdict::Short { start: t0, end: t1 };
    }
    let (lo, hi) = y_ref
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(*y), b.max(*y))
        });
    let dy = tol.abs.max(tol.rel * (hi - lo));
    let mut worst: f64 = 0.0;
    for (t, y) in res.times.iter().zip(y_res) {
        if *t < t0 - tol.time || *t > t1 + tol.time {
            continue;
        }
        let (low, high) = band(reference, j, *t, tol.time);
        let (low, high) = (low - dy, high + dy);
        if !(low..=high).contains(y) {
            return Verdict::Left {
                time: *t,
                value: *y,
                low,
                high,
            };
        }
        // How close to the edge: 0 on the reference band, 1 on the tube's edge.
        let depth = ((low + dy - y).max(y - (high - dy)).max(0.0)) / dy;
        worst = worst.max(depth);
    }
    Verdict::Pass { worst }
}

/// The smallest and largest value of reference signal `j` over [t - dt, t + dt].
fn band(reference: &InputTable, j: usize, t: f64, dt: f64) -> (f64, f64) {
    let at = |s: f64| reference.value(j, s, false).unwrap_or(f64::NAN);
    let (a, b) = (at(t - dt), at(t + dt));
    let mut band = (a.min(b), a.max(b));
    let first = reference.times.partition_point(|x| *x < t - dt);
    let last = reference.times.partition_point(|x| *x <= t + dt);
    if let (Some(ys), true) = (reference.columns.get(j), first < last) {
        for y in ys.get(first..last).unwrap_or(&[]) {
            band = (band.0.min(*y), band.1.max(*y));
        }
    }
    band
}

#[cfg(test)]
mod tests;
