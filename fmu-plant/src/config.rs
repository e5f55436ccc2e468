//! The plant's physical parameters and initial configuration (SI units, world frame z up).

use serde::{Deserialize, Serialize};

use crate::sensors::NoiseConfig;

/// The payload: a rigid box of uniform density (Sec. 5: 1.5 kg).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PayloadConfig {
    /// m_P, kg.
    pub mass: f64,
    /// Box half extents along the axes of F_P, m.
    pub half_extents: [f64; 3],
    /// Initial position p of F_P's origin (the box centre) in F_W, m.
    pub p0: [f64; 3],
    /// Initial roll-pitch-yaw v of F_P, rad.
    pub rpy0: [f64; 3],
}

/// One quadrotor (every quadrotor is the same airframe).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct QuadConfig {
    /// m_i, kg.
    pub mass: f64,
    /// True principal inertia J_i in F_Qi, kg m^2 (Sec. 5; deliberately not the controller's).
    pub inertia: [f64; 3],
    /// Distance of the cable anchor below the centre of mass along -z of F_Qi, m
    /// (Fig. 9a: Assumption 1 is violated on purpose).
    pub anchor_offset: f64,
    /// Collision shape: a flat cylinder about body z, radius and half height, m.
    pub radius: f64,
    pub half_height: f64,
    /// Thrust saturation [thrust_min, thrust_max], N.
    pub thrust_min: f64,
    pub thrust_max: f64,
    /// Body torque saturation |zeta_k| <= torque_max[k], N m.
    pub torque_max: [f64; 3],
}

/// One cable: attachment point B_i on the payload, length, initial direction.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CableConfig {
    /// P_b_i: B_i in F_P, m.
    pub attachment: [f64; 3],
    /// rho_i, m (the rope's maximum distance).
    pub length: f64,
    /// Initial unit direction n_i from B_i to the anchor, in F_W (normalized on use).
    pub n0: [f64; 3],
    /// Initial roll-pitch-yaw of quadrotor i, rad.
    pub quad_rpy0: [f64; 3],
    /// Initial slack: the anchor starts this much closer to B_i than rho_i, m (0: taut).
    pub slack0: f64,
}

/// A fixed obstacle. Cylinders stand upright (axis along world z).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub enum ObstacleShape {
    Box { half_extents: [f64; 3] },
    Cylinder { radius: f64, half_height: f64 },
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Obstacle {
    pub shape: ObstacleShape,
    /// Centre in F_W, m.
    pub center: [f64; 3],
    /// Rotation about world z, rad.
    pub yaw: f64,
}

/// Everything that defines one plant run.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PlantConfig {
    pub payload: PayloadConfig,
    pub quad: QuadConfig,
    /// One per quadrotor: m = cables.len().
    pub cables: Vec<CableConfig>,
    pub obstacles: Vec<Obstacle>,
    /// g, m/s^2 (along -e3).
    pub gravity: f64,
    /// rapier steps per communication step (dt = h / substeps).
    pub substeps: usize,
    /// rapier's solver substeps inside each rapier step (`num_solver_iterations`).
    pub solver_iterations: usize,
    pub noise: NoiseConfig,
    pub seed: u64,
}

impl Default for QuadConfig {
    fn default() -> Self {
        QuadConfig {
            mass: 0.7368,
            inertia: [0.005095, 0.005217, 0.009955],
            anchor_offset: 0.05,
            radius: 0.2,
            half_height: 0.03,
            thrust_min: 0.0,
            thrust_max: 30.0,
            torque_max: [1.0, 1.0, 0.5],
        }
    }
}

impl Default for PayloadConfig {
    fn default() -> Self {
        PayloadConfig {
            mass: 1.5,
            half_extents: [0.3, 0.2, 0.05],
            p0: [0.0, 0.0, 1.0],
            rpy0: [0.0, 0.0, 0.0],
        }
    }
}

impl PlantConfig {
    /// A formation of m cables of length `rho` around the default payload: attachment points on the
    /// box's sides, alternating top and bottom; cables at elevation `eta`, their azimuths offset by
    /// +-15 deg from radial so the lines neither meet in one point nor all cross the z axis
    /// (NOTES.md cone trap: pose control needs a full-rank wrench matrix, Eq. 21).
    pub fn ring(m: usize, rho: f64, eta: f64) -> Self {
        let payload = PayloadConfig::default();
        let [hx, hy, hz] = payload.half_extents;
        let cables = (0..m)
            .map(|i| {
                let alpha = std::f64::consts::TAU * (i as f64 + 0.5) / m as f64;
                let (s, c) = alpha.sin_cos();
                // Ray from the centre to the box's side at azimuth alpha.
                let k = (hx / c.abs().max(1e-12)).min(hy / s.abs().max(1e-12));
                let (z, delta) = if i % 2 == 0 { (hz, 0.26) } else { (-hz, -0.26) };
                let (sn, cn) = (alpha + delta).sin_cos();
                CableConfig {
                    attachment: [k * c, k * s, z],
                    length: rho,
                    n0: [eta.cos() * cn, eta.cos() * sn, eta.sin()],
                    quad_rpy0: [0.0; 3],
                    slack0: 0.0,
                }
            })
            .collect();
        PlantConfig {
            payload,
            quad: QuadConfig::default(),
            cables,
            obstacles: Vec::new(),
            gravity: 9.81,
            substeps: 2,
            solver_iterations: 4,
            noise: NoiseConfig::default(),
            seed: 1,
        }
    }

    pub fn m(&self) -> usize {
        self.cables.len()
    }
}

impl Default for PlantConfig {
    fn default() -> Self {
        PlantConfig::ring(8, 1.0, 45f64.to_radians())
    }
}
