//! The archive unpacker (FMUs and .ssp packages): whatever the zip says, every file it makes is
//! inside its own directory, and nothing else appears beside it.

use co_sim_master::archive::{unpack_in, Limits};
use std::path::Path;

/// Small limits, so that a zip bomb costs the fuzzer milliseconds (the refusal is what is tested).
const LIMITS: Limits = Limits {
    max_entry_bytes: 1 << 20,
    max_total_bytes: 4 << 20,
    max_entries: 1000,
};

/// Unpacks `data` as a zip into a fresh sandbox; `Err` if anything was written outside the
/// unpacked directory or a symbolic link was made.
pub fn archive(data: &[u8]) -> Result<(), String> {
    let io = |e: std::io::Error| e.to_string();
    // On tmpfs where there is one: the fuzzer writes an archive per execution.
    let base = Path::new("/dev/shm");
    let sandbox = if base.is_dir() {
        tempfile::tempdir_in(base)
    } else {
        tempfile::tempdir()
    }
    .map_err(io)?;
    let zip = sandbox.path().join("input.zip");
    std::fs::write(&zip, data).map_err(io)?;
    let inside = sandbox.path().join("unpacked");
    std::fs::create_dir(&inside).map_err(io)?;
    let unpacked = unpack_in(&zip, &LIMITS, &inside);
    let mut beside: Vec<String> = std::fs::read_dir(sandbox.path())
        .map_err(io)?
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n != "input.zip" && n != "unpacked")
        .collect();
    beside.sort();
    if !beside.is_empty() {
        return Err(format!("unpacking wrote {beside:?} outside its directory"));
    }
    match &unpacked {
        Ok(u) => only_plain_files(u.path()),
        // A refused archive leaves nothing behind but its (emptied) directory.
        Err(_) => only_plain_files(&inside),
    }
}

/// `Err` if anything under `dir` is neither a directory nor a regular file.
fn only_plain_files(dir: &Path) -> Result<(), String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for entry in entries.filter_map(Result::ok) {
        let kind = entry.file_type().map_err(|e| e.to_string())?;
        if kind.is_dir() {
            only_plain_files(&entry.path())?;
        } else if !kind.is_file() {
            return Err(format!("{} is not a regular file", entry.path().display()));
        }
    }
    Ok(())
}
