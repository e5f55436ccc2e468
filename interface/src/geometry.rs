//! Nominal physical parameters (paper Section 5) and the default cable formation.
//!
//! The formation avoids the cone trap (../shared/NOTES.md): if every cable pointed radially from the
//! payload centre at one elevation from one height, all cable lines would meet in one point and the
//! 6 x m wrench matrix of Eq. 21 would have rank 3. Here the azimuths alternate +-[`AZIMUTH_OFFSET`]
//! around the radial direction (both signs, so yaw moments of both signs exist with positive
//! tensions), and the offset is large (30 deg) so that the payload can be rolled and pitched by up to
//! 15 deg with a feasible tension distribution in [0.1, 10] N ([`LAYOUT`], docs/formation-layout.md: at
//! (12, 12) deg on t_min at the nominal elevation, with 0.98 N and 30 % of the weight in reserve when
//! opened to 35 deg; a 45 deg offset would hold it at 45 deg but fails the passage). Neighbours
//! that turn towards each other get a wider angular gap ([`GAP_SHIFT`]) so that quadrotors keep apart
//! at low elevations.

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
/// Azimuth offset of each cable from the radial direction of its attachment point (rad), for
/// up to [`LAYOUT_MAX_CABLES`] cables: large, so that the cables on each side of the box pull
/// along it and the formation can hold the payload tilted (docs/formation-layout.md).
pub const AZIMUTH_OFFSET: f64 = 30.0 * PI / 180.0;
/// Angular shift of the attachment points, as a fraction of the nominal spacing 2 pi / m: the
/// neighbours that turn towards each other start 1.8 spacings apart, the others 0.2.
pub const GAP_SHIFT: f64 = 0.4;
/// Heights z of the attachment points in F_P (m) of the even and the odd cables: every cable on
/// the top face's edge, so that a cable leaving far from radial never cuts into the box.
pub const ATTACHMENT_HEIGHTS: [f64; 2] = [PAYLOAD_SIZE[2] / 2.0, PAYLOAD_SIZE[2] / 2.0];

/// The shipped formation layout for up to [`LAYOUT_MAX_CABLES`] cables: what [`attachment_point`]
/// and [`nominal_azimuth`] build. With the payload rolled and pitched by up to 15 deg each it keeps
/// a tension distribution within [0.1, 10] N, with 20 % of the weight sideways in reserve up to
/// 12 deg (fmu-controller/tests/formation_layout.rs; docs/formation-layout.md compares it with the
/// alternatives).
pub const LAYOUT: Layout = Layout {
    azimuth_offset: AZIMUTH_OFFSET,
    gap_shift: GAP_SHIFT,
    heights: ATTACHMENT_HEIGHTS,
};

/// The largest formation [`LAYOUT`] is used for: at m = 9 its converging neighbours come within
/// 0.15 m of each other, so denser formations use [`LAYOUT_DENSE`].
pub const LAYOUT_MAX_CABLES: usize = 8;

/// The layout of formations with more than [`LAYOUT_MAX_CABLES`] cables (the layout shipped before
/// the tilt study): 20 deg offsets, gap shift 0.2, even cables on the top edge, odd ones at
/// mid-height. It keeps quadrotors 0.3 m apart up to m = 12 but slackens a cable at about 10 deg of
/// pitch (docs/formation-layout.md).
pub const LAYOUT_DENSE: Layout = Layout {
    azimuth_offset: 20.0 * PI / 180.0,
    gap_shift: 0.2,
    heights: [PAYLOAD_SIZE[2] / 2.0, 0.0],
};

/// The largest formation [`LAYOUT_DENSE`] is used for: at m = 13 its closest quadrotors come
/// within 0.22 m of each other (0.11 m at m = 16), so larger formations use [`LAYOUT_RINGS`].
pub const LAYOUT_DENSE_MAX_CABLES: usize = 12;

/// The layout of formations with more than [`LAYOUT_DENSE_MAX_CABLES`] cables (up to m = 16): the
/// same payload and 1 m cables, the attachment points alternating between the top edge (even
/// cables, z = +0.1 m) and the bottom edge (odd cables, z = -0.1 m) of the box's sides, so that
/// neighbouring anchors lie on two rings 0.2 m apart in height at every elevation; 20 deg offsets,
/// odd cables turning clockwise (the sign of [`LAYOUT_DENSE`]'s flipped, with the gap shift's, so
/// that each converging pair starts 1.8 spacings apart). At m = 16 the quadrotor centres stay
/// 0.335 m apart over the commanded 25-70 deg, where LAYOUT_DENSE gives 0.11 m and no layout of
/// the family with both families on the top edge or one at mid-height reaches 0.3 m
/// (interface/tests/geometry.rs, docs/formation-layout.md).
pub const LAYOUT_RINGS: Layout = Layout {
    azimuth_offset: -20.0 * PI / 180.0,
    gap_shift: -0.4,
    heights: [PAYLOAD_SIZE[2] / 2.0, -PAYLOAD_SIZE[2] / 2.0],
};

/// The layout of an m-cable formation: [`LAYOUT`] up to [`LAYOUT_MAX_CABLES`], [`LAYOUT_DENSE`] up
/// to [`LAYOUT_DENSE_MAX_CABLES`], else [`LAYOUT_RINGS`]. Each is kept where it is used already (the
/// bench's figures at m = 6..12 stay comparable); the next one only where the previous one lets
/// quadrotors come closer than 0.3 m.
pub fn layout(m: usize) -> Layout {
    if m <= LAYOUT_MAX_CABLES {
        LAYOUT
    } else if m <= LAYOUT_DENSE_MAX_CABLES {
        LAYOUT_DENSE
    } else {
        LAYOUT_RINGS
    }
}

/// Where the cables attach on the payload box and which way they point, for any number of cables:
/// the attachment points lie on the box's sides at angles beta_i (about z of F_P), shifted
/// alternately by +-`gap_shift` of the spacing 2 pi / m; cable i points at azimuth
/// beta_i -+ `azimuth_offset` (even cables clockwise, odd ones counter-clockwise).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layout {
    /// Azimuth offset of each cable from the radial direction of its attachment point (rad);
    /// negative turns even cables counter-clockwise and odd ones clockwise.
    pub azimuth_offset: f64,
    /// Angular shift of the attachment points, a fraction of the nominal spacing 2 pi / m.
    pub gap_shift: f64,
    /// z of the attachment points in F_P (m): even cables, odd cables.
    pub heights: [f64; 2],
}

impl Layout {
    /// Angle beta_i (rad, about z of F_P from x) of the i-th attachment point, i in 0..m.
    fn attachment_angle(&self, i: usize, m: usize) -> f64 {
        let spacing = 2.0 * PI / m as f64;
        let sign = if is_even(i) { 1.0 } else { -1.0 };
        spacing * (i as f64 + 0.5) + sign * self.gap_shift * spacing
    }

    /// Attachment point ^P b_i in F_P (m), i in 0..m: where the ray at angle beta_i meets the
    /// box's side, at the height of its family.
    pub fn attachment_point(&self, i: usize, m: usize) -> [f64; 3] {
        let beta = self.attachment_angle(i, m);
        let (s, c) = beta.sin_cos();
        let [a, b, _] = PAYLOAD_SIZE;
        let reach = |half: f64, dir: f64| {
            if dir.abs() > 1e-12 {
                half / dir.abs()
            } else {
                f64::INFINITY
            }
        };
        let r = reach(a / 2.0, c).min(reach(b / 2.0, s));
        let [even, odd] = self.heights;
        let z = if is_even(i) { even } else { odd };
        [r * c, r * s, z]
    }

    /// Azimuth ^P alpha_i of cable i in F_P (rad), Eq. 26: radial -+ `azimuth_offset`.
    pub fn azimuth(&self, i: usize, m: usize) -> f64 {
        let sign = if is_even(i) { -1.0 } else { 1.0 };
        self.attachment_angle(i, m) + sign * self.azimuth_offset
    }

    /// The geometry of this layout for m cables, every cable at elevation `eta` (rad) and of the
    /// nominal length.
    pub fn geometry(&self, m: usize, eta: f64) -> Geometry {
        Geometry {
            attachment_points: (0..m).map(|i| self.attachment_point(i, m)).collect(),
            azimuths: (0..m).map(|i| self.azimuth(i, m)).collect(),
            elevations: vec![eta; m],
            cable_lengths: vec![CABLE_LENGTH; m],
        }
    }
}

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

/// Attachment point ^P b_i in F_P (m), i in 0..m, of the m-cable [`layout`].
pub fn attachment_point(i: usize, m: usize) -> [f64; 3] {
    layout(m).attachment_point(i, m)
}

/// Nominal azimuth ^P alpha_i of cable i in F_P (rad), Eq. 26, of the m-cable [`layout`]: radial
/// -+ its azimuth offset. Even cables turn clockwise, odd ones counter-clockwise, away from their
/// near neighbour.
pub fn nominal_azimuth(i: usize, m: usize) -> f64 {
    layout(m).azimuth(i, m)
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
        layout(m).geometry(m, ELEVATION_NOMINAL)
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
