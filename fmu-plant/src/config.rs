//! The plant's physical parameters and initial configuration (SI units, world frame z up).

use serde::{Deserialize, Serialize};

use acts_interface::geometry as nominal;
use acts_interface::{Geometry, Obstacle, Start};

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
    /// Initial slack: the anchor starts this much closer to B_i than rho_i, m (0: taut; negative:
    /// pre-stretched, for an elastic cable starting at its static tension).
    pub slack0: f64,
}

/// How the cables are modelled (the FMU's Integer parameter `cable.model`: 0 rigid, 1 elastic).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub enum CableModel {
    /// Massless inextensible rope (rapier rope joint, a hard maximum-distance limit): taut at
    /// exactly rho_i, slack below it; its tension is whatever impulse the solver needs, so it snaps.
    Rigid,
    /// Massless unilateral Kelvin-Voigt cable: tension t_i = max(0, k_i x_i + c x_i_dot) while
    /// stretched by x_i = |A_i - B_i| - rho_i > 0, zero when shorter than rho_i (a cable cannot push).
    /// k_i = `ea` / rho_i. Solved implicitly inside rapier's constraint solver (physics/cable.rs).
    Elastic {
        /// Axial stiffness EA, N per unit strain (k_i = EA / rho_i in N/m).
        ea: f64,
        /// Axial damping c, N.s/m (the same for every cable).
        damping: f64,
    },
}

impl CableModel {
    /// The default elastic cable: 1 mm braided UHMWPE (Dyneema) cord, EA = 3e4 N,
    /// c = 6 N.s/m (a 2 % damping ratio for a quadrotor on 1 m of it); fmu-plant/README.md,
    /// "Cable models", gives the sources and the reasoning.
    pub const DYNEEMA_1MM: CableModel = CableModel::Elastic {
        ea: DEFAULT_EA,
        damping: DEFAULT_DAMPING,
    };

    /// Axial stiffness k_i = EA / rho_i of a cable of length `length` (N/m); infinite when rigid.
    pub fn stiffness(&self, length: f64) -> f64 {
        match *self {
            CableModel::Rigid => f64::INFINITY,
            CableModel::Elastic { ea, .. } => ea / length,
        }
    }
}

/// EA of the default elastic cable, N (fmu-plant/README.md, "Cable models").
pub const DEFAULT_EA: f64 = 3.0e4;
/// Axial damping of the default elastic cable, N.s/m (fmu-plant/README.md, "Cable models").
pub const DEFAULT_DAMPING: f64 = 6.0;

/// Everything that defines one plant run.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct PlantConfig {
    pub payload: PayloadConfig,
    pub quad: QuadConfig,
    /// One per quadrotor: m = cables.len().
    pub cables: Vec<CableConfig>,
    /// Rigid ropes or elastic cables (every cable alike).
    pub cable_model: CableModel,
    /// Fixed obstacles, from the world file (`acts_interface::World`).
    #[serde(with = "obstacles_in_state")]
    pub obstacles: Vec<Obstacle>,
    /// g, m/s^2 (along -e3).
    pub gravity: f64,
    /// rapier steps per communication step (dt = h / substeps).
    pub substeps: usize,
    /// rapier's solver substeps inside each rapier step (`num_solver_iterations`): each one
    /// rebuilds every joint constraint from the current poses, the expensive part of a step.
    pub solver_iterations: usize,
    /// Projected Gauss-Seidel sweeps inside each solver substep (`num_internal_pgs_iterations`):
    /// cheap (no rebuild), and what couples the m cables sharing the payload. Defaults 1 substep x
    /// 4 sweeps: at h = 2 ms hover tensions within 0.05 % of the statics (2 x 1: 0.27 %), at 0.75x
    /// the cost of 2 x 1 (fmu-plant README, `PLANT_BENCH_EXPLORE=1 cargo bench --bench step`).
    pub pgs_iterations: usize,
    pub noise: NoiseConfig,
    pub seed: u64,
}

impl Default for QuadConfig {
    /// The plant's quadrotor of docs/interface.md (true inertia, anchor 5 cm below the centre of mass).
    fn default() -> Self {
        QuadConfig {
            mass: nominal::QUAD_MASS,
            inertia: nominal::QUAD_INERTIA_PLANT,
            anchor_offset: -nominal::QUAD_ANCHOR_OFFSET[2],
            radius: 0.15,
            half_height: 0.03,
            thrust_min: 0.0,
            thrust_max: 30.0,
            torque_max: [1.0, 1.0, 0.5],
        }
    }
}

impl PlantConfig {
    /// The nominal system of docs/interface.md at rest at `start`: payload box of
    /// `acts_interface::geometry`, the default formation (`Geometry::nominal`), payload and
    /// quadrotors rotated by the start yaw, quadrotors level, every cable taut (its anchor, not the
    /// centre of mass, at p + R b_i + rho_i n_i).
    pub fn nominal(m: usize, start: &Start) -> Self {
        let g = Geometry::nominal(m);
        let r = crate::math::quat_from_rpy([0.0, 0.0, start.yaw]);
        let cables = (0..m)
            .map(|i| {
                let b = g.attachment_points.get(i).copied().unwrap_or([0.0; 3]);
                let eta = g
                    .elevations
                    .get(i)
                    .copied()
                    .unwrap_or(nominal::ELEVATION_NOMINAL);
                let alpha = g.azimuths.get(i).copied().unwrap_or(0.0);
                let n_p = crate::math::vec3(nominal::cable_direction(eta, alpha));
                CableConfig {
                    attachment: b,
                    length: g
                        .cable_lengths
                        .get(i)
                        .copied()
                        .unwrap_or(nominal::CABLE_LENGTH),
                    n0: crate::math::arr3(r * n_p),
                    quad_rpy0: [0.0, 0.0, start.yaw],
                    slack0: 0.0,
                }
            })
            .collect();
        let [a, b, c] = nominal::PAYLOAD_SIZE;
        PlantConfig {
            payload: PayloadConfig {
                mass: nominal::PAYLOAD_MASS,
                half_extents: [a / 2.0, b / 2.0, c / 2.0],
                p0: start.position,
                rpy0: [0.0, 0.0, start.yaw],
            },
            quad: QuadConfig::default(),
            cables,
            cable_model: CableModel::Rigid,
            obstacles: Vec::new(),
            gravity: nominal::GRAVITY,
            substeps: 1,
            solver_iterations: 1,
            pgs_iterations: 4,
            noise: NoiseConfig::default(),
            seed: 1,
        }
    }

    pub fn m(&self) -> usize {
        self.cables.len()
    }
}

impl Default for PlantConfig {
    /// The nominal system with this build's m (`acts_interface::M`) at the default start.
    fn default() -> Self {
        PlantConfig::nominal(acts_interface::M, &Start::default())
    }
}

/// Obstacles inside the saved FMU state (bincode): the world format tags each obstacle with a
/// "type" field, which only self-describing formats can read back, so the state holds each as a
/// plain tuple instead, written straight from the slice (no text, no allocation per save).
mod obstacles_in_state {
    use acts_interface::Obstacle;
    use serde::{Deserialize, Deserializer, Serializer};

    /// Kind (0 box, 1 cylinder, 2 sphere), centre (F_W, m), sizes: a box's half extents (m) and
    /// yaw (rad), a cylinder's radius and height (m), a sphere's radius (m); zeros after.
    type Saved = (u8, [f64; 3], [f64; 4]);

    fn saved(o: &Obstacle) -> Saved {
        match *o {
            Obstacle::Box {
                centre,
                half_extents: [x, y, z],
                yaw,
            } => (0, centre, [x, y, z, yaw]),
            Obstacle::Cylinder {
                centre,
                radius,
                height,
            } => (1, centre, [radius, height, 0.0, 0.0]),
            Obstacle::Sphere { centre, radius } => (2, centre, [radius, 0.0, 0.0, 0.0]),
        }
    }

    fn obstacle((kind, centre, [a, b, c, d]): Saved) -> Result<Obstacle, String> {
        match kind {
            0 => Ok(Obstacle::Box {
                centre,
                half_extents: [a, b, c],
                yaw: d,
            }),
            1 => Ok(Obstacle::Cylinder {
                centre,
                radius: a,
                height: b,
            }),
            2 => Ok(Obstacle::Sphere { centre, radius: a }),
            k => Err(format!("unknown obstacle kind {k} in the FMU state")),
        }
    }

    pub fn serialize<S: Serializer>(obstacles: &[Obstacle], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(obstacles.iter().map(saved))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Obstacle>, D::Error> {
        Vec::<Saved>::deserialize(d)?
            .into_iter()
            .map(obstacle)
            .collect::<Result<_, _>>()
            .map_err(serde::de::Error::custom)
    }
}
