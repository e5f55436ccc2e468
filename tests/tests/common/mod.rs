//! What the closed-loop tests share: where dist/ is, the recorded table, and one run of
//! `dist/ClosedLoop/ClosedLoop.ssd` through our master's library with an input script.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use co_sim_master::input::InputTable;
use co_sim_master::master::{Algorithm, End, Recording, Summary};
use co_sim_master::system::{Origin, StartValue};
use co_sim_master::{session, ssp, LoadOptions};

/// Communication step of the packaged loop (s), the controller's sample time.
pub const STEP: f64 = 0.002;

pub fn dist_dir() -> PathBuf {
    std::env::var_os("ACTS_DIST")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            panic!("ACTS_DIST is not set: run the tests with `cargo xtask test` (it builds dist/ and the closed loop's SSP)")
        })
}

/// A file of dist/ClosedLoop/ (written by `cargo xtask dist`).
pub fn closed_loop_file(name: &str) -> PathBuf {
    let path = dist_dir().join("ClosedLoop").join(name);
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask test` (its dist step writes it)",
        path.display()
    );
    path
}

/// The recorded columns by name.
pub struct Table {
    columns: HashMap<String, Vec<f64>>,
}

impl Table {
    pub fn read(path: &Path) -> Table {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        let names: Vec<String> = lines
            .next()
            .unwrap()
            .split(',')
            .map(|n| n.trim_matches('"').to_string())
            .collect();
        let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
        for line in lines.filter(|l| !l.is_empty()) {
            for (c, cell) in columns.iter_mut().zip(line.split(',')) {
                c.push(cell.parse().unwrap());
            }
        }
        Table {
            columns: names.into_iter().zip(columns).collect(),
        }
    }

    pub fn col(&self, name: &str) -> &[f64] {
        self.columns
            .get(name)
            .unwrap_or_else(|| panic!("no column {name}"))
    }
}

/// Runs the closed loop (load, check, Gauss-Seidel at [`STEP`]) with the input table `script`
/// until `stop_time` (the system's 20 s if `None`), both FMUs given `scenario` if set (the system
/// binds `default.json`), recording `variables` into `csv`.
pub fn run_closed_loop(
    script: &Path,
    stop_time: Option<f64>,
    scenario: Option<&str>,
    variables: Vec<String>,
    csv: &Path,
) -> Summary {
    let ssd = closed_loop_file("ClosedLoop.ssd");
    let (mut system, _unpacked) = ssp::read_system(&ssd).unwrap();
    if let Some(scenario) = scenario {
        for element in ["plant", "controller"] {
            system.start_values.push(StartValue {
                element: element.into(),
                variable: "scenario".into(),
                value: scenario.into(),
                origin: Origin::default(),
            });
        }
    }
    let fmus = session::load_fmus(&system, &LoadOptions::default()).unwrap();
    let wiring = session::check(&system, &fmus).unwrap();
    assert!(
        wiring.algebraic_loops.is_empty(),
        "{:?}",
        wiring.algebraic_loops
    );
    let mut settings = session::default_settings(&system, &fmus, None, stop_time);
    assert_eq!(settings.step_size, STEP);
    assert_eq!(settings.stop_time, stop_time.unwrap_or(20.0));
    settings.algorithm = Algorithm::GaussSeidel;
    let inputs = InputTable::read(script).unwrap();
    let recording = Recording {
        variables: Some(variables),
        csv: Some(csv),
        inputs: Some(&inputs),
    };
    let summary =
        session::execute(&system, &fmus, &wiring, settings, &recording, &mut |_| {}).unwrap();
    assert_eq!(summary.end, End::Completed, "{:?}", summary.end);
    summary
}

/// An operator's script of `scenarios/`.
pub fn script(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("scenarios")
        .join(name)
}

/// An angle difference wrapped into [-pi, pi).
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::PI;
    (a + PI).rem_euclid(2.0 * PI) - PI
}

/// What every loop test records to check the cables and the parts: each cable's tension (mean over
/// the step) and in-step peak, the closest approach to an obstacle, the contacts, the controller's
/// tension-distribution status.
pub fn diagnostics() -> Vec<String> {
    let mut v = Vec::new();
    for i in 0..acts_interface::M {
        v.push(format!(
            "plant.{}",
            acts_interface::signals::cable_tension(i)
        ));
        v.push(format!("plant.cable[{}].tension_peak", i + 1));
    }
    v.push("plant.clearance.min".into());
    v.push("plant.contacts".into());
    v.push("controller.tension.status".into());
    v
}
