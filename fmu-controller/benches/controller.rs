//! Cost of one shared-controller period (reference step + closed-loop evaluation: Eq. 35, the
//! tension distribution Eq. 38-42, Eq. 43-44 for every quadrotor and Eq. 47) at m = 8 and m = 12,
//! on a perturbed hover. Target: < 50 us at m = 8, no heap allocation per
//! step; after criterion's report the allocations per step are counted and printed.
//!
//! Run: `cargo bench -p fmu-controller --bench controller`.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};

use acts_interface::Geometry;
use criterion::{BenchmarkId, Criterion};
use fmu_controller::shared::{Measured, Operator, SharedController, SharedParams};
use nalgebra::{Rotation3, Vector3};

/// Counts every allocation of the process (the benchmark is single-threaded while counting).
struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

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

/// The nominal formation at (0, 0, 2) with small position and attitude errors, moving slowly.
fn perturbed(m: usize) -> Measured {
    let mut measured = Measured::at_rest(m);
    let p = Vector3::new(0.01, -0.02, 2.0);
    measured.payload.p = p;
    measured.payload.r = Rotation3::from_euler_angles(0.01, -0.02, 0.03).into_inner();
    measured.payload.x_dot[0] = 0.05;
    for (i, (quad, a)) in measured
        .quads
        .iter_mut()
        .zip(Geometry::nominal(m).anchors_in_payload_frame())
        .enumerate()
    {
        let wobble = 0.01 * (i as f64).sin();
        quad.a =
            p + measured.payload.r * Vector3::from(a) + Vector3::new(wobble, -wobble, 0.5 * wobble);
        quad.a_dot = Vector3::new(0.05, 0.0, 0.0);
        quad.r = Rotation3::from_euler_angles(0.1 * wobble, -0.2, 0.0).into_inner();
        quad.omega_b = Vector3::new(0.01, 0.0, -0.02);
    }
    measured
}

fn setup(m: usize) -> (SharedController, Measured, Operator) {
    let mut measured = perturbed(m);
    let controller = SharedController::new(SharedParams::nominal(m), &[], 0.0, &measured).unwrap();
    // Measured pose off the reference: position and attitude errors for Eq. 35 to act on.
    measured.payload.p += Vector3::new(0.02, -0.01, 0.01);
    measured.payload.r =
        Rotation3::from_euler_angles(0.0, 0.0, 0.02).into_inner() * measured.payload.r;
    // No command: the references stay put while the measured state is held perturbed, so every
    // period solves a feasible, non-trivial tension distribution (a moving command would drift the
    // reference away from the frozen measurement until the wrench became infeasible).
    let operator = Operator::default();
    (controller, measured, operator)
}

/// One controller period T: evaluate at t, then advance the references to t + T.
fn period(c: &mut SharedController, measured: &Measured, operator: &Operator, t: &mut f64) {
    let t_s = c.params.t_s;
    c.evaluate(measured, operator);
    c.step(*t, t_s, operator).unwrap();
    *t += t_s;
}

fn bench(crit: &mut Criterion) {
    let mut group = crit.benchmark_group("shared_controller_period");
    for m in [8usize, 12] {
        let (mut c, measured, operator) = setup(m);
        let mut t = 0.0;
        group.bench_with_input(BenchmarkId::from_parameter(format!("m={m}")), &m, |b, _| {
            b.iter(|| {
                period(&mut c, black_box(&measured), black_box(&operator), &mut t);
                black_box(c.out.commands.first().map(|cmd| cmd.thrust));
            })
        });
    }
    group.finish();
}

fn count_allocations() {
    for m in [8usize, 12] {
        let (mut c, measured, operator) = setup(m);
        let mut t = 0.0;
        for _ in 0..100 {
            period(&mut c, &measured, &operator, &mut t);
        }
        let steps = 10_000;
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        for _ in 0..steps {
            period(&mut c, &measured, &operator, &mut t);
        }
        let allocations = ALLOCATIONS.load(Ordering::Relaxed) - before;
        println!(
            "m = {m}: {allocations} heap allocations in {steps} controller periods; tension status {}",
            c.out.status
        );
    }
}

fn main() {
    let mut crit = Criterion::default().configure_from_args();
    bench(&mut crit);
    crit.final_summary();
    count_allocations();
}
