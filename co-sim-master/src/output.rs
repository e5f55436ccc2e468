//! Result files: CSV in the FMI Cross-Check / fmpy convention (comma separated, every header field
//! quoted, `time` first), written row by row. The stepping thread only copies a row's values into
//! one of [`POOL`] preallocated buffers and hands it over; a writer thread formats and writes it and
//! gives the buffer back (no allocation per row, and formatting every output no longer costs the
//! loop its time). The writer sleeps until [`BATCH`] rows wait for it (a wake-up is a system call
//! on the stepping thread: one per row cost more than the row), or a flush is asked, or its timer
//! runs out; it flushes to the file at most [`FLUSH_EVERY`] of wall time apart, also when no new row
//! comes, and at [`CsvWriter::flush`] and drop, as every end of a run does: a run that ends in an
//! FMU's error keeps every row computed before it, a process killed outright loses at most the last
//! [`FLUSH_EVERY`] of rows. When the file cannot take a row (a full disk, a file-size limit) the
//! error names the file, and the row the disk had no room for is cut off (`cut.rs`).

mod cut;
mod number;
mod row;

pub use row::Row;

use model_description::BaseType;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{sync_channel, Receiver, SyncSender, TryRecvError};
use std::thread::{JoinHandle, Thread};
use std::time::{Duration, Instant};

/// The longest wall time a written row waits before it reaches the file. Half of the 100 ms a
/// SIGKILL may cost (issue 15): on a loaded machine the writer wakes late by tens of ms
/// (tests/kill.rs measured rows reaching the file up to 90 ms after their step at 50 ms, 55 ms at
/// 25 ms); 40 flushes a second cost nothing beside the rows.
pub const FLUSH_EVERY: Duration = Duration::from_millis(25);

/// Row buffers in flight between the stepping thread and the writer: the stepping thread waits
/// for one when the writer lags this far behind (bounded memory).
pub const POOL: usize = 64;

/// Rows handed over before the writer is woken (it also wakes on its own every [`FLUSH_EVERY`]).
pub const BATCH: usize = POOL / 4;

/// How often the stepping thread looks for a buffer back when the writer lags [`POOL`] rows, or
/// for the answer to a flush.
const LAG_POLL: Duration = Duration::from_micros(100);

/// Buffer size of the file: a few rows of every output of the closed loop (about 10 kB a row).
const BUFFER: usize = 1 << 20;

enum Msg {
    Row(f64, Row),
    /// Flush and answer with the outcome.
    Flush,
}

/// A CSV result writer; `row` hands one line to the writer thread.
pub struct CsvWriter {
    to_writer: Option<SyncSender<Msg>>,
    free: Receiver<Row>,
    /// The writer's answers to [`Msg::Flush`].
    flushed: Receiver<std::io::Result<()>>,
    writer: Option<JoinHandle<std::io::Result<()>>>,
    /// The writer thread, to wake it.
    thread: Thread,
    /// Rows handed over since the writer was last woken.
    unsignalled: usize,
    columns: usize,
    /// The file written (`create`): named in errors and cut back to whole rows after one.
    path: Option<PathBuf>,
}

impl CsvWriter {
    /// A CSV of the columns named `columns`, of types `kinds`.
    pub fn create(
        path: &Path,
        columns: &[String],
        kinds: &[BaseType],
    ) -> std::io::Result<CsvWriter> {
        let file = std::fs::File::create(path)?;
        let mut writer = CsvWriter::new(Box::new(file), columns, kinds)?;
        writer.path = Some(path.to_owned());
        Ok(writer)
    }

    /// Writes the header (errors surface here) and starts the writer thread.
    pub fn new(
        sink: Box<dyn Write + Send>,
        columns: &[String],
        kinds: &[BaseType],
    ) -> std::io::Result<CsvWriter> {
        if columns.len() != kinds.len() {
            return Err(std::io::Error::other(format!(
                "CSV writer: {} column names but {} column types",
                columns.len(),
                kinds.len()
            )));
        }
        let mut out = BufWriter::with_capacity(BUFFER, sink);
        let mut header = String::from("\"time\"");
        for c in columns {
            header.push_str(",\"");
            header.push_str(&c.replace('"', "\"\""));
            header.push('"');
        }
        header.push('\n');
        out.write_all(header.as_bytes())?;
        out.flush()?;
        // Room for every row of the pool and a flush: sending never blocks.
        let (to_writer, rows) = sync_channel::<Msg>(POOL + 1);
        let (give_back, free) = sync_channel::<Row>(POOL);
        let (answer, flushed) = sync_channel(1);
        for _ in 0..POOL {
            give_back
                .try_send(Row::with_capacity(columns.len()))
                .map_err(|_| std::io::Error::other("CSV writer: row pool"))?;
        }
        // The longest number is 24 characters ("-1.2345678901234567e-300"): a line never outgrows
        // this (Strings aside). Allocated here, not by the thread: nothing the writer allocates
        // falls into the run.
        let line = Vec::with_capacity(26 * (kinds.len() + 1));
        let writer = crate::threads::spawn_running("csv-writer", {
            let kinds = kinds.to_vec();
            move || write_rows(out, line, &kinds, &rows, &give_back, &answer)
        })?;
        Ok(CsvWriter {
            to_writer: Some(to_writer),
            free,
            flushed,
            thread: writer.thread().clone(),
            writer: Some(writer),
            unsignalled: 0,
            columns: columns.len(),
            path: None,
        })
    }

    /// Hands `time` and a row to the writer: `fill` writes the row's values into an emptied buffer
    /// (which has room for every column). Waits for a free buffer if the writer lags [`POOL`]
    /// rows behind.
    pub fn row(&mut self, time: f64, fill: impl FnOnce(&mut Row)) -> std::io::Result<()> {
        let free = self.free_buffer();
        let sent = match (free, &self.to_writer) {
            (Some(mut buffer), Some(tx)) => {
                buffer.clear();
                fill(&mut buffer);
                debug_assert_eq!(buffer.numbers.len(), self.columns);
                tx.send(Msg::Row(time, buffer)).is_ok()
            }
            _ => false,
        };
        self.unsignalled += 1;
        if self.unsignalled >= BATCH {
            self.wake();
        }
        if sent {
            Ok(())
        } else {
            Err(self.writer_error())
        }
    }

    /// A buffer back from the writer; when the pool is empty, the writer is woken and polled (a
    /// thread waiting inside a channel allocates its wait entry, and this is the stepping thread).
    fn free_buffer(&mut self) -> Option<Row> {
        loop {
            match self.free.try_recv() {
                Ok(row) => return Some(row),
                Err(TryRecvError::Disconnected) => return None,
                Err(TryRecvError::Empty) => {
                    self.wake();
                    std::thread::sleep(LAG_POLL);
                }
            }
        }
    }

    /// The writer's answer to a flush, polled like a free buffer.
    fn answer(&mut self) -> Option<std::io::Result<()>> {
        loop {
            match self.flushed.try_recv() {
                Ok(result) => return Some(result),
                Err(TryRecvError::Disconnected) => return None,
                Err(TryRecvError::Empty) => std::thread::sleep(LAG_POLL),
            }
        }
    }

    fn wake(&mut self) {
        self.unsignalled = 0;
        self.thread.unpark();
    }

    /// Waits until every row handed over is in the file.
    pub fn flush(&mut self) -> std::io::Result<()> {
        let asked = self
            .to_writer
            .as_ref()
            .is_some_and(|tx| tx.send(Msg::Flush).is_ok());
        self.wake();
        match (asked, self.answer()) {
            (true, Some(Ok(()))) => Ok(()),
            // A failed flush ends the writer with that error.
            _ => Err(self.writer_error()),
        }
    }

    /// The writer thread stopped: its error (it stops only on one), naming the file, whose cut
    /// last row is removed.
    fn writer_error(&mut self) -> std::io::Error {
        self.to_writer = None;
        self.thread.unpark();
        let e = match self.writer.take().map(JoinHandle::join) {
            Some(Ok(Err(e))) => e,
            Some(Err(_)) => std::io::Error::other("CSV writer thread panicked"),
            _ => std::io::Error::other("CSV writer stopped"),
        };
        let Some(path) = &self.path else { return e };
        let kept = match cut::to_last_newline(path) {
            Ok(bytes) => format!("the {bytes} bytes of whole rows before it kept"),
            Err(cut) => format!("its last row may be cut ({cut})"),
        };
        std::io::Error::new(e.kind(), format!("{}: {e}; {kept}", path.display()))
    }
}

impl Drop for CsvWriter {
    /// Closes the channel: the writer writes what it has, flushes and ends.
    fn drop(&mut self) {
        self.to_writer = None;
        self.thread.unpark();
        if let Some(w) = self.writer.take() {
            let _ = w.join();
        }
    }
}

/// The writer thread: formats and writes rows, flushes by time, on request and at the end. It
/// sleeps (parked) when no row waits; the stepping thread wakes it.
fn write_rows(
    mut out: BufWriter<Box<dyn Write + Send>>,
    mut line: Vec<u8>,
    kinds: &[BaseType],
    rows: &Receiver<Msg>,
    give_back: &SyncSender<Row>,
    answer: &SyncSender<std::io::Result<()>>,
) -> std::io::Result<()> {
    let mut last_flush = Instant::now();
    let mut pending = false;
    loop {
        match rows.try_recv() {
            Ok(Msg::Row(time, values)) => {
                values.write_line(&mut line, time, kinds);
                // The buffer goes back before the write so that the stepping thread never waits
                // on the disk; a full pool cannot happen (as many buffers as slots).
                let _ = give_back.try_send(values);
                out.write_all(&line)?;
                pending = true;
            }
            Ok(Msg::Flush) => {
                let result = out.flush();
                let failed = result
                    .as_ref()
                    .err()
                    .map(|e| std::io::Error::new(e.kind(), e.to_string()));
                let _ = answer.send(result);
                if let Some(e) = failed {
                    return Err(e);
                }
                (last_flush, pending) = (Instant::now(), false);
            }
            Err(TryRecvError::Empty) => {
                if !pending {
                    last_flush = Instant::now();
                }
                std::thread::park_timeout(FLUSH_EVERY.saturating_sub(last_flush.elapsed()));
            }
            Err(TryRecvError::Disconnected) => return out.flush(),
        }
        if pending && last_flush.elapsed() >= FLUSH_EVERY {
            out.flush()?;
            (last_flush, pending) = (Instant::now(), false);
        }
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
        let kinds = [BaseType::Real, BaseType::Boolean];
        let mut w = CsvWriter::create(&path, &["a.x".into(), "b".into()], &kinds).unwrap();
        w.row(0.1, |r| {
            r.push_number(1.0 / 3.0);
            r.push_number(1.0);
        })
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
        let mut w = CsvWriter::create(&path, &["x".into()], &[BaseType::Real]).unwrap();
        let lines = || std::fs::read_to_string(&path).unwrap().lines().count();
        w.row(0.0, |r| r.push_number(1.0)).unwrap();
        w.row(0.1, |r| r.push_number(2.0)).unwrap();
        // No new row: the writer flushes on its own within the interval.
        std::thread::sleep(FLUSH_EVERY * 4);
        assert_eq!(lines(), 3, "flushed within the interval");
        for k in 0..(3 * POOL) {
            w.row(0.2 + k as f64, |r| r.push_number(3.0)).unwrap();
        }
        drop(w);
        assert_eq!(
            lines(),
            3 + 3 * POOL,
            "every row at drop, past the pool's size"
        );
    }

    #[test]
    fn a_failing_file_is_an_error_of_the_row_or_the_flush() {
        struct Full;
        impl Write for Full {
            fn write(&mut self, _: &[u8]) -> std::io::Result<usize> {
                Err(std::io::Error::other("disk full"))
            }
            fn flush(&mut self) -> std::io::Result<()> {
                Ok(())
            }
        }
        // The header is written and flushed in `new`: the error is there.
        assert!(CsvWriter::new(Box::new(Full), &["x".into()], &[BaseType::Real]).is_err());
    }
}
