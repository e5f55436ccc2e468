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
//! step; any h > 0 works. The solver is built once (when the `solver` parameter is final), so a solve
//! allocates nothing. Infeasible, rank-deficient or failed solves keep the last valid t_r, as in the
//! paper; before the first valid solve after initialization, t_r = t_tilde(alpha).
//!
//! FMU state (save/restore): parameters, inputs, outputs and the last valid t_r as plain
//! little-endian numbers. The active set that warm-starts the next ActiveSet solve is dropped on
//! restore: t_r after a restore is the same (the QP's optimum is unique), `iterations` may differ.

use acts_interface::geometry::{
    attachment_point, cable_direction, nominal_azimuth, ELEVATION_NOMINAL, GRAVITY, PAYLOAD_MASS,
    TENSION_MAX, TENSION_MIN,
};
use acts_interface::M;
use fmi_export::{Context, LogLevel, Model, ModelInfo, StepOutcome, Variability, Variable};
use nalgebra::{SMatrix, SVector, Vector3, Vector6};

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
#[derive(Clone, Copy, Debug, PartialEq)]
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
    w: WrenchMatrix,
    w_r: Vector6<f64>,
    // Outputs.
    t_r: PerCable,
    status: i32,
    iterations: i32,
    residual: f64,
    /// The last t_r that solved Eq. 38-42, if `has_valid`.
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
pub fn nominal_wrench_matrix() -> SMatrix<f64, FULL_POSE, M> {
    let mut w = WrenchMatrix::zeros();
    for (i, mut column) in w.column_iter_mut().enumerate() {
        let n_i = Vector3::from(cable_direction(ELEVATION_NOMINAL, nominal_azimuth(i, M)));
        let b_i = Vector3::from(attachment_point(i, M));
        column.copy_from(&wrench_column(&n_i, &b_i));
    }
    w
}

/// The wrench that holds the payload in hover (Eq. 36 at rest, c_P = 0): [0, 0, m_P g, 0, 0, 0].
pub fn hover_wrench() -> Vector6<f64> {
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

impl TensionDistributionFmu {
    /// Rebuilds the solver if the `solver` parameter names another one (only before initialization:
    /// the parameter is fixed afterwards, so no solver is ever rebuilt while stepping).
    fn ensure_solver(&mut self) -> Result<(), String> {
        let wanted = solver_from(self.state.solver_code)?;
        if self.solver.solver() != wanted {
            self.solver = TensionDistribution::new(M, wanted)
                .map_err(|e| format!("tension distribution for m = {M}: {e:?}"))?;
        }
        Ok(())
    }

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

    /// Refuses parameters the problem cannot be posed with.
    fn check_parameters(&self) -> Result<(), String> {
        let s = &self.state;
        if !(0.0 <= s.t_min && s.t_min <= s.t_max) {
            return Err(format!(
                "tension bounds: need 0 <= t_min <= t_max, got t_min = {} N, t_max = {} N",
                s.t_min, s.t_max
            ));
        }
        solver_from(s.solver_code).map(|_| ())
    }
}

// ---- variables ----

/// `i`-th entry (0-based) of a fixed-size vector or matrix in column-major order.
fn entry<const R: usize, const C: usize>(x: &SMatrix<f64, R, C>, i: usize) -> f64 {
    x.as_slice().get(i).copied().unwrap_or(f64::NAN)
}

fn set_entry<const R: usize, const C: usize>(x: &mut SMatrix<f64, R, C>, i: usize, value: f64) {
    if let Some(e) = x.as_mut_slice().get_mut(i) {
        *e = value;
    }
}

/// A fixed Real parameter.
fn parameter(
    name: &str,
    text: &str,
    get: impl Fn(&State) -> f64 + Send + Sync + 'static,
    set: impl Fn(&mut State, f64) + Send + Sync + 'static,
) -> Variable<TensionDistributionFmu> {
    Variable::real(name, move |f: &TensionDistributionFmu| get(&f.state))
        .set_real(move |f, x| set(&mut f.state, x))
        .parameter(Variability::Fixed)
        .describe(text)
}

fn parameters() -> Vec<Variable<TensionDistributionFmu>> {
    let solver = Variable::integer("solver", |f: &TensionDistributionFmu| f.state.solver_code)
        .set_integer(|f, x| f.state.solver_code = x)
        .parameter(Variability::Fixed)
        .describe(
            "solver of Eq. 38-42: 0 active set on the reduced form (App. B, exact, warm-started), \
             1 Clarabel on the full form, 2 Clarabel on the reduced form (Eq. 51-56)",
        );
    vec![
        parameter(
            "t_min",
            "lower tension bound of every cable (Eq. 22, 41)",
            |s| s.t_min,
            |s, x| s.t_min = x,
        )
        .unit("N")
        .bounds(Some(0.0), None),
        parameter(
            "t_max",
            "upper tension bound of every cable (Eq. 22, 42)",
            |s| s.t_max,
            |s, x| s.t_max = x,
        )
        .unit("N")
        .bounds(Some(0.0), None),
        parameter(
            "alpha",
            "alpha of Eq. 39: t_tilde = t_min + alpha (t_max - t_min); 0.5 is furthest from the bounds",
            |s| s.alpha,
            |s, x| s.alpha = x,
        )
        .bounds(Some(0.0), Some(1.0)),
        solver,
    ]
}

/// Names of the components of a 3-vector, for descriptions.
const AXES: [&str; 3] = ["x", "y", "z"];

/// Input names, in declaration order: `W[r,c]` column by column (cable by cable), then `w_r[k]`.
fn input_names() -> Vec<String> {
    let mut names: Vec<String> = (0..M)
        .flat_map(|c| (0..FULL_POSE).map(move |r| format!("W[{},{}]", r + 1, c + 1)))
        .collect();
    names.extend((0..FULL_POSE).map(|k| format!("w_r[{}]", k + 1)));
    names
}

fn inputs() -> Vec<Variable<TensionDistributionFmu>> {
    let mut vars = Vec::new();
    for c in 0..M {
        for r in 0..FULL_POSE {
            let i = c * FULL_POSE + r;
            let axis = AXES.get(r % 3).copied().unwrap_or("?");
            let text = if r < 3 {
                format!("{axis} of n_i (force row, unit-less)")
            } else {
                format!("{axis} of b_i x n_i (moment row, m)")
            };
            let mut v = Variable::real(
                format!("W[{},{}]", r + 1, c + 1),
                move |f: &TensionDistributionFmu| entry(&f.state.w, i),
            )
            .set_real(move |f, x| set_entry(&mut f.state.w, i, x))
            .input()
            .describe(format!(
                "wrench matrix W (Eq. 21), column i = {} (cable {}): {text}",
                c + 1,
                c + 1
            ));
            if r >= 3 {
                v = v.unit("m");
            }
            vars.push(v);
        }
    }
    for k in 0..FULL_POSE {
        let axis = AXES.get(k % 3).copied().unwrap_or("?");
        let (unit, text) = if k < 3 {
            ("N", format!("desired force on the payload, {axis}"))
        } else {
            (
                "N.m",
                format!("desired moment on the payload about its centre of mass, {axis}"),
            )
        };
        vars.push(
            Variable::real(
                format!("w_r[{}]", k + 1),
                move |f: &TensionDistributionFmu| entry(&f.state.w_r, k),
            )
            .set_real(move |f, x| set_entry(&mut f.state.w_r, k, x))
            .input()
            .unit(unit)
            .describe(format!("{text} (Eq. 36), in the frame of W")),
        );
    }
    vars
}

fn outputs() -> Vec<Variable<TensionDistributionFmu>> {
    let names = input_names();
    let all: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut vars: Vec<_> = (0..M)
        .map(|i| {
            Variable::real(
                format!("t_r[{}]", i + 1),
                move |f: &TensionDistributionFmu| entry(&f.state.t_r, i),
            )
            .output(&all)
            .unit("N")
            .describe("tension of cable i (Eq. 38-42); the last valid one unless status = 0")
        })
        .collect();
    vars.push(
        Variable::integer("status", |f: &TensionDistributionFmu| f.state.status)
            .output(&all)
            .describe(
                "0 optimal, 1 infeasible, 2 W rank deficient, 3 solver failure, 4 invalid input; \
                 t_r is the last valid one unless 0",
            ),
    );
    vars.push(
        Variable::integer("iterations", |f: &TensionDistributionFmu| {
            f.state.iterations
        })
        .output(&all)
        .describe(
            "active-set changes (solver 0) or interior-point iterations (1, 2) of the last solve",
        ),
    );
    vars.push(
        Variable::real("residual", |f: &TensionDistributionFmu| f.state.residual)
            .output(&all)
            .describe("||W t_r - w_r||_2 over forces (N) and moments (N.m): 0 when Eq. 40 holds"),
    );
    vars
}

// ---- FMU state: plain little-endian numbers ----

/// First bytes of a saved state; the next four are m (u32).
const STATE_TAG: &[u8; 4] = b"TDS1";

/// Walks every number of a [`State`] in one fixed order, to write or to read it.
trait Visitor {
    fn real(&mut self, x: &mut f64);
    fn int(&mut self, x: &mut i32);
}

impl State {
    fn visit(&mut self, v: &mut dyn Visitor) {
        for x in [&mut self.t_min, &mut self.t_max, &mut self.alpha] {
            v.real(x);
        }
        v.int(&mut self.solver_code);
        let vectors = self.w.iter_mut().chain(self.w_r.iter_mut());
        let vectors = vectors
            .chain(self.t_r.iter_mut())
            .chain(self.t_valid.iter_mut());
        for x in vectors {
            v.real(x);
        }
        v.real(&mut self.residual);
        v.int(&mut self.status);
        v.int(&mut self.iterations);
        let mut valid = i32::from(self.has_valid);
        v.int(&mut valid);
        self.has_valid = valid != 0;
    }
}

struct Saver<'a>(&'a mut Vec<u8>);

impl Visitor for Saver<'_> {
    fn real(&mut self, x: &mut f64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn int(&mut self, x: &mut i32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
}

/// Reads numbers from the front of `rest`; `short` records running out of bytes.
struct Loader<'a> {
    rest: &'a [u8],
    short: bool,
}

impl Loader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        match self.rest.split_first_chunk::<N>() {
            Some((head, tail)) => {
                self.rest = tail;
                *head
            }
            None => {
                self.short = true;
                [0; N]
            }
        }
    }
}

impl Visitor for Loader<'_> {
    fn real(&mut self, x: &mut f64) {
        *x = f64::from_le_bytes(self.take());
    }
    fn int(&mut self, x: &mut i32) {
        *x = i32::from_le_bytes(self.take());
    }
}

fn decode(bytes: &[u8]) -> Result<State, String> {
    let m = u32::try_from(M).map_err(|e| e.to_string())?;
    let body = bytes
        .strip_prefix(STATE_TAG.as_slice())
        .and_then(|b| b.strip_prefix(m.to_le_bytes().as_slice()))
        .ok_or_else(|| format!("not a TensionDistribution state for m = {M}"))?;
    let mut state = State::nominal();
    let mut loader = Loader {
        rest: body,
        short: false,
    };
    state.visit(&mut loader);
    if loader.short || !loader.rest.is_empty() {
        return Err(format!(
            "TensionDistribution state of {} bytes: the wrong length for m = {M}",
            bytes.len()
        ));
    }
    Ok(state)
}

// ---- the model ----

impl Model for TensionDistributionFmu {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "TensionDistribution".into(),
            model_identifier: "TensionDistribution".into(),
            description: format!(
                "Tension distribution of Masone & Stegagno (JIRS 2021), Eq. 38-42 and Appendix B, for \
                 {M} cables: the tensions t_r closest to t_tilde(alpha) with W t_r = w_r within the bounds"
            ),
            default_start_time: 0.0,
            default_stop_time: 10.0,
            default_step_size: 0.01,
            variable_step: true,
        }
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut vars = parameters();
        vars.extend(inputs());
        vars.extend(outputs());
        vars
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

    fn initialize(&mut self, _ctx: &Context, _start_time: f64) -> Result<(), String> {
        self.check_parameters()?;
        self.ensure_solver()?;
        // The run starts here: tensions of the start values or of Initialization Mode do not count.
        self.state.has_valid = false;
        self.solver.reset_warm_start();
        self.solve();
        Ok(())
    }

    fn update_outputs(&mut self, _t: f64) -> Result<(), String> {
        self.ensure_solver()?;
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

    fn save_state(&self, out: &mut Vec<u8>) -> Result<(), String> {
        out.extend_from_slice(STATE_TAG);
        out.extend_from_slice(&u32::try_from(M).map_err(|e| e.to_string())?.to_le_bytes());
        let mut copy = self.state;
        copy.visit(&mut Saver(out));
        Ok(())
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let state = decode(bytes)?;
        let before = self.state;
        self.state = state;
        if let Err(e) = self.ensure_solver() {
            self.state = before;
            return Err(e);
        }
        // The warm start belongs to the solves before the restore: dropped (see the module docs).
        self.solver.reset_warm_start();
        self.reported_status = self.state.status;
        Ok(())
    }
}
