//! The tension-distribution problem, Eq. 38-42, as data: the wrench matrix W = J_R^T N (Eq. 21),
//! the desired wrench w_r, the tension bounds of Eq. 22 and the preference alpha of Eq. 39.
//!
//! Units: tensions in N; the first three wrench rows are forces (N), the last three moments (N m),
//! all in the frame the wrench matrix was built in (the controller uses the world frame, Eq. 21).

use nalgebra::{DMatrix, Dim, Matrix, RawStorage};

/// Why a problem was rejected before any solver ran.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputError {
    /// The wrench matrix is not n x m, or w_r, t_min, t_max have the wrong length.
    Dimension,
    /// A value is NaN or infinite.
    NotFinite,
    /// Some t_min_i > t_max_i.
    EmptyBounds,
    /// alpha is outside [0, 1] (Eq. 39).
    Alpha,
}

/// The problem data, copied into preallocated storage once per solve.
#[derive(Clone, Debug)]
pub struct Problem {
    /// W, n x m, column i = [n_i; b_i x n_i] (Eq. 21).
    pub w: DMatrix<f64>,
    /// w_r, length n.
    pub w_r: Vec<f64>,
    /// Lower tension bounds t_min (Eq. 22, 41), N.
    pub t_min: Vec<f64>,
    /// Upper tension bounds t_max (Eq. 22, 42), N.
    pub t_max: Vec<f64>,
    /// t_tilde(alpha) = t_min + alpha (t_max - t_min) (Eq. 39), N.
    pub t_tilde: Vec<f64>,
}

impl Problem {
    /// Storage for an n x m problem (n task dimensions, m cables).
    pub fn new(n: usize, m: usize) -> Self {
        Problem {
            w: DMatrix::zeros(n, m),
            w_r: vec![0.0; n],
            t_min: vec![0.0; m],
            t_max: vec![0.0; m],
            t_tilde: vec![0.0; m],
        }
    }

    /// Task dimension n (rows of W).
    pub fn n(&self) -> usize {
        self.w.nrows()
    }

    /// Number of cables m (columns of W).
    pub fn m(&self) -> usize {
        self.w.ncols()
    }

    /// Checks and copies one problem; computes t_tilde (Eq. 39). No allocation.
    pub fn load<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
        &mut self,
        wrench_matrix: &Matrix<f64, R, C, S>,
        w_r: &[f64],
        t_min: &[f64],
        t_max: &[f64],
        alpha: f64,
    ) -> Result<(), InputError> {
        let (n, m) = (self.n(), self.m());
        if wrench_matrix.shape() != (n, m) || w_r.len() != n || t_min.len() != m || t_max.len() != m
        {
            return Err(InputError::Dimension);
        }
        // Copied first (same shape, checked above), then checked in the contiguous copy: a
        // matrix iterator over any storage costs several times the copy. W of a rejected problem
        // stays in `w`, which no solver reads before the next accepted load.
        let columns = self.w.as_mut_slice().chunks_exact_mut(n.max(1));
        for (dst, src) in columns.zip(wrench_matrix.column_iter()) {
            for (d, x) in dst.iter_mut().zip(src.iter()) {
                *d = *x;
            }
        }
        let all_finite = [self.w.as_slice(), w_r, t_min, t_max]
            .iter()
            .all(|s| s.iter().all(|v| v.is_finite()));
        if !all_finite || !alpha.is_finite() {
            return Err(InputError::NotFinite);
        }
        if t_min.iter().zip(t_max).any(|(lo, hi)| lo > hi) {
            return Err(InputError::EmptyBounds);
        }
        if !(0.0..=1.0).contains(&alpha) {
            return Err(InputError::Alpha);
        }
        self.w_r.copy_from_slice(w_r);
        self.t_min.copy_from_slice(t_min);
        self.t_max.copy_from_slice(t_max);
        for ((tt, lo), hi) in self.t_tilde.iter_mut().zip(t_min).zip(t_max) {
            *tt = lo + alpha * (hi - lo);
        }
        Ok(())
    }

    /// max_k |(W t - w_r)_k|: the residual of Eq. 40.
    pub fn equality_residual(&self, t: &[f64]) -> f64 {
        // Row k of the column-major W: every n-th entry from k.
        let (w, n) = (self.w.as_slice(), self.n());
        self.w_r
            .iter()
            .enumerate()
            .map(|(k, w_k)| {
                let row = w.iter().skip(k).step_by(n.max(1));
                let wt: f64 = row.zip(t).map(|(a, b)| a * b).sum();
                (wt - w_k).abs()
            })
            .fold(0.0, f64::max)
    }

    /// max_i of the violation of Eq. 41-42 (0 when t is within bounds), N.
    pub fn bound_violation(&self, t: &[f64]) -> f64 {
        t.iter()
            .zip(self.t_min.iter().zip(&self.t_max))
            .map(|(ti, (lo, hi))| (lo - ti).max(ti - hi).max(0.0))
            .fold(0.0, f64::max)
    }

    /// Whether t satisfies Eq. 40-42 within the tolerances (equality relative to the wrench size).
    pub fn accepts(&self, t: &[f64], tol: f64) -> bool {
        let scale = 1.0 + self.w_r.iter().fold(0.0, |a: f64, b| a.max(b.abs()));
        t.len() == self.m()
            && self.equality_residual(t) <= tol * scale
            && self.bound_violation(t) <= tol
    }
}
