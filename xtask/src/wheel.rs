//! `cargo xtask wheel [--install]`: the Python package of the master (`co-sim-python/`, maturin +
//! PyO3) as a manylinux2014 wheel in `target/wheels/`, built with the venv's pinned maturin against
//! glibc 2.17 ([`crate::portable`]); `--install` puts it into the project venv (`target/py-venv`).
//! The tests install it instead into a fresh venv of its own with numpy only ([`fresh_venv`]).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::process::run;
use crate::python::{requirements_file, Venv};
use crate::workspace::Workspace;
use crate::{files, portable, Result};

/// Builds the wheel; returns its path (the only wheel in `target/wheels/`).
pub fn build(ws: &Workspace, venv: &Venv) -> Result<PathBuf> {
    let out = ws.target_dir.join("wheels");
    if out.exists() {
        std::fs::remove_dir_all(&out)?;
    }
    let mut maturin = venv.script("maturin");
    maturin
        .current_dir(&ws.root)
        // Its own target directory: maturin's zig environment differs from cargo-zigbuild's, and in
        // one directory each build would invalidate the other's dependencies (the FMUs' rebuilt
        // after every wheel: 12 min here).
        .env("CARGO_TARGET_DIR", ws.target_dir.join("wheel-build"))
        .env("PATH", portable::path_with(&venv.bin()))
        .args([
            "build",
            "--release",
            "--zig",
            "--compatibility",
            "manylinux2014",
        ])
        .args(["--target", portable::TARGET, "-m"])
        .arg(ws.root.join("co-sim-python").join("Cargo.toml"))
        .arg("-o")
        .arg(&out);
    run(&mut maturin)?;
    match files::with_extension(&out, "whl")?.as_slice() {
        [wheel] => Ok(wheel.clone()),
        other => Err(format!(
            "{} wheel(s) in {}, expected one",
            other.len(),
            out.display()
        )
        .into()),
    }
}

/// `cargo xtask wheel [--install]`.
pub fn wheel(install: bool) -> Result<()> {
    let ws = Workspace::load()?;
    let venv = Venv::ensure(&ws, true)?;
    let wheel = build(&ws, &venv)?;
    println!("{}", wheel.display());
    if install {
        run(pip(&venv.python())
            .args(["--force-reinstall", "--no-deps"])
            .arg(&wheel))?;
        println!("installed into {}", venv.python().display());
    }
    Ok(())
}

/// A new venv at `target/wheel-venv` holding the wheel and the pinned numpy, nothing else (what a
/// user's `pip install` gives); returns its interpreter.
pub fn fresh_venv(ws: &Workspace, wheel: &Path) -> Result<PathBuf> {
    let dir = ws.target_dir.join("wheel-venv");
    if dir.exists() {
        std::fs::remove_dir_all(&dir)?;
    }
    let python3 = std::env::var_os("PYTHON3").unwrap_or_else(|| "python3".into());
    run(Command::new(python3).arg("-m").arg("venv").arg(&dir))?;
    let python = dir.join("bin").join("python");
    run(pip(&python).arg(wheel).arg(numpy_pin(&ws.root)?))?;
    Ok(python)
}

fn pip(python: &Path) -> Command {
    let mut cmd = Command::new(python);
    cmd.args([
        "-m",
        "pip",
        "install",
        "--disable-pip-version-check",
        "--quiet",
    ]);
    cmd
}

/// `numpy==X` as `tests/python/requirements.txt` pins it.
fn numpy_pin(root: &Path) -> Result<String> {
    let requirements = requirements_file(root);
    let text = std::fs::read_to_string(&requirements)?;
    text.lines()
        .map(str::trim)
        .find(|l| l.starts_with("numpy=="))
        .map(str::to_owned)
        .ok_or_else(|| format!("{} pins no numpy", requirements.display()).into())
}
