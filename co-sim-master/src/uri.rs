//! `file:` URIs for fmi2Instantiate's fmuResourceLocation (RFC 8089, percent-encoded per RFC 3986).

use std::path::Path;

/// `file:///abs/path` with every byte outside the RFC 3986 unreserved set and '/' percent-encoded.
/// The path must be absolute (a tempdir path is).
pub fn file_uri(path: &Path) -> String {
    use std::os::unix::ffi::OsStrExt;
    let bytes = path.as_os_str().as_bytes();
    let mut uri = String::with_capacity(bytes.len() + 8);
    uri.push_str("file://");
    if bytes.first() != Some(&b'/') {
        uri.push('/');
    }
    for &b in bytes {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~' | b'/') {
            uri.push(char::from(b));
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn spaces_and_non_ascii_are_encoded() {
        assert_eq!(
            file_uri(Path::new("/tmp/a b/ü%")),
            "file:///tmp/a%20b/%C3%BC%25"
        );
        assert_eq!(file_uri(Path::new("/x/resources")), "file:///x/resources");
    }
}
