//! `cargo xtask dist`: build every FMU crate in release mode against glibc 2.17 ([`portable`]) and
//! package `dist/<modelName>.fmu`.
//!
//! One FMU archive holds `modelDescription.xml` (served by the built library itself, see
//! [`crate::describe`]), `binaries/linux64/<modelIdentifier>.so`, `resources/` (the crate's resources
//! directory, or an empty directory entry) and `documentation/index.html`. Beside them,
//! `dist/ClosedLoop/ClosedLoop.ssd`: the two FMUs of the closed loop as an SSP system ([`closed_loop`]).

use std::path::{Path, PathBuf};

use model_description::ModelDescription;

use crate::archive::Entries;
use crate::person_loop;
use crate::process::run;
use crate::python::Venv;
use crate::workspace::{FmuCrate, Workspace};
use crate::{
    closed_loop, composed_loop, describe, docs_html, files, packaged_at, portable, Result,
};

/// One packaged FMU: where it goes, its description and the archive's bytes.
pub struct Archive {
    pub path: PathBuf,
    pub md: ModelDescription,
    pub bytes: Vec<u8>,
}

/// Builds and packages every FMU of the workspace and writes `dist/` afresh; returns the archives
/// written. An FMU that fails its checks is reported (all of them, not just the first) and fails the
/// task, after the others are written.
pub fn dist(ws: &Workspace) -> Result<Vec<PathBuf>> {
    build(ws)?;
    let (archives, failures) = package_all(ws);
    let dist_dir = ws.dist_dir();
    std::fs::create_dir_all(&dist_dir)?;
    // Stale archives of renamed, removed or now failing FMUs must not be tested.
    for old in files::with_extension(&dist_dir, "fmu")? {
        std::fs::remove_file(old)?;
    }
    for a in &archives {
        std::fs::write(&a.path, &a.bytes)?;
        let (vars, size) = (a.md.model_variables.len(), a.bytes.len());
        println!("{} ({vars} variables, {size} bytes)", a.path.display());
    }
    // The closed loop of SharedController and CablePlant, wired from the interface's names.
    println!("{}", closed_loop::write(&dist_dir)?.display());
    // The paper's disturbance test (D1-D4) as the plant's input script for the same system.
    println!("{}", closed_loop::write_disturbances(&dist_dir)?.display());
    // The same loop with the modelled person on the haptic device instead of a script.
    println!("{}", person_loop::write(&dist_dir)?.display());
    // The same closed loop with the controller composed from its block FMUs (issue 13).
    let scripts = ws.root.join("operator-scripts");
    println!("{}", composed_loop::write(&dist_dir, &scripts)?.display());
    if !failures.is_empty() {
        let n = failures.len();
        return Err(format!("{n} FMU(s) not packaged:\n{}", failures.join("\n")).into());
    }
    Ok(archives.into_iter().map(|a| a.path).collect())
}

/// `cargo zigbuild --release --target x86_64-unknown-linux-gnu.2.17 -p <every FMU crate>`, in one
/// cargo call: libraries that need glibc 2.17 at most ([`portable`]), with the venv's zig.
pub fn build(ws: &Workspace) -> Result<()> {
    if ws.fmus.is_empty() {
        let why = "no FMU crates: no workspace package has a [package.metadata.fmu] table";
        return Err(why.into());
    }
    let venv = Venv::ensure(ws, true)?;
    let mut build = portable::zigbuild(&venv);
    build.current_dir(&ws.root);
    for fmu in &ws.fmus {
        build.args(["-p", &fmu.package]);
    }
    run(&mut build)
}

/// The archives of every built FMU library, in memory (nothing is written), and one message per FMU
/// that could not be packaged.
pub fn package_all(ws: &Workspace) -> (Vec<Archive>, Vec<String>) {
    let mut archives: Vec<Archive> = Vec::new();
    let mut failures = Vec::new();
    let date = packaged_at::epoch_seconds(&ws.root).map(packaged_at::xs_date_time);
    for fmu in &ws.fmus {
        let (md, bytes) = match package(fmu, &ws.release_library(fmu), date.clone()) {
            Ok(packaged) => packaged,
            Err(e) => {
                failures.push(format!("{}: {e}", fmu.package));
                continue;
            }
        };
        let path = ws.dist_dir().join(format!("{}.fmu", md.model_name));
        if archives.iter().any(|a| a.path == path) {
            failures.push(format!(
                "{}: another FMU crate has the modelName {}",
                fmu.package, md.model_name
            ));
            continue;
        }
        archives.push(Archive { path, md, bytes });
    }
    (archives, failures)
}

/// The checked description and the archive bytes of one built FMU library, stamped with the
/// packaging time `generated` (an xs:dateTime; see [`packaged_at`]).
pub fn package(
    fmu: &FmuCrate,
    library: &Path,
    generated: Option<String>,
) -> Result<(ModelDescription, Vec<u8>)> {
    let served = checked_description(&describe::model_description_xml(library)?)?;
    // The library cannot know when it is packaged; the GUID does not hash this attribute.
    let md = ModelDescription {
        generation_date_and_time: generated,
        ..served
    };
    let xml = model_description::to_string(&md);
    let identifier = &md
        .co_simulation
        .as_ref()
        .ok_or("the description has no <CoSimulation> element")?
        .common
        .model_identifier;
    let mut entries = Entries::default();
    entries.file("modelDescription.xml", xml.clone().into_bytes());
    entries.file(
        &format!("binaries/linux64/{identifier}.so"),
        std::fs::read(library)?,
    );
    match &fmu.resources {
        Some(dir) => entries.tree("resources", dir)?,
        None => entries.dir("resources"),
    }
    entries.file(
        "documentation/index.html",
        docs_html::index_html(&md).into_bytes(),
    );
    Ok((md, entries.to_zip()?))
}

/// Parses and validates the XML; every problem the validator finds is an error.
pub fn checked_description(xml: &str) -> Result<ModelDescription> {
    let md = model_description::from_str(xml).map_err(|e| format!("modelDescription.xml: {e}"))?;
    let problems = model_description::validate(&md);
    if !problems.is_empty() {
        let list: Vec<String> = problems
            .iter()
            .map(|p| format!("  - {}", p.message))
            .collect();
        return Err(format!(
            "modelDescription.xml has {} problem(s):\n{}",
            problems.len(),
            list.join("\n")
        )
        .into());
    }
    let identifier = md
        .co_simulation
        .as_ref()
        .map(|cs| cs.common.model_identifier.as_str());
    match identifier {
        Some(id) if is_identifier(id) => {}
        _ => return Err(format!("modelIdentifier {identifier:?} is not a C identifier").into()),
    }
    if md.model_name.is_empty()
        || md.model_name.contains(['/', '\\'])
        || md.model_name.starts_with('.')
    {
        return Err(format!("modelName {:?} cannot name a file in dist/", md.model_name).into());
    }
    Ok(md)
}

/// `modelIdentifier` names the shared library and prefixes C symbols: it must be a C identifier.
fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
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
    fn identifiers() {
        assert!(is_identifier("InputShaper"));
        assert!(is_identifier("_a1"));
        assert!(!is_identifier("1a"));
        assert!(!is_identifier("a-b"));
        assert!(!is_identifier(""));
    }

    #[test]
    fn a_description_that_does_not_parse_is_an_error() {
        assert!(checked_description("<fmiModelDescription").is_err());
    }
}
