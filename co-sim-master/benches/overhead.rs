//! The master's own cost, measured (not a timed test):
//!
//! 1. `overhead/<algorithm>/<n> FMUs`: one macro step of a chain of n no-op C FMUs (csrc/test_fmu.c,
//!    mode 0: y = u), i.e. per FMU one fmi2SetReal, one fmi2DoStep and one fmi2GetReal plus the master's
//!    bookkeeping. Criterion's throughput is FMU-steps per second; 1 / throughput is the overhead per
//!    FMU per step (target: < 1 us).
//! 2. A whole run against fmpy driving the same FMU in its own process (time measured inside Python
//!    around `simulate_fmu`, so interpreter start-up is excluded): the no-op C FMU always, and every FMU
//!    in `ACTS_DIST` when that is set. Needs `ACTS_PYTHON`; skipped with a message otherwise.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

#[path = "../tests/common/mod.rs"]
mod common;

use co_sim_master::master::{Algorithm, Recording, Run, Settings};
use co_sim_master::session;
use co_sim_master::system::{Component, Connection, Origin, System};
use co_sim_master::{Fmu, LoadOptions};
use criterion::{criterion_group, BenchmarkId, Criterion, Throughput};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

const H: f64 = 1e-3;

/// A chain c0.y -> c1.u -> ... of `n` no-op FMUs.
fn chain(fmu: &Path, n: usize) -> System {
    let components = (0..n)
        .map(|i| Component {
            name: format!("c{i}"),
            source: fmu.to_path_buf(),
            step_multiple: 1,
            connectors: Vec::new(),
            origin: Origin::default(),
        })
        .collect();
    let connections = (1..n)
        .map(|i| Connection {
            start_element: format!("c{}", i - 1),
            start_connector: "y".into(),
            end_element: format!("c{i}"),
            end_connector: "u".into(),
            transformation: None,
            suppress_unit_conversion: false,
            origin: Origin::default(),
        })
        .collect();
    System {
        name: "chain".into(),
        components,
        connections,
        ..System::default()
    }
}

/// Wall time of `steps` macro steps (build and instantiation excluded).
fn time_run(
    system: &System,
    fmus: &[Fmu],
    algorithm: Algorithm,
    parallel: bool,
    steps: u64,
) -> Duration {
    let wiring = session::check(system, fmus).unwrap();
    let settings = Settings {
        stop_time: steps as f64 * H,
        step_size: H,
        algorithm,
        parallel,
        max_retries: 0,
        ..Settings::default()
    };
    let recording = Recording {
        variables: Some(Vec::new()),
        ..Recording::default()
    };
    let mut run = Run::build(system, fmus, &wiring, settings, &recording).unwrap();
    let started = Instant::now();
    let summary = run.execute(&wiring.starts, &mut |_| {});
    let elapsed = started.elapsed();
    assert!(summary.end.is_success(), "{:?}", summary.end);
    elapsed
}

fn overhead(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let fmu = common::c_fmu(
        dir.path(),
        "NoOp",
        &common::CFmu {
            can_get_and_set_state: false,
            ..Default::default()
        },
    );
    let mut group = c.benchmark_group("overhead");
    for n in [1usize, 4, 16] {
        let system = chain(&fmu, n);
        let fmus = session::load_fmus(&system, &LoadOptions::default()).unwrap();
        group.throughput(Throughput::Elements(n as u64));
        let variants = [
            ("jacobi", Algorithm::Jacobi, false),
            ("gauss-seidel", Algorithm::GaussSeidel, false),
            ("jacobi-parallel", Algorithm::Jacobi, true),
        ];
        for (name, algorithm, parallel) in variants {
            if parallel && n == 1 {
                continue;
            }
            group.bench_with_input(BenchmarkId::new(name, format!("{n} FMUs")), &n, |b, _| {
                b.iter_custom(|iters| time_run(&system, &fmus, algorithm, parallel, iters.max(1)))
            });
        }
    }
    group.finish();
}

/// fmpy's time for the same run, measured inside Python.
fn fmpy_seconds(fmu: &Path, stop: f64, step: f64) -> Option<f64> {
    let python = std::env::var_os("ACTS_PYTHON")?;
    let script = format!(
        "import time, fmpy\nt = time.perf_counter()\nfmpy.simulate_fmu({:?}, stop_time={stop}, output_interval={step})\nprint(time.perf_counter() - t)",
        fmu.display().to_string()
    );
    let out = std::process::Command::new(python)
        .args(["-c", &script])
        .output()
        .ok()?;
    if !out.status.success() {
        eprintln!(
            "fmpy failed on {}: {}",
            fmu.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        return None;
    }
    String::from_utf8_lossy(&out.stdout).trim().parse().ok()
}

/// Our whole run of one FMU (all outputs recorded in memory, as fmpy does).
fn cosim_seconds(fmu: &Path, stop: f64, step: f64) -> f64 {
    let name = fmu.file_stem().unwrap().to_string_lossy().into_owned();
    let system = System::single(fmu.to_path_buf(), &name);
    let started = Instant::now();
    let fmus = session::load_fmus(&system, &LoadOptions::default()).unwrap();
    let wiring = session::check(&system, &fmus).unwrap();
    let settings = Settings {
        stop_time: stop,
        step_size: step,
        max_retries: 0,
        ..Settings::default()
    };
    let summary = session::execute(
        &system,
        &fmus,
        &wiring,
        settings,
        &Recording::default(),
        &mut |_| {},
    )
    .unwrap();
    assert!(summary.end.is_success(), "{:?}", summary.end);
    started.elapsed().as_secs_f64()
}

fn versus_fmpy() {
    if std::env::var_os("ACTS_PYTHON").is_none() {
        eprintln!("versus fmpy: skipped, ACTS_PYTHON not set (run `cargo xtask test`, or set it to the venv's python)");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let mut fmus: Vec<PathBuf> = vec![common::c_fmu(dir.path(), "NoOp", &common::CFmu::default())];
    if let Some(dist) = std::env::var_os("ACTS_DIST") {
        let mut ours: Vec<PathBuf> = std::fs::read_dir(dist)
            .unwrap()
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
            .collect();
        ours.sort();
        fmus.extend(ours);
    } else {
        eprintln!("versus fmpy: ACTS_DIST not set, only the no-op C FMU is compared");
    }
    let (stop, step) = (10.0, 1e-3);
    println!("\nwhole run, {stop} s at h = {step} s (10000 steps), all outputs recorded:");
    println!(
        "{:<28} {:>12} {:>12} {:>8}",
        "FMU", "cosim [s]", "fmpy [s]", "ratio"
    );
    for fmu in fmus {
        let ours = cosim_seconds(&fmu, stop, step);
        let name = fmu.file_name().unwrap().to_string_lossy().into_owned();
        match fmpy_seconds(&fmu, stop, step) {
            Some(theirs) => println!(
                "{name:<28} {ours:>12.4} {theirs:>12.4} {:>7.1}x",
                theirs / ours
            ),
            None => println!("{name:<28} {ours:>12.4} {:>12} {:>8}", "-", "-"),
        }
    }
}

/// Does `--parallel` pay? Two instances of every FMU in ACTS_DIST, unconnected, 1 s at 1 ms.
fn parallel_pays() {
    let Some(dist) = std::env::var_os("ACTS_DIST") else {
        return;
    };
    let mut ours: Vec<PathBuf> = std::fs::read_dir(dist)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    ours.sort();
    println!("\n--parallel, two instances, 1000 steps:");
    println!(
        "{:<28} {:>14} {:>14}",
        "FMU", "sequential [s]", "parallel [s]"
    );
    for fmu in ours {
        let mut system = chain(&fmu, 2);
        system.connections.clear();
        let fmus = session::load_fmus(&system, &LoadOptions::default()).unwrap();
        let seq = time_run(&system, &fmus, Algorithm::Jacobi, false, 1000).as_secs_f64();
        let par = time_run(&system, &fmus, Algorithm::Jacobi, true, 1000).as_secs_f64();
        let name = fmu.file_name().unwrap().to_string_lossy().into_owned();
        println!("{name:<28} {seq:>14.4} {par:>14.4}");
    }
}

criterion_group!(benches, overhead);

fn main() {
    benches();
    versus_fmpy();
    parallel_pays();
    Criterion::default().configure_from_args().final_summary();
}
