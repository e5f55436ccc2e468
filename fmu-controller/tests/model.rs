//! The system model of Section 3 against finite differences and hand-computed cases.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use fmu_controller::model::kinematics::*;
use fmu_controller::model::quadrotor::cable_projectors;
use fmu_controller::model::rotation::*;
use fmu_controller::model::{PayloadParams, QuadParams, SystemParams};
use nalgebra::{DMatrix, Matrix3, Rotation3, Vector3, Vector6};

/// A moving configuration with closed-form derivatives: the payload translates with constant
/// acceleration and rotates about a fixed axis with constant angular acceleration; each cable
/// rotates about its own fixed axis likewise.
struct Motion {
    params: SystemParams,
    n0: Vec<Vector3<f64>>,
    axes: Vec<Vector3<f64>>,
    rates: Vec<(f64, f64)>,
}

const P0: [f64; 3] = [1.0, -2.0, 3.0];
const V0: [f64; 3] = [0.3, 0.1, -0.2];
const A0: [f64; 3] = [-0.4, 0.5, 0.2];

fn payload_axis() -> Vector3<f64> {
    Vector3::new(0.3, -0.5, 0.8).normalize()
}

impl Motion {
    fn new() -> Self {
        let params = SystemParams::nominal(8);
        let m = params.m();
        let n0 = (0..m)
            .map(|i| {
                let alpha = acts_interface::geometry::nominal_azimuth(i, m);
                Vector3::from(acts_interface::geometry::cable_direction(0.8, alpha))
            })
            .collect();
        let axes = (0..m)
            .map(|i| Vector3::new(1.0, i as f64 * 0.3, -0.5 + 0.1 * i as f64).normalize())
            .collect();
        let rates = (0..m)
            .map(|i| (0.2 + 0.05 * i as f64, -0.3 + 0.07 * i as f64))
            .collect();
        Motion {
            params,
            n0,
            axes,
            rates,
        }
    }

    fn theta(t: f64) -> (f64, f64, f64) {
        let (w, a) = (0.7, -0.9);
        (w * t + 0.5 * a * t * t, w + a * t, a)
    }

    fn p(t: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let (p0, v0, a0) = (Vector3::from(P0), Vector3::from(V0), Vector3::from(A0));
        (p0 + v0 * t + a0 * (0.5 * t * t), v0 + a0 * t, a0)
    }

    fn r(t: f64) -> Matrix3<f64> {
        Rotation3::new(payload_axis() * Self::theta(t).0).into_inner()
    }

    /// (n_i, omega_i, omega_dot_i) at t.
    fn cable(&self, i: usize, t: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let (c, d) = self.rates[i];
        let angle = c * t + 0.5 * d * t * t;
        let u = self.axes[i];
        (
            Rotation3::new(u * angle) * self.n0[i],
            u * (c + d * t),
            u * d,
        )
    }

    fn chi(&self, i: usize, t: f64) -> Vector3<f64> {
        let b = Self::r(t) * self.params.b[i];
        anchor_position(&Self::p(t).0, &b, &self.cable(i, t).0, self.params.rho[i])
    }

    fn x_dot(t: f64) -> (Vector6<f64>, Vector6<f64>) {
        let (_, v, a) = Self::p(t);
        let (_, w, wd) = Self::theta(t);
        let (om, omd) = (payload_axis() * w, payload_axis() * wd);
        (
            Vector6::new(v.x, v.y, v.z, om.x, om.y, om.z),
            Vector6::new(a.x, a.y, a.z, omd.x, omd.y, omd.z),
        )
    }
}

#[test]
fn decomposition_reproduces_chi_dot_and_chi_ddot() {
    let motion = Motion::new();
    let (t, h) = (0.4, 1e-4);
    let (x_dot, x_ddot) = Motion::x_dot(t);
    for i in 0..motion.params.m() {
        let rho = motion.params.rho[i];
        let b = Motion::r(t) * motion.params.b[i];
        let (n, om, omd) = motion.cable(i, t);
        let nd = n_dot(&om, &n);
        let ndd = n_ddot(&omd, &om, &n);
        // Eq. 6-7 against finite differences of n_i.
        let fd_n = (motion.cable(i, t + h).0 - motion.cable(i, t - h).0) / (2.0 * h);
        assert!((fd_n - nd).norm() < 1e-7);
        let fd_nn = (motion.cable(i, t + h).0 - 2.0 * n + motion.cable(i, t - h).0) / (h * h);
        assert!((fd_nn - ndd).norm() < 1e-5);

        let fd_v = (motion.chi(i, t + h) - motion.chi(i, t - h)) / (2.0 * h);
        let fd_a = (motion.chi(i, t + h) - 2.0 * motion.chi(i, t) + motion.chi(i, t - h)) / (h * h);
        let v_r = range_velocity(&n, &b, &x_dot);
        let v_k = null_velocity(&n, &nd, rho, &b, &x_dot);
        let a_r = range_acceleration(&n, &nd, rho, &b, &x_dot, &x_ddot);
        let a_k = null_acceleration(&n, &nd, &ndd, rho, &b, &x_dot, &x_ddot);
        // Eq. 9-10 and 11-12 sum to chi_dot and chi_ddot.
        assert!(
            (v_r + v_k - fd_v).norm() < 1e-7,
            "cable {i}: {}",
            (v_r + v_k - fd_v).norm()
        );
        assert!(
            (a_r + a_k - fd_a).norm() < 1e-5,
            "cable {i}: {}",
            (a_r + a_k - fd_a).norm()
        );
        assert!((anchor_velocity(&b, &x_dot, &nd, rho) - fd_v).norm() < 1e-7);
        assert!((anchor_acceleration(&b, &x_dot, &x_ddot, &ndd, rho) - fd_a).norm() < 1e-5);
        // Range parts lie along n_i, null parts orthogonal to it.
        assert!(v_r.cross(&n).norm() < 1e-12 && a_r.cross(&n).norm() < 1e-12);
        assert!(v_k.dot(&n).abs() < 1e-12 && a_k.dot(&n).abs() < 1e-12);
    }
}

#[test]
fn stacked_matrices_match_per_cable_forms() {
    let motion = Motion::new();
    let t = 0.25;
    let m = motion.params.m();
    let (x_dot, _) = Motion::x_dot(t);
    let b: Vec<_> = (0..m).map(|i| Motion::r(t) * motion.params.b[i]).collect();
    let n: Vec<_> = (0..m).map(|i| motion.cable(i, t).0).collect();
    let om: Vec<_> = (0..m).map(|i| motion.cable(i, t).1).collect();
    let x = DMatrix::from_column_slice(6, 1, x_dot.as_slice());
    let jr = j_r_matrix(&n, &b) * &x;
    let jk = j_k_matrix(&n, &b) * &x;
    let nm = n_matrix(&n);
    // Eq. 6: N_dot = W N.
    let n_dot_stack = w_matrix(&om) * &nm;
    for i in 0..m {
        let vr = range_velocity(&n[i], &b[i], &x_dot);
        let vk = null_velocity(&n[i], &Vector3::zeros(), 0.0, &b[i], &x_dot);
        for k in 0..3 {
            assert!((jr[3 * i + k] - vr[k]).abs() < 1e-12);
            assert!((jk[3 * i + k] - vk[k]).abs() < 1e-12);
            assert!((n_dot_stack[(3 * i + k, i)] - n_dot(&om[i], &n[i])[k]).abs() < 1e-12);
        }
    }
    // Eq. 21: J_R^T N is the wrench matrix; Eq. 15: N^T J_R is the CDPR Jacobian.
    let mut w = DMatrix::zeros(6, m);
    wrench_matrix_into(&n, &b, &mut w);
    assert!((j_r_matrix(&n, &b).transpose() * &nm - &w).norm() < 1e-12);
    assert!((nm.transpose() * j_r_matrix(&n, &b) - cdpr_jacobian(&n, &b)).norm() < 1e-12);
    assert!((cdpr_jacobian(&n, &b) - w.transpose()).norm() < 1e-12);
}

#[test]
fn cdpr_jacobian_gives_cable_length_rates_for_fixed_anchors() {
    let motion = Motion::new();
    let m = motion.params.m();
    let (t, h) = (0.3, 1e-5);
    let anchors: Vec<_> = (0..m).map(|i| motion.chi(i, t)).collect();
    let lengths = |s: f64| -> Vec<f64> {
        (0..m)
            .map(|i| (anchors[i] - Motion::p(s).0 - Motion::r(s) * motion.params.b[i]).norm())
            .collect()
    };
    let b: Vec<_> = (0..m).map(|i| Motion::r(t) * motion.params.b[i]).collect();
    let n: Vec<_> = (0..m).map(|i| motion.cable(i, t).0).collect();
    let (x_dot, _) = Motion::x_dot(t);
    let rho_dot = cdpr_jacobian(&n, &b) * DMatrix::from_column_slice(6, 1, x_dot.as_slice());
    let (plus, minus) = (lengths(t + h), lengths(t - h));
    for i in 0..m {
        let fd = (plus[i] - minus[i]) / (2.0 * h);
        assert!(
            (fd + rho_dot[i]).abs() < 1e-7,
            "cable {i}: {fd} vs {}",
            -rho_dot[i]
        );
    }
}

#[test]
fn cable_from_anchor_inverts_loop_closure() {
    let (p, b, n) = (
        Vector3::new(1.0, 2.0, 3.0),
        Vector3::new(0.4, -0.3, 0.1),
        Vector3::new(0.6, 0.0, 0.8),
    );
    let a = anchor_position(&p, &b, &n, 1.5);
    let (n2, rho) = cable_from_anchor(&a, &p, &b).unwrap();
    assert!((n2 - n).norm() < 1e-12 && (rho - 1.5).abs() < 1e-12);
    assert!(cable_from_anchor(&(p + b), &p, &b).is_none());
    let om = Vector3::new(0.1, -0.2, 0.3);
    let om_perp = om - n * n.dot(&om);
    assert!((cable_angular_velocity(&n, &n_dot(&om, &n)) - om_perp).norm() < 1e-12);
}

fn payload(c: [f64; 3]) -> PayloadParams {
    PayloadParams {
        mass: 1.5,
        inertia_c: Matrix3::from_diagonal(&Vector3::new(0.05, 0.085, 0.125)),
        c_p: Vector3::from(c),
    }
}

#[test]
fn payload_hand_computed_cases() {
    let g = 9.81;
    let i3 = Matrix3::identity();
    let pl = payload([0.0; 3]);
    let b = pl.inertia_matrix(&i3);
    assert_eq!(b[(0, 0)], 1.5);
    assert_eq!(b[(5, 5)], 0.125);
    assert_eq!(b[(0, 4)], 0.0);
    assert_eq!(
        pl.gravity(&i3, g),
        Vector6::new(0.0, 0.0, -1.5 * g, 0.0, 0.0, 0.0)
    );
    // Cables carrying the weight: no acceleration.
    let w = Vector6::new(0.0, 0.0, 1.5 * g, 0.0, 0.0, 0.0);
    assert!(
        pl.acceleration(&i3, &Vector6::zeros(), &w, g)
            .unwrap()
            .norm()
            < 1e-12
    );

    // Offset centre of mass c_P = (0.1, 0, 0): Eq. 20 moment (-m c_y g, m c_x g, 0) = (0, 0.1 m g, 0).
    let pl = payload([0.1, 0.0, 0.0]);
    let gp = pl.gravity(&i3, g);
    assert!((gp[4] - 0.1 * 1.5 * g).abs() < 1e-12 && gp[3] == 0.0);
    // Free fall from rest: every point falls with g, no rotation.
    let acc = pl
        .acceleration(&i3, &Vector6::zeros(), &Vector6::zeros(), g)
        .unwrap();
    assert!((acc - Vector6::new(0.0, 0.0, -g, 0.0, 0.0, 0.0)).norm() < 1e-12);
    // Spinning about z at w: centripetal force m w^2 towards the axis, Eq. 19: m [w]x[w]x c = -m w^2 c.
    let w = 2.0;
    let c = pl.coriolis(&i3, &Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, w));
    assert!((c.fixed_rows::<3>(0) - Vector3::new(-1.5 * w * w * 0.1, 0.0, 0.0)).norm() < 1e-12);
    // H_P adds m c^2 to the inertia about y and z (parallel axis theorem), Eq. 18.
    let h = pl.h_p(&i3);
    assert!((h[(1, 1)] - (0.085 + 1.5 * 0.01)).abs() < 1e-12 && (h[(0, 0)] - 0.05).abs() < 1e-12);
}

#[test]
fn payload_matches_newton_euler_at_the_centre_of_mass() {
    let g = 9.81;
    let pl = payload([0.05, -0.08, 0.12]);
    let r = Rotation3::from_euler_angles(0.3, -0.2, 1.1).into_inner();
    let x_dot = Vector6::new(0.2, -0.1, 0.3, 0.7, -0.4, 1.2);
    let wrench = Vector6::new(1.0, -2.0, 16.0, 0.3, -0.2, 0.5);
    let acc = pl.acceleration(&r, &x_dot, &wrench, g).unwrap();
    let (p_dd, om_d) = (
        acc.fixed_rows::<3>(0).into_owned(),
        acc.fixed_rows::<3>(3).into_owned(),
    );
    let om: Vector3<f64> = x_dot.fixed_rows::<3>(3).into_owned();
    let c = r * pl.c_p;
    let force: Vector3<f64> = wrench.fixed_rows::<3>(0).into_owned();
    let moment_o: Vector3<f64> = wrench.fixed_rows::<3>(3).into_owned();
    // Newton at the centre of mass.
    let a_c = p_dd + om_d.cross(&c) + om.cross(&om.cross(&c));
    assert!((a_c * pl.mass - (force - Vector3::z() * pl.mass * g)).norm() < 1e-9);
    // Euler about the centre of mass (gravity has no moment there).
    let i_w = r * pl.inertia_c * r.transpose();
    let lhs = i_w * om_d + om.cross(&(i_w * om));
    assert!((lhs - (moment_o - c.cross(&force))).norm() < 1e-9);
}

#[test]
fn quadrotor_hand_computed_cases() {
    let q = QuadParams::nominal();
    let g = 9.81;
    let i3 = Matrix3::identity();
    // Vertical cable with tension t: thrust m g + t hovers.
    let t = 2.0;
    let acc = q.linear_acceleration(&i3, q.mass * g + t, &Vector3::z(), t, g);
    assert!(acc.norm() < 1e-12);
    // No thrust, no cable: free fall.
    assert!(
        (q.linear_acceleration(&i3, 0.0, &Vector3::z(), 0.0, g) + Vector3::z() * g).norm() < 1e-12
    );
    // Spin about a principal axis: no gyroscopic torque.
    assert!(
        q.angular_acceleration(&Vector3::new(0.0, 0.0, 5.0), &Vector3::zeros())
            .norm()
            < 1e-12
    );
    // omega = (1, 1, 0): omega x J omega = (0, 0, J2 - J1).
    let wd = q.angular_acceleration(&Vector3::new(1.0, 1.0, 0.0), &Vector3::zeros());
    let j = q.inertia;
    assert!((wd.z + (j.y - j.x) / j.z).abs() < 1e-12 && wd.x.abs() < 1e-12);
    // Torque about x: J1 omega_dot_x = zeta_x.
    let wd = q.angular_acceleration(&Vector3::zeros(), &Vector3::new(0.01, 0.0, 0.0));
    assert!((wd.x - 0.01 / j.x).abs() < 1e-12);
    // Eq. 25: the cable force has no component orthogonal to the cable.
    let n = Vector3::new(0.3, -0.4, 0.866).normalize();
    let (pi_r, pi_k) = cable_projectors(&n);
    assert!((pi_k * n * t).norm() < 1e-12 && (pi_r * n - n).norm() < 1e-12);
}

#[test]
fn rotation_conventions() {
    let v = Vector3::new(0.2, -0.3, 2.5);
    let r = rotation_from_rpy(&v);
    let expect = Rotation3::from_axis_angle(&Vector3::z_axis(), v.z)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), v.y)
        * Rotation3::from_axis_angle(&Vector3::x_axis(), v.x);
    assert!((r - expect.into_inner()).norm() < 1e-12);
    assert!((rpy_from_rotation(&r) - v).norm() < 1e-12);
    let q = quaternion_from_rotation(&r);
    assert!((rotation_from_quaternion(q) - r).norm() < 1e-12);
    // 90 deg about z as (w, x, y, z).
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let rz = rotation_from_quaternion([s, 0.0, 0.0, s]);
    assert!((rz * Vector3::x() - Vector3::y()).norm() < 1e-12);
    // World omega from rpy rates against finite differences of R.
    let v_dot = Vector3::new(0.4, 0.1, -0.7);
    let h = 1e-6;
    let r_dot =
        (rotation_from_rpy(&(v + v_dot * h)) - rotation_from_rpy(&(v - v_dot * h))) / (2.0 * h);
    let om_skew = r_dot * r.transpose();
    let om = Vector3::new(om_skew[(2, 1)], om_skew[(0, 2)], om_skew[(1, 0)]);
    assert!((world_omega_from_rpy_rates(&v, &v_dot) - om).norm() < 1e-8);
    // E^{-1}: body rates = R^T omega.
    assert!((e_inverse(&v) * v_dot - r.transpose() * om).norm() < 1e-8);
    assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
    let e = attitude_error(
        &rotation_from_rpy(&Vector3::new(0.0, 0.0, 0.1)),
        &Matrix3::identity(),
    );
    assert!((e - Vector3::new(0.0, 0.0, 0.1)).norm() < 1e-12);
    assert!(
        (skew(&Vector3::new(1.0, 2.0, 3.0)) * Vector3::new(-1.0, 0.5, 2.0)
            - Vector3::new(1.0, 2.0, 3.0).cross(&Vector3::new(-1.0, 0.5, 2.0)))
        .norm()
            < 1e-12
    );
}
