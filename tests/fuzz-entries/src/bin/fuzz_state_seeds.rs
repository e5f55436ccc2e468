//! Writes the seeds of the `fmu_state` fuzz target: `fuzz_state_seeds DIR` writes one file per
//! model and framing (`acts_fuzz_entries::state_seeds`) into DIR.
#![allow(clippy::print_stderr)]

use std::process::ExitCode;

fn main() -> ExitCode {
    let Some(dir) = std::env::args().nth(1) else {
        eprintln!("usage: fuzz_state_seeds DIR");
        return ExitCode::from(2);
    };
    let written = acts_fuzz_entries::state_seeds().and_then(|seeds| {
        std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
        for (name, bytes) in &seeds {
            let path = std::path::Path::new(&dir).join(name);
            std::fs::write(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
        }
        Ok(seeds.len())
    });
    match written {
        Ok(n) => {
            eprintln!("{n} seeds in {dir}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}
