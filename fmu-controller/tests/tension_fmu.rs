//! `TensionDistribution.fmu` driven through fmi_export::Model: its interface (direct feedthrough
//! from every input), the hover tensions of the nominal formation against the library call, new
//! tensions at once after a changed input, infeasible and rank-deficient inputs keeping the last
//! valid tensions, refused parameters, and no allocation per step; save/restore through the export
//! layer's FMI functions, as an importer does it.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use acts_interface::geometry::{
    attachment_point, cable_direction, nominal_azimuth, ELEVATION_NOMINAL, GRAVITY, PAYLOAD_MASS,
    TENSION_MAX, TENSION_MIN,
};
use acts_interface::M;
use acts_test_support::alloc::Counting;
use common::{reframed, refused, restore, serialized_state, step};
use fmi_export::harness::Harness;
use fmi_export::{Access, Causality, Context, LogLevel, Model, StepOutcome, Variable};
use fmu_controller::tension::{Solver, TensionDistribution, TensionDistributionFmu, DEFAULT_ALPHA};
use nalgebra::{DMatrix, Vector3};

// Counted per thread: the other tests of this binary run at the same time.
#[global_allocator]
static A: Counting = Counting;

// ---- the FMU through the Model trait ----

fn ignore(_: LogLevel, _: &str) {}

/// Drives the model as the export layer does: sets mark the outputs stale, a set of a (fixed)
/// parameter makes the model rebuild once before it is read or initialized, and the first get after
/// a set refreshes the outputs with `update_outputs` (from initialization on).
struct Driver {
    vars: Vec<Variable<TensionDistributionFmu>>,
    model: TensionDistributionFmu,
    t: f64,
    initialized: bool,
    dirty: bool,
    rebuild_pending: bool,
}

impl Driver {
    fn new() -> Self {
        let ctx = Context::new("test", None, &ignore);
        Driver {
            vars: TensionDistributionFmu::variables(),
            model: TensionDistributionFmu::new(&ctx).unwrap(),
            t: 0.0,
            initialized: false,
            dirty: false,
            rebuild_pending: false,
        }
    }
    fn var(&self, name: &str) -> &Variable<TensionDistributionFmu> {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }
    fn rebuild(&mut self) -> Result<(), String> {
        if self.rebuild_pending {
            let ctx = Context::new("test", None, &ignore);
            self.model.rebuild(&ctx, self.t)?;
            self.rebuild_pending = false;
        }
        Ok(())
    }
    fn refresh(&mut self) {
        if self.initialized {
            self.rebuild().unwrap();
        }
        if self.dirty && self.initialized {
            self.model.update_outputs(self.t).unwrap();
            self.dirty = false;
        }
    }
    fn get(&mut self, name: &str) -> f64 {
        self.refresh();
        match &self.var(name).access {
            Access::Real { get, .. } => get(&self.model),
            _ => panic!("{name} is not Real"),
        }
    }
    fn get_int(&mut self, name: &str) -> i32 {
        self.refresh();
        match &self.var(name).access {
            Access::Integer { get, .. } => get(&self.model),
            _ => panic!("{name} is not Integer"),
        }
    }
    fn set(&mut self, name: &str, x: f64) {
        let var = self.vars.iter().find(|v| v.name == name).unwrap();
        match &var.access {
            Access::Real { set: Some(set), .. } => set(&mut self.model, x),
            _ => panic!("{name} is not a settable Real"),
        }
        self.rebuild_pending |= var.causality == Causality::Parameter;
        self.dirty = true;
    }
    fn set_int(&mut self, name: &str, x: i32) {
        let var = self.vars.iter().find(|v| v.name == name).unwrap();
        match &var.access {
            Access::Integer { set: Some(set), .. } => set(&mut self.model, x),
            _ => panic!("{name} is not a settable Integer"),
        }
        self.rebuild_pending |= var.causality == Causality::Parameter;
        self.dirty = true;
    }
    fn initialize(&mut self) -> Result<(), String> {
        self.rebuild()?;
        let ctx = Context::new("test", None, &ignore);
        self.model.initialize(&ctx, 0.0)?;
        self.initialized = true;
        self.dirty = false;
        Ok(())
    }
    fn step(&mut self, h: f64) {
        let ctx = Context::new("test", None, &ignore);
        let outcome = self.model.do_step(&ctx, self.t, h).unwrap();
        assert_eq!(outcome, StepOutcome::Completed);
        self.t += h;
        self.dirty = false;
    }
    fn tensions(&mut self) -> Vec<f64> {
        (1..=M).map(|i| self.get(&format!("t_r[{i}]"))).collect()
    }
    fn set_w_r(&mut self, w_r: &[f64; 6]) {
        for (k, x) in w_r.iter().enumerate() {
            self.set(&format!("w_r[{}]", k + 1), *x);
        }
    }
    fn set_wrench_matrix(&mut self, w: &DMatrix<f64>) {
        for c in 0..M {
            for r in 0..6 {
                self.set(&format!("W[{},{}]", r + 1, c + 1), w[(r, c)]);
            }
        }
    }
}

// ---- the nominal hover, built here from the geometry (not through the FMU's code) ----

/// W of Eq. 21 for the nominal formation, level payload: column i = [n_i; b_i x n_i].
fn hover_wrench_matrix() -> DMatrix<f64> {
    let mut w = DMatrix::zeros(6, M);
    for i in 0..M {
        let n = Vector3::from(cable_direction(ELEVATION_NOMINAL, nominal_azimuth(i, M)));
        let b = Vector3::from(attachment_point(i, M));
        let moment = b.cross(&n);
        for k in 0..3 {
            w[(k, i)] = n[k];
            w[(k + 3, i)] = moment[k];
        }
    }
    w
}

const HOVER: [f64; 6] = [0.0, 0.0, PAYLOAD_MASS * GRAVITY, 0.0, 0.0, 0.0];

fn library_solve(solver: Solver, w: &DMatrix<f64>, w_r: &[f64; 6]) -> Vec<f64> {
    let mut td = TensionDistribution::new(M, solver).unwrap();
    let result = td.solve(w, w_r, &[TENSION_MIN; M], &[TENSION_MAX; M], DEFAULT_ALPHA);
    assert!(result.status.is_optimal(), "{:?}", result.status);
    result.tensions.to_vec()
}

fn assert_close(a: &[f64], b: &[f64], tol: f64) {
    assert_eq!(a.len(), b.len());
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= tol, "t_r[{}]: {x} vs {y}", i + 1);
    }
}

const SOLVER_CODES: [(i32, Solver); 3] = [
    (0, Solver::ActiveSet),
    (1, Solver::Clarabel),
    (2, Solver::ClarabelReduced),
];

// ---- tests ----

#[test]
fn declares_its_interface_with_feedthrough_from_every_input() {
    let info = TensionDistributionFmu::info();
    assert_eq!(info.model_name, "TensionDistribution");
    assert_eq!(info.model_identifier, "TensionDistribution");
    let d = Driver::new();
    let inputs: Vec<&str> = d
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(inputs.len(), 6 * M + 6);
    assert_eq!(inputs[0], "W[1,1]");
    assert_eq!(inputs[6 * M - 1], format!("W[6,{M}]"));
    assert_eq!(inputs[6 * M + 5], "w_r[6]");
    let outputs: Vec<_> = d
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    assert_eq!(outputs.len(), M + 3);
    for out in &outputs {
        let deps = out.depends_on.as_ref().expect("explicit dependencies");
        assert_eq!(deps, &inputs, "{} must depend on every input", out.name);
    }
    for (name, unit) in [
        ("W[3,1]", None),
        ("W[4,1]", Some("m")),
        ("w_r[3]", Some("N")),
        ("w_r[4]", Some("N.m")),
        (&format!("t_r[{M}]"), Some("N")),
        ("t_min", Some("N")),
        ("t_max", Some("N")),
    ] {
        assert_eq!(d.var(name).unit.as_deref(), unit, "unit of {name}");
    }
    for name in ["solver", "status", "iterations", "alpha", "residual"] {
        d.var(name);
    }
    let md = fmi_export::describe::model_description::<TensionDistributionFmu>().unwrap();
    assert_eq!(md.model_structure.outputs.len(), M + 3);
    let all: Vec<u32> = (1..=inputs.len() as u32).map(|k| k + 4).collect();
    for out in &md.model_structure.outputs {
        assert_eq!(out.dependencies.as_ref(), Some(&all));
    }
}

#[test]
fn start_values_give_the_hover_tensions_of_the_library_with_every_solver() {
    let w = hover_wrench_matrix();
    let reference = library_solve(Solver::ActiveSet, &w, &HOVER);
    // Each cable carries a share of m_P g: none at a bound.
    assert!(reference
        .iter()
        .all(|t| *t > TENSION_MIN + 0.1 && *t < TENSION_MAX - 0.1));
    for (code, solver) in SOLVER_CODES {
        let mut d = Driver::new();
        d.set_int("solver", code);
        d.initialize().unwrap();
        assert_eq!(d.get_int("status"), 0, "solver {code}");
        assert_close(&d.tensions(), &library_solve(solver, &w, &HOVER), 1e-9);
        assert_close(&d.tensions(), &reference, 1e-6);
        assert!(d.get("residual") < 1e-8, "residual {}", d.get("residual"));
        d.step(0.01);
        assert_close(&d.tensions(), &reference, 1e-6);
    }
    // The FMU's start values are the hover problem: W and w_r as built here.
    let mut d = Driver::new();
    for c in 0..M {
        for r in 0..6 {
            let x = d.get(&format!("W[{},{}]", r + 1, c + 1));
            assert!((x - w[(r, c)]).abs() < 1e-15, "W[{},{}]", r + 1, c + 1);
        }
    }
    for (k, x) in HOVER.iter().enumerate() {
        assert_eq!(d.get(&format!("w_r[{}]", k + 1)), *x);
    }
}

#[test]
fn a_changed_input_gives_new_tensions_at_once() {
    let mut d = Driver::new();
    d.initialize().unwrap();
    let hover = d.tensions();
    // A sideways force and a yaw moment, set after initialization: no step needed.
    let w_r = [0.5, -0.3, PAYLOAD_MASS * GRAVITY, 0.0, 0.0, 0.05];
    d.set_w_r(&w_r);
    let w = hover_wrench_matrix();
    let expected = library_solve(Solver::ActiveSet, &w, &w_r);
    assert_eq!(d.get_int("status"), 0);
    assert_close(&d.tensions(), &expected, 1e-9);
    assert!(hover
        .iter()
        .zip(&expected)
        .any(|(a, b)| (a - b).abs() > 1e-3));
    assert!(d.get("residual") < 1e-8);
    // A changed column of W (cable 1 steeper) too.
    let mut w2 = w.clone();
    let n = Vector3::from(cable_direction(60f64.to_radians(), nominal_azimuth(0, M)));
    let moment = Vector3::from(attachment_point(0, M)).cross(&n);
    for k in 0..3 {
        w2[(k, 0)] = n[k];
        w2[(k + 3, 0)] = moment[k];
    }
    d.set_wrench_matrix(&w2);
    assert_close(
        &d.tensions(),
        &library_solve(Solver::ActiveSet, &w2, &w_r),
        1e-9,
    );
    // A step holds the inputs: same tensions at t + h.
    let before = d.tensions();
    d.step(0.01);
    assert_eq!(before, d.tensions());
}

#[test]
fn infeasible_or_rank_deficient_input_keeps_the_last_valid_tensions() {
    for (code, _) in SOLVER_CODES {
        let mut d = Driver::new();
        d.set_int("solver", code);
        d.initialize().unwrap();
        let valid = d.tensions();
        // 1000 N up is beyond m t_max: no t in the bounds gives it.
        d.set("w_r[3]", 1000.0);
        assert_eq!(d.get_int("status"), 1, "solver {code}");
        assert_eq!(d.tensions(), valid);
        assert!(d.get("residual") > 900.0);
        d.step(0.01);
        assert_eq!(d.get_int("status"), 1);
        assert_eq!(d.tensions(), valid);
        d.set("w_r[3]", HOVER[2]);
        assert_eq!(d.get_int("status"), 0);
        assert_close(&d.tensions(), &valid, 1e-6);
    }
    // Every cable along z from the centre: rank 1.
    let mut d = Driver::new();
    d.initialize().unwrap();
    let valid = d.tensions();
    let mut cone = DMatrix::zeros(6, M);
    for c in 0..M {
        cone[(2, c)] = 1.0;
    }
    d.set_wrench_matrix(&cone);
    assert_eq!(d.get_int("status"), 2);
    assert_eq!(d.tensions(), valid);
}

#[test]
fn before_any_valid_solve_the_tensions_are_t_tilde() {
    let mut d = Driver::new();
    d.set("alpha", 0.25);
    d.set("w_r[3]", 1000.0);
    d.initialize().unwrap();
    assert_eq!(d.get_int("status"), 1);
    let t_tilde = TENSION_MIN + 0.25 * (TENSION_MAX - TENSION_MIN);
    assert_close(&d.tensions(), &[t_tilde; M], 1e-12);
    assert!(d.tensions().iter().all(|t| t.is_finite()));
}

#[test]
fn bad_parameters_are_refused_at_initialization() {
    let mut d = Driver::new();
    d.set_int("solver", 3);
    assert!(d.initialize().unwrap_err().contains("solver"));
    let mut d = Driver::new();
    d.set("t_min", 11.0);
    assert!(d.initialize().unwrap_err().contains("t_min"));
}

// ---- the FMU through the export layer's FMI functions, as an importer drives it ----

type F = TensionDistributionFmu;

/// An instance behind the export layer's FMI functions, initialized at t = 0 with its start values.
fn initialized() -> Harness<F> {
    let mut h = Harness::<F>::instantiate("test", None).unwrap();
    h.initialize(0.0, None).unwrap();
    h
}

fn tensions_of(h: &mut Harness<F>) -> Vec<f64> {
    (1..=M)
        .map(|i| h.real(&format!("t_r[{i}]")).unwrap())
        .collect()
}

/// A state's model part with the solver code (the i32 after t_min, t_max, alpha at their start
/// values) set to `code`.
fn set_solver_code(body: &mut [u8], code: i32) {
    let parameters: Vec<u8> = [TENSION_MIN, TENSION_MAX, DEFAULT_ALPHA]
        .iter()
        .flat_map(|x| x.to_le_bytes())
        .collect();
    let at = body
        .windows(parameters.len())
        .position(|w| w == parameters.as_slice())
        .expect("the parameters in the state")
        + parameters.len();
    body[at..at + 4].copy_from_slice(&code.to_le_bytes());
}

#[test]
fn state_round_trips_and_restores_the_last_valid_tensions() {
    let mut d = initialized();
    d.set_real("w_r[1]", 0.8).unwrap();
    step(&mut d, 0.0, 0.01);
    let at_save = tensions_of(&mut d);
    let saved = serialized_state(&mut d);
    // Move on to other valid tensions, then restore and ask for the impossible: the tensions of
    // the saved state are kept, not the newer ones.
    d.set_real("w_r[2]", -0.7).unwrap();
    step(&mut d, 0.01, 0.01);
    assert!(tensions_of(&mut d) != at_save);
    restore(&mut d, &saved).unwrap();
    assert_eq!(tensions_of(&mut d), at_save);
    assert_eq!(d.real("w_r[2]").unwrap(), 0.0);
    d.set_real("w_r[3]", 1000.0).unwrap();
    assert_eq!(d.integer("status").unwrap(), 1);
    assert_eq!(tensions_of(&mut d), at_save);
    // Into a fresh instance with another solver: the saved solver comes back.
    let mut fresh = Harness::<F>::instantiate("test", None).unwrap();
    fresh.set_integer("solver", 1).unwrap();
    restore(&mut fresh, &saved).unwrap();
    assert_eq!(fresh.integer("solver").unwrap(), 0);
    assert_eq!(tensions_of(&mut fresh), at_save);
    step(&mut fresh, 0.01, 0.01);
    assert_close(&tensions_of(&mut fresh), &at_save, 1e-12);
    // Short, long and foreign buffers are refused and leave the state alone.
    let before = tensions_of(&mut d);
    refused(&mut d, &saved[..saved.len() - 1], "truncated");
    refused(&mut d, &[saved.as_slice(), &[0u8]].concat(), "extended");
    refused(&mut d, b"not a state at all", "foreign");
    // A well-framed state naming a solver this FMU does not have (another one restores).
    let unknown = reframed(&saved, |b| set_solver_code(b, 3));
    let said = refused(&mut d, &unknown, "unknown solver's");
    assert!(said.contains("solver = 3"), "{said}");
    restore(&mut fresh, &reframed(&saved, |b| set_solver_code(b, 2))).unwrap();
    assert_eq!(fresh.integer("solver").unwrap(), 2);
    assert_eq!(before, tensions_of(&mut d));
}

#[test]
fn saving_over_a_saved_state_does_not_allocate() {
    let mut d = initialized();
    let mut s = d.get_state().unwrap();
    let w_r1 = d.value_references(&["w_r[1]"]).unwrap();
    let allocations = Counting::count_on_this_thread(|| {
        for k in 0..200 {
            let t = k as f64 * 0.01;
            d.get_state_into(&mut s).unwrap();
            d.set_reals(&w_r1, &[0.01 * k as f64]).unwrap();
            step(&mut d, t, 0.01);
        }
    });
    assert_eq!(allocations, 0);
    d.free_state(s).unwrap();
}

#[test]
fn steps_do_not_allocate() {
    let mut d = Driver::new();
    d.initialize().unwrap();
    d.step(0.01);
    let ctx = Context::new("test", None, &ignore);
    let allocations = Counting::count_on_this_thread(|| {
        for k in 0..200 {
            // A slowly turning sideways force: the active set changes, nothing is allocated.
            let phase = 0.05 * k as f64;
            let (vars, model) = (&d.vars, &mut d.model);
            for (name, x) in [("w_r[1]", 2.0 * phase.cos()), ("w_r[2]", 2.0 * phase.sin())] {
                let v = vars.iter().find(|v| v.name == name).unwrap();
                if let Access::Real { set: Some(set), .. } = &v.access {
                    set(model, x);
                }
            }
            model.update_outputs(d.t).unwrap();
            model.do_step(&ctx, d.t, 0.01).unwrap();
            d.t += 0.01;
        }
    });
    assert_eq!(allocations, 0);
    assert_eq!(d.get_int("status"), 0);
}
