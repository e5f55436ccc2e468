//! The closed loop in one process: SharedController (fmu-controller) and CablePlant (fmu-plant),
//! each driven through the export layer (`fmi_export::harness`, the FMI functions on a real
//! instance) and coupled by the interface's names at every communication point, Gauss-Seidel as
//! the master runs the packaged loop: plant outputs -> controller inputs, controller outputs (a
//! feedthrough of its measured inputs) -> plant inputs, then both step.
//!
//! Both FMUs run at their defaults, which agree: the same world (`default.json`), the plant in
//! equilibrium (`start.hover_attitude`). They must be given the same world: when the plant had no
//! obstacles and started at (0, 0, 2) by default, inside the controller's default transversal bar,
//! the obstacle potential drove the anchor references at up to 3 m/s from t = 0 (first thrusts
//! 7.4 N against 9.25 N of statics, then slack cables and snaps of 75-250 N). Here the loop holds
//! every tension in about [2.5, 2.8] N; the payload settles a few cm low (the anchors sit 5 cm
//! below the centres of mass the controller tracks: Assumption 1 violated).
//! `closed_loop.rs` runs the same loop through the master and the packaged FMUs.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::{signals as sig, M};
use fmi_export::harness::{Harness, Step};
use fmu_controller::shared::SharedControllerFmu;
use fmu_plant::CablePlantFmu;

/// Communication step (s), the controller's sample time.
const H: f64 = 0.002;
const STEPS: usize = 2500;

/// Value references of one direction of the coupling: (source's outputs, target's inputs).
struct Wires {
    from: Vec<u32>,
    to: Vec<u32>,
    values: Vec<f64>,
}

impl Wires {
    fn new<A: fmi_export::Model, B: fmi_export::Model>(
        from: &Harness<A>,
        to: &Harness<B>,
        names: &[String],
    ) -> Wires {
        Wires {
            from: from.value_references(names).unwrap(),
            to: to.value_references(names).unwrap(),
            values: vec![0.0; names.len()],
        }
    }

    fn carry<A: fmi_export::Model, B: fmi_export::Model>(
        &mut self,
        from: &mut Harness<A>,
        to: &mut Harness<B>,
    ) {
        from.get_reals(&self.from, &mut self.values).unwrap();
        to.set_reals(&self.to, &self.values).unwrap();
    }
}

fn names(signals: &[sig::Signal]) -> Vec<String> {
    signals.iter().map(|s| s.name.clone()).collect()
}

#[test]
fn controller_holds_the_plant_in_hover() {
    let mut plant = Harness::<CablePlantFmu>::instantiate("plant", None).unwrap();
    let mut ctrl = Harness::<SharedControllerFmu>::instantiate("controller", None).unwrap();
    let mut state = Wires::new(&plant, &ctrl, &names(&sig::measured_state(M)));
    let mut commands = Wires::new(&ctrl, &plant, &names(&sig::actuator_commands(M)));
    let mut couple = |plant: &mut Harness<CablePlantFmu>, ctrl: &mut Harness<_>| {
        state.carry(plant, ctrl);
        commands.carry(ctrl, plant);
    };
    plant.setup_experiment(0.0, None).unwrap();
    ctrl.setup_experiment(0.0, None).unwrap();
    plant.enter_initialization_mode().unwrap();
    ctrl.enter_initialization_mode().unwrap();
    // Both FMUs left at their defaults: the same world (default.json, start at rest at
    // (15, 0, 4), obstacles 5 m away or more), the plant in equilibrium (start.hover_attitude).
    assert_eq!(plant.string("world").unwrap(), "default.json");
    assert_eq!(ctrl.string("world").unwrap(), "default.json");
    couple(&mut plant, &mut ctrl);
    plant.exit_initialization_mode().unwrap();
    ctrl.exit_initialization_mode().unwrap();
    let tension: Vec<String> = (0..M).map(sig::cable_tension).collect();
    let tension = plant.value_references(&tension).unwrap();
    let mut tensions = vec![0.0; M];
    let z0 = plant.real("truth.payload.p[3]").unwrap();
    let (mut t_min, mut t_max) = (f64::INFINITY, 0.0f64);
    for k in 0..STEPS {
        let t = k as f64 * H;
        couple(&mut plant, &mut ctrl);
        assert_eq!(plant.do_step(t, H).unwrap(), Step::Completed);
        assert_eq!(ctrl.do_step(t, H).unwrap(), Step::Completed);
        if k > 250 {
            plant.get_reals(&tension, &mut tensions).unwrap();
            for x in &tensions {
                t_min = t_min.min(*x);
                t_max = t_max.max(*x);
            }
        }
        if k % 250 == 0 {
            println!(
                "t = {t:.2}: payload z {:.4}, tensions in [{t_min:.3}, {t_max:.3}]",
                plant.real("truth.payload.p[3]").unwrap()
            );
        }
    }
    let z = plant.real("truth.payload.p[3]").unwrap();
    println!("tensions after 0.5 s in [{t_min:.3}, {t_max:.3}] N, payload z {z:.4} (start {z0})");
    assert!((z - z0).abs() < 0.05);
    assert!(
        t_min >= 0.1 && t_max <= 10.0,
        "tensions in [{t_min}, {t_max}]"
    );
}
