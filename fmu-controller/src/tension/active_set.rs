//! A dense dual active-set method (Goldfarb & Idnani, Math. Programming 27, 1983) for the reduced
//! problem of Appendix B (Eq. 51-56):
//!
//!   min 1/2 ||lambda - lambda_0||^2   s.t.   n_min_i <= q_i^T lambda <= n_max_i,  i = 1..m,
//!
//! where q_i^T is row i of the null-space basis Q. Each cable gives two constraints, written as
//! c^T lambda >= b: number 2i is the lower bound (c = q_i, b = n_min_i), 2i+1 the upper bound
//! (c = -q_i, b = -n_max_i). The Hessian is I, so the method's J = L^-T starts as I, and it keeps
//! J^T C_A = [R; 0] (C_A the active normals) up to date with plane rotations only.
//!
//! The dual method starts at the unconstrained optimum lambda_0 and adds violated constraints one
//! by one while staying dual feasible (multipliers u >= 0): it needs no feasible starting point and
//! proves infeasibility when a violated constraint can be neither reached nor traded (Theorem 1 of
//! the paper above: no primal step and no positive dual direction). Warm start: constraints active
//! at the last optimum are tried first, which usually makes the number of additions = their number.
//! All storage is allocated in `new`; `solve` allocates nothing.

use nalgebra::{DMatrix, DVector};

use super::givens::Givens;
use super::reduced::NullSpace;

/// A constraint counts as violated when its slack is below -FEAS_TOL (N of cable tension).
const FEAS_TOL: f64 = 1e-9;
/// Dual direction entries at or below this are treated as non-positive in the step-length test.
const RATIO_EPS: f64 = 1e-12;
/// A new normal whose component outside span(C_A) is below REL_DEP ||c|| + ABS_DEP is dependent.
const REL_DEP: f64 = 1e-8;
const ABS_DEP: f64 = 1e-12;

/// How a solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// lambda is the optimum of Eq. 51-53.
    Optimal,
    /// No lambda satisfies Eq. 52-53.
    Infeasible,
    /// The iteration guard tripped (should not happen for a finite problem; reported, not hidden).
    IterationLimit,
}

/// Preallocated state of the dual active-set method for r = m - n unknowns and 2m constraints.
#[derive(Clone, Debug)]
pub struct ActiveSet {
    /// The iterate lambda (Eq. 50).
    pub lambda: DVector<f64>,
    j: DMatrix<f64>,
    r_mat: DMatrix<f64>,
    /// Multipliers of the active constraints, in `active` order.
    u: DVector<f64>,
    active: Vec<usize>,
    warm: Vec<usize>,
    c: DVector<f64>,
    d: DVector<f64>,
    z: DVector<f64>,
    dual_dir: DVector<f64>,
    q_lambda: DVector<f64>,
    /// Constraint additions plus drops in the last solve.
    pub iterations: usize,
    max_iterations: usize,
}

impl ActiveSet {
    /// Workspace for r unknowns and m cables.
    pub fn new(r: usize, m: usize) -> Self {
        ActiveSet {
            lambda: DVector::zeros(r),
            j: DMatrix::identity(r, r),
            r_mat: DMatrix::zeros(r, r),
            u: DVector::zeros(r),
            active: Vec::with_capacity(r),
            warm: Vec::with_capacity(r),
            c: DVector::zeros(r),
            d: DVector::zeros(r),
            z: DVector::zeros(r),
            dual_dir: DVector::zeros(r),
            q_lambda: DVector::zeros(m),
            iterations: 0,
            max_iterations: 10 * (2 * m + r) + 20,
        }
    }

    /// Constraint numbers (2i lower, 2i+1 upper bound of cable i) active at the last optimum.
    pub fn active_set(&self) -> &[usize] {
        &self.warm
    }

    /// Sets the warm-start set (as returned by [`ActiveSet::active_set`], e.g. from an FMU state):
    /// at most r constraints, each < 2m.
    pub fn set_warm_start(&mut self, warm: &[usize]) -> Result<(), String> {
        let (r, constraints) = (self.lambda.len(), 2 * self.q_lambda.len());
        if warm.len() > r || warm.iter().any(|k| *k >= constraints) {
            return Err(format!(
                "active set: warm start {warm:?} is not a set of at most {r} of {constraints} constraints"
            ));
        }
        self.warm.clear();
        self.warm.extend_from_slice(warm);
        Ok(())
    }

    /// Forgets the warm-start set.
    pub fn reset_warm_start(&mut self) {
        self.warm.clear();
    }

    /// Solves Eq. 51-53 for the data in `ns`; on `Optimal`, `self.lambda` is lambda*.
    pub fn solve(&mut self, ns: &NullSpace) -> Outcome {
        self.lambda.copy_from(&ns.lambda_0);
        self.j.fill_with_identity();
        self.active.clear();
        self.iterations = 0;
        loop {
            self.q_lambda.gemv_tr(1.0, &ns.q_t, &self.lambda, 0.0);
            let Some(p) = self.pick_violated(ns) else {
                self.warm.clear();
                self.warm.extend_from_slice(&self.active);
                return Outcome::Optimal;
            };
            if let Some(stop) = self.add_constraint(ns, p) {
                return stop;
            }
        }
    }

    /// c^T lambda - b for constraint `k` (negative = violated), from the cached Q lambda.
    fn slack(&self, ns: &NullSpace, k: usize) -> f64 {
        let i = k / 2;
        let ql = self.q_lambda.get(i).copied().unwrap_or(0.0);
        if is_lower(k) {
            ql - ns.n_min.get(i).copied().unwrap_or(f64::NEG_INFINITY)
        } else {
            ns.n_max.get(i).copied().unwrap_or(f64::INFINITY) - ql
        }
    }

    /// A violated inactive constraint: a warm-start one if any, else the most violated.
    fn pick_violated(&self, ns: &NullSpace) -> Option<usize> {
        let inactive_violated =
            |k: &usize| !self.active.contains(k) && self.slack(ns, *k) < -FEAS_TOL;
        if let Some(&k) = self.warm.iter().find(|k| inactive_violated(k)) {
            return Some(k);
        }
        (0..2 * self.q_lambda.len())
            .filter(|k| inactive_violated(k))
            .map(|k| (k, self.slack(ns, k)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(k, _)| k)
    }

    /// Step 2 of the method for constraint p: primal/dual steps, dropping blocking constraints,
    /// until p is added (None) or the problem is proven infeasible / the guard trips (Some).
    fn add_constraint(&mut self, ns: &NullSpace, p: usize) -> Option<Outcome> {
        let sign = if is_lower(p) { 1.0 } else { -1.0 };
        match ns.q_t.column_iter().nth(p / 2) {
            Some(q_p) => self.c.copy_from(&q_p),
            None => return Some(Outcome::Infeasible),
        }
        self.c *= sign;
        let c_norm = self.c.norm();
        let mut u_p = 0.0;
        loop {
            self.iterations += 1;
            if self.iterations > self.max_iterations {
                return Some(Outcome::IterationLimit);
            }
            let q = self.active.len();
            let free = self.lambda.len() - q;
            self.d.gemv_tr(1.0, &self.j, &self.c, 0.0);
            self.z
                .gemv(1.0, &self.j.columns(q, free), &self.d.rows(q, free), 0.0);
            let d2_sq = self.d.rows(q, free).norm_squared();
            self.solve_dual_direction(q);
            let blocking = self.blocking_constraint(q);
            let s_p = self.c.dot(&self.lambda) - constraint_rhs(ns, p);
            let dependent = d2_sq.sqrt() <= REL_DEP * c_norm + ABS_DEP;
            let t2 = if dependent {
                f64::INFINITY
            } else {
                -s_p / d2_sq
            };
            match blocking {
                None if dependent => return Some(Outcome::Infeasible),
                Some((l, t1)) if t1 < t2 => {
                    if !dependent {
                        self.lambda.axpy(t1, &self.z, 1.0);
                    }
                    self.dual_step(q, t1, &mut u_p);
                    self.drop_constraint(l);
                }
                _ => {
                    self.lambda.axpy(t2, &self.z, 1.0);
                    self.dual_step(q, t2, &mut u_p);
                    self.push_constraint(p, u_p);
                    return None;
                }
            }
        }
    }

    /// Back substitution R r = d[..q]: the dual step direction of the active multipliers.
    fn solve_dual_direction(&mut self, q: usize) {
        for k in (0..q).rev() {
            let tail = q - k - 1;
            let row = self.r_mat.view((k, k + 1), (1, tail));
            let partial = row.tr_dot(&self.dual_dir.rows(k + 1, tail));
            let d_k = self.d.get(k).copied().unwrap_or(0.0);
            let r_kk = self.r_mat.get((k, k)).copied().unwrap_or(1.0);
            if let Some(x) = self.dual_dir.get_mut(k) {
                *x = (d_k - partial) / r_kk;
            }
        }
    }

    /// The active constraint whose multiplier reaches 0 first along -r: (position, step t1).
    fn blocking_constraint(&self, q: usize) -> Option<(usize, f64)> {
        let u = self.u.rows(0, q);
        let dir = self.dual_dir.rows(0, q);
        u.iter()
            .zip(dir.iter())
            .enumerate()
            .filter(|(_, (_, r))| **r > RATIO_EPS)
            .map(|(l, (u, r))| (l, u / r))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }

    /// u <- u - t r on the active multipliers, u_p <- u_p + t.
    fn dual_step(&mut self, q: usize, t: f64, u_p: &mut f64) {
        let mut u = self.u.rows_mut(0, q);
        u.axpy(-t, &self.dual_dir.rows(0, q), 1.0);
        *u_p += t;
    }

    /// Adds constraint p: rotates d = J^T c so that only its first q+1 entries remain (that is the
    /// new column of R), applying the same rotations to J.
    fn push_constraint(&mut self, p: usize, u_p: f64) {
        let q = self.active.len();
        for k in (q + 1..self.lambda.len()).rev() {
            let (a, b) = (self.at_d(k - 1), self.at_d(k));
            let (g, rho) = Givens::zeroing(a, b);
            self.set_d(k - 1, rho);
            self.set_d(k, 0.0);
            g.rotate_columns(&mut self.j, k - 1);
        }
        let mut r_col = self.r_mat.view_mut((0, q), (q + 1, 1));
        r_col.copy_from(&self.d.rows(0, q + 1));
        if let Some(u) = self.u.get_mut(q) {
            *u = u_p;
        }
        self.active.push(p);
    }

    /// Removes the active constraint at position l: shifts R's columns left and restores the
    /// triangle with rotations of rows (k, k+1), mirrored on columns of J.
    fn drop_constraint(&mut self, l: usize) {
        let q = self.active.len();
        for col in l..q.saturating_sub(1) {
            let (mut left, right) = self.r_mat.columns_range_pair_mut(col, col + 1);
            left.copy_from(&right);
        }
        for k in l..q.saturating_sub(1) {
            let a = self.r_mat.get((k, k)).copied().unwrap_or(0.0);
            let b = self.r_mat.get((k + 1, k)).copied().unwrap_or(0.0);
            let (g, _) = Givens::zeroing(a, b);
            g.rotate_rows(&mut self.r_mat, k, k);
            if let Some(below) = self.r_mat.get_mut((k + 1, k)) {
                *below = 0.0;
            }
            g.rotate_columns(&mut self.j, k);
        }
        if l < q {
            self.u.as_mut_slice().copy_within(l + 1..q, l);
            self.active.remove(l);
        }
    }

    fn at_d(&self, k: usize) -> f64 {
        self.d.get(k).copied().unwrap_or(0.0)
    }

    fn set_d(&mut self, k: usize, value: f64) {
        if let Some(x) = self.d.get_mut(k) {
            *x = value;
        }
    }
}

/// b of constraint k: n_min_i for the lower bound, -n_max_i for the upper.
fn constraint_rhs(ns: &NullSpace, k: usize) -> f64 {
    let i = k / 2;
    if is_lower(k) {
        ns.n_min.get(i).copied().unwrap_or(f64::NEG_INFINITY)
    } else {
        -ns.n_max.get(i).copied().unwrap_or(f64::INFINITY)
    }
}

/// Even constraint numbers are lower bounds, odd ones upper bounds.
fn is_lower(k: usize) -> bool {
    k & 1 == 0
}
