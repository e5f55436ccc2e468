//! `cosim`: run FMI 2.0 Co-Simulation FMUs, alone or wired by an SSP 1.0 system.

use clap::{Args, Parser, Subcommand};
use co_sim_master::fmu::{self, LoadOptions};
use co_sim_master::master::{Algorithm, End, Recording, Settings, Summary};
use co_sim_master::session;
use co_sim_master::system::{Origin, StartValue, System};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const EXIT_CODES: &str = "Exit codes:
  0  success (also when an FMU ends the run with fmi2Discard + fmi2Terminated, as fmpy does)
  1  I/O or other error (e.g. the result file cannot be written)
  2  command-line usage error
  3  FMU refused: unsafe or malformed archive, invalid modelDescription.xml (with --strict, or any
     problem for `validate`), missing binary or FMI functions
  4  system description refused: SSP parse error, connection/parameter problems, connected
     components given different values of a shared parameter, bad --set or --input
  5  run stopped on fmi2Discard (no FMU-state support for a rollback, or retries exhausted)
  6  an FMU returned fmi2Error or fmi2Fatal (or failed to instantiate)
  7  check-plant: the FMU breaks the plant contract (each violation is printed)
130  run, run-single: interrupted by SIGINT (Ctrl-C): stopped at the next step boundary, FMUs
     terminated and freed, every row on disk, the summary written (end kind \"interrupted\");
     a second Ctrl-C kills at once
143  the same for SIGTERM
compare: 0 every signal inside its tube, 1 some signal outside it (or missing), 4 a file unreadable.
Rows computed before a failure are always in the result file (a full disk or a file-size limit:
exit 1 naming the file, the rows that fit kept whole).";

#[derive(Parser)]
#[command(name = "cosim", version, about = "FMI 2.0 co-simulation master", after_help = EXIT_CODES)]
struct Cli {
    /// More log output (-v: debug, -vv: trace).
    #[arg(short, long, action = clap::ArgAction::Count, global = true)]
    verbose: u8,
    /// Only errors.
    #[arg(short, long, global = true)]
    quiet: bool,
    /// Load this shared library with global symbols first (e.g. libpython for pythonfmu FMUs).
    #[arg(long, global = true, value_name = "LIB")]
    preload: Vec<PathBuf>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run an SSP system (.ssd, or a zipped .ssp).
    Run {
        system: PathBuf,
        #[command(flatten)]
        run: RunArgs,
    },
    /// Run one FMU (the `fmpy simulate` equivalent).
    RunSingle {
        fmu: PathBuf,
        #[command(flatten)]
        run: RunArgs,
    },
    /// Print an FMU's description.
    Info { fmu: PathBuf },
    /// Validate an FMU; exit code 3 if there are problems.
    Validate { fmu: PathBuf },
    /// Check a plant FMU against the plant contract of docs/interface.md (names, causalities,
    /// types, units, ModelStructure, the state after initialization, a hover with our controller);
    /// exit code 7 if it breaks it.
    CheckPlant {
        plant: PathBuf,
        /// SharedController.fmu for the hover run (default: SharedController.fmu beside the plant,
        /// else dist/SharedController.fmu; without one the hover is skipped and said so).
        #[arg(long)]
        controller: Option<PathBuf>,
        /// The world both FMUs are given (the `world` parameter).
        #[arg(long, default_value = "default.json")]
        world: String,
        /// Length of the hover run (s).
        #[arg(long, default_value_t = 2.0)]
        hover_seconds: f64,
    },
    /// Compare a result CSV with a reference CSV within a tube (csv-compare / FMI Cross-Check
    /// manner): exit 0 if every reference signal stays inside its tube, 1 if not.
    Compare {
        result: PathBuf,
        reference: PathBuf,
        /// Absolute tolerance (signal units): the tube is at least this wide on each side.
        #[arg(long, default_value_t = 1e-6)]
        abs_tol: f64,
        /// Relative tolerance: the tube is at least this fraction of the reference signal's range.
        #[arg(long, default_value_t = 1e-3)]
        rel_tol: f64,
        /// Time tolerance (s): how far the reference may shift in time (steps, events).
        #[arg(long, default_value_t = 0.0)]
        time_tol: f64,
        /// Comma-separated signals to compare (default: every column of the reference).
        #[arg(long, value_delimiter = ',')]
        signals: Option<Vec<String>>,
        /// Write the comparison as JUnit XML here (one test case per signal).
        #[arg(long)]
        junit: Option<PathBuf>,
    },
}

#[derive(Args)]
struct RunArgs {
    /// Start time (s); negative times are legal in FMI.
    #[arg(long, allow_negative_numbers = true)]
    start_time: Option<f64>,
    /// Stop time (s).
    #[arg(long, allow_negative_numbers = true)]
    stop_time: Option<f64>,
    /// Base communication step (s).
    #[arg(long, allow_negative_numbers = true)]
    step: Option<f64>,
    #[arg(long, value_enum, default_value = "jacobi")]
    algorithm: AlgorithmArg,
    /// Result CSV (FMI Cross-Check convention).
    #[arg(long, short)]
    output: Option<PathBuf>,
    /// Seconds between result rows (a multiple of the step; default: every step).
    #[arg(long)]
    output_interval: Option<f64>,
    /// Comma-separated variables to record (default: all outputs).
    #[arg(long, value_delimiter = ',')]
    output_variables: Option<Vec<String>>,
    /// Start value: `var=value` (run-single), `element.var=value` (run; nested components by their
    /// dotted path), `connector=value` for an input or parameter connector of the root system, or
    /// `Sub.connector=value` for a nested system's parameter connector. Wins over the SSD's values;
    /// the last one given wins. Repeatable.
    #[arg(long = "set", value_name = "VAR=VALUE")]
    set: Vec<String>,
    /// Input signals CSV: time first, one column per input.
    #[arg(long)]
    input: Option<PathBuf>,
    /// Write the JSON run summary here.
    #[arg(long)]
    summary: Option<PathBuf>,
    /// Make modelDescription.xml problems fatal.
    #[arg(long)]
    strict: bool,
    /// Step FMUs on threads (Jacobi only).
    #[arg(long)]
    parallel: bool,
    /// Opt-in rollback: step halvings tried after fmi2Discard, every FMU's state saved before each
    /// step (needs FMU-state support in every FMU; 0, the default: stop at the last good point).
    #[arg(long, default_value_t = 0)]
    max_retries: u32,
    /// Relative tolerance passed to fmi2SetupExperiment.
    #[arg(long)]
    tolerance: Option<f64>,
    /// Turn the FMUs' debug logging on (fmi2Instantiate loggingOn).
    #[arg(long)]
    fmu_logging: bool,
    /// Pace the loop to the wall clock (one simulated second a second); overruns go to the
    /// summary, a warning to stderr when the loop falls more than a step behind.
    #[arg(long)]
    real_time: bool,
    /// Pace the loop at this many simulated seconds per wall second (implies --real-time).
    #[arg(long, value_name = "X")]
    real_time_factor: Option<f64>,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum AlgorithmArg {
    Jacobi,
    GaussSeidel,
}

/// A failure with the exit code it maps to.
struct Failure(u8, String);

fn main() -> ExitCode {
    // `cosim info x.fmu | head` must end quietly when the pipe closes, like other Unix tools,
    // instead of panicking in println!.
    // SAFETY: restoring the default disposition of SIGPIPE before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::parse();
    init_log(match (cli.quiet, cli.verbose) {
        (true, _) => log::LevelFilter::Error,
        (false, 0) => log::LevelFilter::Info,
        (false, 1) => log::LevelFilter::Debug,
        (false, _) => log::LevelFilter::Trace,
    });
    for lib in &cli.preload {
        if let Err(e) = co_sim_master::fmi2::preload_global(lib) {
            eprintln!("error: {e}");
            return ExitCode::from(1);
        }
    }
    if matches!(cli.command, Command::Run { .. } | Command::RunSingle { .. }) {
        if let Err(e) = co_sim_master::interrupt::install() {
            log::warn!("no SIGINT/SIGTERM handler ({e}): Ctrl-C kills the run outright");
        }
    }
    let result = match &cli.command {
        Command::Info { fmu } => info(fmu),
        Command::Validate { fmu } => validate(fmu),
        Command::Compare {
            result,
            reference,
            abs_tol,
            rel_tol,
            time_tol,
            signals,
            junit,
        } => compare(
            result,
            reference,
            &co_sim_master::compare::Tolerance {
                abs: *abs_tol,
                rel: *rel_tol,
                time: *time_tol,
            },
            signals.as_deref(),
            junit.as_deref(),
        ),
        Command::CheckPlant {
            plant,
            controller,
            world,
            hover_seconds,
        } => check_plant(plant, controller.as_deref(), world, *hover_seconds),
        Command::RunSingle { fmu, run } => run_single(fmu, run, cli.quiet),
        Command::Run { system, run } => run_system(system, run, cli.quiet),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(code, message)) => {
            eprintln!("error: {message}");
            ExitCode::from(code)
        }
    }
}

fn info(path: &Path) -> Result<(), Failure> {
    let (md, problems, _dir) =
        fmu::inspect(path, &Default::default()).map_err(|e| Failure(3, e.to_string()))?;
    println!("Model name:        {}", md.model_name);
    println!("FMI version:       {}", md.fmi_version);
    println!("GUID:              {}", md.guid);
    println!(
        "Generation tool:   {}",
        md.generation_tool.as_deref().unwrap_or("-")
    );
    if let Some(cs) = &md.co_simulation {
        let flag = |b: Option<bool>| if b.unwrap_or(false) { "yes" } else { "no" };
        println!(
            "Co-Simulation:     modelIdentifier {}",
            cs.common.model_identifier
        );
        println!(
            "  variable step:   {}",
            flag(cs.can_handle_variable_communication_step_size)
        );
        println!(
            "  get/set state:   {}",
            flag(cs.common.can_get_and_set_fmu_state)
        );
        println!(
            "  once per process:{}",
            flag(cs.common.can_be_instantiated_only_once_per_process)
        );
    } else {
        println!("Co-Simulation:     no");
    }
    if let Some(de) = &md.default_experiment {
        println!(
            "Default experiment: start {:?} stop {:?} step {:?} tolerance {:?}",
            de.start_time, de.stop_time, de.step_size, de.tolerance
        );
    }
    println!(
        "\n{:<32} {:<8} {:<20} {:<12} {:<12} Start",
        "Variable", "VR", "Causality", "Variability", "Type"
    );
    for v in &md.model_variables {
        println!(
            "{:<32} {:<8} {:<20} {:<12} {:<12} {}",
            v.name,
            v.value_reference,
            format!("{:?}", v.causality()),
            format!("{:?}", v.variability()),
            format!("{:?}", v.kind.base_type()),
            start_text(&v.kind)
        );
    }
    println!("\n{} validation problem(s)", problems.len());
    Ok(())
}

fn start_text(kind: &model_description::VariableKind) -> String {
    use model_description::VariableKind as K;
    match kind {
        K::Real { start, .. } => start.map(|s| s.to_string()),
        K::Integer { start, .. } | K::Enumeration { start, .. } => start.map(|s| s.to_string()),
        K::Boolean { start, .. } => start.map(|s| s.to_string()),
        K::String { start, .. } => start.clone(),
    }
    .unwrap_or_default()
}

fn validate(path: &Path) -> Result<(), Failure> {
    let (_, problems, _dir) =
        fmu::inspect(path, &Default::default()).map_err(|e| Failure(3, e.to_string()))?;
    if problems.is_empty() {
        println!("{}: no problems found", path.display());
        return Ok(());
    }
    for p in &problems {
        println!("{}", p.message);
    }
    Err(Failure(
        3,
        format!("{}: {} problem(s)", path.display(), problems.len()),
    ))
}

fn compare(
    result: &Path,
    reference: &Path,
    tol: &co_sim_master::compare::Tolerance,
    signals: Option<&[String]>,
    junit: Option<&Path>,
) -> Result<(), Failure> {
    let reports = co_sim_master::compare::compare_files(result, reference, tol, signals)
        .map_err(|e| Failure(4, e.to_string()))?;
    for r in &reports {
        println!("{r}");
    }
    if let Some(path) = junit {
        let xml = co_sim_master::compare::junit::junit(&result.display().to_string(), &reports);
        std::fs::write(path, xml).map_err(|e| Failure(4, format!("{}: {e}", path.display())))?;
    }
    let failed = reports.iter().filter(|r| !r.passed()).count();
    if failed == 0 {
        println!("{} signal(s) inside their tubes", reports.len());
        Ok(())
    } else {
        Err(Failure(
            1,
            format!(
                "{failed} of {} signal(s) outside their tubes",
                reports.len()
            ),
        ))
    }
}

fn check_plant(
    plant: &Path,
    controller: Option<&Path>,
    world: &str,
    hover_seconds: f64,
) -> Result<(), Failure> {
    let beside = plant.with_file_name("SharedController.fmu");
    let dist = Path::new("dist").join("SharedController.fmu");
    let controller = controller
        .map(Path::to_path_buf)
        .or_else(|| [beside, dist].into_iter().find(|p| p.is_file()));
    let check = co_sim_master::contract::PlantCheck {
        plant,
        controller: controller.as_deref(),
        world,
        hover_seconds,
        load: LoadOptions::default(),
    };
    let report =
        co_sim_master::contract::check_plant(&check).map_err(|e| Failure(3, e.to_string()))?;
    for c in &report.checked {
        println!("checked: {c}");
    }
    for v in &report.violations {
        println!("violation: {v}");
    }
    if report.violations.is_empty() {
        println!("{}: keeps the plant contract", plant.display());
        Ok(())
    } else {
        Err(Failure(
            7,
            format!(
                "{}: {} violation(s) of the plant contract",
                plant.display(),
                report.violations.len()
            ),
        ))
    }
}

fn run_single(path: &Path, args: &RunArgs, quiet: bool) -> Result<(), Failure> {
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "fmu".into());
    let mut system = System::single(path.to_path_buf(), &name);
    for s in &args.set {
        let (var, value) = s
            .split_once('=')
            .ok_or_else(|| Failure(4, format!("--set {s:?}: expected VAR=VALUE")))?;
        system.start_values.push(StartValue {
            element: name.clone(),
            variable: var.to_owned(),
            value: value.to_owned(),
            origin: Origin::default(),
        });
    }
    simulate(&system, args, quiet)
}

fn run_system(path: &Path, args: &RunArgs, quiet: bool) -> Result<(), Failure> {
    let (mut system, _unpacked) =
        co_sim_master::ssp::read_system(path).map_err(|e| Failure(4, e.to_string()))?;
    for s in &args.set {
        let (target, value) = s
            .split_once('=')
            .ok_or_else(|| Failure(4, format!("--set {s:?}: expected ELEMENT.VAR=VALUE")))?;
        // No dot: a connector of the root system.
        let (element, var) = target.split_once('.').unwrap_or(("", target));
        system.start_values.push(StartValue {
            element: element.to_owned(),
            variable: var.to_owned(),
            value: value.to_owned(),
            origin: Origin::default(),
        });
    }
    simulate(&system, args, quiet)
}

fn settings(
    system: &System,
    fmus: &[co_sim_master::Fmu],
    args: &RunArgs,
) -> Result<Settings, Failure> {
    let mut s = session::default_settings(system, fmus, args.start_time, args.stop_time);
    if let Some(h) = args.step {
        s.step_size = h;
    }
    s.real_time = args.real_time_factor.or(args.real_time.then_some(1.0));
    // The master's rules (Settings::check, again at Run::build): refused before any FMU runs.
    if let Some(warning) = s.check().map_err(|e| Failure(2, e))? {
        log::warn!("{warning}");
    }
    s.algorithm = match args.algorithm {
        AlgorithmArg::GaussSeidel => Algorithm::GaussSeidel,
        AlgorithmArg::Jacobi => Algorithm::Jacobi,
    };
    if let Some(dt) = args.output_interval {
        let every = (dt / s.step_size).round();
        if every < 1.0 || ((every * s.step_size) - dt).abs() > 1e-9 * dt.abs().max(1.0) {
            log::warn!(
                "output interval {dt} is not a multiple of the step {}: using {}",
                s.step_size,
                every.max(1.0) * s.step_size
            );
        }
        s.output_every = every.max(1.0) as u64;
    }
    s.max_retries = args.max_retries;
    s.parallel = args.parallel;
    s.tolerance = args.tolerance.or(s.tolerance);
    s.fmu_logging = args.fmu_logging;
    Ok(s)
}

fn simulate(system: &System, args: &RunArgs, quiet: bool) -> Result<(), Failure> {
    let options = LoadOptions {
        strict: args.strict,
        ..Default::default()
    };
    let fmus = session::load_fmus(system, &options).map_err(|e| Failure(3, e.to_string()))?;
    let wiring = session::check(system, &fmus).map_err(|e| Failure(4, e.to_string()))?;
    let settings = settings(system, &fmus, args)?;
    let table = match &args.input {
        Some(p) => {
            Some(co_sim_master::input::InputTable::read(p).map_err(|e| Failure(4, e.to_string()))?)
        }
        None => None,
    };
    let recording = Recording {
        variables: args.output_variables.clone(),
        csv: args.output.as_deref(),
        inputs: table.as_ref(),
    };
    let bar = progress_bar(&settings, quiet);
    let mut tick = |t: f64| {
        if let Some(b) = &bar {
            b.set_position(((t - settings.start_time) * 1000.0) as u64);
        }
    };
    let summary = session::execute(
        system,
        &fmus,
        &wiring,
        settings.clone(),
        &recording,
        &mut tick,
    )
    .map_err(|e| {
        let f = e.failure();
        Failure(f.code, f.message)
    })?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    report(&summary, args.summary.as_deref())
}

fn progress_bar(s: &Settings, quiet: bool) -> Option<indicatif::ProgressBar> {
    if quiet || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(((s.stop_time - s.start_time) * 1000.0) as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{bar:40} {percent:>3}% {elapsed_precise} ETA {eta}",
    ) {
        bar.set_style(style);
    }
    Some(bar)
}

fn report(summary: &Summary, path: Option<&Path>) -> Result<(), Failure> {
    if let Some(p) = path {
        let json = serde_json::to_string_pretty(summary).map_err(|e| Failure(1, e.to_string()))?;
        std::fs::write(p, json).map_err(|e| Failure(1, format!("{}: {e}", p.display())))?;
    }
    if let Some(rt) = summary.real_time.as_ref().filter(|rt| rt.overruns > 0) {
        log::warn!(
            "real time: {} of {} steps ended after their wall-clock deadline, at most {:.1} ms late",
            rt.overruns,
            summary.steps,
            rt.max_lag_seconds * 1e3
        );
    }
    log::info!(
        "{} steps to t = {} in {:.3} s wall ({:.1}x real time), {} rows",
        summary.steps,
        summary.final_time,
        summary.wall_seconds,
        summary.real_time_factor,
        summary.rows
    );
    if let End::TerminatedByModel { instance, time } = &summary.end {
        log::info!("{instance} ended the simulation at t = {time} (fmi2Terminated)");
    }
    co_sim_master::master::exit::outcome(&summary.end).map_err(|f| match &summary.end {
        End::Interrupted { .. } => Failure(
            f.code,
            format!("{}, {} rows written", f.message, summary.rows),
        ),
        _ => Failure(f.code, f.message),
    })
}

/// A minimal stderr logger for the `log` facade.
struct StderrLog(log::LevelFilter);

impl log::Log for StderrLog {
    fn enabled(&self, m: &log::Metadata<'_>) -> bool {
        m.level() <= self.0
    }
    fn log(&self, r: &log::Record<'_>) {
        if self.enabled(r.metadata()) {
            eprintln!("{}: {}", r.level().as_str().to_lowercase(), r.args());
        }
    }
    fn flush(&self) {}
}

fn init_log(level: log::LevelFilter) {
    let logger: &'static StderrLog = Box::leak(Box::new(StderrLog(level)));
    if log::set_logger(logger).is_ok() {
        log::set_max_level(level);
    }
}
