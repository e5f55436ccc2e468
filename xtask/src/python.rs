//! The project's Python venv at `target/py-venv`, with the pinned tools of `tests/python/requirements.txt`
//! (fmpy, libcosimpy, pythonfmu, pytest). Made by `python3 -m venv`, so a fresh machine needs only a
//! Python 3 with the venv module and access to PyPI.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::process::{describe, run};
use crate::workspace::Workspace;
use crate::Result;

/// Records which requirements the venv was last installed from.
const STAMP: &str = "acts-requirements.txt";

pub struct Venv {
    dir: PathBuf,
}

impl Venv {
    /// The venv's interpreter (the venv's own path, not the symlink target, so the venv stays active).
    pub fn python(&self) -> PathBuf {
        self.bin().join("python")
    }

    /// A command running `python` of the venv.
    pub fn command(&self) -> Command {
        Command::new(self.python())
    }

    /// A command running an installed console script of the venv (e.g. `pythonfmu`).
    pub fn script(&self, name: &str) -> Command {
        Command::new(self.bin().join(name))
    }

    /// The venv's `bin` directory (its interpreter and console scripts).
    pub fn bin(&self) -> PathBuf {
        self.dir.join("bin")
    }

    /// Creates the venv if it is missing or broken and installs the pinned requirements. With `fast`,
    /// pip is skipped when the venv was last installed from exactly the current requirements.
    pub fn ensure(ws: &Workspace, fast: bool) -> Result<Venv> {
        let venv = Venv {
            dir: ws.target_dir.join("py-venv"),
        };
        let requirements = requirements_file(&ws.root);
        let wanted = std::fs::read_to_string(&requirements)
            .map_err(|e| format!("cannot read {}: {e}", requirements.display()))?;
        if !venv.works() {
            if venv.dir.exists() {
                std::fs::remove_dir_all(&venv.dir)?;
            }
            let python3 = std::env::var_os("PYTHON3").unwrap_or_else(|| "python3".into());
            run(Command::new(python3).arg("-m").arg("venv").arg(&venv.dir))?;
        }
        let stamp = venv.dir.join(STAMP);
        let installed = std::fs::read_to_string(&stamp).unwrap_or_default();
        if fast && installed == wanted {
            println!(
                "venv {} already has {}",
                venv.dir.display(),
                requirements.display()
            );
            return Ok(venv);
        }
        run(venv
            .command()
            .args([
                "-m",
                "pip",
                "install",
                "--disable-pip-version-check",
                "--quiet",
                "-r",
            ])
            .arg(&requirements))?;
        std::fs::write(&stamp, wanted)?;
        Ok(venv)
    }

    fn works(&self) -> bool {
        let mut probe = self.command();
        probe.args(["-c", "import sys; sys.exit(sys.prefix == sys.base_prefix)"]);
        match probe.output() {
            Ok(out) => out.status.success(),
            Err(e) => {
                if self.dir.exists() {
                    println!(
                        "venv {} is broken ({}: {e}): making it again",
                        self.dir.display(),
                        describe(&probe)
                    );
                }
                false
            }
        }
    }
}

pub fn requirements_file(root: &Path) -> PathBuf {
    root.join("tests").join("python").join("requirements.txt")
}
