//! The packaged loop's obstacle world is given once (`dist/ClosedLoop/ClosedLoop.ssv`, bound by both
//! components), both FMUs declare it a parameter their peers must agree on, and the master refuses
//! the loop when the two were given different worlds; `*.world` gives a run's world to both at once.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use acts_test_support::{cosim, dist};
use co_sim_master::master::End;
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

/// A world that cannot be found stops the run at initialization, and the master's error names the
/// FMU's own reason (its last error log line), not only the FMI function that failed.
#[test]
fn a_missing_world_fails_with_the_fmus_reason_in_the_masters_error() {
    let (mut system, _unpacked) = cosim::read(&dist::closed_loop_file("ClosedLoop.ssd"));
    cosim::set_start(&mut system, "*", "world", "no-such-world.json");
    let fmus = session::load_fmus(&system, &LoadOptions::default()).unwrap();
    let wiring = session::check(&system, &fmus).unwrap();
    let settings = session::default_settings(&system, &fmus, None, Some(0.01));
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("out.csv");
    let recording = co_sim_master::master::Recording {
        variables: None,
        csv: Some(&csv),
        inputs: None,
    };
    let summary =
        session::execute(&system, &fmus, &wiring, settings, &recording, &mut |_| {}).unwrap();
    let End::Failed {
        function, reason, ..
    } = summary.end
    else {
        panic!("a run without its world: {:?}", summary.end);
    };
    assert_eq!(function, "fmi2EnterInitializationMode");
    let reason = reason.expect("the FMU's reason");
    assert!(reason.contains("no-such-world.json"), "{reason}");
}
