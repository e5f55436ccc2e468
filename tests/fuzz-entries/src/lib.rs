//! The entry points of the fuzz targets in `fuzz/fuzz_targets/`: each takes the fuzzer's bytes,
//! feeds them to one reader of the project and returns `Err` only when a property that must hold
//! for any input broke (a panic is a failure by itself). Refusing the input is the expected answer
//! to most of them. `tests/corpus.rs` replays every committed corpus file through the same
//! functions on stable, so a regression fails `cargo test`.

mod archive;
mod fmu_state;
mod readers;

pub use archive::archive;
pub use fmu_state::{fmu_state, state_seeds, MODELS};
pub use readers::{input_csv, model_description, ssp};

/// The fuzz targets, as named in `fuzz/Cargo.toml` and `fuzz/corpus/<target>/`.
pub const TARGETS: &[&str] = &[
    "model_description",
    "ssp",
    "input_csv",
    "archive",
    "fmu_state",
];

/// Runs target `name` on `data` (`Err` also for an unknown name).
pub fn run(name: &str, data: &[u8]) -> Result<(), String> {
    match name {
        "model_description" => {
            model_description(data);
            Ok(())
        }
        "ssp" => {
            ssp(data);
            Ok(())
        }
        "input_csv" => input_csv(data),
        "archive" => archive(data),
        "fmu_state" => fmu_state(data),
        _ => Err(format!("no fuzz target {name:?}")),
    }
}
