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

    /// Builds t_p, Q and the data of Eq. 51-56 for `problem`. Returns false if W is rank deficient.
    pub fn compute(&mut self, problem: &Problem) -> bool {
        self.factor(problem.w.as_slice());
        if !self.full_rank() {
            return false;
        }
        self.solve_r_transposed(&problem.w_r);
        self.particular_and_basis();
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

    /// The Householder QR of W^T = H [R; 0] (`w`: W, column-major) into `a` (R) and `h` (H). The
    /// formations of this crate are specialised (m and n constants: LLVM unrolls the short
    /// loops), every other shape runs the same code with m and n read at run time.
    fn factor(&mut self, w: &[f64]) {
        let (m, n) = self.a.shape();
        let a = self.a.as_mut_slice();
        let h = self.h.as_mut_slice();
        let work = (self.v.as_mut_slice(), self.hv.as_mut_slice());
        match (m, n) {
            (8, 6) => householder_qr(w, a, h, work, 8, 6),
            (12, 6) => householder_qr(w, a, h, work, 12, 6),
            (16, 6) => householder_qr(w, a, h, work, 16, 6),
            _ => householder_qr(w, a, h, work, m, n),
        }
    }

    /// t_p = H[:, ..n] y and Q^T = H[:, n..]^T from the accumulated reflections.
    fn particular_and_basis(&mut self) {
        let m = self.h.nrows();
        let n = self.y.len();
        let Some((range, kernel)) = self.h.as_slice().split_at_checked(n * m) else {
            return;
        };
        gemv(range, m, self.y.as_slice(), self.t_p.as_mut_slice());
        let r = self.q_t.nrows();
        for (i, q_i) in self
            .q_t
            .as_mut_slice()
            .chunks_exact_mut(r.max(1))
            .enumerate()
        {
            let row_of_h = kernel.iter().skip(i).step_by(m.max(1));
            q_i.iter_mut().zip(row_of_h).for_each(|(q, h)| *q = *h);
        }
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
        let m = self.a.nrows();
        let (a, y) = (self.a.as_slice(), self.y.as_mut_slice());
        for (k, (w_k, r_k)) in w_r.iter().zip(a.chunks_exact(m)).enumerate() {
            let (done, rest) = y.split_at_mut(k);
            let partial = dot(r_k.get(..k).unwrap_or_default(), done);
            let r_kk = r_k.get(k).copied().unwrap_or(1.0);
            if let Some(y_k) = rest.first_mut() {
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
        let r = self.q_t.nrows();
        let (q_t, n_alpha) = (self.q_t.as_slice(), self.n_alpha.as_slice());
        gemv(q_t, r, n_alpha, self.lambda_0.as_mut_slice());
    }
}

/// a . b as nalgebra's `dot` sums it (8 interleaved partial sums over each full block of 8, added
/// pairwise, then the tail in order), so that results stay bit for bit.
#[inline(always)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0_f64; 8];
    let (blocks_a, blocks_b) = (a.chunks_exact(8), b.chunks_exact(8));
    let (tail_a, tail_b) = (blocks_a.remainder(), blocks_b.remainder());
    for (xa, xb) in blocks_a.zip(blocks_b) {
        for ((s, p), q) in acc.iter_mut().zip(xa).zip(xb) {
            *s += p * q;
        }
    }
    let [a0, a1, a2, a3, a4, a5, a6, a7] = acc;
    let mut res = 0.0;
    res += a0 + a4;
    res += a1 + a5;
    res += a2 + a6;
    res += a3 + a7;
    for (p, q) in tail_a.iter().zip(tail_b) {
        res += p * q;
    }
    res
}

/// ||x||, as nalgebra's `norm`: the square root of `0.0 + x . x`.
#[inline(always)]
fn norm(x: &[f64]) -> f64 {
    (0.0 + dot(x, x)).sqrt()
}

/// y = (s x) + y, nalgebra's `axpy(s, x, 1)` (IEEE addition commutes: the same bits).
#[inline(always)]
fn axpy(s: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += s * xi;
    }
}

/// y = A x for the column-major A with `rows` rows and x.len() columns, column by column as
/// nalgebra's `gemv(1, A, x, 0)`: y = A[:, 0] x_0, then y = A[:, j] x_j + y.
#[inline(always)]
fn gemv(a: &[f64], rows: usize, x: &[f64], y: &mut [f64]) {
    let mut cols = a.chunks_exact(rows.max(1)).zip(x);
    if let Some((col, x0)) = cols.next() {
        for (yi, aij) in y.iter_mut().zip(col) {
            *yi = aij * x0;
        }
    }
    for (col, xj) in cols {
        axpy(*xj, col, y);
    }
}

/// [`NullSpace::factor`]: W (n x m) into the column-major m x n `a` = W^T, the m x m `h` = I,
/// then the n reflections.
#[inline(always)]
fn householder_qr(
    w: &[f64],
    a: &mut [f64],
    h: &mut [f64],
    (v, hv): (&mut [f64], &mut [f64]),
    m: usize,
    n: usize,
) {
    for (j, col) in a.chunks_exact_mut(m).enumerate() {
        let row_of_w = w.iter().skip(j).step_by(n.max(1));
        col.iter_mut().zip(row_of_w).for_each(|(x, w)| *x = *w);
    }
    h.fill(0.0);
    h.iter_mut().step_by(m + 1).for_each(|d| *d = 1.0);
    for k in 0..n {
        householder_step(a, h, (v, hv), m, k);
    }
}

/// One Householder reflection P = I - 2 v v^T zeroing a[k+1.., k]; applied to a and accumulated
/// in h.
///
/// On the column-major slices of the workspace: through nalgebra's views and BLAS-like calls
/// this was most of the controller's tension step, in index arithmetic. The arithmetic is
/// nalgebra's, operation for operation ([`dot`], axpy `y = (a x) + y`, gemv column by column),
/// so Q and t_p are bit for bit what `norm`, `dot`, `axpy`, `gemv` and `ger` gave.
#[inline(always)]
fn householder_step(
    a: &mut [f64],
    h: &mut [f64],
    (v, hv): (&mut [f64], &mut [f64]),
    m: usize,
    k: usize,
) {
    let Some((head, rest)) = a.split_at_mut_checked((k + 1) * m) else {
        return;
    };
    let Some(x) = head.get_mut(k * m + k..) else {
        return;
    };
    let x_norm = norm(x);
    if x_norm == 0.0 {
        return;
    }
    let x0 = x.first().copied().unwrap_or(0.0);
    // alpha = -sign(x0) ||x|| avoids cancellation in v = x - alpha e_1.
    let alpha = if x0 >= 0.0 { -x_norm } else { x_norm };
    let Some(v) = v.get_mut(..m - k) else {
        return;
    };
    v.copy_from_slice(x);
    if let Some(v0) = v.first_mut() {
        *v0 -= alpha;
    }
    let v_norm = norm(v);
    if v_norm == 0.0 {
        return;
    }
    v.iter_mut().for_each(|e| *e /= v_norm);
    x.fill(0.0);
    if let Some(x0) = x.first_mut() {
        *x0 = alpha;
    }
    for col in rest.chunks_exact_mut(m) {
        let col = col.get_mut(k..).unwrap_or_default();
        let c = dot(v, col);
        axpy(-2.0 * c, v, col);
    }
    // H <- H P: H[:, k..] -= 2 (H[:, k..] v) v^T.
    let h_k = h.get_mut(k * m..).unwrap_or_default();
    let Some(hv) = hv.get_mut(..m) else {
        return;
    };
    gemv(h_k, m, v, hv);
    for (col, vj) in h_k.chunks_exact_mut(m).zip(v.iter()) {
        axpy(-2.0 * vj, hv, col);
    }
}
