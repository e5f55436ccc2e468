//! Input signals from a CSV file (the fmpy `--input-file` convention): first column time (s),
//! increasing; one column per input variable. Real inputs are interpolated linearly, Integer and Boolean
//! held from the last row at or before t; before the first row the first row applies, after the last
//! the last.

use std::path::Path;

#[derive(Debug, thiserror::Error)]
#[error("{file}:{line}: {message}")]
pub struct InputError {
    pub file: String,
    pub line: usize,
    pub message: String,
}

/// The parsed table.
#[derive(Clone, Debug, PartialEq)]
pub struct InputTable {
    pub names: Vec<String>,
    pub times: Vec<f64>,
    /// `columns[j][i]`: value of signal j at `times[i]`.
    pub columns: Vec<Vec<f64>>,
}

fn unquote(s: &str) -> String {
    let t = s.trim();
    t.strip_prefix('"')
        .and_then(|x| x.strip_suffix('"'))
        .unwrap_or(t)
        .replace("\"\"", "\"")
}

impl InputTable {
    pub fn read(path: &Path) -> Result<InputTable, InputError> {
        let text = std::fs::read_to_string(path).map_err(|e| InputError {
            file: path.display().to_string(),
            line: 0,
            message: e.to_string(),
        })?;
        InputTable::parse(&text, &path.display().to_string())
    }

    pub fn parse(text: &str, file: &str) -> Result<InputTable, InputError> {
        let err = |line: usize, message: String| InputError {
            file: file.to_owned(),
            line,
            message,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines.next().ok_or_else(|| err(1, "empty file".into()))?;
        let mut names: Vec<String> = header.split(',').map(unquote).collect();
        if names.is_empty() {
            return Err(err(1, "no columns".into()));
        }
        names.remove(0);
        let mut table = InputTable {
            columns: vec![Vec::new(); names.len()],
            names,
            times: Vec::new(),
        };
        for (i, line) in lines {
            let n = i + 1;
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != table.names.len() + 1 {
                return Err(err(
                    n,
                    format!(
                        "{} fields, the header has {}",
                        cells.len(),
                        table.names.len() + 1
                    ),
                ));
            }
            let mut values = cells.iter().map(|c| {
                parse_cell(c).ok_or_else(|| err(n, format!("{:?} is not a number", c.trim())))
            });
            let t = values.next().ok_or_else(|| err(n, "no time".into()))??;
            if table.times.last().is_some_and(|last| t < *last) {
                return Err(err(n, format!("time {t} goes backwards")));
            }
            table.times.push(t);
            for (col, v) in table.columns.iter_mut().zip(values) {
                col.push(v?);
            }
        }
        if table.times.is_empty() {
            return Err(err(2, "no data rows".into()));
        }
        Ok(table)
    }

    /// Signal `j` at time `t`: linear interpolation (`hold` = false) or last value at or before t.
    pub fn value(&self, j: usize, t: f64, hold: bool) -> Option<f64> {
        let col = self.columns.get(j)?;
        let after = self.times.partition_point(|x| *x <= t);
        if after == 0 {
            return col.first().copied();
        }
        let (t0, v0) = (*self.times.get(after - 1)?, *col.get(after - 1)?);
        match (self.times.get(after), col.get(after)) {
            (Some(t1), Some(v1)) if !hold && *t1 > t0 => {
                Some(v0 + (v1 - v0) * (t - t0) / (t1 - t0))
            }
            _ => Some(v0),
        }
    }
}

fn parse_cell(c: &str) -> Option<f64> {
    match c.trim() {
        "true" => Some(1.0),
        "false" => Some(0.0),
        s => s.parse().ok(),
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_holds() {
        let t = InputTable::parse("\"time\",\"u\",\"b\"\n0,0,0\n1,10,1\n", "x.csv").unwrap();
        assert_eq!(t.names, vec!["u", "b"]);
        assert_eq!(t.value(0, 0.25, false), Some(2.5));
        assert_eq!(t.value(1, 0.99, true), Some(0.0));
        assert_eq!(t.value(0, 5.0, false), Some(10.0));
        assert_eq!(t.value(0, -1.0, false), Some(0.0));
        assert!(InputTable::parse("time,u\n0,x\n", "x.csv")
            .unwrap_err()
            .to_string()
            .starts_with("x.csv:2:"));
    }
}
