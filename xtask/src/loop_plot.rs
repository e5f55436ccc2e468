//! The closed loop's figures from its recorded runs: `results/closed-loop.svg` (the scripted
//! translation and yaw: the payload's position and yaw against the controller's reference, F_W, m and
//! rad) and `results/disturbances.svg` (the paper's D1-D4, sequences shaded: the payload's displacement
//! from its hover pose, its roll and pitch, the disturbance force on it); both with every cable's
//! tension against the bounds [t_min, t_max] = [0.1, 10] N of Eq. 22.

use std::ops::Range;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::loop_summary::Table;
use crate::Result;

/// Eq. 22's tension bounds, N (the paper's Section 5 values, also the closed-loop test's bounds).
const T_MIN: f64 = 0.1;
const T_MAX: f64 = 10.0;

pub(crate) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// One panel's curves: (label, samples, colour).
pub(crate) type Curves<'a> = Vec<(String, &'a [f64], RGBColor)>;

/// The figure white, in four panels: top left, top right, bottom left, bottom right.
fn quadrants<'a>(root: &Area<'a>) -> Result<[Area<'a>; 4]> {
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(450);
    let (top_left, top_right) = top.split_horizontally(600);
    let (bottom_left, bottom_right) = bottom.split_horizontally(600);
    Ok([top_left, top_right, bottom_left, bottom_right])
}

/// Every cable's measured tension (step means), one colour each.
fn tensions(r: &Table, m: usize) -> Result<Curves<'_>> {
    (1..=m)
        .map(|i| {
            let colour = Palette99::pick(i).to_rgba();
            let c = RGBColor(colour.0, colour.1, colour.2);
            Ok((
                format!("t_{i}"),
                r.col(&format!("plant.cable[{i}].tension"))?,
                c,
            ))
        })
        .collect()
}

const TENSION_TITLE: &str = "cable tensions (step means), bounds of Eq. 22 dashed";

/// A payload coordinate drawn against its reference: position `p[k]` (F_W) or angle `rpy[k]`.
#[derive(Clone, Copy, Debug)]
pub enum Coordinate {
    P(usize),
    Rpy(usize),
}

impl Coordinate {
    /// (title, axis label, variable stem, index).
    fn describe(self) -> (String, String, &'static str, usize) {
        let (stem, k, name, unit) = match self {
            Coordinate::P(k) => ("p", k, ["x", "y", "z"], "m"),
            Coordinate::Rpy(k) => ("rpy", k, ["roll", "pitch", "yaw"], "rad"),
        };
        let name = name.get(k.wrapping_sub(1)).copied().unwrap_or("?");
        let frame = if stem == "p" { " in F_W" } else { "" };
        (
            format!("payload {name}{frame}"),
            format!("{name} [{unit}]"),
            stem,
            k,
        )
    }
}

/// The coordinates of a translation (x, z, yaw) and of a rotation (roll, pitch, yaw).
pub const TRANSLATION: [Coordinate; 3] = [Coordinate::P(1), Coordinate::P(3), Coordinate::Rpy(3)];
pub const ROTATION: [Coordinate; 3] = [Coordinate::Rpy(1), Coordinate::Rpy(2), Coordinate::Rpy(3)];

/// Writes the figure of the scripted run in `r` (m cables) to `path`: three `coordinates` against
/// their references, and the tensions.
pub fn plot(r: &Table, m: usize, coordinates: [Coordinate; 3], path: &Path) -> Result<()> {
    let t = r.col("time")?;
    let root = SVGBackend::new(path, (1200, 900)).into_drawing_area();
    let [top_left, top_right, bottom_left, bottom_right] = quadrants(&root)?;
    let (truth, reference) = ("plant.truth.payload.", "controller.ref.");
    let pair = |what: &str, k: usize| -> Result<Curves> {
        Ok(vec![
            (
                format!("{what}[{k}], plant (truth)"),
                r.col(&format!("{truth}{what}[{k}]"))?,
                BLUE,
            ),
            (
                format!("{what}[{k}], controller reference"),
                r.col(&format!("{reference}{what}[{k}]"))?,
                RED,
            ),
        ])
    };
    let areas = [&top_left, &top_right, &bottom_left];
    for (area, c) in areas.into_iter().zip(coordinates) {
        let (title, y_desc, stem, k) = c.describe();
        panel(area, &title, &y_desc, t, &pair(stem, k)?, &[], &[])?;
    }
    let tensions = tensions(r, m)?;
    let bounds = [T_MIN, T_MAX];
    panel(
        &bottom_right,
        TENSION_TITLE,
        "t_i [N]",
        t,
        &tensions,
        &bounds,
        &[],
    )?;
    root.present()?;
    Ok(())
}

/// Writes the figure of the disturbance run in `r` (m cables) to `path`; `sequences` (start, end in
/// s) are shaded, the displacement is taken from the payload's position at `t_hover`.
pub fn plot_disturbances(
    r: &Table,
    m: usize,
    sequences: &[(f64, f64)],
    t_hover: f64,
    cables: &str,
    path: &Path,
) -> Result<()> {
    let t = r.col("time")?;
    let displacement = displacement(r, t_hover)?;
    let colours = [BLUE, RED, GREEN];
    let axes = ["x", "y", "z"];
    let moved: Curves = displacement
        .iter()
        .zip(axes.iter().zip(colours))
        .map(|(d, (a, c))| (format!("p_{a} - p_{a}(hover)"), d.as_slice(), c))
        .collect();
    let tilt: Curves = vec![
        ("roll".into(), r.col("plant.truth.payload.rpy[1]")?, BLUE),
        ("pitch".into(), r.col("plant.truth.payload.rpy[2]")?, RED),
    ];
    let force: Curves = (1..=2)
        .zip(colours)
        .map(|(k, c)| {
            Ok((
                format!("f_ext[{k}]"),
                r.col(&format!("plant.payload.f_ext[{k}]"))?,
                c,
            ))
        })
        .collect::<Result<_>>()?;
    let root = SVGBackend::new(path, (1200, 900)).into_drawing_area();
    let [top_left, top_right, bottom_left, bottom_right] = quadrants(&root)?;
    let title = format!("payload displacement from hover, F_W (D1-D4 shaded; {cables} cables)");
    panel(&top_left, &title, "[m]", t, &moved, &[], sequences)?;
    let title = "payload roll and pitch";
    panel(&top_right, title, "[rad]", t, &tilt, &[], sequences)?;
    let title = "disturbance force on the payload, F_W";
    panel(&bottom_left, title, "[N]", t, &force, &[], sequences)?;
    let bounds = [T_MIN, T_MAX];
    let tensions = tensions(r, m)?;
    panel(
        &bottom_right,
        TENSION_TITLE,
        "t_i [N]",
        t,
        &tensions,
        &bounds,
        sequences,
    )?;
    root.present()?;
    Ok(())
}

/// p - p(t_hover) per axis of F_W (m), the payload's displacement from its hover pose.
fn displacement(r: &Table, t_hover: f64) -> Result<Vec<Vec<f64>>> {
    let t = r.col("time")?;
    let j0 = t.iter().rposition(|x| *x <= t_hover).unwrap_or(0);
    (1..=3)
        .map(|k| {
            let p = r.col(&format!("plant.truth.payload.p[{k}]"))?;
            let p0 = p.get(j0).copied().unwrap_or(0.0);
            Ok(p.iter().map(|x| x - p0).collect())
        })
        .collect()
}

/// The y range of `curves` and `marks`, padded by 5 % (and at least 1 mm so that a flat line shows).
fn y_range(curves: &Curves, marks: &[f64]) -> Range<f64> {
    let values = curves.iter().flat_map(|(_, y, _)| y.iter()).chain(marks);
    let (lo, hi) = values
        .filter(|y| y.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(*y), hi.max(*y))
        });
    if lo > hi {
        return 0.0..1.0;
    }
    let pad = (0.05 * (hi - lo)).max(1e-3);
    lo - pad..hi + pad
}

/// One chart: `curves` over time `t`, horizontal dashed lines at `marks`, the time intervals
/// `shade` in light grey.
pub(crate) fn panel(
    area: &Area,
    title: &str,
    y_desc: &str,
    t: &[f64],
    curves: &Curves,
    marks: &[f64],
    shade: &[(f64, f64)],
) -> Result<()> {
    let t_end = t.last().copied().unwrap_or(1.0);
    let y = y_range(curves, marks);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, y.clone())?;
    chart.draw_series(shade.iter().map(|(t0, t1)| {
        Rectangle::new(
            [(*t0, y.start), (*t1, y.end)],
            RGBColor(225, 225, 225).filled(),
        )
    }))?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc(y_desc)
        .draw()?;
    for (label, y, colour) in curves {
        let colour = *colour;
        chart
            .draw_series(LineSeries::new(
                t.iter().copied().zip(y.iter().copied()),
                colour,
            ))?
            .label(label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
    }
    for mark in marks {
        chart.draw_series(DashedLineSeries::new(
            [(0.0, *mark), (t_end, *mark)],
            6,
            4,
            BLACK.stroke_width(1),
        ))?;
    }
    if curves.len() <= 3 {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn the_figure_draws_every_curve_and_the_bounds() {
        let dir = tempfile::tempdir().unwrap();
        let mut csv = String::from("time");
        let what = ["p[1]", "p[3]", "rpy[3]"];
        for w in what {
            csv += &format!(",plant.truth.payload.{w},controller.ref.{w}");
        }
        csv += ",plant.cable[1].tension,plant.cable[2].tension\n";
        for k in 0..50 {
            let t = k as f64 * 0.002;
            csv += &format!("{t},{t},{t},4,4,0,0,2.5,{}\n", 2.5 + t);
        }
        let path = dir.path().join("run.csv");
        std::fs::write(&path, csv).unwrap();
        let svg = dir.path().join("run.svg");
        plot(&Table::read(&path).unwrap(), 2, TRANSLATION, &svg).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        // 3 panels x 2 curves, 2 tensions, 2 dashed bounds (one path per dash).
        assert!(text.matches("<polyline").count() >= 8, "{text}");
        assert!(text.contains("cable tensions"));
        assert!(text.contains("controller reference"));
        assert!(text.matches("<line").count() + text.matches("<path").count() > 10);
    }

    #[test]
    fn the_disturbance_figure_shades_the_sequences() {
        let dir = tempfile::tempdir().unwrap();
        let mut csv = String::from("time");
        for w in ["p[1]", "p[2]", "p[3]", "rpy[1]", "rpy[2]"] {
            csv += &format!(",plant.truth.payload.{w}");
        }
        csv += ",plant.payload.f_ext[1],plant.payload.f_ext[2],plant.cable[1].tension\n";
        for k in 0..100 {
            let t = k as f64 * 0.1;
            let f = if (2.0..5.0).contains(&t) { 5.0 } else { 0.0 };
            csv += &format!("{t},{},0,4,0,{},{f},0,2.6\n", 15.0 + 0.01 * f, 0.01 * f);
        }
        let path = dir.path().join("run.csv");
        std::fs::write(&path, csv).unwrap();
        let svg = dir.path().join("run.svg");
        let table = Table::read(&path).unwrap();
        plot_disturbances(&table, 1, &[(2.0, 5.0)], 1.0, "rigid", &svg).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.contains("D1-D4 shaded"));
        // One shaded rectangle per panel.
        assert!(text.matches("fill=\"#E1E1E1\"").count() >= 4, "{text}");
        assert!((displacement(&table, 1.0).unwrap()[0][30] - 0.05).abs() < 1e-12);
    }

    #[test]
    fn a_missing_column_is_an_error_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.csv");
        std::fs::write(&path, "time,plant.truth.payload.p[1]\n0,1\n").unwrap();
        let e = plot(
            &Table::read(&path).unwrap(),
            1,
            TRANSLATION,
            &dir.path().join("x.svg"),
        )
        .unwrap_err();
        assert!(e.to_string().contains("controller.ref.p[1]"), "{e}");
    }
}
