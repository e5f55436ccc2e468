//! Eq. 32: the force f(d, N) and torque tau(d, N) attainable along a unit direction d, with the
//! wrench matrix J_R^T N of Eq. 21 (column i = [n_i; b_i x n_i], F_W) and t_min <= t <= t_max.
//!
//! Two readings ([`Reading`]):
//!
//! - Box (the paper as printed): the maximum of d^T [I 0] W t (resp. d^T [0 I] W t) over the box
//!   separates per cable,
//!   `f = max(0, sum_i max(t_min d.n_i, t_max d.n_i))`, `tau = max(0, sum_i max(t_min d.m_i, t_max d.m_i))`
//!   with m_i = b_i x n_i. It ignores that the same tensions must also hold the payload up.
//! - Lp (wrench-feasible): the largest s for which some tensions in the box produce the hover
//!   wrench w_0 = -g_P (Eq. 20) plus s along d:
//!   `f = max(0, max { s : [I 0] W t = [I 0] w_0 + s d, t_min <= t <= t_max })`,
//!   `tau = max(0, max { s : W t = w_0 + s [0; d], t_min <= t <= t_max })`.
//!   The torque LP keeps all six rows (rotate in place). As an LP it is solved by Clarabel:
//!   x = (t, s), min -s, equality rows in a ZeroCone, the 2m bounds in a NonnegativeCone; the
//!   solver is built on the first call and only its data is updated afterwards (presolve off).
//!
//! Relation: any LP-feasible t gives s = d^T ([I 0] W t) - d^T [I 0] w_0, so
//! `f_Lp <= f_Box - d^T [I 0] w_0 = f_Box - m_P g d_z` (before the max with 0). For d_z >= 0 (level
//! or upward commands) f_Lp <= f_Box; for downward commands gravity helps and the LP can exceed the
//! cables-only box value by up to m_P g |d_z|. With c_P = 0 the hover moment is zero and
//! tau_Lp <= tau_Box always.

use serde::{Deserialize, Serialize};

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, SupportedConeT,
    ZeroConeT,
};
use nalgebra::{Vector3, Vector6};

/// Which reading of Eq. 32.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Reading {
    /// As printed: tensions in the box, no equilibrium.
    Box,
    /// Tensions in the box that also keep the gravity balance (an LP).
    Lp,
}

impl Reading {
    /// The reading of a `dib.reading` parameter: 0 box, 1 LP.
    pub fn from_code(code: i32) -> Result<Self, String> {
        match code {
            0 => Ok(Reading::Box),
            1 => Ok(Reading::Lp),
            r => Err(format!(
                "dib.reading = {r}: expected 0 (box, as printed) or 1 (LP)"
            )),
        }
    }
}

/// Force (rows 0-2 of the wrench) or torque (rows 3-5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    Force,
    Torque,
}

/// The row of the wrench matrix that d selects for cable i: d.n_i or d.(b_i x n_i).
fn projection(axis: Axis, d: &Vector3<f64>, n: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    match axis {
        Axis::Force => d.dot(n),
        Axis::Torque => d.dot(&b.cross(n)),
    }
}

/// The box reading of Eq. 32 for cables `n` attached at `b` (F_W, m).
pub fn box_value(
    axis: Axis,
    d: &Vector3<f64>,
    n: &[Vector3<f64>],
    b: &[Vector3<f64>],
    t_min: f64,
    t_max: f64,
) -> f64 {
    let sum: f64 = n
        .iter()
        .zip(b)
        .map(|(ni, bi)| {
            let a = projection(axis, d, ni, bi);
            (a * t_min).max(a * t_max)
        })
        .sum();
    sum.max(0.0)
}

/// The wrench-feasible reading of Eq. 32 for one axis and m cables, solved with Clarabel.
pub struct AttainableLp {
    axis: Axis,
    m: usize,
    /// Rows of the equality block: 3 (force) or 6 (torque).
    rows: usize,
    p: CscMatrix<f64>,
    a: CscMatrix<f64>,
    a_values: Vec<f64>,
    q: Vec<f64>,
    b: Vec<f64>,
    cones: Vec<SupportedConeT<f64>>,
    solver: Option<DefaultSolver<f64>>,
}

fn settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        input_sparse_dropzeros: false,
        tol_gap_abs: 1e-9,
        tol_gap_rel: 1e-9,
        tol_feas: 1e-9,
        ..DefaultSettings::default()
    }
}

impl AttainableLp {
    /// The LP for `m` cables; its sparsity is fixed here, the values come with each call.
    pub fn new(axis: Axis, m: usize) -> Self {
        let rows = match axis {
            Axis::Force => 3,
            Axis::Torque => 6,
        };
        // Column j < m (t_j): the equality rows, then -t_j >= -t_min (row rows + j) and t_j <= t_max.
        // Column m (s): the equality rows only.
        let mut colptr = vec![0];
        let mut rowval = Vec::new();
        for j in 0..m {
            rowval.extend(0..rows);
            rowval.extend([rows + j, rows + m + j]);
            colptr.push(rowval.len());
        }
        rowval.extend(0..rows);
        colptr.push(rowval.len());
        let nnz = rowval.len();
        let mut q = vec![0.0; m + 1];
        if let Some(last) = q.last_mut() {
            *last = -1.0;
        }
        AttainableLp {
            axis,
            m,
            rows,
            p: CscMatrix::zeros((m + 1, m + 1)),
            a: CscMatrix::new(rows + 2 * m, m + 1, colptr, rowval, vec![0.0; nnz]),
            a_values: vec![0.0; nnz],
            q,
            b: vec![0.0; rows + 2 * m],
            cones: vec![ZeroConeT(rows), NonnegativeConeT(2 * m)],
            solver: None,
        }
    }

    /// Writes A and b for direction `d`, cables `n`, `b_w` (F_W), bounds and hover wrench `w_0`.
    fn load(
        &mut self,
        d: &Vector3<f64>,
        n: &[Vector3<f64>],
        b_w: &[Vector3<f64>],
        t: (f64, f64),
        w_0: &Vector6<f64>,
    ) {
        let (rows, m) = (self.rows, self.m);
        let mut values = self.a_values.chunks_mut(rows + 2);
        for (ni, bi) in n.iter().zip(b_w).take(m) {
            let Some(col) = values.next() else { break };
            let moment = bi.cross(ni);
            let column = [ni.x, ni.y, ni.z, moment.x, moment.y, moment.z];
            for (dst, src) in col
                .iter_mut()
                .zip(column.iter().take(rows).chain(&[-1.0, 1.0]))
            {
                *dst = *src;
            }
        }
        // The last chunk is column s: -[d] in the force rows, or -[0; d] in the torque LP.
        if let Some(col) = self.a_values.get_mut(m * (rows + 2)..) {
            let sd = match self.axis {
                Axis::Force => [-d.x, -d.y, -d.z, 0.0, 0.0, 0.0],
                Axis::Torque => [0.0, 0.0, 0.0, -d.x, -d.y, -d.z],
            };
            col.iter_mut()
                .zip(sd.iter())
                .for_each(|(dst, src)| *dst = *src);
        }
        let (b_eq, b_bounds) = self.b.split_at_mut(rows);
        b_eq.iter_mut()
            .zip(w_0.iter())
            .for_each(|(dst, src)| *dst = *src);
        let (lo, hi) = b_bounds.split_at_mut(m);
        lo.iter_mut().for_each(|x| *x = -t.0);
        hi.iter_mut().for_each(|x| *x = t.1);
    }

    /// The LP value max(0, s*) (N or N m), or `None` when Clarabel gave no answer. An infeasible
    /// hover (no tension in the box holds the payload) gives `Some(0.0)`. Needs `n.len() == m`.
    pub fn value(
        &mut self,
        d: &Vector3<f64>,
        n: &[Vector3<f64>],
        b_w: &[Vector3<f64>],
        t_min: f64,
        t_max: f64,
        w_0: &Vector6<f64>,
    ) -> Option<f64> {
        if n.len() != self.m || b_w.len() != self.m {
            return None;
        }
        self.load(d, n, b_w, (t_min, t_max), w_0);
        let ready = match self.solver.as_mut() {
            Some(s) => s.update_A(&self.a_values).is_ok() && s.update_b(&self.b).is_ok(),
            None => {
                self.a.nzval.copy_from_slice(&self.a_values);
                self.solver =
                    DefaultSolver::new(&self.p, &self.q, &self.a, &self.b, &self.cones, settings())
                        .ok();
                self.solver.is_some()
            }
        };
        let solver = self.solver.as_mut().filter(|_| ready)?;
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                solver.solution.x.get(self.m).map(|s| s.max(0.0))
            }
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => Some(0.0),
            _ => None,
        }
    }
}
