//! SIGINT and SIGTERM as a request to end the run at the next step boundary: the handler only
//! stores the signal's number (an atomic store is async-signal-safe); the stepping loop reads it
//! once a step and ends the run the way any other end does (FMUs terminated and freed, every row
//! flushed, the summary written). The handler is one-shot (SA_RESETHAND): a second Ctrl-C, for a
//! run stuck inside an FMU's step, kills the process with the default action.

use std::sync::atomic::{AtomicI32, Ordering};

/// The signal received, 0 while none was.
static RECEIVED: AtomicI32 = AtomicI32::new(0);

extern "C" fn on_signal(signal: libc::c_int) {
    RECEIVED.store(signal, Ordering::Relaxed);
}

/// Installs the one-shot handler for SIGINT and SIGTERM, and ignores SIGXFSZ so that a file-size
/// limit (RLIMIT_FSIZE) is a write error (EFBIG) the run reports, not a killed process.
pub fn install() -> std::io::Result<()> {
    for signal in [libc::SIGINT, libc::SIGTERM] {
        // SAFETY: a zeroed sigaction is a valid "no flags, empty mask" value; the handler only
        // does an atomic store; SA_RESTART keeps the writer thread's system calls going.
        let failed = unsafe {
            let mut action: libc::sigaction = std::mem::zeroed();
            action.sa_sigaction = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
            action.sa_flags = libc::SA_RESTART | libc::SA_RESETHAND;
            libc::sigemptyset(&mut action.sa_mask);
            libc::sigaction(signal, &action, std::ptr::null_mut()) != 0
        };
        if failed {
            return Err(std::io::Error::last_os_error());
        }
    }
    // SAFETY: setting a signal's disposition to "ignore" has no preconditions.
    if unsafe { libc::signal(libc::SIGXFSZ, libc::SIG_IGN) } == libc::SIG_ERR {
        return Err(std::io::Error::last_os_error());
    }
    Ok(())
}

/// The signal that asked the run to end, if one did.
pub fn received() -> Option<i32> {
    match RECEIVED.load(Ordering::Relaxed) {
        0 => None,
        signal => Some(signal),
    }
}

/// Forgets a received signal (for a library caller that starts another run after handling one).
pub fn clear() {
    RECEIVED.store(0, Ordering::Relaxed);
}

/// The signal's conventional name ("SIGINT"), or its number.
pub fn name(signal: i32) -> String {
    match signal {
        libc::SIGINT => "SIGINT".into(),
        libc::SIGTERM => "SIGTERM".into(),
        other => format!("signal {other}"),
    }
}
