//! Frames and attitude conventions shared by the plant's outputs.
//!
//! World frame F_W: z up (gravity along -e3). Body frames: the payload's F_P at the box centre, each
//! quadrotor's F_Qi at its centre of mass, north-west-up (Sec. 3.2.2). Orientations are unit
//! quaternions (w, x, y, z) rotating body vectors into F_W.

use rapier3d_f64::math::{Rotation, Vector};

/// The paper's roll-pitch-yaw v = (phi, theta, psi) in rad of `q`, with
/// W_R_B = Rz(psi) Ry(theta) Rx(phi) (fixed-axis x-y-z; Sec. 3.1). theta is clamped to [-pi/2, pi/2].
pub fn rpy(q: &Rotation) -> [f64; 3] {
    let (w, x, y, z) = (q.w, q.x, q.y, q.z);
    let phi = (2.0 * (w * x + y * z)).atan2(1.0 - 2.0 * (x * x + y * y));
    let theta = (2.0 * (w * y - z * x)).clamp(-1.0, 1.0).asin();
    let psi = (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
    [phi, theta, psi]
}

/// The unit quaternion of roll-pitch-yaw `v` (inverse of [`rpy`]).
pub fn quat_from_rpy(v: [f64; 3]) -> Rotation {
    let [phi, theta, psi] = v;
    Rotation::from_rotation_z(psi)
        * Rotation::from_rotation_y(theta)
        * Rotation::from_rotation_x(phi)
}

/// Quaternion as the output order (w, x, y, z), sign fixed so that w >= 0.
pub fn quat_wxyz(q: &Rotation) -> [f64; 4] {
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.x, s * q.y, s * q.z]
}

pub fn vec3(v: [f64; 3]) -> Vector {
    Vector::new(v[0], v[1], v[2])
}

pub fn arr3(v: Vector) -> [f64; 3] {
    [v.x, v.y, v.z]
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod tests {
    use super::*;

    #[test]
    fn rpy_round_trips() {
        for v in [[0.1, -0.2, 0.3], [-1.0, 0.5, -2.5], [0.0, 0.0, 3.0]] {
            let back = rpy(&quat_from_rpy(v));
            for k in 0..3 {
                assert!((back[k] - v[k]).abs() < 1e-12, "{v:?} -> {back:?}");
            }
        }
    }

    #[test]
    fn yaw_rotates_x_to_y() {
        let q = quat_from_rpy([0.0, 0.0, std::f64::consts::FRAC_PI_2]);
        let ex = q * Vector::X;
        assert!((ex - Vector::Y).length() < 1e-12);
    }
}
