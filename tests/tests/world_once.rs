//! The packaged loop's obstacle world is given once (`dist/ClosedLoop/ClosedLoop.ssv`, bound by both
//! components), both FMUs declare it a parameter their peers must agree on, and the master refuses
//! the loop when the two were given different worlds; `*.world` gives a run's world to both at once.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use acts_test_support::{cosim, dist};
use co_sim_master::system::System;
use co_sim_master::{session, LoadOptions};

fn checked(system: &System) -> Result<(), String> {
    let fmus = session::load_fmus(system, &LoadOptions::default()).unwrap();
    session::check(system, &fmus)
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn the_loop_refuses_two_worlds_and_takes_one_for_both() {
    let ssd = dist::closed_loop_file("ClosedLoop.ssd");
    let ssv = dist::closed_loop_file("ClosedLoop.ssv");
    let text = std::fs::read_to_string(&ssd).unwrap();
    assert!(
        !text.contains("default.json"),
        "the world is written in ClosedLoop.ssv only"
    );
    assert_eq!(text.matches("source=\"ClosedLoop.ssv\"").count(), 2);
    assert!(std::fs::read_to_string(&ssv)
        .unwrap()
        .contains("default.json"));

    let (system, _unpacked) = cosim::read(&ssd);
    checked(&system).unwrap();

    let mut one_side = system.clone();
    cosim::set_start(&mut one_side, "plant", "world", "columns.json");
    let e = checked(&one_side).unwrap_err();
    for expected in [
        "components \"plant\" and \"controller\" must agree on parameter \"world\"",
        "plant.world = \"columns.json\" (given on the command line)",
        "controller.world = \"default.json\" (bound at",
    ] {
        assert!(e.contains(expected), "'{expected}' not in:\n{e}");
    }

    let mut both = system.clone();
    cosim::set_start(&mut both, "*", "world", "columns.json");
    checked(&both).unwrap();
}
