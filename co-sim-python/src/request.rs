//! A call's keyword arguments as what the master takes: the system (with the start values the way
//! `cosim --set` gives them), the settings (as `cosim run` picks them) and the input table.

use co_sim_master::archive::Unpacked;
use co_sim_master::fmu::Fmu;
use co_sim_master::input::InputTable;
use co_sim_master::master::exit::Failure;
use co_sim_master::master::{Algorithm, Settings};
use co_sim_master::session;
use co_sim_master::system::{Origin, StartValue, System};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};
use std::path::PathBuf;

/// What runs: an SSP system or one FMU (`cosim run` / `cosim run-single`).
pub enum Source {
    System(PathBuf),
    Fmu(PathBuf),
}

/// One simulation as asked from Python; owns everything, so the run needs no Python object.
pub struct Request {
    pub source: Source,
    /// Times in s; `None`: the DefaultExperiment, as fmpy picks them.
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
    pub algorithm: Algorithm,
    /// Seconds between result rows, rounded to a multiple of the step.
    pub output_interval: Option<f64>,
    /// (name, value as text) in the order given; the master parses the text by the variable's type.
    pub start_values: Vec<(String, String)>,
    pub input: Option<InputTable>,
    /// Variables to record; `None`: every output (fmpy's default).
    pub output: Option<Vec<String>>,
    pub max_retries: u32,
    pub parallel: bool,
}

pub fn algorithm(name: &str) -> PyResult<Algorithm> {
    match name {
        "jacobi" => Ok(Algorithm::Jacobi),
        "gauss-seidel" | "gauss_seidel" => Ok(Algorithm::GaussSeidel),
        other => Err(PyValueError::new_err(format!(
            "algorithm {other:?}: expected 'jacobi' or 'gauss-seidel'"
        ))),
    }
}

/// `{name: value}` with bool, int, float or str values, each as the text `--set` would take.
pub fn start_values(dict: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, String)>> {
    let Some(dict) = dict else {
        return Ok(Vec::new());
    };
    let mut out = Vec::with_capacity(dict.len());
    for (key, value) in dict.iter() {
        let name: String = key.extract()?;
        // bool before int: Python's True is an int too.
        let text = if value.is_instance_of::<PyBool>() {
            value.extract::<bool>()?.to_string()
        } else if value.is_instance_of::<PyInt>() {
            value.extract::<i64>()?.to_string()
        } else if value.is_instance_of::<PyFloat>() {
            // Shortest round-trip form: the master reads back the same double.
            format!("{:?}", value.extract::<f64>()?)
        } else if value.is_instance_of::<PyString>() {
            value.extract::<String>()?
        } else {
            return Err(PyTypeError::new_err(format!(
                "start value of {name:?}: expected bool, int, float or str, got {}",
                value.get_type().name()?
            )));
        };
        out.push((name, text));
    }
    Ok(out)
}

/// An fmpy input: a numpy structured array, field `time` first (s), one field per input variable.
pub fn input_table(array: &Bound<'_, PyAny>) -> PyResult<InputTable> {
    let names: Vec<String> = array
        .getattr("dtype")?
        .getattr("names")?
        .extract()
        .map_err(|_| PyTypeError::new_err("input must be a numpy structured array"))?;
    let column = |name: &str| -> PyResult<Vec<f64>> {
        array
            .get_item(name)?
            .call_method1("astype", ("float64",))?
            .call_method0("tolist")?
            .extract()
    };
    match names.split_first() {
        Some((first, inputs)) if first == "time" => Ok(InputTable {
            times: column(first)?,
            columns: inputs.iter().map(|n| column(n)).collect::<PyResult<_>>()?,
            names: inputs.to_vec(),
        }),
        _ => Err(PyValueError::new_err(
            "input: the first field of the structured array must be 'time'",
        )),
    }
}

impl Request {
    /// The system to run, its start values added as `cosim --set` adds them (the last one wins), and
    /// the unpacked archive of a zipped .ssp (kept while the run lasts).
    pub fn system(&self) -> Result<(System, Option<Unpacked>), Failure> {
        let (mut system, unpacked, single) = match &self.source {
            Source::System(path) => {
                let (system, unpacked) = co_sim_master::ssp::read_system(path)
                    .map_err(|e| Failure::new(4, e.to_string()))?;
                (system, unpacked, None)
            }
            Source::Fmu(path) => {
                let name = path
                    .file_stem()
                    .map_or_else(|| "fmu".into(), |s| s.to_string_lossy().into_owned());
                (System::single(path.clone(), &name), None, Some(name))
            }
        };
        for (target, value) in &self.start_values {
            let (element, variable) = match &single {
                Some(name) => (name.as_str(), target.as_str()),
                // No dot: a connector of the root system.
                None => target.split_once('.').unwrap_or(("", target)),
            };
            system.start_values.push(StartValue {
                element: element.to_owned(),
                variable: variable.to_owned(),
                value: value.clone(),
                origin: Origin::default(),
            });
        }
        Ok((system, unpacked))
    }

    /// The settings `cosim run` would pick for the same arguments; an impossible experiment is a
    /// usage error (exit code 2), as on the command line.
    pub fn settings(&self, system: &System, fmus: &[Fmu]) -> Result<Settings, Failure> {
        let mut s = session::default_settings(system, fmus, self.start_time, self.stop_time);
        if let Some(h) = self.step_size {
            s.step_size = h;
        }
        s.check().map_err(|e| Failure::new(2, e))?;
        s.algorithm = self.algorithm;
        if let Some(dt) = self.output_interval {
            s.output_every = (dt / s.step_size).round().max(1.0) as u64;
        }
        s.max_retries = self.max_retries;
        s.parallel = self.parallel;
        Ok(s)
    }
}
