//! The plant with the project's controller (docs/interface.md, "Hover with SharedController"):
//! wired as `dist/ClosedLoop/ClosedLoop.ssd` wires them, both given the same world, the payload must
//! hold its start pose and, where the plant measures them, the tensions stay in Eq. 22's bounds.

use super::results;
use super::{ports, PlantCheck, Violation};
use crate::system::{Component, Connection, Origin, System};
use acts_interface::geometry::{TENSION_MAX, TENSION_MIN};
use acts_interface::{signals as sig, World, M};
use model_description::ModelDescription;
use std::path::Path;

pub const HOVER: &str = "Hover with SharedController";

/// How far the payload may drift from its start position (m) and tilt (deg) while hovering.
const DRIFT_MAX: f64 = 0.1;
const TILT_MAX_DEG: f64 = 2.0;
/// Tensions are judged after the first 0.1 s (a plant may report 0 N before its first step).
const SETTLE: f64 = 0.1;

pub fn check(c: &PlantCheck<'_>, plant: &ModelDescription, controller: &Path) -> Vec<Violation> {
    let v = |m: String| vec![Violation::new(HOVER, m)];
    let Ok(world) = World::resolve(c.world, None) else {
        return Vec::new(); // reported by the initialization check
    };
    let system = closed_loop(c, controller);
    let tensions: Vec<String> = (0..M)
        .map(sig::cable_tension)
        .filter(|n| plant.variable_by_name(n).is_some())
        .map(|n| format!("plant.{n}"))
        .collect();
    let mut recorded: Vec<String> = (0..3)
        .map(|k| format!("plant.{}", sig::payload_position(k)))
        .chain((0..4).map(|k| format!("plant.{}", sig::payload_quaternion(k))))
        .collect();
    recorded.extend(tensions.iter().cloned());
    let r = match results::run(&system, &c.load, c.hover_seconds, 0.002, recorded) {
        Ok(r) => r,
        Err(e) => return v(format!("the loop with the controller does not run: {e}")),
    };
    if !r.end.is_success() {
        return v(format!("the loop with the controller stopped: {:?}", r.end));
    }
    let mut found = Vec::new();
    let time = r.col("time");
    let p0 = world.start.position;
    let mut drift: f64 = 0.0;
    let mut tilt: f64 = 0.0;
    for j in 0..time.len() {
        let at = |name: String| r.col(&name).get(j).copied().unwrap_or(f64::NAN);
        let d: f64 = p0
            .iter()
            .enumerate()
            .map(|(k, x0)| (at(format!("plant.{}", sig::payload_position(k))) - x0).powi(2))
            .sum::<f64>()
            .sqrt();
        let [x, y] = [1, 2].map(|k| at(format!("plant.{}", sig::payload_quaternion(k))));
        let up = 1.0 - 2.0 * (x * x + y * y);
        drift = drift.max(if d.is_nan() { f64::INFINITY } else { d });
        tilt = tilt.max(up.clamp(-1.0, 1.0).acos().to_degrees());
    }
    if drift > DRIFT_MAX || tilt > TILT_MAX_DEG {
        found.push(Violation::new(
            HOVER,
            format!(
                "hovering {} s the payload drifted {drift:.3} m and tilted {tilt:.2} deg (at most {DRIFT_MAX} m, {TILT_MAX_DEG} deg)",
                c.hover_seconds
            ),
        ));
    }
    for n in &tensions {
        let out = time
            .iter()
            .zip(r.col(n))
            .filter(|(t, _)| **t >= SETTLE)
            .find(|(_, x)| !(TENSION_MIN - 1e-9..=TENSION_MAX).contains(*x));
        if let Some((t, x)) = out {
            found.push(Violation::new(
                HOVER,
                format!("{n} reads {x} N at t = {t} s while hovering, outside [{TENSION_MIN}, {TENSION_MAX}] N"),
            ));
        }
    }
    found
}

/// Plant and controller wired output to input by the contract's names, both given the world.
fn closed_loop(c: &PlantCheck<'_>, controller: &Path) -> System {
    let component = |name: &str, source: &Path| Component {
        name: name.into(),
        source: source.to_path_buf(),
        step_multiple: 1,
        connectors: Vec::new(),
        origin: Origin::default(),
    };
    let wire = |from: &str, to: &str, name: String| Connection {
        start_element: from.into(),
        start_connector: name.clone(),
        end_element: to.into(),
        end_connector: name,
        transformation: None,
        suppress_unit_conversion: false,
        origin: Origin::default(),
    };
    let connections = ports::measured_state()
        .into_iter()
        .map(|p| wire("plant", "controller", p.name))
        .chain(
            ports::commands()
                .into_iter()
                .map(|p| wire("controller", "plant", p.name)),
        )
        .collect();
    System {
        name: "check-plant".into(),
        components: vec![
            component("plant", c.plant),
            component("controller", controller),
        ],
        connections,
        start_values: vec![c.world_for("plant"), c.world_for("controller")],
        ..System::default()
    }
}
