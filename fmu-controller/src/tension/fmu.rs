//! `TensionDistribution.fmu`: the tension distribution of Section 4.3.1 (Eq. 36-42) and Appendix B
//! (Eq. 50-56) alone, as an FMI 2.0 Co-Simulation model, for m = [`acts_interface::M`] cables.
//!
//!   t_r = argmin 1/2 ||t - t_tilde(alpha)||^2,  t_tilde = t_min + alpha (t_max - t_min)   (Eq. 38-39)
//!   s.t. W t = w_r (Eq. 40),  t_min <= t_i <= t_max (Eq. 41-42).
//!
//! Inputs: the wrench matrix W (6 x m, Eq. 21, column i = [n_i; b_i x n_i]; rows 1-3 unit-less, rows
//! 4-6 in m) as `W[r,c]`, and the desired wrench `w_r[1..6]` (N, N.m; Eq. 36). Outputs: `t_r[1..m]`
//! (N), `status` ([`Status::code`]), `iterations` and `residual` = ||W t_r - w_r||_2.
//!
//! The block is static: every output is a function of the inputs at the same instant (direct
//! feedthrough from every input, declared so in ModelStructure). It is solved whenever the importer
//! reads outputs after a set (`update_outputs`) and in every doStep, with the inputs held over the
//! step; any h > 0 works. The solver is built when the `solver` parameter changes (`rebuild`, only
//! before initialization: the parameter is fixed), so a solve allocates nothing. Infeasible,
//! rank-deficient or failed solves keep the last valid t_r, as in the paper; before the first valid
//! solve after initialization, t_r = t_tilde(alpha).
//!
//! FMU state (save/restore): parameters, inputs, outputs and the last valid t_r ([`State`]) as one
//! serde value. The active set that warm-starts the next ActiveSet solve is dropped on restore: t_r
//! after a restore is the same (the QP's optimum is unique), `iterations` may differ.

use acts_interface::geometry::{
    attachment_point, cable_direction, nominal_azimuth, ELEVATION_NOMINAL, GRAVITY, PAYLOAD_MASS,
    TENSION_MAX, TENSION_MIN,
};
use acts_interface::M;
use fmi_export::table::{indexed, Table};
use fmi_export::{
    place, Context, LogLevel, Model, ModelInfo, StateReader, StateWriter, StepOutcome, Variable,
};
use nalgebra::{SMatrix, SVector, Vector3, Vector6};
use serde::{Deserialize, Serialize};

use super::{Solver, Status, TensionDistribution, DEFAULT_ALPHA, FULL_POSE};
use crate::model::kinematics::wrench_column;

/// W of Eq. 21 for this build: 6 x m.
type WrenchMatrix = SMatrix<f64, FULL_POSE, M>;
/// One value per cable.
type PerCable = SVector<f64, M>;

/// The tension distribution of Eq. 38-42 as an FMU (see the module documentation).
pub struct TensionDistributionFmu {
    state: State,
    solver: TensionDistribution,
    /// The status last logged by doStep, to log changes only.
    reported_status: i32,
}

/// Everything but the solver: plain numbers, what save/restore carries.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    // Parameters (fixed).
    /// t_min, t_max of Eq. 22 (N), the same for every cable.
    t_min: f64,
    t_max: f64,
    /// alpha of Eq. 39.
    alpha: f64,
    /// 0 active set, 1 Clarabel full, 2 Clarabel reduced.
    solver_code: i32,
    // Inputs.
    /// W of Eq. 21 (rows 1-3 unit-less, rows 4-6 in m), in the frame of w_r.
    w: WrenchMatrix,
    /// w_r of Eq. 36 (N, N.m).
    w_r: Vector6<f64>,
    // Outputs.
    /// t_r (N).
    t_r: PerCable,
    status: i32,
    iterations: i32,
    /// ||W t_r - w_r||_2 (N, N.m).
    residual: f64,
    /// The last t_r that solved Eq. 38-42 (N), if `has_valid`.
    t_valid: PerCable,
    has_valid: bool,
}

/// The solver a `solver` parameter value selects.
fn solver_from(code: i32) -> Result<Solver, String> {
    match code {
        0 => Ok(Solver::ActiveSet),
        1 => Ok(Solver::Clarabel),
        2 => Ok(Solver::ClarabelReduced),
        _ => Err(format!(
            "solver = {code}: expected 0 (active set), 1 (Clarabel full) or 2 (Clarabel reduced)"
        )),
    }
}

/// W (Eq. 21) of the nominal formation with the payload at rest, level (R_P = I, so F_P = F_W up
/// to a translation): column i = [n_i; b_i x n_i] with n_i at the nominal elevation and azimuth.
fn nominal_wrench_matrix() -> WrenchMatrix {
    let mut w = WrenchMatrix::zeros();
    for (i, mut column) in w.column_iter_mut().enumerate() {
        let n_i = Vector3::from(cable_direction(ELEVATION_NOMINAL, nominal_azimuth(i, M)));
        let b_i = Vector3::from(attachment_point(i, M));
        column.copy_from(&wrench_column(&n_i, &b_i));
    }
    w
}

/// The wrench that holds the payload in hover (Eq. 36 at rest, c_P = 0): [0, 0, m_P g, 0, 0, 0].
fn hover_wrench() -> Vector6<f64> {
    Vector6::new(0.0, 0.0, PAYLOAD_MASS * GRAVITY, 0.0, 0.0, 0.0)
}

impl State {
    fn nominal() -> Self {
        State {
            t_min: TENSION_MIN,
            t_max: TENSION_MAX,
            alpha: DEFAULT_ALPHA,
            solver_code: 0,
            w: nominal_wrench_matrix(),
            w_r: hover_wrench(),
            t_r: PerCable::zeros(),
            status: Status::Optimal.code(),
            iterations: 0,
            residual: 0.0,
            t_valid: PerCable::zeros(),
            has_valid: false,
        }
    }

    /// t_tilde(alpha) of Eq. 39 (N).
    fn t_tilde(&self) -> PerCable {
        PerCable::repeat(self.t_min + self.alpha * (self.t_max - self.t_min))
    }
}

/// A new solver if `code` names another one than `current` (`None`: keep it).
fn other_solver(
    current: &TensionDistribution,
    code: i32,
) -> Result<Option<TensionDistribution>, String> {
    let wanted = solver_from(code)?;
    if current.solver() == wanted {
        return Ok(None);
    }
    TensionDistribution::new(M, wanted)
        .map(Some)
        .map_err(|e| format!("tension distribution for m = {M}: {e:?}"))
}

impl TensionDistributionFmu {
    /// Solves Eq. 38-42 for the current inputs and refreshes every output. No allocation.
    fn solve(&mut self) {
        let s = &mut self.state;
        let t_min = [s.t_min; M];
        let t_max = [s.t_max; M];
        let result = self
            .solver
            .solve(&s.w, s.w_r.as_slice(), &t_min, &t_max, s.alpha);
        if result.status.is_optimal() {
            for (kept, fresh) in s.t_valid.iter_mut().zip(result.tensions) {
                *kept = *fresh;
            }
            s.has_valid = true;
        }
        s.status = result.status.code();
        s.iterations = i32::try_from(result.iterations).unwrap_or(i32::MAX);
        s.t_r = if s.has_valid { s.t_valid } else { s.t_tilde() };
        s.residual = (s.w * s.t_r - s.w_r).norm();
    }

    /// Refuses tension bounds the problem cannot be posed with (the solver code is checked when
    /// the solver is built).
    fn check_bounds(&self) -> Result<(), String> {
        let s = &self.state;
        if !(0.0 <= s.t_min && s.t_min <= s.t_max) {
            return Err(format!(
                "tension bounds: need 0 <= t_min <= t_max, got t_min = {} N, t_max = {} N",
                s.t_min, s.t_max
            ));
        }
        Ok(())
    }
}

// ---- variables ----

/// The model, as the tables name it.
type Fmu = TensionDistributionFmu;

/// Entry `i` (0-based) of a vector; NaN past the end, as an absent place reads.
fn at<const R: usize>(x: &SVector<f64, R>, i: usize) -> f64 {
    x.get(i).copied().unwrap_or(f64::NAN)
}

const ALPHA: &str =
    "alpha of Eq. 39: t_tilde = t_min + alpha (t_max - t_min); 0.5 is furthest from the bounds";
const SOLVER: &str = "solver of Eq. 38-42: 0 active set on the reduced form (App. B, exact, \
                      warm-started), 1 Clarabel on the full form, 2 Clarabel on the reduced form \
                      (Eq. 51-56)";

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.fixed("t_min",  "N", "lower tension bound of every cable (Eq. 22, 41)", place!(s.state.t_min)).min(0.0);
    t.fixed("t_max",  "N", "upper tension bound of every cable (Eq. 22, 42)", place!(s.state.t_max)).min(0.0);
    t.fixed("alpha",  "1", ALPHA,                                             place!(s.state.alpha)).min(0.0).max(1.0);
    t.fixed("solver", "",  SOLVER,                                            place!(s.state.solver_code));
}

/// Names of the components of a 3-vector, for descriptions.
const AXES: [&str; 3] = ["x", "y", "z"];

fn axis(k: usize) -> &'static str {
    AXES.get(k % 3).copied().unwrap_or("?")
}

/// Input names, in declaration order: `W[r,c]` column by column (cable by cable), then `w_r[k]`.
fn input_names() -> Vec<String> {
    let mut names: Vec<String> = (0..M)
        .flat_map(|c| (0..FULL_POSE).map(move |r| indexed("W[#,#]", &[r, c])))
        .collect();
    names.extend((0..FULL_POSE).map(|k| indexed("w_r[#]", &[k])));
    names
}

/// Unit of row r of W: the force rows are unit-less, the moment rows in m.
fn w_unit(r: usize) -> &'static str {
    if r < 3 {
        ""
    } else {
        "m"
    }
}

/// What W[r,c] is (0-based r, c).
fn w_text(r: usize, c: usize) -> String {
    let (vector, row) = if r < 3 {
        ("n_i", "force row, unit-less")
    } else {
        ("b_i x n_i", "moment row, m")
    };
    let n = c + 1;
    let axis = axis(r);
    format!("wrench matrix W (Eq. 21), column i = {n} (cable {n}): {axis} of {vector} ({row})")
}

/// Unit of component k of w_r: force, then moment.
fn w_r_unit(k: usize) -> &'static str {
    if k < 3 {
        "N"
    } else {
        "N.m"
    }
}

/// What w_r[k] is (0-based k).
fn w_r_text(k: usize) -> String {
    let what = if k < 3 {
        "desired force on the payload"
    } else {
        "desired moment on the payload about its centre of mass"
    };
    format!("{what}, {} (Eq. 36), in the frame of W", axis(k))
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for c in 0..M { for r in 0..FULL_POSE { t.input(indexed("W[#,#]", &[r, c]), w_unit(r), w_text(r, c), place!(s.state.w[(r, c)])); } }
    for k in 0..FULL_POSE { t.input(indexed("w_r[#]", &[k]), w_r_unit(k), w_r_text(k), place!(s.state.w_r[k])); }
}

const T_R: &str = "tension of cable i (Eq. 38-42); the last valid one unless status = 0";
const STATUS: &str = "0 optimal, 1 infeasible, 2 W rank deficient, 3 solver failure, 4 invalid \
                      input; t_r is the last valid one unless 0";
const ITERATIONS: &str =
    "active-set changes (solver 0) or interior-point iterations (1, 2) of the last solve";
const RESIDUAL: &str = "||W t_r - w_r||_2 over forces (N) and moments (N.m): 0 when Eq. 40 holds";

/// Every output depends on every input (the block is static).
#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    let all = input_names();
    for i in 0..M { t.output(indexed("t_r[#]", &[i]), "N", T_R, &all, move |s: &Fmu| at(&s.state.t_r, i)); }
    t.output("status",     "", STATUS,     &all, |s: &Fmu| s.state.status);
    t.output("iterations", "", ITERATIONS, &all, |s: &Fmu| s.state.iterations);
    t.output("residual",   "", RESIDUAL,   &all, |s: &Fmu| s.state.residual);
}

// ---- the model ----

impl Model for TensionDistributionFmu {
    fn info() -> ModelInfo {
        fmi_export::model_info!("TensionDistribution", format!(
                "Tension distribution of Masone & Stegagno (JIRS 2021), Eq. 38-42 and Appendix B, for \
                 {M} cables: the tensions t_r closest to t_tilde(alpha) with W t_r = w_r within the bounds"
            ), 0.01)
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::new();
        parameters(&mut t);
        inputs(&mut t);
        outputs(&mut t);
        t.into_vec()
    }

    fn new(_ctx: &Context) -> Result<Self, String> {
        let solver = TensionDistribution::new(M, Solver::ActiveSet)
            .map_err(|e| format!("tension distribution for m = {M}: {e:?}"))?;
        let mut fmu = TensionDistributionFmu {
            state: State::nominal(),
            solver,
            reported_status: Status::Optimal.code(),
        };
        fmu.solve();
        Ok(fmu)
    }

    /// Builds the solver the `solver` parameter names, if it is another one.
    fn rebuild(&mut self, _ctx: &Context, _t: f64) -> Result<(), String> {
        if let Some(solver) = other_solver(&self.solver, self.state.solver_code)? {
            self.solver = solver;
        }
        Ok(())
    }

    fn initialize(&mut self, _ctx: &Context, _start_time: f64) -> Result<(), String> {
        self.check_bounds()?;
        // The run starts here: tensions of the start values or of Initialization Mode do not count.
        self.state.has_valid = false;
        self.solver.reset_warm_start();
        self.solve();
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64) -> Result<(), String> {
        self.solve();
        Ok(())
    }

    fn do_step(&mut self, ctx: &Context, t: f64, h: f64) -> Result<StepOutcome, String> {
        // Inputs are held over the step, so the outputs at t + h are those of the inputs set at t.
        self.solve();
        if self.state.status != self.reported_status {
            self.reported_status = self.state.status;
            ctx.log(
                LogLevel::Info,
                &format!(
                    "t = {} s: tension distribution status {} (0 optimal; otherwise the last valid t_r is kept)",
                    t + h,
                    self.state.status
                ),
            );
        }
        Ok(StepOutcome::Completed)
    }

    const CAN_SAVE_STATE: bool = true;

    fn save_state(&self, out: &mut StateWriter<'_>) -> Result<(), String> {
        out.put(&self.state)
    }

    fn load_state(&mut self, _ctx: &Context, input: &mut StateReader<'_>) -> Result<(), String> {
        let state: State = input.get()?;
        if let Some(solver) = other_solver(&self.solver, state.solver_code)? {
            self.solver = solver;
        }
        self.state = state;
        // The warm start belongs to the solves before the restore: dropped (see the module docs).
        self.solver.reset_warm_start();
        self.reported_status = self.state.status;
        Ok(())
    }
}
