//! The paper's robustness test (Section 5.2) on the packaged loop: `dist/ClosedLoop/ClosedLoop.ssd`
//! hovering at its start pose with no operator commands while the plant's disturbance inputs follow
//! `dist/ClosedLoop/disturbances-d1-d4.csv` (`acts_interface::disturbances`: D1 5 N step on the
//! payload, D2 plus 2 N on every quadrotor, D3 2 N sinusoids on the payload, D4 plus 1 N sinusoids on
//! every quadrotor; 5 s without forces between them), 75 s through our master.
//!
//! Checked, as the paper claims them: the payload stays stable with bounded position and orientation
//! deviations under every sequence, converges back to its hover pose once the forces are removed, the
//! quadrotors stay within their tilt limit, and nothing touches (at m = 12 the quadrotors' hulls
//! start 4.7 cm apart, and D4's uncoordinated pushes make neighbours touch: there only contacts with
//! obstacles and the payload are ruled out, the ones between quadrotors are printed). Printed per sequence: the largest
//! deviations, the quadrotors' largest tilt, the tension range, the steps with a slack cable and the
//! snap peaks. The paper's SimScape cables cannot go slack; rapier's ropes can, and under the steps
//! the cables facing the force do (the anchors hold their reference positions while the payload is
//! pushed towards them): the tension range is reported, not bounded to [0.1, 10] N.
//!
//! Run with both cable models of the plant: rigid ropes (`cable.model` 0, as the system binds it)
//! and elastic cables (`cable.model` 1, the default 1 mm UHMWPE cord). With elastic cables the same
//! checks hold, the tension is never negative, the stretch is Hooke's (at most the peak tension
//! over k), and a snap peaks lower: a spring of stiffness k catching a closing speed v pulls at most
//! v sqrt(k / w_J), a rigid rope caught within one solver substep h pulls v / (w_J h), so at equal
//! closing speed the elastic peak is w h = h sqrt(k w_J) times the rigid one, with w_J the cable's
//! inverse effective mass J M^-1 J^T, here at most 7.7 1/kg (w h <= 0.96). Measured: 0.55-0.63. The
//! slack fraction is not a property of the cable model: the cable facing the force is slack for
//! 93 % of D2 with either (the geometry of the displaced payload under anchors that hold their
//! reference), so it is printed, not bounded.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::disturbances::{self, Schedule};
use acts_interface::geometry as nominal;
use acts_interface::{signals as sig, Geometry, M};
use acts_test_support::cosim;
use acts_test_support::table::Table;
use co_sim_master::input::InputTable;

/// Bounds of the checks. Deviations: from the hover pose just before D1.
const MAX_DEVIATION: f64 = 0.5; // m
const MAX_TILT: f64 = 0.5; // rad, payload roll and pitch
const RETURNED: f64 = 0.01; // m, at the end of each quiet interval
const RETURNED_TILT: f64 = 0.02; // rad
const QUAD_MAX_TILT: f64 = std::f64::consts::FRAC_PI_4; // the controller's `joint.max_tilt`
const SLACK: f64 = 0.1; // N: below t_min of Eq. 22

fn recorded() -> Vec<String> {
    let mut v = Vec::new();
    for k in 1..=3 {
        v.push(format!("plant.truth.payload.p[{k}]"));
        v.push(format!("plant.truth.payload.rpy[{k}]"));
    }
    for i in 0..M {
        v.push(format!("plant.{}", sig::cable_tension(i)));
        v.push(format!("plant.cable[{}].tension_peak", i + 1));
        v.push(format!("plant.cable[{}].stretch", i + 1));
        for k in 1..=2 {
            v.push(format!("plant.truth.quad[{}].rpy[{k}]", i + 1));
        }
    }
    v.push(format!("plant.{}", sig::payload_disturbance(0)));
    for kind in [
        "contacts_with_obstacles",
        "contacts_between_quadrotors",
        "contacts_quadrotor_payload",
    ] {
        v.push(format!("plant.{kind}"));
    }
    v
}

/// Formations whose neighbouring quadrotors start far enough apart to ride out D4 untouched: at
/// m = 8 their hulls start 0.36 m apart, at m = 12 only 0.047 m.
const ROOMY_FORMATION: bool = M <= 8;

/// Figures over the rows in [t0, t1).
#[derive(Debug, Default)]
struct Window {
    deviation: f64,
    tilt: f64,
    quad_tilt: f64,
    t_min: f64,
    t_peak: f64,
    stretch: f64,
    slack_steps: usize,
    /// Deviation and tilt at the window's last row.
    end_deviation: f64,
    end_tilt: f64,
}

fn window(r: &Table, p0: [f64; 3], t0: f64, t1: f64) -> Window {
    let t = r.col("time");
    let p = |k: usize| r.col(&format!("plant.truth.payload.p[{k}]"));
    let rpy = |k: usize| r.col(&format!("plant.truth.payload.rpy[{k}]"));
    let mut w = Window {
        t_min: f64::INFINITY,
        ..Window::default()
    };
    for j in (0..t.len()).filter(|j| t0 <= t[*j] && t[*j] < t1 && t[*j] > 0.0) {
        let d = ((p(1)[j] - p0[0]).powi(2) + (p(2)[j] - p0[1]).powi(2) + (p(3)[j] - p0[2]).powi(2))
            .sqrt();
        let tilt = rpy(1)[j].abs().max(rpy(2)[j].abs());
        w.deviation = w.deviation.max(d);
        w.tilt = w.tilt.max(tilt);
        (w.end_deviation, w.end_tilt) = (d, tilt);
        let mut slack = false;
        for i in 1..=M {
            let mean = r.col(&format!("plant.cable[{i}].tension"))[j];
            w.t_min = w.t_min.min(mean);
            w.t_peak = w
                .t_peak
                .max(r.col(&format!("plant.cable[{i}].tension_peak"))[j]);
            w.stretch = w
                .stretch
                .max(r.col(&format!("plant.cable[{i}].stretch"))[j]);
            slack |= mean < SLACK;
            for k in 1..=2 {
                let q = r.col(&format!("plant.truth.quad[{i}].rpy[{k}]"))[j];
                w.quad_tilt = w.quad_tilt.max(q.abs());
            }
        }
        w.slack_steps += usize::from(slack);
    }
    w
}

/// The loop's run under D1-D4 with this `cable.model`: per sequence the window during it.
/// Runs D1-D4 with `cable_model`; returns each sequence's window and the pause's after it.
fn ride_out(cable_model: i32) -> Vec<(Window, Window)> {
    let schedule = Schedule::paper(M, disturbances::SEED);
    let script = acts_test_support::dist::closed_loop_file("disturbances-d1-d4.csv");
    assert_eq!(
        std::fs::read_to_string(&script).unwrap(),
        schedule.input_csv("plant"),
        "dist/ClosedLoop/disturbances-d1-d4.csv is not this build's schedule: run `cargo xtask dist`"
    );
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("disturbances.csv");
    let (mut system, _unpacked) =
        cosim::read(&acts_test_support::dist::closed_loop_file("ClosedLoop.ssd"));
    cosim::set_start(
        &mut system,
        "plant",
        "cable.model",
        &cable_model.to_string(),
    );
    let inputs = InputTable::read(&script).unwrap();
    let summary = acts_tests::run_loop(
        &system,
        &inputs,
        Some(schedule.stop_time()),
        recorded(),
        &csv,
    )
    .summary;
    let r = Table::read(&csv);
    let t = r.col("time");
    let steps = (schedule.stop_time() / acts_tests::STEP).round() as usize;
    assert_eq!(t.len(), steps + 1);
    // The disturbance reached the plant: the recorded input follows the schedule.
    let f = r.col(&format!("plant.{}", sig::payload_disturbance(0)));
    let j = t.iter().position(|x| *x >= 6.0).unwrap();
    assert!((f[j] - schedule.force(0, t[j])[0]).abs() < 1e-9);

    let sequences = schedule.sequences();
    let first = sequences.first().unwrap().start;
    let j0 = t.iter().rposition(|x| *x < first).unwrap();
    let p0 = [1, 2, 3].map(|k| r.col(&format!("plant.truth.payload.p[{k}]"))[j0]);
    let hover = window(&r, p0, 0.0, first);
    println!("cable.model {cable_model}");
    println!("{:24} {hover:.3?}", "hover before D1");
    assert!(SLACK <= hover.t_min && hover.t_peak <= 10.0, "{hover:?}");
    let mut during_all = Vec::new();
    for (n, s) in sequences.iter().enumerate() {
        let quiet_end = sequences
            .get(n + 1)
            .map_or(schedule.stop_time(), |x| x.start);
        let during = window(&r, p0, s.start, s.end);
        let after = window(&r, p0, s.end, quiet_end + 1e-9);
        println!(
            "{:24} {during:.3?}",
            format!("{} ({}-{} s)", s.name, s.start, s.end)
        );
        println!("{:24} {after:.3?}", format!("  quiet after {}", s.name));
        for w in [&during, &after] {
            assert!(w.deviation < MAX_DEVIATION, "{}: {w:?}", s.name);
            assert!(w.tilt < MAX_TILT, "{}: {w:?}", s.name);
            assert!(w.quad_tilt < QUAD_MAX_TILT, "{}: {w:?}", s.name);
            assert!(w.t_peak.is_finite(), "{}: {w:?}", s.name);
            assert!(w.t_min >= 0.0, "{}: a cable pushed: {w:?}", s.name);
        }
        assert!(
            after.end_deviation < RETURNED && after.end_tilt < RETURNED_TILT,
            "not back after {}: {after:?}",
            s.name
        );
        during_all.push((during, after));
    }
    let contacts = |kind: &str| *r.col(&format!("plant.{kind}")).last().unwrap();
    let between_quadrotors = contacts("contacts_between_quadrotors");
    println!(
        "contacts: {between_quadrotors} between quadrotors; {:.1}x real time",
        summary.real_time_factor
    );
    assert_eq!(
        contacts("contacts_with_obstacles"),
        0.0,
        "contacts with obstacles"
    );
    assert_eq!(
        contacts("contacts_quadrotor_payload"),
        0.0,
        "quadrotor on the payload"
    );
    if ROOMY_FORMATION {
        assert_eq!(between_quadrotors, 0.0, "contacts between quadrotors");
    }
    during_all
}

#[test]
fn the_loop_rides_out_the_papers_disturbances_and_returns() {
    ride_out(0);
}

/// An upper bound of a cable's inverse effective mass w_J = J M^-1 J^T between the payload and a
/// quadrotor (1/kg): both translations, plus |r|^2 over the smallest principal inertia of each
/// body for the lever r of its anchor (|r x n|^2 <= |r|^2, n.I^-1 n <= 1 / I_min).
fn inverse_effective_mass_bound() -> f64 {
    let [a, b, c] = nominal::PAYLOAD_SIZE;
    let m_p = nominal::PAYLOAD_MASS;
    let payload_i_min = [b * b + c * c, a * a + c * c, a * a + b * b]
        .map(|s| m_p * s / 12.0)
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    let r_p2 = Geometry::nominal(M)
        .attachment_points
        .iter()
        .map(|p| p.iter().map(|x| x * x).sum::<f64>())
        .fold(0.0, f64::max);
    let quad_i_min = nominal::QUAD_INERTIA_PLANT
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    let r_q2: f64 = nominal::QUAD_ANCHOR_OFFSET.iter().map(|x| x * x).sum();
    1.0 / nominal::QUAD_MASS + 1.0 / m_p + r_p2 / payload_i_min + r_q2 / quad_i_min
}

/// Steps a cable must have been slack (2 ms each) for its catch to be a snap.
const SNAP_STEPS: usize = 10;

#[test]
fn elastic_cables_ride_out_the_disturbances_and_snap_softer() {
    let elastic = ride_out(1);
    let rigid = ride_out(0);
    let k = fmu_plant::config::DEFAULT_EA / nominal::CABLE_LENGTH;
    let omega_h = (k * inverse_effective_mass_bound()).sqrt() * acts_tests::STEP;
    println!("w h <= {omega_h:.3}");
    assert!(omega_h < 1.0, "the bound says nothing: w h = {omega_h}");
    let windows = elastic
        .iter()
        .zip(&rigid)
        .enumerate()
        .flat_map(|(n, ((ed, ea), (rd, ra)))| {
            [
                (format!("D{}", n + 1), ed, rd),
                (format!("after D{}", n + 1), ea, ra),
            ]
        });
    for (name, e, r) in windows {
        println!(
            "{name}: in-step peak elastic {:.1} N, rigid {:.1} N (ratio {:.2}); slack steps {} vs {}; largest stretch {:.3} mm",
            e.t_peak,
            r.t_peak,
            e.t_peak / r.t_peak,
            e.slack_steps,
            r.slack_steps,
            1e3 * e.stretch
        );
        // Where the rigid rope was slack for 20 ms or more it snaps taut at a closing speed, and
        // the spring catches it softer by w h; elsewhere both carry the same loads (the cord's
        // mm of stretch change the geometry by 0.1 %).
        if r.slack_steps >= SNAP_STEPS {
            assert!(e.t_peak <= omega_h * r.t_peak, "{name}: {e:?} vs {r:?}");
        } else {
            assert!(e.t_peak <= 1.02 * r.t_peak, "{name}: {e:?} vs {r:?}");
        }
        // Hooke, within the solver's residual (1e-6 m).
        assert!(e.stretch <= e.t_peak / k + 1e-6, "{name}: {e:?}");
    }
}
