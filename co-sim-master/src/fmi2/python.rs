//! pythonfmu FMUs expect the host to provide the Python C API, as a Python interpreter does (their
//! binaries do not link libpython). A Rust master must load libpython with global symbols first;
//! this finds it when an FMU's binary fails to load for want of it, so `cosim` runs such an FMU
//! without `--preload`.
//!
//! Where libpython is looked for, in order: `$COSIM_LIBPYTHON` (the library itself), then the
//! interpreter `$COSIM_PYTHON` or else `python3` on PATH, asked for its `sysconfig` LIBDIR and
//! INSTSONAME / LDLIBRARY (the embedded interpreter then uses that installation's standard library,
//! so pick the Python whose packages the FMU imports).

use std::path::PathBuf;
use std::process::Command;

/// Whether a dynamic loader message says the library needs the Python C API.
pub fn needs_python(loader_message: &str) -> bool {
    loader_message.contains("undefined symbol: _Py")
        || loader_message.contains("undefined symbol: Py")
}

/// The libpython to preload, or why none was found (every place tried).
pub fn find_libpython() -> Result<PathBuf, String> {
    if let Some(lib) = std::env::var_os("COSIM_LIBPYTHON") {
        let lib = PathBuf::from(lib);
        return if lib.is_file() {
            Ok(lib)
        } else {
            Err(format!(
                "$COSIM_LIBPYTHON = {} is not a file",
                lib.display()
            ))
        };
    }
    let python = std::env::var_os("COSIM_PYTHON").unwrap_or_else(|| "python3".into());
    let shown = PathBuf::from(&python).display().to_string();
    let out = Command::new(&python)
        .args([
            "-c",
            "import sysconfig as s; print(s.get_config_var('LIBDIR') or ''); \
             print(s.get_config_var('INSTSONAME') or ''); print(s.get_config_var('LDLIBRARY') or '')",
        ])
        .output()
        .map_err(|e| format!("cannot run {shown} ($COSIM_PYTHON, else python3 on PATH): {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "{shown} failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    let mut lines = text.lines().map(str::trim);
    let dir = PathBuf::from(lines.next().unwrap_or(""));
    let candidates: Vec<PathBuf> = lines
        .filter(|n| !n.is_empty())
        .map(|n| dir.join(n))
        .collect();
    candidates
        .iter()
        .find(|p| p.is_file())
        .cloned()
        .ok_or_else(|| {
            let tried: Vec<String> = candidates.iter().map(|p| p.display().to_string()).collect();
            format!(
                "{shown} names no shared libpython (tried {})",
                tried.join(", ")
            )
        })
}
