//! One simulation from Python: the master's session steps (load -> check -> build -> execute) with
//! the GIL released, so other Python threads run while the FMUs step; the progress callback takes
//! the GIL back for its call only.

use crate::request::Request;
use crate::{result, CosimError};
use co_sim_master::master::exit::{self, Failure};
use co_sim_master::master::{Recording, Run, Table};
use co_sim_master::session;
use model_description::BaseType;
use pyo3::prelude::*;
use std::ops::ControlFlow;

/// The recorded rows of a run (also of one that failed part way).
pub struct Rows {
    pub headers: Vec<String>,
    pub kinds: Vec<BaseType>,
    pub table: Table,
}

/// Why a run gave no result: the master's failure, or the progress callback's own exception.
enum Stop {
    Master(Failure),
    Callback(PyErr),
}

/// Every `every`-th recorded row: Python's pending signals (Ctrl-C raises KeyboardInterrupt there,
/// which stops the run as a callback's exception does), then the progress callback with the time (s).
struct Progress<'a> {
    callback: Option<&'a Py<PyAny>>,
    every: u64,
    rows: u64,
    raised: Option<PyErr>,
}

impl Progress<'_> {
    fn tick(&mut self, time: f64) -> ControlFlow<String> {
        self.rows += 1;
        if !self.rows.is_multiple_of(self.every.max(1)) {
            return ControlFlow::Continue(());
        }
        let called = Python::attach(|py| {
            py.check_signals()?;
            match self.callback {
                Some(callback) => callback.call1(py, (time,)).map(drop),
                None => Ok(()),
            }
        });
        match called {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                let why = format!("the progress callback raised {e}");
                self.raised = Some(e);
                ControlFlow::Break(why)
            }
        }
    }
}

/// Runs `req`; returns the structured array of its rows, or raises `CosimError` (carrying the rows
/// recorded before the failure as `result`) or the progress callback's exception.
pub fn simulate<'py>(
    py: Python<'py>,
    req: Request,
    callback: Option<Py<PyAny>>,
    every: u64,
) -> PyResult<Bound<'py, PyAny>> {
    let (rows, outcome) = py.detach(|| {
        let mut progress = Progress {
            callback: callback.as_ref(),
            every,
            rows: 0,
            raised: None,
        };
        let (rows, outcome) = execute(&req, &mut progress);
        match progress.raised {
            Some(e) => (rows, Err(Stop::Callback(e))),
            None => (rows, outcome.map_err(Stop::Master)),
        }
    });
    match outcome {
        Ok(()) => rows.map_or_else(|| Ok(py.None().into_bound(py)), |r| result::array(py, &r)),
        Err(Stop::Callback(e)) => Err(e),
        Err(Stop::Master(f)) => Err(cosim_error(py, &f, rows.as_ref())?),
    }
}

/// `CosimError(message)` with `exit_code`, `kind` and `result` (the rows before the failure, or None).
fn cosim_error(py: Python<'_>, f: &Failure, rows: Option<&Rows>) -> PyResult<PyErr> {
    let err = CosimError::new_err(f.message.clone());
    let value = err.value(py);
    value.setattr("exit_code", f.code)?;
    value.setattr("kind", f.kind())?;
    match rows {
        Some(r) => value.setattr("result", result::array(py, r)?)?,
        None => value.setattr("result", py.None())?,
    }
    Ok(err)
}

/// The session of `cosim run`, rows kept in memory; the rows exist once the run was built.
fn execute(req: &Request, progress: &mut Progress<'_>) -> (Option<Rows>, Result<(), Failure>) {
    let prepared = (|| {
        let (system, unpacked) = req.system()?;
        let fmus = session::load_fmus(&system, &Default::default())
            .map_err(|e| Failure::new(3, e.to_string()))?;
        let wiring = session::check(&system, &fmus).map_err(|e| e.failure())?;
        let settings = req.settings(&system, &fmus)?;
        Ok((system, unpacked, fmus, wiring, settings))
    })();
    let (system, _unpacked, fmus, wiring, settings) = match prepared {
        Ok(p) => p,
        Err(f) => return (None, Err(f)),
    };
    let recording = Recording {
        variables: req.output.clone(),
        csv: None,
        inputs: req.input.as_ref(),
    };
    let mut run = match Run::build(&system, &fmus, &wiring, settings, &recording) {
        Ok(run) => run,
        Err(e) => return (None, Err(session::SessionError::from(e).failure())),
    };
    run.keep_rows();
    let summary = run.execute_until(&wiring.starts, &mut |t| progress.tick(t));
    let rows = Rows {
        headers: run.recorder.headers.clone(),
        kinds: run.recorder.kinds().to_vec(),
        table: run.recorder.table.take().unwrap_or_default(),
    };
    (Some(rows), exit::outcome(&summary.end))
}
