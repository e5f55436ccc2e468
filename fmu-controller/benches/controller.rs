//! Cost of one shared-controller period (reference step + closed-loop evaluation: Eq. 35, the
//! tension distribution Eq. 38-42, Eq. 43-44 for every quadrotor and Eq. 47) at m = 8 and m = 12,
//! following the reference with small errors among the columns of the rotation task, with a
//! back-and-forth operator command. Target: < 50 us at m = 8, no heap allocation per
//! step; after criterion's report the allocations per step are counted and printed.
//!
//! Run: `cargo bench -p fmu-controller --bench controller`.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

#[path = "../tests/common/measured.rs"]
mod measured;

use std::hint::black_box;

use acts_interface::world::COLUMNS_WORLD_JSON;
use acts_interface::World;
use acts_test_support::alloc::Counting;
use criterion::{BenchmarkId, Criterion};
use fmu_controller::shared::{Measured, Operator, SharedController, SharedParams};
use measured::{at_rest, follow};
use nalgebra::Vector3;

// Counted for the whole process: the benchmark is single-threaded while counting.
#[global_allocator]
static A: Counting = Counting;

/// The controller of `m` quadrotors, the nominal formation at rest at (0, 0, 4) among the columns
/// of the paper's rotation task.
fn setup(m: usize) -> (SharedController, Measured, Operator) {
    let measured = at_rest(m, Vector3::new(0.0, 0.0, 4.0), 0.0);
    let obstacles = World::from_json(COLUMNS_WORLD_JSON).unwrap().obstacles;
    let controller =
        SharedController::new(SharedParams::nominal(m), &obstacles, 0.0, &measured).unwrap();
    (controller, measured, Operator::default())
}

/// The measurement follows the reference with small errors (so every period solves a feasible,
/// non-trivial problem), and the operator pushes back and forth (translation and yaw, 0.5 Hz
/// square wave) so the DIB, the shapers and the obstacle avoidance all work.
fn sense(c: &SharedController, measured: &mut Measured, operator: &mut Operator, t: f64) {
    follow(measured, c, t);
    for quad in &mut measured.quads {
        quad.omega_b = Vector3::new(0.01, 0.0, -0.02);
    }
    let sign = if (t * std::f64::consts::PI / 2.0).sin() >= 0.0 {
        1.0
    } else {
        -1.0
    };
    operator.p_dot = Vector3::new(0.2, 0.1, 0.0) * sign;
    operator.rpy_rate = Vector3::new(0.0, 0.0, 0.1) * sign;
}

/// One controller period T: sense, evaluate at t, then advance the references to t + T.
fn period(c: &mut SharedController, measured: &mut Measured, operator: &mut Operator, t: &mut f64) {
    let t_s = c.params.t_s;
    sense(c, measured, operator, *t);
    c.evaluate(measured, operator);
    c.step(*t, t_s, operator).unwrap();
    *t += t_s;
}

fn bench(crit: &mut Criterion) {
    let mut group = crit.benchmark_group("shared_controller_period");
    for m in [8usize, 12] {
        let (mut c, mut measured, mut operator) = setup(m);
        let mut t = 0.0;
        group.bench_with_input(BenchmarkId::from_parameter(format!("m={m}")), &m, |b, _| {
            b.iter(|| {
                period(&mut c, black_box(&mut measured), &mut operator, &mut t);
                black_box(c.out.commands.first().map(|cmd| cmd.thrust));
            })
        });
    }
    group.finish();
}

fn count_allocations() {
    for m in [8usize, 12] {
        let (mut c, mut measured, mut operator) = setup(m);
        let mut t = 0.0;
        for _ in 0..100 {
            period(&mut c, &mut measured, &mut operator, &mut t);
        }
        let steps = 10_000;
        let mut optimal = 0;
        let allocations = Counting::count_global(|| {
            for _ in 0..steps {
                period(&mut c, &mut measured, &mut operator, &mut t);
                optimal += usize::from(c.out.status == 0);
            }
        });
        println!(
            "m = {m}: {allocations} heap allocations in {steps} controller periods; {optimal} optimal tension solves; min clearance {:.2} m",
            c.references.diagnostics.min_clearance
        );
    }
}

fn main() {
    let mut crit = Criterion::default().configure_from_args();
    bench(&mut crit);
    crit.final_summary();
    count_allocations();
}
