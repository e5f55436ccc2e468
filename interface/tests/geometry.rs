//! The nominal formation: full-rank wrench matrix (Eq. 21) over the whole commanded elevation range,
//! feasible hover tensions, and quadrotors kept apart.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_interface::geometry::*;
use acts_interface::{M, M_MAX, M_MIN};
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

#[test]
fn quadrotors_keep_apart() {
    for m in M_MIN..=M_MAX {
        let mut closest = f64::INFINITY;
        for eta in elevations() {
            let mut g = Geometry::nominal(m);
            g.elevations = vec![eta; m];
            let a = g.anchors_in_payload_frame();
            for i in 0..m {
                for j in 0..i {
                    let d = (Vector3::from(a[i]) - Vector3::from(a[j])).norm();
                    closest = closest.min(d);
                }
            }
        }
        println!("m = {m}: closest quadrotor pair {closest:.3} m");
        assert!(closest > 0.3, "m = {m}: quadrotors {closest} m apart");
    }
}

#[test]
fn attachment_points_on_the_box() {
    let [a, b, h] = PAYLOAD_SIZE;
    for i in 0..M {
        let p = attachment_point(i, M);
        let on_x = (p[0].abs() - a / 2.0).abs() < 1e-12 && p[1].abs() <= b / 2.0 + 1e-12;
        let on_y = (p[1].abs() - b / 2.0).abs() < 1e-12 && p[0].abs() <= a / 2.0 + 1e-12;
        assert!(on_x || on_y, "b_{i} = {p:?} not on a side face");
        assert!(p[2] == h / 2.0 || p[2] == 0.0);
    }
}

#[test]
fn box_inertia() {
    let j = payload_inertia();
    // 1.5 / 12 * (0.36 + 0.04) = 0.05
    assert!((j[0] - 0.05).abs() < 1e-12);
    assert!((j[2] - 1.5 / 12.0 * (0.64 + 0.36)).abs() < 1e-12);
}
