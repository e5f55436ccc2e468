//! `TaskSpaceController.fmu`: the task-space controller of Section 4.3.1, Eq. 35 (closed-loop
//! inverse dynamics of the payload), alone:
//!
//!   f_r = B_P(R) z_ddot + C_P(R, x_dot) x_dot - g_P(R)
//!   z_ddot = x_ddot_ref + K_1 (x_dot_ref - x_dot) + K_2 (x_v,ref - x_v)
//!
//! with the pose error x_v,ref - x_v = [p_ref - p; e_R], e_R = log(R_ref R^T) the world-frame
//! rotation vector ([`crate::control::TaskSpaceController`]).
//!
//! Parameters (the names `SharedController.fmu` uses): `payload.mass` m_P (kg),
//! `payload.inertia[1..3]` diag ^C I_C (kg.m2, F_P), `payload.c[1..3]` ^P c_P (m, F_P), `g` (m/s2),
//! fixed; `task.K1[1..6]` (1/s), `task.K2[1..6]` (1/s2), the diagonals of K_1, K_2, tunable.
//!
//! Inputs:
//! - the payload reference of the trajectory generator: `p_ref[1..3]` (m), F_W; `R_ref[r,c]` the
//!   rotation matrix W R_P,ref (unit-less, row r, column c: a matrix, not a quaternion, so that a
//!   reference passes from block to block without a conversion's rounding);
//!   `x_dot_ref[1..6]` [p_dot_ref; omega_ref] (m/s, rad/s), `x_ddot_ref[1..6]`
//!   [p_ddot_ref; omega_dot_ref] (m/s2, rad/s2), F_W;
//! - the measured payload (docs/interface.md): `payload.p[1..3]` (m), `payload.q[1..4]` (w, x, y, z),
//!   F_P -> F_W, `payload.v[1..3]` (m/s), `payload.omega[1..3]` (rad/s), F_W.
//!
//! Output: `f_r[1..6]`, the wrench the cables must apply to the payload: force (N, 1-3), then the
//! moment about the origin of F_P (N.m, 4-6), F_W. Static: force k reads the translational inputs of
//! axis k, moment k those of the two other axes; both read R_ref, q and omega, force k the
//! rotational references of the other two axes, moment k all of them (exact for c_P != 0;
//! ModelStructure says so, [`wrench_inputs`]). FMU state: parameters and inputs.

use fmi_export::table::{indexed, Table};
use fmi_export::{place, ModelInfo};
use nalgebra::{Matrix3, Vector3, Vector6};
use serde::{Deserialize, Serialize};

use super::{axis, split_unit, StaticBlock, StaticFmu};
use crate::control::{PayloadReference, PayloadState, TaskSpaceController, TaskSpaceGains};
use crate::model::rotation::rotation_from_quaternion;
use crate::model::PayloadParams;
use acts_interface::geometry::GRAVITY;
use acts_interface::signals as sig;

/// Eq. 35 with its inputs and output (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TaskSpaceBlock {
    pub payload: PayloadParams,
    pub gains: TaskSpaceGains,
    /// g (m/s2).
    pub g: f64,
    /// x_v,ref, x_dot_ref, x_ddot_ref, F_W.
    pub reference: PayloadReference,
    /// p (m), x_dot (m/s, rad/s), F_W; `r` from `q`.
    pub state: PayloadState,
    /// Payload attitude quaternion (w, x, y, z) as set; `state.r` is made from it.
    pub q: [f64; 4],
    /// f_r (N, N.m), F_W.
    pub f_r: Vector6<f64>,
}

/// `TaskSpaceController.fmu`'s model.
pub type TaskSpaceControllerFmu = StaticFmu<TaskSpaceBlock>;
type Fmu = TaskSpaceControllerFmu;

/// The inputs of axis k (0..3) of the translational channel: p_ref, p_dot_ref, p_ddot_ref, p, p_dot.
fn translation_inputs(k: usize) -> [String; 5] {
    [
        indexed("p_ref[#]", &[k]),
        indexed("x_dot_ref[#]", &[k]),
        indexed("x_ddot_ref[#]", &[k]),
        sig::payload_position(k),
        sig::payload_velocity(k),
    ]
}

/// The inputs of the rotational channel, but omega_ref and omega_dot_ref of axis `skip`: R_ref, q,
/// omega (the attitudes and the Coriolis term reach every component), omega_ref, omega_dot_ref.
fn rotation_inputs(skip: Option<usize>) -> Vec<String> {
    let mut out: Vec<String> = (0..3)
        .flat_map(|r| (0..3).map(move |c| indexed("R_ref[#,#]", &[r, c])))
        .collect();
    out.extend((0..4).map(sig::payload_quaternion));
    out.extend((0..3).map(sig::payload_angular_velocity));
    for j in (0..3).filter(|j| Some(*j) != skip) {
        out.push(indexed("x_dot_ref[#]", &[j + 3]));
        out.push(indexed("x_ddot_ref[#]", &[j + 3]));
    }
    out
}

/// What component k of f_r reads, for any ^P c_P (ModelStructure cannot depend on a parameter).
/// B_P = [m_P I, m_P [c]x^T; m_P [c]x, H_P] (c = R ^P c_P) and the pose error is per axis, so force
/// k reads the translational inputs of axis k and the rotational ones of the two other axes
/// ([c]x has a zero diagonal), moment k the translational inputs of the two other axes and every
/// rotational one (H_P is full); every component reads both attitudes and omega (e_R, c, C_P).
fn wrench_inputs(k: usize) -> Vec<String> {
    if k < 3 {
        let mut out = rotation_inputs(Some(k));
        out.extend(translation_inputs(k));
        out
    } else {
        let mut out = rotation_inputs(None);
        out.extend((0..3).filter(|j| *j != k - 3).flat_map(translation_inputs));
        out
    }
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
fn parameters(t: &mut Table<Fmu>) {
    t.fixed("payload.mass", "kg", "payload mass m_P", place!(s.block.payload.mass)).min(0.0);
    for k in 0..3 { t.fixed(indexed("payload.inertia[#]", &[k]), "kg.m2", "payload inertia about its centre of mass, diagonal of ^C I_C in F_P", place!(s.block.payload.inertia_c[(k, k)])).min(0.0); }
    for k in 0..3 { t.fixed(indexed("payload.c[#]", &[k]), "m", "centre-of-mass offset ^P c_P from the origin of F_P, in F_P", place!(s.block.payload.c_p[k])); }
    t.fixed("g", "m/s2", "gravity", place!(s.block.g)).min(0.0);
    for k in 0..6 { t.tunable(indexed("task.K1[#]", &[k]), "1/s",  "Eq. 35 velocity gain K_1 (diagonal)", place!(s.block.gains.k1[k])).min(0.0); }
    for k in 0..6 { t.tunable(indexed("task.K2[#]", &[k]), "1/s2", "Eq. 35 pose gain K_2 (diagonal)",     place!(s.block.gains.k2[k])).min(0.0); }
}

#[rustfmt::skip]
fn reference_inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(indexed("p_ref[#]", &[k]), "m", format!("payload reference position p_ref, {}, F_W", axis(k)), place!(s.block.reference.p[k])); }
    for r in 0..3 { for c in 0..3 { t.input(indexed("R_ref[#,#]", &[r, c]), "1", format!("payload reference attitude W R_P,ref, row {}, column {}", r + 1, c + 1), place!(s.block.reference.r[(r, c)])); } }
    for k in 0..6 {
        let (v, a) = if k < 3 { ("velocity p_dot_ref", "acceleration p_ddot_ref") } else { ("angular velocity omega_ref", "angular acceleration omega_dot_ref") };
        t.input(indexed("x_dot_ref[#]", &[k]),  split_unit(k, "m/s", "rad/s"),   format!("payload reference {v}, {}, F_W", axis(k)), place!(s.block.reference.x_dot[k]));
        t.input(indexed("x_ddot_ref[#]", &[k]), split_unit(k, "m/s2", "rad/s2"), format!("payload reference {a}, {}, F_W", axis(k)), place!(s.block.reference.x_ddot[k]));
    }
}

#[rustfmt::skip]
fn measured_inputs(t: &mut Table<Fmu>) {
    for k in 0..3 { t.input(sig::payload_position(k), "m", format!("payload position p (origin of F_P), {}, F_W", axis(k)), place!(s.block.state.p[k])); }
    for (k, c) in ["w", "x", "y", "z"].iter().enumerate() { t.input(sig::payload_quaternion(k), "1", format!("payload attitude quaternion {c}, F_P -> F_W (normalised before use)"), place!(s.block.q[k])); }
    for k in 0..3 { t.input(sig::payload_velocity(k), "m/s", format!("payload velocity p_dot, {}, F_W", axis(k)), place!(s.block.state.x_dot[k])); }
    for k in 0..3 { t.input(sig::payload_angular_velocity(k), "rad/s", format!("payload angular velocity omega, {}, F_W", axis(k)), place!(s.block.state.x_dot[k + 3])); }
}

#[rustfmt::skip]
fn outputs(t: &mut Table<Fmu>) {
    for k in 0..6 {
        let deps = wrench_inputs(k);
        let what = if k < 3 { "force" } else { "moment about the origin of F_P" };
        t.output(indexed("f_r[#]", &[k]), split_unit(k, "N", "N.m"), format!("desired wrench f_r on the payload (Eq. 35), {what}, {}, F_W", axis(k)), &deps, move |s: &Fmu| s.block.f_r.get(k).copied().unwrap_or(f64::NAN));
    }
}

impl TaskSpaceBlock {
    /// The component as SharedController builds it, from this block's parameters.
    fn controller(&self) -> TaskSpaceController {
        TaskSpaceController {
            payload: self.payload.clone(),
            gains: self.gains.clone(),
            g: self.g,
        }
    }
}

impl StaticBlock for TaskSpaceBlock {
    fn info() -> ModelInfo {
        fmi_export::model_info!(
            "TaskSpaceController",
            "Task-space controller of Masone & Stegagno (JIRS 2021), Eq. 35: the wrench f_r the \
             cables must apply for the payload to track its reference (closed-loop inverse dynamics): \
             f_r = B_P z_ddot + C_P x_dot - g_P, z_ddot = x_ddot_ref + K_1 (x_dot_ref - x_dot) \
             + K_2 ([p_ref - p; log(R_ref R^T)]), F_W",
            0.002
        )
    }

    fn variables(t: &mut Table<StaticFmu<Self>>) {
        parameters(t);
        reference_inputs(t);
        measured_inputs(t);
        outputs(t);
    }

    /// The nominal payload held at rest, level, at the origin.
    fn nominal() -> Self {
        TaskSpaceBlock {
            payload: PayloadParams::nominal(),
            gains: TaskSpaceGains::default(),
            g: GRAVITY,
            reference: PayloadReference::hold(Vector3::zeros(), Matrix3::identity()),
            state: PayloadState {
                p: Vector3::zeros(),
                r: Matrix3::identity(),
                x_dot: Vector6::zeros(),
            },
            q: [1.0, 0.0, 0.0, 0.0],
            f_r: Vector6::zeros(),
        }
    }

    fn check(&self) -> Result<(), String> {
        let m = self.payload.mass;
        if m > 0.0 && self.payload.inertia_c.diagonal().iter().all(|j| *j > 0.0) {
            Ok(())
        } else {
            Err(format!(
                "Eq. 35 needs payload.mass > 0 and payload.inertia > 0, got m_P = {m} kg"
            ))
        }
    }

    fn evaluate(&mut self) {
        self.state.r = rotation_from_quaternion(self.q);
        self.f_r = self.controller().wrench(&self.reference, &self.state);
    }
}
