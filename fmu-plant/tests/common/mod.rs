//! Test helpers: the statics of the formation and a small hover controller driven by the truth.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
#![allow(dead_code)]

use fmu_plant::config::CableConfig;
use fmu_plant::math::{rpy, vec3};
use fmu_plant::{Inputs, Plant, PlantConfig};
use rapier3d_f64::math::{Rotation, Vector};
use rapier3d_f64::na;

/// Minimum-norm cable tensions holding the payload still: W t = (0, 0, m_P g, 0, 0, 0) with the
/// wrench matrix W of Eq. 21 (columns n_i ; b_i x n_i, b_i = R_P P_b_i).
pub fn static_tensions(cfg: &PlantConfig) -> Vec<f64> {
    let m = cfg.m();
    let r_p = fmu_plant::math::quat_from_rpy(cfg.payload.rpy0);
    let mut w = na::DMatrix::<f64>::zeros(6, m);
    for (i, c) in cfg.cables.iter().enumerate() {
        let n = vec3(c.n0).normalize();
        let b = r_p * vec3(c.attachment);
        let mo = b.cross(n);
        for (k, x) in [n.x, n.y, n.z, mo.x, mo.y, mo.z].into_iter().enumerate() {
            w[(k, i)] = x;
        }
    }
    let rhs = na::DVector::from_vec(vec![
        0.0,
        0.0,
        cfg.payload.mass * cfg.gravity,
        0.0,
        0.0,
        0.0,
    ]);
    let wwt = &w * w.transpose();
    let y = wwt.lu().solve(&rhs).expect("full-rank wrench matrix");
    let t = w.transpose() * y;
    let residual = (&w * &t - &rhs).norm();
    assert!(residual < 1e-9, "statics residual {residual}");
    t.iter().copied().collect()
}

/// Thrust vector f_i = m_Q g e3 + t_i n_i that holds quadrotor i still against its cable (Eq. 23).
pub fn hover_force(cfg: &PlantConfig, c: &CableConfig, t: f64) -> Vector {
    Vector::Z * (cfg.quad.mass * cfg.gravity) + vec3(c.n0).normalize() * t
}

/// Tilts every quadrotor so that its body z lies along its hover thrust (the cable stays taut
/// because the plant places the centre of mass along the tilted body z).
pub fn tilt_for_statics(cfg: &mut PlantConfig, t: &[f64]) {
    let cfg0 = cfg.clone();
    for (i, c) in cfg.cables.iter_mut().enumerate() {
        let f = hover_force(&cfg0, c, t[i]);
        c.quad_rpy0 = rpy(&Rotation::from_rotation_arc(Vector::Z, f.normalize()));
    }
}

/// Feed-forward plus PD hover of every quadrotor at its initial pose: at the equilibrium the PD
/// terms vanish, so the cables carry exactly the feed-forward tensions `t_ff`.
pub struct Hover {
    pub a0: Vec<Vector>,
    pub f_ff: Vec<Vector>,
    /// World torque balancing the cable's pull on the anchor below the centre of mass.
    pub zeta_ff: Vec<Vector>,
}

impl Hover {
    pub fn new(plant: &Plant, t_ff: &[f64]) -> Self {
        let cfg = &plant.cfg;
        let mut h = Hover {
            a0: vec![],
            f_ff: vec![],
            zeta_ff: vec![],
        };
        for (i, c) in cfg.cables.iter().enumerate() {
            let q = plant.quad(i).unwrap();
            let n = vec3(c.n0).normalize();
            let r = *q.rotation() * Vector::new(0.0, 0.0, -cfg.quad.anchor_offset);
            h.a0.push(q.translation());
            h.f_ff.push(hover_force(cfg, c, t_ff[i]));
            h.zeta_ff.push(-r.cross(-n * t_ff[i]));
        }
        h
    }

    pub fn inputs(&self, plant: &Plant, u: &mut Inputs) {
        for i in 0..plant.m() {
            let q = plant.quad(i).unwrap();
            let rot = *q.rotation();
            let f = self.f_ff[i] + 20.0 * (self.a0[i] - q.translation()) - 8.0 * q.linvel();
            let z = rot * Vector::Z;
            u.thrust[i] = f.dot(z);
            let e = z.cross(f.normalize());
            let zeta_w = self.zeta_ff[i] + 0.5 * e - 0.07 * q.angvel();
            let zb = rot.inverse() * zeta_w;
            u.torque[i] = [zb.x, zb.y, zb.z];
        }
    }
}
