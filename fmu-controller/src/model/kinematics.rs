//! Kinematics of the cable-suspended payload with moving anchors (Section 3.1, Eq. 1-15).
//!
//! Everything is in F_W. x_dot = [p_dot; omega] and x_ddot = [p_ddot; omega_dot] (6-vectors), b_i the
//! attachment point in F_W (b_i = W R_P ^P b_i), n_i the unit cable direction from B_i to A_i, rho_i
//! the (constant, Assumption 2) cable length, and omega_i / omega_dot_i the angular velocity and
//! acceleration of cable i (Eq. 6-8).
//!
//! The hot path uses the per-cable forms (one 3-vector per cable, no allocation); the stacked
//! 3m-dimensional matrices N, J_R, J_K (Eq. 3, 13, 14) are built by the `*_matrix` functions for
//! checks and analysis.

use nalgebra::{DMatrix, Matrix3, Matrix3x6, Vector3, Vector6};

use super::rotation::skew;

/// Linear and angular parts of a 6-vector.
fn split(x: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (
        x.fixed_rows::<3>(0).into_owned(),
        x.fixed_rows::<3>(3).into_owned(),
    )
}

/// Eq. 1: anchor a_i = p + b_i + rho_i n_i.
pub fn anchor_position(
    p: &Vector3<f64>,
    b: &Vector3<f64>,
    n: &Vector3<f64>,
    rho: f64,
) -> Vector3<f64> {
    p + b + n * rho
}

/// Eq. 1 solved for the cable: (n_i, rho_i) from the anchor a_i; `None` if A_i coincides with B_i.
pub fn cable_from_anchor(
    a: &Vector3<f64>,
    p: &Vector3<f64>,
    b: &Vector3<f64>,
) -> Option<(Vector3<f64>, f64)> {
    let l = a - p - b;
    let rho = l.norm();
    (rho > 1e-9).then(|| (l / rho, rho))
}

/// Eq. 6: n_dot_i = [omega_i]_x n_i.
pub fn n_dot(omega_i: &Vector3<f64>, n: &Vector3<f64>) -> Vector3<f64> {
    omega_i.cross(n)
}

/// Eq. 7: n_ddot_i = [omega_dot_i]_x n_i + [omega_i]_x n_dot_i.
pub fn n_ddot(
    omega_dot_i: &Vector3<f64>,
    omega_i: &Vector3<f64>,
    n: &Vector3<f64>,
) -> Vector3<f64> {
    omega_dot_i.cross(n) + omega_i.cross(&omega_i.cross(n))
}

/// The angular velocity of a cable with no component along it: omega_i = n_i x n_dot_i (the
/// inverse of Eq. 6 on the plane normal to n_i).
pub fn cable_angular_velocity(n: &Vector3<f64>, n_dot: &Vector3<f64>) -> Vector3<f64> {
    n.cross(n_dot)
}

/// The 3 x 6 block [I_3, -[b_i]_x] of Eq. 13-14: xi_dot_i = block x_dot.
pub fn point_jacobian(b: &Vector3<f64>) -> Matrix3x6<f64> {
    let mut j = Matrix3x6::zeros();
    j.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(b)));
    j
}

/// xi_dot_i = p_dot + omega x b_i: velocity of B_i.
pub fn point_velocity(b: &Vector3<f64>, x_dot: &Vector6<f64>) -> Vector3<f64> {
    let (p_dot, omega) = split(x_dot);
    p_dot + omega.cross(b)
}

/// xi_ddot_i = p_ddot + omega_dot x b_i + omega x (omega x b_i): acceleration of B_i.
pub fn point_acceleration(
    b: &Vector3<f64>,
    x_dot: &Vector6<f64>,
    x_ddot: &Vector6<f64>,
) -> Vector3<f64> {
    let (_, omega) = split(x_dot);
    let (p_ddot, omega_dot) = split(x_ddot);
    p_ddot + omega_dot.cross(b) + omega.cross(&omega.cross(b))
}

/// Eq. 4: a_dot_i = xi_dot_i + n_dot_i rho_i.
pub fn anchor_velocity(
    b: &Vector3<f64>,
    x_dot: &Vector6<f64>,
    n_dot: &Vector3<f64>,
    rho: f64,
) -> Vector3<f64> {
    point_velocity(b, x_dot) + n_dot * rho
}

/// Eq. 5: a_ddot_i = xi_ddot_i + n_ddot_i rho_i.
pub fn anchor_acceleration(
    b: &Vector3<f64>,
    x_dot: &Vector6<f64>,
    x_ddot: &Vector6<f64>,
    n_ddot: &Vector3<f64>,
    rho: f64,
) -> Vector3<f64> {
    point_acceleration(b, x_dot, x_ddot) + n_ddot * rho
}

/// Eq. 9 with Eq. 13, cable i: chi_dot_R,i = n_i n_i^T [I, -[b_i]_x] x_dot (along the cable).
pub fn range_velocity(n: &Vector3<f64>, b: &Vector3<f64>, x_dot: &Vector6<f64>) -> Vector3<f64> {
    n * n.dot(&point_velocity(b, x_dot))
}

/// Eq. 10 with Eq. 14, cable i: chi_dot_K,i = (I - n_i n_i^T) [I, -[b_i]_x] x_dot + n_dot_i rho_i.
pub fn null_velocity(
    n: &Vector3<f64>,
    n_dot: &Vector3<f64>,
    rho: f64,
    b: &Vector3<f64>,
    x_dot: &Vector6<f64>,
) -> Vector3<f64> {
    let v = point_velocity(b, x_dot);
    v - n * n.dot(&v) + n_dot * rho
}

/// Eq. 11, cable i: chi_ddot_R,i = n_i n_i^T xi_ddot_i - n_i (n_dot_i . n_dot_i) rho_i.
///
/// As printed, Eq. 11-12 use J_R x_ddot, i.e. p_ddot + omega_dot x b_i; the centripetal term
/// omega x (omega x b_i) of d/dt(J) x_dot is missing there. It is included here (split by the same
/// projectors), so that chi_ddot_R + chi_ddot_K equals chi_ddot of Eq. 5 exactly.
pub fn range_acceleration(
    n: &Vector3<f64>,
    n_dot: &Vector3<f64>,
    rho: f64,
    b: &Vector3<f64>,
    x_dot: &Vector6<f64>,
    x_ddot: &Vector6<f64>,
) -> Vector3<f64> {
    let acc = point_acceleration(b, x_dot, x_ddot);
    n * (n.dot(&acc) - n_dot.norm_squared() * rho)
}

/// Eq. 12, cable i: chi_ddot_K,i = (I - n_i n_i^T) xi_ddot_i + n_ddot_i rho_i + n_i (n_dot_i . n_dot_i) rho_i.
pub fn null_acceleration(
    n: &Vector3<f64>,
    n_dot: &Vector3<f64>,
    n_ddot: &Vector3<f64>,
    rho: f64,
    b: &Vector3<f64>,
    x_dot: &Vector6<f64>,
    x_ddot: &Vector6<f64>,
) -> Vector3<f64> {
    let acc = point_acceleration(b, x_dot, x_ddot);
    acc - n * n.dot(&acc) + n_ddot * rho + n * (n_dot.norm_squared() * rho)
}

/// Column i of the wrench matrix J_R^T N (Eq. 21): [n_i; b_i x n_i].
pub fn wrench_column(n: &Vector3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
    let moment = b.cross(n);
    Vector6::new(n.x, n.y, n.z, moment.x, moment.y, moment.z)
}

/// Writes the 6 x m wrench matrix J_R^T N (Eq. 21) into `w` (resized only if its shape is wrong).
pub fn wrench_matrix_into(n: &[Vector3<f64>], b: &[Vector3<f64>], w: &mut DMatrix<f64>) {
    let m = n.len().min(b.len());
    if w.nrows() != 6 || w.ncols() != m {
        *w = DMatrix::zeros(6, m);
    }
    for (i, (ni, bi)) in n.iter().zip(b).enumerate() {
        w.fixed_view_mut::<6, 1>(0, i)
            .copy_from(&wrench_column(ni, bi));
    }
}

/// Eq. 15: the CDPR Jacobian J = N^T J_R (m x 6), row i = [n_i^T, (b_i x n_i)^T], the transpose of
/// the wrench matrix (Eq. 21). With anchors held fixed, rho_dot = -J x_dot: n_i points from B_i to
/// the anchor here, where CDPR texts point it from the anchor to B_i (hence their sign).
pub fn cdpr_jacobian(n: &[Vector3<f64>], b: &[Vector3<f64>]) -> DMatrix<f64> {
    let m = n.len().min(b.len());
    let mut j = DMatrix::zeros(m, 6);
    for (i, (ni, bi)) in n.iter().zip(b).enumerate() {
        j.fixed_view_mut::<1, 6>(i, 0)
            .copy_from(&wrench_column(ni, bi).transpose());
    }
    j
}

/// Eq. 3: the 3m x m block-diagonal N.
pub fn n_matrix(n: &[Vector3<f64>]) -> DMatrix<f64> {
    let m = n.len();
    let mut out = DMatrix::zeros(3 * m, m);
    for (i, ni) in n.iter().enumerate() {
        out.fixed_view_mut::<3, 1>(3 * i, i).copy_from(ni);
    }
    out
}

/// Eq. 8: the 3m x 3m block-diagonal W = diag([omega_i]_x).
pub fn w_matrix(omega: &[Vector3<f64>]) -> DMatrix<f64> {
    let m = omega.len();
    let mut out = DMatrix::zeros(3 * m, 3 * m);
    for (i, wi) in omega.iter().enumerate() {
        out.fixed_view_mut::<3, 3>(3 * i, 3 * i)
            .copy_from(&skew(wi));
    }
    out
}

/// The 3m x 6 stack of [I_3, -[b_i]_x] (right factor of Eq. 13-14).
pub fn stacked_point_jacobian(b: &[Vector3<f64>]) -> DMatrix<f64> {
    let m = b.len();
    let mut out = DMatrix::zeros(3 * m, 6);
    for (i, bi) in b.iter().enumerate() {
        out.fixed_view_mut::<3, 6>(3 * i, 0)
            .copy_from(&point_jacobian(bi));
    }
    out
}

/// Eq. 13: J_R = N N^T [I_3, -[b_i]_x]_stacked (3m x 6).
pub fn j_r_matrix(n: &[Vector3<f64>], b: &[Vector3<f64>]) -> DMatrix<f64> {
    let nm = n_matrix(n);
    &nm * nm.transpose() * stacked_point_jacobian(b)
}

/// Eq. 14: J_K = (I_3m - N N^T) [I_3, -[b_i]_x]_stacked (3m x 6).
pub fn j_k_matrix(n: &[Vector3<f64>], b: &[Vector3<f64>]) -> DMatrix<f64> {
    let nm = n_matrix(n);
    let projector = DMatrix::identity(3 * n.len(), 3 * n.len()) - &nm * nm.transpose();
    projector * stacked_point_jacobian(b)
}
