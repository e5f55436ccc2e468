//! What the plant serves once initialized (docs/interface.md, "Initialization"): the system at rest
//! at the world's start pose in the default formation, quaternions in (w, x, y, z) order.

use super::results::{self, Results};
use super::{ports, PlantCheck, Violation};
use crate::system::System;
use acts_interface::task::angle_difference;
use acts_interface::{Geometry, World, M};

pub const INITIALIZATION: &str = "Initialization";

/// Anchors may sit this far from the default formation's (m): a plant may model the anchor offset
/// below the centre of mass (CablePlant: 5 cm) or not.
const ANCHOR_TOLERANCE: f64 = 0.1;
const POSE_TOLERANCE: f64 = 1e-3;

pub fn check(c: &PlantCheck<'_>) -> Vec<Violation> {
    let v = |m: String| vec![Violation::new(INITIALIZATION, m)];
    let world = match World::resolve(c.world, None) {
        Ok(w) => w,
        Err(e) => return v(format!("world {:?}: {e}", c.world)),
    };
    let name = "plant";
    let mut system = System::single(c.plant.to_path_buf(), name);
    system.start_values.push(c.world_for(name));
    let names: Vec<String> = ports::measured_state()
        .into_iter()
        .map(|p| p.name)
        .collect();
    let r = match results::run(&system, &c.load, 0.002, 0.002, names.clone()) {
        Ok(r) => r,
        Err(e) => return v(format!("the plant alone does not initialize: {e}")),
    };
    let mut found = Vec::new();
    for n in &names {
        if !r.col(n).first().is_some_and(|x| x.is_finite()) {
            found.push(Violation::new(
                INITIALIZATION,
                format!("{n} is not a finite number after initialization"),
            ));
        }
    }
    if found.is_empty() {
        found.extend(pose(&r, &world));
    }
    found
}

fn first(r: &Results, name: &str) -> f64 {
    r.col(name).first().copied().unwrap_or(f64::NAN)
}

fn vector<const N: usize>(r: &Results, name: impl Fn(usize) -> String) -> [f64; N] {
    std::array::from_fn(|k| first(r, &name(k)))
}

/// The start pose and formation of `world`, against what the plant serves.
fn pose(r: &Results, world: &World) -> Vec<Violation> {
    use acts_interface::signals as sig;
    let mut found = Vec::new();
    let mut bad = |m: String| found.push(Violation::new(INITIALIZATION, m));
    let (p0, yaw) = (world.start.position, world.start.yaw);
    let p: [f64; 3] = vector(r, sig::payload_position);
    if distance(&p, &p0) > POSE_TOLERANCE {
        bad(format!(
            "payload.p is {p:?}; the world's start position is {p0:?}"
        ));
    }
    let q: [f64; 4] = vector(r, sig::payload_quaternion);
    let want = [(yaw / 2.0).cos(), 0.0, 0.0, (yaw / 2.0).sin()];
    let same = |s: f64| {
        q.iter()
            .zip(&want)
            .all(|(a, b)| (a - s * b).abs() < POSE_TOLERANCE)
    };
    if !(same(1.0) || same(-1.0)) {
        bad(format!(
            "payload.q is {q:?}; the world's start yaw {yaw} rad is {want:?} in the contract's (w, x, y, z) order{}",
            if (q[3].abs() - want[0].abs()).abs() < POSE_TOLERANCE { " (is the order (x, y, z, w)?)" } else { "" }
        ));
    }
    let (c, s) = (yaw.cos(), yaw.sin());
    let anchors = Geometry::nominal(M).anchors_in_payload_frame();
    for (i, a) in anchors.iter().enumerate() {
        let expected = [
            p0[0] + c * a[0] - s * a[1],
            p0[1] + s * a[0] + c * a[1],
            p0[2] + a[2],
        ];
        let at: [f64; 3] = vector(r, |k| sig::quad_position(i, k));
        if distance(&at, &expected) > ANCHOR_TOLERANCE {
            bad(format!(
                "quad[{}].p is {at:?}; the default formation puts its anchor at {expected:?}",
                i + 1
            ));
        }
        let [w, x, y, z]: [f64; 4] = vector(r, |k| sig::quad_quaternion(i, k));
        let quad_yaw = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
        let up = 1.0 - 2.0 * (x * x + y * y);
        if angle_difference(quad_yaw, yaw).abs() > 5f64.to_radians()
            || up < 30f64.to_radians().cos()
        {
            bad(format!(
                "quad[{}].q is {:?}: yaw {:.1} deg (the payload's is {:.1} deg), body z {:.0} deg from vertical; is the order (w, x, y, z)?",
                i + 1,
                [w, x, y, z],
                quad_yaw.to_degrees(),
                yaw.to_degrees(),
                up.clamp(-1.0, 1.0).acos().to_degrees()
            ));
        }
    }
    found
}

fn distance(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}
