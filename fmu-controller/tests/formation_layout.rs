//! Which formation layouts hold the payload tilted, with the controller's own wrench map (Eq. 21)
//! and tension distribution (Eq. 38-42, alpha = 0.5, bounds of Eq. 22), and why the shipped one
//! (acts_interface::geometry::LAYOUT) was chosen (docs/formation-layout.md).
//!
//! For each candidate layout and elevation, with the formation rigid in F_P (N = W R_P ^P n_i, as
//! the controller's N_des and N_ref are) and the payload at roll, pitch in [-15, 15] deg:
//!
//! - static: the tensions t_r of Eq. 38-42 for the hover wrench w = -g_P (Eq. 20), their smallest
//!   and largest value, and whether Eq. 40-42 is feasible at all;
//! - dynamic margin: the largest k such that w + k m_P g [d; 0] is still feasible for every
//!   horizontal world direction d (16 of them), found by bisection on the same solver (the feasible
//!   set is convex in k). Sweeping d also covers every yaw: with the formation rigid in F_P, yaw
//!   only turns d in the payload frame.
//!
//! Print the table with `cargo test --release -p fmu-controller --test formation_layout -- --nocapture`.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::f64::consts::PI;

use acts_interface::geometry::{
    self, cable_direction, Layout, CABLE_LENGTH, GRAVITY, PAYLOAD_MASS, PAYLOAD_SIZE, TENSION_MAX,
    TENSION_MIN,
};
use acts_interface::world::{World, COLUMNS_WORLD_JSON};
use fmu_controller::model::kinematics::wrench_matrix_into;
use fmu_controller::model::rotation::rotation_from_rpy;
use fmu_controller::tension::{Solver, TensionDistribution, DEFAULT_ALPHA};
use nalgebra::{DMatrix, Vector3, Vector6};

/// Number of cables of the shipped system.
const M: usize = acts_interface::M;
/// The paper's rotation task tilts roll and pitch to 12 deg each (Section 5.1.2).
const TASK_TILT_DEG: f64 = 12.0;
/// The range checked: the task with 3 deg of margin on each axis.
const RANGE_DEG: f64 = 15.0;
/// Required dynamic margin: a sideways force of this fraction of the payload's weight, any
/// direction, on top of the static load (the closed loop's accelerations and errors).
const SIDEWAYS_MARGIN: f64 = 0.2;

/// The elevation (rad) the rotation task's goal names in `columns.json`: the formation opened for
/// the tilt.
fn tilt_elevation() -> f64 {
    let world = World::from_json(COLUMNS_WORLD_JSON).unwrap();
    world.task.unwrap().goal.elevation.unwrap()
}

/// A candidate: attachment points ^P b_i (m) and azimuths ^P alpha_i (rad), F_P.
#[derive(Clone, Debug)]
struct Candidate {
    name: String,
    b: Vec<Vector3<f64>>,
    alpha: Vec<f64>,
}

impl Candidate {
    fn from_layout(name: &str, layout: &Layout) -> Self {
        Self::of(name, layout, M)
    }

    /// `layout` with m cables.
    fn of(name: &str, layout: &Layout, m: usize) -> Self {
        Candidate {
            name: name.to_string(),
            b: (0..m)
                .map(|i| Vector3::from(layout.attachment_point(i, m)))
                .collect(),
            alpha: (0..m).map(|i| layout.azimuth(i, m)).collect(),
        }
    }

    /// Number of cables.
    fn m(&self) -> usize {
        self.b.len()
    }

    /// The cone trap of NOTES.md: attachment points on a circle at one height, every cable
    /// radial: all cable lines meet in one point below the payload.
    fn cone() -> Self {
        let beta = |i: usize| 2.0 * PI * (i as f64 + 0.5) / M as f64;
        Candidate {
            name: "cone (radial, one height, circle r = 0.3 m)".into(),
            b: (0..M)
                .map(|i| Vector3::new(0.3 * beta(i).cos(), 0.3 * beta(i).sin(), 0.0))
                .collect(),
            alpha: (0..M).map(beta).collect(),
        }
    }

    /// Cable directions ^P n_i at elevation `eta` (rad), F_P.
    fn directions(&self, eta: f64) -> Vec<Vector3<f64>> {
        self.alpha
            .iter()
            .map(|a| Vector3::from(cable_direction(eta, *a)))
            .collect()
    }

    /// Anchors ^P b_i + rho n_i (m), F_P (Eq. 1 at rest).
    fn anchors(&self, eta: f64) -> Vec<Vector3<f64>> {
        self.b
            .iter()
            .zip(self.directions(eta))
            .map(|(b, n)| b + n * CABLE_LENGTH)
            .collect()
    }
}

/// The evaluation of one candidate at one elevation.
#[derive(Clone, Copy, Debug)]
struct Verdict {
    /// Tilts (roll, pitch) of the grid where Eq. 40-42 is infeasible, out of `tilts`.
    infeasible: usize,
    tilts: usize,
    /// Smallest and largest t_r over the feasible tilts within +-TASK_TILT_DEG (N).
    t_lo_task: f64,
    t_hi_task: f64,
    /// The same over +-RANGE_DEG.
    t_lo_range: f64,
    t_hi_range: f64,
    /// t_r at roll = pitch = 12 deg: smallest, largest (N); NaN if infeasible.
    t_lo_corner: f64,
    t_hi_corner: f64,
    /// Smallest dynamic margin k (fraction of the weight) over the tilts within +-TASK_TILT_DEG
    /// and over +-RANGE_DEG.
    margin_task: f64,
    margin_range: f64,
    /// Smallest singular value of the wrench matrix at zero tilt.
    sigma_min: f64,
}

/// The controller's tension distribution on world-frame cables: solves, reports feasibility.
struct Distribution {
    solver: TensionDistribution,
    w: DMatrix<f64>,
    t_min: Vec<f64>,
    t_max: Vec<f64>,
}

impl Distribution {
    /// For m cables.
    fn new(m: usize) -> Self {
        Distribution {
            solver: TensionDistribution::new(m, Solver::ActiveSet).unwrap(),
            w: DMatrix::zeros(6, m),
            t_min: vec![TENSION_MIN; m],
            t_max: vec![TENSION_MAX; m],
        }
    }

    /// Loads W (Eq. 21) for the payload at attitude `rpy` (rad).
    fn load(&mut self, c: &Candidate, eta: f64, rpy: &Vector3<f64>) {
        let r = rotation_from_rpy(rpy);
        let n: Vec<Vector3<f64>> = c.directions(eta).iter().map(|n| r * n).collect();
        let b: Vec<Vector3<f64>> = c.b.iter().map(|b| r * b).collect();
        wrench_matrix_into(&n, &b, &mut self.w);
    }

    /// t_r of Eq. 38-42 for the wrench `w_r`, or None if infeasible (or rank deficient).
    fn solve(&mut self, w_r: &Vector6<f64>) -> Option<(f64, f64)> {
        let res = self.solver.solve(
            &self.w,
            w_r.as_slice(),
            &self.t_min,
            &self.t_max,
            DEFAULT_ALPHA,
        );
        res.status.is_optimal().then(|| {
            let lo = res.tensions.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = res.tensions.iter().copied().fold(0.0, f64::max);
            (lo, hi)
        })
    }

    /// The largest k in [0, 1] with hover + k m g [d; 0] feasible for all 16 horizontal d.
    fn sideways_margin(&mut self) -> f64 {
        let mg = PAYLOAD_MASS * GRAVITY;
        let mut worst: f64 = 1.0;
        for j in 0..16 {
            let a = 2.0 * PI * j as f64 / 16.0;
            let d = Vector3::new(a.cos(), a.sin(), 0.0);
            let wrench = |k: f64| Vector6::new(k * mg * d.x, k * mg * d.y, mg, 0.0, 0.0, 0.0);
            if self.solve(&wrench(0.0)).is_none() {
                return 0.0;
            }
            // Bisection on [lo, hi] with lo feasible; only below the worst so far matters.
            let (mut lo, mut hi) = (0.0, worst);
            if self.solve(&wrench(hi)).is_some() {
                continue;
            }
            for _ in 0..30 {
                let mid = 0.5 * (lo + hi);
                if self.solve(&wrench(mid)).is_some() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            worst = worst.min(lo);
        }
        worst
    }
}

/// Roll/pitch grid (deg): every 2.5 deg over +-RANGE_DEG, with the task's +-12 deg.
fn tilt_grid() -> Vec<(f64, f64)> {
    let mut axis: Vec<f64> = (-6..=6).map(|k| 2.5 * k as f64).collect();
    axis.extend([-TASK_TILT_DEG, TASK_TILT_DEG]);
    axis.sort_by(f64::total_cmp);
    let mut grid = Vec::new();
    for &r in &axis {
        for &p in &axis {
            grid.push((r, p));
        }
    }
    grid
}

fn evaluate(c: &Candidate, eta: f64) -> Verdict {
    let mut dist = Distribution::new(c.m());
    let hover = Vector6::new(0.0, 0.0, PAYLOAD_MASS * GRAVITY, 0.0, 0.0, 0.0);
    let mut v = Verdict {
        infeasible: 0,
        tilts: 0,
        t_lo_task: f64::INFINITY,
        t_hi_task: 0.0,
        t_lo_range: f64::INFINITY,
        t_hi_range: 0.0,
        t_lo_corner: f64::NAN,
        t_hi_corner: f64::NAN,
        margin_task: 1.0,
        margin_range: 1.0,
        sigma_min: 0.0,
    };
    dist.load(c, eta, &Vector3::zeros());
    v.sigma_min = dist.w.singular_values().min();
    for (roll, pitch) in tilt_grid() {
        let rpy = Vector3::new(roll.to_radians(), pitch.to_radians(), 0.0);
        dist.load(c, eta, &rpy);
        v.tilts += 1;
        let in_task = roll.abs() <= TASK_TILT_DEG + 1e-9 && pitch.abs() <= TASK_TILT_DEG + 1e-9;
        let margin = dist.sideways_margin();
        v.margin_range = v.margin_range.min(margin);
        if in_task {
            v.margin_task = v.margin_task.min(margin);
        }
        let Some((lo, hi)) = dist.solve(&hover) else {
            v.infeasible += 1;
            if in_task {
                v.t_lo_task = 0.0;
            }
            v.t_lo_range = 0.0;
            continue;
        };
        v.t_lo_range = v.t_lo_range.min(lo);
        v.t_hi_range = v.t_hi_range.max(hi);
        if in_task {
            v.t_lo_task = v.t_lo_task.min(lo);
            v.t_hi_task = v.t_hi_task.max(hi);
        }
        if roll == TASK_TILT_DEG && pitch == TASK_TILT_DEG {
            (v.t_lo_corner, v.t_hi_corner) = (lo, hi);
        }
    }
    v
}

/// Closest pair of anchors (m) over the commanded elevation range, and the formation's widest
/// horizontal half-extent (m) at the squeezed elevation `eta_squeezed`.
fn spacing(c: &Candidate, eta_squeezed: f64) -> (f64, f64) {
    let mut closest = f64::INFINITY;
    for k in 0..=45 {
        let eta = geometry::ELEVATION_MIN
            + (geometry::ELEVATION_MAX - geometry::ELEVATION_MIN) * k as f64 / 45.0;
        let a = c.anchors(eta);
        for i in 0..c.m() {
            for j in 0..i {
                closest = closest.min((a[i] - a[j]).norm());
            }
        }
    }
    let half_width = c
        .anchors(eta_squeezed)
        .iter()
        .map(|a| a.x.abs().max(a.y.abs()))
        .fold(0.0, f64::max);
    (closest, half_width)
}

/// The candidates: the shipped layout, the one shipped before (20 deg offsets), the shipped one
/// with one parameter changed at a time, and the offsets' neighbours.
fn candidates() -> Vec<Candidate> {
    let h = PAYLOAD_SIZE[2] / 2.0;
    let shipped = geometry::LAYOUT;
    let mut out = vec![
        Candidate::from_layout("shipped: 30 deg, gap 0.4, top/top", &shipped),
        Candidate::from_layout("before: 20 deg, gap 0.2, top/mid", &geometry::LAYOUT_DENSE),
    ];
    let mut add = |name: String, l: Layout| out.push(Candidate::from_layout(&name, &l));
    for off in [0.0, 20.0, 40.0, 45.0, 50.0] {
        add(
            format!("offset {off} deg"),
            Layout {
                azimuth_offset: f64::to_radians(off),
                ..shipped
            },
        );
    }
    add(
        "offset -45 deg (close pairs converge)".into(),
        Layout {
            azimuth_offset: f64::to_radians(-45.0),
            ..shipped
        },
    );
    for gap in [0.0, 0.2, 0.3, 0.45] {
        add(
            format!("gap shift {gap}"),
            Layout {
                gap_shift: gap,
                ..shipped
            },
        );
    }
    for (what, heights) in [
        ("heights top/mid", [h, 0.0]),
        ("heights top/bottom", [h, -h]),
        ("heights mid/mid", [0.0, 0.0]),
    ] {
        add(what.into(), Layout { heights, ..shipped });
    }
    out
}

/// The level payload at elevation `eta` (rad): t_r range (N) and dynamic margin.
fn level(c: &Candidate, eta: f64) -> (f64, f64, f64) {
    let mut dist = Distribution::new(c.m());
    dist.load(c, eta, &Vector3::zeros());
    let hover = Vector6::new(0.0, 0.0, PAYLOAD_MASS * GRAVITY, 0.0, 0.0, 0.0);
    let (lo, hi) = dist.solve(&hover).unwrap_or((f64::NAN, f64::NAN));
    (lo, hi, dist.sideways_margin())
}

/// What the table reports beside the tilt verdict: geometry over the commanded elevations.
#[derive(Clone, Copy, Debug)]
struct Spacing {
    /// Closest anchor pair (m) over [ELEVATION_MIN, ELEVATION_MAX].
    closest: f64,
    /// Closest approach of two cables (m) over the same range.
    cables: f64,
    /// Largest |x| or |y| of an anchor (m) at 45 and 62 deg.
    half_45: f64,
    half_62: f64,
}

fn spacing_of(c: &Candidate) -> Spacing {
    let (closest, half_62) = spacing(c, 62f64.to_radians());
    let (_, half_45) = spacing(c, 45f64.to_radians());
    Spacing {
        closest,
        cables: cable_gap(c),
        half_45,
        half_62,
    }
}

fn row(name: &str, v: &Verdict, lv: &[(f64, f64, f64)], sp: Option<Spacing>) -> String {
    let mut out = format!(
        "| {name:<38} | {:>3}/{:<3} | {:>4.2} - {:>4.2} | {:>4.2} - {:>4.2} | {:>4.2} - {:>4.2} | {:>4.2} | {:>4.2} | {:>5.3} |",
        v.infeasible,
        v.tilts,
        v.t_lo_corner,
        v.t_hi_corner,
        v.t_lo_task,
        v.t_hi_task,
        v.t_lo_range,
        v.t_hi_range,
        v.margin_task,
        v.margin_range,
        v.sigma_min,
    );
    for (lo, hi, k) in lv {
        out += &format!(" {lo:>4.2} - {hi:>4.2}, {k:>4.2} |");
    }
    if let Some(sp) = sp {
        out += &format!(
            " {:>4.2} | {:>5.3} | {:>4.2} / {:>4.2} |",
            sp.closest, sp.cables, sp.half_45, sp.half_62
        );
    }
    out
}

const HEADER: &str = "| layout (tilts at 45 deg elevation) | infeasible tilts | t_r at (12, 12) deg (N) | t_r over +-12 deg (N) | t_r over +-15 deg (N) | margin +-12 deg | margin +-15 deg | sigma_min(W) | level at 62 deg: t_r (N), margin | level at 70 deg: t_r (N), margin | closest quads (m) | closest cables (m) | half-width 45 / 62 deg (m) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|";

/// The task's tensions 0.3 N inside the bounds and `SIDEWAYS_MARGIN` of the weight sideways in
/// reserve at every tilt within +-12 deg.
fn assert_reserve_at_the_task_tilt(v: &Verdict, what: &str) {
    assert!(
        v.t_lo_task >= TENSION_MIN + 0.3 && v.t_hi_task <= TENSION_MAX - 0.3,
        "{what}: t_r over the task's tilts {} - {} N",
        v.t_lo_task,
        v.t_hi_task
    );
    assert!(
        v.margin_task >= SIDEWAYS_MARGIN,
        "{what}: sideways margin {} of the weight at the task's tilts",
        v.margin_task
    );
}

/// The whole table, and the shipped layout's verdict at the nominal elevation.
#[test]
fn layout_table_and_the_shipped_layout_holds_the_task_tilt() {
    let nominal = geometry::ELEVATION_NOMINAL;
    println!("{HEADER}");
    let (mut shipped, mut tilt_layout) = (None, None);
    for (k, c) in candidates().iter().enumerate() {
        let v = evaluate(c, nominal);
        let lv = [level(c, 62f64.to_radians()), level(c, 70f64.to_radians())];
        let sp = spacing_of(c);
        println!("{}", row(&c.name, &v, &lv, Some(sp)));
        if k == 0 {
            shipped = Some((v, lv, sp));
        } else if c.name == "offset 45 deg" {
            tilt_layout = Some(v);
        }
    }
    let (v, lv, sp) = shipped.unwrap();
    // At the nominal elevation (where the rotation task tilts): every tilt within +-15 deg is
    // feasible, the task's tensions within the bounds (at (12, 12) deg the lowest sits on t_min:
    // no reserve, docs/formation-layout.md says why this layout ships anyway).
    assert_eq!(
        v.infeasible, 0,
        "shipped layout: infeasible tilts within +-{RANGE_DEG} deg"
    );
    assert!(
        v.t_lo_task >= TENSION_MIN - 1e-9 && v.t_hi_task <= TENSION_MAX,
        "shipped layout: t_r over the task's tilts {} - {} N",
        v.t_lo_task,
        v.t_hi_task
    );
    // The layout with reserve at the task's tilt exists (45 deg from radial): the task's tensions
    // 0.3 N inside the bounds and 20 % of the weight sideways in reserve.
    assert_reserve_at_the_task_tilt(&tilt_layout.unwrap(), "45 deg layout");
    // Squeezed for the passage (level): still feasible with a sideways reserve.
    for (lo, _, k) in lv {
        assert!(
            lo >= TENSION_MIN && k >= 0.1,
            "shipped layout squeezed: t_min {lo} N, margin {k}"
        );
    }
    assert!(
        sp.closest > 0.3,
        "shipped layout: quadrotors {} m apart",
        sp.closest
    );
    assert!(
        sp.cables > 0.05,
        "shipped layout: cables {} m apart",
        sp.cables
    );
}

/// The shipped layout over the open elevations: opening the formation below the nominal 45 deg
/// makes the tilt hold (the cables lean out, their horizontal components grow). The rotation
/// task's goal (`columns.json`) names 35 deg, where the (12, 12) deg tilt keeps its tensions
/// 0.3 N inside the bounds and the reserve the 45 deg offset layout has at 45 deg.
#[test]
fn the_shipped_layout_opened_to_35_deg_holds_the_task_tilt_with_reserve() {
    let shipped = &candidates()[0];
    println!("| shipped layout at elevation | infeasible tilts | t_r at (12, 12) deg (N) | t_r over +-12 deg (N) | t_r over +-15 deg (N) | margin +-12 deg | margin +-15 deg | sigma_min(W) |\n|---|---|---|---|---|---|---|---|");
    for deg in [25.0f64, 30.0, 35.0, 40.0, 45.0] {
        let v = evaluate(shipped, deg.to_radians());
        println!("{}", row(&format!("{deg:.0} deg"), &v, &[], None));
    }
    let eta = tilt_elevation();
    assert!(
        (eta.to_degrees() - 35.0).abs() < 1e-3,
        "columns.json names {eta} rad"
    );
    let v = evaluate(shipped, eta);
    assert_eq!(v.infeasible, 0, "at 35 deg: infeasible tilts");
    assert_reserve_at_the_task_tilt(&v, "shipped layout at 35 deg");
    // At the nominal elevation the same tilt has no reserve (why the task opens the formation).
    let v = evaluate(shipped, geometry::ELEVATION_NOMINAL);
    assert!(v.margin_task < SIDEWAYS_MARGIN && v.t_lo_corner < TENSION_MIN + 0.3);
}

/// The check can fail: the cone formation cannot hold any tilt (rank 3, NOTES.md).
#[test]
fn the_cone_formation_is_infeasible() {
    let cone = Candidate::cone();
    let v = evaluate(&cone, geometry::ELEVATION_NOMINAL);
    println!("{HEADER}");
    println!("{}", row(&cone.name, &v, &[], None));
    assert!(v.sigma_min < 1e-9, "cone: sigma_min {}", v.sigma_min);
    // Only the level attitude may pass (the static wrench is then a vertical force through the
    // cone's apex); every tilted one is infeasible, and no sideways force is ever possible.
    assert!(
        v.infeasible >= v.tilts - 1,
        "cone: {} of {}",
        v.infeasible,
        v.tilts
    );
    assert!(v.t_lo_corner.is_nan());
    assert_eq!(v.margin_task, 0.0);
}

/// Closest distance (m) between two points of the segments [p0, p1] and [q0, q1] (sampled).
fn segment_distance(
    p0: &Vector3<f64>,
    p1: &Vector3<f64>,
    q0: &Vector3<f64>,
    q1: &Vector3<f64>,
) -> f64 {
    let mut best = f64::INFINITY;
    for a in 0..=40 {
        let p = p0 + (p1 - p0) * (a as f64 / 40.0);
        for b in 0..=40 {
            let q = q0 + (q1 - q0) * (b as f64 / 40.0);
            best = best.min((p - q).norm());
        }
    }
    best
}

/// Closest approach (m) of two cables over the commanded elevation range.
fn cable_gap(c: &Candidate) -> f64 {
    let mut best = f64::INFINITY;
    for k in 0..=9 {
        let eta = geometry::ELEVATION_MIN
            + (geometry::ELEVATION_MAX - geometry::ELEVATION_MIN) * k as f64 / 9.0;
        let a = c.anchors(eta);
        for i in 0..c.m() {
            for j in 0..i {
                best = best.min(segment_distance(&c.b[i], &a[i], &c.b[j], &a[j]));
            }
        }
    }
    best
}

/// Issue 11's largest formation (m = 16, `geometry::LAYOUT_RINGS`: odd cables on the bottom
/// edge) beside the layout m = 12 uses, which lets its quadrotors overlap at m = 16: the rings hold
/// every tilt the 12-cable formation holds (within +-12 deg; `LAYOUT_DENSE`'s limit at m > 8), the
/// level payload with a sideways reserve at every commanded elevation, and keep quadrotors 0.3 m
/// and cables 5 cm apart.
#[test]
fn sixteen_cables_on_two_rings_hold_the_level_payload_with_reserve() {
    let m = 16;
    let rings = Candidate::of("rings, m = 16", &geometry::layout(m), m);
    let dense = Candidate::of("dense, m = 16", &geometry::LAYOUT_DENSE, m);
    println!("{HEADER}");
    let mut verdicts = Vec::new();
    for c in [&rings, &dense] {
        let v = evaluate(c, geometry::ELEVATION_NOMINAL);
        let lv = [level(c, 62f64.to_radians()), level(c, 70f64.to_radians())];
        let sp = spacing_of(c);
        println!("{}", row(&c.name, &v, &lv, Some(sp)));
        verdicts.push((v, sp));
    }
    let [(v, sp), (v_dense, sp_dense)] = [verdicts[0], verdicts[1]];
    assert!(
        v.t_lo_task >= TENSION_MIN - 1e-9 && v.t_hi_task <= TENSION_MAX,
        "rings: t_r over the task's tilts {} - {} N",
        v.t_lo_task,
        v.t_hi_task
    );
    assert!(v.margin_task >= 0.0 && v.sigma_min > v_dense.sigma_min);
    assert!(sp.closest > 0.3 && sp.cables > 0.05, "rings: {sp:?}");
    assert!(sp_dense.closest < 0.3, "dense at m = 16: {sp_dense:?}");
    // The level payload: the sideways reserve shrinks as the formation closes (at 70 deg the
    // cables' horizontal pull is small); m = 16 keeps 95 % of the 12-cable formation's at every
    // elevation (at 70 deg: 0.0986 and 0.0991 of the weight) and 20 % at the start.
    let m12 = Candidate::of("dense, m = 12", &geometry::layout(12), 12);
    for k in 0..=9 {
        let eta = geometry::ELEVATION_MIN
            + (geometry::ELEVATION_MAX - geometry::ELEVATION_MIN) * k as f64 / 9.0;
        let (lo, hi, margin) = level(&rings, eta);
        let (_, _, margin_12) = level(&m12, eta);
        let deg = eta.to_degrees();
        println!("level at {deg:.0} deg: t_r {lo:.2} - {hi:.2} N, margin {margin:.3} (m = 12: {margin_12:.3})");
        assert!(
            lo >= TENSION_MIN + 0.3 && hi <= TENSION_MAX - 0.3,
            "at {deg} deg"
        );
        assert!(margin >= 0.95 * margin_12, "at {deg} deg: margin {margin}");
        if (eta - geometry::ELEVATION_NOMINAL).abs() < 1e-9 {
            assert!(margin >= SIDEWAYS_MARGIN, "at the start: margin {margin}");
        }
    }
}
