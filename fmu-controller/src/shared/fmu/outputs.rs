//! Where each Real output of `SharedController.fmu` sits in the slice fmi2GetReal copies from
//! (`Model::real_outputs`), and the one function that writes them, after every computation of the
//! outputs. A getter per value cost more than the controller's own output computation (150 boxed
//! calls a step, and the measured angles' asin and atan2 twice per cable, the reference's
//! roll-pitch-yaw three times); here every value is computed once and stored.
//!
//! Layout: per quadrotor its thrust and torques (Eq. 43-44), the haptic wrench (Eq. 47), the
//! payload reference (p, rpy, x_dot, x_ddot), per cable its anchor reference and desired angles,
//! the task wrench (Eq. 35), per cable its reference tension and measured angles, the DIB ratios,
//! the obstacle terms, per cable the reference angles of N_ref. `signals.rs` and `diagnostics.rs`
//! declare each output at its slot.

use acts_interface::M;
use nalgebra::Vector3;

use super::SharedControllerFmu;

/// Slot indices (see the module documentation).
pub mod slot {
    use acts_interface::M;

    /// Quadrotor i's thrust; its torques (x, y, z) follow.
    pub const fn quad(i: usize) -> usize {
        4 * i
    }
    /// tau_HD (6).
    pub const HAPTIC: usize = quad(M);
    /// p_ref (3), rpy_ref (3), x_dot_ref (6), x_ddot_ref (6).
    pub const REF_P: usize = HAPTIC + 6;
    pub const REF_RPY: usize = REF_P + 3;
    pub const REF_X_DOT: usize = REF_RPY + 3;
    pub const REF_X_DDOT: usize = REF_X_DOT + 6;
    const CABLE_REFS: usize = REF_X_DDOT + 6;
    /// Cable i's anchor reference a_i,ref (3); ^P eta_des,i and ^P alpha_des,i follow.
    pub const fn cable_ref(i: usize) -> usize {
        CABLE_REFS + 5 * i
    }
    /// f_r (6).
    pub const WRENCH: usize = cable_ref(M);
    const CABLE_LOOP: usize = WRENCH + 6;
    /// Cable i's t_r,i; its measured elevation and azimuth (F_P) follow.
    pub const fn cable_loop(i: usize) -> usize {
        CABLE_LOOP + 3 * i
    }
    /// DIB ratios (translation, rotation), p_dot_obs (3), the smallest clearance.
    pub const DIB_RATIO_TRN: usize = cable_loop(M);
    pub const DIB_RATIO_ROT: usize = DIB_RATIO_TRN + 1;
    pub const OBS_P_DOT: usize = DIB_RATIO_ROT + 1;
    pub const OBS_MIN_CLEARANCE: usize = OBS_P_DOT + 3;
    /// Cable i's ^P eta_ref,i; ^P alpha_ref,i follows.
    pub const fn cable_angles(i: usize) -> usize {
        OBS_MIN_CLEARANCE + 1 + 2 * i
    }
    /// How many there are.
    pub const REALS: usize = cable_angles(M);
}

/// Writes `values` into `out` from `at` on (nothing if they do not fit).
#[inline]
fn put(out: &mut [f64], at: usize, values: &[f64]) {
    if let Some(dst) = out.get_mut(at..at + values.len()) {
        dst.copy_from_slice(values);
    }
}

/// Elevation and azimuth (rad) of the unit `n` (F_W) in F_P, for the payload attitude `r`
/// (Eq. 26 inverted).
fn angles_in(r: &nalgebra::Matrix3<f64>, n: &Vector3<f64>) -> [f64; 2] {
    let n_p = r.transpose() * n;
    [n_p.z.clamp(-1.0, 1.0).asin(), n_p.y.atan2(n_p.x)]
}

impl SharedControllerFmu {
    /// Computes every Real output into `reals` from the controller and the measured state as
    /// they are now: after every output computation, rebuild and restore.
    pub(super) fn publish(&mut self) {
        let (c, out) = (&self.controller, &mut self.reals);
        let o = &c.out;
        for (i, cmd) in o.commands.iter().enumerate().take(M) {
            let t = &cmd.torque;
            put(out, slot::quad(i), &[cmd.thrust, t.x, t.y, t.z]);
        }
        put(out, slot::HAPTIC, o.haptic.as_slice());
        let r = &c.references;
        put(out, slot::REF_P, r.payload.p.as_slice());
        put(out, slot::REF_RPY, r.rpy().as_slice());
        put(out, slot::REF_X_DOT, r.payload.x_dot.as_slice());
        put(out, slot::REF_X_DDOT, r.payload.x_ddot.as_slice());
        for (i, cable) in r.cables.iter().enumerate().take(M) {
            let a = &cable.uav.a;
            let cable_ref = [a.x, a.y, a.z, cable.eta_des, cable.alpha_des];
            put(out, slot::cable_ref(i), &cable_ref);
            put(
                out,
                slot::cable_angles(i),
                &[cable.eta_ref, cable.alpha_ref],
            );
        }
        put(out, slot::WRENCH, o.wrench.as_slice());
        let cables = o.tensions.iter().zip(&o.n).enumerate().take(M);
        for (i, (t_r, n)) in cables {
            let [eta, alpha] = angles_in(&self.measured.payload.r, n);
            put(out, slot::cable_loop(i), &[*t_r, eta, alpha]);
        }
        let d = &r.diagnostics;
        put(out, slot::DIB_RATIO_TRN, &[d.ratio_trn, d.ratio_rot]);
        let p = &d.p_dot_obs;
        put(out, slot::OBS_P_DOT, &[p.x, p.y, p.z, d.min_clearance]);
    }
}
