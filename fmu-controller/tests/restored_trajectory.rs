//! A payload trajectory generator read back from an FMU state (the PayloadTrajectory block's
//! fmi2SetFMUstate): corrupt states are refused by `check_restored` instead of failing later (a
//! NaN attitude made nalgebra's unbounded `from_matrix` loop for ever, crossed tilt limits made
//! `f64::clamp` panic: both fuzz finds, fuzz/regressions/fmu_state/payloadtrajectory-*), and the
//! bounded `nearest_rotation` is nalgebra's `Rotation3::from_matrix` bit for bit where that ends.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use fmu_controller::input_shaper::TiltParams;
use fmu_controller::model::rotation::{nearest_rotation, rotation_from_rpy};
use fmu_controller::reference::{PayloadTrajectory, PayloadTrajectoryParams};
use nalgebra::{Matrix3, Rotation3, Vector3};

fn params() -> PayloadTrajectoryParams {
    PayloadTrajectoryParams {
        tilt: TiltParams {
            phi_max: 0.2125,
            theta_max: 0.2,
        },
        ..PayloadTrajectoryParams::default()
    }
}

fn generator() -> PayloadTrajectory {
    let mut g =
        PayloadTrajectory::new(params(), Vector3::new(1.0, 2.0, 3.0), Matrix3::identity()).unwrap();
    for _ in 0..50 {
        g.sample(&Vector3::new(0.3, 0.0, 0.1), &Vector3::new(0.1, -0.2, 0.3));
    }
    g
}

/// The generator's bincode bytes with the f64 `old` (found once) replaced by `new`.
fn with_f64_replaced(g: &PayloadTrajectory, old: f64, new: f64) -> PayloadTrajectory {
    let mut bytes = bincode::serialize(g).unwrap();
    let pattern = old.to_le_bytes();
    let at = bytes
        .windows(8)
        .position(|w| w == pattern)
        .expect("the value is in the state");
    bytes[at..at + 8].copy_from_slice(&new.to_le_bytes());
    bincode::deserialize(&bytes).unwrap()
}

#[test]
fn a_state_of_the_same_shapers_is_accepted() {
    let built = PayloadTrajectory::new(params(), Vector3::zeros(), Matrix3::identity()).unwrap();
    let g = generator();
    let back: PayloadTrajectory = bincode::deserialize(&bincode::serialize(&g).unwrap()).unwrap();
    back.check_restored(&built).unwrap();
}

#[test]
fn corrupt_states_are_refused() {
    let built = PayloadTrajectory::new(params(), Vector3::zeros(), Matrix3::identity()).unwrap();
    let g = generator();
    let r00 = g.attitude()[(0, 0)];
    for (what, bad) in [
        ("a NaN attitude", with_f64_replaced(&g, r00, f64::NAN)),
        (
            "a non-rotation attitude",
            with_f64_replaced(&g, r00, r00 + 1e-3),
        ),
        (
            "crossed tilt limits",
            with_f64_replaced(&g, 0.2125, -0.2125),
        ),
    ] {
        assert!(bad.check_restored(&built).is_err(), "{what} was accepted");
    }
}

#[test]
fn nearest_rotation_ends_on_any_matrix_and_is_nalgebras_where_that_ends() {
    let nan = Matrix3::from_element(f64::NAN);
    assert_eq!(nearest_rotation(&nan), Rotation3::identity());
    let inf = Matrix3::identity() * f64::INFINITY;
    assert_eq!(nearest_rotation(&inf), Rotation3::identity());
    for k in 0..200 {
        let v = Vector3::new(0.03 * k as f64, -0.02 * k as f64, 0.05 * k as f64);
        let m = rotation_from_rpy(&v) + Matrix3::from_element(1e-9 * (k % 7) as f64);
        assert_eq!(nearest_rotation(&m), Rotation3::from_matrix(&m), "k = {k}");
    }
}

/// The cable spheres' count read from an ObstacleAvoidance state is bounded (a fuzzed state with
/// a count near 2^40 made one restore take minutes: fuzz/regressions/fmu_state/obstacleavoidance-*).
#[test]
fn the_sphere_count_per_cable_is_bounded() {
    use fmu_controller::inputs::spheres::{SphereModel, SphereParams, MAX_SPHERES_PER_CABLE};
    let at = |k| {
        SphereModel::new(SphereParams {
            spheres_per_cable: k,
            ..SphereParams::default()
        })
    };
    assert!(at(MAX_SPHERES_PER_CABLE).is_ok());
    assert!(at(MAX_SPHERES_PER_CABLE + 1).is_err());
    assert!(at(1 << 40).is_err());
}
