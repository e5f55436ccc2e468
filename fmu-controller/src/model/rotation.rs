//! Rotations: skew matrices, roll-pitch-yaw (Z-Y-X: R = Rz(psi) Ry(theta) Rx(phi)) and their rate
//! maps, and the attitude error used by the controllers. All angles in rad.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// [v]_x, the skew-symmetric matrix with [v]_x u = v x u (Eq. 8, 13).
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// R = Rz(psi) Ry(theta) Rx(phi) from v = (phi, theta, psi).
pub fn rotation_from_rpy(v: &Vector3<f64>) -> Matrix3<f64> {
    Rotation3::from_euler_angles(v.x, v.y, v.z).into_inner()
}

/// v = (phi, theta, psi) of a rotation matrix (theta in [-pi/2, pi/2]).
pub fn rpy_from_rotation(r: &Matrix3<f64>) -> Vector3<f64> {
    let (phi, theta, psi) = Rotation3::from_matrix_unchecked(*r).euler_angles();
    Vector3::new(phi, theta, psi)
}

/// The rotation matrix of a (w, x, y, z) quaternion; a zero quaternion gives the identity.
pub fn rotation_from_quaternion(q: [f64; 4]) -> Matrix3<f64> {
    let [w, x, y, z] = q;
    let quat = nalgebra::Quaternion::new(w, x, y, z);
    if quat.norm() < 1e-12 {
        return Matrix3::identity();
    }
    UnitQuaternion::from_quaternion(quat)
        .to_rotation_matrix()
        .into_inner()
}

/// Iterations after which [`nearest_rotation`] gives up: nalgebra's `from_matrix` has no limit
/// (it never ends on a matrix with a NaN, e.g. one read from a corrupt FMU state); a rotation
/// matrix up to round-off converges in a handful, any finite matrix in far fewer than this.
pub const NEAREST_ROTATION_MAX_ITER: usize = 1000;

/// The rotation nearest to `m`, as nalgebra's `Rotation3::from_matrix` computes it (the same
/// epsilon and identity guess, so bit for bit its result), but with at most
/// [`NEAREST_ROTATION_MAX_ITER`] iterations: the identity for a matrix that is not finite.
pub fn nearest_rotation(m: &Matrix3<f64>) -> Rotation3<f64> {
    if !m.iter().all(|x| x.is_finite()) {
        return Rotation3::identity();
    }
    Rotation3::from_matrix_eps(
        m,
        f64::EPSILON,
        NEAREST_ROTATION_MAX_ITER,
        Rotation3::identity(),
    )
}

/// The (w, x, y, z) quaternion of a rotation matrix.
pub fn quaternion_from_rotation(r: &Matrix3<f64>) -> [f64; 4] {
    let q = UnitQuaternion::from_rotation_matrix(&nearest_rotation(r));
    [q.w, q.i, q.j, q.k]
}

/// World angular velocity from roll-pitch-yaw rates (Section 4.1.1: nu_dot_hmn -> omega_hmn):
/// omega = psi_dot e3 + Rz theta_dot e2 + Rz Ry phi_dot e1.
pub fn world_omega_from_rpy_rates(v: &Vector3<f64>, v_dot: &Vector3<f64>) -> Vector3<f64> {
    let (st, ct) = v.y.sin_cos();
    let (sp, cp) = v.z.sin_cos();
    Vector3::new(
        cp * ct * v_dot.x - sp * v_dot.y,
        sp * ct * v_dot.x + cp * v_dot.y,
        -st * v_dot.x + v_dot.z,
    )
}

/// E^{-1}(v) of Eq. 44: body rates from roll-pitch-yaw rates, ^Q omega = E^{-1}(v) v_dot.
pub fn e_inverse(v: &Vector3<f64>) -> Matrix3<f64> {
    let (sf, cf) = v.x.sin_cos();
    let (st, ct) = v.y.sin_cos();
    e_inverse_from((sf, cf), (st, ct))
}

/// E^{-1}(v) from (sin phi, cos phi) and (sin theta, cos theta), for a caller that has them.
pub fn e_inverse_from((sf, cf): (f64, f64), (st, ct): (f64, f64)) -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, -st, 0.0, cf, sf * ct, 0.0, -sf, cf * ct)
}

/// Wraps an angle into (-pi, pi].
pub fn wrap_angle(a: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    let w = (a + std::f64::consts::PI).rem_euclid(two_pi) - std::f64::consts::PI;
    if w <= -std::f64::consts::PI {
        w + two_pi
    } else {
        w
    }
}

/// Attitude error as a rotation vector in F_W: log(R_ref R^T). To first order it equals
/// T(v) (v_ref - v), the world-frame image of the roll-pitch-yaw error of Eq. 35, but it has no
/// gimbal singularity and no angle wrapping.
pub fn attitude_error(r_ref: &Matrix3<f64>, r: &Matrix3<f64>) -> Vector3<f64> {
    // Through the quaternion (Shepperd's method): the axis-angle of the matrix itself takes
    // acos((trace - 1) / 2), which is NaN when round-off pushes the trace of a near-identity past 3.
    let e = Rotation3::from_matrix_unchecked(r_ref * r.transpose());
    UnitQuaternion::from_rotation_matrix(&e).scaled_axis()
}
