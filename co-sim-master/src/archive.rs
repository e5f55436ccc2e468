//! Safe unpacking of an FMU (or SSP) zip archive into a private temporary directory.
//!
//! Refused, with the entry named: paths that would land outside the directory (`..`, absolute paths,
//! drive letters, backslashes), symbolic links, entries or totals above the limits (measured while
//! copying, so a lying header does not help), and archives the zip reader cannot read.

use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};

/// Size limits for one archive.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    pub max_entry_bytes: u64,
    pub max_total_bytes: u64,
    pub max_entries: usize,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_entry_bytes: 1 << 30,
            max_total_bytes: 4 << 30,
            max_entries: 100_000,
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ArchiveError {
    #[error("{archive}: {message}")]
    Io { archive: PathBuf, message: String },
    #[error("{archive}: not a readable zip archive: {message}")]
    Malformed { archive: PathBuf, message: String },
    #[error("{archive}: entry {entry:?} refused: {reason}")]
    Refused {
        archive: PathBuf,
        entry: String,
        reason: String,
    },
}

/// An unpacked archive; the directory and everything in it is deleted on drop.
pub struct Unpacked {
    dir: tempfile::TempDir,
}

impl Unpacked {
    pub fn path(&self) -> &Path {
        self.dir.path()
    }
}

/// Unpacks `archive` into a new private temporary directory.
pub fn unpack(archive: &Path, limits: &Limits) -> Result<Unpacked, ArchiveError> {
    unpack_in(archive, limits, &std::env::temp_dir())
}

/// Unpacks `archive` into a new private directory inside `parent` (which must exist).
pub fn unpack_in(archive: &Path, limits: &Limits, parent: &Path) -> Result<Unpacked, ArchiveError> {
    let io = |e: std::io::Error| ArchiveError::Io {
        archive: archive.to_path_buf(),
        message: e.to_string(),
    };
    let file = std::fs::File::open(archive).map_err(io)?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| ArchiveError::Malformed {
        archive: archive.to_path_buf(),
        message: e.to_string(),
    })?;
    if zip.len() > limits.max_entries {
        return Err(ArchiveError::Malformed {
            archive: archive.to_path_buf(),
            message: format!(
                "{} entries, more than the limit of {}",
                zip.len(),
                limits.max_entries
            ),
        });
    }
    let dir = tempfile::Builder::new()
        .prefix("cosim-")
        .tempdir_in(parent)
        .map_err(io)?;
    let mut total: u64 = 0;
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| ArchiveError::Malformed {
            archive: archive.to_path_buf(),
            message: format!("entry #{i}: {e}"),
        })?;
        let name = entry.name().to_owned();
        let refuse = |reason: String| ArchiveError::Refused {
            archive: archive.to_path_buf(),
            entry: name.clone(),
            reason,
        };
        let relative = safe_relative_path(&name).map_err(refuse)?;
        if is_symlink(entry.unix_mode()) {
            return Err(refuse("symbolic links are not allowed".into()));
        }
        let target = dir.path().join(&relative);
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(io)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(io)?;
        }
        let budget = limits
            .max_entry_bytes
            .min(limits.max_total_bytes.saturating_sub(total));
        let written = copy_bounded(&mut entry, &target, budget).map_err(|e| match e {
            CopyError::Io(e) => refuse(format!("cannot extract: {e}")),
            CopyError::TooBig => refuse(format!(
                "larger than the limit ({} bytes per entry, {} bytes in total)",
                limits.max_entry_bytes, limits.max_total_bytes
            )),
        })?;
        total = total.saturating_add(written);
    }
    Ok(Unpacked { dir })
}

/// `name` as a path of normal components only; the reason otherwise.
fn safe_relative_path(name: &str) -> Result<PathBuf, String> {
    if name.contains('\0') {
        return Err("NUL byte in the name".into());
    }
    if name.contains('\\') {
        return Err("backslash in the name (zip paths use '/')".into());
    }
    if name.starts_with('/') {
        return Err("absolute path".into());
    }
    if name.as_bytes().get(1) == Some(&b':') {
        return Err("drive letter in the path".into());
    }
    let mut out = PathBuf::new();
    for component in Path::new(name).components() {
        match component {
            Component::Normal(c) => out.push(c),
            Component::CurDir => {}
            Component::ParentDir => return Err("'..' would leave the extraction directory".into()),
            Component::RootDir | Component::Prefix(_) => return Err("absolute path".into()),
        }
    }
    if out.as_os_str().is_empty() {
        return Err("empty name".into());
    }
    Ok(out)
}

fn is_symlink(unix_mode: Option<u32>) -> bool {
    const S_IFMT: u32 = 0o170_000;
    const S_IFLNK: u32 = 0o120_000;
    unix_mode.is_some_and(|m| m & S_IFMT == S_IFLNK)
}

enum CopyError {
    Io(std::io::Error),
    TooBig,
}

/// Copies at most `budget` bytes; one byte more is an error. `create_new` refuses duplicate entries.
fn copy_bounded(reader: &mut impl Read, target: &Path, budget: u64) -> Result<u64, CopyError> {
    let mut out = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(target)
        .map_err(CopyError::Io)?;
    let mut limited = reader.take(budget.saturating_add(1));
    let mut buf = [0u8; 64 * 1024];
    let mut written: u64 = 0;
    loop {
        let n = limited.read(&mut buf).map_err(CopyError::Io)?;
        if n == 0 {
            break;
        }
        written = written.saturating_add(n as u64);
        if written > budget {
            return Err(CopyError::TooBig);
        }
        out.write_all(buf.get(..n).unwrap_or_default())
            .map_err(CopyError::Io)?;
    }
    Ok(written)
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
    fn names_that_escape_are_refused() {
        for bad in [
            "../x",
            "a/../../x",
            "/etc/passwd",
            "C:/x",
            "a\\..\\x",
            "",
            ".",
        ] {
            assert!(safe_relative_path(bad).is_err(), "{bad:?} accepted");
        }
        assert_eq!(
            safe_relative_path("./a/b.txt").unwrap(),
            PathBuf::from("a/b.txt")
        );
        assert_eq!(
            safe_relative_path("binaries/linux64/x.so").unwrap(),
            PathBuf::from("binaries/linux64/x.so")
        );
    }

    #[test]
    fn symlink_mode_is_recognised() {
        assert!(is_symlink(Some(0o120_777)));
        assert!(!is_symlink(Some(0o100_644)));
        assert!(!is_symlink(None));
    }
}
