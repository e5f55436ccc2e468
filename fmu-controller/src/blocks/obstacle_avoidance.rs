//! `ObstacleAvoidance.fmu`: the obstacle avoidance of Section 4.1.2, Eq. 27-28, computed by
//! [`crate::inputs::ObstacleAvoidance::update`], the call the reference chain of `SharedController`
//! makes on the reference system (p_ref, W R_P,ref, N_ref):
//!
//!   p_dot_obs   = - sum_j sum_k U(delta_jk) d_jk                                       (Eq. 27)
//!   omega_obs,i = (1 / |S_i|) sum_j sum_s (l_s / rho_i^2) n_ref,i x (- U(delta_js) d_js)  (Eq. 28)
//!
//! with U the potential of Fig. 4b (gain k, unbounded at delta_min, zero beyond delta_max,
//! saturated at U_max), delta and d the clearance and the unit direction from each obstacle j to
//! each sphere of the system's sphere model (the payload's, the cable's spheres at lever l_s, the
//! quadrotor's), and their time derivatives p_ddot_obs, omega_dot_obs,i (for W_dot_obs, Eq. 29)
//! by a first-order filtered difference over the sample time T (time constant tau_d).
//!
//! Time (module [`super::sampled`]): on the grid s_k = t_0 + k T. The outputs at a communication
//! point are sample k, computed from the inputs set there (direct feedthrough) and the filters'
//! memory; doStep(t, h) commits the sample of the inputs set at t.
//!
//! Parameters (fixed, the names `SharedController.fmu` gives them): `world` (the obstacles: a file
//! in the FMU's resources, `default.json`, `columns.json`, an absolute path, inline JSON or empty,
//! docs/interface.md); `obstacle.k` (m3/s), `obstacle.delta_min`, `obstacle.delta_max` (m),
//! `obstacle.U_max` (m/s), `obstacle.tau_d` (s), `obstacle.r_payload`, `obstacle.r_cable`,
//! `obstacle.r_quad` (m); `T` (s); `cable[i].b[1..3]` ^P b_i (m, F_P), `cable.length` rho_i (m).
//!
//! Inputs (the reference system, the outputs of `PayloadTrajectory.fmu` and `InternalMotion.fmu`):
//! `p_ref[1..3]` (m, F_W), `R_ref[r,c]` W R_P,ref (row r, column c), `cable[i].n_ref[1..3]` (unit
//! vector, F_W).
//!
//! Outputs: `p_dot_obs[1..3]` (m/s), `p_ddot_obs[1..3]` (m/s2), F_W; `cable[i].omega_obs[1..3]`
//! (rad/s), `cable[i].omega_dot_obs[1..3]` (rad/s2), F_W; `min_clearance` (m, the smallest
//! clearance of every sphere, infinite without obstacles). The payload terms read p_ref, cable i's
//! terms p_ref, R_ref and n_ref,i, `min_clearance` every input (ModelStructure; a potential is zero
//! beyond delta_max, so an input declared may not change an output there). FMU state: parameters,
//! world, inputs and the filters' memory.

use std::path::Path;

use acts_interface::world::DEFAULT_WORLD;
use acts_interface::{Obstacle, World, M};
use fmi_export::table::{indexed, Table};
use fmi_export::{place, Context, ModelInfo, StateReader, StateWriter, Variability, Variable};
use nalgebra::{Matrix3, Vector3};

use super::axis;
use super::sampled::{SampledBlock, SampledFmu};
use crate::inputs::obstacle::ObstacleState;
use crate::inputs::ObstacleAvoidance;
use crate::shared::SharedParams;

const WORLD: &str = "obstacles, the same world as the plant's: a file in the FMU's resources \
                     (default.json, columns.json) or an absolute path, inline JSON starting with {, \
                     or empty for none (docs/interface.md)";

/// Eq. 27-28 with its parameters, inputs, filters and outputs (see the module documentation).
pub struct ObstacleAvoidanceBlock {
    /// The controller's parameters; this block reads the obstacle avoidance's, T and the formation.
    params: SharedParams,
    world: String,
    /// The obstacles of `built_world`, F_W.
    obstacles: Vec<Obstacle>,
    built_world: String,
    /// p_ref (m), W R_P,ref, N_ref (F_W).
    p_ref: Vector3<f64>,
    r_ref: Matrix3<f64>,
    n_ref: Vec<Vector3<f64>>,
    /// The filters after the last committed sample, and the sample previewed (its outputs).
    memory: ObstacleAvoidance,
    next: ObstacleAvoidance,
}

/// `ObstacleAvoidance.fmu`'s model.
pub type ObstacleAvoidanceFmu = SampledFmu<ObstacleAvoidanceBlock>;
type Fmu = ObstacleAvoidanceFmu;

fn obstacles_of(world: &str, resources: Option<&Path>) -> Result<Vec<Obstacle>, String> {
    World::resolve(world, resources)
        .map(|s| s.obstacles)
        .map_err(|e| e.to_string())
}

impl ObstacleAvoidanceBlock {
    /// The block of Eq. 27-28 as the reference chain builds it.
    fn build(params: &SharedParams, obstacles: &[Obstacle]) -> Result<ObstacleAvoidance, String> {
        params.validate()?;
        let s = &params.system;
        ObstacleAvoidance::new(params.obstacles, obstacles, &s.b, &s.rho)
    }

    /// The obstacles of `world`, read only if it is not the one already read.
    fn read_world(&mut self, world: &str, resources: Option<&Path>) -> Result<(), String> {
        if world != self.built_world {
            self.obstacles = obstacles_of(world, resources)?;
            self.built_world = world.to_string();
        }
        Ok(())
    }
}

fn cable_length(s: &Fmu) -> f64 {
    s.block
        .params
        .system
        .rho
        .first()
        .copied()
        .unwrap_or(f64::NAN)
}

fn set_cable_length(s: &mut Fmu, x: f64) {
    s.block.params.system.rho.iter_mut().for_each(|r| *r = x)
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.fixed("world",              "",     WORLD,                                               place!(s.block.world)).shared_with_peers();
    t.fixed("obstacle.k",         "m3/s", "potential gain k of U (Fig. 4b)",                   place!(s.block.params.obstacles.potential.k)).min(0.0);
    t.fixed("obstacle.delta_min", "m",    "clearance where U is unbounded",                    place!(s.block.params.obstacles.potential.delta_min)).min(0.0);
    t.fixed("obstacle.delta_max", "m",    "clearance beyond which U = 0",                      place!(s.block.params.obstacles.potential.delta_max)).min(0.0);
    t.fixed("obstacle.U_max",     "m/s",  "saturation of U",                                   place!(s.block.params.obstacles.potential.u_max)).min(0.0);
    t.fixed("obstacle.tau_d",     "s",    "filter time constant of the numerical derivatives", place!(s.block.params.obstacles.tau_d)).min(0.0);
    t.fixed("obstacle.r_payload", "m",    "radius of the payload's sphere",                    place!(s.block.params.obstacles.spheres.payload_radius)).min(0.0);
    t.fixed("obstacle.r_cable",   "m",    "radius of each cable sphere",                       place!(s.block.params.obstacles.spheres.cable_radius)).min(0.0);
    t.fixed("obstacle.r_quad",    "m",    "radius of each quadrotor's sphere",                 place!(s.block.params.obstacles.spheres.quad_radius)).min(0.0);
    t.push(Variable::real("T", |s: &Fmu| s.block.params.t_s).set_real(|s, x| s.block.params.set_sample_time(x)).parameter(Variability::Fixed).unit("s").describe("controller sample time T (the derivative filters' step)")).min(0.0);
    t.push(Variable::real("cable.length", cable_length).set_real(set_cable_length).parameter(Variability::Fixed).unit("m").describe("cable length rho_i (all cables)")).min(0.0);
    for i in 0..M { for k in 0..3 { t.fixed(indexed("cable[#].b[#]", &[i, k]), "m", "attachment point ^P b_i on the payload, F_P", place!(s.block.params.system.b[i][k])); } }
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(indexed("p_ref[#]", &[k]), "m", format!("payload reference position p_ref, {}, F_W", axis(k)), place!(s.block.p_ref[k])); }
    for r in 0..3 { for c in 0..3 { t.input(indexed("R_ref[#,#]", &[r, c]), "1", format!("payload reference attitude W R_P,ref, row {}, column {}", r + 1, c + 1), place!(s.block.r_ref[(r, c)])); } }
    for i in 0..M { for k in 0..3 { t.input(indexed("cable[#].n_ref[#]", &[i, k]), "1", format!("reference cable direction n_ref,i, {}, F_W", axis(k)), place!(s.block.n_ref[i][k])); } }
}

/// What cable i's terms read: p_ref, R_ref and n_ref,i.
fn cable_inputs(i: usize) -> Vec<String> {
    let mut out: Vec<String> = (0..3).map(|k| indexed("p_ref[#]", &[k])).collect();
    out.extend((0..9).map(|e| indexed("R_ref[#,#]", &[e / 3, e % 3])));
    out.extend((0..3).map(|k| indexed("cable[#].n_ref[#]", &[i, k])));
    out
}

fn at(v: Option<&Vector3<f64>>, k: usize) -> f64 {
    v.and_then(|v| v.get(k)).copied().unwrap_or(f64::NAN)
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    let payload: Vec<String> = (0..3).map(|k| indexed("p_ref[#]", &[k])).collect();
    for k in 0..3 { t.output(indexed("p_dot_obs[#]", &[k]), "m/s", format!("obstacle velocity input p_dot_obs (Eq. 27), {}, F_W", axis(k)), &payload, move |s: &Fmu| at(Some(s.block.next.p_dot_obs()), k)); }
    for k in 0..3 { t.output(indexed("p_ddot_obs[#]", &[k]), "m/s2", format!("its filtered derivative p_ddot_obs, {}, F_W", axis(k)), &payload, move |s: &Fmu| at(Some(s.block.next.p_ddot_obs()), k)); }
    for i in 0..M {
        let deps = cable_inputs(i);
        for k in 0..3 { t.output(indexed("cable[#].omega_obs[#]", &[i, k]), "rad/s", format!("obstacle angular velocity omega_obs,i of cable i (Eq. 28), {}, F_W", axis(k)), &deps, move |s: &Fmu| at(s.block.next.omega_obs().get(i), k)); }
        for k in 0..3 { t.output(indexed("cable[#].omega_dot_obs[#]", &[i, k]), "rad/s2", format!("its filtered derivative omega_dot_obs,i, {}, F_W", axis(k)), &deps, move |s: &Fmu| at(s.block.next.omega_dot_obs().get(i), k)); }
    }
    let mut every = payload.clone();
    every.extend((0..9).map(|e| indexed("R_ref[#,#]", &[e / 3, e % 3])));
    every.extend((0..M).flat_map(|i| (0..3).map(move |k| indexed("cable[#].n_ref[#]", &[i, k]))));
    t.output("min_clearance", "m", "smallest clearance of the system's spheres to the obstacles (infinite without)", &every, |s: &Fmu| s.block.next.min_clearance());
}

impl SampledBlock for ObstacleAvoidanceBlock {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "ObstacleAvoidance",
            format!(
                "Obstacle avoidance of Masone & Stegagno (JIRS 2021), Eq. 27-28, for {M} cables: \
                 the repulsive velocity p_dot_obs = -sum U(delta) d of the payload's sphere and the \
                 angular velocities omega_obs,i = (1/|S_i|) sum (l/rho_i^2) n_ref,i x (-U(delta) d) of \
                 each cable from its spheres, with the potential U of Fig. 4b, on the reference system \
                 (p_ref, R_ref, N_ref), and their filtered derivatives (tau_d), F_W"
            ),
            0.002
        )
    }

    fn variables(t: &mut Table<SampledFmu<Self>>) {
        parameters(t);
        inputs(t);
        outputs(t);
    }

    /// The controller's nominal parameters among the default world's obstacles, the reference at
    /// the origin, level, every cable vertical.
    fn nominal(ctx: &Context) -> Result<Self, String> {
        let params = SharedParams::nominal(M);
        let obstacles = obstacles_of(DEFAULT_WORLD, ctx.resources)?;
        let memory = Self::build(&params, &obstacles)?;
        Ok(ObstacleAvoidanceBlock {
            params,
            world: DEFAULT_WORLD.to_string(),
            obstacles,
            built_world: DEFAULT_WORLD.to_string(),
            p_ref: Vector3::zeros(),
            r_ref: Matrix3::identity(),
            n_ref: vec![Vector3::z(); M],
            next: memory.clone(),
            memory,
        })
    }

    fn sample_time(&self) -> f64 {
        self.params.t_s
    }

    fn rebuild(&mut self, ctx: &Context) -> Result<(), String> {
        let world = self.world.clone();
        self.read_world(&world, ctx.resources)?;
        self.restart()
    }

    /// Fresh filters (the obstacles of the world read last).
    fn restart(&mut self) -> Result<(), String> {
        self.memory = Self::build(&self.params, &self.obstacles)?;
        self.next = self.memory.clone();
        Ok(())
    }

    fn preview(&mut self) {
        self.next.copy_memory_from(&self.memory);
        self.next.update(&self.p_ref, &self.r_ref, &self.n_ref);
    }

    fn commit(&mut self) {
        self.memory.copy_memory_from(&self.next);
    }

    fn save(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&self.params)?;
        out.put(&self.world)?;
        out.put(&(&self.p_ref, &self.r_ref, &self.n_ref))?;
        out.put(&self.memory.state())
    }

    fn load(&mut self, ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let params: SharedParams = input.get()?;
        let world: String = input.get()?;
        let (p_ref, r_ref, n_ref): (Vector3<f64>, Matrix3<f64>, Vec<Vector3<f64>>) = input.get()?;
        let state: ObstacleState = input.get()?;
        crate::state::check_len("N_ref", n_ref.len(), M)?;
        let obstacles = if world == self.built_world {
            self.obstacles.clone()
        } else {
            obstacles_of(&world, ctx.resources)?
        };
        let mut memory = Self::build(&params, &obstacles)?;
        memory.set_state(state)?;
        self.next = memory.clone();
        self.memory = memory;
        (self.params, self.obstacles, self.built_world) = (params, obstacles, world.clone());
        (self.world, self.p_ref, self.r_ref, self.n_ref) = (world, p_ref, r_ref, n_ref);
        Ok(())
    }
}
