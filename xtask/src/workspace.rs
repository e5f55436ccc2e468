//! The workspace as `cargo metadata --format-version 1 --no-deps` describes it: its root, its target
//! directory and its FMU crates.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::process::cargo;
use crate::Result;

/// A workspace package whose Cargo.toml has a `[package.metadata.fmu]` table.
#[derive(Clone, Debug, PartialEq)]
pub struct FmuCrate {
    /// The package name, for `cargo build -p`.
    pub package: String,
    /// The cdylib target's name (hyphens already replaced by cargo): the library is `lib<lib_name>.so`.
    pub lib_name: String,
    /// `resources = "<dir>"` of the metadata table, resolved against the crate's directory.
    pub resources: Option<PathBuf>,
}

#[derive(Clone, Debug)]
pub struct Workspace {
    pub root: PathBuf,
    pub target_dir: PathBuf,
    pub fmus: Vec<FmuCrate>,
    /// Where `cargo xtask dist` packages: `dist/` at the root unless [`Workspace::with_dist_dir`].
    dist: PathBuf,
}

#[derive(Deserialize)]
struct Metadata {
    workspace_root: PathBuf,
    target_directory: PathBuf,
    packages: Vec<Package>,
}

#[derive(Deserialize)]
struct Package {
    name: String,
    manifest_path: PathBuf,
    #[serde(default)]
    metadata: Option<PackageMetadata>,
    targets: Vec<Target>,
}

#[derive(Deserialize)]
struct PackageMetadata {
    fmu: Option<FmuMetadata>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FmuMetadata {
    resources: Option<PathBuf>,
}

#[derive(Deserialize)]
struct Target {
    name: String,
    kind: Vec<String>,
}

impl Workspace {
    /// Asks cargo for the workspace this process runs in.
    pub fn load() -> Result<Workspace> {
        let out = cargo()
            .args(["metadata", "--format-version", "1", "--no-deps"])
            .output()?;
        if !out.status.success() {
            let stderr = String::from_utf8_lossy(&out.stderr);
            return Err(format!("cargo metadata failed: {stderr}").into());
        }
        Self::from_metadata_json(&out.stdout)
    }

    /// Parses `cargo metadata` output; FMU crates come sorted by package name.
    pub fn from_metadata_json(json: &[u8]) -> Result<Workspace> {
        let meta: Metadata = serde_json::from_slice(json)?;
        let mut fmus = Vec::new();
        for package in meta.packages {
            let Some(fmu) = package.metadata.and_then(|m| m.fmu) else {
                continue;
            };
            fmus.push(fmu_crate(
                &package.name,
                &package.manifest_path,
                &package.targets,
                fmu,
            )?);
        }
        fmus.sort_by(|a, b| a.package.cmp(&b.package));
        Ok(Workspace {
            dist: meta.workspace_root.join("dist"),
            root: meta.workspace_root,
            target_dir: meta.target_directory,
            fmus,
        })
    }

    /// Builds the `cosim` binary (release); returns its path.
    pub fn build_cosim(&self) -> crate::Result<PathBuf> {
        self.build_bin("co-sim-master", "cosim")
    }

    /// Builds the binaries a sweep runs (`sweeps/`): `cosim` and the interface's `disturbances`
    /// (release); returns their paths.
    pub fn build_sweep_tools(&self) -> crate::Result<(PathBuf, PathBuf)> {
        Ok((
            self.build_cosim()?,
            self.build_bin("acts-interface", "disturbances")?,
        ))
    }

    fn build_bin(&self, package: &str, bin: &str) -> crate::Result<PathBuf> {
        crate::process::run(crate::process::cargo().current_dir(&self.root).args([
            "build",
            "--release",
            "-p",
            package,
            "--bin",
            bin,
        ]))?;
        Ok(self.target_dir.join("release").join(bin))
    }

    /// `dist/` at the workspace root, or the directory given to [`Workspace::with_dist_dir`].
    pub fn dist_dir(&self) -> PathBuf {
        self.dist.clone()
    }

    /// The same workspace packaging into `dir` (`cargo xtask dist --out <dir>`: the benchmark's
    /// builds at other m keep their FMUs apart from `dist/`).
    pub fn with_dist_dir(self, dir: PathBuf) -> Workspace {
        Workspace { dist: dir, ..self }
    }

    /// The release library of an FMU crate, as `cargo xtask dist`'s zigbuild leaves it (the target's
    /// own directory: crate::portable).
    pub fn release_library(&self, fmu: &FmuCrate) -> PathBuf {
        self.target_dir
            .join(crate::portable::TARGET)
            .join("release")
            .join(format!("lib{}.so", fmu.lib_name))
    }
}

fn fmu_crate(
    name: &str,
    manifest: &Path,
    targets: &[Target],
    fmu: FmuMetadata,
) -> Result<FmuCrate> {
    let lib = targets
        .iter()
        .find(|t| t.kind.iter().any(|k| k == "cdylib"))
        .ok_or_else(|| {
            format!("FMU crate {name} has no cdylib target (crate-type = [\"cdylib\"])")
        })?;
    let crate_dir = manifest
        .parent()
        .ok_or_else(|| format!("manifest path {} has no parent", manifest.display()))?;
    Ok(FmuCrate {
        package: name.to_string(),
        lib_name: lib.name.clone(),
        resources: fmu.resources.map(|r| crate_dir.join(r)),
    })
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

    const METADATA: &str = r#"{
      "workspace_root": "/ws", "target_directory": "/ws/target",
      "packages": [
        {"name": "zeta-fmu", "manifest_path": "/ws/z/Cargo.toml", "metadata": {"fmu": {"resources": "res"}},
         "targets": [{"name": "zeta_fmu", "kind": ["cdylib"]}]},
        {"name": "plain", "manifest_path": "/ws/p/Cargo.toml", "metadata": null,
         "targets": [{"name": "plain", "kind": ["lib"]}]},
        {"name": "alpha-fmu", "manifest_path": "/ws/a/Cargo.toml", "metadata": {"fmu": {}},
         "targets": [{"name": "alpha_fmu", "kind": ["cdylib"]}]}
      ]}"#;

    #[test]
    fn finds_fmu_crates_sorted_with_resources_resolved() {
        let ws = Workspace::from_metadata_json(METADATA.as_bytes()).unwrap();
        let names: Vec<_> = ws.fmus.iter().map(|f| f.package.as_str()).collect();
        assert_eq!(names, ["alpha-fmu", "zeta-fmu"]);
        assert_eq!(ws.fmus[0].resources, None);
        assert_eq!(ws.dist_dir(), PathBuf::from("/ws/dist"));
        let elsewhere = ws.clone().with_dist_dir(PathBuf::from("/tmp/d"));
        assert_eq!(elsewhere.dist_dir(), PathBuf::from("/tmp/d"));
        assert_eq!(ws.fmus[1].resources, Some(PathBuf::from("/ws/z/res")));
        assert_eq!(
            ws.release_library(&ws.fmus[1]),
            PathBuf::from("/ws/target/x86_64-unknown-linux-gnu/release/libzeta_fmu.so")
        );
    }

    #[test]
    fn an_fmu_crate_without_cdylib_is_an_error() {
        let json = METADATA.replace(r#"["cdylib"]"#, r#"["lib"]"#);
        let err = Workspace::from_metadata_json(json.as_bytes()).unwrap_err();
        assert!(err.to_string().contains("no cdylib target"), "{err}");
    }

    #[test]
    fn a_misspelt_metadata_key_is_an_error() {
        let json = METADATA.replace(r#""resources": "res""#, r#""resource": "res""#);
        assert!(Workspace::from_metadata_json(json.as_bytes()).is_err());
    }

    #[test]
    fn this_workspace_has_the_input_shaper() {
        let ws = Workspace::load().unwrap();
        assert!(ws.fmus.iter().any(|f| f.package == "input-shaper-fmu"));
        assert!(ws.root.join("Cargo.toml").is_file());
    }
}
