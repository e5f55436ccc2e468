//! Nominal physical parameters (paper Section 5) and the default cable formation.
//!
//! The formation avoids the cone trap (../shared/NOTES.md): if every cable pointed radially from the
//! payload centre at one elevation from one height, all cable lines would meet in one point and the
//! 6 x m wrench matrix of Eq. 21 would have rank 3. Here the attachment points alternate between two
//! heights and the azimuths alternate +-[`AZIMUTH_OFFSET`] around the radial direction (both signs, so
//! yaw moments of both signs exist with positive tensions). Neighbours that turn towards each other
//! get a wider angular gap ([`GAP_SHIFT`]) so that quadrotors keep apart at low elevations.

use std::f64::consts::PI;

/// Standard gravity g (m/s^2); gravity acts along -z of F_W.
pub const GRAVITY: f64 = 9.81;
/// Payload mass m_P (kg), a uniform box (Section 5).
pub const PAYLOAD_MASS: f64 = 1.5;
/// Payload box edge lengths along x, y, z of F_P (m). The paper does not give them.
pub const PAYLOAD_SIZE: [f64; 3] = [0.8, 0.6, 0.2];
/// Quadrotor mass m_i (kg), Section 5.
pub const QUAD_MASS: f64 = 0.7368;
/// Quadrotor inertia used by the controller, diag(J_i) in the NWU body frame (kg m^2), Section 5.
pub const QUAD_INERTIA_CONTROLLER: [f64; 3] = [0.005131, 0.005185, 0.009955];
/// Quadrotor principal inertia of the simulated vehicle (kg m^2), Section 5 ("measured").
pub const QUAD_INERTIA_PLANT: [f64; 3] = [0.005095, 0.005217, 0.009955];
/// Anchor A_i in the quadrotor body frame (m): below the centre of mass, as on the paper's plant
/// (violating Assumption 1 on purpose). The controller assumes the anchor at the centre of mass.
pub const QUAD_ANCHOR_OFFSET: [f64; 3] = [0.0, 0.0, -0.05];
/// Cable length rho_i (m), equal for all cables.
pub const CABLE_LENGTH: f64 = 1.0;
/// Tension bounds t_min, t_max (N), Eq. 22 and Section 5.
pub const TENSION_MIN: f64 = 0.1;
pub const TENSION_MAX: f64 = 10.0;
/// Nominal (initial) elevation ^P eta_i of every cable in F_P (rad), Eq. 26.
pub const ELEVATION_NOMINAL: f64 = 45.0 * PI / 180.0;
/// Range of elevations the operator may command (rad): the input shaper's limits (Appendix A).
/// The formation keeps a full-rank wrench matrix over this whole range (tested).
pub const ELEVATION_MIN: f64 = 25.0 * PI / 180.0;
pub const ELEVATION_MAX: f64 = 70.0 * PI / 180.0;
/// Azimuth offset of each cable from the radial direction of its attachment point (rad).
pub const AZIMUTH_OFFSET: f64 = 20.0 * PI / 180.0;
/// Angular shift of the attachment points, as a fraction of the nominal spacing 2 pi / m.
pub const GAP_SHIFT: f64 = 0.2;

/// Payload inertia about its centre of mass in F_P, ^C I_C of a uniform box (kg m^2, diagonal).
pub fn payload_inertia() -> [f64; 3] {
    let [a, b, c] = PAYLOAD_SIZE;
    let k = PAYLOAD_MASS / 12.0;
    [
        k * (b * b + c * c),
        k * (a * a + c * c),
        k * (a * a + b * b),
    ]
}

/// Angle beta_i (rad, about z of F_P from x) of the i-th attachment point, i in 0..m.
fn attachment_angle(i: usize, m: usize) -> f64 {
    let spacing = 2.0 * PI / m as f64;
    let sign = if is_even(i) { 1.0 } else { -1.0 };
    spacing * (i as f64 + 0.5) + sign * GAP_SHIFT * spacing
}

/// Attachment point ^P b_i in F_P (m), i in 0..m: where the ray at angle beta_i meets the box's
/// side; even i on the top face edge (z = +h/2), odd i at mid-height (z = 0).
pub fn attachment_point(i: usize, m: usize) -> [f64; 3] {
    let beta = attachment_angle(i, m);
    let (s, c) = beta.sin_cos();
    let [a, b, h] = PAYLOAD_SIZE;
    let reach = |half: f64, dir: f64| {
        if dir.abs() > 1e-12 {
            half / dir.abs()
        } else {
            f64::INFINITY
        }
    };
    let r = reach(a / 2.0, c).min(reach(b / 2.0, s));
    let z = if is_even(i) { h / 2.0 } else { 0.0 };
    [r * c, r * s, z]
}

/// Nominal azimuth ^P alpha_i of cable i in F_P (rad), Eq. 26: radial +- [`AZIMUTH_OFFSET`].
/// Even cables turn clockwise, odd ones counter-clockwise, away from their near neighbour.
pub fn nominal_azimuth(i: usize, m: usize) -> f64 {
    let sign = if is_even(i) { -1.0 } else { 1.0 };
    attachment_angle(i, m) + sign * AZIMUTH_OFFSET
}

/// Cable direction ^P n_i from elevation eta and azimuth alpha (rad), Eq. 26.
pub fn cable_direction(eta: f64, alpha: f64) -> [f64; 3] {
    let (se, ce) = eta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    [ce * ca, ce * sa, se]
}

/// The nominal geometry of an m-cable system, as plain numbers (no linear-algebra dependency).
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// ^P b_i (m), one per cable.
    pub attachment_points: Vec<[f64; 3]>,
    /// ^P alpha_i (rad), one per cable.
    pub azimuths: Vec<f64>,
    /// ^P eta_i (rad), one per cable.
    pub elevations: Vec<f64>,
    /// rho_i (m), one per cable.
    pub cable_lengths: Vec<f64>,
}

impl Geometry {
    /// The default formation for m cables at the nominal elevation.
    pub fn nominal(m: usize) -> Self {
        Geometry {
            attachment_points: (0..m).map(|i| attachment_point(i, m)).collect(),
            azimuths: (0..m).map(|i| nominal_azimuth(i, m)).collect(),
            elevations: vec![ELEVATION_NOMINAL; m],
            cable_lengths: vec![CABLE_LENGTH; m],
        }
    }

    /// Anchor positions ^P a_i - p in F_P (m) for the payload at rest: b_i + rho_i n_i (Eq. 1).
    pub fn anchors_in_payload_frame(&self) -> Vec<[f64; 3]> {
        self.attachment_points
            .iter()
            .zip(&self.azimuths)
            .zip(&self.elevations)
            .zip(&self.cable_lengths)
            .map(|(((b, &alpha), &eta), &rho)| {
                let n = cable_direction(eta, alpha);
                [b[0] + rho * n[0], b[1] + rho * n[1], b[2] + rho * n[2]]
            })
            .collect()
    }
}

/// Even-numbered cables (0-based) form one of the two alternating families of the formation.
fn is_even(i: usize) -> bool {
    i & 1 == 0
}
