//! Plane (Givens) rotations: the only matrix update the dual active-set method needs.

use nalgebra::{DMatrix, Dim, Matrix, RawStorageMut};

/// A rotation G = [c s; -s c] with G [a; b] = [rho; 0].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Givens {
    pub c: f64,
    pub s: f64,
}

impl Givens {
    /// The rotation that zeroes b against a; returns it and rho = hypot(a, b).
    pub fn zeroing(a: f64, b: f64) -> (Self, f64) {
        let rho = a.hypot(b);
        if rho == 0.0 {
            return (Givens { c: 1.0, s: 0.0 }, 0.0);
        }
        (
            Givens {
                c: a / rho,
                s: b / rho,
            },
            rho,
        )
    }

    /// (x, y) <- (c x + s y, -s x + c y).
    pub fn apply(self, x: &mut f64, y: &mut f64) {
        let (xv, yv) = (*x, *y);
        *x = self.c * xv + self.s * yv;
        *y = -self.s * xv + self.c * yv;
    }

    /// Rotates columns (j, j + 1) of `mat`: mat <- mat G^T on that pair.
    pub fn rotate_columns(self, mat: &mut DMatrix<f64>, j: usize) {
        if j + 1 >= mat.ncols() {
            return;
        }
        let (mut a, mut b) = mat.columns_range_pair_mut(j, j + 1);
        self.rotate_pair(&mut a, &mut b);
    }

    /// Rotates rows (i, i + 1) of `mat`, from column `from` on: mat <- G mat on that pair.
    pub fn rotate_rows(self, mat: &mut DMatrix<f64>, i: usize, from: usize) {
        if i + 1 >= mat.nrows() || from >= mat.ncols() {
            return;
        }
        let cols = mat.ncols() - from;
        let mut sub = mat.view_mut((i, from), (2, cols));
        for mut col in sub.column_iter_mut() {
            let mut pair = col.iter_mut();
            if let (Some(x), Some(y)) = (pair.next(), pair.next()) {
                self.apply(x, y);
            }
        }
    }

    fn rotate_pair<R: Dim, C: Dim, S: RawStorageMut<f64, R, C>>(
        self,
        a: &mut Matrix<f64, R, C, S>,
        b: &mut Matrix<f64, R, C, S>,
    ) {
        for (x, y) in a.iter_mut().zip(b.iter_mut()) {
            self.apply(x, y);
        }
    }
}
