//! System tests across crates live in tests/tests/ (Rust) and tests/python/ (pytest). This library is
//! what the closed-loop tests share: the packaged loop's step, the operator's scripts, one run of
//! `dist/ClosedLoop/ClosedLoop.ssd` through our master's library, and the columns every loop test
//! records. Where dist/ is, result tables and the run itself are `acts_test_support`'s.
// Test code: a failed run must stop the test where it happened, with its message.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::path::{Path, PathBuf};

use acts_test_support::table::Table;
use acts_test_support::{cosim, dist};
use co_sim_master::input::InputTable;
use co_sim_master::master::{Algorithm, Summary};
use co_sim_master::system::System;

/// Communication step of the packaged loop (s), the controller's sample time.
pub const STEP: f64 = 0.002;

/// Gives the loop the world `world` (a file of the FMUs' resources, or inline JSON) once, for every
/// component that has the parameter (`cosim run --set '*.world=...'`); the packaged system binds
/// `default.json`.
pub fn give_world(system: &mut System, world: &str) {
    cosim::set_start(system, "*", "world", world);
}

/// Runs `system` as the packaged loop runs (Gauss-Seidel at [`STEP`]) with the input table
/// `inputs` until `stop_time` (the system's if `None`), recording `variables` into `csv`: the
/// summary and the number of resolved connections.
pub fn run_loop(
    system: &System,
    inputs: &InputTable,
    stop_time: Option<f64>,
    variables: Vec<String>,
    csv: &Path,
) -> cosim::Outcome {
    let outcome = cosim::run(
        system,
        cosim::Run {
            algorithm: Algorithm::GaussSeidel,
            stop_time,
            inputs: Some(inputs),
            variables: Some(variables),
            ..cosim::Run::to(csv)
        },
    );
    assert_eq!(outcome.summary.settings.step_size, STEP);
    outcome
}

/// Runs the packaged closed loop with the input table `script` until `stop_time` (the system's
/// 20 s if `None`), both FMUs given `world` if set, recording `variables` into `csv`.
pub fn run_closed_loop(
    script: &Path,
    stop_time: Option<f64>,
    world: Option<&str>,
    variables: Vec<String>,
    csv: &Path,
) -> Summary {
    let (mut system, _unpacked) = cosim::read(&dist::closed_loop_file("ClosedLoop.ssd"));
    if let Some(world) = world {
        give_world(&mut system, world);
    }
    let inputs = InputTable::read(script).unwrap();
    let summary = run_loop(&system, &inputs, stop_time, variables, csv).summary;
    assert_eq!(summary.settings.stop_time, stop_time.unwrap_or(20.0));
    summary
}

/// Runs the packaged loop with the modelled person, `dist/PersonInTheLoop/PersonInTheLoop.ssd`
/// (Operator.fmu on HapticDevice.fmu steering SharedController.fmu holding CablePlant.fmu), as
/// the demo does (Gauss-Seidel at [`STEP`]) until `stop_time`, every component that reads it given
/// `world` if set, recording `variables` into `csv`.
pub fn run_person_loop(
    stop_time: f64,
    world: Option<&str>,
    variables: Vec<String>,
    csv: &Path,
) -> Summary {
    let ssd = dist::dir()
        .join("PersonInTheLoop")
        .join("PersonInTheLoop.ssd");
    let (mut system, _unpacked) = cosim::read(&ssd);
    if let Some(world) = world {
        give_world(&mut system, world);
    }
    let outcome = cosim::run(
        &system,
        cosim::Run {
            algorithm: Algorithm::GaussSeidel,
            stop_time: Some(stop_time),
            variables: Some(variables),
            ..cosim::Run::to(csv)
        },
    );
    assert_eq!(outcome.summary.settings.step_size, STEP);
    outcome.summary
}

/// The controller's tension distribution (Eq. 22) found the optimum at every recorded point.
pub fn assert_tension_distribution_always_optimal(r: &Table) {
    assert!(
        r.col("controller.tension.status").iter().all(|s| *s == 0.0),
        "the tension distribution was not always optimal"
    );
}

/// An operator's script of `operator-scripts/`.
pub fn script(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("operator-scripts")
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
