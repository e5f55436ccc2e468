//! How each end of a run maps to `cosim`'s exit codes and messages, in one place for the CLI and the
//! Python package (whose exceptions carry the same code and text).

use super::settings::End;

/// A run or a refusal that failed: `cosim`'s exit code and its message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Failure {
    /// 1 I/O, 2 usage, 3 FMU refused, 4 system refused, 5 fmi2Discard, 6 fmi2Error/Fatal,
    /// 130 SIGINT, 143 SIGTERM.
    pub code: u8,
    pub message: String,
}

impl Failure {
    pub fn new(code: u8, message: impl Into<String>) -> Failure {
        Failure {
            code,
            message: message.into(),
        }
    }

    /// The class of the exit code, a word for programs (Python's `CosimError.kind`).
    pub fn kind(&self) -> &'static str {
        match self.code {
            2 => "usage",
            3 => "fmu-refused",
            4 => "system-refused",
            5 => "discarded",
            6 => "fmu-failed",
            130 | 143 => "interrupted",
            _ => "io",
        }
    }
}

/// `Ok` for a successful end, else the failure with the FMU's last log messages.
pub fn outcome(end: &End) -> Result<(), Failure> {
    match end {
        End::Completed | End::TerminatedByModel { .. } => Ok(()),
        End::Discarded {
            instance,
            time,
            reason,
        } => Err(Failure::new(
            5,
            format!("{instance} at t = {time}: {reason}"),
        )),
        End::Failed {
            instance,
            function,
            status,
            reason,
            time,
            log,
        } => {
            let mut m = format!(
                "{instance}: {function} returned {status} at t = {time}{}",
                crate::fmi2::status::because(reason.as_deref())
            );
            if !log.is_empty() {
                m.push_str("\nlast messages of the FMU:");
                for r in log.iter().rev().take(20).rev() {
                    m.push_str(&format!("\n  {r}"));
                }
            }
            Err(Failure::new(6, m))
        }
        End::OutputError { message, time } => Err(Failure::new(
            1,
            format!("writing results at t = {time}: {message}"),
        )),
        End::Cancelled { time, reason } => Err(Failure::new(
            1,
            format!("cancelled at t = {time}: {reason}"),
        )),
        End::Interrupted { signal, time } => Err(Failure::new(
            if signal == "SIGTERM" { 143 } else { 130 },
            format!("interrupted by {signal}: stopped at t = {time}"),
        )),
    }
}
