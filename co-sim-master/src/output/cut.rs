//! What a result file keeps when writing it fails part-way (a full disk, a file-size limit): the
//! last write may have stopped inside a row, so the file is cut back to its last newline and a
//! reader sees whole rows only.

use std::fs::OpenOptions;
use std::io::{Read, Seek, SeekFrom};
use std::path::Path;

/// Read backwards this many bytes at a time looking for the last newline.
const CHUNK: usize = 4096;

/// Cuts `path` after its last newline (nothing if it ends with one); returns the length kept (bytes).
/// Shortening a file needs no room on the disk.
pub(super) fn to_last_newline(path: &Path) -> std::io::Result<u64> {
    let mut file = OpenOptions::new().read(true).write(true).open(path)?;
    let len = file.metadata()?.len();
    let mut chunk = [0u8; CHUNK];
    let mut end = len;
    while end > 0 {
        let start = end.saturating_sub(CHUNK as u64);
        let Some(buf) = chunk.get_mut(..(end - start) as usize) else {
            break;
        };
        file.seek(SeekFrom::Start(start))?;
        file.read_exact(buf)?;
        if let Some(i) = buf.iter().rposition(|&b| b == b'\n') {
            let keep = start + i as u64 + 1;
            if keep < len {
                file.set_len(keep)?;
            }
            return Ok(keep);
        }
        end = start;
    }
    file.set_len(0)?;
    Ok(0)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn a_cut_row_is_removed_and_whole_rows_kept() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.csv");
        // A partial row longer than a chunk, after whole rows.
        let whole = "\"time\",\"x\"\n0,1\n0.1,2\n";
        let cut = format!("{whole}0.2,{}", "3".repeat(3 * CHUNK));
        std::fs::write(&path, &cut).unwrap();
        assert_eq!(to_last_newline(&path).unwrap(), whole.len() as u64);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), whole);
        // Already whole: unchanged.
        assert_eq!(to_last_newline(&path).unwrap(), whole.len() as u64);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), whole);
    }
}
