//! Tension distribution (paper Section 4.3.1, Eq. 36-42, and Appendix B, Eq. 50-56).
//!
//! Given the wrench matrix W = J_R^T N (n x m, Eq. 21: column i is [n_i; b_i x n_i]), the desired
//! wrench w_r (n, from the task-space controller Eq. 35-36), bounds t_min <= t <= t_max (Eq. 22) and
//! alpha in [0, 1], find
//!
//!   t_r = argmin 1/2 ||t - t_tilde(alpha)||^2,  t_tilde = t_min + alpha (t_max - t_min)   (Eq. 38-39)
//!   s.t. W t = w_r (Eq. 40),  t_min <= t <= t_max (Eq. 41-42).
//!
//! Three solvers give the same t_r:
//! - [`Solver::ActiveSet`]: the reduced form of Appendix B (QR null space + dual active set), exact,
//!   warm-started from the last active set, no heap allocation per solve. The default.
//! - [`Solver::Clarabel`]: Clarabel on the full form Eq. 38-42 (the reference).
//! - [`Solver::ClarabelReduced`]: Clarabel on the reduced form Eq. 51-56.
//!
//! [`TensionDistributionFmu`] exports this block alone as `TensionDistribution.fmu`.
//!
//! As in the paper (Section 4.3.1), if no feasible tension exists the last valid tensions are kept
//! and the status says so. Units: N for tensions, N and N m for the wrench.

use serde::{Deserialize, Serialize};

mod active_set;
mod clarabel_qp;
pub mod fmu;
mod givens;
mod problem;
mod reduced;

use nalgebra::{DVector, Dim, Matrix, RawStorage};

use active_set::{ActiveSet, Outcome};
use clarabel_qp::{ClarabelFull, ClarabelReduced, Verdict};
use reduced::NullSpace;

pub use fmu::TensionDistributionFmu;
pub use problem::InputError;

/// Paper default alpha (Section 4.3.1: "we always set alpha = 0.5", the tensions furthest from the bounds).
pub const DEFAULT_ALPHA: f64 = 0.5;

/// Task dimension of full-pose control: 3 forces and 3 moments.
pub const FULL_POSE: usize = 6;

/// A solution is accepted when Eq. 40 holds to this (relative to 1 + |w_r|_inf) and Eq. 41-42 to
/// this many N; anything worse is reported as a solver failure, never returned as optimal.
pub const ACCEPT_TOL: f64 = 1e-6;

/// Which algorithm solves Eq. 38-42.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Solver {
    /// Reduced form (Eq. 50-56) with a dual active-set method (Goldfarb-Idnani).
    ActiveSet,
    /// Clarabel on the full form (Eq. 38-42).
    Clarabel,
    /// Clarabel on the reduced form (Eq. 51-56).
    ClarabelReduced,
}

/// Outcome of one solve. Every status except `Optimal` means the returned tensions are the last
/// valid ones; before the first valid solve they are t_tilde(alpha) of the failing call (zeros if
/// its inputs were malformed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// t_r solves Eq. 38-42.
    Optimal,
    /// No t satisfies Eq. 40-42 (w_r is outside the wrench-feasible set): last valid tensions kept.
    Infeasible,
    /// W has lost rank (e.g. the cone formation); the reduced form needs full rank: last kept.
    RankDeficient,
    /// The solver stopped without an answer, or its answer failed the acceptance check: last kept.
    SolverFailure,
    /// The inputs were malformed: last kept.
    InvalidInput(InputError),
}

impl Status {
    /// A number for an FMU output: 0 optimal, 1 infeasible, 2 rank deficient, 3 solver failure,
    /// 4 invalid input.
    pub fn code(self) -> i32 {
        match self {
            Status::Optimal => 0,
            Status::Infeasible => 1,
            Status::RankDeficient => 2,
            Status::SolverFailure => 3,
            Status::InvalidInput(_) => 4,
        }
    }

    /// Whether the tensions are fresh (false: the last valid ones were kept).
    pub fn is_optimal(self) -> bool {
        self == Status::Optimal
    }
}

/// The result of one solve, borrowing the tensions from the solver (no allocation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TensionResult<'a> {
    pub status: Status,
    /// t_r (N), length m: fresh if `status` is Optimal, the last valid tensions otherwise.
    pub tensions: &'a [f64],
    /// Active-set changes (ActiveSet) or interior-point iterations (Clarabel).
    pub iterations: usize,
}

enum Backend {
    ActiveSet(Box<(NullSpace, ActiveSet)>),
    Clarabel(Box<ClarabelFull>),
    ClarabelReduced(Box<(NullSpace, ClarabelReduced)>),
}

/// The state of a [`TensionDistribution`] between solves, read back (see
/// [`TensionDistribution::state`], whose view [`TensionStateRef`] it is the owned twin of).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TensionState {
    t_last: Vec<f64>,
    has_valid: bool,
    warm: Vec<usize>,
}

/// [`TensionState`] borrowed from the running distribution, so that saving allocates nothing:
/// same fields, same order, so the same bincode (a slice serializes as a `Vec`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TensionStateRef<'a> {
    t_last: &'a [f64],
    has_valid: bool,
    warm: &'a [usize],
}

impl TensionStateRef<'_> {
    /// The owned twin (allocates): what [`TensionDistribution::set_state`] takes.
    pub fn owned(&self) -> TensionState {
        TensionState {
            t_last: self.t_last.to_vec(),
            has_valid: self.has_valid,
            warm: self.warm.to_vec(),
        }
    }
}

/// Tension distribution for a fixed task dimension n and number of cables m.
pub struct TensionDistribution {
    solver: Solver,
    problem: problem::Problem,
    backend: Backend,
    /// The candidate of the current solve (N).
    t_new: Vec<f64>,
    /// The last valid tensions (N): what `solve` returns.
    t_last: Vec<f64>,
    has_valid: bool,
    /// lambda workspace for ClarabelReduced.
    lambda: DVector<f64>,
}

/// Why a [`TensionDistribution`] could not be made.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SizeError {
    /// Needs 1 <= n <= m.
    Dimensions { n: usize, m: usize },
}

impl TensionDistribution {
    /// Full-pose tension distribution (n = 6) for m >= 6 cables.
    pub fn new(m: usize, solver: Solver) -> Result<Self, SizeError> {
        Self::with_task_dim(FULL_POSE, m, solver)
    }

    /// Tension distribution for an n-dimensional task (n rows of W) and m >= n cables.
    pub fn with_task_dim(n: usize, m: usize, solver: Solver) -> Result<Self, SizeError> {
        if n == 0 || m < n {
            return Err(SizeError::Dimensions { n, m });
        }
        let r = m - n;
        let backend = match solver {
            Solver::ActiveSet => {
                Backend::ActiveSet(Box::new((NullSpace::new(n, m), ActiveSet::new(r, m))))
            }
            Solver::Clarabel => Backend::Clarabel(Box::new(ClarabelFull::new(n, m))),
            Solver::ClarabelReduced => Backend::ClarabelReduced(Box::new((
                NullSpace::new(n, m),
                ClarabelReduced::new(r, m),
            ))),
        };
        Ok(TensionDistribution {
            solver,
            problem: problem::Problem::new(n, m),
            backend,
            t_new: vec![0.0; m],
            t_last: vec![0.0; m],
            has_valid: false,
            lambda: DVector::zeros(r),
        })
    }

    /// The solver this instance uses.
    pub fn solver(&self) -> Solver {
        self.solver
    }

    /// The last valid tensions, if any solve succeeded yet.
    pub fn last_valid(&self) -> Option<&[f64]> {
        self.has_valid.then_some(self.t_last.as_slice())
    }

    /// Constraints active at the last ActiveSet optimum (2i: t_i = t_min_i, 2i+1: t_i = t_max_i);
    /// empty for the Clarabel solvers. This is the warm start of the next solve.
    pub fn active_set(&self) -> &[usize] {
        match &self.backend {
            Backend::ActiveSet(b) => b.1.active_set(),
            _ => &[],
        }
    }

    /// What a solve carries to the next, for FMU states: the last valid tensions (N), whether
    /// there are any, and the ActiveSet warm start. The rest is work space: every solve starts
    /// from the data (Clarabel keeps only its equilibration of the first problem, not saved).
    /// Borrowed: saving it allocates nothing; [`TensionStateRef::owned`] makes the owned twin.
    pub fn state(&self) -> TensionStateRef<'_> {
        TensionStateRef {
            t_last: &self.t_last,
            has_valid: self.has_valid,
            warm: self.active_set(),
        }
    }

    /// Restores a [`TensionDistribution::state`] of a distribution with as many cables.
    pub fn set_state(&mut self, s: TensionState) -> Result<(), String> {
        crate::state::check_len("last valid tensions", s.t_last.len(), self.t_last.len())?;
        match &mut self.backend {
            Backend::ActiveSet(b) => b.1.set_warm_start(&s.warm)?,
            _ if s.warm.is_empty() => {}
            _ => return Err("a warm start for a Clarabel tension solver".into()),
        }
        self.t_last = s.t_last;
        self.has_valid = s.has_valid;
        Ok(())
    }

    /// Forgets the warm start (ActiveSet), e.g. after a jump in the configuration.
    pub fn reset_warm_start(&mut self) {
        if let Backend::ActiveSet(b) = &mut self.backend {
            b.1.reset_warm_start();
        }
    }

    /// Solves Eq. 38-42 for one step. `wrench_matrix` is W (n x m, any nalgebra storage), `w_r` has
    /// length n, `t_min`/`t_max` length m, alpha in [0, 1]. On anything but Optimal the last valid
    /// tensions are returned.
    pub fn solve<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
        &mut self,
        wrench_matrix: &Matrix<f64, R, C, S>,
        w_r: &[f64],
        t_min: &[f64],
        t_max: &[f64],
        alpha: f64,
    ) -> TensionResult<'_> {
        let loaded = self.problem.load(wrench_matrix, w_r, t_min, t_max, alpha);
        let (status, iterations) = match loaded {
            Ok(()) => self.run_backend(),
            Err(e) => (Status::InvalidInput(e), 0),
        };
        if status.is_optimal() {
            self.t_last.copy_from_slice(&self.t_new);
            self.has_valid = true;
        } else if !self.has_valid && loaded.is_ok() {
            // Nothing valid yet: mid-range tensions are the least surprising fallback.
            self.t_last.copy_from_slice(&self.problem.t_tilde);
        }
        TensionResult {
            status,
            tensions: &self.t_last,
            iterations,
        }
    }

    /// Runs the chosen solver on the loaded problem and checks its answer (Eq. 40-42).
    fn run_backend(&mut self) -> (Status, usize) {
        let problem = &self.problem;
        let t = &mut self.t_new;
        let (status, iterations) = match &mut self.backend {
            Backend::ActiveSet(b) => {
                let (ns, qp) = &mut **b;
                if !ns.compute(problem) {
                    return (Status::RankDeficient, 0);
                }
                let status = match qp.solve(ns) {
                    Outcome::Optimal => {
                        ns.lift(&qp.lambda, t);
                        Status::Optimal
                    }
                    Outcome::Infeasible => Status::Infeasible,
                    Outcome::IterationLimit => Status::SolverFailure,
                };
                (status, qp.iterations)
            }
            Backend::Clarabel(qp) => (from_verdict(qp.solve(problem, t)), qp.iterations()),
            Backend::ClarabelReduced(b) => {
                let (ns, qp) = &mut **b;
                if !ns.compute(problem) {
                    return (Status::RankDeficient, 0);
                }
                let lambda = self.lambda.as_mut_slice();
                let status = if lambda.is_empty() {
                    // m = n: t_p is the only solution of Eq. 40; feasible iff within the bounds.
                    ns.lift(&self.lambda, t);
                    if problem.bound_violation(t) > ACCEPT_TOL {
                        Status::Infeasible
                    } else {
                        Status::Optimal
                    }
                } else {
                    let status = from_verdict(qp.solve(ns, lambda));
                    if status.is_optimal() {
                        ns.lift(&self.lambda, t);
                    }
                    status
                };
                (status, qp.iterations())
            }
        };
        if status.is_optimal() && !problem.accepts(t, ACCEPT_TOL) {
            return (Status::SolverFailure, iterations);
        }
        (status, iterations)
    }
}

fn from_verdict(verdict: Verdict) -> Status {
    match verdict {
        Verdict::Solved => Status::Optimal,
        Verdict::Infeasible => Status::Infeasible,
        Verdict::Failed => Status::SolverFailure,
    }
}
