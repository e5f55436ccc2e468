//! The reference solver: Clarabel (an interior-point conic solver) on the full problem Eq. 38-42 or
//! on the reduced problem Eq. 51-56.
//!
//! Clarabel solves min 1/2 x^T P x + q^T x s.t. A x + s = b, s in K. Both forms here have P = I:
//! - full (x = t, Eq. 38-42): q = -t_tilde, A = [W; -I; I], b = [w_r; -t_min; t_max],
//!   K = {0}^n x R+^2m (the equality of Eq. 40 in a ZeroCone, the bounds in a NonnegativeCone);
//! - reduced (x = lambda, Eq. 51-53, Q^T Q = I): q = -lambda_0, A = [-Q; Q], b = [-n_min; n_max],
//!   K = R+^2m.
//!
//! The sparsity pattern is fixed per (n, m), so the solver object is built on the first solve and
//! afterwards only its data is overwritten (`update_A/q/b`, which needs presolve off). The
//! equilibration computed on that first problem is kept for later ones (Clarabel reapplies it).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, SupportedConeT,
    ZeroConeT,
};

use super::problem::Problem;
use super::reduced::NullSpace;

/// What Clarabel concluded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    Solved,
    Infeasible,
    /// Iteration limit, numerical error, or the solver could not be built/updated.
    Failed,
}

/// Solver settings: quiet, presolve off (needed for data updates), tolerances tighter than the
/// defaults (1e-8) so that the reference is accurate to well below the 1e-6 N used in comparisons.
fn settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        input_sparse_dropzeros: false,
        tol_gap_abs: 1e-10,
        tol_gap_rel: 1e-10,
        tol_feas: 1e-10,
        ..DefaultSettings::default()
    }
}

/// A QP with P = I and a fixed dense-plus-pattern A, solved repeatedly with new values.
struct UnitHessianQp {
    p: CscMatrix<f64>,
    a: CscMatrix<f64>,
    /// A's values in CSC order; the forms below write them column by column.
    a_values: Vec<f64>,
    q: Vec<f64>,
    b: Vec<f64>,
    cones: Vec<SupportedConeT<f64>>,
    solver: Option<DefaultSolver<f64>>,
}

impl UnitHessianQp {
    /// `column_rows[j]` lists the rows of A's nonzeros in column j, ascending.
    fn new(rows: usize, column_rows: &[Vec<usize>], cones: Vec<SupportedConeT<f64>>) -> Self {
        let k = column_rows.len();
        let mut colptr = Vec::with_capacity(k + 1);
        let mut rowval = Vec::new();
        colptr.push(0);
        for col in column_rows {
            rowval.extend_from_slice(col);
            colptr.push(rowval.len());
        }
        let nnz = rowval.len();
        UnitHessianQp {
            p: CscMatrix::identity(k),
            a: CscMatrix::new(rows, k, colptr, rowval, vec![0.0; nnz]),
            a_values: vec![0.0; nnz],
            q: vec![0.0; k],
            b: vec![0.0; rows],
            cones,
            solver: None,
        }
    }

    /// Solves with the current a_values, q, b; the primal solution is `x()` when Solved.
    fn solve(&mut self) -> Verdict {
        if !self.load() {
            return Verdict::Failed;
        }
        let Some(solver) = self.solver.as_mut() else {
            return Verdict::Failed;
        };
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => Verdict::Solved,
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                Verdict::Infeasible
            }
            _ => Verdict::Failed,
        }
    }

    /// Builds the solver on first use, afterwards overwrites its data in place.
    fn load(&mut self) -> bool {
        match self.solver.as_mut() {
            Some(solver) => {
                solver.update_A(&self.a_values).is_ok()
                    && solver.update_q(&self.q).is_ok()
                    && solver.update_b(&self.b).is_ok()
            }
            None => {
                self.a.nzval.copy_from_slice(&self.a_values);
                let built =
                    DefaultSolver::new(&self.p, &self.q, &self.a, &self.b, &self.cones, settings());
                self.solver = built.ok();
                self.solver.is_some()
            }
        }
    }

    fn x(&self) -> &[f64] {
        self.solver
            .as_ref()
            .map_or(&[], |s| s.solution.x.as_slice())
    }

    fn iterations(&self) -> usize {
        self.solver
            .as_ref()
            .map_or(0, |s| s.solution.iterations as usize)
    }
}

/// Clarabel on the full problem, Eq. 38-42.
pub struct ClarabelFull {
    qp: UnitHessianQp,
    n: usize,
}

impl ClarabelFull {
    /// Solver for n task dimensions and m cables.
    pub fn new(n: usize, m: usize) -> Self {
        // Column j of [W; -I; I]: the n rows of W, then row n + j and row n + m + j.
        let column_rows: Vec<Vec<usize>> = (0..m)
            .map(|j| (0..n).chain([n + j, n + m + j]).collect())
            .collect();
        let cones = vec![ZeroConeT(n), NonnegativeConeT(2 * m)];
        ClarabelFull {
            qp: UnitHessianQp::new(n + 2 * m, &column_rows, cones),
            n,
        }
    }

    /// Solves Eq. 38-42; on Solved the tensions are copied into `t`.
    pub fn solve(&mut self, problem: &Problem, t: &mut [f64]) -> Verdict {
        let n = self.n;
        let chunks = self.qp.a_values.chunks_exact_mut(n + 2);
        for (values, w_col) in chunks.zip(problem.w.column_iter()) {
            for (dst, src) in values.iter_mut().zip(w_col.iter()) {
                *dst = *src;
            }
            if let Some(tail) = values.get_mut(n..) {
                tail.copy_from_slice(&[-1.0, 1.0]);
            }
        }
        for (q, tt) in self.qp.q.iter_mut().zip(&problem.t_tilde) {
            *q = -tt;
        }
        let (b_eq, b_bounds) = self.qp.b.split_at_mut(n);
        b_eq.copy_from_slice(&problem.w_r);
        let (b_lo, b_hi) = b_bounds.split_at_mut(problem.m());
        for (b, lo) in b_lo.iter_mut().zip(&problem.t_min) {
            *b = -lo;
        }
        b_hi.copy_from_slice(&problem.t_max);
        finish(&mut self.qp, t)
    }

    /// Interior-point iterations of the last solve.
    pub fn iterations(&self) -> usize {
        self.qp.iterations()
    }
}

/// Clarabel on the reduced problem, Eq. 51-56 (needs m > n; m = n has nothing to optimise).
pub struct ClarabelReduced {
    qp: UnitHessianQp,
    m: usize,
}

impl ClarabelReduced {
    /// Solver for r = m - n >= 1 unknowns and m cables.
    pub fn new(r: usize, m: usize) -> Self {
        let column_rows: Vec<Vec<usize>> = (0..r).map(|_| (0..2 * m).collect()).collect();
        ClarabelReduced {
            qp: UnitHessianQp::new(2 * m, &column_rows, vec![NonnegativeConeT(2 * m)]),
            m,
        }
    }

    /// Solves Eq. 51-53 for the data in `ns`; on Solved, lambda* is copied into `lambda`.
    pub fn solve(&mut self, ns: &NullSpace, lambda: &mut [f64]) -> Verdict {
        let m = self.m;
        // Column j of [-Q; Q] is (-Q[:, j], Q[:, j]); Q[:, j] is row j of Q^T.
        for (values, q_col) in self
            .qp
            .a_values
            .chunks_exact_mut(2 * m)
            .zip(ns.q_t.row_iter())
        {
            let (neg, pos) = values.split_at_mut(m);
            for ((dn, dp), src) in neg.iter_mut().zip(pos.iter_mut()).zip(q_col.iter()) {
                *dn = -src;
                *dp = *src;
            }
        }
        for (q, l0) in self.qp.q.iter_mut().zip(ns.lambda_0.iter()) {
            *q = -l0;
        }
        let (b_lo, b_hi) = self.qp.b.split_at_mut(m);
        for (b, lo) in b_lo.iter_mut().zip(ns.n_min.iter()) {
            *b = -lo;
        }
        for (b, hi) in b_hi.iter_mut().zip(ns.n_max.iter()) {
            *b = *hi;
        }
        finish(&mut self.qp, lambda)
    }

    /// Interior-point iterations of the last solve.
    pub fn iterations(&self) -> usize {
        self.qp.iterations()
    }
}

/// Runs the solve and copies the primal solution out when there is one.
fn finish(qp: &mut UnitHessianQp, out: &mut [f64]) -> Verdict {
    let verdict = qp.solve();
    if verdict == Verdict::Solved {
        for (o, x) in out.iter_mut().zip(qp.x()) {
            *o = *x;
        }
    }
    verdict
}
