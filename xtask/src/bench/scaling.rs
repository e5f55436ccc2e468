//! Issue 11's growth in m: which formation sizes this project builds, built apart from `dist/`, why
//! the other one of the table (m = 4) cannot be built, and the check that a run at another
//! m flew the loop it should.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use acts_interface::geometry::{
    ELEVATION_NOMINAL, GRAVITY, PAYLOAD_MASS, TENSION_MAX, TENSION_MIN,
};
use acts_interface::signals;
use acts_interface::world::World;

use crate::closed_loop::{self, PLANT};
use crate::process::{cargo, run};
use crate::workspace::Workspace;
use crate::Result;

/// The m of issue 11's table that `interface/build.rs` accepts (`M_MIN..=M_MAX`, 6..=16); m = 16
/// flies `geometry::LAYOUT_RINGS` (odd cables on the box's bottom edge: the quadrotors of 12-cable
/// layout would overlap).
pub const MEASURED: [usize; 4] = [6, 8, 12, 16];

/// The m of issue 11's table that no valid formation exists for, and why.
pub const EXCLUDED: [(usize, &str); 1] = [(
    4,
    "4 cables give the 6 x m wrench matrix of Eq. 21 rank 4 at most: the tension distribution \
     (Eq. 37-42) cannot make an arbitrary payload wrench (force and moment), so the controller \
     needs m >= 6 (the paper's Fig. 8 system of 4 robots controls the payload's position only, \
     n = 3)",
)];

/// How far a run at any m may end from the world's start (m): the closed-loop test's hover bound
/// (tests/tests/closed_loop.rs; the payload settles about 3.5 cm low, the anchors being 5 cm below
/// the quadrotors' centres of mass).
const HOLD_M: f64 = 0.05;
/// How far the cables' summed tension may be from what holds the payload at the nominal elevation,
/// m_P g / sin(eta_0) (N, any m): a fraction of it.
const WEIGHT_SHARE: f64 = 0.05;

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

/// Fails unless a run at m (the payload position and the m tensions at its end, `final_values`)
/// held the payload where the system starts, within [`HOLD_M`], on cables inside the bounds of
/// Eq. 22 that together carry its weight (within [`WEIGHT_SHARE`]): a formation that collided,
/// slackened a cable or dropped the payload is not a row of the table.
pub fn holds_the_start(id: &str, m: usize, final_values: &BTreeMap<String, f64>) -> Result<()> {
    let value = |name: String| {
        let key = format!("{PLANT}.{name}");
        final_values
            .get(&key)
            .copied()
            .ok_or(format!("{id}: {key} not recorded"))
    };
    let start = World::default_world()
        .map_err(|e| format!("the default world: {e}"))?
        .start
        .position;
    let mut d2 = 0.0;
    for (k, s) in start.iter().enumerate() {
        d2 += (value(signals::payload_position(k))? - s).powi(2);
    }
    let mut sum = 0.0;
    for i in 0..m {
        let t = value(signals::cable_tension(i))?;
        if !(TENSION_MIN..=TENSION_MAX).contains(&t) {
            return Err(format!("{id}: cable {} ends at {t} N, outside the bounds", i + 1).into());
        }
        sum += t;
    }
    let carried = PAYLOAD_MASS * GRAVITY / ELEVATION_NOMINAL.sin();
    let d = d2.sqrt();
    if d > HOLD_M || (sum - carried).abs() > WEIGHT_SHARE * carried {
        return Err(format!(
            "{id}: the payload ends {d:.3} m from the start on {sum:.2} N of tension \
             ({carried:.2} N carry it): not the loop of the table"
        )
        .into());
    }
    Ok(())
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// The world's start and the hover share of every cable, moved by `dz` (m) and `dt` (N each).
    fn ending(m: usize, dz: f64, dt: f64) -> BTreeMap<String, f64> {
        let start = World::default_world().unwrap().start.position;
        let mut v = BTreeMap::new();
        for (k, s) in start.iter().enumerate() {
            let x = if k == 2 { s + dz } else { *s };
            v.insert(format!("{PLANT}.{}", signals::payload_position(k)), x);
        }
        let share = PAYLOAD_MASS * GRAVITY / ELEVATION_NOMINAL.sin() / m as f64;
        for i in 0..m {
            v.insert(format!("{PLANT}.{}", signals::cable_tension(i)), share + dt);
        }
        v
    }

    #[test]
    fn a_run_that_holds_the_payload_passes_and_one_that_does_not_fails() {
        assert!(holds_the_start("x", 16, &ending(16, -0.035, 0.0)).is_ok());
        assert!(holds_the_start("x", 16, &ending(16, -0.2, 0.0)).is_err());
        assert!(holds_the_start("x", 16, &ending(16, 0.0, 0.5)).is_err());
        let mut slack = ending(16, 0.0, 0.0);
        slack.insert(format!("{PLANT}.{}", signals::cable_tension(3)), 0.0);
        assert!(holds_the_start("x", 16, &slack).is_err());
        assert!(holds_the_start("x", 16, &ending(12, 0.0, 0.0)).is_err());
    }
}
