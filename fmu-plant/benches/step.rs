//! Cost of one communication step (h = 2 ms, default substeps) at m = 8 and m = 12, and the
//! real-time factor h / cost. Run: `cargo bench -p fmu-plant --bench step`.
//!
//! Measured: the plant world (rapier steps, forces, tensions), plus clearance against the default
//! scenario's obstacles and the outputs; and the whole FMU model at this build's m.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::hint::black_box;
use std::time::Instant;

use acts_interface::Scenario;
use fmu_plant::clearance::Clearance;
use fmu_plant::hover::{self, Hover};
use fmu_plant::params::Params;
use fmu_plant::{CablePlantFmu, Inputs, Plant, PlantConfig};

const H: f64 = 0.002;
const STEPS: usize = 2000;
const ROUNDS: usize = 7;

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// The formation hovering at its statics (quadrotors tilted along their thrust), as under a
/// controller: cables taut, no contacts.
fn hovering(mut cfg: PlantConfig) -> (Plant, Hover) {
    let t = hover::static_tensions(&cfg).unwrap();
    hover::tilt_for_statics(&mut cfg, &t);
    let plant = Plant::new(cfg).unwrap();
    let h = Hover::new(&plant, &t);
    (plant, h)
}

fn bench_plant(m: usize) -> f64 {
    let scenario = Scenario::default_scenario().unwrap();
    let mut cfg = PlantConfig::nominal(m, &scenario.start);
    cfg.obstacles = scenario.obstacles;
    let rounds = (0..ROUNDS)
        .map(|_| {
            let (mut plant, hover) = hovering(cfg.clone());
            let mut u = Inputs::zero(m);
            let mut c = Clearance::new(m);
            let t0 = Instant::now();
            for _ in 0..STEPS {
                hover.inputs(&plant, &mut u);
                plant.step(&u, H).unwrap();
                c.update(&plant);
                black_box(plant.cable(0));
            }
            assert_eq!(
                plant.state.contacts, 0,
                "the benchmark formation touched something"
            );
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
            let t = hover::static_tensions(&f.plant().cfg).unwrap();
            let hover = Hover::new(f.plant(), &t);
            let mut u = Inputs::zero(acts_interface::M);
            let t0 = Instant::now();
            for _ in 0..STEPS {
                hover.inputs(f.plant(), &mut u);
                f.inputs_mut().clone_from(&u);
                f.advance(H).unwrap();
                black_box(f.outputs());
            }
            t0.elapsed().as_secs_f64() / STEPS as f64
        })
        .collect();
    median(rounds)
}

/// Plant steps alone (no obstacles, no clearance): how the cost splits over m and substeps.
fn explore() {
    for (m, substeps, iters, stab) in [
        (8, 1, 2, 1),
        (8, 1, 2, 0),
        (12, 1, 2, 1),
        (8, 1, 4, 1),
        (8, 1, 1, 1),
    ] {
        let mut cfg = PlantConfig::nominal(m, &acts_interface::Start::default());
        cfg.substeps = substeps;
        cfg.solver_iterations = iters;
        let (mut plant, hover) = hovering(cfg);
        plant.state.params.num_internal_stabilization_iterations = stab;
        let mut u = Inputs::zero(m);
        let mut stretch: f64 = 0.0;
        let t0 = Instant::now();
        for _ in 0..STEPS {
            hover.inputs(&plant, &mut u);
            plant.step(&u, H).unwrap();
            stretch = stretch.max(plant.cable(0).unwrap().stretch.abs());
        }
        let cost = t0.elapsed().as_secs_f64() / STEPS as f64;
        println!(
            "m = {m:2}, substeps {substeps}, iterations {iters}, stabilization {stab}: {:7.1} us (cable 1 |stretch| <= {stretch:.1e} m)",
            cost * 1e6
        );
    }
}

/// The default scenario at m = 8: plant steps alone, then clearance alone.
fn explore_scenario() {
    let scenario = Scenario::default_scenario().unwrap();
    let mut cfg = PlantConfig::nominal(8, &scenario.start);
    cfg.obstacles = scenario.obstacles;
    let (mut plant, hover) = hovering(cfg);
    let mut u = Inputs::zero(8);
    let t0 = Instant::now();
    for _ in 0..STEPS {
        hover.inputs(&plant, &mut u);
        plant.step(&u, H).unwrap();
    }
    let step = t0.elapsed().as_secs_f64() / STEPS as f64;
    let mut c = Clearance::new(8);
    let t0 = Instant::now();
    for _ in 0..STEPS {
        c.update(black_box(&plant));
    }
    let clearance = t0.elapsed().as_secs_f64() / STEPS as f64;
    println!(
        "default scenario, m = 8: step {:.1} us, clearance {:.1} us",
        step * 1e6,
        clearance * 1e6
    );
}

/// fmi2GetFMUstate / fmi2SetFMUstate cost (the master's rollback) and the state's size.
fn bench_state() {
    use fmi_export::Model;
    let mut f = CablePlantFmu::standalone(Params::default()).unwrap();
    f.advance(H).unwrap();
    let mut bytes = Vec::new();
    let n = 200;
    let t0 = Instant::now();
    for _ in 0..n {
        bytes.clear();
        f.save_state(&mut bytes).unwrap();
    }
    let save = t0.elapsed().as_secs_f64() / n as f64;
    let t0 = Instant::now();
    for _ in 0..n {
        f.load_state(black_box(&bytes)).unwrap();
    }
    let load = t0.elapsed().as_secs_f64() / n as f64;
    println!(
        "FMU state, m = {:2}: {} bytes, save {:.1} us, restore {:.1} us",
        acts_interface::M,
        bytes.len(),
        save * 1e6,
        load * 1e6
    );
}

fn main() {
    if std::env::var_os("PLANT_BENCH_EXPLORE").is_some() {
        explore_scenario();
    }
    if std::env::var_os("PLANT_BENCH_EXPLORE").is_some() {
        explore();
        return;
    }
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
    bench_state();
}
