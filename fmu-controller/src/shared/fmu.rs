//! `SharedController.fmu`: the shared controller as an FMI 2.0 Co-Simulation model.
//!
//! Inputs are the measured state and the operator's commands, outputs the quadrotor commands, the
//! haptic wrench and diagnostics; names, units and frames follow docs/interface.md
//! (`acts_interface::signals`). The actuator commands and the haptic wrench are direct feedthrough
//! of the measured state set at the same communication point (the references are states, advanced
//! in doStep); ModelStructure lists exactly the inputs each output reads. It can save, restore and
//! serialize its state (canGetAndSetFMUstate, canSerializeFMUstate; module `state`), so a master
//! can roll the whole loop back after an fmi2Discard.

use std::path::{Path, PathBuf};

use acts_interface::scenario::DEFAULT_SCENARIO;
use acts_interface::{signals as sig, Obstacle, Scenario, M};
use fmi_export::{Context, Model, ModelInfo, StepOutcome, Variability, Variable};
use nalgebra::Vector3;

use super::controller::{Measured, Operator, SharedController};
use super::params::SharedParams;
use crate::model::rotation::{rotation_from_quaternion, rpy_from_rotation};
use crate::reference::Reading;
use crate::tension::Solver;

mod state;

type Var = Variable<SharedControllerFmu>;

/// The shared controller with its FMI inputs.
pub struct SharedControllerFmu {
    params: SharedParams,
    /// Tension solver as an FMI Integer: 0 active set, 1 Clarabel, 2 Clarabel reduced.
    solver_code: i32,
    measured: Measured,
    /// Raw (w, x, y, z) quaternions as set; normalised into `measured` before use.
    payload_q: [f64; 4],
    quad_q: Vec<[f64; 4]>,
    operator: Operator,
    /// The `scenario` parameter, resolved by [`Scenario::resolve`] (default [`DEFAULT_SCENARIO`]).
    scenario: String,
    /// DIB reading of Eq. 32 as an FMI Integer: 0 box (as printed), 1 wrench-feasible LP.
    dib_reading: i32,
    resources: Option<PathBuf>,
    controller: SharedController,
    /// The scenario `controller` was built from.
    built_scenario: String,
    initialized: bool,
}

/// The obstacles named by the `scenario` parameter ([`Scenario::resolve`]: the rule both FMUs share).
fn obstacles_of(scenario: &str, resources: Option<&Path>) -> Result<Vec<Obstacle>, String> {
    Scenario::resolve(scenario, resources)
        .map(|s| s.obstacles)
        .map_err(|e| e.to_string())
}

fn solver_from(code: i32) -> Result<Solver, String> {
    match code {
        0 => Ok(Solver::ActiveSet),
        1 => Ok(Solver::Clarabel),
        2 => Ok(Solver::ClarabelReduced),
        _ => Err(format!("tension.solver = {code}: expected 0 (active set), 1 (Clarabel) or 2 (Clarabel reduced)")),
    }
}

/// The system at rest at the default scenario's start pose with the nominal formation: the inputs'
/// start values, so that the FMU run alone with constant inputs hovers clear of the obstacles.
fn nominal_measured(m: usize) -> Measured {
    let mut measured = Measured::at_rest(m);
    let start = Scenario::default_scenario()
        .map(|s| s.start)
        .unwrap_or_default();
    let p = Vector3::from(start.position);
    measured.payload.p = p;
    let geometry = acts_interface::Geometry::nominal(m);
    for (quad, a) in measured
        .quads
        .iter_mut()
        .zip(geometry.anchors_in_payload_frame())
    {
        quad.a = p + Vector3::from(a);
    }
    measured
}

impl SharedControllerFmu {
    /// Copies the raw quaternions into the measured rotations.
    fn sync_measured(&mut self) {
        self.measured.payload.r = rotation_from_quaternion(self.payload_q);
        for (quad, q) in self.measured.quads.iter_mut().zip(&self.quad_q) {
            quad.r = rotation_from_quaternion(*q);
        }
    }

    fn rebuild(&mut self, t: f64) -> Result<(), String> {
        self.params.solver = solver_from(self.solver_code)?;
        self.params.dib.reading = match self.dib_reading {
            0 => Reading::Box,
            1 => Reading::Lp,
            r => {
                return Err(format!(
                    "dib.reading = {r}: expected 0 (box, as printed) or 1 (LP)"
                ))
            }
        };
        let obstacles = obstacles_of(&self.scenario, self.resources.as_deref())?;
        self.sync_measured();
        self.controller =
            SharedController::new(self.params.clone(), &obstacles, t, &self.measured)?;
        self.built_scenario.clone_from(&self.scenario);
        Ok(())
    }

    fn out(&self) -> &super::controller::Outputs {
        &self.controller.out
    }
}

fn v3(v: &Vector3<f64>, k: usize) -> f64 {
    v.get(k).copied().unwrap_or(f64::NAN)
}

fn set3(v: &mut Vector3<f64>, k: usize, x: f64) {
    if let Some(c) = v.get_mut(k) {
        *c = x;
    }
}

fn param(
    name: impl Into<String>,
    unit: &str,
    text: &str,
    variability: Variability,
    get: impl Fn(&SharedControllerFmu) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut SharedControllerFmu, f64) + Send + Sync + 'static,
) -> Var {
    Variable::real(name, get)
        .set_real(set)
        .parameter(variability)
        .with_unit(unit)
        .describe(text)
}

fn fixed(
    name: impl Into<String>,
    unit: &str,
    text: &str,
    get: impl Fn(&SharedControllerFmu) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut SharedControllerFmu, f64) + Send + Sync + 'static,
) -> Var {
    param(name, unit, text, Variability::Fixed, get, set)
}

fn tunable(
    name: impl Into<String>,
    unit: &str,
    text: &str,
    get: impl Fn(&SharedControllerFmu) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut SharedControllerFmu, f64) + Send + Sync + 'static,
) -> Var {
    param(name, unit, text, Variability::Tunable, get, set).bounds(Some(0.0), None)
}

fn input(
    signal: &sig::Signal,
    get: impl Fn(&SharedControllerFmu) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut SharedControllerFmu, f64) + Send + Sync + 'static,
) -> Var {
    Variable::real(signal.name.clone(), get)
        .set_real(set)
        .input()
        .with_unit(signal.unit)
        .describe(signal.description.clone())
}

fn output(
    name: impl Into<String>,
    unit: &str,
    text: &str,
    deps: &[String],
    get: impl Fn(&SharedControllerFmu) -> f64 + Send + Sync + 'static,
) -> Var {
    let deps: Vec<&str> = deps.iter().map(String::as_str).collect();
    Variable::real(name, get)
        .output(&deps)
        .with_unit(unit)
        .describe(text)
}

/// Declares a unit, except for dimensionless quantities ("1"), which carry none (as the plant does).
trait WithUnit {
    fn with_unit(self, unit: &str) -> Self;
}

impl WithUnit for Var {
    fn with_unit(self, unit: &str) -> Self {
        if unit.is_empty() || unit == "1" {
            self
        } else {
            self.unit(unit)
        }
    }
}

fn eta_params(s: &mut SharedControllerFmu) -> &mut crate::input_shaper::RangeParams {
    &mut s.params.shaper_eta
}

fn payload_mut(s: &mut SharedControllerFmu) -> &mut crate::control::PayloadState {
    &mut s.measured.payload
}

fn quad_mut(s: &mut SharedControllerFmu, i: usize) -> Option<&mut crate::control::UavState> {
    s.measured.quads.get_mut(i)
}

fn physical_parameters(vars: &mut Vec<Var>) {
    vars.push(
        fixed(
            "payload.mass",
            "kg",
            "payload mass m_P",
            |s| s.params.system.payload.mass,
            |s, x| s.params.system.payload.mass = x,
        )
        .bounds(Some(0.0), None),
    );
    for k in 0..3 {
        vars.push(
            fixed(
                format!("payload.inertia[{}]", k + 1),
                "kg.m2",
                "payload inertia about its centre of mass, diagonal of ^C I_C in F_P",
                move |s| {
                    s.params
                        .system
                        .payload
                        .inertia_c
                        .get((k, k))
                        .copied()
                        .unwrap_or(f64::NAN)
                },
                move |s, x| {
                    if let Some(c) = s.params.system.payload.inertia_c.get_mut((k, k)) {
                        *c = x
                    }
                },
            )
            .bounds(Some(0.0), None),
        );
    }
    for k in 0..3 {
        vars.push(fixed(
            format!("payload.c[{}]", k + 1),
            "m",
            "centre-of-mass offset ^P c_P from the origin of F_P, in F_P",
            move |s| v3(&s.params.system.payload.c_p, k),
            move |s, x| set3(&mut s.params.system.payload.c_p, k, x),
        ));
    }
    vars.push(
        fixed(
            "quad.mass",
            "kg",
            "quadrotor mass m_i (all)",
            |s| s.params.system.quad.mass,
            |s, x| s.params.system.quad.mass = x,
        )
        .bounds(Some(0.0), None),
    );
    for k in 0..3 {
        vars.push(
            fixed(
                format!("quad.inertia[{}]", k + 1),
                "kg.m2",
                "quadrotor inertia J_i (diagonal, NWU body frame), as used by the controller",
                move |s| v3(&s.params.system.quad.inertia, k),
                move |s, x| set3(&mut s.params.system.quad.inertia, k, x),
            )
            .bounds(Some(0.0), None),
        );
    }
    vars.push(
        fixed(
            "g",
            "m/s2",
            "gravity",
            |s| s.params.system.g,
            |s, x| s.params.system.g = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "cable.length",
            "m",
            "cable length rho_i (all cables)",
            |s| s.params.system.rho.first().copied().unwrap_or(f64::NAN),
            |s, x| s.params.system.rho.iter_mut().for_each(|r| *r = x),
        )
        .bounds(Some(0.0), None),
    );
    for i in 0..M {
        for k in 0..3 {
            vars.push(fixed(
                format!("cable[{}].b[{}]", i + 1, k + 1),
                "m",
                "attachment point ^P b_i on the payload, F_P",
                move |s| {
                    s.params
                        .system
                        .b
                        .get(i)
                        .map(|b| v3(b, k))
                        .unwrap_or(f64::NAN)
                },
                move |s, x| {
                    if let Some(b) = s.params.system.b.get_mut(i) {
                        set3(b, k, x)
                    }
                },
            ));
        }
        vars.push(
            fixed(
                format!("cable[{}].alpha", i + 1),
                "rad",
                "desired azimuth ^P alpha_i (Eq. 26), constant",
                move |s| s.params.azimuths.get(i).copied().unwrap_or(f64::NAN),
                move |s, x| {
                    if let Some(a) = s.params.azimuths.get_mut(i) {
                        *a = x
                    }
                },
            )
            .display_unit("deg"),
        );
    }
}

fn tension_parameters(vars: &mut Vec<Var>) {
    vars.push(
        fixed(
            "tension.t_min",
            "N",
            "lower tension bound (Eq. 22)",
            |s| s.params.system.t_min,
            |s, x| s.params.system.t_min = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "tension.t_max",
            "N",
            "upper tension bound (Eq. 22)",
            |s| s.params.system.t_max,
            |s, x| s.params.system.t_max = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "tension.alpha",
            "1",
            "alpha of Eq. 39 (0.5: furthest from the bounds)",
            |s| s.params.alpha,
            |s, x| s.params.alpha = x,
        )
        .bounds(Some(0.0), Some(1.0)),
    );
    vars.push(Variable::integer("tension.solver", |s: &SharedControllerFmu| s.solver_code)
        .set_integer(|s, x| s.solver_code = x).parameter(Variability::Fixed)
        .describe("tension solver: 0 active set (exact, fast), 1 Clarabel full QP, 2 Clarabel reduced (App. B)"));
}

fn shaper_parameters(vars: &mut Vec<Var>) {
    vars.push(
        fixed(
            "T",
            "s",
            "controller sample time (grid of the input shapers)",
            |s| s.params.t_s,
            |s, x| s.params.set_sample_time(x),
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "shaper.k_r",
            "1/s",
            "Eq. 48 gain, translation",
            |s| s.params.shaper_trn.k_r,
            |s, x| s.params.shaper_trn.k_r = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "shaper.V",
            "m/s",
            "payload speed limit V",
            |s| s.params.shaper_trn.v_max,
            |s, x| s.params.shaper_trn.v_max = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "shaper.A",
            "m/s2",
            "payload acceleration limit A",
            |s| s.params.shaper_trn.a_max,
            |s, x| s.params.shaper_trn.a_max = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "shaper.tau",
            "s",
            "low-pass time constant, translation",
            |s| s.params.shaper_trn.tau,
            |s, x| s.params.shaper_trn.tau = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "shaper.k_r_rot",
            "1/s",
            "Eq. 48 gain, rotation",
            |s| s.params.shaper_rot.k_r,
            |s, x| s.params.shaper_rot.k_r = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "shaper.V_rot",
            "rad/s",
            "payload angular speed limit",
            |s| s.params.shaper_rot.v_max,
            |s, x| s.params.shaper_rot.v_max = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "shaper.A_rot",
            "rad/s2",
            "payload angular acceleration limit",
            |s| s.params.shaper_rot.a_max,
            |s, x| s.params.shaper_rot.a_max = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "shaper.tau_rot",
            "s",
            "low-pass time constant, rotation",
            |s| s.params.shaper_rot.tau,
            |s, x| s.params.shaper_rot.tau = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "eta_0",
            "rad",
            "initial desired elevation ^P eta_des(t_0), every cable",
            |s| s.params.eta_0,
            |s, x| s.params.eta_0 = x,
        )
        .display_unit("deg"),
    );
    vars.push(
        fixed(
            "eta_min",
            "rad",
            "lowest commanded elevation",
            |s| s.params.shaper_eta.eta_min,
            |s, x| eta_params(s).eta_min = x,
        )
        .display_unit("deg"),
    );
    vars.push(
        fixed(
            "eta_max",
            "rad",
            "highest commanded elevation",
            |s| s.params.shaper_eta.eta_max,
            |s, x| eta_params(s).eta_max = x,
        )
        .display_unit("deg"),
    );
    vars.push(
        fixed(
            "eta_dot_max",
            "rad/s",
            "elevation rate limit",
            |s| s.params.shaper_eta.eta_dot_max,
            |s, x| eta_params(s).eta_dot_max = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "eta_ddot_max",
            "rad/s2",
            "elevation acceleration limit",
            |s| s.params.shaper_eta.eta_ddot_max,
            |s, x| eta_params(s).eta_ddot_max = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "k_eta_shaper",
            "1/s",
            "Eq. 49 gain",
            |s| s.params.shaper_eta.k_eta,
            |s, x| eta_params(s).k_eta = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "tau_eta",
            "s",
            "low-pass time constant, elevation",
            |s| s.params.shaper_eta.tau,
            |s, x| eta_params(s).tau = x,
        )
        .bounds(Some(0.0), None),
    );
}

fn gain_parameters(vars: &mut Vec<Var>) {
    for k in 0..6 {
        vars.push(tunable(
            format!("task.K1[{}]", k + 1),
            "1/s",
            "Eq. 35 velocity gain K_1 (diagonal)",
            move |s| s.params.task.k1.get(k).copied().unwrap_or(f64::NAN),
            move |s, x| {
                if let Some(g) = s.params.task.k1.get_mut(k) {
                    *g = x
                }
            },
        ));
    }
    for k in 0..6 {
        vars.push(tunable(
            format!("task.K2[{}]", k + 1),
            "1/s2",
            "Eq. 35 pose gain K_2 (diagonal)",
            move |s| s.params.task.k2.get(k).copied().unwrap_or(f64::NAN),
            move |s, x| {
                if let Some(g) = s.params.task.k2.get_mut(k) {
                    *g = x
                }
            },
        ));
    }
    vars.push(tunable(
        "joint.k1",
        "1/s",
        "Eq. 43 velocity gain k_1",
        |s| s.params.joint.k1,
        |s, x| s.params.joint.k1 = x,
    ));
    vars.push(tunable(
        "joint.k2",
        "1/s2",
        "Eq. 43 position gain k_2",
        |s| s.params.joint.k2,
        |s, x| s.params.joint.k2 = x,
    ));
    vars.push(tunable(
        "joint.kp",
        "1/s2",
        "Eq. 44 attitude gain k_p",
        |s| s.params.joint.kp,
        |s, x| s.params.joint.kp = x,
    ));
    vars.push(tunable(
        "joint.kd",
        "1/s",
        "Eq. 44 rate gain k_d",
        |s| s.params.joint.kd,
        |s, x| s.params.joint.kd = x,
    ));
    vars.push(
        tunable(
            "joint.max_tilt",
            "rad",
            "largest commanded roll or pitch",
            |s| s.params.joint.max_tilt,
            |s, x| s.params.joint.max_tilt = x,
        )
        .display_unit("deg"),
    );
    vars.push(tunable(
        "haptic.k1",
        "N.s/m",
        "Eq. 47 damping k_1",
        |s| s.params.haptic.k1,
        |s, x| s.params.haptic.k1 = x,
    ));
    vars.push(tunable(
        "haptic.k2",
        "N.s/m",
        "Eq. 47 mismatch gain k_2",
        |s| s.params.haptic.k2,
        |s, x| s.params.haptic.k2 = x,
    ));
}

fn reference_parameters(vars: &mut Vec<Var>) {
    vars.push(
        Variable::string("scenario", |s: &SharedControllerFmu| s.scenario.clone())
            .set_string(|s, x| s.scenario = x)
            .parameter(Variability::Fixed)
            .describe("obstacles, the same scenario as the plant's: a file in the FMU's resources (default.json, columns.json) or an absolute path, inline JSON starting with {, or empty for none (docs/interface.md)"),
    );
    vars.push(
        fixed(
            "dib.eps_trn",
            "1",
            "Eq. 33 threshold eps_trn",
            |s| s.params.dib.eps_trn,
            |s, x| s.params.dib.eps_trn = x,
        )
        .bounds(Some(0.0), Some(1.0)),
    );
    vars.push(
        fixed(
            "dib.eps_rot",
            "1",
            "Eq. 34 threshold eps_rot",
            |s| s.params.dib.eps_rot,
            |s, x| s.params.dib.eps_rot = x,
        )
        .bounds(Some(0.0), Some(1.0)),
    );
    vars.push(
        Variable::integer("dib.reading", |s: &SharedControllerFmu| s.dib_reading)
            .set_integer(|s, x| s.dib_reading = x)
            .parameter(Variability::Fixed)
            .describe("Eq. 32 reading: 0 box bound as printed, 1 wrench-feasible LP keeping the gravity balance"),
    );
    vars.push(
        fixed(
            "internal.k_eta",
            "1/s",
            "Eq. 30 elevation gain k_eta",
            |s| s.params.internal.k_eta,
            |s, x| s.params.internal.k_eta = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "internal.k_alpha",
            "1/s",
            "Eq. 30 azimuth gain k_alpha",
            |s| s.params.internal.k_alpha,
            |s, x| s.params.internal.k_alpha = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "obstacle.k",
            "m3/s",
            "potential gain k of U (Fig. 4b)",
            |s| s.params.obstacles.potential.k,
            |s, x| s.params.obstacles.potential.k = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "obstacle.delta_min",
            "m",
            "clearance where U is unbounded",
            |s| s.params.obstacles.potential.delta_min,
            |s, x| s.params.obstacles.potential.delta_min = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "obstacle.delta_max",
            "m",
            "clearance beyond which U = 0",
            |s| s.params.obstacles.potential.delta_max,
            |s, x| s.params.obstacles.potential.delta_max = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "obstacle.U_max",
            "m/s",
            "saturation of U",
            |s| s.params.obstacles.potential.u_max,
            |s, x| s.params.obstacles.potential.u_max = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "obstacle.tau_d",
            "s",
            "filter time constant of the numerical derivatives",
            |s| s.params.obstacles.tau_d,
            |s, x| s.params.obstacles.tau_d = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "obstacle.r_payload",
            "m",
            "radius of the payload's sphere",
            |s| s.params.obstacles.spheres.payload_radius,
            |s, x| s.params.obstacles.spheres.payload_radius = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "obstacle.r_cable",
            "m",
            "radius of each cable sphere",
            |s| s.params.obstacles.spheres.cable_radius,
            |s, x| s.params.obstacles.spheres.cable_radius = x,
        )
        .bounds(Some(0.0), None),
    );
    vars.push(
        fixed(
            "obstacle.r_quad",
            "m",
            "radius of each quadrotor's sphere",
            |s| s.params.obstacles.spheres.quad_radius,
            |s, x| s.params.obstacles.spheres.quad_radius = x,
        )
        .bounds(Some(0.0), None),
    );
}

fn inputs_diagnostics(vars: &mut Vec<Var>) {
    let d = |s: &SharedControllerFmu| s.controller.references.diagnostics.clone();
    vars.push(output(
        "dib.ratio_trn",
        "1",
        "Eq. 33 ratio f(d, N_ref) / f(d, N_des), 1 when undefined",
        &[],
        move |s| d(s).ratio_trn,
    ));
    vars.push(output(
        "dib.ratio_rot",
        "1",
        "Eq. 34 ratio tau(d, N_ref) / tau(d, N_des), 1 when undefined",
        &[],
        move |s| d(s).ratio_rot,
    ));
    vars.push(
        Variable::boolean("dib.blocked_trn", |s: &SharedControllerFmu| {
            s.controller.references.diagnostics.blocked_trn
        })
        .output(&[])
        .describe("Eq. 33 blocked the translational command"),
    );
    vars.push(
        Variable::boolean("dib.blocked_rot", |s: &SharedControllerFmu| {
            s.controller.references.diagnostics.blocked_rot
        })
        .output(&[])
        .describe("Eq. 34 blocked the rotational command"),
    );
    for k in 0..3 {
        vars.push(output(
            format!("obs.p_dot[{}]", k + 1),
            "m/s",
            "obstacle avoidance velocity p_dot_obs (Eq. 27), F_W",
            &[],
            move |s| v3(&s.controller.references.diagnostics.p_dot_obs, k),
        ));
    }
    vars.push(output(
        "obs.min_clearance",
        "m",
        "smallest distance between the system's spheres and the obstacles",
        &[],
        |s| s.controller.references.diagnostics.min_clearance,
    ));
    for i in 0..M {
        vars.push(
            output(
                format!("cable[{}].eta_ref", i + 1),
                "rad",
                "reference elevation ^P eta_ref,i of N_ref (Eq. 29-30), payload frame",
                &[],
                move |s| {
                    s.controller
                        .references
                        .cables
                        .get(i)
                        .map(|c| c.eta_ref)
                        .unwrap_or(f64::NAN)
                },
            )
            .display_unit("deg"),
        );
        vars.push(
            output(
                format!("cable[{}].alpha_ref", i + 1),
                "rad",
                "reference azimuth ^P alpha_ref,i of N_ref (Eq. 29-30), payload frame",
                &[],
                move |s| {
                    s.controller
                        .references
                        .cables
                        .get(i)
                        .map(|c| c.alpha_ref)
                        .unwrap_or(f64::NAN)
                },
            )
            .display_unit("deg"),
        );
    }
}

fn measured_inputs(vars: &mut Vec<Var>) {
    for k in 0..3 {
        vars.push(input(
            &sig_of(sig::payload_position(k)),
            move |s| v3(&s.measured.payload.p, k),
            move |s, x| set3(&mut payload_mut(s).p, k, x),
        ));
    }
    for k in 0..4 {
        vars.push(input(
            &sig_of(sig::payload_quaternion(k)),
            move |s| s.payload_q.get(k).copied().unwrap_or(f64::NAN),
            move |s, x| {
                if let Some(c) = s.payload_q.get_mut(k) {
                    *c = x
                }
            },
        ));
    }
    for k in 0..6 {
        let name = if k < 3 {
            sig::payload_velocity(k)
        } else {
            sig::payload_angular_velocity(k - 3)
        };
        vars.push(input(
            &sig_of(name),
            move |s| s.measured.payload.x_dot.get(k).copied().unwrap_or(f64::NAN),
            move |s, x| {
                if let Some(c) = payload_mut(s).x_dot.get_mut(k) {
                    *c = x
                }
            },
        ));
    }
    for i in 0..M {
        for k in 0..3 {
            vars.push(input(
                &sig_of(sig::quad_position(i, k)),
                move |s| {
                    s.measured
                        .quads
                        .get(i)
                        .map(|q| v3(&q.a, k))
                        .unwrap_or(f64::NAN)
                },
                move |s, x| {
                    if let Some(q) = quad_mut(s, i) {
                        set3(&mut q.a, k, x)
                    }
                },
            ));
        }
        for k in 0..3 {
            vars.push(input(
                &sig_of(sig::quad_velocity(i, k)),
                move |s| {
                    s.measured
                        .quads
                        .get(i)
                        .map(|q| v3(&q.a_dot, k))
                        .unwrap_or(f64::NAN)
                },
                move |s, x| {
                    if let Some(q) = quad_mut(s, i) {
                        set3(&mut q.a_dot, k, x)
                    }
                },
            ));
        }
        for k in 0..4 {
            vars.push(input(
                &sig_of(sig::quad_quaternion(i, k)),
                move |s| {
                    s.quad_q
                        .get(i)
                        .and_then(|q| q.get(k))
                        .copied()
                        .unwrap_or(f64::NAN)
                },
                move |s, x| {
                    if let Some(c) = s.quad_q.get_mut(i).and_then(|q| q.get_mut(k)) {
                        *c = x
                    }
                },
            ));
        }
        for k in 0..3 {
            vars.push(input(
                &sig_of(sig::quad_body_rates(i, k)),
                move |s| {
                    s.measured
                        .quads
                        .get(i)
                        .map(|q| v3(&q.omega_b, k))
                        .unwrap_or(f64::NAN)
                },
                move |s, x| {
                    if let Some(q) = quad_mut(s, i) {
                        set3(&mut q.omega_b, k, x)
                    }
                },
            ));
        }
    }
}

/// The interface's description of a measured-state or operator signal by name.
fn sig_of(name: String) -> sig::Signal {
    sig::measured_state(M)
        .into_iter()
        .chain(sig::operator_commands())
        .find(|s| s.name == name)
        .unwrap_or(sig::Signal {
            name,
            unit: "1",
            description: String::new(),
        })
}

fn operator_inputs(vars: &mut Vec<Var>) {
    for k in 0..3 {
        vars.push(input(
            &sig_of(sig::hmn_velocity(k)),
            move |s| v3(&s.operator.p_dot, k),
            move |s, x| set3(&mut s.operator.p_dot, k, x),
        ));
    }
    for k in 0..3 {
        vars.push(input(
            &sig_of(sig::hmn_rpy_rate(k)),
            move |s| v3(&s.operator.rpy_rate, k),
            move |s, x| set3(&mut s.operator.rpy_rate, k, x),
        ));
    }
    vars.push(input(
        &sig_of(sig::HMN_ELEVATION_RATE.to_string()),
        |s| s.operator.eta_rate,
        |s, x| s.operator.eta_rate = x,
    ));
    for k in 0..6 {
        vars.push(input(
            &sig_of(sig::haptic_q_dot(k)),
            move |s| s.operator.q_dot.get(k).copied().unwrap_or(f64::NAN),
            move |s, x| {
                if let Some(c) = s.operator.q_dot.get_mut(k) {
                    *c = x
                }
            },
        ));
    }
}

/// Names of the measured payload inputs (p, q, v, omega).
fn payload_inputs(pose: bool, twist: bool) -> Vec<String> {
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

fn all_quad_positions() -> Vec<String> {
    (0..M)
        .flat_map(|i| (0..3).map(move |k| sig::quad_position(i, k)))
        .collect()
}

fn command_outputs(vars: &mut Vec<Var>) {
    // t_r depends on the whole measured configuration (W of Eq. 21) and the payload twist (Eq. 35).
    let mut tension_deps = payload_inputs(true, true);
    tension_deps.extend(all_quad_positions());
    for i in 0..M {
        let mut thrust_deps = tension_deps.clone();
        thrust_deps.extend((0..3).map(|k| sig::quad_velocity(i, k)));
        thrust_deps.extend((0..4).map(|k| sig::quad_quaternion(i, k)));
        let mut torque_deps = thrust_deps.clone();
        torque_deps.extend((0..3).map(|k| sig::quad_body_rates(i, k)));
        vars.push(output(
            sig::quad_thrust(i),
            "N",
            "thrust tau_i along body +z (Eq. 43)",
            &thrust_deps,
            move |s| {
                s.out()
                    .commands
                    .get(i)
                    .map(|c| c.thrust)
                    .unwrap_or(f64::NAN)
            },
        ));
        for k in 0..3 {
            vars.push(output(
                sig::quad_torque(i, k),
                "N.m",
                "body torque zeta_i (Eq. 44), NWU body frame",
                &torque_deps,
                move |s| {
                    s.out()
                        .commands
                        .get(i)
                        .map(|c| v3(&c.torque, k))
                        .unwrap_or(f64::NAN)
                },
            ));
        }
    }
    let mut haptic_deps: Vec<String> = (0..6).map(sig::haptic_q_dot).collect();
    haptic_deps.extend((0..3).map(sig::hmn_velocity));
    haptic_deps.extend((0..3).map(sig::hmn_rpy_rate));
    haptic_deps.extend(payload_inputs(false, true));
    for k in 0..6 {
        let unit = if k < 3 { "N" } else { "N.m" };
        vars.push(output(
            sig::haptic_force(k),
            unit,
            "haptic wrench tau_HD (Eq. 47)",
            &haptic_deps,
            move |s| s.out().haptic.get(k).copied().unwrap_or(f64::NAN),
        ));
    }
}

fn reference_outputs(vars: &mut Vec<Var>) {
    type Get = fn(&SharedControllerFmu, usize) -> f64;
    let rows: [(&str, &str, &str, Get); 6] = [
        (
            "ref.p",
            "m",
            "payload reference position p_ref, F_W",
            |s, k| v3(&s.controller.references.payload.p, k),
        ),
        (
            "ref.rpy",
            "rad",
            "payload reference roll-pitch-yaw (Z-Y-X)",
            |s, k| v3(&rpy_from_rotation(&s.controller.references.payload.r), k),
        ),
        ("ref.v", "m/s", "payload reference velocity, F_W", |s, k| {
            s.controller
                .references
                .payload
                .x_dot
                .get(k)
                .copied()
                .unwrap_or(f64::NAN)
        }),
        (
            "ref.omega",
            "rad/s",
            "payload reference angular velocity, F_W",
            |s, k| {
                s.controller
                    .references
                    .payload
                    .x_dot
                    .get(k + 3)
                    .copied()
                    .unwrap_or(f64::NAN)
            },
        ),
        (
            "ref.a",
            "m/s2",
            "payload reference acceleration, F_W",
            |s, k| {
                s.controller
                    .references
                    .payload
                    .x_ddot
                    .get(k)
                    .copied()
                    .unwrap_or(f64::NAN)
            },
        ),
        (
            "ref.omega_dot",
            "rad/s2",
            "payload reference angular acceleration, F_W",
            |s, k| {
                s.controller
                    .references
                    .payload
                    .x_ddot
                    .get(k + 3)
                    .copied()
                    .unwrap_or(f64::NAN)
            },
        ),
    ];
    for (name, unit, text, get) in rows {
        for k in 0..3 {
            vars.push(output(
                format!("{name}[{}]", k + 1),
                unit,
                text,
                &[],
                move |s| get(s, k),
            ));
        }
    }
    for i in 0..M {
        for k in 0..3 {
            vars.push(output(
                format!("quad[{}].a_ref[{}]", i + 1, k + 1),
                "m",
                "anchor reference a_i,ref (Eq. 2), F_W",
                &[],
                move |s| {
                    s.controller
                        .references
                        .cables
                        .get(i)
                        .map(|c| v3(&c.uav.a, k))
                        .unwrap_or(f64::NAN)
                },
            ));
        }
        vars.push(
            output(
                format!("cable[{}].eta_des", i + 1),
                "rad",
                "desired elevation ^P eta_des,i (payload frame)",
                &[],
                move |s| {
                    s.controller
                        .references
                        .cables
                        .get(i)
                        .map(|c| c.eta_des)
                        .unwrap_or(f64::NAN)
                },
            )
            .display_unit("deg"),
        );
        vars.push(
            output(
                format!("cable[{}].alpha_des", i + 1),
                "rad",
                "desired azimuth ^P alpha_des,i (payload frame)",
                &[],
                move |s| {
                    s.controller
                        .references
                        .cables
                        .get(i)
                        .map(|c| c.alpha_des)
                        .unwrap_or(f64::NAN)
                },
            )
            .display_unit("deg"),
        );
    }
}

/// Elevation and azimuth (rad) of the measured cable i in F_P (Eq. 26 inverted).
fn measured_angles(s: &SharedControllerFmu, i: usize) -> (f64, f64) {
    let n = s.out().n.get(i).copied().unwrap_or_else(Vector3::z);
    let n_p = s.measured.payload.r.transpose() * n;
    (n_p.z.clamp(-1.0, 1.0).asin(), n_p.y.atan2(n_p.x))
}

fn diagnostic_outputs(vars: &mut Vec<Var>) {
    let wrench_deps = payload_inputs(true, true);
    for k in 0..6 {
        let unit = if k < 3 { "N" } else { "N.m" };
        vars.push(output(
            format!("wrench.f_r[{}]", k + 1),
            unit,
            "task-space wrench f_r (Eq. 35), F_W",
            &wrench_deps,
            move |s| s.out().wrench.get(k).copied().unwrap_or(f64::NAN),
        ));
    }
    let mut tension_deps = payload_inputs(true, true);
    tension_deps.extend(all_quad_positions());
    for i in 0..M {
        vars.push(output(
            format!("cable[{}].t_ref", i + 1),
            "N",
            "reference tension t_r,i (Eq. 38-42)",
            &tension_deps,
            move |s| s.out().tensions.get(i).copied().unwrap_or(f64::NAN),
        ));
        let mut angle_deps = payload_inputs(true, false);
        angle_deps.extend((0..3).map(|k| sig::quad_position(i, k)));
        vars.push(
            output(
                format!("cable[{}].eta_meas", i + 1),
                "rad",
                "measured elevation of cable i in F_P",
                &angle_deps,
                move |s| measured_angles(s, i).0,
            )
            .display_unit("deg"),
        );
        vars.push(
            output(
                format!("cable[{}].alpha_meas", i + 1),
                "rad",
                "measured azimuth of cable i in F_P",
                &angle_deps,
                move |s| measured_angles(s, i).1,
            )
            .display_unit("deg"),
        );
    }
    let deps: Vec<&str> = tension_deps.iter().map(String::as_str).collect();
    vars.push(Variable::integer("tension.status", |s: &SharedControllerFmu| s.out().status).output(&deps)
        .describe("tension distribution: 0 optimal, 1 infeasible (last valid kept), 2 rank deficient, 3 solver failure, 4 invalid input"));
    vars.push(
        Variable::integer("tension.iterations", |s: &SharedControllerFmu| {
            i32::try_from(s.out().iterations).unwrap_or(i32::MAX)
        })
        .output(&deps)
        .describe("active-set changes or interior-point iterations of the last solve"),
    );
}

impl Model for SharedControllerFmu {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "SharedController".into(),
            model_identifier: "SharedController".into(),
            description: format!(
                "Shared controller of Masone & Stegagno (JIRS 2021) for {M} quadrotors: reference generation, \
                 task-space control (Eq. 35), tension distribution (Eq. 38-42), joint-space control (Eq. 43-44), \
                 haptic feedback (Eq. 47)"
            ),
            default_start_time: 0.0,
            default_stop_time: 10.0,
            default_step_size: super::params::DEFAULT_SAMPLE_TIME,
            variable_step: true,
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut vars = Vec::new();
        physical_parameters(&mut vars);
        tension_parameters(&mut vars);
        shaper_parameters(&mut vars);
        gain_parameters(&mut vars);
        reference_parameters(&mut vars);
        measured_inputs(&mut vars);
        operator_inputs(&mut vars);
        command_outputs(&mut vars);
        reference_outputs(&mut vars);
        diagnostic_outputs(&mut vars);
        inputs_diagnostics(&mut vars);
        vars
    }

    fn new(ctx: &Context) -> Result<Self, String> {
        let params = SharedParams::nominal(M);
        let measured = nominal_measured(M);
        let resources = ctx.resources.map(std::path::Path::to_path_buf);
        let obstacles = obstacles_of(DEFAULT_SCENARIO, resources.as_deref())?;
        let mut controller = SharedController::new(params.clone(), &obstacles, 0.0, &measured)?;
        let operator = Operator::default();
        controller.evaluate(&measured, &operator);
        Ok(SharedControllerFmu {
            params,
            solver_code: 0,
            measured,
            payload_q: [1.0, 0.0, 0.0, 0.0],
            quad_q: vec![[1.0, 0.0, 0.0, 0.0]; M],
            operator,
            scenario: DEFAULT_SCENARIO.to_string(),
            dib_reading: 0,
            resources,
            controller,
            built_scenario: DEFAULT_SCENARIO.to_string(),
            initialized: false,
        })
    }

    fn initialize(&mut self, _ctx: &Context, start_time: f64) -> Result<(), String> {
        self.rebuild(start_time)?;
        self.initialized = true;
        self.update_outputs(start_time)
    }

    fn update_outputs(&mut self, t: f64) -> Result<(), String> {
        if !self.initialized {
            // Initialization Mode: parameters may still change; start from them at the measured pose.
            self.rebuild(t)?;
        }
        self.sync_measured();
        self.controller.params.task = self.params.task.clone();
        self.controller.params.joint = self.params.joint.clone();
        self.controller.params.haptic = self.params.haptic.clone();
        self.controller.refresh_gains();
        self.controller.evaluate(&self.measured, &self.operator);
        Ok(())
    }

    fn do_step(&mut self, _ctx: &Context, t: f64, h: f64) -> Result<StepOutcome, String> {
        self.controller.step(t, h, &self.operator)?;
        self.sync_measured();
        self.controller.evaluate(&self.measured, &self.operator);
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    fn save_state(&self, out: &mut Vec<u8>) -> Result<(), String> {
        self.save(out)
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        self.load(bytes)
    }
}
