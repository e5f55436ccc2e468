//! The FMU's variables. Signal names the controller reads or writes come from
//! `acts_interface::signals` (one source); plant-only names (parameters, truth,
//! diagnostics) are defined here.

use acts_interface::signals as sig;
use acts_interface::M;
use fmi_export::{Variability, Variable};

use crate::fmu::CablePlantFmu;
use crate::params::Params;
use crate::physics::ContactCounts;
use crate::truth::BodyState;

type V = Variable<CablePlantFmu>;

const XYZ: [&str; 3] = ["x", "y", "z"];

fn at<const N: usize>(a: &[f64; N], k: usize) -> f64 {
    a.get(k).copied().unwrap_or(f64::NAN)
}

fn put<const N: usize>(a: &mut [f64; N], k: usize, x: f64) {
    if let Some(e) = a.get_mut(k) {
        *e = x;
    }
}

pub fn all() -> Vec<V> {
    let mut v = Vec::with_capacity(40 + 150 * M);
    payload_params(&mut v);
    cable_params(&mut v);
    airframe_params(&mut v);
    run_params(&mut v);
    inputs(&mut v);
    measured(&mut v, "");
    measured(&mut v, "truth.");
    diagnostics(&mut v);
    v
}

/// A fixed Real parameter; any change marks the world for rebuilding.
fn param(
    name: impl Into<String>,
    unit: &str,
    description: String,
    get: impl Fn(&Params) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut Params, f64) + Send + Sync + 'static,
) -> V {
    let v = Variable::real(name, move |s: &CablePlantFmu| get(&s.params))
        .set_real(move |s, x| {
            set(&mut s.params, x);
            s.dirty = true;
        })
        .describe(description)
        .parameter(Variability::Fixed);
    if unit.is_empty() {
        v
    } else {
        v.unit(unit)
    }
}

fn int_param(
    name: &str,
    description: &str,
    get: impl Fn(&Params) -> i32 + Send + Sync + 'static,
    set: impl Fn(&mut Params, i32) + Send + Sync + 'static,
) -> V {
    Variable::integer(name, move |s: &CablePlantFmu| get(&s.params))
        .set_integer(move |s, x| {
            set(&mut s.params, x);
            s.dirty = true;
        })
        .describe(description)
        .parameter(Variability::Fixed)
}

/// The payload box.
fn payload_params(v: &mut Vec<V>) {
    v.push(
        param(
            "payload.mass",
            "kg",
            "payload mass m_P (uniform box)".into(),
            |p| p.payload_mass,
            |p, x| p.payload_mass = x,
        )
        .bounds(Some(1e-6), None),
    );
    for (k, ax) in XYZ.iter().enumerate() {
        v.push(
            param(
                format!("payload.size[{}]", k + 1),
                "m",
                format!("payload box edge along {} of F_P", ax),
                move |p| at(&p.payload_size, k),
                move |p, x| put(&mut p.payload_size, k, x),
            )
            .bounds(Some(1e-6), None),
        );
    }
}

/// Per cable: attachment point, length, initial azimuth and elevation.
fn cable_params(v: &mut Vec<V>) {
    for i in 0..M {
        let c = move |p: &Params| p.cables.get(i).copied();
        for (k, ax) in XYZ.iter().enumerate() {
            v.push(param(
                format!("cable[{}].b[{}]", i + 1, k + 1),
                "m",
                format!("cable {} attachment point B_i, {} in F_P", i + 1, ax),
                move |p| c(p).map_or(f64::NAN, |c| at(&c.b, k)),
                move |p, x| {
                    if let Some(c) = p.cables.get_mut(i) {
                        put(&mut c.b, k, x)
                    }
                },
            ));
        }
        v.push(
            param(
                format!("cable[{}].length", i + 1),
                "m",
                format!("cable {} length rho_i", i + 1),
                move |p| c(p).map_or(f64::NAN, |c| c.length),
                move |p, x| {
                    if let Some(c) = p.cables.get_mut(i) {
                        c.length = x
                    }
                },
            )
            .bounds(Some(1e-3), None),
        );
        v.push(param(
            format!("cable[{}].azimuth", i + 1),
            "rad",
            format!("cable {} initial azimuth alpha_i in F_P (Eq. 26)", i + 1),
            move |p| c(p).map_or(f64::NAN, |c| c.azimuth),
            move |p, x| {
                if let Some(c) = p.cables.get_mut(i) {
                    c.azimuth = x
                }
            },
        ));
        v.push(param(
            format!("cable[{}].elevation", i + 1),
            "rad",
            format!("cable {} initial elevation eta_i in F_P (Eq. 26)", i + 1),
            move |p| c(p).map_or(f64::NAN, |c| c.elevation),
            move |p, x| {
                if let Some(c) = p.cables.get_mut(i) {
                    c.elevation = x
                }
            },
        ));
    }
}

/// The quadrotor airframe: mass, inertia, anchor, collision shape, saturations.
fn airframe_params(v: &mut Vec<V>) {
    v.push(
        param(
            "airframe.mass",
            "kg",
            "quadrotor mass m_i".into(),
            |p| p.quad.mass,
            |p, x| p.quad.mass = x,
        )
        .bounds(Some(1e-6), None),
    );
    for (k, ax) in XYZ.iter().enumerate() {
        v.push(
            param(
                format!("airframe.inertia[{}]", k + 1),
                "kg.m2",
                format!("quadrotor principal inertia about body {}", ax),
                move |p| at(&p.quad.inertia, k),
                move |p, x| put(&mut p.quad.inertia, k, x),
            )
            .bounds(Some(1e-9), None),
        );
        v.push(
            param(
                format!("airframe.torque_max[{}]", k + 1),
                "N.m",
                format!("quadrotor torque saturation about body {}", ax),
                move |p| at(&p.quad.torque_max, k),
                move |p, x| put(&mut p.quad.torque_max, k, x),
            )
            .bounds(Some(0.0), None),
        );
    }
    v.push(param(
        "airframe.anchor_offset",
        "m",
        "cable anchor distance below the centre of mass (body -z)".into(),
        |p| p.quad.anchor_offset,
        |p, x| p.quad.anchor_offset = x,
    ));
    v.push(
        param(
            "airframe.radius",
            "m",
            "quadrotor collision cylinder radius".into(),
            |p| p.quad.radius,
            |p, x| p.quad.radius = x,
        )
        .bounds(Some(1e-6), None),
    );
    v.push(
        param(
            "airframe.half_height",
            "m",
            "quadrotor collision cylinder half height".into(),
            |p| p.quad.half_height,
            |p, x| p.quad.half_height = x,
        )
        .bounds(Some(1e-6), None),
    );
    v.push(param(
        "airframe.thrust_min",
        "N",
        "thrust saturation, lower".into(),
        |p| p.quad.thrust_min,
        |p, x| p.quad.thrust_min = x,
    ));
    v.push(param(
        "airframe.thrust_max",
        "N",
        "thrust saturation, upper".into(),
        |p| p.quad.thrust_max,
        |p, x| p.quad.thrust_max = x,
    ));
}

/// Gravity, noise, start pose, stepping, seed and scenario.
fn run_params(v: &mut Vec<V>) {
    v.push(param(
        "gravity",
        "m/s2",
        "gravitational acceleration g (along -z of F_W)".into(),
        |p| p.gravity,
        |p, x| p.gravity = x,
    ));
    v.push(
        param(
            "noise.position",
            "m",
            "std dev of the position noise".into(),
            |p| p.noise.position,
            |p, x| p.noise.position = x,
        )
        .bounds(Some(0.0), None),
    );
    v.push(
        param(
            "noise.angle",
            "rad",
            "std dev of the roll-pitch-yaw noise".into(),
            |p| p.noise.angle,
            |p, x| p.noise.angle = x,
        )
        .bounds(Some(0.0), None),
    );
    v.push(
        param(
            "noise.velocity",
            "m/s",
            "std dev of the linear velocity noise".into(),
            |p| p.noise.velocity,
            |p, x| p.noise.velocity = x,
        )
        .bounds(Some(0.0), None),
    );
    v.push(
        param(
            "noise.angular_velocity",
            "rad/s",
            "std dev of the angular velocity noise".into(),
            |p| p.noise.angular_velocity,
            |p, x| p.noise.angular_velocity = x,
        )
        .bounds(Some(0.0), None),
    );
    for (k, ax) in XYZ.iter().enumerate() {
        v.push(param(
            format!("start.p[{}]", k + 1),
            "m",
            format!(
                "initial payload position {} (used when scenario is empty)",
                ax
            ),
            move |p| at(&p.start.position, k),
            move |p, x| put(&mut p.start.position, k, x),
        ));
    }
    v.push(param(
        "start.yaw",
        "rad",
        "initial payload yaw (used when scenario is empty)".into(),
        |p| p.start.yaw,
        |p, x| p.start.yaw = x,
    ));
    v.push(int_param(
        "substeps",
        "rapier steps per communication step",
        |p| p.substeps,
        |p, x| p.substeps = x,
    ));
    v.push(int_param(
        "solver_iterations",
        "rapier solver substeps per rapier step",
        |p| p.solver_iterations,
        |p, x| p.solver_iterations = x,
    ));
    v.push(int_param(
        "pgs_iterations",
        "rapier Gauss-Seidel sweeps per solver substep",
        |p| p.pgs_iterations,
        |p, x| p.pgs_iterations = x,
    ));
    v.push(int_param(
        "seed",
        "seed of the measurement noise",
        |p| p.seed,
        |p, x| p.seed = x,
    ));
    v.push(
        Variable::boolean("start.hover_attitude", |s: &CablePlantFmu| {
            s.params.hover_attitude
        })
        .set_boolean(|s, x| {
            s.params.hover_attitude = x;
            s.dirty = true;
        })
        .describe("start the quadrotors tilted along their static hover thrust, the system in equilibrium (default); false: level")
        .parameter(Variability::Fixed),
    );
    v.push(
        Variable::string("scenario", |s: &CablePlantFmu| s.params.scenario.clone())
            .set_string(|s, x| {
                s.params.scenario = x;
                s.dirty = true;
            })
            .describe("obstacles and start pose, the same scenario as the controller's: a file in the FMU's resources (default.json, columns.json) or an absolute path, inline JSON starting with {, or empty for none (docs/interface.md)")
            .parameter(Variability::Fixed),
    );
}

fn inputs(v: &mut Vec<V>) {
    for i in 0..M {
        v.push(
            Variable::real(sig::quad_thrust(i), move |s: &CablePlantFmu| {
                s.inputs.thrust.get(i).copied().unwrap_or(0.0)
            })
            .set_real(move |s, x| {
                if let Some(e) = s.inputs.thrust.get_mut(i) {
                    *e = x
                }
            })
            .unit("N")
            .describe(format!(
                "quadrotor {} thrust tau_i along body +z (Eq. 23)",
                i + 1
            ))
            .input(),
        );
        for (k, ax) in XYZ.iter().enumerate() {
            v.push(
                Variable::real(sig::quad_torque(i, k), move |s: &CablePlantFmu| {
                    s.inputs.torque.get(i).map_or(0.0, |t| at(t, k))
                })
                .set_real(move |s, x| {
                    if let Some(t) = s.inputs.torque.get_mut(i) {
                        put(t, k, x)
                    }
                })
                .unit("N.m")
                .describe(format!(
                    "quadrotor {} body torque zeta_i about body {} (Eq. 24)",
                    i + 1,
                    ax
                ))
                .input(),
            );
        }
    }
    for (k, ax) in XYZ.iter().enumerate() {
        v.push(
            Variable::real(sig::payload_disturbance(k), move |s: &CablePlantFmu| {
                at(&s.inputs.f_payload, k)
            })
            .set_real(move |s, x| put(&mut s.inputs.f_payload, k, x))
            .unit("N")
            .describe(format!("disturbance force on the payload, {} in F_W", ax))
            .input(),
        );
    }
    for i in 0..M {
        for (k, ax) in XYZ.iter().enumerate() {
            v.push(
                Variable::real(sig::quad_disturbance(i, k), move |s: &CablePlantFmu| {
                    s.inputs.f_quad.get(i).map_or(0.0, |f| at(f, k))
                })
                .set_real(move |s, x| {
                    if let Some(f) = s.inputs.f_quad.get_mut(i) {
                        put(f, k, x)
                    }
                })
                .unit("N")
                .describe(format!(
                    "disturbance force on quadrotor {}, {} in F_W",
                    i + 1,
                    ax
                ))
                .input(),
            );
        }
    }
}

fn out(
    name: String,
    unit: &str,
    description: String,
    get: impl Fn(&CablePlantFmu) -> f64 + Send + Sync + 'static,
) -> V {
    let v = Variable::real(name, get).describe(description).output(&[]);
    if unit.is_empty() || unit == "1" {
        v
    } else {
        v.unit(unit)
    }
}

/// One body's outputs under `base` (the interface's name of the body, e.g. `quad[3]`): its p, q,
/// v, omega (F_W for the payload, body rates for a
/// quadrotor) and our roll-pitch-yaw, under `prefix` ("" measured, "truth." noise-free).
fn body(
    v: &mut Vec<V>,
    prefix: &str,
    base: String,
    body_rates: bool,
    sel: impl Fn(&CablePlantFmu) -> &BodyState + Copy + Send + Sync + 'static,
) {
    let what = if prefix.is_empty() {
        "measured"
    } else {
        "true"
    };
    for k in 0..3 {
        v.push(out(
            format!("{prefix}{base}.p[{}]", k + 1),
            "m",
            format!("{what} {base} position, F_W"),
            move |s| at(&sel(s).p, k),
        ));
    }
    for k in 0..4 {
        v.push(out(
            format!("{prefix}{base}.q[{}]", k + 1),
            "1",
            format!("{what} {base} attitude quaternion (w,x,y,z), body -> F_W"),
            move |s| at(&sel(s).q, k),
        ));
    }
    for k in 0..3 {
        v.push(out(
            format!("{prefix}{base}.v[{}]", k + 1),
            "m/s",
            format!("{what} {base} velocity, F_W"),
            move |s| at(&sel(s).v, k),
        ));
    }
    for k in 0..3 {
        let (frame, get): (&str, fn(&BodyState) -> &[f64; 3]) = if body_rates {
            ("body frame", |b| &b.omega_body)
        } else {
            ("F_W", |b| &b.omega)
        };
        v.push(out(
            format!("{prefix}{base}.omega[{}]", k + 1),
            "rad/s",
            format!("{what} {base} angular velocity, {frame}"),
            move |s| at(get(sel(s)), k),
        ));
    }
    for k in 0..3 {
        v.push(out(
            format!("{prefix}{base}.rpy[{}]", k + 1),
            "rad",
            format!("{what} {base} roll-pitch-yaw (Z-Y-X)"),
            move |s| at(&sel(s).rpy, k),
        ));
    }
}

fn measured(v: &mut Vec<V>, prefix: &str) {
    let truth = !prefix.is_empty();
    let base = |name: String| name.trim_end_matches(".p[1]").to_string();
    body(v, prefix, base(sig::payload_position(0)), false, move |s| {
        if truth {
            &s.out.payload_truth
        } else {
            &s.out.payload
        }
    });
    for i in 0..M {
        body(v, prefix, base(sig::quad_position(i, 0)), true, move |s| {
            let b = if truth {
                &s.out.quads_truth
            } else {
                &s.out.quads
            };
            b.get(i).unwrap_or(&s.out.payload)
        });
    }
}

fn diagnostics(v: &mut Vec<V>) {
    for i in 0..M {
        let c = move |s: &CablePlantFmu| s.out.cables.get(i).copied().unwrap_or_default();
        v.push(out(
            sig::cable_tension(i),
            "N",
            format!(
                "cable {} tension, mean over the last step (0 when slack)",
                i + 1
            ),
            move |s| c(s).tension,
        ));
        v.push(out(
            format!("cable[{}].tension_peak", i + 1),
            "N",
            format!("cable {} peak tension in the last step", i + 1),
            move |s| c(s).tension_peak,
        ));
        v.push(out(
            format!("cable[{}].stretch", i + 1),
            "m",
            format!("cable {} length minus rho_i (negative: sagging)", i + 1),
            move |s| c(s).stretch,
        ));
        v.push(
            Variable::boolean(
                format!("cable[{}].slack", i + 1),
                move |s: &CablePlantFmu| c(s).slack,
            )
            .describe(format!("cable {} slack", i + 1))
            .output(&[]),
        );
    }
    v.push(out(
        "clearance.payload".into(),
        "m",
        "minimum distance payload <-> obstacles".into(),
        |s| s.out.clearance.payload,
    ));
    for i in 0..M {
        v.push(out(
            format!("clearance.quad[{}]", i + 1),
            "m",
            format!("minimum distance quadrotor {} <-> obstacles", i + 1),
            move |s| s.out.clearance.quads.get(i).copied().unwrap_or(f64::NAN),
        ));
        v.push(out(
            format!("clearance.cable[{}]", i + 1),
            "m",
            format!("minimum distance cable {} (segment) <-> obstacles", i + 1),
            move |s| s.out.clearance.cables.get(i).copied().unwrap_or(f64::NAN),
        ));
    }
    v.push(out(
        "clearance.min".into(),
        "m",
        "minimum distance system <-> obstacles (1000 without obstacles)".into(),
        |s| s.out.clearance.min,
    ));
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
    for (name, description, count) in counts {
        v.push(
            Variable::integer(name, move |s: &CablePlantFmu| {
                i32::try_from(count(&s.out.contacts)).unwrap_or(i32::MAX)
            })
            .describe(description)
            .output(&[]),
        );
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
