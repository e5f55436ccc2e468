//! The FMU's log: messages arrive through the C shim (csrc/logger.c), are forwarded to the `log` crate
//! with instance name, status and category, and the last [`KEPT_RECORDS`] are kept so that a failure
//! report can show what the FMU said before it failed.

use super::status::Status;
use std::collections::VecDeque;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

/// How many messages per instance are kept for failure reports.
pub const KEPT_RECORDS: usize = 200;

/// One message from an FMU.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct LogRecord {
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub message: String,
}

impl std::fmt::Display for LogRecord {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "[{}] {} {}: {}",
            self.instance, self.status, self.category, self.message
        )
    }
}

type Sink = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// The `componentEnvironment` handed to the FMU. `sink` must stay the first field: the C shim reads it.
#[repr(C)]
pub struct LogEnv {
    sink: Sink,
    instance: String,
    records: Mutex<VecDeque<LogRecord>>,
}

impl LogEnv {
    pub fn new(instance: &str) -> Box<LogEnv> {
        Box::new(LogEnv {
            sink,
            instance: instance.to_owned(),
            records: Mutex::new(VecDeque::with_capacity(16)),
        })
    }

    /// The kept messages, oldest first.
    pub fn records(&self) -> Vec<LogRecord> {
        match self.records.lock() {
            Ok(r) => r.iter().cloned().collect(),
            Err(poisoned) => poisoned.into_inner().iter().cloned().collect(),
        }
    }

    /// What the FMU last gave as its reason for a failure: its last Error or Fatal message, else its
    /// last Warning or Discard (FMUs often log the cause as a warning before they fail).
    pub fn reason(&self) -> Option<String> {
        let records = match self.records.lock() {
            Ok(r) => r,
            Err(poisoned) => poisoned.into_inner(),
        };
        reason(records.iter()).map(str::to_owned)
    }

    fn push(&self, record: LogRecord) {
        let level = match record.status {
            Status::Ok | Status::Pending => log::Level::Info,
            Status::Warning | Status::Discard => log::Level::Warn,
            Status::Error | Status::Fatal => log::Level::Error,
        };
        log::log!(target: "fmu", level, "{record}");
        let mut records = match self.records.lock() {
            Ok(r) => r,
            Err(poisoned) => poisoned.into_inner(),
        };
        if records.len() == KEPT_RECORDS {
            records.pop_front();
        }
        records.push_back(record);
    }
}

/// The failure reason among `records` (oldest first): the last Error or Fatal message, else the
/// last Warning or Discard.
pub fn reason<'a>(
    records: impl DoubleEndedIterator<Item = &'a LogRecord> + Clone,
) -> Option<&'a str> {
    let last = |failure: fn(Status) -> bool| {
        records
            .clone()
            .rev()
            .find(|r| failure(r.status))
            .map(|r| r.message.as_str())
    };
    last(|s| matches!(s, Status::Error | Status::Fatal))
        .or_else(|| last(|s| matches!(s, Status::Warning | Status::Discard)))
}

/// # Safety
/// C strings may be NULL; non-NULL ones must be NUL-terminated (the FMI contract).
unsafe fn text(s: *const c_char) -> String {
    if s.is_null() {
        String::new()
    } else {
        // SAFETY: non-NULL and NUL-terminated by the caller's contract.
        unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // A panic must not unwind into the FMU's C frames.
    let _ = std::panic::catch_unwind(|| {
        // SAFETY: `env` is the `LogEnv` this crate passed as componentEnvironment (it outlives the
        // instance); the strings follow the FMI contract.
        let env = unsafe { &*(env as *const LogEnv) };
        let record = unsafe {
            LogRecord {
                instance: if instance.is_null() {
                    env.instance.clone()
                } else {
                    text(instance)
                },
                status: Status::from_raw(status),
                category: text(category),
                message: text(message),
            }
        };
        env.push(record);
    });
}
