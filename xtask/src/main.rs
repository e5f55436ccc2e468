//! Project tasks, run as `cargo xtask <task>`:
//!
//! - `dist [--out <dir>]`: build every FMU crate (a workspace package with `[package.metadata.fmu]`) in
//!   release mode and write `dist/<modelName>.fmu` (or `<dir>/...`), with the modelDescription.xml the
//!   built library serves itself.
//! - `test [--fast]`: the one command that runs every test on a fresh machine (Python venv with pinned
//!   fmpy/libcosimpy/pythonfmu, dist, third-party FMUs, `cargo test --workspace`, pytest).
//! - `wheel [--install]`: the Python package of the master (`co-sim-python/`) as a manylinux2014 wheel
//!   in `target/wheels/`; `--install` installs it into `target/py-venv`.
//! - `demo`: dist, then simulate every FMU for 10 s with fmpy and libcosimpy into `results/`.
//! - `replay RESULT.csv [--world W.json] [--out X.html]`: the 3D replay page of a run (`demo` writes
//!   `results/<run>.html` for each of its runs).
//! - `bench`: issue 11's loop-speed benchmark (cosim, libcosim, fmpy side by side; m = 6, 8, 12, 16)
//!   into `results/bench.json` and the README's "Loop speed" blocks; `bench --only scaling` the
//!   growth table alone (results/bench-scaling.json). Not part of `test`.
//! - `montecarlo`: the paper's Monte Carlo of D3/D4 over 200 seeds, a sweep on Dask (`sweeps/`), into
//!   `results/montecarlo-d3d4/`. Not part of `demo` or `test`.
//! - `memcheck`: the closed loop and every FMU's 1000 instantiate/free cycles, two threads and
//!   misplaced states under valgrind's memcheck (0 errors, 0 bytes definitely lost) into
//!   `results/memcheck.txt`. Not part of `test`. `memcheck NAME...`: the FMU cases of those
//!   FMUs of dist/ only.
//! - `describe <library>`: print the modelDescription.xml a built FMU library serves (to diff an
//!   FMU's interface before and after a change without packaging everything).

mod archive;
mod bench;
mod browser_test;
mod closed_loop;
mod composed_loop;
mod demo;
mod describe;
mod dist;
mod disturbance_run;
mod docs_html;
mod files;
mod loop_plot;
mod loop_summary;
mod memcheck;
mod montecarlo;
mod packaged_at;
mod paper_figures;
mod person_loop;
mod portable;
mod process;
mod python;
mod replay;
mod replay_bundle;
mod roundtrip;
mod shared_figures;
mod test_all;
mod wheel;
mod workspace;

use std::process::ExitCode;

/// Every task fails with a message for the user; the error type only has to print.
pub type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

const USAGE: &str =
    "usage: cargo xtask <dist [--out <dir>] | test [--fast] | demo | replay RESULT.csv [--world W.json] [--out X.html] | bench [--only scaling [--m 12,16]] | montecarlo | memcheck [FMU...] | wheel [--install] | describe <library.so>>";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let outcome = match args.as_slice() {
        ["dist"] => workspace::Workspace::load().and_then(|ws| dist::dist(&ws).map(drop)),
        ["dist", "--out", dir] => workspace::Workspace::load()
            .and_then(|ws| dist::dist(&ws.with_dist_dir(dir.into())).map(drop)),
        ["test"] => test_all::test_all(false),
        ["test", "--fast"] => test_all::test_all(true),
        ["demo"] => demo::demo(),
        ["wheel"] => wheel::wheel(false),
        ["wheel", "--install"] => wheel::wheel(true),
        ["bench", rest @ ..] => bench::Part::parse(rest).and_then(bench::bench),
        ["replay", rest @ ..] => replay::cli(rest),
        ["montecarlo"] => montecarlo::montecarlo(),
        ["memcheck", only @ ..] => memcheck::memcheck(only),
        ["describe", library] => describe::model_description_xml(std::path::Path::new(library))
            .map(|xml| print!("{xml}")),
        ["-h" | "--help" | "help"] => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(USAGE.into()),
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}
