//! Reproducible zip archives: the same entries give the same bytes, on any machine, at any time.
//!
//! Entries are sorted by name, every directory has its own entry, timestamps are the zip epoch
//! (1980-01-01 00:00:00), permissions are fixed (0644 files, 0755 directories and shared libraries) and
//! every file is deflated. Nothing from the file system (owner, mtime, umask) reaches the archive.

use std::collections::BTreeMap;
use std::io::{Cursor, Write};
use std::path::Path;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::Result;

/// The content of an archive: entry names (`/`-separated, no leading `/`) to bytes; a name ending
/// in `/` is a directory.
#[derive(Clone, Debug, Default)]
pub struct Entries {
    files: BTreeMap<String, Vec<u8>>,
}

impl Entries {
    /// Adds a file and the directory entries of all its parents.
    pub fn file(&mut self, name: &str, data: Vec<u8>) {
        self.parents(name);
        self.files.insert(name.to_string(), data);
    }

    /// Adds a directory entry (`name` without the trailing `/`) and its parents.
    pub fn dir(&mut self, name: &str) {
        self.parents(name);
        self.files.insert(format!("{name}/"), Vec::new());
    }

    /// Adds every file below `src`, recursively, under the archive directory `prefix`.
    pub fn tree(&mut self, prefix: &str, src: &Path) -> Result<()> {
        self.dir(prefix);
        let mut children: Vec<_> = std::fs::read_dir(src)
            .map_err(|e| format!("cannot read {}: {e}", src.display()))?
            .collect::<std::io::Result<_>>()?;
        children.sort_by_key(|c| c.file_name());
        for child in children {
            let name = child.file_name();
            let name = name
                .to_str()
                .ok_or_else(|| format!("{}: file name is not UTF-8", child.path().display()))?;
            let entry = format!("{prefix}/{name}");
            if child.file_type()?.is_dir() {
                self.tree(&entry, &child.path())?;
            } else {
                self.file(&entry, std::fs::read(child.path())?);
            }
        }
        Ok(())
    }

    fn parents(&mut self, name: &str) {
        let mut end = 0;
        while let Some(pos) = name.get(end..).and_then(|rest| rest.find('/')) {
            end += pos + 1;
            if let Some(dir) = name.get(..end) {
                self.files.entry(dir.to_string()).or_default();
            }
        }
    }

    /// The zip archive of these entries.
    pub fn to_zip(&self) -> Result<Vec<u8>> {
        let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
        let base = SimpleFileOptions::default().last_modified_time(DateTime::default());
        for (name, data) in &self.files {
            if name.ends_with('/') {
                let options = base
                    .compression_method(CompressionMethod::Stored)
                    .unix_permissions(0o755);
                zip.add_directory(name.as_str(), options)?;
            } else {
                let mode = if name.ends_with(".so") { 0o755 } else { 0o644 };
                let options = base
                    .compression_method(CompressionMethod::Deflated)
                    .unix_permissions(mode);
                zip.start_file(name.as_str(), options)?;
                zip.write_all(data)?;
            }
        }
        Ok(zip.finish()?.into_inner())
    }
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
    use std::io::Read;

    fn sample(root: &Path) -> Entries {
        std::fs::create_dir_all(root.join("res/sub")).unwrap();
        std::fs::write(root.join("res/b.txt"), "b").unwrap();
        std::fs::write(root.join("res/sub/a.txt"), "a".repeat(1000)).unwrap();
        let mut e = Entries::default();
        e.file("modelDescription.xml", b"<xml/>".to_vec());
        e.file("binaries/linux64/M.so", vec![0x7f, b'E', b'L', b'F']);
        e.tree("resources", &root.join("res")).unwrap();
        e
    }

    #[test]
    fn same_entries_give_identical_bytes_even_after_touching_the_files() {
        let dir = tempfile::tempdir().unwrap();
        let first = sample(dir.path()).to_zip().unwrap();
        std::thread::sleep(std::time::Duration::from_millis(1100));
        std::fs::write(dir.path().join("res/b.txt"), "b").unwrap();
        let second = sample(dir.path()).to_zip().unwrap();
        assert_eq!(first, second);
    }

    #[test]
    fn entries_are_sorted_dated_1980_deflated_with_fixed_modes() {
        let dir = tempfile::tempdir().unwrap();
        let bytes = sample(dir.path()).to_zip().unwrap();
        let mut zip = zip::ZipArchive::new(Cursor::new(bytes)).unwrap();
        let names: Vec<String> = zip.file_names().map(str::to_string).collect();
        let mut sorted = names.clone();
        sorted.sort();
        assert_eq!(names, sorted);
        assert_eq!(
            names,
            [
                "binaries/",
                "binaries/linux64/",
                "binaries/linux64/M.so",
                "modelDescription.xml",
                "resources/",
                "resources/b.txt",
                "resources/sub/",
                "resources/sub/a.txt"
            ]
        );
        for i in 0..zip.len() {
            let mut f = zip.by_index(i).unwrap();
            let t = f.last_modified().unwrap();
            assert_eq!(
                (t.year(), t.month(), t.day(), t.hour(), t.minute()),
                (1980, 1, 1, 0, 0)
            );
            let mode = f.unix_mode().unwrap() & 0o777;
            if f.is_dir() || f.name().ends_with(".so") {
                assert_eq!(mode, 0o755, "{}", f.name());
            } else {
                assert_eq!(mode, 0o644, "{}", f.name());
                assert_eq!(f.compression(), CompressionMethod::Deflated, "{}", f.name());
            }
            let mut content = Vec::new();
            f.read_to_end(&mut content).unwrap();
            if f.name() == "resources/sub/a.txt" {
                assert_eq!(content, "a".repeat(1000).as_bytes());
            }
        }
    }

    #[test]
    fn an_empty_directory_gets_its_own_entry() {
        let mut e = Entries::default();
        e.dir("resources");
        let bytes = e.to_zip().unwrap();
        let zip = zip::ZipArchive::new(Cursor::new(bytes)).unwrap();
        assert_eq!(zip.file_names().collect::<Vec<_>>(), ["resources/"]);
    }
}
