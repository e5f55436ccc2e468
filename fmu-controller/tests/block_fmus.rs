//! The static block FMUs of Fig. 5 (`HapticFeedback`, `QuadrotorController`,
//! `TaskSpaceController`, `AnchorReferences`, `DynamicInputBoundary`) through the export layer's FMI functions, each against the Rust component
//! `SharedController` calls: the same random parameters and inputs give bit-identical outputs,
//! after a set and after a doStep; a step allocates nothing; ModelStructure is exact (an output changes with an input iff it
//! declares it); a saved state restores the outputs.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use acts_interface::geometry::{
    attachment_point, cable_direction, nominal_azimuth, ELEVATION_NOMINAL,
};
use acts_interface::M;
use acts_test_support::alloc::Counting;
use common::blocks::{
    assert_bits, check_dependencies, compare, dependencies_are_exact, named, outputs, quaternion,
    set_all, state_restores, steps_without_allocating, vec3, vec6, TRIALS,
};
use common::random::Rng;
use common::step;
use fmi_export::harness::Harness;
use fmu_controller::blocks::anchor_references::AnchorReferencesFmu;
use fmu_controller::blocks::dynamic_input_boundary::{DynamicInputBoundaryFmu, Inputs};
use fmu_controller::blocks::haptic_feedback::HapticFeedbackFmu;
use fmu_controller::blocks::quadrotor_controller::QuadrotorControllerFmu;
use fmu_controller::blocks::task_space_controller::TaskSpaceControllerFmu;
use fmu_controller::control::{
    JointSpaceController, JointSpaceGains, PayloadReference, PayloadState, TaskSpaceController,
    TaskSpaceGains, UavReference, UavState,
};
use fmu_controller::haptic::HapticController;
use fmu_controller::input_shaper::Saturation;
use fmu_controller::model::rotation::rotation_from_quaternion;
use fmu_controller::model::{PayloadParams, QuadParams};
use fmu_controller::reference::{
    anchor_reference, CableReference, Dib, DibParams, PayloadReference as TrajectorySample, Reading,
};
use nalgebra::{Matrix3, Vector3, Vector6};

// Counted per thread: the other tests of this binary run at the same time.
#[global_allocator]
static A: Counting = Counting;

// ---- HapticFeedback (Eq. 47) ----

fn haptic_inputs(rng: &mut Rng) -> (Vector6<f64>, Vector6<f64>, Vector6<f64>) {
    (vec6(rng, 2.0), vec6(rng, 1.0), vec6(rng, 1.0))
}

fn haptic_named(
    q_dot: &Vector6<f64>,
    hmn: &Vector6<f64>,
    x_dot: &Vector6<f64>,
) -> Vec<(String, f64)> {
    let mut out = named("haptic.q_dot[#]", q_dot.as_slice());
    out.extend(named("p_dot_hmn[#]", &hmn.as_slice()[..3]));
    out.extend(named("omega_hmn[#]", &hmn.as_slice()[3..]));
    out.extend(named("payload.v[#]", &x_dot.as_slice()[..3]));
    out.extend(named("payload.omega[#]", &x_dot.as_slice()[3..]));
    out
}

#[test]
fn haptic_feedback_is_the_library_haptic_controller() {
    let gains = HapticController { k1: 0.37, k2: 3.1 };
    let parameters = vec![
        ("haptic.k1".to_string(), gains.k1),
        ("haptic.k2".to_string(), gains.k2),
    ];
    compare::<HapticFeedbackFmu>(&parameters, |rng| {
        let (q_dot, hmn, x_dot) = haptic_inputs(rng);
        let expected = gains.wrench(&q_dot, &hmn, &x_dot);
        (
            haptic_named(&q_dot, &hmn, &x_dot),
            expected.as_slice().to_vec(),
        )
    });
}

#[test]
fn haptic_feedback_retunes_between_steps() {
    let mut h = Harness::<HapticFeedbackFmu>::instantiate("test", None).unwrap();
    h.initialize(0.0, None).unwrap();
    let mut rng = Rng(3);
    let (q_dot, hmn, x_dot) = haptic_inputs(&mut rng);
    set_all(&mut h, &haptic_named(&q_dot, &hmn, &x_dot));
    let default = HapticController::default();
    assert_bits(
        &outputs(&mut h),
        default.wrench(&q_dot, &hmn, &x_dot).as_slice(),
        "default gains",
    );
    step(&mut h, 0.0, 0.002);
    h.set_real("haptic.k2", 0.5).unwrap();
    let retuned = HapticController { k2: 0.5, ..default };
    assert_bits(
        &outputs(&mut h),
        retuned.wrench(&q_dot, &hmn, &x_dot).as_slice(),
        "retuned",
    );
}

#[test]
fn haptic_feedback_dependencies_and_state() {
    let inputs = |rng: &mut Rng| {
        let (q_dot, hmn, x_dot) = haptic_inputs(rng);
        haptic_named(&q_dot, &hmn, &x_dot)
    };
    dependencies_are_exact::<HapticFeedbackFmu>(&[], inputs);
    steps_without_allocating::<HapticFeedbackFmu>(inputs);
    state_restores::<HapticFeedbackFmu>(inputs);
}

#[test]
fn haptic_feedback_refuses_a_zero_information_gain() {
    let mut h = Harness::<HapticFeedbackFmu>::instantiate("test", None).unwrap();
    h.set_real("haptic.k2", 0.0).unwrap();
    h.enter_initialization_mode().unwrap();
    assert!(h.exit_initialization_mode().is_err());
}

// ---- QuadrotorController (Eq. 43-44) ----

fn quad_parameters() -> (QuadParams, JointSpaceGains, f64, Vec<(String, f64)>) {
    let quad = QuadParams {
        mass: 0.61,
        inertia: Vector3::new(0.0071, 0.0069, 0.013),
    };
    let gains = JointSpaceGains {
        k1: 7.0,
        k2: 13.0,
        kp: 350.0,
        kd: 37.0,
        max_tilt: 0.6,
    };
    let g = 9.79;
    let mut named_ = vec![("quad.mass".to_string(), quad.mass), ("g".to_string(), g)];
    named_.extend(named("quad.inertia[#]", quad.inertia.as_slice()));
    for (name, x) in [
        ("k1", gains.k1),
        ("k2", gains.k2),
        ("kp", gains.kp),
        ("kd", gains.kd),
        ("max_tilt", gains.max_tilt),
    ] {
        named_.push((format!("joint.{name}"), x));
    }
    (quad, gains, g, named_)
}

struct QuadInputs {
    reference: UavReference,
    p: Vector3<f64>,
    v: Vector3<f64>,
    q: [f64; 4],
    omega: Vector3<f64>,
    n: Vector3<f64>,
    t_r: f64,
}

fn quad_inputs(rng: &mut Rng) -> QuadInputs {
    let reference = UavReference {
        a: vec3(rng, 3.0),
        a_dot: vec3(rng, 1.0),
        a_ddot: vec3(rng, 1.0),
        yaw: rng.uniform(-3.0, 3.0),
    };
    QuadInputs {
        reference,
        p: vec3(rng, 3.0),
        v: vec3(rng, 1.0),
        q: quaternion(rng),
        omega: vec3(rng, 2.0),
        n: rng.unit_vector(),
        t_r: rng.uniform(0.0, 10.0),
    }
}

/// Random inputs near hover (f_i within 50 deg of vertical), where no saturation of Eq. 43-44 is
/// active.
fn near_hover(rng: &mut Rng) -> QuadInputs {
    let mut x = quad_inputs(rng);
    x.reference.a = x.p + vec3(rng, 0.1);
    x.reference.a_dot = x.v + vec3(rng, 0.1);
    x.reference.a_ddot = vec3(rng, 0.5);
    x.t_r = rng.uniform(0.5, 2.0);
    x
}

fn quad_named(x: &QuadInputs) -> Vec<(String, f64)> {
    let r = &x.reference;
    let mut out = named("a_ref[#]", r.a.as_slice());
    out.extend(named("a_dot_ref[#]", r.a_dot.as_slice()));
    out.extend(named("a_ddot_ref[#]", r.a_ddot.as_slice()));
    out.push(("yaw_ref".to_string(), r.yaw));
    out.extend(named("quad.p[#]", x.p.as_slice()));
    out.extend(named("quad.v[#]", x.v.as_slice()));
    out.extend(named("quad.q[#]", &x.q));
    out.extend(named("quad.omega[#]", x.omega.as_slice()));
    out.extend(named("n[#]", x.n.as_slice()));
    out.push(("t_r".to_string(), x.t_r));
    out
}

#[test]
fn quadrotor_controller_is_the_library_joint_space_controller() {
    let (quad, gains, g, parameters) = quad_parameters();
    let controller = JointSpaceController { quad, gains, g };
    compare::<QuadrotorControllerFmu>(&parameters, |rng| {
        let x = quad_inputs(rng);
        let state = UavState {
            a: x.p,
            a_dot: x.v,
            r: rotation_from_quaternion(x.q),
            omega_b: x.omega,
        };
        let c = controller.command(&x.reference, &state, &x.n, x.t_r);
        let mut expected = vec![c.thrust];
        expected.extend(c.torque.iter());
        expected.extend(c.rpy_ref.iter());
        (quad_named(&x), expected)
    });
}

#[test]
fn quadrotor_controller_dependencies_and_state() {
    // No tilt saturation at the test point: a clamped angle would hide a dependency.
    let mut parameters = quad_parameters().3;
    parameters.push(("joint.max_tilt".to_string(), 1.57));
    dependencies_are_exact::<QuadrotorControllerFmu>(&parameters, |rng| {
        quad_named(&near_hover(rng))
    });
    let inputs = |rng: &mut Rng| quad_named(&quad_inputs(rng));
    steps_without_allocating::<QuadrotorControllerFmu>(inputs);
    state_restores::<QuadrotorControllerFmu>(inputs);
}

// ---- TaskSpaceController (Eq. 35) ----

fn payload_parameters() -> (PayloadParams, TaskSpaceGains, f64, Vec<(String, f64)>) {
    let payload = PayloadParams {
        mass: 1.3,
        inertia_c: Matrix3::from_diagonal(&Vector3::new(0.11, 0.13, 0.2)),
        c_p: Vector3::new(0.02, -0.03, 0.05),
    };
    let gains = TaskSpaceGains {
        k1: Vector6::new(3.0, 4.0, 5.0, 14.0, 15.0, 16.0),
        k2: Vector6::new(2.0, 3.0, 4.0, 50.0, 60.0, 70.0),
    };
    let g = 9.81;
    let mut named_ = vec![
        ("payload.mass".to_string(), payload.mass),
        ("g".to_string(), g),
    ];
    named_.extend(named("payload.inertia[#]", &[0.11, 0.13, 0.2]));
    named_.extend(named("payload.c[#]", payload.c_p.as_slice()));
    named_.extend(named("task.K1[#]", gains.k1.as_slice()));
    named_.extend(named("task.K2[#]", gains.k2.as_slice()));
    (payload, gains, g, named_)
}

fn payload_inputs(rng: &mut Rng) -> (PayloadReference, PayloadState, [f64; 4]) {
    let r_ref = rotation_from_quaternion(quaternion(rng));
    let reference = PayloadReference {
        p: vec3(rng, 3.0),
        r: r_ref,
        x_dot: vec6(rng, 1.0),
        x_ddot: vec6(rng, 1.0),
    };
    let q = quaternion(rng);
    let state = PayloadState {
        p: vec3(rng, 3.0),
        r: rotation_from_quaternion(q),
        x_dot: vec6(rng, 1.0),
    };
    (reference, state, q)
}

fn payload_named(
    reference: &PayloadReference,
    state: &PayloadState,
    q: &[f64; 4],
) -> Vec<(String, f64)> {
    let mut out = named("p_ref[#]", reference.p.as_slice());
    for r in 0..3 {
        for c in 0..3 {
            out.push((format!("R_ref[{},{}]", r + 1, c + 1), reference.r[(r, c)]));
        }
    }
    out.extend(named("x_dot_ref[#]", reference.x_dot.as_slice()));
    out.extend(named("x_ddot_ref[#]", reference.x_ddot.as_slice()));
    out.extend(named("payload.p[#]", state.p.as_slice()));
    out.extend(named("payload.q[#]", q));
    out.extend(named("payload.v[#]", &state.x_dot.as_slice()[..3]));
    out.extend(named("payload.omega[#]", &state.x_dot.as_slice()[3..]));
    out
}

#[test]
fn task_space_controller_is_the_library_task_space_controller() {
    let (payload, gains, g, parameters) = payload_parameters();
    let controller = TaskSpaceController { payload, gains, g };
    compare::<TaskSpaceControllerFmu>(&parameters, |rng| {
        let (reference, state, q) = payload_inputs(rng);
        let expected = controller.wrench(&reference, &state);
        (
            payload_named(&reference, &state, &q),
            expected.as_slice().to_vec(),
        )
    });
}

#[test]
fn task_space_controller_dependencies_and_state() {
    let parameters = payload_parameters().3;
    let inputs = |rng: &mut Rng| {
        let (reference, state, q) = payload_inputs(rng);
        payload_named(&reference, &state, &q)
    };
    dependencies_are_exact::<TaskSpaceControllerFmu>(&parameters, inputs);
    steps_without_allocating::<TaskSpaceControllerFmu>(inputs);
    state_restores::<TaskSpaceControllerFmu>(inputs);
}

// ---- AnchorReferences (Eq. 2, 4, 5) ----

fn formation(rng: &mut Rng) -> (Vec<Vector3<f64>>, f64, Vec<(String, f64)>) {
    let b_p: Vec<_> = (0..M).map(|_| vec3(rng, 0.5)).collect();
    let rho = 1.37;
    let mut named_ = vec![("cable.length".to_string(), rho)];
    for (i, b) in b_p.iter().enumerate() {
        named_.extend(named(&format!("cable[{}].b[#]", i + 1), b.as_slice()));
    }
    (b_p, rho, named_)
}

fn trajectory_sample(rng: &mut Rng) -> (TrajectorySample, Vec<CableReference>) {
    let zero = Vector3::zeros();
    let x = TrajectorySample {
        p: vec3(rng, 3.0),
        p_dot: vec3(rng, 1.0),
        p_ddot: vec3(rng, 1.0),
        r: rotation_from_quaternion(quaternion(rng)),
        rpy: zero,
        omega: vec3(rng, 1.0),
        omega_dot: vec3(rng, 1.0),
        saturation_trn: Saturation::None,
        saturation_rot: Saturation::None,
    };
    let cables = (0..M)
        .map(|_| CableReference {
            n: rng.unit_vector(),
            n_dot: vec3(rng, 1.0),
            n_ddot: vec3(rng, 1.0),
            ..CableReference::default()
        })
        .collect();
    (x, cables)
}

fn anchors_named(x: &TrajectorySample, cables: &[CableReference]) -> Vec<(String, f64)> {
    let mut out = named("p_ref[#]", x.p.as_slice());
    for r in 0..3 {
        for c in 0..3 {
            out.push((format!("R_ref[{},{}]", r + 1, c + 1), x.r[(r, c)]));
        }
    }
    out.extend(named("x_dot_ref[#]", x.x_dot().as_slice()));
    out.extend(named("x_ddot_ref[#]", x.x_ddot().as_slice()));
    for (i, c) in cables.iter().enumerate() {
        let i = i + 1;
        out.extend(named(&format!("cable[{i}].n_ref[#]"), c.n.as_slice()));
        out.extend(named(
            &format!("cable[{i}].n_dot_ref[#]"),
            c.n_dot.as_slice(),
        ));
        out.extend(named(
            &format!("cable[{i}].n_ddot_ref[#]"),
            c.n_ddot.as_slice(),
        ));
    }
    out
}

#[test]
fn anchor_references_are_the_library_anchor_references() {
    let (b_p, rho, parameters) = formation(&mut Rng(11));
    compare::<AnchorReferencesFmu>(&parameters, |rng| {
        let (x, cables) = trajectory_sample(rng);
        let mut expected = Vec::new();
        for (b, c) in b_p.iter().zip(&cables) {
            let a = anchor_reference(&x, b, rho, c);
            for v in [a.chi, a.chi_dot, a.chi_ddot] {
                expected.extend(v.iter());
            }
        }
        (anchors_named(&x, &cables), expected)
    });
}

#[test]
fn anchor_references_dependencies_and_state() {
    let parameters = formation(&mut Rng(11)).2;
    let inputs = |rng: &mut Rng| {
        let (x, cables) = trajectory_sample(rng);
        anchors_named(&x, &cables)
    };
    dependencies_are_exact::<AnchorReferencesFmu>(&parameters, inputs);
    steps_without_allocating::<AnchorReferencesFmu>(inputs);
    state_restores::<AnchorReferencesFmu>(inputs);
}

// ---- DynamicInputBoundary (Eq. 31-34) ----

/// eps, both tension bounds, the hover wrench's mass and gravity, the attachment points; `reading`
/// 0 (box) or 1 (LP).
fn dib_parameters(reading: i32) -> (DibParams, Vec<Vector3<f64>>, Vec<(String, f64)>) {
    let (m_p, g, t_min, t_max) = (1.1, 9.8, 0.3, 9.0);
    let params = DibParams {
        eps_trn: 0.9,
        eps_rot: 0.85,
        reading: if reading == 0 {
            Reading::Box
        } else {
            Reading::Lp
        },
        ..DibParams::nominal(m_p, g, t_min, t_max)
    };
    let b_p: Vec<_> = (0..M)
        .map(|i| Vector3::from(attachment_point(i, M)))
        .collect();
    let mut named_ = vec![
        ("dib.eps_trn".to_string(), params.eps_trn),
        ("dib.eps_rot".to_string(), params.eps_rot),
        ("dib.reading".to_string(), f64::from(reading)),
        ("tension.t_min".to_string(), t_min),
        ("tension.t_max".to_string(), t_max),
        ("payload.mass".to_string(), m_p),
        ("g".to_string(), g),
    ];
    for (i, b) in b_p.iter().enumerate() {
        named_.extend(named(&format!("cable[{}].b[#]", i + 1), b.as_slice()));
    }
    (params, b_p, named_)
}

/// N_des the nominal formation turned by R_ref, N_ref deformed from it by up to `deform`.
fn dib_inputs(rng: &mut Rng, deform: f64) -> Inputs {
    let q = [
        1.0,
        rng.uniform(-0.2, 0.2),
        rng.uniform(-0.2, 0.2),
        rng.uniform(-1.0, 1.0),
    ];
    let r_ref = rotation_from_quaternion(q);
    let n_des: Vec<_> = (0..M)
        .map(|i| r_ref * Vector3::from(cable_direction(ELEVATION_NOMINAL, nominal_azimuth(i, M))))
        .collect();
    let n_ref = n_des
        .iter()
        .map(|n| (n + vec3(rng, deform)).normalize())
        .collect();
    Inputs {
        p_dot_hmn: vec3(rng, 0.5),
        p_dot_obs: vec3(rng, 0.1),
        omega_hmn: vec3(rng, 0.3),
        r_ref,
        n_ref,
        n_des,
    }
}

fn dib_named(x: &Inputs) -> Vec<(String, f64)> {
    let mut out = named("p_dot_hmn[#]", x.p_dot_hmn.as_slice());
    out.extend(named("p_dot_obs[#]", x.p_dot_obs.as_slice()));
    out.extend(named("omega_hmn[#]", x.omega_hmn.as_slice()));
    for r in 0..3 {
        for c in 0..3 {
            out.push((format!("R_ref[{},{}]", r + 1, c + 1), x.r_ref[(r, c)]));
        }
    }
    for i in 0..M {
        out.extend(named(
            &format!("cable[{}].n_ref[#]", i + 1),
            x.n_ref[i].as_slice(),
        ));
        out.extend(named(
            &format!("cable[{}].n_des[#]", i + 1),
            x.n_des[i].as_slice(),
        ));
    }
    out
}

/// The library's DIB on the same problems as the FMU: first the FMU's start values (its LPs are
/// built at the parameter change and first solve those at initialization), then each trial.
/// Returns how often Eq. 33 and 34 blocked.
fn dib_against_library(reading: i32) -> (usize, usize) {
    let (params, b_p, parameters) = dib_parameters(reading);
    let mut dib = Dib::new(params, M).unwrap();
    let vertical = vec![Vector3::z(); M];
    let zero = Vector3::zeros();
    dib.filter(&zero, &zero, &vertical, &vertical, &b_p);
    let mut blocked = (0, 0);
    compare::<DynamicInputBoundaryFmu>(&parameters, |rng| {
        let x = dib_inputs(rng, 0.4);
        let b: Vec<_> = b_p.iter().map(|b| x.r_ref * b).collect();
        let v = x.p_dot_hmn + x.p_dot_obs;
        let o = dib.filter(&v, &x.omega_hmn, &x.n_ref, &x.n_des, &b);
        blocked.0 += usize::from(o.blocked_trn);
        blocked.1 += usize::from(o.blocked_rot);
        let mut expected: Vec<f64> = o.p_dot.iter().chain(o.omega.iter()).copied().collect();
        expected.extend([o.ratio_trn, o.ratio_rot]);
        expected.extend([o.blocked_trn, o.blocked_rot].map(|b| f64::from(u8::from(b))));
        (dib_named(&x), expected)
    });
    blocked
}

#[test]
fn dynamic_input_boundary_is_the_library_dib_in_both_readings() {
    for reading in [0, 1] {
        let (trn, rot) = dib_against_library(reading);
        // Both outcomes of Eq. 33 and of Eq. 34 occur among the trials.
        assert!(
            trn > 0 && trn < TRIALS,
            "reading {reading}: {trn} of {TRIALS} blocked (trn)"
        );
        assert!(
            rot > 0 && rot < TRIALS,
            "reading {reading}: {rot} of {TRIALS} blocked (rot)"
        );
    }
}

#[test]
fn dynamic_input_boundary_dependencies_and_state() {
    let inputs = |rng: &mut Rng| dib_named(&dib_inputs(rng, 0.4));
    // Eq. 33-34 are piecewise: a perturbation may leave a blocked command blocked, so only
    // "changes only through declared inputs" is checked; in the box reading, which has no memory
    // (the LP's last bits depend on the problems solved before, see the block's documentation).
    check_dependencies::<DynamicInputBoundaryFmu>(&dib_parameters(0).2, inputs, false);
    steps_without_allocating::<DynamicInputBoundaryFmu>(inputs);
    state_restores::<DynamicInputBoundaryFmu>(inputs);
}

#[test]
fn dynamic_input_boundary_refuses_an_unknown_reading() {
    let mut h = Harness::<DynamicInputBoundaryFmu>::instantiate("test", None).unwrap();
    h.set_integer("dib.reading", 2).unwrap();
    assert!(h.enter_initialization_mode().is_err());
}
