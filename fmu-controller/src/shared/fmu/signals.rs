//! The signals of docs/interface.md that `SharedController.fmu` exchanges: the measured state and
//! the operator's commands (inputs, named, united and described by `acts_interface::signals`), the
//! actuator commands (Eq. 43-44) and the haptic wrench (Eq. 47), with the inputs each output reads
//! at its communication point (ModelStructure).

use acts_interface::{signals as sig, M};
use fmi_export::place;
use fmi_export::table::Table;

use super::outputs::slot;
use super::SharedControllerFmu as Fmu;

/// The interface's description of every input of this FMU.
fn catalogue() -> Vec<sig::Signal> {
    sig::measured_state(M)
        .into_iter()
        .chain(sig::operator_commands())
        .collect()
}

/// An input named by the interface, with its unit and description.
fn input<G, S>(t: &mut Table<Fmu>, known: &[sig::Signal], name: String, place: (G, S))
where
    G: for<'a> Fn(&'a Fmu) -> Option<&'a f64> + Send + Sync + 'static,
    S: for<'a> Fn(&'a mut Fmu) -> Option<&'a mut f64> + Send + Sync + 'static,
{
    match known.iter().find(|s| s.name == name) {
        Some(s) => t.input(name, s.unit, s.description.clone(), place),
        None => t.input(name, "1", "", place),
    };
}

/// The measured state: payload pose (p, quaternion w x y z) and twist (v, omega) in F_W; per
/// quadrotor its anchor's position and velocity (F_W), attitude quaternion and body rates.
// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
pub(super) fn measured(t: &mut Table<Fmu>) {
    let known = catalogue();
    for k in 0..3 { input(t, &known, sig::payload_position(k),         place!(s.measured.payload.p[k])); }
    for k in 0..4 { input(t, &known, sig::payload_quaternion(k),       place!(s.payload_q[k])); }
    for k in 0..3 { input(t, &known, sig::payload_velocity(k),         place!(s.measured.payload.x_dot[k])); }
    for k in 0..3 { input(t, &known, sig::payload_angular_velocity(k), place!(s.measured.payload.x_dot[k + 3])); }
    for i in 0..M {
        for k in 0..3 { input(t, &known, sig::quad_position(i, k),   place!(s.measured.quads[i].a[k])); }
        for k in 0..3 { input(t, &known, sig::quad_velocity(i, k),   place!(s.measured.quads[i].a_dot[k])); }
        for k in 0..4 { input(t, &known, sig::quad_quaternion(i, k), place!(s.quad_q[i][k])); }
        for k in 0..3 { input(t, &known, sig::quad_body_rates(i, k), place!(s.measured.quads[i].omega_b[k])); }
    }
}

/// The operator's commands (Section 4.1.1) and the haptic device's velocity q_dot (Eq. 47).
#[rustfmt::skip]
pub(super) fn operator(t: &mut Table<Fmu>) {
    let known = catalogue();
    for k in 0..3 { input(t, &known, sig::hmn_velocity(k), place!(s.operator.p_dot[k])); }
    for k in 0..3 { input(t, &known, sig::hmn_rpy_rate(k), place!(s.operator.rpy_rate[k])); }
    input(t, &known, sig::HMN_ELEVATION_RATE.to_string(), place!(s.operator.eta_rate));
    for k in 0..6 { input(t, &known, sig::haptic_q_dot(k), place!(s.operator.q_dot[k])); }
}

/// Names of the measured payload inputs: pose (p, q) and twist (v, omega).
pub(super) fn payload_inputs(pose: bool, twist: bool) -> Vec<String> {
    let mut out = Vec::new();
    if pose {
        out.extend((0..3).map(sig::payload_position));
        out.extend((0..4).map(sig::payload_quaternion));
    }
    if twist {
        out.extend((0..3).map(sig::payload_velocity));
        out.extend((0..3).map(sig::payload_angular_velocity));
    }
    out
}

/// What t_r reads: the whole measured configuration (W of Eq. 21) and the payload twist (Eq. 35).
pub(super) fn tension_inputs() -> Vec<String> {
    let mut out = payload_inputs(true, true);
    out.extend((0..M).flat_map(|i| (0..3).map(move |k| sig::quad_position(i, k))));
    out
}

/// The unit of component k of a wrench: force (N), then moment (N.m).
pub(super) fn wrench_unit(k: usize) -> &'static str {
    if k < 3 {
        "N"
    } else {
        "N.m"
    }
}

/// What quadrotor i's thrust reads: t_r's inputs and its own velocity and attitude (Eq. 43).
fn thrust_inputs(i: usize) -> Vec<String> {
    let mut out = tension_inputs();
    out.extend((0..3).map(|k| sig::quad_velocity(i, k)));
    out.extend((0..4).map(|k| sig::quad_quaternion(i, k)));
    out
}

/// What quadrotor i's torque reads: its thrust's inputs and its body rates (Eq. 44).
fn torque_inputs(i: usize) -> Vec<String> {
    let mut out = thrust_inputs(i);
    out.extend((0..3).map(|k| sig::quad_body_rates(i, k)));
    out
}

/// What the haptic wrench reads: q_dot, the operator's commands and the payload twist (Eq. 47).
fn haptic_inputs() -> Vec<String> {
    let mut out: Vec<String> = (0..6).map(sig::haptic_q_dot).collect();
    out.extend((0..3).map(sig::hmn_velocity));
    out.extend((0..3).map(sig::hmn_rpy_rate));
    out.extend(payload_inputs(false, true));
    out
}

/// Thrust and torques of every quadrotor (Eq. 43-44), the haptic wrench (Eq. 47).
#[rustfmt::skip]
pub(super) fn commands(t: &mut Table<Fmu>) {
    for i in 0..M {
        let (thrust_deps, torque_deps) = (thrust_inputs(i), torque_inputs(i));
        t.output_slot(sig::quad_thrust(i), "N", "thrust tau_i along body +z (Eq. 43)", &thrust_deps, slot::quad(i));
        for k in 0..3 { t.output_slot(sig::quad_torque(i, k), "N.m", "body torque zeta_i (Eq. 44), NWU body frame", &torque_deps, slot::quad(i) + 1 + k); }
    }
    let haptic_deps = haptic_inputs();
    for k in 0..6 { t.output_slot(sig::haptic_force(k), wrench_unit(k), "haptic wrench tau_HD (Eq. 47)", &haptic_deps, slot::HAPTIC + k); }
}
