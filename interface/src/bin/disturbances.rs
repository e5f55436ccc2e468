//! `disturbances`: the input table of the paper's robustness test for one seed, the one
//! implementation (`acts_interface::disturbances`) that `cargo xtask dist` and the sweeps use.
//!
//! ```text
//! disturbances [--seed N] [--only D3,D4] [--element plant] --out F.csv
//! ```
//!
//! Writes `Schedule::paper(M, seed)` (restricted to the named sequences with `--only`, laid out
//! again from t = 0) as `cosim run --input` reads it, and prints the schedule's timing as one line
//! of JSON on stdout: `{"seed":N,"m":M,"stop_time":s,"sequences":[["D3",5.0,20.0],...]}` (times
//! in s). Exit 2 on bad arguments, 1 when the file cannot be written.

use std::process::ExitCode;

use acts_interface::disturbances::{Schedule, SEED};
use acts_interface::M;

const USAGE: &str =
    "usage: disturbances [--seed N] [--only D1,D2,D3,D4] [--element NAME] --out F.csv";

struct Args {
    seed: u64,
    only: Option<Vec<String>>,
    element: String,
    out: String,
}

fn parse(mut args: impl Iterator<Item = String>) -> Result<Args, String> {
    let (mut seed, mut only, mut element, mut out) = (SEED, None, "plant".to_string(), None);
    while let Some(flag) = args.next() {
        let mut value = || args.next().ok_or(format!("{flag} needs a value"));
        match flag.as_str() {
            "--seed" => {
                let text = value()?;
                seed = text
                    .parse()
                    .map_err(|e| format!("--seed {text:?}: {e} (an integer 0..2^64)"))?;
            }
            "--only" => only = Some(value()?.split(',').map(str::to_string).collect()),
            "--element" => element = value()?,
            "--out" => out = Some(value()?),
            _ => return Err(format!("unknown argument {flag:?}")),
        }
    }
    let out = out.ok_or("--out is required")?;
    Ok(Args {
        seed,
        only,
        element,
        out,
    })
}

/// The timing line printed on stdout.
fn timing(seed: u64, schedule: &Schedule) -> serde_json::Value {
    let sequences: Vec<_> = schedule
        .sequences()
        .iter()
        .map(|s| serde_json::json!([s.name, s.start, s.end]))
        .collect();
    serde_json::json!({
        "seed": seed,
        "m": M,
        "stop_time": schedule.stop_time(),
        "sequences": sequences,
    })
}

fn main() -> ExitCode {
    let args = match parse(std::env::args().skip(1)) {
        Ok(a) => a,
        Err(e) => {
            eprintln!("disturbances: {e}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    let full = Schedule::paper(M, args.seed);
    let schedule = match &args.only {
        None => full,
        Some(names) => {
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            match full.only(&names) {
                Ok(s) => s,
                Err(e) => {
                    eprintln!("disturbances: --only: {e}");
                    return ExitCode::from(2);
                }
            }
        }
    };
    if let Err(e) = std::fs::write(&args.out, schedule.input_csv(&args.element)) {
        eprintln!("disturbances: cannot write {}: {e}", args.out);
        return ExitCode::FAILURE;
    }
    println!("{}", timing(args.seed, &schedule));
    ExitCode::SUCCESS
}
