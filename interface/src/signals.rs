//! Names, units and frames of every signal exchanged between the controller, the plant and the
//! operator, as FMI 2.0 structured names (`variableNamingConvention="structured"`).
//!
//! Index arguments are 0-based Rust indices (`i` in 0..m for a quadrotor or cable, `k` in 0..3 for a
//! vector component, 0..4 for a quaternion component); the names are 1-based as FMI arrays are:
//! `quad_position(2, 0)` is `quad[3].p[1]`. Names are built at set-up only, never per step.

/// One scalar signal: its FMI name, unit (FMI unit name) and what it means.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Signal {
    pub name: String,
    pub unit: &'static str,
    pub description: String,
}

const AXES: [&str; 3] = ["x", "y", "z"];
const QUAT: [&str; 4] = ["w", "x", "y", "z"];

fn axis(k: usize) -> &'static str {
    AXES.get(k).copied().unwrap_or("?")
}

fn quat(k: usize) -> &'static str {
    QUAT.get(k).copied().unwrap_or("?")
}

/// Payload position p (m), F_W: the origin of F_P (the payload's centre of mass).
pub fn payload_position(k: usize) -> String {
    format!("payload.p[{}]", k + 1)
}
/// Payload attitude quaternion (w, x, y, z), unit norm, rotating F_P coordinates into F_W (W R_P).
pub fn payload_quaternion(k: usize) -> String {
    format!("payload.q[{}]", k + 1)
}
/// Payload linear velocity p_dot (m/s), F_W.
pub fn payload_velocity(k: usize) -> String {
    format!("payload.v[{}]", k + 1)
}
/// Payload angular velocity omega (rad/s), expressed in F_W.
pub fn payload_angular_velocity(k: usize) -> String {
    format!("payload.omega[{}]", k + 1)
}
/// Quadrotor i position a_i (m), F_W: its centre of mass.
pub fn quad_position(i: usize, k: usize) -> String {
    format!("quad[{}].p[{}]", i + 1, k + 1)
}
/// Quadrotor i velocity a_i_dot (m/s), F_W.
pub fn quad_velocity(i: usize, k: usize) -> String {
    format!("quad[{}].v[{}]", i + 1, k + 1)
}
/// Quadrotor i attitude quaternion (w, x, y, z) of its NWU body frame, body -> world (W R_Qi).
pub fn quad_quaternion(i: usize, k: usize) -> String {
    format!("quad[{}].q[{}]", i + 1, k + 1)
}
/// Quadrotor i body rates ^Qi omega_Qi (rad/s), expressed in its NWU body frame.
pub fn quad_body_rates(i: usize, k: usize) -> String {
    format!("quad[{}].omega[{}]", i + 1, k + 1)
}
/// Quadrotor i total thrust tau_i (N) along +z of its body frame, Eq. 23.
pub fn quad_thrust(i: usize) -> String {
    format!("quad[{}].thrust", i + 1)
}
/// Quadrotor i body torque zeta_i (N.m), body frame, Eq. 24.
pub fn quad_torque(i: usize, k: usize) -> String {
    format!("quad[{}].torque[{}]", i + 1, k + 1)
}
/// External disturbance force on the payload's centre of mass (N), F_W: a plant input for the
/// robustness tests of the paper's Section 5.2 ([`crate::disturbances`]); not wired to the controller.
pub fn payload_disturbance(k: usize) -> String {
    format!("payload.f_ext[{}]", k + 1)
}
/// External disturbance force on quadrotor i's centre of mass (N), F_W (as [`payload_disturbance`]).
pub fn quad_disturbance(i: usize, k: usize) -> String {
    format!("quad[{}].f_ext[{}]", i + 1, k + 1)
}
/// Cable i tension t_i (N) as measured by the plant (>= 0; 0 when slack). For plots and checks.
pub fn cable_tension(i: usize) -> String {
    format!("cable[{}].tension", i + 1)
}

/// Operator's translational velocity command p_dot_hmn (m/s), F_W (Section 4.1.1).
pub fn hmn_velocity(k: usize) -> String {
    format!("hmn.v[{}]", k + 1)
}
/// Operator's roll-pitch-yaw rate command nu_dot_hmn = (phi_dot, theta_dot, psi_dot) (rad/s).
pub fn hmn_rpy_rate(k: usize) -> String {
    format!("hmn.rpy_rate[{}]", k + 1)
}
/// Operator's elevation rate ^P eta_dot_hmn (rad/s), broadcast to every cable (Section 4.1.1).
pub const HMN_ELEVATION_RATE: &str = "hmn.eta_rate";
/// Haptic device configuration velocity q_dot (6 components, Eq. 45-47; units of q per s).
pub fn haptic_q_dot(k: usize) -> String {
    format!("haptic.q_dot[{}]", k + 1)
}
/// Haptic control wrench tau_HD (6 components, Eq. 47), rendered by the device.
pub fn haptic_force(k: usize) -> String {
    format!("haptic.tau[{}]", k + 1)
}

fn signal(name: String, unit: &'static str, description: String) -> Signal {
    Signal {
        name,
        unit,
        description,
    }
}

/// The measured state the plant outputs and the controller reads, in this order: payload p, q, v,
/// omega; then per quadrotor p, v, q, omega.
pub fn measured_state(m: usize) -> Vec<Signal> {
    let mut out = Vec::with_capacity(13 + 13 * m);
    for k in 0..3 {
        out.push(signal(
            payload_position(k),
            "m",
            format!("payload position {}, world frame", axis(k)),
        ));
    }
    for k in 0..4 {
        out.push(signal(
            payload_quaternion(k),
            "1",
            format!(
                "payload attitude quaternion {} (w,x,y,z), payload -> world",
                quat(k)
            ),
        ));
    }
    for k in 0..3 {
        out.push(signal(
            payload_velocity(k),
            "m/s",
            format!("payload velocity {}, world frame", axis(k)),
        ));
    }
    for k in 0..3 {
        out.push(signal(
            payload_angular_velocity(k),
            "rad/s",
            format!("payload angular velocity {}, world frame", axis(k)),
        ));
    }
    for i in 0..m {
        let q = i + 1;
        for k in 0..3 {
            out.push(signal(
                quad_position(i, k),
                "m",
                format!("quadrotor {q} position {}, world frame", axis(k)),
            ));
        }
        for k in 0..3 {
            out.push(signal(
                quad_velocity(i, k),
                "m/s",
                format!("quadrotor {q} velocity {}, world frame", axis(k)),
            ));
        }
        for k in 0..4 {
            out.push(signal(
                quad_quaternion(i, k),
                "1",
                format!(
                    "quadrotor {q} attitude quaternion {} (w,x,y,z), NWU body -> world",
                    quat(k)
                ),
            ));
        }
        for k in 0..3 {
            out.push(signal(
                quad_body_rates(i, k),
                "rad/s",
                format!(
                    "quadrotor {q} body rate about body {}, NWU body frame",
                    axis(k)
                ),
            ));
        }
    }
    out
}

/// The commands the controller outputs and the plant reads: per quadrotor thrust, then torque.
pub fn actuator_commands(m: usize) -> Vec<Signal> {
    let mut out = Vec::with_capacity(4 * m);
    for i in 0..m {
        let q = i + 1;
        out.push(signal(
            quad_thrust(i),
            "N",
            format!("quadrotor {q} thrust along body +z"),
        ));
        for k in 0..3 {
            out.push(signal(
                quad_torque(i, k),
                "N.m",
                format!("quadrotor {q} torque about body {}", axis(k)),
            ));
        }
    }
    out
}

/// Plant diagnostics (not read by the controller): measured cable tensions.
pub fn plant_diagnostics(m: usize) -> Vec<Signal> {
    (0..m)
        .map(|i| {
            signal(
                cable_tension(i),
                "N",
                format!("cable {} tension (0 when slack)", i + 1),
            )
        })
        .collect()
}

/// The operator's inputs to the controller (Section 4.1.1, Eq. 46-47).
pub fn operator_commands() -> Vec<Signal> {
    let mut out = Vec::with_capacity(13);
    for k in 0..3 {
        out.push(signal(
            hmn_velocity(k),
            "m/s",
            format!("commanded payload velocity {}, world frame", axis(k)),
        ));
    }
    for (k, angle) in ["roll", "pitch", "yaw"].iter().enumerate() {
        out.push(signal(
            hmn_rpy_rate(k),
            "rad/s",
            format!("commanded payload {angle} rate (Z-Y-X Euler angles)"),
        ));
    }
    out.push(signal(
        HMN_ELEVATION_RATE.to_string(),
        "rad/s",
        "commanded cable elevation rate, payload frame, all cables".to_string(),
    ));
    for k in 0..6 {
        let (unit, what) = if k < 3 {
            ("m/s", "tip linear")
        } else {
            ("rad/s", "tip angular")
        };
        out.push(signal(
            haptic_q_dot(k),
            unit,
            format!("haptic device {what} velocity q_dot[{}]", k + 1),
        ));
    }
    out
}

/// The haptic wrench the controller outputs to the device (Eq. 47): force (N) then torque (N.m).
pub fn haptic_commands() -> Vec<Signal> {
    (0..6)
        .map(|k| {
            let (unit, what) = if k < 3 {
                ("N", "force")
            } else {
                ("N.m", "torque")
            };
            signal(
                haptic_force(k),
                unit,
                format!("haptic feedback {what} tau_HD[{}]", k + 1),
            )
        })
        .collect()
}
