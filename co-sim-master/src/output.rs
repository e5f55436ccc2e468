//! Result files: CSV in the FMI Cross-Check / fmpy convention (comma separated, every header field
//! quoted, `time` first), written row by row. Rows are flushed to the file at most
//! [`FLUSH_EVERY`] of wall time apart (and when the writer is dropped or [`CsvWriter::flush`]ed,
//! as every end of a run does), not per row: a system call per row was most of a recorded
//! run's cost. A run that ends in an FMU's error keeps every row computed before it; a process
//! killed outright loses at most the last [`FLUSH_EVERY`] of rows.

use std::io::{BufWriter, Write};
use std::path::Path;
use std::time::{Duration, Instant};

/// The longest wall time a written row waits in the buffer before it reaches the file.
pub const FLUSH_EVERY: Duration = Duration::from_millis(50);

/// Buffer size: a few rows of every output of the closed loop (about 10 kB a row).
const BUFFER: usize = 1 << 20;

/// A CSV result writer; `row` writes one line, flushed within [`FLUSH_EVERY`].
pub struct CsvWriter {
    out: BufWriter<Box<dyn Write + Send>>,
    columns: usize,
    line: String,
    last_flush: Instant,
}

impl CsvWriter {
    pub fn create(path: &Path, columns: &[String]) -> std::io::Result<CsvWriter> {
        let file = std::fs::File::create(path)?;
        CsvWriter::new(Box::new(file), columns)
    }

    pub fn new(sink: Box<dyn Write + Send>, columns: &[String]) -> std::io::Result<CsvWriter> {
        let mut w = CsvWriter {
            out: BufWriter::with_capacity(BUFFER, sink),
            columns: columns.len(),
            line: String::new(),
            last_flush: Instant::now(),
        };
        let mut header = String::from("\"time\"");
        for c in columns {
            header.push_str(",\"");
            header.push_str(&c.replace('"', "\"\""));
            header.push('"');
        }
        header.push('\n');
        w.out.write_all(header.as_bytes())?;
        w.out.flush()?;
        Ok(w)
    }

    /// Writes `time` and the values (already formatted as [`Value`]s); flushes if the last flush
    /// is [`FLUSH_EVERY`] ago.
    pub fn row(&mut self, time: f64, values: &[Value]) -> std::io::Result<()> {
        use std::fmt::Write as _;
        debug_assert_eq!(values.len(), self.columns);
        self.line.clear();
        let _ = write!(self.line, "{}", Num(time));
        for v in values {
            self.line.push(',');
            let _ = write!(self.line, "{v}");
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())?;
        if self.last_flush.elapsed() >= FLUSH_EVERY {
            self.flush()?;
        }
        Ok(())
    }

    /// Writes every buffered row to the file.
    pub fn flush(&mut self) -> std::io::Result<()> {
        self.last_flush = Instant::now();
        self.out.flush()
    }
}

/// One recorded value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{}", Num(*x)),
            Value::Integer(i) => write!(f, "{i}"),
            // fmpy writes booleans as 0/1 in its CSV.
            Value::Boolean(b) => write!(f, "{}", i32::from(*b)),
            Value::String(s) => write!(f, "\"{}\"", s.replace('"', "\"\"")),
        }
    }
}

/// A double printed exactly (shortest round-trip form); non-finite as `nan`, `inf`, `-inf`.
struct Num(f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let x = self.0;
        if x.is_nan() {
            f.write_str("nan")
        } else if x.is_infinite() {
            f.write_str(if x > 0.0 { "inf" } else { "-inf" })
        } else {
            write!(f, "{x:?}")
        }
    }
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod tests {
    use super::*;

    #[test]
    fn header_is_quoted_and_rows_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.csv");
        let mut w = CsvWriter::create(&path, &["a.x".into(), "b".into()]).unwrap();
        w.row(0.1, &[Value::Real(1.0 / 3.0), Value::Boolean(true)])
            .unwrap();
        w.flush().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text, "\"time\",\"a.x\",\"b\"\n0.1,0.3333333333333333,1\n");
        let back: f64 = text
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .nth(1)
            .unwrap()
            .parse()
            .unwrap();
        assert_eq!(back, 1.0 / 3.0);
    }

    #[test]
    fn rows_reach_the_file_within_the_flush_interval_and_at_drop() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.csv");
        let mut w = CsvWriter::create(&path, &["x".into()]).unwrap();
        let lines = || std::fs::read_to_string(&path).unwrap().lines().count();
        w.row(0.0, &[Value::Real(1.0)]).unwrap();
        assert_eq!(lines(), 1, "a row is buffered, not flushed per row");
        std::thread::sleep(FLUSH_EVERY + Duration::from_millis(5));
        w.row(0.1, &[Value::Real(2.0)]).unwrap();
        assert_eq!(lines(), 3, "flushed once the interval passed");
        w.row(0.2, &[Value::Real(3.0)]).unwrap();
        drop(w);
        assert_eq!(lines(), 4, "the rest at drop");
    }
}
