//! What `cargo xtask test` prepares for the replay's browser test (`tests/python/test_replay.py`):
//! Debian's `chromium` and `chromium-driver`, installed with apt-get when missing (as root, as in CI;
//! like the venv, so that a fresh machine runs the suite with one command), and the replay page of
//! a short closed-loop run (`target/replay/test/closed-loop-8s.html`).

use std::path::{Path, PathBuf};
use std::process::Command;

use acts_interface::M;

use crate::closed_loop;
use crate::loop_summary::Table;
use crate::process::run;
use crate::workspace::Workspace;
use crate::{replay, Result};

pub const CHROMIUM: &str = "/usr/bin/chromium";
pub const CHROMEDRIVER: &str = "/usr/bin/chromedriver";
/// The run of the page: hover 3 s, then +x at 0.3 m/s (operator-scripts/translate-and-yaw.csv).
const STOP_TIME: &str = "8";

/// Installs chromium and its WebDriver unless both are there.
pub fn ensure_chromium() -> Result<()> {
    if Path::new(CHROMIUM).exists() && Path::new(CHROMEDRIVER).exists() {
        println!("{CHROMIUM} and {CHROMEDRIVER} present");
        return Ok(());
    }
    let install = "apt-get install -y chromium chromium-driver";
    if !is_root() {
        return Err(format!(
            "{CHROMIUM} or {CHROMEDRIVER} missing: the replay's browser test needs Debian's chromium; \
             run `{install}` as root (cargo xtask test does it when run as root)"
        )
        .into());
    }
    run(Command::new("apt-get").args(["update", "-qq"]))?;
    run(Command::new("apt-get")
        .env("DEBIAN_FRONTEND", "noninteractive")
        .args(["install", "-y", "-qq", "chromium", "chromium-driver"]))?;
    for needed in [CHROMIUM, CHROMEDRIVER] {
        if !Path::new(needed).exists() {
            return Err(format!("`{install}` did not install {needed}").into());
        }
    }
    Ok(())
}

/// Effective uid 0, read from /proc (no libc binding for one number).
fn is_root() -> bool {
    std::fs::read_to_string("/proc/self/status").is_ok_and(|status| {
        status
            .lines()
            .find_map(|l| l.strip_prefix("Uid:"))
            .and_then(|ids| ids.split_whitespace().nth(1))
            == Some("0")
    })
}

/// Runs the closed loop for a few seconds with the scripted operator and writes its replay page.
pub fn replay_page(ws: &Workspace) -> Result<PathBuf> {
    let dir = ws.target_dir.join("replay").join("test");
    std::fs::create_dir_all(&dir)?;
    let csv = dir.join("closed-loop-8s.csv");
    let mut columns = Vec::new();
    replay::add_columns(&mut columns, M);
    run(Command::new(ws.build_cosim()?)
        .arg("run")
        .arg(closed_loop::ssd_path(&ws.dist_dir()))
        .arg("--input")
        .arg(
            ws.root
                .join("operator-scripts")
                .join("translate-and-yaw.csv"),
        )
        .args(["--algorithm", "gauss-seidel", "--stop-time", STOP_TIME])
        .arg("--output")
        .arg(&csv)
        .arg("--output-variables")
        .arg(columns.join(",")))?;
    let world = replay::load_world(ws, closed_loop::WORLD)?;
    let page = csv.with_extension("html");
    replay::write(ws, &Table::read(&csv)?, &world, "closed-loop-8s", &page)?;
    Ok(page)
}
