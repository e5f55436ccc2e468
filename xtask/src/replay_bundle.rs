//! The replay page's script: `replay/src/main.js` (an ES module importing three.js) bundled by esbuild
//! into one IIFE, so that the page needs nothing from the network. three and esbuild come from the
//! npm registry at the versions of `replay/package-lock.json`, installed by `npm ci` into
//! `replay/node_modules/` once (again only when the lock changes).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use crate::process::run;
use crate::workspace::Workspace;
use crate::Result;

/// Beside the installed packages: the lock they were installed from.
const STAMP: &str = ".acts-package-lock.json";

/// The bundled viewer (minified JavaScript), built once per task.
pub fn viewer_script(ws: &Workspace) -> Result<&'static str> {
    static SCRIPT: OnceLock<String> = OnceLock::new();
    if let Some(script) = SCRIPT.get() {
        return Ok(script);
    }
    let script = build(ws)?;
    Ok(SCRIPT.get_or_init(|| script))
}

fn build(ws: &Workspace) -> Result<String> {
    let dir = ws.root.join("replay");
    let esbuild = ensure_node_modules(&dir)?;
    let out = ws.target_dir.join("replay").join("viewer.js");
    run(Command::new(esbuild)
        .current_dir(&dir)
        .args([
            "src/main.js",
            "--bundle",
            "--format=iife",
            "--minify",
            "--target=es2020",
            "--log-level=warning",
        ])
        .arg(format!("--outfile={}", out.display())))?;
    let script = std::fs::read_to_string(&out)
        .map_err(|e| format!("cannot read the bundle {}: {e}", out.display()))?;
    // Inlined in a <script> element, the text must not close it.
    if script.to_ascii_lowercase().contains("</script") {
        return Err(format!("{} contains </script: it cannot be inlined", out.display()).into());
    }
    Ok(script)
}

/// `npm ci` in `dir` unless its node_modules were installed from the current lock; returns esbuild.
fn ensure_node_modules(dir: &Path) -> Result<PathBuf> {
    let lock_path = dir.join("package-lock.json");
    let lock = std::fs::read_to_string(&lock_path)
        .map_err(|e| format!("cannot read {}: {e}", lock_path.display()))?;
    let modules = dir.join("node_modules");
    let esbuild = modules.join(".bin").join("esbuild");
    let stamp = modules.join(STAMP);
    if esbuild.exists() && std::fs::read_to_string(&stamp).is_ok_and(|s| s == lock) {
        return Ok(esbuild);
    }
    if Command::new("npm").arg("--version").output().is_err() {
        return Err(format!(
            "npm not found: the 3D replay bundles three.js with esbuild, installed from {} by \
             `npm ci`; install Node.js (>= 18) and npm (Debian: apt-get install nodejs npm)",
            lock_path.display()
        )
        .into());
    }
    // --ignore-scripts: esbuild's postinstall only checks the binary that its platform package
    // (@esbuild/linux-x64, in the lock) already holds; nothing else of the lock has scripts.
    run(Command::new("npm").current_dir(dir).args([
        "ci",
        "--ignore-scripts",
        "--no-audit",
        "--no-fund",
    ]))?;
    std::fs::write(&stamp, lock)?;
    Ok(esbuild)
}
