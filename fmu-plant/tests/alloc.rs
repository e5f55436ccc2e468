//! Heap allocations per communication step, counted by a global allocator: the plant's own per-step
//! work (noise, outputs, clearance) allocates nothing; rapier 0.36's step allocates a fixed few
//! temporary buffers per step inside its pipeline (not reachable from here), which must not grow.
//! Saving the FMU state over the one saved before (a master's rollback, every step) allocates once:
//! rapier's serializer writes its maps through a sorted copy (its island manager's joint links; the
//! broad phase's pair map too when parts overlap), which nothing outside rapier can avoid.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_test_support::alloc::Counting;
use fmi_export::harness::{Harness, Step};
use fmu_plant::hover::{static_tensions, Hover};
use fmu_plant::outputs::{Noise, Outputs};
use fmu_plant::params::Params;
use fmu_plant::sensors::Gaussian;
use fmu_plant::{CablePlantFmu, Inputs};

// Counted per thread (the plant's world steps on the calling thread): the test runner's own
// threads allocate at any time.
#[global_allocator]
static A: Counting = Counting;

/// The FMU at its defaults (default world, hover attitude) with this `cable.model`, hovering at
/// its statics.
fn hovering_fmu(cable_model: i32) -> (CablePlantFmu, Hover) {
    let f = CablePlantFmu::standalone(Params {
        cable_model,
        ..Params::default()
    })
    .unwrap();
    let t = static_tensions(&f.plant().cfg).unwrap();
    let hover = Hover::new(f.plant(), &t);
    (f, hover)
}

fn steps(f: &mut CablePlantFmu, hover: &Hover, u: &mut Inputs, n: usize) -> usize {
    Counting::count_on_this_thread(|| {
        for _ in 0..n {
            hover.inputs(f.plant(), u);
            // Field by field: the derived clone_from of `Inputs` would clone its vectors anew.
            let x = f.inputs_mut();
            x.thrust.copy_from_slice(&u.thrust);
            x.torque.copy_from_slice(&u.torque);
            x.f_quad.copy_from_slice(&u.f_quad);
            x.f_payload = u.f_payload;
            f.advance(0.002).unwrap();
        }
    })
}

/// Allocations of `n` fmi2GetFMUstate calls over a state saved before, through the export layer,
/// on an instance at its defaults (the default world's obstacles) after a few steps.
fn state_saves(n: usize) -> usize {
    let mut f = Harness::<CablePlantFmu>::instantiate("alloc", None).unwrap();
    f.initialize(0.0, None).unwrap();
    let mut state = f.get_state().unwrap();
    for k in 0..10 {
        assert_eq!(f.do_step(k as f64 * 0.002, 0.002).unwrap(), Step::Completed);
        f.get_state_into(&mut state).unwrap();
    }
    Counting::count_on_this_thread(|| {
        for _ in 0..n {
            f.get_state_into(&mut state).unwrap();
        }
    })
}

// One test: its parts share the hovering plant.
#[test]
fn allocations_per_step() {
    let (mut f, hover) = hovering_fmu(0);
    let mut u = Inputs::zero(acts_interface::M);
    steps(&mut f, &hover, &mut u, 20);

    // Noise, outputs and clearance: nothing.
    let mut g = Gaussian::new(3);
    let mut out = Outputs::default();
    let noise = Noise::sample(&mut g, &f.plant().cfg.noise);
    out.update(f.plant(), &noise).unwrap();
    let allocations = Counting::count_on_this_thread(|| {
        for _ in 0..500 {
            let noise = Noise::sample(&mut g, &f.plant().cfg.noise);
            out.update(f.plant(), &noise).unwrap();
        }
    });
    assert_eq!(allocations, 0, "noise and outputs allocated");
    assert!(out.clearance.min < 1e3, "the default world has obstacles");

    // The whole step: rapier's fixed few, the same in every step once its buffers have grown.
    steps(&mut f, &hover, &mut u, 500);
    let first = steps(&mut f, &hover, &mut u, 500);
    let second = steps(&mut f, &hover, &mut u, 500);
    println!("allocations per FMU step: {:.2}", first as f64 / 500.0);
    assert_eq!(first, second, "allocations per step changed over time");
    assert!(first <= 500 * 6, "{first} allocations in 500 steps");

    // Elastic cables: setting their softness adds nothing per step.
    let (mut f, hover) = hovering_fmu(1);
    steps(&mut f, &hover, &mut u, 500);
    let elastic = steps(&mut f, &hover, &mut u, 500);
    println!(
        "allocations per FMU step, elastic cables: {:.2}",
        elastic as f64 / 500.0
    );
    assert_eq!(
        elastic,
        steps(&mut f, &hover, &mut u, 500),
        "elastic: allocations grew"
    );
    assert!(
        elastic <= first,
        "elastic: {elastic} allocations in 500 steps, rigid {first}"
    );

    let first = state_saves(200);
    let second = state_saves(200);
    println!(
        "allocations per FMU state save: {:.2}",
        first as f64 / 200.0
    );
    assert_eq!(first, second, "allocations per save changed");
    assert!(first <= 200, "{first} allocations in 200 saves");
}
