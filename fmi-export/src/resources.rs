//! Where the FMU's `resources/` directory is.
//!
//! Importers pass `fmuResourceLocation` as a URI: `file:///abs/path`, `file:/abs/path` or
//! `file://localhost/abs/path`, percent-encoded. Some (libcosim through FMI Library) may pass NULL;
//! then the directory is found from the shared library's own path, `<fmu>/binaries/linux64/x.so`.

use std::path::{Path, PathBuf};

/// Decodes a `file:` URI into a path. Errors name what is wrong.
pub fn path_from_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location '{uri}' is not a file: URI"))?;
    // file:///p, file://localhost/p, file:/p
    let path = if let Some(after) = rest.strip_prefix("//") {
        let slash = after
            .find('/')
            .ok_or_else(|| format!("resource location '{uri}' has no path"))?;
        let (host, path) = after.split_at(slash);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location '{uri}' names host '{host}'; only local files are supported"
            ));
        }
        path
    } else if rest.starts_with('/') {
        rest
    } else {
        return Err(format!("resource location '{uri}' is not an absolute path"));
    };
    percent_decode(path).map(PathBuf::from)
}

fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while let Some(&b) = bytes.get(i) {
        if b == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("bad percent-encoding in '{s}'"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(b);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("percent-decoded '{s}' is not UTF-8"))
}

/// The `resources/` directory next to the `binaries/` directory holding the library that contains
/// the code address `symbol` (any function of this library), if it exists.
pub fn resources_beside_library(symbol: usize) -> Option<PathBuf> {
    let mut info = libc::Dl_info {
        dli_fname: std::ptr::null(),
        dli_fbase: std::ptr::null_mut(),
        dli_sname: std::ptr::null(),
        dli_saddr: std::ptr::null_mut(),
    };
    // SAFETY: dladdr only reads the address and writes into `info`.
    let found = unsafe { libc::dladdr(symbol as *const libc::c_void, &mut info) };
    if found == 0 || info.dli_fname.is_null() {
        return None;
    }
    // SAFETY: dladdr returned a NUL-terminated path owned by the dynamic loader.
    let lib = unsafe { std::ffi::CStr::from_ptr(info.dli_fname) };
    let lib = Path::new(lib.to_str().ok()?);
    // <fmu>/binaries/<platform>/<lib>.so -> <fmu>/resources
    let dir = lib.parent()?.parent()?.parent()?.join("resources");
    dir.is_dir().then_some(dir)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_three_uri_forms() {
        for uri in [
            "file:///tmp/a%20b/resources",
            "file:/tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources",
        ] {
            assert_eq!(
                path_from_uri(uri).unwrap(),
                PathBuf::from("/tmp/a b/resources")
            );
        }
    }

    #[test]
    fn refuses_remote_hosts_relative_paths_and_bad_escapes() {
        assert!(path_from_uri("file://server/share").is_err());
        assert!(path_from_uri("http:///tmp").is_err());
        assert!(path_from_uri("file:tmp").is_err());
        assert!(path_from_uri("file:///tmp/%zz").is_err());
        assert!(path_from_uri("file:///tmp/%4").is_err());
    }
}
