//! The reduced null-space form of Appendix B (Eq. 50-56).
//!
//! Every solution of W t = w_r is t = t_p + Q lambda (Eq. 50) with the minimum-norm particular solution
//! t_p = W^+ w_r (Eq. 37) and Q (m x (m-n)) an orthonormal basis of ker W. (The paper's Eq. 51-53 write
//! this basis as N; here it is Q, since N is the cable-direction matrix.) With Q^T Q = I, Eq. 51 becomes
//!
//!   min_lambda 1/2 ||lambda - lambda_0||^2,  lambda_0 = Q^T n(alpha),
//!   subject to  n_min <= Q lambda <= n_max                       (Eq. 52-53)
//!
//! with n(alpha) = t_tilde - t_p, n_min = t_min - t_p, n_max = t_max - t_p (Eq. 54-56).
//!
//! Both t_p and Q come from one Householder QR of W^T = H [R; 0]: Q = H[:, n..], t_p = H[:, ..n] R^-T w_r.

use nalgebra::{DMatrix, DVector};

use super::problem::Problem;

/// |R_kk| below this fraction of the largest |R_jj| means W has lost rank (e.g. the cone formation).
const RANK_TOL: f64 = 1e-10;

/// Preallocated QR workspace and the reduced problem data for one (n, m).
#[derive(Clone, Debug)]
pub struct NullSpace {
    /// W^T, overwritten by the QR: its upper n x n block becomes R.
    a: DMatrix<f64>,
    /// H (m x m) orthogonal: H[:, ..n] spans range W^T, H[:, n..] = Q spans ker W.
    h: DMatrix<f64>,
    /// Householder vector workspace (length m).
    v: DVector<f64>,
    /// H v workspace (length m).
    hv: DVector<f64>,
    /// y = R^-T w_r (length n).
    y: DVector<f64>,
    /// t_p = W^+ w_r (Eq. 37, 50), N.
    pub t_p: DVector<f64>,
    /// Q^T, (m-n) x m: column i is the row of Q belonging to cable i.
    pub q_t: DMatrix<f64>,
    /// n_min = t_min - t_p (Eq. 55), N.
    pub n_min: DVector<f64>,
    /// n_max = t_max - t_p (Eq. 56), N.
    pub n_max: DVector<f64>,
    /// lambda_0 = Q^T n(alpha) (Eq. 51, 54): the unconstrained minimiser.
    pub lambda_0: DVector<f64>,
    /// n(alpha) = t_tilde - t_p workspace (Eq. 54), N.
    n_alpha: DVector<f64>,
}

impl NullSpace {
    /// Workspace for n task dimensions and m >= n cables.
    pub fn new(n: usize, m: usize) -> Self {
        let r = m.saturating_sub(n);
        NullSpace {
            a: DMatrix::zeros(m, n),
            h: DMatrix::identity(m, m),
            v: DVector::zeros(m),
            hv: DVector::zeros(m),
            y: DVector::zeros(n),
            t_p: DVector::zeros(m),
            q_t: DMatrix::zeros(r, m),
            n_min: DVector::zeros(m),
            n_max: DVector::zeros(m),
            lambda_0: DVector::zeros(r),
            n_alpha: DVector::zeros(m),
        }
    }

    /// Dimension of the search space, m - n.
    pub fn dim(&self) -> usize {
        self.q_t.nrows()
    }

    /// Builds t_p, Q and the data of Eq. 51-56 for `problem`. Returns false if W is rank deficient.
    pub fn compute(&mut self, problem: &Problem) -> bool {
        self.a.tr_copy_from(&problem.w);
        self.h.fill_with_identity();
        let n = self.a.ncols();
        for k in 0..n {
            self.householder_step(k);
        }
        if !self.full_rank() {
            return false;
        }
        self.solve_r_transposed(&problem.w_r);
        let n_cols = self.h.columns(0, n);
        self.t_p.gemv(1.0, &n_cols, &self.y, 0.0);
        self.q_t.tr_copy_from(&self.h.columns(n, self.dim()));
        self.reduce_bounds(problem);
        true
    }

    /// t = t_p + Q lambda (Eq. 50), written into `t`.
    pub fn lift(&self, lambda: &DVector<f64>, t: &mut [f64]) {
        for ((ti, tp), q_row) in t
            .iter_mut()
            .zip(self.t_p.iter())
            .zip(self.q_t.column_iter())
        {
            *ti = tp + q_row.dot(lambda);
        }
    }

    /// One Householder reflection P = I - 2 v v^T zeroing a[k+1.., k]; applied to a and accumulated in h.
    fn householder_step(&mut self, k: usize) {
        let m = self.a.nrows();
        let len = m - k;
        let mut x = self.a.view_mut((k, k), (len, 1));
        let norm = x.norm();
        if norm == 0.0 {
            return;
        }
        let x0 = x.get(0).copied().unwrap_or(0.0);
        // alpha = -sign(x0) ||x|| avoids cancellation in v = x - alpha e_1.
        let alpha = if x0 >= 0.0 { -norm } else { norm };
        let mut v = self.v.rows_mut(0, len);
        v.copy_from(&x);
        if let Some(v0) = v.get_mut(0) {
            *v0 -= alpha;
        }
        let v_norm = v.norm();
        if v_norm == 0.0 {
            return;
        }
        v /= v_norm;
        x.fill(0.0);
        if let Some(x0) = x.get_mut(0) {
            *x0 = alpha;
        }
        let n = self.a.ncols();
        let mut rest = self.a.view_mut((k, k + 1), (len, n - k - 1));
        for mut col in rest.column_iter_mut() {
            let c = v.dot(&col);
            col.axpy(-2.0 * c, &v, 1.0);
        }
        // H <- H P: H[:, k..] -= 2 (H[:, k..] v) v^T.
        let mut h_k = self.h.columns_mut(k, len);
        self.hv.gemv(1.0, &h_k, &v, 0.0);
        h_k.ger(-2.0, &self.hv, &v, 1.0);
    }

    /// Whether every |R_kk| is above RANK_TOL times the largest.
    fn full_rank(&self) -> bool {
        let n = self.a.ncols();
        let diag = (0..n).map(|k| self.a.get((k, k)).copied().unwrap_or(0.0).abs());
        let (lo, hi) = diag.fold((f64::INFINITY, 0.0_f64), |(lo, hi), d| {
            (lo.min(d), hi.max(d))
        });
        n == 0 || (hi > 0.0 && lo > RANK_TOL * hi)
    }

    /// Forward substitution R^T y = w_r (R upper triangular, so R^T is lower).
    fn solve_r_transposed(&mut self, w_r: &[f64]) {
        let n = self.a.ncols();
        for (k, w_k) in w_r.iter().enumerate().take(n) {
            let r_col = self.a.view((0, k), (k, 1));
            let partial = r_col.dot(&self.y.rows(0, k));
            let r_kk = self.a.get((k, k)).copied().unwrap_or(1.0);
            if let Some(y_k) = self.y.get_mut(k) {
                *y_k = (w_k - partial) / r_kk;
            }
        }
    }

    /// n_min, n_max and lambda_0 = Q^T (t_tilde - t_p) (Eq. 54-56).
    fn reduce_bounds(&mut self, problem: &Problem) {
        let tp = self.t_p.iter();
        let rows = self
            .n_min
            .iter_mut()
            .zip(self.n_max.iter_mut())
            .zip(self.n_alpha.iter_mut());
        for ((((lo, hi), na), tp), ((t_lo, t_hi), t_t)) in rows.zip(tp).zip(
            problem
                .t_min
                .iter()
                .zip(&problem.t_max)
                .zip(&problem.t_tilde),
        ) {
            *lo = t_lo - tp;
            *hi = t_hi - tp;
            *na = t_t - tp;
        }
        self.lambda_0.gemv(1.0, &self.q_t, &self.n_alpha, 0.0);
    }
}
