#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::signals::*;
use std::collections::HashSet;

#[test]
fn names_are_one_based_structured() {
    assert_eq!(payload_position(0), "payload.p[1]");
    assert_eq!(payload_quaternion(3), "payload.q[4]");
    assert_eq!(quad_velocity(2, 1), "quad[3].v[2]");
    assert_eq!(quad_thrust(2), "quad[3].thrust");
    assert_eq!(quad_torque(0, 2), "quad[1].torque[3]");
}

#[test]
fn signal_lists_are_complete_and_unique() {
    let m = 8;
    let state = measured_state(m);
    assert_eq!(state.len(), 13 + 13 * m);
    let cmds = actuator_commands(m);
    assert_eq!(cmds.len(), 4 * m);
    let (diag, ops, haptic) = (plant_diagnostics(m), operator_commands(), haptic_commands());
    let all: Vec<_> = state
        .iter()
        .chain(&cmds)
        .chain(&diag)
        .chain(&ops)
        .chain(&haptic)
        .collect();
    let names: HashSet<_> = all.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names.len(), all.len());
    assert!(all
        .iter()
        .all(|s| !s.unit.is_empty() && !s.description.contains('?')));
}
