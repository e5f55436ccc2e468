//! The sphere approximation of the system used by the obstacle avoidance (Fig. 4a), all in F_W:
//!
//! - the payload P: one sphere centred at p (the origin of F_P) with radius r_P;
//! - cable i together with its quadrotor, C_i: `k` spheres of radius r_c centred on the cable at
//!   `l_j = j rho_i / (k + 1)`, j = 1..k, from B_i, plus the quadrotor's sphere of radius r_Q at the
//!   anchor A_i (`l = rho_i`). The centres are `xi_i + l_j n_i`, `xi_i = p + b_i` (Eq. 1).
//!
//! `l_j` is the lever arm of Eq. 28 (distance from the sphere's centre to B_i).

use serde::{Deserialize, Serialize};

use acts_interface::geometry::PAYLOAD_SIZE;
use nalgebra::Vector3;

/// Sizes of the spheres, m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SphereParams {
    /// r_P (m): payload sphere radius.
    pub payload_radius: f64,
    /// r_c (m): radius of each cable sphere.
    pub cable_radius: f64,
    /// k: cable spheres per cable (the quadrotor's sphere comes on top).
    pub spheres_per_cable: usize,
    /// r_Q (m): quadrotor sphere radius.
    pub quad_radius: f64,
}

impl Default for SphereParams {
    /// The payload's bounding sphere (half the box diagonal, 0.51 m for the nominal box), four
    /// 5 cm cable spheres, and a 0.25 m quadrotor sphere (rotors included).
    fn default() -> Self {
        let [a, b, c] = PAYLOAD_SIZE;
        SphereParams {
            payload_radius: 0.5 * (a * a + b * b + c * c).sqrt(),
            cable_radius: 0.05,
            spheres_per_cable: 4,
            quad_radius: 0.25,
        }
    }
}

/// One sphere S_j of a cable set C_i.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CableSphere {
    /// Centre (m), F_W.
    pub centre: Vector3<f64>,
    /// Radius (m).
    pub radius: f64,
    /// l_j (m): distance from the centre to B_i along the cable.
    pub lever: f64,
}

/// The most cable spheres per cable [`SphereModel::new`] takes: the default 4 cover a 1 m cable with
/// 5 cm spheres every 20 cm; 64 would space them 1.5 cm apart. The count only comes from code or an
/// FMU state (it is no FMU parameter), and every sample visits every sphere of every cable for every
/// obstacle: an unbounded count read from a corrupt state made one restore take minutes.
pub const MAX_SPHERES_PER_CABLE: usize = 64;

/// The sphere model with validated sizes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereModel {
    params: SphereParams,
}

impl SphereModel {
    pub fn new(params: SphereParams) -> Result<Self, String> {
        let radii = [
            params.payload_radius,
            params.cable_radius,
            params.quad_radius,
        ];
        if !radii.iter().all(|r| r.is_finite() && *r >= 0.0) {
            return Err("spheres: radii must be finite and >= 0".into());
        }
        if params.spheres_per_cable > MAX_SPHERES_PER_CABLE {
            return Err(format!(
                "spheres: at most {MAX_SPHERES_PER_CABLE} spheres per cable, got {}",
                params.spheres_per_cable
            ));
        }
        Ok(SphereModel { params })
    }

    pub fn params(&self) -> &SphereParams {
        &self.params
    }

    /// The payload sphere (centre p, radius r_P).
    pub fn payload(&self, p: &Vector3<f64>) -> (Vector3<f64>, f64) {
        (*p, self.params.payload_radius)
    }

    /// |C_i|: spheres per cable including the quadrotor's.
    pub fn cable_set_size(&self) -> usize {
        self.params.spheres_per_cable + 1
    }

    /// The spheres of C_i for the cable from `xi` (B_i, m, F_W) along the unit `n` with length `rho`.
    pub fn cable(
        &self,
        xi: Vector3<f64>,
        n: Vector3<f64>,
        rho: f64,
    ) -> impl Iterator<Item = CableSphere> {
        let k = self.params.spheres_per_cable;
        let (r_c, r_q) = (self.params.cable_radius, self.params.quad_radius);
        (1..=k + 1).map(move |j| {
            let lever = rho * j as f64 / (k + 1) as f64;
            CableSphere {
                centre: xi + n * lever,
                radius: if j == k + 1 { r_q } else { r_c },
                lever,
            }
        })
    }
}
