//! Heap allocations per communication step, counted by a global allocator: the plant's own per-step
//! work (noise, outputs, clearance) allocates nothing; rapier 0.36's step allocates a fixed few
//! temporary buffers per step inside its pipeline (not reachable from here), which must not grow.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};

use fmu_plant::hover::{static_tensions, Hover};
use fmu_plant::outputs::{Noise, Outputs};
use fmu_plant::params::Params;
use fmu_plant::sensors::Gaussian;
use fmu_plant::{CablePlantFmu, Inputs};

struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.load(Ordering::Relaxed)
}

/// The FMU at its defaults (default scenario, hover attitude), hovering at its statics.
fn hovering_fmu() -> (CablePlantFmu, Hover) {
    let f = CablePlantFmu::standalone(Params::default()).unwrap();
    let t = static_tensions(&f.plant().cfg).unwrap();
    let hover = Hover::new(f.plant(), &t);
    (f, hover)
}

fn steps(f: &mut CablePlantFmu, hover: &Hover, u: &mut Inputs, n: usize) -> u64 {
    let a0 = allocations();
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
    allocations() - a0
}

// One test only: the counter is global, and tests in one binary run on parallel threads.
#[test]
fn allocations_per_step() {
    let (mut f, hover) = hovering_fmu();
    let mut u = Inputs::zero(acts_interface::M);
    steps(&mut f, &hover, &mut u, 20);

    // Noise, outputs and clearance: nothing.
    let mut g = Gaussian::new(3);
    let mut out = Outputs::default();
    let noise = Noise::sample(&mut g, &f.plant().cfg.noise);
    out.update(f.plant(), &noise).unwrap();
    let a0 = allocations();
    for _ in 0..500 {
        let noise = Noise::sample(&mut g, &f.plant().cfg.noise);
        out.update(f.plant(), &noise).unwrap();
    }
    assert_eq!(allocations() - a0, 0, "noise and outputs allocated");
    assert!(
        out.clearance.min < 1e3,
        "the default scenario has obstacles"
    );

    // The whole step: rapier's fixed few, the same in every step once its buffers have grown.
    steps(&mut f, &hover, &mut u, 500);
    let first = steps(&mut f, &hover, &mut u, 500);
    let second = steps(&mut f, &hover, &mut u, 500);
    println!("allocations per FMU step: {:.2}", first as f64 / 500.0);
    assert_eq!(first, second, "allocations per step changed over time");
    assert!(first <= 500 * 6, "{first} allocations in 500 steps");
}
