//! Binaries that load on old Linux: FMU libraries and the Python wheel are linked against glibc 2.17
//! (RHEL 7+, Ubuntu 14.04+, manylinux2014) with zig's glibc stubs, through `cargo-zigbuild` and
//! maturin's `--zig`, both driving the `ziglang` wheel of the venv (`tests/python/requirements.txt`):
//! nothing beyond PyPI and crates.io. A build on this machine's own glibc would need 2.34+ wherever
//! the FMUs go.

use std::ffi::OsString;
use std::path::Path;
use std::process::Command;

use crate::python::Venv;

/// The oldest glibc the binaries need (`GLIBC_2.17` is the highest symbol version they may ask for).
pub const GLIBC: &str = "2.17";

/// The Rust target the binaries are built for; with `.GLIBC` appended, cargo-zigbuild's target.
pub const TARGET: &str = "x86_64-unknown-linux-gnu";

/// `cargo zigbuild --release --target x86_64-unknown-linux-gnu.2.17`, the venv's tools first on PATH
/// (cargo-zigbuild finds zig as `python3 -m ziglang`).
pub fn zigbuild(venv: &Venv) -> Command {
    let mut cmd = venv.script("cargo-zigbuild");
    cmd.env("PATH", path_with(&venv.bin()))
        .args(["zigbuild", "--release", "--target"])
        .arg(format!("{TARGET}.{GLIBC}"));
    cmd
}

/// PATH with `first` before it.
pub fn path_with(first: &Path) -> OsString {
    let rest = std::env::var_os("PATH").unwrap_or_default();
    std::env::join_paths(std::iter::once(first.to_path_buf()).chain(std::env::split_paths(&rest)))
        .unwrap_or(rest)
}
