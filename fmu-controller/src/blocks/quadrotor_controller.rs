//! `QuadrotorController.fmu`: the joint-space controller of Section 4.3.2 (Eq. 43-44) for ONE
//! quadrotor. Outer loop (Eq. 43, with Eq. 23 and the reference tension):
//!
//!   f_i = m_i (a_ddot_ref + k_1 (a_dot_ref - a_dot) + k_2 (a_ref - a) + g e3) + n_i t_r,i
//!   tau_i = [f_i]_3 / (cos phi_i cos theta_i),   (phi_r, theta_r) tilting e3 of F_Qi along f_i
//!
//! inner loop (Eq. 44): zeta_i = J_i (-k_d ^Q omega + k_p E^{-1}(v) (v_r - v)), yaw error wrapped.
//!
//! One FMU per quadrotor, not one for all m: quadrotor i's command reads only its own reference,
//! state, cable direction and tension, so m instances (one per quadrotor, wired in the SSD) declare
//! exactly that in ModelStructure, the same archive serves every m (FMI 2.0 has no arrays, and one
//! FMU for all would fix m at build time like `SharedController.fmu`), and a master can step the
//! instances in parallel.
//!
//! Parameters (the names `SharedController.fmu` uses): `quad.mass` m_i (kg), `quad.inertia[1..3]`
//! diag J_i (kg.m2, NWU body frame), `g` (m/s2), fixed; `joint.k1` (1/s), `joint.k2` (1/s2),
//! `joint.kp` (1/s2), `joint.kd` (1/s), `joint.max_tilt` (rad), tunable.
//!
//! Inputs:
//! - `a_ref[1..3]`, `a_dot_ref[1..3]`, `a_ddot_ref[1..3]`: the anchor reference chi_ref of Eq. 2-5
//!   (m, m/s, m/s2), F_W; `yaw_ref` psi_r (rad);
//! - `quad.p[1..3]` a_i (m), `quad.v[1..3]` a_dot_i (m/s), F_W; `quad.q[1..4]` attitude (w, x, y,
//!   z), NWU body -> F_W; `quad.omega[1..3]` body rates (rad/s), NWU body frame (docs/interface.md);
//! - `n[1..3]`: the cable direction n_i (unit-less), F_W, measured (Eq. 1);
//! - `t_r`: the reference tension t_r,i (N) of Eq. 38-42.
//!
//! Outputs: `quad.thrust` tau_i (N) along body +z, `quad.torque[1..3]` zeta_i (N.m, NWU body frame),
//! `rpy_ref[1..3]` (phi_r, theta_r, psi_r) (rad), the attitude the inner loop tracks. Static: the
//! thrust reads [f_i]_3 (the z components of the 3-vector inputs, `t_r`) and `quad.q`; the desired
//! roll and pitch all of f_i and `yaw_ref` (not the attitude); `rpy_ref[3]` is `yaw_ref`; torque k
//! reads what they read, `quad.q` and body rate k (ModelStructure says so). FMU state: parameters and inputs.

use fmi_export::table::{indexed, Table};
use fmi_export::{place, ModelInfo};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::{axis, StaticBlock, StaticFmu};
use crate::control::{JointSpaceController, JointSpaceGains, UavCommand, UavReference, UavState};
use crate::model::rotation::rotation_from_quaternion;
use crate::model::QuadParams;
use acts_interface::geometry::GRAVITY;

/// Eq. 43-44 for one quadrotor with its inputs and outputs (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct QuadrotorController {
    pub quad: QuadParams,
    pub gains: JointSpaceGains,
    /// g (m/s2).
    pub g: f64,
    /// chi_ref: a_ref (m), a_dot_ref (m/s), a_ddot_ref (m/s2), F_W; psi_r (rad).
    pub reference: UavReference,
    /// a_i (m), a_dot_i (m/s), F_W; body rates (rad/s), body frame; `r` from `q`.
    pub state: UavState,
    /// Attitude quaternion (w, x, y, z) as set; `state.r` is made from it at each evaluation.
    pub q: [f64; 4],
    /// n_i (unit-less), F_W.
    pub n: Vector3<f64>,
    /// t_r,i (N).
    pub t_r: f64,
    /// tau_i (N), zeta_i (N.m), rpy_ref (rad).
    pub command: UavCommand,
}

/// `QuadrotorController.fmu`'s model.
pub type QuadrotorControllerFmu = StaticFmu<QuadrotorController>;
type Fmu = QuadrotorControllerFmu;

/// Names of the inputs the thrust reads: [f_i]_3 of Eq. 43 (the z components of chi_ref, a_i,
/// a_dot_i and n_i, and t_r,i) and the attitude (it divides by cos phi cos theta).
fn thrust_inputs() -> Vec<String> {
    let mut out: Vec<String> = THREE_VECTORS.iter().map(|p| indexed(p, &[2])).collect();
    out.extend((0..4).map(|k| indexed("quad.q[#]", &[k])));
    out.push("t_r".to_string());
    out
}

/// The 3-vector inputs f_i of Eq. 43 is made of.
const THREE_VECTORS: [&str; 6] = [
    "a_ref[#]",
    "a_dot_ref[#]",
    "a_ddot_ref[#]",
    "quad.p[#]",
    "quad.v[#]",
    "n[#]",
];

/// What the desired roll and pitch read: the direction of all of f_i, and psi_r (not the attitude).
fn tilt_inputs() -> Vec<String> {
    let mut out: Vec<String> = THREE_VECTORS
        .iter()
        .flat_map(|p| (0..3).map(move |k| indexed(p, &[k])))
        .collect();
    out.push("t_r".to_string());
    out.push("yaw_ref".to_string());
    out
}

/// What torque component k reads: the attitude error of Eq. 44 (the desired attitude's inputs
/// and the attitude) and body rate k (the damping -k_d omega is per axis).
fn torque_inputs(k: usize) -> Vec<String> {
    let mut out = tilt_inputs();
    out.extend((0..4).map(|j| indexed("quad.q[#]", &[j])));
    out.push(indexed("quad.omega[#]", &[k]));
    out
}

/// Component k of a 3-vector; NaN past the end.
fn at(v: &Vector3<f64>, k: usize) -> f64 {
    v.get(k).copied().unwrap_or(f64::NAN)
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.fixed("quad.mass", "kg", "quadrotor mass m_i", place!(s.block.quad.mass)).min(0.0);
    for k in 0..3 { t.fixed(indexed("quad.inertia[#]", &[k]), "kg.m2", "quadrotor inertia J_i (diagonal, NWU body frame)", place!(s.block.quad.inertia[k])).min(0.0); }
    t.fixed("g", "m/s2", "gravity", place!(s.block.g)).min(0.0);
    t.tunable("joint.k1",       "1/s",  "Eq. 43 velocity gain k_1",        place!(s.block.gains.k1)).min(0.0);
    t.tunable("joint.k2",       "1/s2", "Eq. 43 position gain k_2",        place!(s.block.gains.k2)).min(0.0);
    t.tunable("joint.kp",       "1/s2", "Eq. 44 attitude gain k_p",        place!(s.block.gains.kp)).min(0.0);
    t.tunable("joint.kd",       "1/s",  "Eq. 44 rate gain k_d",            place!(s.block.gains.kd)).min(0.0);
    t.tunable("joint.max_tilt", "rad",  "largest commanded roll or pitch", place!(s.block.gains.max_tilt)).min(0.0).shown_in("deg");
}

#[rustfmt::skip]
fn inputs(t: &mut Table<Fmu>) {
    for k in 0..3 {
        let a = axis(k);
        t.input(indexed("a_ref[#]", &[k]),      "m",    format!("anchor reference a_i,ref (Eq. 2), {a}, F_W"),            place!(s.block.reference.a[k]));
        t.input(indexed("a_dot_ref[#]", &[k]),  "m/s",  format!("anchor reference velocity a_dot_i,ref (Eq. 4), {a}, F_W"), place!(s.block.reference.a_dot[k]));
        t.input(indexed("a_ddot_ref[#]", &[k]), "m/s2", format!("anchor reference acceleration (Eq. 5), {a}, F_W"),        place!(s.block.reference.a_ddot[k]));
    }
    t.input("yaw_ref", "rad", "desired yaw psi_r of the quadrotor", place!(s.block.reference.yaw));
    for k in 0..3 { t.input(indexed("quad.p[#]", &[k]), "m",   format!("quadrotor position a_i (its centre of mass), {}, F_W", axis(k)), place!(s.block.state.a[k])); }
    for k in 0..3 { t.input(indexed("quad.v[#]", &[k]), "m/s", format!("quadrotor velocity a_dot_i, {}, F_W", axis(k)),                  place!(s.block.state.a_dot[k])); }
    for (k, c) in ["w", "x", "y", "z"].iter().enumerate() { t.input(indexed("quad.q[#]", &[k]), "1", format!("quadrotor attitude quaternion {c}, NWU body -> F_W (normalised before use)"), place!(s.block.q[k])); }
    for k in 0..3 { t.input(indexed("quad.omega[#]", &[k]), "rad/s", format!("quadrotor body rate {}, NWU body frame", axis(k)), place!(s.block.state.omega_b[k])); }
    for k in 0..3 { t.input(indexed("n[#]", &[k]), "1", format!("measured cable direction n_i (Eq. 1), {}, F_W", axis(k)), place!(s.block.n[k])); }
    t.input("t_r", "N", "reference tension t_r,i of this cable (Eq. 38-42)", place!(s.block.t_r));
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    let (thrust, tilt) = (thrust_inputs(), tilt_inputs());
    let yaw = ["yaw_ref"];
    t.output("quad.thrust", "N", "thrust tau_i along body +z (Eq. 43)", &thrust, |s: &Fmu| s.block.command.thrust);
    for k in 0..3 { t.output(indexed("quad.torque[#]", &[k]), "N.m", format!("body torque zeta_i (Eq. 44), {}, NWU body frame", axis(k)), &torque_inputs(k), move |s: &Fmu| at(&s.block.command.torque, k)); }
    for (k, angle) in ["roll phi_r", "pitch theta_r"].iter().enumerate() {
        t.output(indexed("rpy_ref[#]", &[k]), "rad", format!("desired attitude of Eq. 43-44, {angle} (Z-Y-X Euler angles)"), &tilt, move |s: &Fmu| at(&s.block.command.rpy_ref, k)).shown_in("deg");
    }
    t.output("rpy_ref[3]", "rad", "desired attitude of Eq. 43-44, yaw psi_r (= yaw_ref)", &yaw, |s: &Fmu| at(&s.block.command.rpy_ref, 2)).shown_in("deg");
}

impl QuadrotorController {
    /// The component as SharedController builds it, from this block's parameters.
    fn controller(&self) -> JointSpaceController {
        JointSpaceController {
            quad: self.quad.clone(),
            gains: self.gains.clone(),
            g: self.g,
        }
    }
}

impl StaticBlock for QuadrotorController {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "QuadrotorController",
            "Joint-space controller of one quadrotor of Masone & Stegagno (JIRS 2021), Eq. 43-44: \
             thrust and body torques tracking the anchor reference with the reference tension's \
             feedforward: f_i = m_i (a_ddot_ref + k_1 (a_dot_ref - a_dot) + k_2 (a_ref - a) + g e3) \
             + n_i t_r,i, thrust = [f_i]_3 / (cos phi cos theta), e3 of the body tilted along f_i \
             for psi_r (Eq. 43); zeta_i = J_i (-k_d omega + k_p E^-1(v) (v_r - v)) (Eq. 44)",
            0.002
        )
    }

    fn variables(t: &mut Table<StaticFmu<Self>>) {
        parameters(t);
        inputs(t);
        outputs(t);
    }

    fn nominal() -> Self {
        let quad = QuadParams::nominal();
        let g = GRAVITY;
        let reference = UavReference {
            a: Vector3::zeros(),
            a_dot: Vector3::zeros(),
            a_ddot: Vector3::zeros(),
            yaw: 0.0,
        };
        let state = UavState {
            a: Vector3::zeros(),
            a_dot: Vector3::zeros(),
            r: nalgebra::Matrix3::identity(),
            omega_b: Vector3::zeros(),
        };
        QuadrotorController {
            quad,
            gains: JointSpaceGains::default(),
            g,
            reference,
            state,
            q: [1.0, 0.0, 0.0, 0.0],
            n: Vector3::z(),
            t_r: 0.0,
            command: UavCommand::default(),
        }
    }

    fn check(&self) -> Result<(), String> {
        // The parameter table's rules (finite, `joint.max_tilt` >= 0), again for a restored state:
        // a NaN limit made the tilt clamp panic (fuzz/regressions/fmu_state/quadrotorcontroller-*).
        let g = &self.gains;
        if !([g.k1, g.k2, g.kp, g.kd, g.max_tilt]
            .iter()
            .all(|x| x.is_finite())
            && g.max_tilt >= 0.0)
        {
            return Err(format!(
                "Eq. 43-44 need finite gains and joint.max_tilt >= 0, got {g:?}"
            ));
        }
        let m = self.quad.mass;
        if m > 0.0 && self.quad.inertia.iter().all(|j| *j > 0.0) {
            Ok(())
        } else {
            Err(format!(
                "Eq. 43-44 need quad.mass > 0 and quad.inertia > 0, got {m} kg, {:?} kg.m2",
                self.quad.inertia.as_slice()
            ))
        }
    }

    fn evaluate(&mut self) {
        self.state.r = rotation_from_quaternion(self.q);
        // Plain numbers: building the controller copies them, allocates nothing.
        self.command = self
            .controller()
            .command(&self.reference, &self.state, &self.n, self.t_r);
    }
}
