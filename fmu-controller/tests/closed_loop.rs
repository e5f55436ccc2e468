//! Closed loop without rapier: SharedControllerFmu, driven through its FMI variable accessors and
//! its `Model` methods in the order the export layer calls them (`rebuild` once fixed parameters
//! changed, `initialize`, `update_outputs` before a get, `do_step`), flies an ideal model of the
//! system, Eq. 16 (payload) and Eq. 23-24 (quadrotors) coupled by taut inextensible cables
//! (Assumption 2), whose tensions are the constraint forces.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::collections::HashMap;

use acts_interface::{signals as sig, Geometry, M};
use fmi_export::{Access, Context, LogLevel, Model, Variable};
use fmu_controller::model::kinematics::wrench_column;
use fmu_controller::model::rotation::{attitude_error, quaternion_from_rotation};
use fmu_controller::model::{PayloadParams, QuadParams, SystemParams};
use fmu_controller::shared::SharedControllerFmu;
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3, Vector6};

/// The ideal plant: state, parameters, and the constraint-force solve.
struct Plant {
    sys: SystemParams,
    p: Vector3<f64>,
    r: Matrix3<f64>,
    x_dot: Vector6<f64>,
    a: Vec<Vector3<f64>>,
    v: Vec<Vector3<f64>>,
    rq: Vec<Matrix3<f64>>,
    wq: Vec<Vector3<f64>>,
    /// Last constraint tensions (N).
    t: Vec<f64>,
}

impl Plant {
    fn nominal(p: Vector3<f64>) -> Self {
        let g = Geometry::nominal(M);
        let a = g
            .anchors_in_payload_frame()
            .into_iter()
            .map(|a| p + Vector3::from(a))
            .collect();
        Plant {
            sys: SystemParams::nominal(M),
            p,
            r: Matrix3::identity(),
            x_dot: Vector6::zeros(),
            a,
            v: vec![Vector3::zeros(); M],
            rq: vec![Matrix3::identity(); M],
            wq: vec![Vector3::zeros(); M],
            t: vec![0.0; M],
        }
    }

    fn payload(&self) -> &PayloadParams {
        &self.sys.payload
    }

    fn quad(&self) -> &QuadParams {
        &self.sys.quad
    }

    /// Tensions that keep every |a_i - p - b_i| = rho_i (with Baumgarte drift correction), and the
    /// resulting accelerations, for thrusts `f` (N, F_W).
    fn accelerations(&mut self, f: &[Vector3<f64>]) -> (Vector6<f64>, Vec<Vector3<f64>>) {
        let (g, mq) = (self.sys.g, self.quad().mass);
        let pl = self.payload().clone();
        let b_inv = pl.inertia_matrix(&self.r).try_inverse().unwrap();
        let h = pl.gravity(&self.r, g) - pl.coriolis(&self.r, &self.x_dot);
        let omega: Vector3<f64> = self.x_dot.fixed_rows::<3>(3).into_owned();
        let mut w = SMatrix::<f64, 6, M>::zeros();
        let mut rhs = SVector::<f64, M>::zeros();
        for i in 0..M {
            let b = self.r * self.sys.b[i];
            let l = self.a[i] - self.p - b;
            let n = l.normalize();
            let l_dot = self.v[i] - self.x_dot.fixed_rows::<3>(0) - omega.cross(&b);
            let col = wrench_column(&n, &b);
            w.set_column(i, &col);
            let u = f[i] / mq - Vector3::z() * g;
            let c = omega.cross(&omega.cross(&b));
            let (err, err_dot) = (l.norm() - self.sys.rho[i], n.dot(&l_dot));
            let baumgarte = -400.0 * err - 40.0 * err_dot;
            rhs[i] = n.dot(&u) - (col.transpose() * b_inv * h)[0] - n.dot(&c)
                + l_dot.norm_squared() / l.norm()
                - baumgarte;
        }
        let a_mat = SMatrix::<f64, M, M>::identity() / mq + w.transpose() * b_inv * w;
        let t = a_mat.lu().solve(&rhs).unwrap();
        self.t.copy_from_slice(t.as_slice());
        let x_ddot = b_inv * (w * t + h);
        let a_ddot = (0..M)
            .map(|i| {
                let n = (self.a[i] - self.p - self.r * self.sys.b[i]).normalize();
                f[i] / mq - Vector3::z() * g - n * t[i] / mq
            })
            .collect();
        (x_ddot, a_ddot)
    }

    /// Semi-implicit Euler over dt with thrusts and torques held.
    fn advance(&mut self, thrust: &[f64], torque: &[Vector3<f64>], dt: f64) {
        let f: Vec<_> = (0..M)
            .map(|i| self.rq[i] * Vector3::z() * thrust[i])
            .collect();
        let (x_ddot, a_ddot) = self.accelerations(&f);
        self.x_dot += x_ddot * dt;
        let omega: Vector3<f64> = self.x_dot.fixed_rows::<3>(3).into_owned();
        self.p += self.x_dot.fixed_rows::<3>(0) * dt;
        // Exact exponential steps keep the matrices orthonormal up to round-off.
        self.r =
            (Rotation3::new(omega * dt) * Rotation3::from_matrix_unchecked(self.r)).into_inner();
        let quad = self.quad().clone();
        for i in 0..M {
            self.v[i] += a_ddot[i] * dt;
            self.a[i] += self.v[i] * dt;
            let wd = quad.angular_acceleration(&self.wq[i], &torque[i]);
            self.wq[i] += wd * dt;
            self.rq[i] = (Rotation3::from_matrix_unchecked(self.rq[i])
                * Rotation3::new(self.wq[i] * dt))
            .into_inner();
        }
    }
}

/// The FMU model driven through its variable table, as an importer would.
struct Harness {
    fmu: SharedControllerFmu,
    vars: Vec<Variable<SharedControllerFmu>>,
    index: HashMap<String, usize>,
    /// Variable indices resolved once (names are built at set-up only, as in an importer).
    measured: Vec<usize>,
    thrust: Vec<usize>,
    torque: Vec<[usize; 3]>,
}

fn log(_: LogLevel, _: &str) {}

impl Harness {
    fn new() -> Self {
        let ctx = Context::new("closed-loop", None, &log);
        let fmu = SharedControllerFmu::new(&ctx).unwrap();
        let vars = SharedControllerFmu::variables();
        let index: HashMap<String, usize> = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        let at = |name: String| index[&name];
        let mut measured: Vec<usize> = Vec::new();
        for k in 0..3 {
            measured.push(at(sig::payload_position(k)));
            measured.push(at(sig::payload_velocity(k)));
            measured.push(at(sig::payload_angular_velocity(k)));
        }
        measured.extend((0..4).map(|k| at(sig::payload_quaternion(k))));
        for i in 0..M {
            for k in 0..3 {
                measured.push(at(sig::quad_position(i, k)));
                measured.push(at(sig::quad_velocity(i, k)));
                measured.push(at(sig::quad_body_rates(i, k)));
            }
            measured.extend((0..4).map(|k| at(sig::quad_quaternion(i, k))));
        }
        let thrust = (0..M).map(|i| at(sig::quad_thrust(i))).collect();
        let torque = (0..M)
            .map(|i| [0, 1, 2].map(|k| at(sig::quad_torque(i, k))))
            .collect();
        Harness {
            fmu,
            vars,
            index,
            measured,
            thrust,
            torque,
        }
    }

    fn set_string(&mut self, name: &str, x: &str) {
        match &self.vars[self.index[name]].access {
            Access::String { set: Some(set), .. } => set(&mut self.fmu, x.to_string()),
            _ => panic!("{name} is not a settable String"),
        }
    }

    fn fmu_string(&self, name: &str) -> String {
        match &self.vars[self.index[name]].access {
            Access::String { get, .. } => get(&self.fmu),
            _ => panic!("{name} is not a String"),
        }
    }

    fn get(&self, name: &str) -> f64 {
        match &self.vars[self.index[name]].access {
            Access::Real { get, .. } => get(&self.fmu),
            _ => panic!("{name} is not a Real"),
        }
    }

    fn get_int(&self, name: &str) -> i32 {
        match &self.vars[self.index[name]].access {
            Access::Integer { get, .. } => get(&self.fmu),
            _ => panic!("{name} is not an Integer"),
        }
    }

    fn set_at(&mut self, slot: usize, x: f64) {
        match &self.vars[slot].access {
            Access::Real { set: Some(set), .. } => set(&mut self.fmu, x),
            _ => panic!("{} is not a settable Real", self.vars[slot].name),
        }
    }

    fn get_at(&self, slot: usize) -> f64 {
        match &self.vars[slot].access {
            Access::Real { get, .. } => get(&self.fmu),
            _ => panic!("{} is not a Real", self.vars[slot].name),
        }
    }

    /// Sets every measured input, in the order of `self.measured`.
    fn measure(&mut self, plant: &Plant) {
        let mut values = Vec::with_capacity(self.measured.len());
        for k in 0..3 {
            values.extend([plant.p[k], plant.x_dot[k], plant.x_dot[k + 3]]);
        }
        values.extend(quaternion_from_rotation(&plant.r));
        for i in 0..M {
            for k in 0..3 {
                values.extend([plant.a[i][k], plant.v[i][k], plant.wq[i][k]]);
            }
            values.extend(quaternion_from_rotation(&plant.rq[i]));
        }
        for (j, x) in values.into_iter().enumerate() {
            self.set_at(self.measured[j], x);
        }
    }

    fn commands(&self) -> (Vec<f64>, Vec<Vector3<f64>>) {
        let thrust = self.thrust.iter().map(|&j| self.get_at(j)).collect();
        let torque = self
            .torque
            .iter()
            .map(|j| Vector3::new(self.get_at(j[0]), self.get_at(j[1]), self.get_at(j[2])))
            .collect();
        (thrust, torque)
    }
}

/// One record per communication step.
struct Sample {
    t: f64,
    p: Vector3<f64>,
    p_ref: Vector3<f64>,
    v: Vector3<f64>,
    v_ref: Vector3<f64>,
    yaw_err: f64,
    att_err: f64,
    eta_err: f64,
    t_min: f64,
    t_max: f64,
    status: i32,
    clearance: f64,
    ratio_trn: f64,
}

/// Runs the loop for `duration` s with operator commands given as a function of time.
fn run(duration: f64, command: impl Fn(f64) -> ([f64; 3], [f64; 3], f64)) -> Vec<Sample> {
    run_in("", duration, command)
}

/// As [`run`], among the obstacles of `world` (the FMU's `world` parameter).
fn run_in(
    world: &str,
    duration: f64,
    command: impl Fn(f64) -> ([f64; 3], [f64; 3], f64),
) -> Vec<Sample> {
    let ctx = Context::new("closed-loop", None, &log);
    let mut plant = Plant::nominal(Vector3::new(0.0, 0.0, 2.0));
    let mut h = Harness::new();
    let step = 0.002;
    let substeps = 4;
    // Free space: the default world's walls would be around the start pose.
    h.set_string("world", world);
    h.fmu.rebuild(&ctx, 0.0).unwrap();
    h.measure(&plant);
    h.fmu.initialize(&ctx, 0.0).unwrap();
    let mut out = Vec::new();
    let slot = |name: String| h.index[&name];
    let hmn: Vec<(usize, usize)> = (0..3)
        .map(|j| (slot(sig::hmn_velocity(j)), slot(sig::hmn_rpy_rate(j))))
        .collect();
    let eta_slot = slot(sig::HMN_ELEVATION_RATE.to_string());
    let eta_slots: Vec<(usize, usize)> = (0..M)
        .map(|i| {
            (
                slot(format!("cable[{}].eta_meas", i + 1)),
                slot(format!("cable[{}].eta_des", i + 1)),
            )
        })
        .collect();
    for k in 0..(duration / step).round() as usize {
        let t = k as f64 * step;
        let (v, rpy, eta) = command(t);
        for (j, &(sv, sr)) in hmn.iter().enumerate() {
            h.set_at(sv, v[j]);
            h.set_at(sr, rpy[j]);
        }
        h.set_at(eta_slot, eta);
        h.measure(&plant);
        h.fmu.update_outputs(t).unwrap();
        let (thrust, torque) = h.commands();
        let p_ref = Vector3::new(h.get("ref.p[1]"), h.get("ref.p[2]"), h.get("ref.p[3]"));
        let v_ref = Vector3::new(h.get("ref.v[1]"), h.get("ref.v[2]"), h.get("ref.v[3]"));
        let rpy_ref = Vector3::new(
            h.get("ref.rpy[1]"),
            h.get("ref.rpy[2]"),
            h.get("ref.rpy[3]"),
        );
        let r_ref = fmu_controller::model::rotation::rotation_from_rpy(&rpy_ref);
        let eta_err = eta_slots
            .iter()
            .map(|&(meas, des)| (h.get_at(meas) - h.get_at(des)).abs())
            .fold(0.0, f64::max);
        let ts: Vec<f64> = plant.t.clone();
        out.push(Sample {
            t,
            p: plant.p,
            p_ref,
            v: plant.x_dot.fixed_rows::<3>(0).into_owned(),
            v_ref,
            yaw_err: attitude_error(&r_ref, &plant.r).z.abs(),
            att_err: attitude_error(&r_ref, &plant.r).norm(),
            eta_err,
            t_min: ts.iter().copied().fold(f64::INFINITY, f64::min),
            t_max: ts.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            status: h.get_int("tension.status"),
            clearance: h.get("obs.min_clearance"),
            ratio_trn: h.get("dib.ratio_trn"),
        });
        for _ in 0..substeps {
            plant.advance(&thrust, &torque, step / substeps as f64);
        }
        h.fmu.do_step(&ctx, t, step).unwrap();
    }
    out
}

fn after(samples: &[Sample], t0: f64) -> impl Iterator<Item = &Sample> {
    samples.iter().filter(move |s| s.t >= t0)
}

fn max_of(samples: &[Sample], t0: f64, f: impl Fn(&Sample) -> f64) -> f64 {
    after(samples, t0).map(f).fold(0.0, f64::max)
}

#[test]
fn hovers() {
    let samples = run(4.0, |_| ([0.0; 3], [0.0; 3], 0.0));
    let pos = max_of(&samples, 2.0, |s| (s.p - s.p_ref).norm());
    let att = max_of(&samples, 2.0, |s| s.att_err).to_degrees();
    let drift = (samples.last().unwrap().p - Vector3::new(0.0, 0.0, 2.0)).norm();
    let slack = after(&samples, 0.5)
        .map(|s| s.t_min)
        .fold(f64::INFINITY, f64::min);
    let peak = after(&samples, 0.5).map(|s| s.t_max).fold(0.0, f64::max);
    println!("hover: position error {pos:.2e} m, attitude error {att:.3} deg, drift {drift:.2e} m, plant tensions in [{slack:.2}, {peak:.2}] N");
    assert!(pos < 0.01, "position error {pos} m");
    assert!(att < 0.5, "attitude error {att} deg");
    assert!(drift < 0.01);
    assert!(slack > 0.0, "a cable went slack ({slack} N)");
    assert!(samples.iter().all(|s| s.status == 0));
    // Free space: no obstacle term, the DIB passes everything.
    assert!(samples
        .iter()
        .all(|s| s.clearance > 1e3 && s.ratio_trn == 1.0));
}

#[test]
fn follows_a_velocity_command() {
    // 0.3 m/s along x for 5 s, then along y, then stop; V = 0.5 m/s, A = 0.5 m/s^2 in the shaper.
    let samples = run(11.0, |t| {
        let v = if t < 5.0 {
            [0.3, 0.0, 0.0]
        } else if t < 9.0 {
            [0.0, -0.2, 0.1]
        } else {
            [0.0; 3]
        };
        (v, [0.0; 3], 0.0)
    });
    let track = max_of(&samples, 0.0, |s| (s.p - s.p_ref).norm());
    // After the start transient (the quadrotors start level, not at their equilibrium tilt).
    let vel_track = max_of(&samples, 1.0, |s| (s.v - s.v_ref).norm());
    let cruise = after(&samples, 3.0)
        .filter(|s| s.t < 5.0)
        .map(|s| (s.v - Vector3::new(0.3, 0.0, 0.0)).norm())
        .fold(0.0, f64::max);
    let end = samples.last().unwrap();
    println!("velocity command: |p - p_ref| <= {track:.3} m, |v - v_ref| <= {vel_track:.3} m/s, cruise error {cruise:.3} m/s, final v {:.3} m/s", end.v.norm());
    assert!(track < 0.05, "position tracking error {track} m");
    assert!(vel_track < 0.05, "velocity tracking error {vel_track} m/s");
    assert!(cruise < 0.02, "cruise velocity error {cruise} m/s");
    assert!(
        end.v.norm() < 0.02 && (end.p.x - 1.5).abs() < 0.1,
        "final state {:?}",
        end.p
    );
    assert!(after(&samples, 0.5).all(|s| s.t_min > 0.0 && s.status == 0));
}

#[test]
fn follows_yaw_and_elevation_commands() {
    let samples = run(8.0, |t| {
        let yaw = if t < 4.0 { 0.15 } else { 0.0 };
        let eta = if (5.0..7.0).contains(&t) { 0.1 } else { 0.0 };
        ([0.0; 3], [0.0, 0.0, yaw], eta)
    });
    let yaw = max_of(&samples, 0.0, |s| s.yaw_err).to_degrees();
    let att = max_of(&samples, 0.0, |s| s.att_err).to_degrees();
    let eta = max_of(&samples, 0.5, |s| s.eta_err).to_degrees();
    let pos = max_of(&samples, 0.0, |s| (s.p - s.p_ref).norm());
    println!("yaw + elevation: yaw error <= {yaw:.2} deg, attitude error <= {att:.2} deg, elevation error <= {eta:.2} deg, position error <= {pos:.3} m");
    assert!(yaw < 2.0 && att < 3.0, "attitude tracking {att} deg");
    assert!(eta < 3.0, "elevation tracking {eta} deg");
    assert!(pos < 0.05);
    assert!(after(&samples, 0.5).all(|s| s.t_min > 0.0 && s.status == 0));
}

#[test]
fn obstacle_avoidance_stops_short_of_a_wall() {
    // A wall across the path, 2.5 m ahead; the operator keeps pushing towards it at 0.3 m/s.
    let wall = r#"{"obstacles": [{"type": "box", "centre": [3.5, 0.0, 2.0], "half_extents": [0.2, 3.0, 3.0]}]}"#;
    let samples = run_in(wall, 14.0, |_| ([0.3, 0.0, 0.0], [0.0; 3], 0.0));
    let closest = samples
        .iter()
        .map(|s| s.clearance)
        .fold(f64::INFINITY, f64::min);
    let end = samples.last().unwrap();
    let reached = samples
        .iter()
        .map(|s| s.p.x)
        .fold(f64::NEG_INFINITY, f64::max);
    println!("wall: closest clearance {closest:.3} m, payload reached x = {reached:.3} m, final speed {:.3} m/s", end.v.norm());
    // delta_min = 0.1 m is where the potential is unbounded; the system must stay outside it.
    assert!(closest > 0.1, "clearance {closest} m");
    assert!(
        reached < 3.3 - 0.5,
        "the payload sphere got to x = {reached}"
    );
    assert!(end.v.norm() < 0.05, "still moving at {} m/s", end.v.norm());
    assert!(after(&samples, 0.5).all(|s| s.t_min > 0.0));
}

#[test]
fn shipped_worlds_resolve_with_the_interface_rule() {
    // The FMU's resources/ is interface/worlds itself (fmus/shared-controller/Cargo.toml).
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../interface/worlds");
    let resolve = acts_interface::World::resolve;
    assert_eq!(
        resolve("columns.json", Some(&dir)).unwrap().obstacles.len(),
        4
    );
    assert!(resolve("missing.json", Some(&dir)).is_err());
    assert!(resolve("", None).unwrap().obstacles.is_empty());
}

/// The `world` parameter goes through the shared rule: a missing file fails the rebuild (so
/// fmi2EnterInitializationMode) with its path, and the default is the interface's default world.
#[test]
fn world_parameter_uses_the_shared_rule() {
    let ctx = Context::new("world", None, &log);
    let plant = Plant::nominal(Vector3::new(0.0, 0.0, 2.0));
    let mut h = Harness::new();
    let default = h.fmu_string("world");
    assert_eq!(default, acts_interface::world::DEFAULT_WORLD);
    h.set_string("world", "/nonexistent/world.json");
    h.measure(&plant);
    let e = h.fmu.rebuild(&ctx, 0.0).unwrap_err();
    assert!(e.contains("/nonexistent/world.json"), "{e}");
}

/// The world file is read when the `world` parameter changes, not when another fixed
/// parameter does, nor at initialization or at a read in Initialization Mode.
#[test]
fn the_world_file_is_read_only_when_the_parameter_changes() {
    let ctx = Context::new("world", None, &log);
    let plant = Plant::nominal(Vector3::new(0.0, 0.0, 2.0));
    let path = std::env::temp_dir().join(format!("wall-{}.json", std::process::id()));
    let wall = r#"{"obstacles": [{"type": "box", "centre": [3.5, 0.0, 2.0], "half_extents": [0.2, 3.0, 3.0]}]}"#;
    std::fs::write(&path, wall).unwrap();
    let mut h = Harness::new();
    h.set_string("world", path.to_str().unwrap());
    h.fmu.rebuild(&ctx, 0.0).unwrap();
    std::fs::remove_file(&path).unwrap();
    // Gone from here on: another fixed parameter, or the same world set again, reads nothing.
    let v = h.index["shaper.V"];
    h.set_at(v, 0.4);
    h.fmu.rebuild(&ctx, 0.0).unwrap();
    h.set_string("world", path.to_str().unwrap());
    h.fmu.rebuild(&ctx, 0.0).unwrap();
    h.measure(&plant);
    h.fmu.update_outputs(0.0).unwrap();
    h.fmu.initialize(&ctx, 0.0).unwrap();
    h.fmu.do_step(&ctx, 0.0, 0.002).unwrap();
    let clearance = h.get("obs.min_clearance");
    assert!(
        clearance < 4.0,
        "the wall 3.3 m ahead is not seen: {clearance} m"
    );
    // A fresh instance does read it, and finds it gone.
    let mut fresh = Harness::new();
    fresh.set_string("world", path.to_str().unwrap());
    let e = fresh.fmu.rebuild(&ctx, 0.0).unwrap_err();
    assert!(e.contains(path.to_str().unwrap()), "{e}");
}

#[test]
fn declared_output_dependencies_are_complete() {
    // ModelStructure lists, per output, the inputs it reads within a communication point. Perturb
    // each input in turn: every output that moves must have declared that input.
    let ctx = Context::new("dependencies", None, &log);
    let plant = Plant::nominal(Vector3::new(0.0, 0.0, 2.0));
    let mut h = Harness::new();
    h.set_string("world", "");
    h.fmu.rebuild(&ctx, 0.0).unwrap();
    h.measure(&plant);
    h.fmu.initialize(&ctx, 0.0).unwrap();
    h.fmu.do_step(&ctx, 0.0, 0.002).unwrap();
    let inputs: Vec<usize> = (0..h.vars.len())
        .filter(|&j| h.vars[j].causality == fmi_export::Causality::Input)
        .collect();
    let outputs: Vec<usize> = (0..h.vars.len())
        .filter(|&j| {
            h.vars[j].causality == fmi_export::Causality::Output
                && matches!(h.vars[j].access, Access::Real { .. })
        })
        .collect();
    let read = |h: &mut Harness| -> Vec<f64> {
        h.fmu.update_outputs(0.002).unwrap();
        outputs.iter().map(|&j| h.get_at(j)).collect()
    };
    let base = read(&mut h);
    let mut checked = 0;
    for &input in &inputs {
        let x = h.get_at(input);
        h.set_at(input, x + 1e-3);
        let moved = read(&mut h);
        h.set_at(input, x);
        let name = h.vars[input].name.clone();
        for ((&out, a), b) in outputs.iter().zip(&base).zip(&moved) {
            if (a - b).abs() > 1e-9 * (1.0 + a.abs()) {
                let deps = h.vars[out]
                    .depends_on
                    .as_ref()
                    .expect("every output states its dependencies");
                assert!(
                    deps.contains(&name),
                    "{} moved with {name} but does not declare it",
                    h.vars[out].name
                );
                checked += 1;
            }
        }
    }
    println!("{checked} (output, input) dependencies observed, all declared");
    assert!(checked > 100);
}
