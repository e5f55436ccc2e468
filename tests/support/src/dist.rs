//! Where `cargo xtask dist` put what the system tests run: our FMUs in `$ACTS_DIST`, the packaged
//! closed loop (its SSD, SSP and input tables) in `$ACTS_DIST/ClosedLoop/`.

use std::path::PathBuf;

/// `$ACTS_DIST`, the dist directory of this build.
pub fn dir() -> PathBuf {
    crate::env_path("ACTS_DIST")
}

/// Every `.fmu` of the dist directory, sorted by name (at least one).
pub fn fmus() -> Vec<PathBuf> {
    let dir = dir();
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    fmus.sort();
    assert!(!fmus.is_empty(), "no FMUs in {}", dir.display());
    fmus
}

/// A file of `$ACTS_DIST/ClosedLoop/` (written by `cargo xtask dist`), which must exist.
pub fn closed_loop_file(name: &str) -> PathBuf {
    let path = dir().join("ClosedLoop").join(name);
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask test` (its dist step writes it)",
        path.display()
    );
    path
}
