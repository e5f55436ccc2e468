//! The block FMUs of the reference chain (`HumanInputs`, `ObstacleAvoidance`, `InternalMotion`,
//! `PayloadTrajectory`) and `MeasuredConfiguration`, through the export layer's FMI functions,
//! each against the Rust component `SharedController` calls: the same parameters and inputs give
//! bit-identical outputs (the blocks with memory sample by sample over hundreds of steps at
//! h = T, beside the component stepped as the reference chain steps it); a step allocates nothing;
//! ModelStructure declares what each output reads; a saved state restores the outputs.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use acts_interface::geometry::attachment_point;
use acts_interface::{World, M};
use acts_test_support::alloc::Counting;
use common::blocks::{
    assert_bits, check_dependencies, compare, dependencies_are_exact, named, outputs, quaternion,
    set_all, state_restores, steps_without_allocating, vec3,
};
use common::random::Rng;
use common::step;
use fmi_export::harness::Harness;
use fmi_export::Model;
use fmu_controller::blocks::human_inputs::HumanInputsFmu;
use fmu_controller::blocks::internal_motion::InternalMotionFmu;
use fmu_controller::blocks::measured_configuration::MeasuredConfigurationFmu;
use fmu_controller::blocks::obstacle_avoidance::ObstacleAvoidanceFmu;
use fmu_controller::blocks::payload_trajectory::PayloadTrajectoryFmu;
use fmu_controller::input_shaper::{RangeLimiter, RangeState};
use fmu_controller::inputs::{HumanCommand, ObstacleAvoidance};
use fmu_controller::model::kinematics::{cable_from_anchor, wrench_matrix_into};
use fmu_controller::model::rotation::{
    rotation_from_quaternion, rotation_from_rpy, rpy_from_rotation,
};
use fmu_controller::reference::internal_motion::PayloadAttitude;
use fmu_controller::reference::spherical::direction;
use fmu_controller::reference::{InternalMotionGenerator, PayloadReference, PayloadTrajectory};
use fmu_controller::shared::SharedParams;
use nalgebra::{DMatrix, Matrix3, Vector3};

// Counted per thread: the other tests of this binary run at the same time.
#[global_allocator]
static A: Counting = Counting;

/// The controller's sample time and the closed loop's step (s).
const T: f64 = 0.002;
/// Samples compared for each block with memory.
const SAMPLES: usize = 600;

fn rotation(rng: &mut Rng) -> Matrix3<f64> {
    rotation_from_quaternion(quaternion(rng))
}

fn matrix_named(pattern: &str, r: &Matrix3<f64>) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    for i in 0..3 {
        for j in 0..3 {
            let name = pattern.replacen('#', &(i + 1).to_string(), 1);
            out.push((name.replacen('#', &(j + 1).to_string(), 1), r[(i, j)]));
        }
    }
    out
}

fn cables_named(pattern: &str, v: &[Vector3<f64>]) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    for (i, x) in v.iter().enumerate() {
        let name = pattern.replacen('#', &(i + 1).to_string(), 1);
        out.extend(named(&name, x.as_slice()));
    }
    out
}

/// A block with memory stepped at h = T beside its component: at every communication point the
/// outputs (before the step) must be the component's sample, bit for bit.
fn side_by_side<M: Model>(
    h: &mut Harness<M>,
    mut sample: impl FnMut(&mut Rng, usize) -> (Vec<(String, f64)>, Vec<f64>),
) {
    h.initialize(0.0, None).unwrap();
    let mut rng = Rng(21);
    for k in 0..SAMPLES {
        let (inputs, expected) = sample(&mut rng, k);
        set_all(h, &inputs);
        assert_bits(&outputs(h), &expected, &format!("sample {k}"));
        step(h, k as f64 * T, T);
    }
}

// ---- HumanInputs (Sec. 4.1.1) ----

fn human_inputs(rng: &mut Rng) -> (HumanCommand, Matrix3<f64>, Vec<(String, f64)>) {
    let cmd = HumanCommand {
        p_dot: vec3(rng, 0.5),
        v_dot: vec3(rng, 0.3),
        eta_dot: rng.uniform(-0.2, 0.2),
    };
    let r = rotation(rng);
    let mut named_inputs = named("hmn.v[#]", cmd.p_dot.as_slice());
    named_inputs.extend(named("hmn.rpy_rate[#]", cmd.v_dot.as_slice()));
    named_inputs.push(("hmn.eta_rate".into(), cmd.eta_dot));
    named_inputs.extend(matrix_named("R_ref[#,#]", &r));
    (cmd, r, named_inputs)
}

#[test]
fn human_inputs_are_the_library_conversion() {
    compare::<HumanInputsFmu>(&[], |rng| {
        let (cmd, r, inputs) = human_inputs(rng);
        let x = cmd.to_inputs(&rpy_from_rotation(&r));
        let mut expected = x.p_dot.as_slice().to_vec();
        expected.extend(x.omega.as_slice());
        expected.push(x.eta_dot);
        (inputs, expected)
    });
    let inputs = |rng: &mut Rng| human_inputs(rng).2;
    dependencies_are_exact::<HumanInputsFmu>(&[], inputs);
    steps_without_allocating::<HumanInputsFmu>(inputs);
    state_restores::<HumanInputsFmu>(inputs);
}

// ---- MeasuredConfiguration (Eq. 1, 21) ----

struct Configuration {
    p: Vector3<f64>,
    q: [f64; 4],
    a: Vec<Vector3<f64>>,
    n_ref: Vec<Vector3<f64>>,
}

fn configuration(rng: &mut Rng) -> Configuration {
    let p = vec3(rng, 3.0);
    let q = quaternion(rng);
    let r = rotation_from_quaternion(q);
    let a = (0..M)
        .map(|i| p + r * Vector3::from(attachment_point(i, M)) + rng.unit_vector())
        .collect();
    let n_ref = (0..M).map(|_| rng.unit_vector()).collect();
    Configuration { p, q, a, n_ref }
}

fn configuration_named(c: &Configuration) -> Vec<(String, f64)> {
    let mut out = named("payload.p[#]", c.p.as_slice());
    out.extend(named("payload.q[#]", &c.q));
    out.extend(cables_named("quad[#].p[#]", &c.a));
    out.extend(cables_named("cable[#].n_ref[#]", &c.n_ref));
    out
}

/// What `SharedController::evaluate` computes first: n_i (Eq. 1) and W (Eq. 21), column-major.
fn library_configuration(c: &Configuration) -> Vec<f64> {
    let r = rotation_from_quaternion(c.q);
    let b: Vec<Vector3<f64>> = (0..M)
        .map(|i| r * Vector3::from(attachment_point(i, M)))
        .collect();
    let n: Vec<Vector3<f64>> = (0..M)
        .map(|i| {
            cable_from_anchor(&c.a[i], &c.p, &b[i])
                .map(|(n, _)| n)
                .unwrap_or(c.n_ref[i])
        })
        .collect();
    let mut w = DMatrix::zeros(6, M);
    wrench_matrix_into(&n, &b, &mut w);
    let mut out: Vec<f64> = n.iter().flat_map(|n| n.iter().copied()).collect();
    out.extend(w.iter());
    out
}

#[test]
fn measured_configuration_is_what_the_shared_controller_computes() {
    compare::<MeasuredConfigurationFmu>(&[], |rng| {
        let c = configuration(rng);
        (configuration_named(&c), library_configuration(&c))
    });
    // A quadrotor at its attachment point: its cable takes n_ref,i, as in SharedController.
    compare::<MeasuredConfigurationFmu>(&[], |rng| {
        let mut c = configuration(rng);
        let r = rotation_from_quaternion(c.q);
        c.a[3] = c.p + r * Vector3::from(attachment_point(3, M));
        let expected = library_configuration(&c);
        assert_eq!(expected[9..12], c.n_ref[3].as_slice()[..]);
        (configuration_named(&c), expected)
    });
    let inputs = |rng: &mut Rng| configuration_named(&configuration(rng));
    // n_ref,i counts only for a cable of zero length: declared, so checked as sufficient.
    check_dependencies::<MeasuredConfigurationFmu>(&[], inputs, false);
    steps_without_allocating::<MeasuredConfigurationFmu>(inputs);
    state_restores::<MeasuredConfigurationFmu>(inputs);
}

// ---- PayloadTrajectory (Sec. 4.2.3, App. A) ----

fn payload_outputs(x: &PayloadReference) -> Vec<f64> {
    let mut out = x.p.as_slice().to_vec();
    out.extend(x.r.transpose().iter()); // row by row
    for k in 0..6 {
        out.push(x.x_dot()[k]);
        out.push(x.x_ddot()[k]);
    }
    out.extend(x.rpy.iter());
    out
}

/// Commands that saturate both shapers and the tilt limit now and then.
fn dib_command(rng: &mut Rng, k: usize) -> (Vector3<f64>, Vector3<f64>) {
    let phase = (k / 100) as f64;
    (vec3(rng, 0.4) * phase.cos(), vec3(rng, 0.4) * phase.sin())
}

fn dib_named(v: &Vector3<f64>, w: &Vector3<f64>) -> Vec<(String, f64)> {
    let mut out = named("p_dot_DIB[#]", v.as_slice());
    out.extend(named("omega_DIB[#]", w.as_slice()));
    out
}

#[test]
fn payload_trajectory_is_the_library_payload_trajectory() {
    let p_0 = Vector3::new(15.0, -2.0, 4.0);
    let q_0 = quaternion(&mut Rng(3));
    let params = SharedParams::nominal(M).generator().payload;
    let mut library = PayloadTrajectory::new(params, p_0, rotation_from_quaternion(q_0)).unwrap();
    let mut h = Harness::<PayloadTrajectoryFmu>::instantiate("test", None).unwrap();
    let mut start = named("payload.p[#]", p_0.as_slice());
    start.extend(named("payload.q[#]", &q_0));
    set_all(&mut h, &start);
    side_by_side(&mut h, |rng, k| {
        let (v, w) = dib_command(rng, k);
        let expected = payload_outputs(&library.sample(&v, &w));
        (dib_named(&v, &w), expected)
    });
    // After initialization the start inputs are not read: no output declares them, and none moves.
    let inputs = |rng: &mut Rng| {
        let (v, w) = dib_command(rng, 150);
        let mut x = dib_named(&v, &w);
        x.extend(named("payload.p[#]", vec3(rng, 3.0).as_slice()));
        x.extend(named("payload.q[#]", &quaternion(rng)));
        x
    };
    dependencies_are_exact::<PayloadTrajectoryFmu>(&[], inputs);
    steps_without_allocating::<PayloadTrajectoryFmu>(inputs);
    state_restores::<PayloadTrajectoryFmu>(inputs);
}

// ---- InternalMotion (Eq. 29-30 with Eq. 49) ----

struct AttitudeSample {
    eta_dot: f64,
    att: PayloadAttitude,
    omega_obs: Vec<Vector3<f64>>,
    omega_dot_obs: Vec<Vector3<f64>>,
}

fn attitude_sample(rng: &mut Rng, k: usize) -> AttitudeSample {
    let yaw = 0.3 * (k as f64 * T).sin();
    AttitudeSample {
        eta_dot: if (k / 150).is_multiple_of(2) {
            0.2
        } else {
            -0.15
        },
        att: PayloadAttitude {
            r: rotation_from_rpy(&Vector3::new(0.05, -0.04, yaw)),
            omega: vec3(rng, 0.2),
            omega_dot: vec3(rng, 0.5),
        },
        omega_obs: (0..M).map(|_| vec3(rng, 0.05)).collect(),
        omega_dot_obs: (0..M).map(|_| vec3(rng, 0.1)).collect(),
    }
}

fn attitude_named(x: &AttitudeSample) -> Vec<(String, f64)> {
    let mut out = vec![("eta_dot_hmn".to_string(), x.eta_dot)];
    out.extend(matrix_named("R_ref[#,#]", &x.att.r));
    for k in 0..3 {
        out.push((format!("x_dot_ref[{}]", k + 4), x.att.omega[k]));
        out.push((format!("x_ddot_ref[{}]", k + 4), x.att.omega_dot[k]));
    }
    for i in 0..M {
        out.extend(named(
            &format!("cable[{}].omega_obs[#]", i + 1),
            x.omega_obs[i].as_slice(),
        ));
        let dot = format!("cable[{}].omega_dot_obs[#]", i + 1);
        out.extend(named(&dot, x.omega_dot_obs[i].as_slice()));
    }
    out
}

#[test]
fn internal_motion_is_the_library_internal_motion_with_its_shaper() {
    let q_0 = quaternion(&mut Rng(4));
    let params = SharedParams::nominal(M);
    let g = params.generator();
    let r_0 = rotation_from_quaternion(q_0);
    let n_0: Vec<Vector3<f64>> = params
        .azimuths
        .iter()
        .map(|a| r_0 * direction(params.eta_0, *a))
        .collect();
    let mut shaper = RangeLimiter::new(g.elevation, RangeState::at_rest(params.eta_0)).unwrap();
    let mut library = InternalMotionGenerator::new(g.internal, &params.azimuths, &n_0).unwrap();
    let mut h = Harness::<InternalMotionFmu>::instantiate("test", None).unwrap();
    set_all(&mut h, &named("payload.q[#]", &q_0));
    side_by_side(&mut h, |rng, k| {
        let x = attitude_sample(rng, k);
        let eta = shaper.sample(x.eta_dot);
        let cables = library.step(&x.att, &eta, &x.omega_obs, &x.omega_dot_obs);
        let mut expected = Vec::new();
        for c in cables {
            for v in [&c.n, &c.n_dot, &c.n_ddot, &c.n_des] {
                expected.extend(v.iter());
            }
        }
        expected.push(eta.eta_des);
        (attitude_named(&x), expected)
    });
    let inputs = |rng: &mut Rng| attitude_named(&attitude_sample(rng, 40));
    check_dependencies::<InternalMotionFmu>(&[], inputs, false);
    steps_without_allocating::<InternalMotionFmu>(inputs);
    state_restores::<InternalMotionFmu>(inputs);
}

// ---- ObstacleAvoidance (Eq. 27-28) ----

/// The reference system among the columns of `columns.json`, swept in yaw past them.
fn reference_system(rng: &mut Rng, k: usize) -> (Vector3<f64>, Matrix3<f64>, Vec<Vector3<f64>>) {
    let params = SharedParams::nominal(M);
    let yaw = 0.8 * k as f64 / SAMPLES as f64 + rng.uniform(-0.01, 0.01);
    let r = rotation_from_rpy(&Vector3::new(0.02, -0.03, yaw));
    let eta = rng.uniform(0.6, 1.0);
    let n = params
        .azimuths
        .iter()
        .map(|a| r * direction(eta, *a))
        .collect();
    (Vector3::new(0.0, 0.0, 4.0) + vec3(rng, 0.1), r, n)
}

fn reference_named(p: &Vector3<f64>, r: &Matrix3<f64>, n: &[Vector3<f64>]) -> Vec<(String, f64)> {
    let mut out = named("p_ref[#]", p.as_slice());
    out.extend(matrix_named("R_ref[#,#]", r));
    out.extend(cables_named("cable[#].n_ref[#]", n));
    out
}

fn obstacle_outputs(o: &ObstacleAvoidance) -> Vec<f64> {
    let mut out = o.p_dot_obs().as_slice().to_vec();
    out.extend(o.p_ddot_obs().iter());
    for (w, w_dot) in o.omega_obs().iter().zip(o.omega_dot_obs()) {
        out.extend(w.iter());
        out.extend(w_dot.iter());
    }
    out.push(o.min_clearance());
    out
}

#[test]
fn obstacle_avoidance_is_the_library_obstacle_avoidance() {
    let params = SharedParams::nominal(M);
    let world = World::resolve("columns.json", None).unwrap();
    let s = &params.system;
    let mut library =
        ObstacleAvoidance::new(params.obstacles, &world.obstacles, &s.b, &s.rho).unwrap();
    let mut h = Harness::<ObstacleAvoidanceFmu>::instantiate("test", None).unwrap();
    h.set_string("world", "columns.json").unwrap();
    let mut active = 0;
    side_by_side(&mut h, |rng, k| {
        let (p, r, n) = reference_system(rng, k);
        library.update(&p, &r, &n);
        let expected = obstacle_outputs(&library);
        active += usize::from(expected[6..6 + 6 * M].iter().any(|x| *x != 0.0));
        (reference_named(&p, &r, &n), expected)
    });
    // The sweep brings cables within the potential's range: Eq. 28 is not only zeros here.
    assert!(
        active > SAMPLES / 4,
        "{active} of {SAMPLES} samples with omega_obs != 0"
    );
    let inputs = |rng: &mut Rng| {
        let (p, r, n) = reference_system(rng, SAMPLES / 2);
        reference_named(&p, &r, &n)
    };
    // Beyond delta_max the potential is zero: a declared input may leave an output unchanged.
    check_dependencies::<ObstacleAvoidanceFmu>(&[], inputs, false);
    steps_without_allocating::<ObstacleAvoidanceFmu>(inputs);
    state_restores::<ObstacleAvoidanceFmu>(inputs);
}
