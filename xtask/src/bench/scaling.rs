//! Issue 11's growth in m: which formation sizes this project builds, built apart from `dist/`, and
//! why the others of the table (m = 4, 16) cannot be built.

use std::path::{Path, PathBuf};

use crate::closed_loop;
use crate::process::{cargo, run};
use crate::workspace::Workspace;
use crate::Result;

/// The m of issue 11's table that `interface/build.rs` accepts (`M_MIN..=M_MAX`, 6..=12).
pub const MEASURED: [usize; 3] = [6, 8, 12];

/// The m of issue 11's table that no valid formation exists for, and why (measured on the layouts of
/// `acts_interface::geometry`, docs/formation-layout.md).
pub const EXCLUDED: [(usize, &str); 2] = [
    (
        4,
        "4 cables give the 6 x m wrench matrix of Eq. 21 rank 4 at most: the tension distribution \
         (Eq. 37-42) cannot make an arbitrary payload wrench (force and moment), so the controller \
         needs m >= 6",
    ),
    (
        16,
        "16 quadrotors of 0.15 m hull radius do not fit around the 0.8 x 0.6 m payload on 1 m \
         cables: with LAYOUT_DENSE the closest anchors are 0.11 m apart at the nominal 45 deg \
         elevation (the hulls overlap at the start); no layout of the family (azimuth offset \
         -40..40 deg, gap shift -0.4..0.4, either heights) keeps them 0.3 m apart over the \
         commanded 25-70 deg (best 0.29 m)",
    ),
];

/// The target directory of the build at m (kept between runs: the next bench rebuilds only what
/// changed).
pub fn target_dir(ws: &Workspace, m: usize) -> PathBuf {
    ws.target_dir.join(format!("bench-m{m}"))
}

/// The closed loop's SSD built for m quadrotors: `dist/` for this build's m, else
/// `ACTS_QUADROTORS=<m> cargo run --release -p xtask -- dist --out target/bench-m<m>/dist` in its own
/// target directory (the SSD's signal names come from the interface built at that m, so xtask itself
/// is built at m; release, to share the FMUs' dependencies there).
pub fn system(ws: &Workspace, m: usize) -> Result<PathBuf> {
    if m == acts_interface::M {
        return Ok(closed_loop::ssd_path(&ws.dist_dir()));
    }
    let target = target_dir(ws, m);
    let dist = target.join("dist");
    run(cargo()
        .current_dir(&ws.root)
        .env("ACTS_QUADROTORS", m.to_string())
        .env("CARGO_TARGET_DIR", &target)
        .args(["run", "--release", "--quiet", "--package", "xtask"])
        .args(["--", "dist", "--out"])
        .arg(&dist))?;
    Ok(closed_loop::ssd_path(&dist))
}

/// Fails unless the SSD at `path` wires m quadrotors (connectors of quad[m], none of quad[m + 1]):
/// a stale or misbuilt system would put another m's cost in m's row.
pub fn check_m(path: &Path, m: usize) -> Result<()> {
    let ssd = std::fs::read_to_string(path)?;
    let has = |i: usize| ssd.contains(&format!("name=\"quad[{i}]."));
    if !has(m) || has(m + 1) {
        return Err(format!("{} is not a system of {m} quadrotors", path.display()).into());
    }
    Ok(())
}
