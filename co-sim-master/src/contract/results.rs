//! A contract run: a system run to its stop time with chosen columns recorded, read back.

use crate::input::InputTable;
use crate::master::{Algorithm, End, Recording, Settings};
use crate::system::System;
use crate::{session, LoadOptions};
use std::collections::HashMap;

/// The recorded columns by name, and how the run ended.
pub struct Results {
    pub columns: HashMap<String, Vec<f64>>,
    pub end: End,
}

impl Results {
    pub fn col(&self, name: &str) -> &[f64] {
        self.columns.get(name).map_or(&[][..], Vec::as_slice)
    }
}

/// Runs `system` (Gauss-Seidel, step `h`) to `stop`, recording `variables`.
pub fn run(
    system: &System,
    load: &LoadOptions,
    stop: f64,
    h: f64,
    variables: Vec<String>,
) -> Result<Results, String> {
    let fmus = session::load_fmus(system, load).map_err(|e| e.to_string())?;
    let wiring = session::check(system, &fmus).map_err(|e| e.to_string())?;
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    let csv = dir.path().join("contract.csv");
    let settings = Settings {
        stop_time: stop,
        step_size: h,
        algorithm: Algorithm::GaussSeidel,
        ..Settings::default()
    };
    let recording = Recording {
        variables: Some(variables),
        csv: Some(&csv),
        inputs: None,
    };
    let summary = session::execute(system, &fmus, &wiring, settings, &recording, &mut |_| {})
        .map_err(|e| e.to_string())?;
    // The recorded rows, read by the reader `--input` tables use.
    let table = InputTable::read(&csv).map_err(|e| e.to_string())?;
    let mut columns: HashMap<String, Vec<f64>> =
        table.names.into_iter().zip(table.columns).collect();
    columns.insert("time".into(), table.times);
    Ok(Results {
        columns,
        end: summary.end,
    })
}
