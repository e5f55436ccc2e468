//! Cost of one communication step (h = 2 ms, default substeps) at m = 8 and m = 12, and the
//! real-time factor h / cost. Run: `cargo bench -p fmu-plant --bench step`.
//!
//! Measured: the plant world (rapier steps, forces, tensions), plus clearance against the default
//! scenario's obstacles and the outputs; and the whole FMU model at this build's m.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing, clippy::panic)]

use std::hint::black_box;
use std::time::Instant;

use acts_interface::Scenario;
use fmu_plant::clearance::Clearance;
use fmu_plant::params::Params;
use fmu_plant::{CablePlantFmu, Inputs, Plant, PlantConfig};

const H: f64 = 0.002;
const STEPS: usize = 2000;
const ROUNDS: usize = 7;

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

fn hover_inputs(cfg: &PlantConfig) -> Inputs {
    let m = cfg.m();
    let mut u = Inputs::zero(m);
    // Roughly hover: the quadrotor's weight plus its share of the payload's.
    let tau = (cfg.quad.mass + cfg.payload.mass / m as f64) * cfg.gravity;
    u.thrust.iter_mut().for_each(|t| *t = tau);
    u
}

fn bench_plant(m: usize) -> f64 {
    let scenario = Scenario::default_scenario().unwrap();
    let mut cfg = PlantConfig::nominal(m, &scenario.start);
    cfg.obstacles = scenario.obstacles;
    let u = hover_inputs(&cfg);
    let rounds = (0..ROUNDS)
        .map(|_| {
            let mut plant = Plant::new(cfg.clone()).unwrap();
            let mut c = Clearance::new(m);
            for _ in 0..100 {
                plant.step(&u, H).unwrap();
            }
            let t0 = Instant::now();
            for _ in 0..STEPS {
                plant.step(&u, H).unwrap();
                c.update(&plant);
                black_box(plant.cable(0));
            }
            t0.elapsed().as_secs_f64() / STEPS as f64
        })
        .collect();
    median(rounds)
}

fn bench_fmu() -> f64 {
    let params = Params {
        scenario: String::new(),
        ..Params::default()
    };
    let rounds = (0..ROUNDS)
        .map(|_| {
            let mut f = CablePlantFmu::standalone(params.clone()).unwrap();
            let u = hover_inputs(&f.plant().cfg);
            *f.inputs_mut() = u;
            let t0 = Instant::now();
            for _ in 0..STEPS {
                f.advance(H).unwrap();
                black_box(f.outputs());
            }
            t0.elapsed().as_secs_f64() / STEPS as f64
        })
        .collect();
    median(rounds)
}

fn main() {
    let defaults = PlantConfig::default();
    println!(
        "communication step h = {} ms, substeps = {}, solver iterations = {}",
        H * 1e3,
        defaults.substeps,
        defaults.solver_iterations
    );
    for m in [8, 12] {
        let cost = bench_plant(m);
        println!(
            "plant + clearance (default scenario), m = {m:2}: {:7.1} us per step, real-time factor {:6.0}x",
            cost * 1e6,
            H / cost
        );
    }
    let cost = bench_fmu();
    println!(
        "CablePlantFmu::advance, m = {:2}:              {:7.1} us per step, real-time factor {:6.0}x",
        acts_interface::M,
        cost * 1e6,
        H / cost
    );
}
