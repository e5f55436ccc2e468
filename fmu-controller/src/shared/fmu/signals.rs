//! The signals of docs/interface.md that `SharedController.fmu` exchanges: the measured state and
//! the operator's commands (inputs, named, united and described by `acts_interface::signals`), the
//! actuator commands (Eq. 43-44) and the haptic wrench (Eq. 47), with the inputs each output reads
//! at its communication point (ModelStructure).

use acts_interface::{signals as sig, M};
use fmi_export::place;
use fmi_export::table::Table;

use super::{read, SharedControllerFmu as Fmu};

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
pub(super) fn measured(t: &mut Table<Fmu>) {
    let known = catalogue();
    for k in 0..3 {
        let name = sig::payload_position(k);
        input(t, &known, name, place!(s.measured.payload.p[k]));
    }
    for k in 0..4 {
        let name = sig::payload_quaternion(k);
        input(t, &known, name, place!(s.payload_q[k]));
    }
    for k in 0..6 {
        let name = if k < 3 {
            sig::payload_velocity(k)
        } else {
            sig::payload_angular_velocity(k - 3)
        };
        input(t, &known, name, place!(s.measured.payload.x_dot[k]));
    }
    for i in 0..M {
        for k in 0..3 {
            let name = sig::quad_position(i, k);
            input(t, &known, name, place!(s.measured.quads[i].a[k]));
        }
        for k in 0..3 {
            let name = sig::quad_velocity(i, k);
            input(t, &known, name, place!(s.measured.quads[i].a_dot[k]));
        }
        for k in 0..4 {
            let name = sig::quad_quaternion(i, k);
            input(t, &known, name, place!(s.quad_q[i][k]));
        }
        for k in 0..3 {
            let name = sig::quad_body_rates(i, k);
            input(t, &known, name, place!(s.measured.quads[i].omega_b[k]));
        }
    }
}

/// The operator's commands (Section 4.1.1) and the haptic device's velocity q_dot (Eq. 47).
pub(super) fn operator(t: &mut Table<Fmu>) {
    let known = catalogue();
    for k in 0..3 {
        let name = sig::hmn_velocity(k);
        input(t, &known, name, place!(s.operator.p_dot[k]));
    }
    for k in 0..3 {
        let name = sig::hmn_rpy_rate(k);
        input(t, &known, name, place!(s.operator.rpy_rate[k]));
    }
    let name = sig::HMN_ELEVATION_RATE.to_string();
    input(t, &known, name, place!(s.operator.eta_rate));
    for k in 0..6 {
        let name = sig::haptic_q_dot(k);
        input(t, &known, name, place!(s.operator.q_dot[k]));
    }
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

/// Thrust and torques of every quadrotor (Eq. 43-44), the haptic wrench (Eq. 47).
pub(super) fn commands(t: &mut Table<Fmu>) {
    let tension_deps = tension_inputs();
    for i in 0..M {
        let mut thrust_deps = tension_deps.clone();
        thrust_deps.extend((0..3).map(|k| sig::quad_velocity(i, k)));
        thrust_deps.extend((0..4).map(|k| sig::quad_quaternion(i, k)));
        let mut torque_deps = thrust_deps.clone();
        torque_deps.extend((0..3).map(|k| sig::quad_body_rates(i, k)));
        let text = "thrust tau_i along body +z (Eq. 43)";
        let thrust = read(place!(s.controller.out.commands[i].thrust));
        t.output(sig::quad_thrust(i), "N", text, &thrust_deps, thrust);
        for k in 0..3 {
            let text = "body torque zeta_i (Eq. 44), NWU body frame";
            let torque = read(place!(s.controller.out.commands[i].torque[k]));
            t.output(sig::quad_torque(i, k), "N.m", text, &torque_deps, torque);
        }
    }
    let mut haptic_deps: Vec<String> = (0..6).map(sig::haptic_q_dot).collect();
    haptic_deps.extend((0..3).map(sig::hmn_velocity));
    haptic_deps.extend((0..3).map(sig::hmn_rpy_rate));
    haptic_deps.extend(payload_inputs(false, true));
    for k in 0..6 {
        let unit = if k < 3 { "N" } else { "N.m" };
        let text = "haptic wrench tau_HD (Eq. 47)";
        let tau_hd = read(place!(s.controller.out.haptic[k]));
        t.output(sig::haptic_force(k), unit, text, &haptic_deps, tau_hd);
    }
}
