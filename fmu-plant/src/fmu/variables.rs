//! The FMU's variables, in value-reference order. Signal names the controller reads or writes come
//! from `acts_interface::signals` (one source); plant-only names (parameters, truth, diagnostics)
//! are defined here.

use acts_interface::signals as sig;
use acts_interface::M;
use fmi_export::place;
use fmi_export::table::{indexed, Table, NO_INPUTS};
use fmi_export::Variable;

use super::CablePlantFmu;
use crate::outputs::slot;
use crate::physics::ContactCounts;

type T = Table<CablePlantFmu>;

const XYZ: [&str; 3] = ["x", "y", "z"];

pub(super) fn all() -> Vec<Variable<CablePlantFmu>> {
    let mut t = T::new();
    payload_params(&mut t);
    cable_params(&mut t);
    airframe_params(&mut t);
    run_params(&mut t);
    inputs(&mut t);
    measured(&mut t, "");
    measured(&mut t, "truth.");
    diagnostics(&mut t);
    t.into_vec()
}

/// The payload box.
// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn payload_params(t: &mut T) {
    t.fixed("payload.mass", "kg", "payload mass m_P (uniform box)", place!(s.params.payload_mass)).min(1e-6);
    for (k, ax) in XYZ.iter().enumerate() { t.fixed(indexed("payload.size[#]", &[k]), "m", format!("payload box edge along {ax} of F_P"), place!(s.params.payload_size[k])).min(1e-6); }
}

const CABLE_MODEL: &str = "cable model: 0 rigid rope (rapier rope joint, snaps taut), 1 elastic \
                           (unilateral spring-damper, EA and damping below)";

/// The cable model; per cable: attachment point ^P b_i, length rho_i, initial azimuth and
/// elevation (Eq. 26).
#[rustfmt::skip]
fn cable_params(t: &mut T) {
    t.fixed("cable.model",   "",    CABLE_MODEL,                                                                place!(s.params.cable_model));
    t.fixed("cable.EA",      "N",   "elastic cable axial stiffness EA per unit strain (k_i = EA / rho_i, N/m)", place!(s.params.cable_ea)).min(1e-6);
    t.fixed("cable.damping", "N.s/m", "elastic cable axial damping c (t_i = k_i x_i + c x_i_dot, >= 0)",        place!(s.params.cable_damping)).min(0.0);
    for i in 0..M {
        let n = i + 1;
        for (k, ax) in XYZ.iter().enumerate() { t.fixed(indexed("cable[#].b[#]", &[i, k]), "m", format!("cable {n} attachment point B_i, {ax} in F_P"), place!(s.params.cables[i].b[k])); }
        t.fixed(indexed("cable[#].length", &[i]),    "m",   format!("cable {n} length rho_i"),                            place!(s.params.cables[i].length)).min(1e-3);
        t.fixed(indexed("cable[#].alpha", &[i]),     "rad", format!("cable {n} initial azimuth alpha_i in F_P (Eq. 26)"), place!(s.params.cables[i].azimuth));
        t.fixed(indexed("cable[#].eta", &[i]),       "rad", format!("cable {n} initial elevation eta_i in F_P (Eq. 26)"), place!(s.params.cables[i].elevation));
    }
}

/// The quadrotor airframe: mass, inertia, anchor, collision shape, saturations.
#[rustfmt::skip]
fn airframe_params(t: &mut T) {
    t.fixed("quad.mass", "kg", "quadrotor mass m_i", place!(s.params.quad.mass)).min(1e-6);
    for (k, ax) in XYZ.iter().enumerate() {
        t.fixed(indexed("quad.inertia[#]", &[k]),    "kg.m2", format!("quadrotor principal inertia about body {ax}"), place!(s.params.quad.inertia[k])).min(1e-9);
        t.fixed(indexed("quad.torque_max[#]", &[k]), "N.m",   format!("quadrotor torque saturation about body {ax}"), place!(s.params.quad.torque_max[k])).min(0.0);
    }
    t.fixed("quad.anchor_offset",     "m", "cable anchor distance below the centre of mass (body -z)", place!(s.params.quad.anchor_offset));
    t.fixed("quad.radius",            "m", "quadrotor collision cylinder radius",                      place!(s.params.quad.radius)).min(1e-6);
    t.fixed("quad.half_height",       "m", "quadrotor collision cylinder half height",                 place!(s.params.quad.half_height)).min(1e-6);
    t.fixed("quad.thrust_min",        "N", "thrust saturation, lower",                                 place!(s.params.quad.thrust_min));
    t.fixed("quad.thrust_max",        "N", "thrust saturation, upper",                                 place!(s.params.quad.thrust_max));
}

const HOVER_ATTITUDE: &str = "start the quadrotors tilted along their static hover thrust, the \
                              system in equilibrium (default); false: level";
const WORLD: &str =
    "obstacles and start pose, the same world as the controller's: a file in the FMU's \
                     resources (default.json, columns.json) or an absolute path, inline JSON \
                     starting with {, or empty for none (docs/interface.md)";

/// Gravity, noise, start pose, stepping, seed and world.
#[rustfmt::skip]
fn run_params(t: &mut T) {
    t.fixed("g",                      "m/s2",  "gravitational acceleration g (along -z of F_W)", place!(s.params.gravity));
    t.fixed("noise.position",         "m",     "std dev of the position noise",                  place!(s.params.noise.position)).min(0.0);
    t.fixed("noise.angle",            "rad",   "std dev of the roll-pitch-yaw noise",            place!(s.params.noise.angle)).min(0.0);
    t.fixed("noise.velocity",         "m/s",   "std dev of the linear velocity noise",           place!(s.params.noise.velocity)).min(0.0);
    t.fixed("noise.angular_velocity", "rad/s", "std dev of the angular velocity noise",          place!(s.params.noise.angular_velocity)).min(0.0);
    for (k, ax) in XYZ.iter().enumerate() { t.fixed(indexed("start.p[#]", &[k]), "m", format!("initial payload position {ax} (used when world is empty)"), place!(s.params.start.position[k])); }
    t.fixed("start.yaw",            "rad", "initial payload yaw (used when world is empty)", place!(s.params.start.yaw));
    t.fixed("substeps",             "",    "rapier steps per communication step",            place!(s.params.substeps));
    t.fixed("solver_iterations",    "",    "rapier solver substeps per rapier step",         place!(s.params.solver_iterations));
    t.fixed("pgs_iterations",       "",    "rapier Gauss-Seidel sweeps per solver substep",  place!(s.params.pgs_iterations));
    t.fixed("seed",                 "",    "seed of the measurement noise",                  place!(s.params.seed));
    t.fixed("start.hover_attitude", "",    HOVER_ATTITUDE,                                   place!(s.params.hover_attitude));
    t.fixed("world",                "",    WORLD,                                            place!(s.params.world)).shared_with_peers();
}

/// Thrust tau_i and torque zeta_i (Eq. 23, 24), disturbance forces.
#[rustfmt::skip]
fn inputs(t: &mut T) {
    for i in 0..M {
        let n = i + 1;
        t.input(sig::quad_thrust(i), "N", format!("quadrotor {n} thrust tau_i along body +z (Eq. 23)"), place!(s.inputs.thrust[i]));
        for (k, ax) in XYZ.iter().enumerate() { t.input(sig::quad_torque(i, k), "N.m", format!("quadrotor {n} body torque zeta_i about body {ax} (Eq. 24)"), place!(s.inputs.torque[i][k])); }
    }
    for (k, ax) in XYZ.iter().enumerate() { t.input(sig::payload_disturbance(k), "N", format!("disturbance force on the payload, {ax} in F_W"), place!(s.inputs.f_payload[k])); }
    for i in 0..M {
        for (k, ax) in XYZ.iter().enumerate() { t.input(sig::quad_disturbance(i, k), "N", format!("disturbance force on quadrotor {}, {ax} in F_W", i + 1), place!(s.inputs.f_quad[i][k])); }
    }
}

/// One body's outputs under `base` (the interface's name of the body, e.g. `quad[3]`): its p, q,
/// v, omega (F_W for the payload, body rates for a quadrotor) and our roll-pitch-yaw, under
/// `prefix` ("" measured, "truth." noise-free), at the slots from `at` on (`outputs::slot`).
#[rustfmt::skip]
fn body(t: &mut T, prefix: &str, base: &str, body_rates: bool, at: usize) {
    let what = if prefix.is_empty() { "measured" } else { "true" };
    let frame = if body_rates { "body frame" } else { "F_W" };
    let name = |part: &str, k: usize| indexed(&format!("{prefix}{base}.{part}[#]"), &[k]);
    for k in 0..3 { t.output_slot(name("p", k),     "m",     format!("{what} {base} position, F_W"),                              NO_INPUTS, at + slot::P + k); }
    for k in 0..4 { t.output_slot(name("q", k),     "1",     format!("{what} {base} attitude quaternion (w,x,y,z), body -> F_W"), NO_INPUTS, at + slot::Q + k); }
    for k in 0..3 { t.output_slot(name("v", k),     "m/s",   format!("{what} {base} velocity, F_W"),                              NO_INPUTS, at + slot::V + k); }
    for k in 0..3 { t.output_slot(name("omega", k), "rad/s", format!("{what} {base} angular velocity, {frame}"),                  NO_INPUTS, at + slot::OMEGA + k); }
    for k in 0..3 { t.output_slot(name("rpy", k),   "rad",   format!("{what} {base} roll-pitch-yaw (Z-Y-X)"),                     NO_INPUTS, at + slot::RPY + k); }
}

/// The payload's and every quadrotor's outputs, measured (`prefix` "") or true ("truth.").
fn measured(t: &mut T, prefix: &str) {
    let truth = !prefix.is_empty();
    let base = |name: String| name.trim_end_matches(".p[1]").to_string();
    body(
        t,
        prefix,
        &base(sig::payload_position(0)),
        false,
        slot::body(truth, 0),
    );
    for i in 0..M {
        let at = slot::body(truth, 1 + i);
        body(t, prefix, &base(sig::quad_position(i, 0)), true, at);
    }
}

/// A contact count as an FMI Integer (saturated).
fn contacts(s: &CablePlantFmu, count: fn(&ContactCounts) -> u64) -> i32 {
    i32::try_from(count(&s.out.contacts)).unwrap_or(i32::MAX)
}

/// Cable tensions and slack, clearances to the obstacles, contact counts.
#[rustfmt::skip]
fn diagnostics(t: &mut T) {
    for i in 0..M {
        let n = i + 1;
        let at = slot::cable(i);
        t.output_slot(sig::cable_tension(i),                  "N", format!("cable {n} tension, mean over the last step (0 when slack)"), NO_INPUTS, at);
        t.output_slot(indexed("cable[#].tension_peak", &[i]), "N", format!("cable {n} peak tension in the last step"),                   NO_INPUTS, at + 1);
        t.output_slot(indexed("cable[#].stretch", &[i]),      "m", format!("cable {n} length minus rho_i (negative: sagging)"),          NO_INPUTS, at + 2);
        t.output(indexed("cable[#].slack", &[i]),             "",  format!("cable {n} slack"),                                           NO_INPUTS, move |s| s.out.cables.get(i).is_some_and(|c| c.slack));
    }
    t.output_slot("clearance.payload", "m", "minimum distance payload <-> obstacles", NO_INPUTS, slot::CLEARANCE_PAYLOAD);
    for i in 0..M {
        let n = i + 1;
        t.output_slot(indexed("clearance.quad[#]", &[i]),  "m", format!("minimum distance quadrotor {n} <-> obstacles"),       NO_INPUTS, slot::clearance_quad(i));
        t.output_slot(indexed("clearance.cable[#]", &[i]), "m", format!("minimum distance cable {n} (segment) <-> obstacles"), NO_INPUTS, slot::clearance_cable(i));
    }
    t.output_slot("clearance.min",          "m", "minimum distance system <-> obstacles (1000 without obstacles)",              NO_INPUTS, slot::CLEARANCE_MIN);
    t.output("contacts",                    "",  "contacts started so far (payload, quadrotors, obstacles)",                    NO_INPUTS, |s| contacts(s, |c| c.total));
    t.output("contacts_with_obstacles",     "",  "contacts started so far between the payload or a quadrotor and an obstacle", NO_INPUTS, |s| contacts(s, |c| c.obstacles));
    t.output("contacts_between_quadrotors", "",  "contacts started so far between two quadrotors",                              NO_INPUTS, |s| contacts(s, |c| c.quadrotors));
    t.output("contacts_quadrotor_payload",  "",  "contacts started so far between a quadrotor and the payload",                 NO_INPUTS, |s| contacts(s, |c| c.payload_quadrotor));
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod tests {
    use super::*;
    use fmi_export::Causality;

    /// Every slot of `Outputs::reals` is exactly one Real output's, and every Real output has one:
    /// fmi2GetReal reads them all from the slice.
    #[test]
    fn real_outputs_fill_the_slots() {
        let vars = all();
        let mut slots: Vec<usize> = vars.iter().filter_map(|v| v.slot).collect();
        let reals = vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .filter(|v| matches!(v.access, fmi_export::Access::Real { .. }))
            .count();
        assert_eq!(slots.len(), reals, "a Real output without a slot");
        slots.sort_unstable();
        assert_eq!(slots, (0..slot::REALS).collect::<Vec<_>>());
    }

    /// The interface's names, units and causalities are the FMU's: one source, no second copy.
    #[test]
    fn interface_signals_are_declared() {
        let vars = all();
        let find = |name: &str| vars.iter().find(|v| v.name == name);
        let mut names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
        names.sort_unstable();
        let n = names.len();
        names.dedup();
        assert_eq!(n, names.len(), "duplicate variable names");
        for s in sig::measured_state(M)
            .iter()
            .chain(&sig::plant_diagnostics(M))
        {
            let v = find(&s.name).unwrap_or_else(|| panic!("missing output {}", s.name));
            assert_eq!(v.causality, Causality::Output, "{}", s.name);
            let unit = v.unit.as_deref().unwrap_or("1");
            assert_eq!(unit, s.unit, "{}", s.name);
            let truth = format!("truth.{}", s.name);
            if !s.name.starts_with("cable") {
                assert!(find(&truth).is_some(), "missing {truth}");
            }
        }
        for s in sig::actuator_commands(M) {
            let v = find(&s.name).unwrap_or_else(|| panic!("missing input {}", s.name));
            assert_eq!(v.causality, Causality::Input, "{}", s.name);
            assert_eq!(v.unit.as_deref(), Some(s.unit), "{}", s.name);
        }
    }
}
