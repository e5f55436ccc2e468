//! One co-simulation run through co-sim-master's library, the way the `cosim` binary runs it
//! (`cosim run` and `cosim run-single` are a thin CLI over the same [`session`] calls): load,
//! check the wiring, settings from the system's defaults, execute, record a CSV.
//!
//! The tests of other crates cannot run the `cosim` binary (cargo builds it only for
//! co-sim-master's own tests), so they run systems here; co-sim-master's CLI tests cover the binary.

use std::path::Path;

use co_sim_master::archive::Unpacked;
use co_sim_master::input::InputTable;
use co_sim_master::master::{Algorithm, End, Recording, Summary};
use co_sim_master::system::{Component, Origin, StartValue, System};
use co_sim_master::{fmu, session, ssp, LoadOptions};

/// Reads an `.ssd` or `.ssp`: the system, and the unpacked archive its sources point into (keep it
/// alive while the system runs).
pub fn read(path: &Path) -> (System, Option<Unpacked>) {
    ssp::read_system(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Gives `element`'s `variable` the start value `value` (as `cosim run --set element.variable=value`).
pub fn set_start(system: &mut System, element: &str, variable: &str, value: &str) {
    system.start_values.push(StartValue {
        element: element.into(),
        variable: variable.into(),
        value: value.into(),
        origin: Origin::default(),
    });
}

/// The component named `name`.
pub fn component<'s>(system: &'s mut System, name: &str) -> &'s mut Component {
    system
        .components
        .iter_mut()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("no component {name}"))
}

/// How to run: the `cosim run` options the tests use. [`Run::to`] gives the CLI's defaults.
pub struct Run<'a> {
    /// Where the result CSV goes (`-o`).
    pub csv: &'a Path,
    pub algorithm: Algorithm,
    /// s; `None`: the system's (or its single FMU's) default experiment.
    pub stop_time: Option<f64>,
    /// The base communication step (s); `None`: the default experiment's.
    pub step_size: Option<f64>,
    /// Input signals (`--input`).
    pub inputs: Option<&'a InputTable>,
    /// Recorded variables (`--output-variables`); `None`: every output.
    pub variables: Option<Vec<String>>,
    /// modelDescription.xml problems are fatal (`--strict`).
    pub strict: bool,
    /// A result row every this many steps (`--output-interval` = this times the step).
    pub output_every: u64,
    /// Jacobi steps the FMUs on two threads (`--parallel`).
    pub parallel: bool,
}

impl<'a> Run<'a> {
    /// The CLI's defaults (Jacobi, the default experiment, every output, not strict) into `csv`.
    pub fn to(csv: &'a Path) -> Run<'a> {
        Run {
            csv,
            algorithm: Algorithm::Jacobi,
            stop_time: None,
            step_size: None,
            inputs: None,
            variables: None,
            strict: false,
            output_every: 1,
            parallel: false,
        }
    }
}

/// What a completed run gives besides its CSV.
pub struct Outcome {
    /// The run's summary; its settings are the ones used.
    pub summary: Summary,
    /// Connections resolved into wires.
    pub wires: usize,
}

/// Runs `system` as told, to its stop time: the run must complete, and the systems the tests run
/// have no algebraic loop.
pub fn run(system: &System, how: Run<'_>) -> Outcome {
    let options = LoadOptions {
        strict: how.strict,
        ..LoadOptions::default()
    };
    let fmus = session::load_fmus(system, &options).unwrap_or_else(|e| panic!("{e}"));
    let wiring = session::check(system, &fmus).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        wiring.algebraic_loops.is_empty(),
        "{:?}",
        wiring.algebraic_loops
    );
    let mut settings = session::default_settings(system, &fmus, None, how.stop_time);
    if let Some(h) = how.step_size {
        settings.step_size = h;
    }
    settings.algorithm = how.algorithm;
    settings.output_every = how.output_every;
    settings.parallel = how.parallel;
    let recording = Recording {
        variables: how.variables,
        csv: Some(how.csv),
        inputs: how.inputs,
    };
    let summary = session::execute(system, &fmus, &wiring, settings, &recording, &mut |_| {})
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(summary.end, End::Completed, "{:?}", summary.end);
    Outcome {
        summary,
        wires: wiring.wires.len(),
    }
}

/// One FMU alone, named by its file stem, as `cosim run-single` runs it.
pub fn single(fmu: &Path) -> System {
    let name = fmu.file_stem().unwrap().to_string_lossy().into_owned();
    System::single(fmu.to_path_buf(), &name)
}

/// What `cosim validate` reports about an FMU: its modelDescription.xml problems (none for a valid
/// FMU); an archive or description that cannot be read fails the test.
pub fn problems(fmu: &Path) -> Vec<String> {
    let (_, problems, _unpacked) =
        fmu::inspect(fmu, &Default::default()).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    problems.into_iter().map(|p| p.message).collect()
}
