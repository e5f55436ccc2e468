//! Obstacle avoidance (Section 4.1.2, Eq. 27-28) with the derivatives needed by Eq. 29.
//!
//! For every sphere S_j of the system ([`super::spheres`]) and obstacle O_k, `delta_jk` is the
//! clearance and `d_jk` the unit direction from S_j to O_k ([`super::distance`]); `-U(delta_jk)
//! d_jk` is a repulsive velocity (m/s) pointing away from the obstacle.
//!
//! ```text
//!   p_dot_obs   = 1/|P|   sum_{S_j in P}   sum_k -U(delta_jk) d_jk                       (Eq. 27)
//!   omega_obs,i = 1/|C_i| sum_{S_j in C_i} sum_k (l_j / rho_i^2) n_i x (-U(delta_jk) d_jk)  (Eq. 28)
//! ```
//!
//! Two deliberate differences from Eq. 28 as printed, `(-U d_jk x n_i) l_j`:
//! - Order of the cross product: with d_jk pointing from the shape to the obstacle, the printed
//!   `(-U d) x n_i` turns the cable *towards* the obstacle (n_dot = omega x n has the sign of
//!   `+U (d - n n^T d)`). `n_i x (-U d)` is the angular velocity that moves the sphere along the
//!   repulsive velocity's component normal to the cable.
//! - The lever `l_j / rho_i^2` instead of `l_j` makes omega_obs,i an angular velocity in rad/s
//!   (U is m/s): the sphere at the quadrotor (l = rho_i) then moves at U, like the payload in
//!   Eq. 27. For the paper's 1 m cables the two coincide.
//!
//! `omega_dot_obs,i` and `p_ddot_obs` (needed for W_dot_obs, Eq. 29) are backward differences over
//! the sample time T, low-passed by a first-order filter with time constant tau_d (backward Euler:
//! `z(k) = z(k-1) + T/(tau_d + T) (raw(k) - z(k-1))`). The first sample has zero derivative.

use serde::{Deserialize, Serialize};

use acts_interface::Obstacle;
use nalgebra::{Matrix3, Vector3};

use super::distance::ObstacleShape;
use super::potential::Potential;
use super::spheres::{SphereModel, SphereParams};

/// Parameters of the obstacle avoidance, SI units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObstacleParams {
    pub potential: Potential,
    pub spheres: SphereParams,
    /// tau_d (s): time constant of the derivative filter.
    pub tau_d: f64,
    /// T (s): sample time.
    pub t_s: f64,
}

impl Default for ObstacleParams {
    fn default() -> Self {
        ObstacleParams {
            potential: Potential::default(),
            spheres: SphereParams::default(),
            tau_d: 0.05,
            t_s: 1e-3,
        }
    }
}

/// A numerically differentiated, first-order filtered 3-vector signal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct FilteredDerivative {
    last: Option<Vector3<f64>>,
    rate: Vector3<f64>,
}

impl FilteredDerivative {
    /// Feeds y(k) and returns the filtered derivative at k; `gain = T/(tau_d + T)`.
    fn update(&mut self, y: &Vector3<f64>, t_s: f64, gain: f64) -> Vector3<f64> {
        if let Some(last) = self.last {
            let raw = (y - last) / t_s;
            self.rate += (raw - self.rate) * gain;
        }
        self.last = Some(*y);
        self.rate
    }
}

/// What [`ObstacleAvoidance`] carries between samples: the derivative filters' memories and the
/// last outputs (p_dot_obs, omega_obs,i and their filtered derivatives, clearance), for FMU states,
/// read back: the owned twin of [`ObstacleStateRef`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObstacleState {
    p_dot: Vector3<f64>,
    p_ddot: Vector3<f64>,
    p_filter: FilteredDerivative,
    omega: Vec<Vector3<f64>>,
    omega_dot: Vec<Vector3<f64>>,
    omega_filters: Vec<FilteredDerivative>,
    min_clearance: f64,
}

/// [`ObstacleState`] borrowed from the running block, so that saving allocates nothing: same
/// fields, same order, so the same bincode (a `&T` serializes as `T`, a slice as a `Vec`).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ObstacleStateRef<'a> {
    p_dot: &'a Vector3<f64>,
    p_ddot: &'a Vector3<f64>,
    p_filter: &'a FilteredDerivative,
    omega: &'a [Vector3<f64>],
    omega_dot: &'a [Vector3<f64>],
    omega_filters: &'a [FilteredDerivative],
    min_clearance: f64,
}

/// Eq. 27-28 for a fixed set of obstacles and m cables; per-cable storage sized once.
#[derive(Clone, Debug)]
pub struct ObstacleAvoidance {
    params: ObstacleParams,
    spheres: SphereModel,
    obstacles: Vec<ObstacleShape>,
    /// ^P b_i (m) and rho_i (m).
    b_p: Vec<Vector3<f64>>,
    rho: Vec<f64>,
    p_dot: Vector3<f64>,
    p_ddot: Vector3<f64>,
    p_filter: FilteredDerivative,
    omega: Vec<Vector3<f64>>,
    omega_dot: Vec<Vector3<f64>>,
    omega_filters: Vec<FilteredDerivative>,
    min_clearance: f64,
}

/// Sum over the obstacles of the repulsive velocities `-U(delta) d` at one sphere, and the
/// smallest clearance seen.
pub fn repulsion(
    obstacles: &[ObstacleShape],
    potential: &Potential,
    centre: &Vector3<f64>,
    radius: f64,
) -> (Vector3<f64>, f64) {
    obstacles
        .iter()
        .fold((Vector3::zeros(), f64::INFINITY), |(v, min), o| {
            let prox = o.sphere_proximity(centre, radius);
            let u = potential.value(prox.distance);
            (v - prox.direction * u, min.min(prox.distance))
        })
}

impl ObstacleAvoidance {
    /// For obstacles `obstacles`, attachment points `b_p` (^P b_i, m) and cable lengths `rho` (m).
    pub fn new(
        params: ObstacleParams,
        obstacles: &[Obstacle],
        b_p: &[Vector3<f64>],
        rho: &[f64],
    ) -> Result<Self, String> {
        params.potential.validate()?;
        if !(params.t_s.is_finite()
            && params.t_s > 0.0
            && params.tau_d.is_finite()
            && params.tau_d >= 0.0)
        {
            return Err("obstacle avoidance: need T > 0 and tau_d >= 0".into());
        }
        if b_p.len() != rho.len() || rho.iter().any(|r| !(r.is_finite() && *r > 0.0)) {
            return Err(
                "obstacle avoidance: one positive cable length per attachment point".into(),
            );
        }
        let m = b_p.len();
        Ok(ObstacleAvoidance {
            params,
            spheres: SphereModel::new(params.spheres)?,
            obstacles: obstacles.iter().map(ObstacleShape::from).collect(),
            b_p: b_p.to_vec(),
            rho: rho.to_vec(),
            p_dot: Vector3::zeros(),
            p_ddot: Vector3::zeros(),
            p_filter: FilteredDerivative::default(),
            omega: vec![Vector3::zeros(); m],
            omega_dot: vec![Vector3::zeros(); m],
            omega_filters: vec![FilteredDerivative::default(); m],
            min_clearance: f64::INFINITY,
        })
    }

    pub fn params(&self) -> &ObstacleParams {
        &self.params
    }

    /// Eq. 28 for one cable: omega_obs,i (rad/s) and the smallest clearance of C_i (m).
    /// `xi` is B_i in F_W (m), `n` the unit cable direction, `rho` its length (m).
    pub fn cable_omega(
        &self,
        xi: &Vector3<f64>,
        n: &Vector3<f64>,
        rho: f64,
    ) -> (Vector3<f64>, f64) {
        let pot = &self.params.potential;
        let sp = self.spheres.params();
        // A sphere enclosing all of C_i: the distance is 1-Lipschitz, so no sphere of C_i is
        // closer to an obstacle than this one; obstacles beyond delta_max of it are skipped.
        let bound_centre = xi + n * (0.5 * rho);
        let bound_radius = 0.5 * rho + sp.cable_radius.max(sp.quad_radius);
        let mut sum = Vector3::zeros();
        let mut min = f64::INFINITY;
        for o in &self.obstacles {
            let bound = o.sphere_proximity(&bound_centre, bound_radius).distance;
            if bound >= pot.delta_max {
                min = min.min(bound);
                continue;
            }
            for s in self.spheres.cable(*xi, *n, rho) {
                let prox = o.sphere_proximity(&s.centre, s.radius);
                let v = prox.direction * -pot.value(prox.distance);
                sum += n.cross(&v) * (s.lever / (rho * rho));
                min = min.min(prox.distance);
            }
        }
        (sum / self.spheres.cable_set_size() as f64, min)
    }

    /// One sample: payload at `p` (m) with attitude `r` (W R_P), cable directions `n` (unit, F_W,
    /// one per cable; extra entries are ignored). Updates every output.
    pub fn update(&mut self, p: &Vector3<f64>, r: &Matrix3<f64>, n: &[Vector3<f64>]) {
        let (t_s, gain) = (
            self.params.t_s,
            self.params.t_s / (self.params.tau_d + self.params.t_s),
        );
        let (centre, radius) = self.spheres.payload(p);
        // Eq. 27 with |P| = 1.
        let (p_dot, mut min) = repulsion(&self.obstacles, &self.params.potential, &centre, radius);
        self.p_dot = p_dot;
        self.p_ddot = self.p_filter.update(&p_dot, t_s, gain);
        for i in 0..self.omega.len().min(n.len()) {
            let (Some(b), Some(&rho), Some(ni)) = (self.b_p.get(i), self.rho.get(i), n.get(i))
            else {
                continue;
            };
            let (omega, clearance) = self.cable_omega(&(p + r * b), ni, rho);
            min = min.min(clearance);
            if let (Some(o), Some(od), Some(f)) = (
                self.omega.get_mut(i),
                self.omega_dot.get_mut(i),
                self.omega_filters.get_mut(i),
            ) {
                *o = omega;
                *od = f.update(&omega, t_s, gain);
            }
        }
        self.min_clearance = min;
    }

    /// The state carried between samples, borrowed (for saving an FMU state without allocating).
    pub fn state(&self) -> ObstacleStateRef<'_> {
        ObstacleStateRef {
            p_dot: &self.p_dot,
            p_ddot: &self.p_ddot,
            p_filter: &self.p_filter,
            omega: &self.omega,
            omega_dot: &self.omega_dot,
            omega_filters: &self.omega_filters,
            min_clearance: self.min_clearance,
        }
    }

    /// Restores a [`ObstacleAvoidance::state`] of a block with as many cables.
    pub fn set_state(&mut self, s: ObstacleState) -> Result<(), String> {
        let m = self.omega.len();
        crate::state::check_len("omega_obs", s.omega.len(), m)?;
        crate::state::check_len("omega_dot_obs", s.omega_dot.len(), m)?;
        crate::state::check_len("omega_obs filters", s.omega_filters.len(), m)?;
        self.p_dot = s.p_dot;
        self.p_ddot = s.p_ddot;
        self.p_filter = s.p_filter;
        self.omega = s.omega;
        self.omega_dot = s.omega_dot;
        self.omega_filters = s.omega_filters;
        self.min_clearance = s.min_clearance;
        Ok(())
    }

    /// Takes over the memory of `other` (a block built with as many cables) in the buffers this
    /// one has: the derivative filters and the last outputs. For a block that computes a sample
    /// on a copy before committing it (`ObstacleAvoidance.fmu`); no allocation.
    pub fn copy_memory_from(&mut self, other: &ObstacleAvoidance) {
        self.p_dot = other.p_dot;
        self.p_ddot = other.p_ddot;
        self.p_filter = other.p_filter;
        self.omega.clone_from(&other.omega);
        self.omega_dot.clone_from(&other.omega_dot);
        self.omega_filters.clone_from(&other.omega_filters);
        self.min_clearance = other.min_clearance;
    }

    /// p_dot_obs (m/s), F_W (Eq. 27).
    pub fn p_dot_obs(&self) -> &Vector3<f64> {
        &self.p_dot
    }

    /// Filtered time derivative of p_dot_obs (m/s^2).
    pub fn p_ddot_obs(&self) -> &Vector3<f64> {
        &self.p_ddot
    }

    /// omega_obs,i (rad/s), F_W, one per cable (Eq. 28).
    pub fn omega_obs(&self) -> &[Vector3<f64>] {
        &self.omega
    }

    /// Filtered omega_dot_obs,i (rad/s^2), one per cable (for W_dot_obs, Eq. 29).
    pub fn omega_dot_obs(&self) -> &[Vector3<f64>] {
        &self.omega_dot
    }

    /// Smallest clearance delta_jk (m) over all spheres and obstacles at the last update: exact
    /// when below delta_max, otherwise a lower bound (a cable far from every obstacle is checked
    /// through one enclosing sphere); infinite without obstacles.
    pub fn min_clearance(&self) -> f64 {
        self.min_clearance
    }
}
