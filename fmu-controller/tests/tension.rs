//! Tension distribution (Eq. 38-42, Appendix B): constraints hold, the reduced form equals the full
//! form, the active-set solver matches Clarabel on thousands of random problems, infeasibility is
//! reported by all solvers and the last valid tensions are kept, and the active-set solve does not
//! allocate.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic,
    clippy::needless_range_loop
)]

mod common;

use acts_interface::{M_MAX, M_MIN};
use acts_test_support::alloc::Counting;
use common::random::{random_wrench_matrix, Rng};
use fmu_controller::tension::{InputError, Solver, Status, TensionDistribution, DEFAULT_ALPHA};
use nalgebra::{DMatrix, DVector, SMatrix, Vector3};

/// Tolerance in t (N) when comparing two solvers.
const MATCH_TOL: f64 = 1e-6;
const SOLVERS: [Solver; 3] = [Solver::ActiveSet, Solver::Clarabel, Solver::ClarabelReduced];

// Counted per thread: the other tests of this binary run at the same time.
#[global_allocator]
static A: Counting = Counting;

// ---- random problems ----

struct Case {
    w: DMatrix<f64>,
    w_r: Vec<f64>,
    t_min: Vec<f64>,
    t_max: Vec<f64>,
    alpha: f64,
}

fn random_bounds(rng: &mut Rng, m: usize) -> (Vec<f64>, Vec<f64>) {
    let t_min = (0..m).map(|_| rng.uniform(0.1, 1.0)).collect();
    let t_max = (0..m).map(|_| rng.uniform(5.0, 10.0)).collect();
    (t_min, t_max)
}

/// Feasible by construction: w_r = W t* for a t* in the box, with a quarter of its entries on a
/// lower and a quarter on an upper bound so that bounds are often active at the optimum.
fn random_feasible(rng: &mut Rng, m: usize) -> Case {
    let w = random_wrench_matrix(rng, m);
    let (t_min, t_max) = random_bounds(rng, m);
    let t_star = DVector::from_iterator(
        m,
        (0..m).map(|i| {
            let u = match rng.uniform(0.0, 1.0) {
                x if x < 0.25 => 0.0,
                x if x < 0.5 => 1.0,
                _ => rng.uniform(0.0, 1.0),
            };
            t_min[i] + u * (t_max[i] - t_min[i])
        }),
    );
    let w_r = (&w * t_star).as_slice().to_vec();
    let alpha = rng.uniform(0.0, 1.0);
    Case {
        w,
        w_r,
        t_min,
        t_max,
        alpha,
    }
}

/// Infeasible with a margin: along a random wrench direction d, d^T w_r exceeds the largest
/// d^T W t over the box, sum_i max(c_i t_min_i, c_i t_max_i) with c = W^T d, by `margin`.
fn random_infeasible(rng: &mut Rng, m: usize, margin: f64) -> Case {
    let w = random_wrench_matrix(rng, m);
    let (t_min, t_max) = random_bounds(rng, m);
    let d = DVector::from_iterator(6, (0..6).map(|_| rng.uniform(-1.0, 1.0))).normalize();
    let c = w.transpose() * &d;
    let h_max: f64 = (0..m).map(|i| (c[i] * t_min[i]).max(c[i] * t_max[i])).sum();
    let t_mid = DVector::from_iterator(m, (0..m).map(|i| 0.5 * (t_min[i] + t_max[i])));
    let w0 = &w * t_mid;
    let w_r = &w0 + &d * (h_max + margin - d.dot(&w0));
    Case {
        w,
        w_r: w_r.as_slice().to_vec(),
        t_min,
        t_max,
        alpha: DEFAULT_ALPHA,
    }
}

fn solve(td: &mut TensionDistribution, c: &Case) -> (Status, Vec<f64>) {
    let r = td.solve(&c.w, &c.w_r, &c.t_min, &c.t_max, c.alpha);
    (r.status, r.tensions.to_vec())
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn assert_satisfies_constraints(c: &Case, t: &[f64]) {
    let t_vec = DVector::from_column_slice(t);
    let residual = (&c.w * t_vec - DVector::from_column_slice(&c.w_r)).amax();
    assert!(residual < 1e-7, "W t - w_r = {residual}");
    for i in 0..t.len() {
        assert!(
            t[i] >= c.t_min[i] - 1e-7,
            "t[{i}] = {} < {}",
            t[i],
            c.t_min[i]
        );
        assert!(
            t[i] <= c.t_max[i] + 1e-7,
            "t[{i}] = {} > {}",
            t[i],
            c.t_max[i]
        );
    }
}

// ---- tests ----

#[test]
fn every_solver_satisfies_eq_40_to_42_for_every_m_a_build_accepts() {
    let mut rng = Rng(1);
    for m in M_MIN..=M_MAX {
        for solver in SOLVERS {
            let mut td = TensionDistribution::new(m, solver).unwrap();
            for _ in 0..30 {
                let c = random_feasible(&mut rng, m);
                let (status, t) = solve(&mut td, &c);
                assert_eq!(status, Status::Optimal, "{solver:?}, m = {m}");
                assert_satisfies_constraints(&c, &t);
            }
        }
    }
}

/// Objective of Eq. 38 (N^2).
fn objective(c: &Case, t: &[f64]) -> f64 {
    let t_tilde = |i: usize| c.t_min[i] + c.alpha * (c.t_max[i] - c.t_min[i]);
    t.iter()
        .enumerate()
        .map(|(i, ti)| 0.5 * (ti - t_tilde(i)).powi(2))
        .sum()
}

/// Against Clarabel on the reduced form: |dt| < 1e-6 N. Against Clarabel on the full form:
/// |dt| < 1e-4 N, the accuracy of that interior-point solve (its stopping gap of 1e-10 relative
/// bounds |dt|^2 / 2 only to ~1e-8 N^2), and the active-set objective is never higher, which
/// shows the remaining difference is Clarabel's.
#[test]
fn active_set_matches_clarabel_on_thousands_of_random_problems() {
    let mut rng = Rng(2);
    let make = |s: Solver| -> Vec<TensionDistribution> {
        (M_MIN..=M_MAX)
            .map(|m| TensionDistribution::new(m, s).unwrap())
            .collect()
    };
    let (mut active, mut full, mut reduced) = (
        make(Solver::ActiveSet),
        make(Solver::Clarabel),
        make(Solver::ClarabelReduced),
    );
    let (mut worst_full, mut worst_reduced, mut worst_objective) = (0.0_f64, 0.0_f64, f64::MIN);
    let mut with_active_bounds = 0;
    for k in 0..3500 {
        let idx = k % active.len();
        let c = random_feasible(&mut rng, M_MIN + idx);
        let (s_as, t_as) = solve(&mut active[idx], &c);
        let (s_cl, t_cl) = solve(&mut full[idx], &c);
        let (s_rd, t_rd) = solve(&mut reduced[idx], &c);
        let all_optimal = [s_as, s_cl, s_rd].iter().all(|s| *s == Status::Optimal);
        assert!(all_optimal, "problem {k}: {s_as:?} {s_cl:?} {s_rd:?}");
        worst_full = worst_full.max(max_abs_diff(&t_as, &t_cl));
        worst_reduced = worst_reduced.max(max_abs_diff(&t_as, &t_rd));
        worst_objective = worst_objective.max(objective(&c, &t_as) - objective(&c, &t_cl));
        if !active[idx].active_set().is_empty() {
            with_active_bounds += 1;
        }
    }
    assert!(
        worst_reduced < MATCH_TOL,
        "|t_as - t_clarabel_reduced| = {worst_reduced} N"
    );
    assert!(worst_full < 1e-4, "|t_as - t_clarabel| = {worst_full} N");
    // 1e-8 N^2: Clarabel's answer may sit up to ~1e-9 N outside the bounds, which lowers its objective.
    assert!(
        worst_objective < 1e-8,
        "active set worse than Clarabel by {worst_objective}"
    );
    // The comparison is only meaningful if bounds are often active at the optimum.
    assert!(
        with_active_bounds > 1000,
        "only {with_active_bounds} with active bounds"
    );
}

/// The KKT conditions of Eq. 38-42, checked on the active-set answer without any other solver:
/// t - t_tilde = W^T mu + nu_lo - nu_hi with nu >= 0 and nu = 0 off the active bounds.
#[test]
fn active_set_answers_satisfy_the_kkt_conditions() {
    let mut rng = Rng(14);
    let mut checked = 0;
    for m in 7..=12 {
        let mut td = TensionDistribution::new(m, Solver::ActiveSet).unwrap();
        for _ in 0..300 {
            let c = random_feasible(&mut rng, m);
            let (status, t) = solve(&mut td, &c);
            assert_eq!(status, Status::Optimal);
            let at_lo = |i: usize| t[i] - c.t_min[i] < 1e-9;
            let at_hi = |i: usize| c.t_max[i] - t[i] < 1e-9;
            let free: Vec<usize> = (0..m).filter(|&i| !at_lo(i) && !at_hi(i)).collect();
            let w_free = DMatrix::from_fn(6, free.len(), |r, k| c.w[(r, free[k])]);
            if free.len() < 6 || w_free.clone().svd(false, false).singular_values.min() < 1e-3 {
                continue; // mu is not determined by the free rows alone: skip this one.
            }
            let g = DVector::from_iterator(
                m,
                (0..m).map(|i| t[i] - (c.t_min[i] + c.alpha * (c.t_max[i] - c.t_min[i]))),
            );
            let g_free = DVector::from_iterator(free.len(), free.iter().map(|&i| g[i]));
            let mu = w_free
                .transpose()
                .svd(true, true)
                .solve(&g_free, 1e-12)
                .unwrap();
            let nu = &g - c.w.transpose() * &mu;
            for i in 0..m {
                let ok = if at_lo(i) {
                    nu[i] >= -1e-7
                } else if at_hi(i) {
                    nu[i] <= 1e-7
                } else {
                    nu[i].abs() <= 1e-7
                };
                assert!(ok, "m = {m}, cable {i}: nu = {}", nu[i]);
            }
            checked += 1;
        }
    }
    assert!(
        checked > 1000,
        "only {checked} problems had a determined mu"
    );
}

#[test]
fn reduced_form_equals_full_form() {
    let mut rng = Rng(3);
    for m in M_MIN..=M_MAX {
        let mut full = TensionDistribution::new(m, Solver::Clarabel).unwrap();
        let mut reduced = TensionDistribution::new(m, Solver::ClarabelReduced).unwrap();
        for _ in 0..50 {
            let c = random_feasible(&mut rng, m);
            let (s_f, t_f) = solve(&mut full, &c);
            let (s_r, t_r) = solve(&mut reduced, &c);
            assert_eq!((s_f, s_r), (Status::Optimal, Status::Optimal));
            // 1e-4 N: the accuracy of the full-form interior-point solve (see above).
            let diff = max_abs_diff(&t_f, &t_r);
            assert!(diff < 1e-4, "m = {m}: full vs reduced differ by {diff} N");
            let gap = objective(&c, &t_r) - objective(&c, &t_f);
            assert!(gap < 1e-8, "m = {m}: reduced objective higher by {gap}");
        }
    }
}

#[test]
fn without_active_bounds_the_solution_is_the_projection_of_t_tilde() {
    // Loose bounds: t_r = t_tilde - W^T (W W^T)^-1 (W t_tilde - w_r), computed independently here.
    let mut rng = Rng(4);
    for m in [7, 8, 12] {
        for solver in SOLVERS {
            let mut td = TensionDistribution::new(m, solver).unwrap();
            let w = random_wrench_matrix(&mut rng, m);
            let t_min = vec![-1e3; m];
            let t_max = vec![1e3; m];
            let alpha = 0.3;
            let w_r = DVector::from_iterator(6, (0..6).map(|_| rng.uniform(-5.0, 15.0)));
            let t_tilde = DVector::from_iterator(m, (0..m).map(|i| t_min[i] + alpha * 2e3));
            let wwt = (&w * w.transpose()).try_inverse().unwrap();
            let expected = &t_tilde - w.transpose() * (wwt * (&w * &t_tilde - &w_r));
            let r = td.solve(&w, w_r.as_slice(), &t_min, &t_max, alpha);
            assert_eq!(r.status, Status::Optimal);
            let diff = max_abs_diff(r.tensions, expected.as_slice());
            assert!(
                diff < 1e-6,
                "{solver:?}: differs from the projection by {diff}"
            );
        }
    }
}

#[test]
fn alpha_zero_stays_closest_to_the_lower_bounds() {
    // Optimality of Eq. 38: the alpha = 0 solution is the feasible t nearest t_min, so the
    // alpha = 1 solution (also feasible) cannot be nearer.
    let mut rng = Rng(5);
    let mut td = TensionDistribution::new(8, Solver::ActiveSet).unwrap();
    for _ in 0..200 {
        let c = random_feasible(&mut rng, 8);
        let dist =
            |t: &[f64]| -> f64 { t.iter().zip(&c.t_min).map(|(a, b)| (a - b).powi(2)).sum() };
        let t0 = td
            .solve(&c.w, &c.w_r, &c.t_min, &c.t_max, 0.0)
            .tensions
            .to_vec();
        let t1 = td
            .solve(&c.w, &c.w_r, &c.t_min, &c.t_max, 1.0)
            .tensions
            .to_vec();
        assert!(dist(&t0) <= dist(&t1) + 1e-9);
    }
}

#[test]
fn all_solvers_report_random_infeasible_problems() {
    let mut rng = Rng(6);
    for m in M_MIN..=M_MAX {
        let mut tds: Vec<_> = SOLVERS
            .iter()
            .map(|s| TensionDistribution::new(m, *s).unwrap())
            .collect();
        for _ in 0..100 {
            let c = random_infeasible(&mut rng, m, 0.5);
            for td in &mut tds {
                let (status, _) = solve(td, &c);
                assert_eq!(status, Status::Infeasible, "{:?}, m = {m}", td.solver());
            }
        }
    }
}

#[test]
fn infeasible_keeps_the_last_valid_tensions() {
    let mut rng = Rng(7);
    for solver in SOLVERS {
        let mut td = TensionDistribution::new(8, solver).unwrap();
        let bad = random_infeasible(&mut rng, 8, 1.0);
        // Before any valid solve the fallback is t_tilde(alpha).
        let r = td.solve(&bad.w, &bad.w_r, &bad.t_min, &bad.t_max, 0.5);
        assert_eq!(r.status, Status::Infeasible);
        let mid: Vec<f64> = (0..8)
            .map(|i| 0.5 * (bad.t_min[i] + bad.t_max[i]))
            .collect();
        assert!(max_abs_diff(r.tensions, &mid) < 1e-12);
        assert!(td.last_valid().is_none());

        let good = random_feasible(&mut rng, 8);
        let (status, t_good) = solve(&mut td, &good);
        assert_eq!(status, Status::Optimal);
        let (status, t_kept) = solve(&mut td, &bad);
        assert_eq!(status, Status::Infeasible);
        assert_eq!(
            t_kept, t_good,
            "{solver:?} did not keep the last valid tensions"
        );
        assert_eq!(td.last_valid(), Some(t_good.as_slice()));
        assert_eq!(Status::Infeasible.code(), 1);
    }
}

#[test]
fn square_case_m_equals_n_has_the_unique_solution_or_is_infeasible() {
    let mut rng = Rng(8);
    for solver in SOLVERS {
        let mut td = TensionDistribution::new(6, solver).unwrap();
        let c = random_feasible(&mut rng, 6);
        let (status, t) = solve(&mut td, &c);
        assert_eq!(status, Status::Optimal);
        assert_satisfies_constraints(&c, &t);
        let c = random_infeasible(&mut rng, 6, 0.5);
        assert_eq!(solve(&mut td, &c).0, Status::Infeasible, "{solver:?}");
    }
}

#[test]
fn a_cable_with_equal_bounds_gets_exactly_that_tension() {
    // t_min_0 = t_max_0: a degenerate box (no interior), where interior-point methods struggle
    // and the active-set method must still be exact.
    let mut rng = Rng(15);
    let (mut agreed, mut clarabel_failed) = (0, 0);
    for m in 7..=12 {
        let mut active = TensionDistribution::new(m, Solver::ActiveSet).unwrap();
        let mut reference = TensionDistribution::new(m, Solver::ClarabelReduced).unwrap();
        for _ in 0..40 {
            let mut c = random_feasible(&mut rng, m);
            // Fix cable 0 at the tension of some feasible t: keep w_r = W t*, t*_0 inside the box.
            let t_star: Vec<f64> = (0..m).map(|i| 0.5 * (c.t_min[i] + c.t_max[i])).collect();
            c.w_r = (&c.w * DVector::from_column_slice(&t_star))
                .as_slice()
                .to_vec();
            c.t_min[0] = t_star[0];
            c.t_max[0] = t_star[0];
            let (s_as, t_as) = solve(&mut active, &c);
            assert_eq!(s_as, Status::Optimal, "m = {m}");
            assert_satisfies_constraints(&c, &t_as);
            assert!((t_as[0] - t_star[0]).abs() < 1e-9);
            match solve(&mut reference, &c) {
                (Status::Optimal, t_ref) => {
                    assert!(max_abs_diff(&t_as, &t_ref) < MATCH_TOL, "m = {m}");
                    agreed += 1;
                }
                _ => clarabel_failed += 1,
            }
        }
    }
    eprintln!("equal bounds: Clarabel agreed on {agreed}, failed on {clarabel_failed}");
    assert!(agreed > 0);
}

#[test]
fn a_three_dimensional_task_works_too() {
    // n = 3 (forces only, e.g. a point-mass payload): the force rows of random formations.
    let mut rng = Rng(16);
    for m in 3..=8 {
        let mut active = TensionDistribution::with_task_dim(3, m, Solver::ActiveSet).unwrap();
        let mut reference =
            TensionDistribution::with_task_dim(3, m, Solver::ClarabelReduced).unwrap();
        for _ in 0..30 {
            let c = random_feasible(&mut rng, m.max(6));
            let w = c.w.view((0, 0), (3, m)).into_owned();
            let t_star: Vec<f64> = (0..m).map(|i| 0.5 * (c.t_min[i] + c.t_max[i])).collect();
            let w_r = &w * DVector::from_column_slice(&t_star);
            let (t_min, t_max) = (&c.t_min[..m], &c.t_max[..m]);
            let r = active.solve(&w, w_r.as_slice(), t_min, t_max, 0.2);
            assert_eq!(r.status, Status::Optimal, "m = {m}");
            let t_as = r.tensions.to_vec();
            let r = reference.solve(&w, w_r.as_slice(), t_min, t_max, 0.2);
            assert_eq!(r.status, Status::Optimal, "m = {m}");
            assert!(max_abs_diff(&t_as, r.tensions) < MATCH_TOL, "m = {m}");
        }
    }
}

#[test]
fn cone_formation_is_rank_deficient_for_the_reduced_form() {
    // All cables radial with one elevation, all attachments at one height: every cable line meets
    // one point, W has rank 3 (NOTES.md). The reduced form needs full rank.
    let m = 8;
    let mut w = DMatrix::zeros(6, m);
    let el = 50f64.to_radians();
    for i in 0..m {
        let az = std::f64::consts::TAU * i as f64 / m as f64;
        let radial = Vector3::new(az.cos(), az.sin(), 0.0);
        let n_i = Vector3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
        let b_i = radial * 0.4;
        w.fixed_view_mut::<3, 1>(0, i).copy_from(&n_i);
        w.fixed_view_mut::<3, 1>(3, i).copy_from(&b_i.cross(&n_i));
    }
    let w_r = [0.0, 0.0, 20.0, 0.0, 0.0, 0.0];
    let (t_min, t_max) = (vec![0.1; m], vec![10.0; m]);
    for solver in [Solver::ActiveSet, Solver::ClarabelReduced] {
        let mut td = TensionDistribution::new(m, solver).unwrap();
        let r = td.solve(&w, &w_r, &t_min, &t_max, 0.5);
        assert_eq!(r.status, Status::RankDeficient);
    }
}

#[test]
fn malformed_inputs_are_rejected_and_the_last_tensions_kept() {
    let mut rng = Rng(9);
    let mut td = TensionDistribution::new(8, Solver::ActiveSet).unwrap();
    let c = random_feasible(&mut rng, 8);
    let (_, t_good) = solve(&mut td, &c);
    let short = &c.w_r[..5];
    let r = td.solve(&c.w, short, &c.t_min, &c.t_max, 0.5);
    assert_eq!(r.status, Status::InvalidInput(InputError::Dimension));
    assert_eq!(r.tensions, t_good.as_slice());
    let r = td.solve(&c.w, &c.w_r, &c.t_max, &c.t_min, 0.5);
    assert_eq!(r.status, Status::InvalidInput(InputError::EmptyBounds));
    let r = td.solve(&c.w, &c.w_r, &c.t_min, &c.t_max, 1.5);
    assert_eq!(r.status, Status::InvalidInput(InputError::Alpha));
    let mut w_nan = c.w.clone();
    w_nan[(2, 3)] = f64::NAN;
    let r = td.solve(&w_nan, &c.w_r, &c.t_min, &c.t_max, 0.5);
    assert_eq!(r.status, Status::InvalidInput(InputError::NotFinite));
    assert!(TensionDistribution::new(5, Solver::ActiveSet).is_err());
}

#[test]
fn fixed_size_wrench_matrices_are_accepted() {
    let mut rng = Rng(10);
    let c = random_feasible(&mut rng, 8);
    let w_fixed: SMatrix<f64, 6, 8> = SMatrix::from_iterator(c.w.iter().copied());
    let mut td = TensionDistribution::new(8, Solver::ActiveSet).unwrap();
    let t_dyn = solve(&mut td, &c).1;
    let r = td.solve(&w_fixed, &c.w_r, &c.t_min, &c.t_max, c.alpha);
    assert_eq!(r.status, Status::Optimal);
    assert!(max_abs_diff(r.tensions, &t_dyn) < 1e-12);
}

#[test]
fn warm_start_gives_the_cold_solution_with_fewer_iterations() {
    // Consecutive controller steps: the formation and the tensions behind w_r drift slowly.
    let mut rng = Rng(11);
    let m = 10;
    let base = random_feasible(&mut rng, m);
    let drift = random_wrench_matrix(&mut rng, m);
    let mut warm = TensionDistribution::new(m, Solver::ActiveSet).unwrap();
    let mut cold = TensionDistribution::new(m, Solver::ActiveSet).unwrap();
    let (mut it_warm, mut it_cold) = (0, 0);
    for k in 0..300 {
        let phase = k as f64 * 0.02;
        let w = &base.w + &drift * (0.05 * phase.sin());
        let t_star = DVector::from_iterator(
            m,
            (0..m).map(|i| {
                let u = 0.5 + 0.6 * (phase + i as f64).sin();
                base.t_min[i] + u.clamp(0.0, 1.0) * (base.t_max[i] - base.t_min[i])
            }),
        );
        let w_r = &w * t_star;
        cold.reset_warm_start();
        let rw = warm.solve(&w, w_r.as_slice(), &base.t_min, &base.t_max, base.alpha);
        let (sw, tw, iw) = (rw.status, rw.tensions.to_vec(), rw.iterations);
        let rc = cold.solve(&w, w_r.as_slice(), &base.t_min, &base.t_max, base.alpha);
        assert_eq!(
            (sw, rc.status),
            (Status::Optimal, Status::Optimal),
            "step {k}"
        );
        assert!(max_abs_diff(&tw, rc.tensions) < 1e-9);
        it_warm += iw;
        it_cold += rc.iterations;
    }
    eprintln!("iterations over 300 steps: warm {it_warm}, cold {it_cold}");
    assert!(
        it_warm <= it_cold,
        "warm {it_warm} > cold {it_cold} iterations"
    );
}

#[test]
fn active_set_solve_does_not_allocate() {
    let mut rng = Rng(12);
    for m in [6, 8, 12] {
        let cases: Vec<Case> = (0..50).map(|_| random_feasible(&mut rng, m)).collect();
        let bad = random_infeasible(&mut rng, m, 0.5);
        let mut td = TensionDistribution::new(m, Solver::ActiveSet).unwrap();
        let allocations = Counting::count_on_this_thread(|| {
            for c in &cases {
                let r = td.solve(&c.w, &c.w_r, &c.t_min, &c.t_max, c.alpha);
                assert_eq!(r.status, Status::Optimal);
            }
            let r = td.solve(&bad.w, &bad.w_r, &bad.t_min, &bad.t_max, 0.5);
            assert_eq!(r.status, Status::Infeasible);
        });
        assert_eq!(allocations, 0, "m = {m}: allocations in solve");
    }
}

#[test]
fn clarabel_allocations_per_solve_after_the_first() {
    // Measured, not asserted to be zero: Clarabel's solve is built once and updated in place, but
    // its solve() itself may allocate (timers, info); the number is printed for the record.
    let mut rng = Rng(13);
    for solver in [Solver::Clarabel, Solver::ClarabelReduced] {
        let mut td = TensionDistribution::new(8, solver).unwrap();
        let first = random_feasible(&mut rng, 8);
        solve(&mut td, &first);
        let cases: Vec<Case> = (0..20).map(|_| random_feasible(&mut rng, 8)).collect();
        let allocations = Counting::count_on_this_thread(|| {
            for c in &cases {
                let r = td.solve(&c.w, &c.w_r, &c.t_min, &c.t_max, c.alpha);
                assert_eq!(r.status, Status::Optimal);
            }
        });
        let per_solve = allocations as f64 / cases.len() as f64;
        eprintln!("{solver:?}: {per_solve} heap allocations per solve (m = 8)");
    }
}
