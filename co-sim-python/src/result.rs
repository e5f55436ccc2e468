//! The recorded rows as one numpy structured array in fmpy's layout: `time` first, then a field per
//! recorded variable, Reals as float64, Integers and Enumerations as int32, Booleans as bool (and
//! Strings, which fmpy does not record, as Python str objects).

use crate::run::Rows;
use model_description::BaseType;
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyList};

fn dtype(base: BaseType) -> &'static str {
    match base {
        BaseType::Real => "<f8",
        BaseType::Integer | BaseType::Enumeration => "<i4",
        BaseType::Boolean => "?",
        BaseType::String => "O",
    }
}

/// `numpy.empty(rows, dtype)` filled column by column: each numeric column is gathered into one
/// buffer of doubles and cast by numpy into its field (Integers and Booleans are exact in f64).
pub fn array<'py>(py: Python<'py>, rows: &Rows) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    let mut fields: Vec<(&str, &str)> = vec![("time", "<f8")];
    fields.extend(
        rows.headers
            .iter()
            .map(String::as_str)
            .zip(rows.kinds.iter().map(|k| dtype(*k))),
    );
    let n = rows.table.rows();
    let out = np.call_method1("empty", (n, np.call_method1("dtype", (fields,))?))?;
    out.set_item(
        "time",
        doubles(py, &np, n, |r| rows.table.times.get(r).copied())?,
    )?;
    let columns = rows.table.columns;
    let strings = rows
        .kinds
        .iter()
        .filter(|k| **k == BaseType::String)
        .count();
    let mut string_column = 0;
    for (j, (name, kind)) in rows.headers.iter().zip(&rows.kinds).enumerate() {
        if *kind == BaseType::String {
            let texts = (0..n).map(|r| {
                let i = r * strings + string_column;
                rows.table.texts.get(i).map_or("", String::as_str)
            });
            out.set_item(name, PyList::new(py, texts)?)?;
            string_column += 1;
        } else {
            let at = |r: usize| rows.table.numbers.get(r * columns + j).copied();
            out.set_item(name, doubles(py, &np, n, at)?)?;
        }
    }
    Ok(out)
}

/// A float64 array of `n` values `at(0..n)` (NaN where a row is short).
fn doubles<'py>(
    py: Python<'py>,
    np: &Bound<'py, PyModule>,
    n: usize,
    at: impl Fn(usize) -> Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let bytes = PyByteArray::new_with(py, n * 8, |buf| {
        for (r, chunk) in buf.chunks_exact_mut(8).enumerate() {
            chunk.copy_from_slice(&at(r).unwrap_or(f64::NAN).to_le_bytes());
        }
        Ok(())
    })?;
    np.call_method1("frombuffer", (bytes, "<f8"))
}
