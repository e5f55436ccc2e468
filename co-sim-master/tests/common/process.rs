//! A `cosim run` of the packaged closed loop as a child process the tests signal, kill or starve
//! of disk, and what a reader of its result file sees while and after it runs.

use acts_test_support::dist;
use std::ffi::OsString;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The files of one run in `dir`.
pub struct Files {
    pub csv: PathBuf,
    pub summary: PathBuf,
    pub stderr: PathBuf,
}

impl Files {
    pub fn in_dir(dir: &Path) -> Files {
        Files {
            csv: dir.join("out.csv"),
            summary: dir.join("summary.json"),
            stderr: dir.join("stderr.txt"),
        }
    }

    pub fn summary(&self) -> serde_json::Value {
        let text = std::fs::read_to_string(&self.summary)
            .unwrap_or_else(|e| panic!("{}: {e}", self.summary.display()));
        serde_json::from_str(&text).unwrap()
    }

    pub fn stderr(&self) -> String {
        std::fs::read_to_string(&self.stderr).unwrap_or_default()
    }
}

/// `cosim -v run` (or `run-single`) of `target` writing `files`, Gauss-Seidel, with `extra`
/// arguments; stderr to its file (debug level: it names every fmi2Terminate and fmi2FreeInstance).
pub fn command(single: bool, target: &Path, files: &Files, extra: &[&str]) -> Command {
    let mut c = super::cosim(false);
    c.args(arguments(single, target, files, extra));
    redirect(&mut c, files);
    c
}

/// The arguments of [`command`] after the program's name.
pub fn arguments(single: bool, target: &Path, files: &Files, extra: &[&str]) -> Vec<OsString> {
    let mut a: Vec<OsString> = vec![
        "-v".into(),
        if single { "run-single" } else { "run" }.into(),
        target.into(),
    ];
    a.extend(["--algorithm", "gauss-seidel", "-o"].map(OsString::from));
    a.push(files.csv.clone().into());
    a.push("--summary".into());
    a.push(files.summary.clone().into());
    a.extend(extra.iter().map(OsString::from));
    a
}

/// No stdout; stderr to its file.
pub fn redirect(c: &mut Command, files: &Files) {
    c.stdout(Stdio::null())
        .stderr(std::fs::File::create(&files.stderr).unwrap());
}

/// The packaged closed loop (SharedController.fmu + CablePlant.fmu of `$ACTS_DIST`).
pub fn closed_loop() -> PathBuf {
    dist::closed_loop_file("ClosedLoop.ssd")
}

/// The closed loop's components, each of which must be terminated and freed at every end.
pub const COMPONENTS: [&str; 2] = ["plant", "controller"];

/// Asserts that stderr names fmi2Terminate and fmi2FreeInstance for each of `components`.
pub fn assert_terminated_and_freed(stderr: &str, components: &[&str]) {
    for c in components {
        for call in ["fmi2Terminate returned OK", "fmi2FreeInstance"] {
            assert!(
                stderr.contains(&format!("{c}: {call}")),
                "{c}: no \"{call}\" in stderr:\n{stderr}"
            );
        }
    }
}

/// Held by the tests whose figures are wall times (pacing, the file's lag behind the loop): on
/// two cores, two such runs at once and their pollers would measure each other.
pub fn exclusive() -> std::sync::MutexGuard<'static, ()> {
    static ONE: std::sync::Mutex<()> = std::sync::Mutex::new(());
    ONE.lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Sends `signal` to the child.
pub fn signal(child: &Child, signal: i32) {
    let pid = i32::try_from(child.id()).unwrap();
    // SAFETY: kill(2) on our own child's pid.
    assert_eq!(unsafe { libc::kill(pid, signal) }, 0);
}

/// Waits for the child's exit status.
pub fn wait(child: &mut Child) -> std::process::ExitStatus {
    child.wait().unwrap()
}

/// The result file as a reader sees it: every row that has appeared, with the wall instant a poll
/// first saw it.
pub struct Watch {
    path: PathBuf,
    file: Option<std::fs::File>,
    tail: Vec<u8>,
    pub header: Option<(Instant, usize)>,
    /// (first seen, row time in s), in file order.
    pub rows: Vec<(Instant, f64)>,
}

impl Watch {
    pub fn new(path: &Path) -> Watch {
        Watch {
            path: path.to_owned(),
            file: None,
            tail: Vec::new(),
            header: None,
            rows: Vec::new(),
        }
    }

    /// Reads what was appended since the last poll.
    pub fn poll(&mut self) {
        if self.file.is_none() {
            self.file = std::fs::File::open(&self.path).ok();
        }
        let Some(file) = &mut self.file else { return };
        file.read_to_end(&mut self.tail).unwrap();
        let now = Instant::now();
        let mut start = 0;
        while let Some(i) = self.tail[start..].iter().position(|&b| b == b'\n') {
            let line = std::str::from_utf8(&self.tail[start..start + i]).unwrap();
            match self.header {
                None => self.header = Some((now, line.split(',').count())),
                Some(_) => {
                    let t = line.split(',').next().unwrap().parse().unwrap();
                    self.rows.push((now, t));
                }
            }
            start += i + 1;
        }
        self.tail.drain(..start);
    }

    /// Polls every `every` until `until` says stop (or 120 s pass).
    pub fn follow(&mut self, every: Duration, mut until: impl FnMut(&Watch) -> bool) {
        let start = Instant::now();
        while !until(self) {
            assert!(start.elapsed() < Duration::from_secs(120), "no progress");
            self.poll();
            std::thread::sleep(every);
        }
    }
}

/// The result file after the run: every complete line has the header's number of fields and a
/// time above the one before; returns (the rows' times, the bytes of a last line with no newline).
pub fn check_rows(csv: &Path) -> (Vec<f64>, Vec<u8>) {
    let bytes = std::fs::read(csv).unwrap();
    let end = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let (whole, cut) = bytes.split_at(end);
    let text = std::str::from_utf8(whole).unwrap();
    let mut lines = text.lines();
    let columns = lines.next().expect("a header").split(',').count();
    let mut times: Vec<f64> = Vec::new();
    for (k, line) in lines.enumerate() {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), columns, "row {k}: {line:.80}");
        for f in &fields {
            assert!(f.parse::<f64>().is_ok(), "row {k}: {f:?} is not a number");
        }
        let t: f64 = fields[0].parse().unwrap();
        assert!(
            times.last().is_none_or(|&last| t > last),
            "row {k}: time {t}"
        );
        times.push(t);
    }
    (times, cut.to_vec())
}
