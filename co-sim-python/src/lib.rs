//! `acts_cosim._acts_cosim`: the co-simulation master of `co-sim-master` as a Python extension, in
//! fmpy's conventions (`python/acts_cosim/__init__.py` is the documented surface).
//!
//! - [`request`]: the keyword arguments as the master's system, settings and input table.
//! - [`run`]: load -> check -> build -> execute with the GIL released, the progress callback.
//! - [`result`]: the recorded rows as one numpy structured array (fmpy's names and dtypes).

mod request;
mod result;
mod run;

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use std::path::PathBuf;

create_exception!(
    _acts_cosim,
    CosimError,
    PyException,
    "The master refused or failed the run: `exit_code` is what `cosim` exits with, `kind` its class."
);

/// Runs an SSP system (`system=True`: .ssd or zipped .ssp) or one FMU; `acts_cosim.simulate_system`
/// and `acts_cosim.simulate_fmu` are this with fmpy's names (python/acts_cosim/__init__.py).
#[pyfunction]
#[pyo3(signature = (path, system, *, start_time=None, stop_time=None, step_size=None,
    algorithm="jacobi", output_interval=None, start_values=None, input=None, output=None,
    max_retries=0, parallel=false, progress=None, progress_every=100))]
#[allow(clippy::too_many_arguments)]
fn simulate<'py>(
    py: Python<'py>,
    path: PathBuf,
    system: bool,
    start_time: Option<f64>,
    stop_time: Option<f64>,
    step_size: Option<f64>,
    algorithm: &str,
    output_interval: Option<f64>,
    start_values: Option<&Bound<'py, pyo3::types::PyDict>>,
    input: Option<&Bound<'py, PyAny>>,
    output: Option<Vec<String>>,
    max_retries: u32,
    parallel: bool,
    progress: Option<Py<PyAny>>,
    progress_every: u64,
) -> PyResult<Bound<'py, PyAny>> {
    let req = request::Request {
        source: if system {
            request::Source::System(path)
        } else {
            request::Source::Fmu(path)
        },
        start_time,
        stop_time,
        step_size,
        algorithm: request::algorithm(algorithm)?,
        output_interval,
        start_values: request::start_values(start_values)?,
        input: input.map(request::input_table).transpose()?,
        output,
        max_retries,
        parallel,
    };
    run::simulate(py, req, progress, progress_every)
}

#[pymodule]
fn _acts_cosim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("CosimError", m.py().get_type::<CosimError>())?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    Ok(())
}
