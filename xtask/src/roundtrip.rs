//! Third-party model descriptions through our reader and writer, for the Python tests to judge.
//!
//! For every `<name>.fmu` in the third-party directory (pythonfmu builds), its modelDescription.xml
//! is read with `model_description::from_str` and written back with `model_description::to_string`
//! into `roundtrip/<name>.xml`; `tests/python/test_roundtrip.py` then checks that fmpy reads the
//! rewritten file and finds the same model in it.

use std::io::Read;
use std::path::{Path, PathBuf};

use crate::Result;

/// Rewrites the description of every FMU in `dir`; returns the files written.
pub fn rewrite_descriptions(dir: &Path) -> Result<Vec<PathBuf>> {
    let out = dir.join("roundtrip");
    std::fs::create_dir_all(&out)?;
    let fmus = crate::files::with_extension(dir, "fmu")?;
    let mut written = Vec::new();
    for fmu in fmus {
        let xml = description_of(&fmu)?;
        let md = model_description::from_str(&xml)
            .map_err(|e| format!("{}: our reader refused its description: {e}", fmu.display()))?;
        let stem = fmu.file_stem().unwrap_or_default().to_string_lossy();
        let target = out.join(format!("{stem}.xml"));
        std::fs::write(&target, model_description::to_string(&md))?;
        written.push(target);
    }
    Ok(written)
}

/// The modelDescription.xml inside an FMU archive.
fn description_of(fmu: &Path) -> Result<String> {
    let file = std::fs::File::open(fmu)?;
    let mut zip = zip::ZipArchive::new(file)?;
    let mut entry = zip
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{}: no modelDescription.xml: {e}", fmu.display()))?;
    let mut xml = String::new();
    entry.read_to_string(&mut xml)?;
    Ok(xml)
}
