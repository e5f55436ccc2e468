//! The shared-control experiments' figures in the paper's layout, from a recorded run of
//! `PersonInTheLoop.ssd`, the DIB's active intervals shaded (the paper's dashed lines):
//!
//! - translation (Figs. 11 and 13): (a) p_dot_hmn, (b) p_dot_obs, (c) their sum, (d) the DIB ratio
//!   f(d_trn, N_ref) / f(d_trn, N_des) against eps_trn, (e) p_dot_DIB (Eq. 33 from the recorded
//!   flag), (f) p_dot_ref, (g) ^P eta_dot_hmn, (h) elevations, (i) azimuths (reference against
//!   desired), then Fig. 13's force feedback, clearance and tensions;
//! - rotation (Figs. 15-17): (a) nu_dot_hmn, (b) the DIB ratio against eps_rot, (c) omega_ref,
//!   (d) ^P eta_dot_hmn, (e) azimuths, (f) elevations, the attitude against its reference (Fig. 16),
//!   then Fig. 17's force feedback, clearance and tensions.
//!
//! Units: m/s, rad/s, rad, N, m; F_W for velocities.

use std::path::Path;

use acts_interface::task::angle_difference;
use plotters::prelude::*;

use crate::loop_plot::{panel, Curves};
use crate::loop_summary::Table;
use crate::Result;

/// The most samples a curve is drawn with.
const MAX_POINTS: usize = 2000;

/// Which experiment the figure lays out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Layout {
    Translation,
    Rotation,
}

/// One panel: title, y label, curves (label, samples), horizontal marks.
struct Spec {
    title: String,
    y: &'static str,
    curves: Vec<(String, Vec<f64>)>,
    marks: Vec<f64>,
}

const XYZ: [&str; 3] = ["x", "y", "z"];
const RPY: [&str; 3] = ["roll", "pitch", "yaw"];

fn col(r: &Table, name: &str) -> Result<Vec<f64>> {
    Ok(r.col(name)?.to_vec())
}

/// The three components `pattern` (`#` = 1..3), labelled by `names`.
fn triple(r: &Table, pattern: &str, names: [&str; 3]) -> Result<Vec<(String, Vec<f64>)>> {
    (1..=3)
        .zip(names)
        .map(|(k, n)| {
            Ok((
                n.to_string(),
                col(r, &pattern.replace('#', &k.to_string()))?,
            ))
        })
        .collect()
}

/// Per cable `what` (controller.cable[i].what), i = 1..m.
fn per_cable(r: &Table, m: usize, what: &str) -> Result<Vec<(String, Vec<f64>)>> {
    (1..=m)
        .map(|i| {
            Ok((
                format!("{i}"),
                col(r, &format!("controller.cable[{i}].{what}"))?,
            ))
        })
        .collect()
}

/// Reference minus desired, per cable (rad): the obstacle avoidance's deformation (Eq. 28).
fn deviation(r: &Table, m: usize, angle: &str) -> Result<Vec<(String, Vec<f64>)>> {
    (1..=m)
        .map(|i| {
            let a = r.col(&format!("controller.cable[{i}].{angle}_ref"))?;
            let b = r.col(&format!("controller.cable[{i}].{angle}_des"))?;
            Ok((
                format!("{i}"),
                a.iter()
                    .zip(b)
                    .map(|(a, b)| angle_difference(*a, *b))
                    .collect(),
            ))
        })
        .collect()
}

fn spec(title: &str, y: &'static str, curves: Vec<(String, Vec<f64>)>, marks: Vec<f64>) -> Spec {
    Spec {
        title: title.to_string(),
        y,
        curves,
        marks,
    }
}

/// Fig. 11's velocity panels: the person's, the obstacles', their sum, the DIB's (Eq. 33), the shaped.
fn translation_inputs(r: &Table) -> Result<Vec<Spec>> {
    let hmn = triple(r, "device.hmn.v[#]", XYZ)?;
    let obs = triple(r, "controller.obs.p_dot[#]", XYZ)?;
    let blocked = col(r, "controller.dib.blocked_trn")?;
    let sum: Vec<(String, Vec<f64>)> = hmn
        .iter()
        .zip(&obs)
        .map(|((n, a), (_, b))| (n.clone(), a.iter().zip(b).map(|(a, b)| a + b).collect()))
        .collect();
    let dib = sum
        .iter()
        .map(|(n, v)| {
            (
                n.clone(),
                v.iter()
                    .zip(&blocked)
                    .map(|(v, b)| if *b > 0.5 { 0.0 } else { *v })
                    .collect(),
            )
        })
        .collect();
    Ok(vec![
        spec("(11a) person's command p_dot_hmn", "m/s", hmn, vec![]),
        spec("(11b) obstacle avoidance p_dot_obs", "m/s", obs, vec![]),
        spec("(11c) total p_dot_hmn + p_dot_obs", "m/s", sum, vec![]),
        spec(
            "(11d) DIB ratio f(N_ref)/f(N_des), eps_trn",
            "1",
            vec![("ratio".into(), col(r, "controller.dib.ratio_trn")?)],
            vec![0.92],
        ),
        spec("(11e) DIB output p_dot_DIB (Eq. 33)", "m/s", dib, vec![]),
        spec(
            "(11f) shaped reference p_dot_ref",
            "m/s",
            triple(r, "controller.ref.v[#]", XYZ)?,
            vec![],
        ),
    ])
}

/// The internal motions and Fig. 13 (or 17): elevation rate, elevations, azimuth deviations,
/// force feedback, clearance, tensions.
fn formation_and_feedback(r: &Table, m: usize, layout: Layout) -> Result<Vec<Spec>> {
    let (rate, eta, alpha, fig) = match layout {
        Layout::Translation => ("11g", "11h", "11i", "13"),
        Layout::Rotation => ("15d", "15f", "15e", "17"),
    };
    let tensions = (1..=m)
        .map(|i| {
            Ok((
                format!("{i}"),
                col(r, &format!("plant.cable[{i}].tension"))?,
            ))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(vec![
        spec(
            &format!("({rate}) person's elevation rate eta_dot_hmn"),
            "rad/s",
            vec![("eta_dot".into(), col(r, "device.hmn.eta_rate")?)],
            vec![],
        ),
        spec(
            &format!("({eta}) elevations eta_ref per cable"),
            "rad",
            per_cable(r, m, "eta_ref")?,
            vec![],
        ),
        spec(
            &format!("({alpha}) azimuths alpha_ref - alpha_des per cable"),
            "rad",
            deviation(r, m, "alpha")?,
            vec![],
        ),
        spec(
            &format!("({fig}a) force on the stylus"),
            "N",
            triple(r, "device.tau_rendered[#]", ["1", "2", "3"])?,
            vec![],
        ),
        spec(
            &format!("({fig}b) closest distance to the obstacles, 0.3 m"),
            "m",
            vec![("clearance".into(), col(r, "plant.clearance.min")?)],
            vec![0.3],
        ),
        spec(
            &format!("({fig}c) cable tensions, bounds of Eq. 22"),
            "N",
            tensions,
            vec![0.1, 10.0],
        ),
    ])
}

fn rotation_inputs(r: &Table) -> Result<Vec<Spec>> {
    let attitude = (1..=3)
        .zip(RPY)
        .flat_map(|(k, n)| {
            [
                (n.to_string(), format!("plant.truth.payload.rpy[{k}]")),
                (format!("{n} ref"), format!("controller.ref.rpy[{k}]")),
            ]
        })
        .map(|(label, name)| Ok((label, col(r, &name)?)))
        .collect::<Result<Vec<_>>>()?;
    Ok(vec![
        spec(
            "(15a) person's command nu_dot_hmn",
            "rad/s",
            triple(r, "device.hmn.rpy_rate[#]", RPY)?,
            vec![],
        ),
        spec(
            "(15b) DIB ratio tau(N_ref)/tau(N_des), eps_rot",
            "1",
            vec![("ratio".into(), col(r, "controller.dib.ratio_rot")?)],
            vec![0.88],
        ),
        spec(
            "(15c) shaped reference omega_ref",
            "rad/s",
            triple(r, "controller.ref.omega[#]", XYZ)?,
            vec![],
        ),
        spec(
            "(16) payload attitude and reference",
            "rad",
            attitude,
            vec![],
        ),
    ])
}

/// Intervals (s) where any of `flags` is set.
fn shaded(r: &Table, flags: &[&str]) -> Result<Vec<(f64, f64)>> {
    let t = r.col("time")?;
    let cols: Vec<&[f64]> = flags.iter().map(|f| r.col(f)).collect::<Result<_>>()?;
    Ok(crate::shared_figures::intervals(t, &cols)
        .into_iter()
        .map(|[a, b]| (a, b))
        .collect())
}

/// Writes the experiment's figure (m cables) from the run `r` to `path`.
pub fn plot(r: &Table, m: usize, layout: Layout, path: &Path) -> Result<()> {
    let (mut specs, flag) = match layout {
        Layout::Translation => (translation_inputs(r)?, "controller.dib.blocked_trn"),
        Layout::Rotation => (rotation_inputs(r)?, "controller.dib.blocked_rot"),
    };
    specs.extend(formation_and_feedback(r, m, layout)?);
    let shade = shaded(r, &[flag])?;
    // Every n-th sample, at most MAX_POINTS a curve: a figure of every 2 ms step of a 100 s run
    // would be 20 MB of SVG; the shaded intervals keep every step's resolution.
    let t_all = r.col("time")?;
    let n = t_all.len().div_ceil(MAX_POINTS).max(1);
    let t: Vec<f64> = t_all.iter().step_by(n).copied().collect();
    for s in &mut specs {
        for (_, y) in &mut s.curves {
            *y = y.iter().step_by(n).copied().collect();
        }
    }
    let rows = specs.len().div_ceil(3);
    let root = SVGBackend::new(path, (1500, 330 * rows as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((rows, 3));
    for (area, s) in areas.iter().zip(&specs) {
        let curves: Curves = s
            .curves
            .iter()
            .enumerate()
            .map(|(i, (label, y))| {
                let c = Palette99::pick(i).to_rgba();
                (label.clone(), y.as_slice(), RGBColor(c.0, c.1, c.2))
            })
            .collect();
        panel(area, &s.title, s.y, &t, &curves, &s.marks, &shade)?;
    }
    root.present()?;
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Every column the translation layout reads, for m = 2 cables.
    fn columns() -> Vec<String> {
        let mut v: Vec<String> = [
            "controller.dib.blocked_trn",
            "controller.dib.ratio_trn",
            "device.hmn.eta_rate",
            "plant.clearance.min",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for k in 1..=3 {
            for p in [
                "device.hmn.v",
                "controller.obs.p_dot",
                "controller.ref.v",
                "device.tau_rendered",
            ] {
                v.push(format!("{p}[{k}]"));
            }
        }
        for i in 1..=2 {
            for w in ["eta_ref", "alpha_ref", "alpha_des"] {
                v.push(format!("controller.cable[{i}].{w}"));
            }
            v.push(format!("plant.cable[{i}].tension"));
        }
        v
    }

    #[test]
    fn the_translation_figure_has_the_papers_panels_and_shades_the_dib() {
        let dir = tempfile::tempdir().unwrap();
        let names = columns();
        let mut csv = format!("time,{}\n", names.join(","));
        for k in 0..100 {
            let t = k as f64 * 0.1;
            let row: Vec<String> = names
                .iter()
                .map(|n| {
                    if n.ends_with("blocked_trn") {
                        if (3.0..5.0).contains(&t) {
                            "1".into()
                        } else {
                            "0".into()
                        }
                    } else {
                        format!("{}", t.sin())
                    }
                })
                .collect();
            csv += &format!("{t},{}\n", row.join(","));
        }
        let path = dir.path().join("run.csv");
        std::fs::write(&path, csv).unwrap();
        let svg = dir.path().join("run.svg");
        plot(&Table::read(&path).unwrap(), 2, Layout::Translation, &svg).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        for title in [
            "(11a)",
            "(11d)",
            "(11e)",
            "(13a)",
            "(13b)",
            "(13c)",
            "elevations",
        ] {
            assert!(text.contains(title), "{title} missing");
        }
        // One shaded DIB interval per panel: 12 grey rectangles.
        assert!(
            text.matches("fill=\"#E1E1E1\"").count() >= 12,
            "the DIB interval is not shaded"
        );
    }
}
