//! Listing the files a task works on, in a stable order.

use std::path::{Path, PathBuf};

use crate::Result;

/// The files directly in `dir` whose name ends in `.<ext>`, sorted; none when `dir` does not exist.
pub fn with_extension(dir: &Path, ext: &str) -> Result<Vec<PathBuf>> {
    let entries = match std::fs::read_dir(dir) {
        Ok(entries) => entries,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(format!("cannot read {}: {e}", dir.display()).into()),
    };
    let mut files = Vec::new();
    for entry in entries {
        let path = entry?.path();
        if path.is_file() && path.extension().is_some_and(|x| x == ext) {
            files.push(path);
        }
    }
    files.sort();
    Ok(files)
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod tests {
    use super::*;

    #[test]
    fn sorted_matching_files_only() {
        let dir = tempfile::tempdir().unwrap();
        for name in ["b.py", "a.py", "c.txt"] {
            std::fs::write(dir.path().join(name), "").unwrap();
        }
        std::fs::create_dir(dir.path().join("d.py")).unwrap();
        let found = with_extension(dir.path(), "py").unwrap();
        assert_eq!(found, [dir.path().join("a.py"), dir.path().join("b.py")]);
        assert!(with_extension(&dir.path().join("missing"), "py")
            .unwrap()
            .is_empty());
    }
}
