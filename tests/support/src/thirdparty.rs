//! The third-party side of the tests: the pythonfmu test FMUs (builds of
//! `tests/python/thirdparty/*.py` in `$ACTS_THIRDPARTY_FMUS`), and the venv's Python that
//! `cargo xtask test` names in `$ACTS_PYTHON`, with fmpy to compare against.
//!
//! pythonfmu binaries do not link libpython (a Python host provides it). In a Rust process the master
//! must make libpython's symbols global first: `cosim --preload <libpython>` or [`preload_python`].
//! The library is found from `$ACTS_PYTHON` (its version, `LIBDIR`, then the dynamic loader's
//! cache). The embedded interpreter uses that library's own prefix for the standard library;
//! pythonfmu itself is shipped inside each FMU.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The pythonfmu test FMU built from `tests/python/thirdparty/<name>.py`.
pub fn fmu(name: &str) -> PathBuf {
    let p = crate::env_path("ACTS_THIRDPARTY_FMUS").join(format!("{name}.fmu"));
    assert!(
        p.is_file(),
        "{} missing: run the tests with `cargo xtask test`",
        p.display()
    );
    p
}

/// The Python interpreter of the test venv (it has fmpy).
pub fn python() -> PathBuf {
    crate::env_path("ACTS_PYTHON")
}

/// Runs `fmpy simulate <fmu> <args> --output-file <csv>` in the venv; fmpy failing fails the test
/// with its stderr.
pub fn fmpy_simulate(fmu: &Path, args: &[&str], csv: &Path) {
    let out = Command::new(python())
        .args(["-m", "fmpy", "simulate"])
        .arg(fmu)
        .args(args)
        .arg("--output-file")
        .arg(csv)
        .output()
        .expect("run ACTS_PYTHON");
    assert!(
        out.status.success(),
        "{}: fmpy: {}",
        fmu.display(),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// libpython matching [`python`]'s version.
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

/// Makes libpython global in this test process (once), so that pythonfmu FMUs load.
pub fn preload_python() {
    static DONE: OnceLock<()> = OnceLock::new();
    DONE.get_or_init(|| {
        co_sim_master::fmi2::preload_global(libpython()).expect("preload libpython")
    });
}
