//! A reference hover for tests and benchmarks: the statics of the formation (Eq. 21) and a
//! feed-forward + PD hold of every quadrotor at its initial pose, driven by the true state.
//! (Not the paper's controller: that is `SharedController.fmu`.)

use rapier3d_f64::math::{Rotation, Vector};
use rapier3d_f64::na;

use crate::config::PlantConfig;
use crate::math::{quat_from_rpy, vec3};
use crate::physics::{Inputs, Plant};

/// Minimum-norm cable tensions holding the payload still: W t = (0, 0, m_P g, 0, 0, 0), with the
/// wrench matrix W of Eq. 21 (columns n_i ; b_i x n_i, b_i = R_P P_b_i). `None` if W is singular.
pub fn static_tensions(cfg: &PlantConfig) -> Option<Vec<f64>> {
    let m = cfg.m();
    let r_p = quat_from_rpy(cfg.payload.rpy0);
    let mut w = na::DMatrix::<f64>::zeros(6, m);
    for (c, mut col) in cfg.cables.iter().zip(w.column_iter_mut()) {
        let n = vec3(c.n0).normalize();
        let mo = (r_p * vec3(c.attachment)).cross(n);
        col.copy_from_slice(&[n.x, n.y, n.z, mo.x, mo.y, mo.z]);
    }
    let rhs =
        na::DVector::from_column_slice(&[0.0, 0.0, cfg.payload.mass * cfg.gravity, 0.0, 0.0, 0.0]);
    let y = (&w * w.transpose()).lu().solve(&rhs)?;
    Some((w.transpose() * y).iter().copied().collect())
}

/// Thrust vector f_i = m_i g e3 + t_i n_i holding quadrotor i still against its cable (Eq. 23).
pub fn hover_force(cfg: &PlantConfig, i: usize, t: f64) -> Vector {
    let n = cfg
        .cables
        .get(i)
        .map_or(Vector::Z, |c| vec3(c.n0).normalize());
    Vector::Z * (cfg.quad.mass * cfg.gravity) + n * t
}

/// Tilts every quadrotor's initial attitude so that its body z lies along its hover thrust f_i,
/// keeping its yaw psi: with u = Rz(-psi) f_i / |f_i| and R = Rz(psi) Ry(theta) Rx(phi),
/// R e3 = Rz(psi) (cos phi sin theta, -sin phi, cos phi cos theta), so phi = -asin(u_y) and
/// theta = atan2(u_x, u_z).
pub fn tilt_for_statics(cfg: &mut PlantConfig, t: &[f64]) {
    let f: Vec<Vector> = (0..cfg.m())
        .map(|i| hover_force(cfg, i, t.get(i).copied().unwrap_or(0.0)))
        .collect();
    for (c, f) in cfg.cables.iter_mut().zip(f) {
        let [_, _, psi] = c.quad_rpy0;
        let u = quat_from_rpy([0.0, 0.0, -psi]) * f.normalize();
        c.quad_rpy0 = [-u.y.clamp(-1.0, 1.0).asin(), u.x.atan2(u.z), psi];
    }
}

/// Feed-forward plus PD hold of each quadrotor at its initial pose: at the equilibrium the PD
/// terms vanish, so the cables carry exactly the feed-forward tensions.
pub struct Hover {
    a0: Vec<Vector>,
    f_ff: Vec<Vector>,
    /// World torque balancing the cable's pull on the anchor below the centre of mass.
    zeta_ff: Vec<Vector>,
}

impl Hover {
    pub fn new(plant: &Plant, t_ff: &[f64]) -> Self {
        let cfg = &plant.cfg;
        let mut h = Hover {
            a0: vec![],
            f_ff: vec![],
            zeta_ff: vec![],
        };
        for i in 0..cfg.m() {
            let Some(q) = plant.quad(i) else { continue };
            let t = t_ff.get(i).copied().unwrap_or(0.0);
            let n = cfg
                .cables
                .get(i)
                .map_or(Vector::Z, |c| vec3(c.n0).normalize());
            let r = *q.rotation() * Vector::new(0.0, 0.0, -cfg.quad.anchor_offset);
            h.a0.push(q.translation());
            h.f_ff.push(hover_force(cfg, i, t));
            h.zeta_ff.push(r.cross(n * t));
        }
        h
    }

    /// Thrust and body torques for the current true state.
    pub fn inputs(&self, plant: &Plant, u: &mut Inputs) {
        for i in 0..self.a0.len() {
            let Some(q) = plant.quad(i) else { continue };
            let command = self.command(i, q.translation(), *q.rotation(), q.linvel(), q.angvel());
            if let (Some((tau, zeta)), Some(u_tau), Some(u_zeta)) =
                (command, u.thrust.get_mut(i), u.torque.get_mut(i))
            {
                *u_tau = tau;
                *u_zeta = zeta;
            }
        }
    }

    /// Thrust tau_i (N) and body torque zeta_i (N m, F_Qi) of quadrotor i at centre of mass `p`
    /// (F_W, m), attitude `rot` (body -> F_W), velocity `v` (F_W, m/s) and angular velocity
    /// `omega` (F_W, rad/s); `None` past the last quadrotor.
    pub fn command(
        &self,
        i: usize,
        p: Vector,
        rot: Rotation,
        v: Vector,
        omega: Vector,
    ) -> Option<(f64, [f64; 3])> {
        let (a0, f_ff, zeta_ff) = (self.a0.get(i)?, self.f_ff.get(i)?, self.zeta_ff.get(i)?);
        let f = *f_ff + 20.0 * (*a0 - p) - 8.0 * v;
        let z = rot * Vector::Z;
        let zeta_w = *zeta_ff + 0.5 * z.cross(f.normalize()) - 0.07 * omega;
        let zb = rot.inverse() * zeta_w;
        Some((f.dot(z), [zb.x, zb.y, zb.z]))
    }
}

/// The inputs that hold the start configuration still, the start values of the plant's thrust and
/// torque inputs (so that the plant opened alone hovers instead of falling): [`Hover`]'s
/// feed-forward at the initial pose, thrust |f_i| along body z and the body torque that balances
/// the cable's pull on the anchor below the centre of mass. Zero if the statics are singular.
pub fn equilibrium_inputs(plant: &Plant) -> Inputs {
    let mut u = Inputs::zero(plant.cfg.m());
    if let Some(t) = static_tensions(&plant.cfg) {
        Hover::new(plant, &t).inputs(plant, &mut u);
    }
    u
}
