//! `fmi2Status` as a Rust enum, and the error a failed FMI call turns into.

use super::ffi::Fmi2StatusRaw;
use serde::Serialize;

/// `fmi2Status` (FMI 2.0, Section 2.1.3). Values outside the enum are treated as `Fatal`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
}

impl Status {
    pub fn from_raw(raw: Fmi2StatusRaw) -> Status {
        match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            5 => Status::Pending,
            _ => Status::Fatal,
        }
    }

    /// Error and Fatal make the instance unusable for the run (FMI 2.0, Section 2.1.3).
    pub fn is_failure(self) -> bool {
        matches!(self, Status::Error | Status::Fatal)
    }

    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "OK",
            Status::Warning => "Warning",
            Status::Discard => "Discard",
            Status::Error => "Error",
            Status::Fatal => "Fatal",
            Status::Pending => "Pending",
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A failed call into an FMU, or a call the master refused to make.
#[derive(Debug, Clone, thiserror::Error)]
pub enum CallError {
    #[error("{instance}: {function} returned {status}{}", because(.reason.as_deref()))]
    Failed {
        instance: String,
        function: &'static str,
        status: Status,
        /// The FMU's own reason: its last error (or warning) log message before it failed.
        reason: Option<String>,
    },
    #[error("{instance}: the FMU does not export {function}")]
    Missing {
        instance: String,
        function: &'static str,
    },
    #[error("{instance}: {function}: {message}")]
    Usage {
        instance: String,
        function: &'static str,
        message: String,
    },
}

/// ": <the FMU's reason>", or nothing when the FMU logged none.
pub fn because(reason: Option<&str>) -> String {
    reason.map_or_else(String::new, |r| format!(": {r}"))
}

impl CallError {
    /// The status the FMU returned, if the FMU was called at all.
    pub fn status(&self) -> Option<Status> {
        match self {
            CallError::Failed { status, .. } => Some(*status),
            _ => None,
        }
    }
}
