//! The first closed loop: SharedController (fmu-controller) and the plant, coupled by the
//! interface's names at every communication point (controller outputs are feedthrough of its
//! measured inputs, so the order is plant outputs -> controller -> plant inputs -> step both).
//!
//! Run with `cargo test -p fmu-plant --features closed-loop --test closed_loop -- --nocapture`.
//! Both FMUs run at their defaults, which agree: the same scenario (`default.json`), the plant in
//! equilibrium (`start.hover_attitude`). They must be given the same scenario: when the plant had no
//! obstacles and started at (0, 0, 2) by default, inside the controller's default transversal bar,
//! the obstacle potential drove the anchor references at up to 3 m/s from t = 0 (first thrusts
//! 7.4 N against 9.25 N of statics, then slack cables and snaps of 75-250 N). Here the loop holds
//! every tension in about [2.5, 2.8] N; the payload settles a few cm low (the anchors sit 5 cm
//! below the centres of mass the controller tracks: Assumption 1 violated).
//! The SSP test `tests/tests/closed_loop.rs` runs the same loop through the master and the FMUs.
#![cfg(feature = "closed-loop")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::{signals as sig, M};
use fmi_export::{Access, Context, LogLevel, Model, Variable};
use fmu_controller::shared::SharedControllerFmu;
use fmu_plant::CablePlantFmu;

fn logger(_: LogLevel, _: &str) {}

fn real_getter<T>(vars: &[Variable<T>], name: &str) -> usize {
    vars.iter()
        .position(|v| v.name == name && matches!(v.access, Access::Real { .. }))
        .unwrap_or_else(|| panic!("no Real {name}"))
}

fn get<T>(v: &Variable<T>, m: &T) -> f64 {
    match &v.access {
        Access::Real { get, .. } => get(m),
        _ => unreachable!(),
    }
}

fn set<T>(v: &Variable<T>, m: &mut T, x: f64) {
    match &v.access {
        Access::Real { set: Some(set), .. } => set(m, x),
        _ => panic!("{} is not settable", v.name),
    }
}

fn string<T>(vars: &[Variable<T>], m: &T, name: &str) -> String {
    match vars.iter().find(|v| v.name == name).map(|v| &v.access) {
        Some(Access::String { get, .. }) => get(m),
        _ => panic!("no String {name}"),
    }
}

#[test]
fn controller_holds_the_plant_in_hover() {
    let ctx = Context::new("loop", None, &logger);
    let pv = CablePlantFmu::variables();
    let cv = SharedControllerFmu::variables();
    let mut plant = CablePlantFmu::new(&ctx).unwrap();
    let mut ctrl = SharedControllerFmu::new(&ctx).unwrap();
    let state: Vec<(usize, usize)> = sig::measured_state(M)
        .iter()
        .map(|s| (real_getter(&pv, &s.name), real_getter(&cv, &s.name)))
        .collect();
    let commands: Vec<(usize, usize)> = sig::actuator_commands(M)
        .iter()
        .map(|s| (real_getter(&cv, &s.name), real_getter(&pv, &s.name)))
        .collect();
    let couple = |plant: &mut CablePlantFmu, ctrl: &mut SharedControllerFmu, t: f64| {
        plant.update_outputs(t).unwrap();
        for (p, c) in &state {
            set(&cv[*c], ctrl, get(&pv[*p], plant));
        }
        ctrl.update_outputs(t).unwrap();
        for (c, p) in &commands {
            set(&pv[*p], plant, get(&cv[*c], ctrl));
        }
    };
    // Both FMUs left at their defaults: the same scenario (default.json, start at rest at
    // (15, 0, 4), obstacles 5 m away or more), the plant in equilibrium (start.hover_attitude).
    assert_eq!(string(&pv, &plant, "scenario"), "default.json");
    assert_eq!(string(&cv, &ctrl, "scenario"), "default.json");
    couple(&mut plant, &mut ctrl, 0.0);
    plant.initialize(&ctx, 0.0).unwrap();
    ctrl.initialize(&ctx, 0.0).unwrap();
    let h = 0.002;
    let tension: Vec<usize> = (0..M)
        .map(|i| real_getter(&pv, &sig::cable_tension(i)))
        .collect();
    let z = real_getter(&pv, "truth.payload.p[3]");
    let z0 = get(&pv[z], &plant);
    let (mut t_min, mut t_max) = (f64::INFINITY, 0.0f64);
    for k in 0..2500 {
        let t = k as f64 * h;
        couple(&mut plant, &mut ctrl, t);
        plant.do_step(&ctx, t, h).unwrap();
        ctrl.do_step(&ctx, t, h).unwrap();
        if k > 250 {
            for i in &tension {
                let x = get(&pv[*i], &plant);
                t_min = t_min.min(x);
                t_max = t_max.max(x);
            }
        }
        if k % 250 == 0 {
            println!(
                "t = {t:.2}: payload z {:.4}, tensions in [{t_min:.3}, {t_max:.3}]",
                get(&pv[z], &plant)
            );
        }
    }
    println!(
        "tensions after 0.5 s in [{t_min:.3}, {t_max:.3}] N, payload z {:.4} (start {z0})",
        get(&pv[z], &plant)
    );
    assert!((get(&pv[z], &plant) - z0).abs() < 0.05);
    assert!(
        t_min >= 0.1 && t_max <= 10.0,
        "tensions in [{t_min}, {t_max}]"
    );
}
