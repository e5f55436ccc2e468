//! The plant swapped for a third-party model: `tests/python/thirdparty/SpringCablePlant.py`, a
//! pythonfmu plant written from `docs/interface.md` alone (payload box and 8 quadrotors joined by
//! stiff spring-damper cables, pure Python), takes CablePlant.fmu's place in the generated
//! `$ACTS_DIST/ClosedLoop/ClosedLoop.ssd` (only the `plant` component's `source` changes, in memory)
//! against our SharedController.fmu, run by our master Gauss-Seidel at h = 2 ms.
//!
//! Script: hover 3 s, +x at 0.2 m/s for 3 s, hold 2 s. Checked from the plant's outputs: every
//! connection of the SSD resolves (units and causalities included) without an algebraic loop, the
//! payload holds its start while hovering, follows the commanded x, stays at its start y, z, level
//! and at its yaw, the cable tensions stay in the paper's [0.1, 10] N after the first 0.2 s, and the
//! controller's tension distribution is always optimal (`tension.status` = 0). Twice: from
//! default.json's start (yaw 0), and from the same position yawed by 1 rad (an inline JSON world
//! given to both FMUs), where a payload rate reported in F_P instead of F_W differs from the truth.
//!
//! The closed loop tolerates some convention errors (rates in the wrong frame only rotate the
//! damping a little near hover), so the plant's outputs are also checked against each other, as the
//! document defines them: v = p_dot, the payload's omega (F_W) from q_dot = 1/2 (0, omega) q, each
//! quadrotor's omega (F_Qi) from q_dot = 1/2 q (0, omega), over every step (aggregate relative error).
//!
//! The controller's input shaper delays the commanded ramp (the payload lags the raw command by about
//! 8 cm at 0.2 m/s), so x is checked against the controller's reference `ref.p`, against the command
//! delayed by the best-fitting lag (found, bounded), and at the end, 2 s after the ramp.
//!
//! Bounds, from the measured run (see the figures printed with --nocapture) with margin:
//! hover 1 cm (measured 0.07 cm), x against the reference 2 cm (0.4 cm), against the delayed command
//! 4 cm (1.8 cm: the shaper rounds the ramp's corners, it is not a pure delay), lag at most 0.6 s
//! (0.4 s), final x 1 cm (0.05 cm), y and z 2 cm (0.07 cm), roll, pitch and yaw 0.02 rad (0.003 rad);
//! tensions measured in [1.8, 3.4] N; kinematic mismatch 2 % (0.1 %).
//!
//! Faults tried once each in a copy of the plant (measured): quaternions written (x, y, z, w), or
//! conjugated (world into body): the loop diverges and the plant fails in doStep (at 7.7 s, 1.3 s);
//! thrust along world z instead of body z: the hover drifts 25 cm; quadrotor rates in F_W instead of
//! F_Qi: the closed loop passes every check, the kinematic check fails (7.6 %); payload rates in F_P
//! instead of F_W: identical at yaw 0, the yawed start's kinematic check fails (96 %).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_test_support::table::Table;
use acts_test_support::{cosim, dist, thirdparty};
use acts_tests::{wrap, STEP};
use co_sim_master::input::InputTable;
use co_sim_master::master::Summary;
use std::path::Path;

/// Quadrotors the third-party plant is built for (its `M`); the dist system must match.
const M: usize = 8;
const STOP: f64 = 8.0;
/// Hover until, then +x at `SPEED` until `RAMP_END`, then hold.
const HOVER_END: f64 = 3.0;
const RAMP_END: f64 = 6.0;
const SPEED: f64 = 0.2;
const TENSION_SETTLE: f64 = 0.2;
const T_MIN: f64 = 0.1;
const T_MAX: f64 = 10.0;

const HOVER_BOUND: f64 = 0.01;
const X_BOUND: f64 = 0.02;
const LAG_FIT_BOUND: f64 = 0.04;
const FINAL_BOUND: f64 = 0.01;
const LAG_MAX: f64 = 0.6;
const YZ_BOUND: f64 = 0.02;
const ANGLE_BOUND: f64 = 0.02;
/// Aggregate relative mismatch of the finite-differenced poses and the reported velocities.
const KINEMATICS_BOUND: f64 = 0.02;
const YAWED_START: &str = r#"{"description": "default.json's start yawed", "start": {"position": [15.0, 0.0, 4.0], "yaw": 1.0}, "obstacles": []}"#;

/// The operator's script as an input table of the controller's `hmn.v`.
fn script() -> InputTable {
    let text = format!(
        "time,controller.hmn.v[1]\n0,0\n{HOVER_END},0\n{HOVER_END},{SPEED}\n{RAMP_END},{SPEED}\n{RAMP_END},0\n{STOP},0\n"
    );
    InputTable::parse(&text, "swap_plant script").unwrap()
}

/// The commanded payload x at time t.
fn x_commanded(x0: f64, t: f64) -> f64 {
    x0 + SPEED * (t.clamp(HOVER_END, RAMP_END) - HOVER_END)
}

fn recorded() -> Vec<String> {
    let mut v: Vec<String> = Vec::new();
    for (name, n) in [("p", 3), ("q", 4), ("v", 3), ("omega", 3)] {
        for k in 1..=n {
            v.push(format!("plant.payload.{name}[{k}]"));
            for i in 1..=M {
                v.push(format!("plant.quad[{i}].{name}[{k}]"));
            }
        }
    }
    v.push("controller.ref.p[1]".into());
    for i in 1..=M {
        v.push(format!("plant.cable[{i}].tension"));
    }
    v.push("controller.tension.status".into());
    v
}

/// Max |x(t) - x_cmd(t - lag)| over the run, and the lag (a multiple of the step up to 1 s) that
/// makes it smallest.
fn best_lag(t: &[f64], x: &[f64], x0: f64) -> (f64, f64) {
    (0..=500)
        .map(|n| {
            let lag = n as f64 * STEP;
            let e = t
                .iter()
                .zip(x)
                .map(|(t, x)| (x - x_commanded(x0, t - lag)).abs())
                .fold(0.0, f64::max);
            (e, lag)
        })
        .fold((f64::INFINITY, 0.0), |a, b| if b.0 < a.0 { b } else { a })
}

/// Quaternion product a b, (w, x, y, z).
fn mul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

fn conj(q: [f64; 4]) -> [f64; 4] {
    [q[0], -q[1], -q[2], -q[3]]
}

/// The rotation vector of a small rotation dq, over h: 2 vec(dq) / h (rad/s).
fn rate(dq: [f64; 4], h: f64) -> [f64; 3] {
    let s = if dq[0] < 0.0 { -2.0 } else { 2.0 } / h;
    [s * dq[1], s * dq[2], s * dq[3]]
}

/// Columns `prefix[1..=n]` of the result.
fn vector<'r>(r: &'r Table, prefix: &str, n: usize) -> Vec<&'r [f64]> {
    (1..=n).map(|k| r.col(&format!("{prefix}[{k}]"))).collect()
}

/// Sum over steps of |finite difference - mean of the two reported values|, and of |reported|.
#[derive(Default)]
struct Mismatch {
    error: f64,
    size: f64,
}

impl Mismatch {
    fn add(&mut self, fd: [f64; 3], a: [f64; 3], b: [f64; 3]) {
        let mid = [
            0.5 * (a[0] + b[0]),
            0.5 * (a[1] + b[1]),
            0.5 * (a[2] + b[2]),
        ];
        let d = [fd[0] - mid[0], fd[1] - mid[1], fd[2] - mid[2]];
        self.error += (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        self.size += (mid[0] * mid[0] + mid[1] * mid[1] + mid[2] * mid[2]).sqrt();
    }

    fn relative(&self) -> f64 {
        self.error / self.size
    }
}

/// Checks v = p_dot and the omega of q_dot in the frames of docs/interface.md, for the payload
/// (omega in F_W: q_dot = 1/2 (0, omega) q) and every quadrotor (F_Qi: q_dot = 1/2 q (0, omega)).
/// Returns the relative mismatches (payload v, payload omega, quadrotor v, quadrotor omega).
fn kinematics(r: &Table) -> [f64; 4] {
    let mut m: [Mismatch; 4] = Default::default();
    let bodies = std::iter::once(("plant.payload".to_owned(), true))
        .chain((1..=M).map(|i| (format!("plant.quad[{i}]"), false)));
    for (body, world_rates) in bodies {
        let p = vector(r, &format!("{body}.p"), 3);
        let q = vector(r, &format!("{body}.q"), 4);
        let v = vector(r, &format!("{body}.v"), 3);
        let w = vector(r, &format!("{body}.omega"), 3);
        let at3 = |x: &[&[f64]], j: usize| [x[0][j], x[1][j], x[2][j]];
        let at4 = |x: &[&[f64]], j: usize| [x[0][j], x[1][j], x[2][j], x[3][j]];
        let slot = if world_rates { 0 } else { 2 };
        for j in 0..p[0].len() - 1 {
            let (a, b) = (at3(&p, j), at3(&p, j + 1));
            let fd = [
                (b[0] - a[0]) / STEP,
                (b[1] - a[1]) / STEP,
                (b[2] - a[2]) / STEP,
            ];
            m[slot].add(fd, at3(&v, j), at3(&v, j + 1));
            let (qa, qb) = (at4(&q, j), at4(&q, j + 1));
            let dq = if world_rates {
                mul(qb, conj(qa))
            } else {
                mul(conj(qa), qb)
            };
            m[slot + 1].add(rate(dq, STEP), at3(&w, j), at3(&w, j + 1));
        }
    }
    m.map(|x| x.relative())
}

/// Roll, pitch, yaw (Z-Y-X) of a unit quaternion (w, x, y, z).
fn rpy(q: [f64; 4]) -> [f64; 3] {
    let [w, x, y, z] = q;
    [
        (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y)),
        (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin(),
        (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z)),
    ]
}

/// dist's ClosedLoop.ssd with the third-party plant, run with the script (both FMUs given
/// `world` if set): the result, the run's summary and the number of resolved connections.
fn run_swapped(world: Option<&str>, csv: &Path) -> (Table, Summary, usize) {
    thirdparty::preload_python();
    let (mut system, _unpacked) = cosim::read(&dist::closed_loop_file("ClosedLoop.ssd"));
    let plant = cosim::component(&mut system, "plant");
    let has = |name: String| plant.connectors.iter().any(|c| c.name == name);
    assert!(
        has(format!("quad[{M}].thrust")) && !has(format!("quad[{}].thrust", M + 1)),
        "the dist system is not built for m = {M}, the third-party plant's"
    );
    plant.source = thirdparty::fmu("SpringCablePlant");
    if let Some(world) = world {
        acts_tests::give_world(&mut system, world);
    }
    let outcome = acts_tests::run_loop(&system, &script(), Some(STOP), recorded(), csv);
    assert_eq!(outcome.wires, system.connections.len());
    (Table::read(csv), outcome.summary, outcome.wires)
}

/// Runs and checks everything from the start (p0, yaw0) the world gives.
fn swapped_plant_carries_the_payload(world: Option<&str>, p0: [f64; 3], yaw0: f64) {
    let dir = tempfile::tempdir().unwrap();
    let (r, summary, wires) = run_swapped(world, &dir.path().join("swap-plant.csv"));
    let t = r.col("time");
    assert_eq!(t.len(), (STOP / STEP).round() as usize + 1);
    let p = vector(&r, "plant.payload.p", 3);
    let q = vector(&r, "plant.payload.q", 4);
    assert_eq!(
        [p[0][0], p[1][0], p[2][0]],
        p0,
        "the world's start position"
    );
    let x_ref = r.col("controller.ref.p[1]");
    let (mut hover, mut e_cmd, mut e_ref, mut e_yz, mut angle) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for j in 0..t.len() {
        let d = [p[0][j] - p0[0], p[1][j] - p0[1], p[2][j] - p0[2]];
        if t[j] <= HOVER_END {
            hover = hover.max((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt());
        }
        e_cmd = e_cmd.max((p[0][j] - x_commanded(p0[0], t[j])).abs());
        e_ref = e_ref.max((p[0][j] - x_ref[j]).abs());
        e_yz = e_yz.max(d[1].abs()).max(d[2].abs());
        let a = rpy([q[0][j], q[1][j], q[2][j], q[3][j]]);
        angle = angle
            .max(a[0].abs())
            .max(a[1].abs())
            .max(wrap(a[2] - yaw0).abs());
    }
    let (e_lag, lag) = best_lag(t, p[0], p0[0]);
    let last = t.len() - 1;
    let e_final = p[0][last] - x_commanded(p0[0], STOP);
    let (mut t_lo, mut t_hi) = (f64::INFINITY, 0.0f64);
    for i in 1..=M {
        let tension = r.col(&format!("plant.cable[{i}].tension"));
        for (time, x) in t.iter().zip(tension) {
            if *time >= TENSION_SETTLE {
                t_lo = t_lo.min(*x);
                t_hi = t_hi.max(*x);
            }
        }
    }
    let kin = kinematics(&r);
    let plant_busy = summary
        .fmus
        .iter()
        .find(|f| f.name == "plant")
        .map_or(f64::NAN, |f| f.busy_seconds);
    println!(
        "third-party plant, start yaw {yaw0} rad: {wires} connections resolved, no algebraic loop; \
         hover max |p - p0| {hover:.4} m; max |x - x_cmd| {e_cmd:.4} m, |x - ref.p[1]| {e_ref:.4} m, \
         |x - x_cmd(t - {lag:.3} s)| {e_lag:.4} m, final {e_final:.4} m; max |y - y0|, |z - z0| {e_yz:.4} m; \
         max |roll|, |pitch|, |yaw - yaw0| {angle:.4} rad; tensions after {TENSION_SETTLE} s in \
         [{t_lo:.3}, {t_hi:.3}] N; kinematic mismatch (payload v, omega, quadrotor v, omega) {kin:.4?}; \
         wall {:.2} s ({:.2}x real time), plant busy {plant_busy:.2} s ({:.3} ms/step)",
        summary.wall_seconds,
        summary.real_time_factor,
        1e3 * plant_busy / summary.steps as f64
    );
    assert!(hover < HOVER_BOUND, "hover drifted {hover} m");
    assert!(
        e_ref < X_BOUND,
        "x off the controller's reference by {e_ref} m"
    );
    assert!(
        e_lag < LAG_FIT_BOUND && lag <= LAG_MAX,
        "x off the command delayed by {lag} s by {e_lag} m"
    );
    assert!(e_final.abs() < FINAL_BOUND, "final x off by {e_final} m");
    assert!(e_yz < YZ_BOUND, "y or z off the start by {e_yz} m");
    assert!(angle < ANGLE_BOUND, "payload turned by {angle} rad");
    assert!(
        T_MIN <= t_lo && t_hi <= T_MAX,
        "tensions in [{t_lo}, {t_hi}] N, outside [{T_MIN}, {T_MAX}]"
    );
    acts_tests::assert_tension_distribution_always_optimal(&r);
    assert!(
        kin.iter().all(|k| *k < KINEMATICS_BOUND),
        "the plant's velocities do not match its poses in the document's frames: {kin:?}"
    );
}

/// One test for both starts, run one after the other on one thread: two pythonfmu instances driven
/// from two test threads at once crash the embedded interpreter (SIGSEGV, measured).
#[test]
fn a_third_party_plant_written_from_the_interface_document_carries_the_payload() {
    swapped_plant_carries_the_payload(None, [15.0, 0.0, 4.0], 0.0);
    swapped_plant_carries_the_payload(Some(YAWED_START), [15.0, 0.0, 4.0], 1.0);
}
