//! The FMU's variables, in value-reference order. Signal names the controller reads or writes come
//! from `acts_interface::signals` (one source); plant-only names (parameters, truth, diagnostics)
//! are defined here.

use acts_interface::signals as sig;
use acts_interface::M;
use fmi_export::place;
use fmi_export::table::{indexed, Table, NO_INPUTS};
use fmi_export::Variable;

use super::CablePlantFmu;
use crate::physics::ContactCounts;
use crate::truth::BodyState;

type T = Table<CablePlantFmu>;

const XYZ: [&str; 3] = ["x", "y", "z"];

/// Component k of an output vector (NaN if there is none).
fn at<const N: usize>(a: &[f64; N], k: usize) -> f64 {
    a.get(k).copied().unwrap_or(f64::NAN)
}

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
fn payload_params(t: &mut T) {
    let text = "payload mass m_P (uniform box)";
    t.fixed("payload.mass", "kg", text, place!(s.params.payload_mass))
        .min(1e-6);
    for (k, ax) in XYZ.iter().enumerate() {
        let name = indexed("payload.size[#]", &[k]);
        let text = format!("payload box edge along {ax} of F_P");
        t.fixed(name, "m", text, place!(s.params.payload_size[k]))
            .min(1e-6);
    }
}

/// Per cable: attachment point ^P b_i, length rho_i, initial azimuth and elevation (Eq. 26).
fn cable_params(t: &mut T) {
    for i in 0..M {
        let n = i + 1;
        for (k, ax) in XYZ.iter().enumerate() {
            let name = indexed("cable[#].b[#]", &[i, k]);
            let text = format!("cable {n} attachment point B_i, {ax} in F_P");
            t.fixed(name, "m", text, place!(s.params.cables[i].b[k]));
        }
        let name = indexed("cable[#].length", &[i]);
        let text = format!("cable {n} length rho_i");
        t.fixed(name, "m", text, place!(s.params.cables[i].length))
            .min(1e-3);
        let name = indexed("cable[#].azimuth", &[i]);
        let text = format!("cable {n} initial azimuth alpha_i in F_P (Eq. 26)");
        t.fixed(name, "rad", text, place!(s.params.cables[i].azimuth));
        let name = indexed("cable[#].elevation", &[i]);
        let text = format!("cable {n} initial elevation eta_i in F_P (Eq. 26)");
        t.fixed(name, "rad", text, place!(s.params.cables[i].elevation));
    }
}

/// The quadrotor airframe: mass, inertia, anchor, collision shape, saturations.
fn airframe_params(t: &mut T) {
    let text = "quadrotor mass m_i";
    t.fixed("airframe.mass", "kg", text, place!(s.params.quad.mass))
        .min(1e-6);
    for (k, ax) in XYZ.iter().enumerate() {
        let name = indexed("airframe.inertia[#]", &[k]);
        let text = format!("quadrotor principal inertia about body {ax}");
        t.fixed(name, "kg.m2", text, place!(s.params.quad.inertia[k]))
            .min(1e-9);
        let name = indexed("airframe.torque_max[#]", &[k]);
        let text = format!("quadrotor torque saturation about body {ax}");
        t.fixed(name, "N.m", text, place!(s.params.quad.torque_max[k]))
            .min(0.0);
    }
    let name = "airframe.anchor_offset";
    let text = "cable anchor distance below the centre of mass (body -z)";
    t.fixed(name, "m", text, place!(s.params.quad.anchor_offset));
    let name = "airframe.radius";
    let text = "quadrotor collision cylinder radius";
    t.fixed(name, "m", text, place!(s.params.quad.radius))
        .min(1e-6);
    let name = "airframe.half_height";
    let text = "quadrotor collision cylinder half height";
    t.fixed(name, "m", text, place!(s.params.quad.half_height))
        .min(1e-6);
    let name = "airframe.thrust_min";
    let text = "thrust saturation, lower";
    t.fixed(name, "N", text, place!(s.params.quad.thrust_min));
    let name = "airframe.thrust_max";
    let text = "thrust saturation, upper";
    t.fixed(name, "N", text, place!(s.params.quad.thrust_max));
}

/// Gravity, noise, start pose, stepping, seed and world.
fn run_params(t: &mut T) {
    let text = "gravitational acceleration g (along -z of F_W)";
    t.fixed("gravity", "m/s2", text, place!(s.params.gravity));
    let name = "noise.position";
    let text = "std dev of the position noise";
    t.fixed(name, "m", text, place!(s.params.noise.position))
        .min(0.0);
    let name = "noise.angle";
    let text = "std dev of the roll-pitch-yaw noise";
    t.fixed(name, "rad", text, place!(s.params.noise.angle))
        .min(0.0);
    let name = "noise.velocity";
    let text = "std dev of the linear velocity noise";
    t.fixed(name, "m/s", text, place!(s.params.noise.velocity))
        .min(0.0);
    let name = "noise.angular_velocity";
    let text = "std dev of the angular velocity noise";
    t.fixed(name, "rad/s", text, place!(s.params.noise.angular_velocity))
        .min(0.0);
    for (k, ax) in XYZ.iter().enumerate() {
        let name = indexed("start.p[#]", &[k]);
        let text = format!("initial payload position {ax} (used when world is empty)");
        t.fixed(name, "m", text, place!(s.params.start.position[k]));
    }
    let text = "initial payload yaw (used when world is empty)";
    t.fixed("start.yaw", "rad", text, place!(s.params.start.yaw));
    let text = "rapier steps per communication step";
    t.fixed("substeps", "", text, place!(s.params.substeps));
    let name = "solver_iterations";
    let text = "rapier solver substeps per rapier step";
    t.fixed(name, "", text, place!(s.params.solver_iterations));
    let name = "pgs_iterations";
    let text = "rapier Gauss-Seidel sweeps per solver substep";
    t.fixed(name, "", text, place!(s.params.pgs_iterations));
    let text = "seed of the measurement noise";
    t.fixed("seed", "", text, place!(s.params.seed));
    let name = "start.hover_attitude";
    let text = "start the quadrotors tilted along their static hover thrust, the system in \
                equilibrium (default); false: level";
    t.fixed(name, "", text, place!(s.params.hover_attitude));
    let text = "obstacles and start pose, the same world as the controller's: a file in the \
                FMU's resources (default.json, columns.json) or an absolute path, inline JSON \
                starting with {, or empty for none (docs/interface.md)";
    t.fixed("world", "", text, place!(s.params.world))
        .shared_with_peers();
}

/// Thrust tau_i and torque zeta_i (Eq. 23, 24), disturbance forces.
fn inputs(t: &mut T) {
    for i in 0..M {
        let n = i + 1;
        let name = sig::quad_thrust(i);
        let text = format!("quadrotor {n} thrust tau_i along body +z (Eq. 23)");
        t.input(name, "N", text, place!(s.inputs.thrust[i]));
        for (k, ax) in XYZ.iter().enumerate() {
            let name = sig::quad_torque(i, k);
            let text = format!("quadrotor {n} body torque zeta_i about body {ax} (Eq. 24)");
            t.input(name, "N.m", text, place!(s.inputs.torque[i][k]));
        }
    }
    for (k, ax) in XYZ.iter().enumerate() {
        let name = sig::payload_disturbance(k);
        let text = format!("disturbance force on the payload, {ax} in F_W");
        t.input(name, "N", text, place!(s.inputs.f_payload[k]));
    }
    for i in 0..M {
        for (k, ax) in XYZ.iter().enumerate() {
            let name = sig::quad_disturbance(i, k);
            let text = format!("disturbance force on quadrotor {}, {ax} in F_W", i + 1);
            t.input(name, "N", text, place!(s.inputs.f_quad[i][k]));
        }
    }
}

/// One body's outputs under `base` (the interface's name of the body, e.g. `quad[3]`): its p, q,
/// v, omega (F_W for the payload, body rates for a quadrotor) and our roll-pitch-yaw, under
/// `prefix` ("" measured, "truth." noise-free).
fn body(
    t: &mut T,
    prefix: &str,
    base: &str,
    body_rates: bool,
    sel: impl Fn(&CablePlantFmu) -> &BodyState + Copy + Send + Sync + 'static,
) {
    let what = if prefix.is_empty() {
        "measured"
    } else {
        "true"
    };
    let name = |part: &str, k: usize| indexed(&format!("{prefix}{base}.{part}[#]"), &[k]);
    for k in 0..3 {
        let text = format!("{what} {base} position, F_W");
        t.output(name("p", k), "m", text, NO_INPUTS, move |s| {
            at(&sel(s).p, k)
        });
    }
    for k in 0..4 {
        let text = format!("{what} {base} attitude quaternion (w,x,y,z), body -> F_W");
        t.output(name("q", k), "1", text, NO_INPUTS, move |s| {
            at(&sel(s).q, k)
        });
    }
    for k in 0..3 {
        let text = format!("{what} {base} velocity, F_W");
        t.output(name("v", k), "m/s", text, NO_INPUTS, move |s| {
            at(&sel(s).v, k)
        });
    }
    let (frame, omega): (&str, fn(&BodyState) -> &[f64; 3]) = if body_rates {
        ("body frame", |b| &b.omega_body)
    } else {
        ("F_W", |b| &b.omega)
    };
    for k in 0..3 {
        let text = format!("{what} {base} angular velocity, {frame}");
        let get = move |s: &CablePlantFmu| at(omega(sel(s)), k);
        t.output(name("omega", k), "rad/s", text, NO_INPUTS, get);
    }
    for k in 0..3 {
        let text = format!("{what} {base} roll-pitch-yaw (Z-Y-X)");
        t.output(name("rpy", k), "rad", text, NO_INPUTS, move |s| {
            at(&sel(s).rpy, k)
        });
    }
}

/// The payload's and every quadrotor's outputs, measured (`prefix` "") or true ("truth.").
fn measured(t: &mut T, prefix: &str) {
    let truth = !prefix.is_empty();
    let base = |name: String| name.trim_end_matches(".p[1]").to_string();
    let payload = base(sig::payload_position(0));
    body(t, prefix, &payload, false, move |s| {
        if truth {
            &s.out.payload_truth
        } else {
            &s.out.payload
        }
    });
    for i in 0..M {
        body(t, prefix, &base(sig::quad_position(i, 0)), true, move |s| {
            let b = if truth {
                &s.out.quads_truth
            } else {
                &s.out.quads
            };
            b.get(i).unwrap_or(&s.out.payload)
        });
    }
}

/// Cable tensions and slack, clearances to the obstacles, contact counts.
fn diagnostics(t: &mut T) {
    for i in 0..M {
        let n = i + 1;
        let c = move |s: &CablePlantFmu| s.out.cables.get(i).copied().unwrap_or_default();
        let text = format!("cable {n} tension, mean over the last step (0 when slack)");
        t.output(sig::cable_tension(i), "N", text, NO_INPUTS, move |s| {
            c(s).tension
        });
        let name = indexed("cable[#].tension_peak", &[i]);
        let text = format!("cable {n} peak tension in the last step");
        t.output(name, "N", text, NO_INPUTS, move |s| c(s).tension_peak);
        let name = indexed("cable[#].stretch", &[i]);
        let text = format!("cable {n} length minus rho_i (negative: sagging)");
        t.output(name, "m", text, NO_INPUTS, move |s| c(s).stretch);
        let name = indexed("cable[#].slack", &[i]);
        let text = format!("cable {n} slack");
        t.output(name, "", text, NO_INPUTS, move |s| c(s).slack);
    }
    let text = "minimum distance payload <-> obstacles";
    t.output("clearance.payload", "m", text, NO_INPUTS, |s| {
        s.out.clearance.payload
    });
    for i in 0..M {
        let n = i + 1;
        let name = indexed("clearance.quad[#]", &[i]);
        let text = format!("minimum distance quadrotor {n} <-> obstacles");
        t.output(name, "m", text, NO_INPUTS, move |s| {
            s.out.clearance.quads.get(i).copied().unwrap_or(f64::NAN)
        });
        let name = indexed("clearance.cable[#]", &[i]);
        let text = format!("minimum distance cable {n} (segment) <-> obstacles");
        t.output(name, "m", text, NO_INPUTS, move |s| {
            s.out.clearance.cables.get(i).copied().unwrap_or(f64::NAN)
        });
    }
    let text = "minimum distance system <-> obstacles (1000 without obstacles)";
    t.output("clearance.min", "m", text, NO_INPUTS, |s| {
        s.out.clearance.min
    });
    type Count = fn(&ContactCounts) -> u64;
    let counts: [(&str, &str, Count); 4] = [
        (
            "contacts",
            "contacts started so far (payload, quadrotors, obstacles)",
            |c| c.total,
        ),
        (
            "contacts_with_obstacles",
            "contacts started so far between the payload or a quadrotor and an obstacle",
            |c| c.obstacles,
        ),
        (
            "contacts_between_quadrotors",
            "contacts started so far between two quadrotors",
            |c| c.quadrotors,
        ),
        (
            "contacts_quadrotor_payload",
            "contacts started so far between a quadrotor and the payload",
            |c| c.payload_quadrotor,
        ),
    ];
    for (name, text, count) in counts {
        t.output(name, "", text, NO_INPUTS, move |s| {
            i32::try_from(count(&s.out.contacts)).unwrap_or(i32::MAX)
        });
    }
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
