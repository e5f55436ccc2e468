//! The nominal formation: full-rank wrench matrix (Eq. 21) over the whole commanded elevation range,
//! feasible hover tensions, and quadrotors kept apart.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::geometry::*;
use acts_interface::{M_MAX, M_MIN};
use nalgebra::{DMatrix, DVector, Vector3};

/// The 6 x m wrench matrix [n_i; b_i x n_i] of Eq. 21 with the payload at identity attitude.
fn wrench_matrix(m: usize, eta: f64) -> DMatrix<f64> {
    let mut w = DMatrix::zeros(6, m);
    for i in 0..m {
        let b = Vector3::from(attachment_point(i, m));
        let n = Vector3::from(cable_direction(eta, nominal_azimuth(i, m)));
        let moment = b.cross(&n);
        for r in 0..3 {
            w[(r, i)] = n[r];
            w[(r + 3, i)] = moment[r];
        }
    }
    w
}

fn elevations() -> impl Iterator<Item = f64> {
    let steps = 45;
    (0..=steps)
        .map(move |k| ELEVATION_MIN + (ELEVATION_MAX - ELEVATION_MIN) * k as f64 / steps as f64)
}

#[test]
fn wrench_matrix_full_rank_over_elevation_range() {
    for m in M_MIN..=M_MAX {
        let mut smallest = f64::INFINITY;
        for eta in elevations() {
            let sv = wrench_matrix(m, eta).singular_values();
            assert_eq!(sv.len(), 6);
            smallest = smallest.min(sv.min());
        }
        println!("m = {m}: smallest singular value over the elevation range = {smallest:.4}");
        assert!(
            smallest > 0.08,
            "m = {m}: near-singular formation ({smallest})"
        );
    }
}

#[test]
fn cone_formation_is_rank_deficient() {
    // The trap this formation avoids: radial azimuths, one height -> rank 3.
    let m = 8;
    let mut w = DMatrix::zeros(6, m);
    for i in 0..m {
        let beta = 2.0 * std::f64::consts::PI * i as f64 / m as f64;
        let b = Vector3::new(0.4 * beta.cos(), 0.4 * beta.sin(), 0.0);
        let n = Vector3::from(cable_direction(ELEVATION_NOMINAL, beta));
        let moment = b.cross(&n);
        for r in 0..3 {
            w[(r, i)] = n[r];
            w[(r + 3, i)] = moment[r];
        }
    }
    assert_eq!(w.rank(1e-9), 3);
}

#[test]
fn hover_minimum_norm_tensions_within_bounds() {
    // Eq. 37 for the static wrench m_P g e3 (c_P = 0): the pseudo-inverse solution is already
    // inside [t_min, t_max] over the whole range, so Eq. 38-42 is feasible at hover.
    for m in M_MIN..=M_MAX {
        for eta in elevations() {
            let w = wrench_matrix(m, eta);
            let wrench = DVector::from_vec(vec![0.0, 0.0, PAYLOAD_MASS * GRAVITY, 0.0, 0.0, 0.0]);
            let t = w.clone().pseudo_inverse(1e-12).unwrap() * &wrench;
            assert!((&w * &t - &wrench).norm() < 1e-9);
            for &ti in t.iter() {
                assert!(
                    (TENSION_MIN..=TENSION_MAX).contains(&ti),
                    "m = {m}, eta = {:.1} deg: t = {ti}",
                    eta.to_degrees()
                );
            }
        }
    }
}

/// Closest pair of quadrotor centres (m) of the m-cable default formation with every cable at
/// elevation `eta` (rad): the anchors, which the controller puts at the centres (Assumption 1).
fn closest_pair(m: usize, eta: f64) -> f64 {
    let mut g = Geometry::nominal(m);
    g.elevations = vec![eta; m];
    let a = g.anchors_in_payload_frame();
    let mut closest = f64::INFINITY;
    for i in 0..m {
        for j in 0..i {
            closest = closest.min((Vector3::from(a[i]) - Vector3::from(a[j])).norm());
        }
    }
    closest
}

/// Two hulls of 0.15 m radius touch when their centres come 0.3 m close.
const HULLS_APART: f64 = 0.3;

#[test]
fn quadrotors_keep_apart() {
    for m in M_MIN..=M_MAX {
        let closest = elevations()
            .map(|eta| closest_pair(m, eta))
            .fold(f64::INFINITY, f64::min);
        println!("m = {m}: closest quadrotor pair {closest:.3} m");
        assert!(
            closest > HULLS_APART,
            "m = {m}: quadrotors {closest} m apart"
        );
    }
}

/// Issue 11's largest formation: at the start (the nominal elevation, every cable taut) and at
/// every commanded elevation sampled every 0.1 deg, every pair of its quadrotors stays 0.3 m apart;
/// the layout m = 12 uses would let them overlap (the check can fail).
#[test]
fn sixteen_quadrotors_keep_apart_at_the_start_and_over_the_commanded_elevations() {
    let m = 16;
    assert!(M_MAX >= m, "a build accepts m = {m}");
    let at_start = closest_pair(m, ELEVATION_NOMINAL);
    let steps = 450;
    let over_range = (0..=steps)
        .map(|k| ELEVATION_MIN + (ELEVATION_MAX - ELEVATION_MIN) * k as f64 / steps as f64)
        .map(|eta| closest_pair(m, eta))
        .fold(f64::INFINITY, f64::min);
    println!(
        "m = {m}: closest pair {at_start:.3} m at the start, {over_range:.3} m over 25-70 deg"
    );
    assert!(at_start > HULLS_APART && over_range > HULLS_APART);
    assert_eq!(layout(m), LAYOUT_RINGS);
    let dense = LAYOUT_DENSE.geometry(m, ELEVATION_NOMINAL);
    let a = dense.anchors_in_payload_frame();
    let dense_closest = (1..m)
        .map(|i| (Vector3::from(a[i]) - Vector3::from(a[i - 1])).norm())
        .fold(f64::INFINITY, f64::min);
    assert!(
        dense_closest < HULLS_APART,
        "LAYOUT_DENSE at m = {m}: {dense_closest} m"
    );
}

#[test]
fn attachment_points_on_the_box() {
    let [a, b, h] = PAYLOAD_SIZE;
    for m in M_MIN..=M_MAX {
        for i in 0..m {
            let p = attachment_point(i, m);
            let on_x = (p[0].abs() - a / 2.0).abs() < 1e-12 && p[1].abs() <= b / 2.0 + 1e-12;
            let on_y = (p[1].abs() - b / 2.0).abs() < 1e-12 && p[0].abs() <= a / 2.0 + 1e-12;
            assert!(on_x || on_y, "m = {m}: b_{i} = {p:?} not on a side face");
            assert!(p[2] == h / 2.0 || p[2] == 0.0 || p[2] == -h / 2.0);
        }
    }
}

/// No cable runs through the box: every point of it past its attachment point is outside the box
/// (a cable leaving a side face at mid-height or on the bottom edge must point outwards), for
/// every m and commanded elevation.
#[test]
fn cables_leave_the_box_outwards() {
    let half = PAYLOAD_SIZE.map(|x| x / 2.0 + 1e-12);
    let inside = |q: Vector3<f64>| (0..3).all(|k| q[k].abs() < half[k]);
    for m in M_MIN..=M_MAX {
        for eta in elevations() {
            for i in 0..m {
                let b = Vector3::from(attachment_point(i, m));
                let n = Vector3::from(cable_direction(eta, nominal_azimuth(i, m)));
                let cut = (1..=100).any(|k| inside(b + n * (CABLE_LENGTH * k as f64 / 100.0)));
                assert!(
                    !cut,
                    "m = {m}, cable {i} at {:.1} deg cuts the box",
                    eta.to_degrees()
                );
            }
        }
    }
}

#[test]
fn box_inertia() {
    let j = payload_inertia();
    // 1.5 / 12 * (0.36 + 0.04) = 0.05
    assert!((j[0] - 0.05).abs() < 1e-12);
    assert!((j[2] - 1.5 / 12.0 * (0.64 + 0.36)).abs() < 1e-12);
}
