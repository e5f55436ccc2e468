//! The dynamic input boundary (Section 4.2.3, Eq. 31, 33-34).
//!
//! ```text
//!   d_trn = (p_dot_hmn + p_dot_obs) / ||.||,  d_rot = omega_hmn / ||.||  (0 if the norm is 0)   (Eq. 31)
//!   r_trn = f(d_trn, N_ref) / f(d_trn, N_des),  r_rot = tau(d_rot, N_ref) / tau(d_rot, N_des)
//!   p_dot_DIB = 0 if r_trn <= eps_trn, else p_dot_hmn + p_dot_obs                           (Eq. 33)
//!   omega_DIB = 0 if r_rot <= eps_rot, else omega_hmn                                       (Eq. 34)
//! ```
//!
//! The ratio is defined as 1 when the direction is undefined (zero command) or when the attainable
//! value in the desired configuration is 0 (Eq. 33-34 pass the command then). f and tau come from
//! [`super::attainable`] in the selected [`Reading`]; if the LP gives no answer the box value is
//! used for that evaluation. Both configurations use the same attachment points b_i (F_W, from the
//! reference attitude). Defaults eps_trn = 0.92, eps_rot = 0.88 (Section 5).

use serde::{Deserialize, Serialize};

use nalgebra::{Vector3, Vector6};

use super::attainable::{box_value, AttainableLp, Axis, Reading};

/// Thresholds, reading and the data of Eq. 32.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DibParams {
    /// eps_trn, eps_rot in (0, 1).
    pub eps_trn: f64,
    pub eps_rot: f64,
    pub reading: Reading,
    /// t_min, t_max (N), Eq. 22.
    pub t_min: f64,
    pub t_max: f64,
    /// w_0 = -g_P: the wrench the cables apply at hover (N, N m; F_W), used by the LP reading.
    pub hover_wrench: Vector6<f64>,
}

impl DibParams {
    /// Paper thresholds, box reading, for a payload of mass `m_p` (kg) under gravity `g` (m/s^2)
    /// with the centre of mass at the origin of F_P.
    pub fn nominal(m_p: f64, g: f64, t_min: f64, t_max: f64) -> Self {
        DibParams {
            eps_trn: 0.92,
            eps_rot: 0.88,
            reading: Reading::Box,
            t_min,
            t_max,
            hover_wrench: Vector6::new(0.0, 0.0, m_p * g, 0.0, 0.0, 0.0),
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        let unit = |x: f64| x > 0.0 && x < 1.0;
        if !(unit(self.eps_trn) && unit(self.eps_rot)) {
            return Err("DIB: eps_trn and eps_rot must be in (0, 1)".into());
        }
        if !(self.t_min.is_finite()
            && self.t_max.is_finite()
            && 0.0 <= self.t_min
            && self.t_min <= self.t_max)
        {
            return Err("DIB: need 0 <= t_min <= t_max".into());
        }
        if !self.hover_wrench.iter().all(|x| x.is_finite()) {
            return Err("DIB: hover wrench must be finite".into());
        }
        Ok(())
    }
}

/// The DIB's output at one sample, with its diagnostics.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DibOutput {
    /// p_dot_DIB (m/s), omega_DIB (rad/s), F_W.
    pub p_dot: Vector3<f64>,
    pub omega: Vector3<f64>,
    /// The ratios of Eq. 33-34 (1 when undefined).
    pub ratio_trn: f64,
    pub ratio_rot: f64,
    /// Whether Eq. 33 (resp. 34) blocked the command.
    pub blocked_trn: bool,
    pub blocked_rot: bool,
}

/// Eq. 31-34 for m cables.
pub struct Dib {
    params: DibParams,
    lp_force: AttainableLp,
    lp_torque: AttainableLp,
}

/// Eq. 31: the unit direction of `v`, or `None` for a zero (or non-finite) command.
pub fn direction(v: &Vector3<f64>) -> Option<Vector3<f64>> {
    let n = v.norm();
    (n.is_finite() && n > 0.0).then(|| v / n)
}

impl Dib {
    pub fn new(params: DibParams, m: usize) -> Result<Self, String> {
        params.validate()?;
        Ok(Dib {
            params,
            lp_force: AttainableLp::new(Axis::Force, m),
            lp_torque: AttainableLp::new(Axis::Torque, m),
        })
    }

    /// f(d, N) (N) or tau(d, N) (N m) in the selected reading; `b` = b_i in F_W (m).
    pub fn attainable(
        &mut self,
        axis: Axis,
        d: &Vector3<f64>,
        n: &[Vector3<f64>],
        b: &[Vector3<f64>],
    ) -> f64 {
        let p = &self.params;
        let boxed = || box_value(axis, d, n, b, p.t_min, p.t_max);
        match p.reading {
            Reading::Box => boxed(),
            Reading::Lp => {
                let lp = match axis {
                    Axis::Force => &mut self.lp_force,
                    Axis::Torque => &mut self.lp_torque,
                };
                lp.value(d, n, b, p.t_min, p.t_max, &p.hover_wrench)
                    .unwrap_or_else(boxed)
            }
        }
    }

    /// The ratio of Eq. 33 or 34 for the command `v` (1 when undefined).
    pub fn ratio(
        &mut self,
        axis: Axis,
        v: &Vector3<f64>,
        n_ref: &[Vector3<f64>],
        n_des: &[Vector3<f64>],
        b: &[Vector3<f64>],
    ) -> f64 {
        let Some(d) = direction(v) else { return 1.0 };
        let desired = self.attainable(axis, &d, n_des, b);
        if desired.is_nan() || desired <= 0.0 {
            return 1.0;
        }
        self.attainable(axis, &d, n_ref, b) / desired
    }

    /// Eq. 33-34: `p_dot_cmd = p_dot_hmn + p_dot_obs` (m/s) and `omega_hmn` (rad/s), F_W.
    pub fn filter(
        &mut self,
        p_dot_cmd: &Vector3<f64>,
        omega_hmn: &Vector3<f64>,
        n_ref: &[Vector3<f64>],
        n_des: &[Vector3<f64>],
        b: &[Vector3<f64>],
    ) -> DibOutput {
        let ratio_trn = self.ratio(Axis::Force, p_dot_cmd, n_ref, n_des, b);
        let ratio_rot = self.ratio(Axis::Torque, omega_hmn, n_ref, n_des, b);
        let blocked_trn = ratio_trn <= self.params.eps_trn;
        let blocked_rot = ratio_rot <= self.params.eps_rot;
        let pass = |blocked: bool, v: &Vector3<f64>| if blocked { Vector3::zeros() } else { *v };
        DibOutput {
            p_dot: pass(blocked_trn, p_dot_cmd),
            omega: pass(blocked_rot, omega_hmn),
            ratio_trn,
            ratio_rot,
            blocked_trn,
            blocked_rot,
        }
    }
}
