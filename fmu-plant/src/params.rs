//! The FMU's parameters as set by the importer, and the [`PlantConfig`] they define.

use std::path::Path;

use acts_interface::geometry as nominal;
use acts_interface::world::{Spec, DEFAULT_WORLD};
use acts_interface::{Geometry, Start, World, M};
use serde::{Deserialize, Serialize};

use crate::config::{
    CableConfig, CableModel, PlantConfig, QuadConfig, DEFAULT_DAMPING, DEFAULT_EA,
};
use crate::math::{arr3, quat_from_rpy, vec3};
use crate::sensors::NoiseConfig;

/// One cable's parameters; the initial direction is ^P n_i(eta_i, alpha_i) of Eq. 26 in F_P.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct CableParams {
    /// ^P b_i, m.
    pub b: [f64; 3],
    /// rho_i, m.
    pub length: f64,
    /// Initial ^P alpha_i and ^P eta_i, rad.
    pub azimuth: f64,
    pub elevation: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Params {
    pub payload_mass: f64,
    /// Box edge lengths along the axes of F_P, m.
    pub payload_size: [f64; 3],
    pub cables: [CableParams; M],
    /// `cable.model`: 0 rigid rope (rapier rope joint), 1 elastic (unilateral spring-damper).
    pub cable_model: i32,
    /// `cable.EA`: the elastic cable's axial stiffness EA, N per unit strain (k_i = EA / rho_i).
    pub cable_ea: f64,
    /// `cable.damping`: the elastic cable's axial damping, N.s/m.
    pub cable_damping: f64,
    pub quad: QuadConfig,
    pub gravity: f64,
    pub substeps: i32,
    pub solver_iterations: i32,
    pub pgs_iterations: i32,
    pub noise: NoiseConfig,
    pub seed: i32,
    /// The world as [`World::resolve`] names it (default [`DEFAULT_WORLD`], as the
    /// controller's); its start pose replaces `start`.
    pub world: String,
    /// The start pose when `world` is empty (no obstacles).
    pub start: Start,
    /// Start every quadrotor tilted along its static hover thrust (minimum-norm tensions of the
    /// formation, `hover::static_tensions`) instead of level, elastic cables stretched by those
    /// tensions: the system then starts in equilibrium.
    pub hover_attitude: bool,
}

impl Default for Params {
    fn default() -> Self {
        let g = Geometry::nominal(M);
        let cables = std::array::from_fn(|i| CableParams {
            b: g.attachment_points.get(i).copied().unwrap_or([0.0; 3]),
            length: g
                .cable_lengths
                .get(i)
                .copied()
                .unwrap_or(nominal::CABLE_LENGTH),
            azimuth: g.azimuths.get(i).copied().unwrap_or(0.0),
            elevation: g
                .elevations
                .get(i)
                .copied()
                .unwrap_or(nominal::ELEVATION_NOMINAL),
        });
        let cfg = PlantConfig::default();
        Params {
            payload_mass: nominal::PAYLOAD_MASS,
            payload_size: nominal::PAYLOAD_SIZE,
            cables,
            cable_model: 0,
            cable_ea: DEFAULT_EA,
            cable_damping: DEFAULT_DAMPING,
            quad: QuadConfig::default(),
            gravity: nominal::GRAVITY,
            substeps: cfg.substeps as i32,
            solver_iterations: cfg.solver_iterations as i32,
            pgs_iterations: cfg.pgs_iterations as i32,
            noise: NoiseConfig::default(),
            seed: 1,
            world: DEFAULT_WORLD.to_string(),
            start: Start::default(),
            hover_attitude: true,
        }
    }
}

impl Params {
    /// The world ([`World::resolve`]); an empty name gives no obstacles and `start`.
    fn world(&self, resources: Option<&Path>) -> Result<World, String> {
        match Spec::parse(&self.world) {
            Spec::None => Ok(World::empty(self.start.clone())),
            _ => World::resolve(&self.world, resources).map_err(|e| e.to_string()),
        }
    }

    /// The plant configuration: every cable taut, every quadrotor at the payload's start yaw, level
    /// or (`hover_attitude`) tilted along its static hover thrust.
    pub fn config(&self, resources: Option<&Path>) -> Result<PlantConfig, String> {
        let world = self.world(resources)?;
        let start = &world.start;
        let positive = |x: i32, what: &str| {
            usize::try_from(x)
                .ok()
                .filter(|n| *n >= 1)
                .ok_or(format!("{what} must be >= 1, got {x}"))
        };
        let r = quat_from_rpy([0.0, 0.0, start.yaw]);
        let mut cfg = PlantConfig::nominal(M, start);
        cfg.payload.mass = self.payload_mass;
        cfg.payload.half_extents = self.payload_size.map(|a| 0.5 * a);
        cfg.cables = self
            .cables
            .iter()
            .map(|c| CableConfig {
                attachment: c.b,
                length: c.length,
                n0: arr3(r * vec3(nominal::cable_direction(c.elevation, c.azimuth))),
                quad_rpy0: [0.0, 0.0, start.yaw],
                slack0: 0.0,
            })
            .collect();
        cfg.cable_model = match self.cable_model {
            0 => CableModel::Rigid,
            1 => CableModel::Elastic {
                ea: self.cable_ea,
                damping: self.cable_damping,
            },
            x => {
                return Err(format!(
                    "cable.model must be 0 (rigid) or 1 (elastic), got {x}"
                ))
            }
        };
        cfg.quad = self.quad.clone();
        cfg.obstacles = world.obstacles;
        cfg.gravity = self.gravity;
        cfg.substeps = positive(self.substeps, "substeps")?;
        cfg.solver_iterations = positive(self.solver_iterations, "solver_iterations")?;
        cfg.pgs_iterations = positive(self.pgs_iterations, "pgs_iterations")?;
        cfg.noise = self.noise;
        cfg.seed = self.seed as u32 as u64;
        if self.hover_attitude {
            let t = crate::hover::static_tensions(&cfg)
                .ok_or("hover_attitude: the formation's wrench matrix is singular")?;
            crate::hover::tilt_for_statics(&mut cfg, &t);
            // Elastic cables start stretched by their static tension, x_i = t_i / k_i.
            let model = cfg.cable_model;
            for (c, t) in cfg.cables.iter_mut().zip(&t) {
                let k = model.stiffness(c.length);
                if k.is_finite() {
                    c.slack0 = -t.max(0.0) / k;
                }
            }
        }
        Ok(cfg)
    }
}
