//! Reads the number of quadrotors m for this build from `ACTS_QUADROTORS` (default 8, allowed 6..=16)
//! and writes it as `pub const M: usize` into `$OUT_DIR/quadrotors.rs`.
//!
//! FMI 2.0 has no arrays, so every per-quadrotor signal is its own scalar variable: m must be fixed
//! when an FMU is built. Rebuild with e.g. `ACTS_QUADROTORS=12 cargo build` for another formation size.

use std::env;
use std::fs;
use std::path::PathBuf;
use std::process::ExitCode;

const DEFAULT_M: usize = 8;
const MIN_M: usize = 6;
const MAX_M: usize = 16;

fn main() -> ExitCode {
    println!("cargo:rerun-if-env-changed=ACTS_QUADROTORS");
    println!("cargo:rerun-if-changed=build.rs");
    let m = match env::var("ACTS_QUADROTORS") {
        Err(_) => DEFAULT_M,
        Ok(text) => match text.trim().parse::<usize>() {
            Ok(m) if (MIN_M..=MAX_M).contains(&m) => m,
            _ => {
                eprintln!(
                    "ACTS_QUADROTORS={text:?}: expected an integer in {MIN_M}..={MAX_M} (the number of quadrotors)"
                );
                return ExitCode::FAILURE;
            }
        },
    };
    let Some(out_dir) = env::var_os("OUT_DIR") else {
        eprintln!("OUT_DIR is not set (build.rs must run under cargo)");
        return ExitCode::FAILURE;
    };
    let code = format!(
        "/// Number of quadrotors (and cables) m of this build: `ACTS_QUADROTORS`, default {DEFAULT_M}.\n\
         pub const M: usize = {m};\n\
         /// Smallest m a build accepts.\npub const M_MIN: usize = {MIN_M};\n\
         /// Largest m a build accepts.\npub const M_MAX: usize = {MAX_M};\n"
    );
    if let Err(e) = fs::write(PathBuf::from(out_dir).join("quadrotors.rs"), code) {
        eprintln!("cannot write quadrotors.rs: {e}");
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
