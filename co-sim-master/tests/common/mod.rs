//! Shared test harness: where the test FMUs are, and what a pythonfmu FMU needs in a Rust process.
//!
//! pythonfmu binaries do not link libpython (a Python host provides it). In a Rust process the master
//! must make libpython's symbols global first: `cosim --preload <libpython>` or
//! [`co_sim_master::fmi2::preload_global`]. The library is found from the Python named by `ACTS_PYTHON`
//! (its version, `LIBDIR`, then the dynamic loader's cache). The embedded interpreter uses that
//! library's own prefix for the standard library; pythonfmu itself is shipped inside each FMU.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing, clippy::panic)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

fn env_dir(var: &str) -> PathBuf {
    match std::env::var_os(var) {
        Some(v) => PathBuf::from(v),
        None => panic!("environment variable {var} is not set: run the tests with `cargo xtask test`"),
    }
}

/// A pythonfmu test FMU built from tests/python/thirdparty/<name>.py.
pub fn thirdparty(name: &str) -> PathBuf {
    let p = env_dir("ACTS_THIRDPARTY_FMUS").join(format!("{name}.fmu"));
    assert!(p.is_file(), "{} missing: run the tests with `cargo xtask test`", p.display());
    p
}

/// The Python interpreter of the test venv.
pub fn python() -> PathBuf {
    env_dir("ACTS_PYTHON")
}

/// libpython matching `ACTS_PYTHON`'s version.
pub fn libpython() -> &'static Path {
    static LIB: OnceLock<PathBuf> = OnceLock::new();
    LIB.get_or_init(|| {
        let out = Command::new(python())
            .args(["-c", "import sys, sysconfig; print(f'{sys.version_info[0]}.{sys.version_info[1]}'); print(sysconfig.get_config_var('LIBDIR') or '')"])
            .output()
            .expect("run ACTS_PYTHON");
        let text = String::from_utf8(out.stdout).unwrap();
        let mut lines = text.lines();
        let version = lines.next().expect("python version").trim().to_owned();
        let libdir = lines.next().unwrap_or("").trim().to_owned();
        let name = format!("libpython{version}.so.1.0");
        let candidate = Path::new(&libdir).join(&name);
        if candidate.is_file() {
            return candidate;
        }
        let cache = Command::new("ldconfig").arg("-p").output().expect("ldconfig -p");
        let cache = String::from_utf8_lossy(&cache.stdout).into_owned();
        for line in cache.lines() {
            if line.trim_start().starts_with(&name) {
                if let Some(path) = line.split("=>").nth(1) {
                    return PathBuf::from(path.trim());
                }
            }
        }
        panic!("no {name} found (LIBDIR {libdir:?} or ldconfig); install the shared libpython for {version}")
    })
}

/// Makes libpython global in this test process (once).
pub fn preload_python() {
    static DONE: OnceLock<()> = OnceLock::new();
    DONE.get_or_init(|| co_sim_master::fmi2::preload_global(libpython()).expect("preload libpython"));
}

/// The `cosim` binary built for this test run.
pub fn cosim() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cosim"));
    c.arg("--preload").arg(libpython());
    c
}
