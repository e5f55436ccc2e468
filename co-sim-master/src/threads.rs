//! The threads a run starts (the CSV writer, the `--parallel` helper): named, and already running
//! when their handle is returned, so that what a thread allocates as it starts (std's stack-guard
//! bookkeeping) is part of building a run, never of its steps.

use std::sync::{Arc, Barrier};
use std::thread::JoinHandle;

/// Spawns `body` on a thread called `name` and returns once the thread runs.
pub fn spawn_running<T: Send + 'static>(
    name: &str,
    body: impl FnOnce() -> T + Send + 'static,
) -> std::io::Result<JoinHandle<T>> {
    let started = Arc::new(Barrier::new(2));
    let thread = std::thread::Builder::new().name(name.into()).spawn({
        let started = Arc::clone(&started);
        move || {
            started.wait();
            body()
        }
    })?;
    started.wait();
    Ok(thread)
}
