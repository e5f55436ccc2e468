//! What the project's tests share, in one place instead of a copy per crate:
//!
//! - [`alloc`]: the counting global allocator of every allocation test;
//! - [`dist`]: where `cargo xtask dist` put our FMUs and the packaged closed loop (`ACTS_DIST`);
//! - [`thirdparty`]: the pythonfmu test FMUs, the venv's Python and its libpython;
//! - [`cosim`]: one run of a system through co-sim-master's library, as `cosim run` does it;
//! - [`table`]: a recorded result CSV, by column;
//! - [`ssd`]: SSD text builders for system tests.
//!
//! The paths come from the environment `cargo xtask test` sets; a test run without it fails saying
//! so, never skips.
// Test code: a missing file, a failed run or a bad table must stop the test where it happened, with
// its message, so the helpers panic (unwrap, expect, panic!) and index like the tests they serve.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

pub mod alloc;
pub mod cosim;
pub mod dist;
pub mod ssd;
pub mod table;
pub mod thirdparty;

use std::path::PathBuf;

/// The directory named by the environment variable `var` (set by `cargo xtask test`).
pub fn env_path(var: &str) -> PathBuf {
    match std::env::var_os(var) {
        Some(v) => PathBuf::from(v),
        None => {
            panic!("environment variable {var} is not set: run the tests with `cargo xtask test`")
        }
    }
}
