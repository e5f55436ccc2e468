//! Mean time per tension-distribution solve (Eq. 38-42) for the active-set solver and Clarabel
//! (full and reduced form), at (n, m) = (6, 8) and (6, 12), on the same random feasible problems.
//! After criterion's report, prints each solver's mean time as a ratio to Clarabel (full form)
//! measured in the same run.
//!
//! Run: `cargo bench -p fmu-controller --bench tension`.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

#[path = "../tests/common/random.rs"]
mod random;

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion};
use fmu_controller::tension::{Solver, Status, TensionDistribution};
use nalgebra::{DMatrix, DVector};
use random::{random_wrench_matrix, Rng};

const SOLVERS: [Solver; 3] = [Solver::ActiveSet, Solver::Clarabel, Solver::ClarabelReduced];
const PROBLEMS: usize = 64;

struct Case {
    w: DMatrix<f64>,
    w_r: Vec<f64>,
    t_min: Vec<f64>,
    t_max: Vec<f64>,
}

/// Random upward cables on a 1 x 1 x 0.4 m payload, bounds 0.1..10 N (paper Section 5), and
/// w_r = W t* for t* in the box with some entries on the bounds (so bounds are active).
fn random_case(rng: &mut Rng, m: usize) -> Case {
    let w = random_wrench_matrix(rng, m);
    let (t_min, t_max) = (vec![0.1; m], vec![10.0; m]);
    let t_star = DVector::from_iterator(
        m,
        (0..m).map(|_| match rng.uniform(0.0, 1.0) {
            x if x < 0.2 => 0.1,
            x if x < 0.4 => 10.0,
            _ => rng.uniform(0.1, 10.0),
        }),
    );
    let w_r = (&w * t_star).as_slice().to_vec();
    Case {
        w,
        w_r,
        t_min,
        t_max,
    }
}

/// Consecutive controller steps: the formation and the tensions behind w_r drift slowly, so the
/// active set rarely changes and the active-set solver's warm start pays off.
fn sequence(rng: &mut Rng, m: usize) -> Vec<Case> {
    let base = random_case(rng, m);
    let drift = random_case(rng, m).w;
    (0..PROBLEMS)
        .map(|k| {
            let phase = k as f64 * 0.01;
            let w = &base.w + &drift * (0.05 * phase.sin());
            let t_star = DVector::from_iterator(
                m,
                (0..m).map(|i| (5.05 + 6.0 * (phase + i as f64).sin()).clamp(0.1, 10.0)),
            );
            let w_r = (&w * t_star).as_slice().to_vec();
            Case {
                w,
                w_r,
                t_min: base.t_min.clone(),
                t_max: base.t_max.clone(),
            }
        })
        .collect()
}

fn solve_all(td: &mut TensionDistribution, cases: &[Case]) {
    for c in cases {
        let r = td.solve(black_box(&c.w), black_box(&c.w_r), &c.t_min, &c.t_max, 0.5);
        assert_eq!(r.status, Status::Optimal);
        black_box(r.tensions);
    }
}

/// Mean seconds per solve over `rounds` passes through `cases` (for the ratio table).
fn mean_solve_time(td: &mut TensionDistribution, cases: &[Case], rounds: usize) -> f64 {
    solve_all(td, cases);
    let start = Instant::now();
    for _ in 0..rounds {
        solve_all(td, cases);
    }
    start.elapsed().as_secs_f64() / (rounds * cases.len()) as f64
}

fn main() {
    let mut criterion = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .configure_from_args();
    let mut rng = Rng(42);
    let sizes = [8, 12];
    // (label, m, problems): independent random problems and a slowly varying sequence per size.
    let mut sets: Vec<(&str, usize, Vec<Case>)> = Vec::new();
    for &m in &sizes {
        let random = (0..PROBLEMS).map(|_| random_case(&mut rng, m)).collect();
        sets.push(("random", m, random));
        sets.push(("sequence", m, sequence(&mut rng, m)));
    }

    let mut group = criterion.benchmark_group("tension_distribution");
    for (label, m, cases) in &sets {
        for solver in SOLVERS {
            let mut td = TensionDistribution::new(*m, solver).unwrap();
            let id = BenchmarkId::new(format!("{solver:?}"), format!("{label}_n6_m{m}"));
            // One iteration = one pass over the PROBLEMS problems.
            group.bench_function(id, |b| b.iter(|| solve_all(&mut td, cases)));
        }
    }
    group.finish();

    println!("\nmean time per solve, same run ({PROBLEMS} problems per set, alpha = 0.5):");
    println!(
        "{:<9} {:<8} {:<16} {:>10} {:>18}",
        "problems", "(n, m)", "solver", "us/solve", "ratio to Clarabel"
    );
    for (label, m, cases) in &sets {
        let times: Vec<f64> = SOLVERS
            .iter()
            .map(|&s| mean_solve_time(&mut TensionDistribution::new(*m, s).unwrap(), cases, 20))
            .collect();
        let clarabel = times[1];
        for (solver, t) in SOLVERS.iter().zip(&times) {
            let name = format!("{solver:?}");
            let size = format!("(6, {m})");
            let us = t * 1e6;
            println!(
                "{label:<9} {size:<8} {name:<16} {us:>10.2} {:>18.3}",
                t / clarabel
            );
        }
    }
    criterion.final_summary();
}
