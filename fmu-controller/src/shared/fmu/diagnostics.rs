//! What `SharedController.fmu` reports besides its commands: the references it tracks (states,
//! advanced in doStep, so they read no input), the closed loop's intermediate quantities (task
//! wrench Eq. 35, reference tensions Eq. 38-42, measured cable angles) and the reference chain's
//! (DIB Eq. 33-34, obstacle avoidance Eq. 27, N_ref Eq. 29-30). The Reals are read from their
//! slots (`outputs.rs`).

use acts_interface::{signals as sig, M};
use fmi_export::place;
use fmi_export::table::{indexed, Table, NO_INPUTS};

use super::outputs::slot;
use super::signals::{payload_inputs, tension_inputs, wrench_unit};
use super::{read, SharedControllerFmu as Fmu};

/// Payload reference (Eq. 48), anchor references (Eq. 2) and the desired configuration N_des.
// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
pub(super) fn references(t: &mut Table<Fmu>) {
    for k in 0..3 { t.output_slot(indexed("ref.p[#]", &[k]),         "m",      "payload reference position p_ref, F_W",       NO_INPUTS, slot::REF_P + k); }
    for k in 0..3 { t.output_slot(indexed("ref.rpy[#]", &[k]),       "rad",    "payload reference roll-pitch-yaw (Z-Y-X)",    NO_INPUTS, slot::REF_RPY + k); }
    // x_dot and x_ddot stack the translational and rotational parts (6-vectors, F_W).
    for k in 0..3 { t.output_slot(indexed("ref.v[#]", &[k]),         "m/s",    "payload reference velocity, F_W",             NO_INPUTS, slot::REF_X_DOT + k); }
    for k in 0..3 { t.output_slot(indexed("ref.omega[#]", &[k]),     "rad/s",  "payload reference angular velocity, F_W",     NO_INPUTS, slot::REF_X_DOT + 3 + k); }
    for k in 0..3 { t.output_slot(indexed("ref.a[#]", &[k]),         "m/s2",   "payload reference acceleration, F_W",         NO_INPUTS, slot::REF_X_DDOT + k); }
    for k in 0..3 { t.output_slot(indexed("ref.omega_dot[#]", &[k]), "rad/s2", "payload reference angular acceleration, F_W", NO_INPUTS, slot::REF_X_DDOT + 3 + k); }
    for i in 0..M {
        for k in 0..3 { t.output_slot(indexed("quad[#].a_ref[#]", &[i, k]), "m", "anchor reference a_i,ref (Eq. 2), F_W", NO_INPUTS, slot::cable_ref(i) + k); }
        t.output_slot(indexed("cable[#].eta_des", &[i]),   "rad", "desired elevation ^P eta_des,i (payload frame)", NO_INPUTS, slot::cable_ref(i) + 3).shown_in("deg");
        t.output_slot(indexed("cable[#].alpha_des", &[i]), "rad", "desired azimuth ^P alpha_des,i (payload frame)", NO_INPUTS, slot::cable_ref(i) + 4).shown_in("deg");
    }
}

/// What the measured angles of cable i read: the payload pose and the quadrotor's position.
fn angle_inputs(i: usize) -> Vec<String> {
    let mut out = payload_inputs(true, false);
    out.extend((0..3).map(|k| sig::quad_position(i, k)));
    out
}

const STATUS: &str = "tension distribution: 0 optimal, 1 infeasible (last valid kept), 2 rank \
                      deficient, 3 solver failure, 4 invalid input";
const ITERATIONS: &str = "active-set changes or interior-point iterations of the last solve";

/// The last solve's iterations as an FMI Integer (saturated).
fn iterations(s: &Fmu) -> i32 {
    i32::try_from(s.controller.out.iterations).unwrap_or(i32::MAX)
}

/// Task wrench f_r (Eq. 35), reference tensions t_r (Eq. 38-42) and their solve, measured cable
/// angles.
#[rustfmt::skip]
pub(super) fn closed_loop(t: &mut Table<Fmu>) {
    let (wrench_deps, tension_deps) = (payload_inputs(true, true), tension_inputs());
    for k in 0..6 { t.output_slot(indexed("wrench.f_r[#]", &[k]), wrench_unit(k), "task-space wrench f_r (Eq. 35), F_W", &wrench_deps, slot::WRENCH + k); }
    for i in 0..M {
        let angle_deps = angle_inputs(i);
        t.output_slot(indexed("cable[#].t_ref", &[i]),      "N",   "reference tension t_r,i (Eq. 38-42)",  &tension_deps, slot::cable_loop(i));
        t.output_slot(indexed("cable[#].eta_meas", &[i]),   "rad", "measured elevation of cable i in F_P", &angle_deps,   slot::cable_loop(i) + 1).shown_in("deg");
        t.output_slot(indexed("cable[#].alpha_meas", &[i]), "rad", "measured azimuth of cable i in F_P",   &angle_deps,   slot::cable_loop(i) + 2).shown_in("deg");
    }
    t.output("tension.status",     "", STATUS,     &tension_deps, read(place!(s.controller.out.status)));
    t.output("tension.iterations", "", ITERATIONS, &tension_deps, iterations);
}

/// The reference chain's terms: DIB ratios and flags (Eq. 33-34), obstacle avoidance (Eq. 27),
/// N_ref (Eq. 29-30).
#[rustfmt::skip]
pub(super) fn reference_chain(t: &mut Table<Fmu>) {
    t.output_slot("dib.ratio_trn",   "1", "Eq. 33 ratio f(d, N_ref) / f(d, N_des), 1 when undefined",     NO_INPUTS, slot::DIB_RATIO_TRN);
    t.output_slot("dib.ratio_rot",   "1", "Eq. 34 ratio tau(d, N_ref) / tau(d, N_des), 1 when undefined", NO_INPUTS, slot::DIB_RATIO_ROT);
    t.output("dib.blocked_trn", "",  "Eq. 33 blocked the translational command",                      NO_INPUTS, read(place!(s.controller.references.diagnostics.blocked_trn)));
    t.output("dib.blocked_rot", "",  "Eq. 34 blocked the rotational command",                         NO_INPUTS, read(place!(s.controller.references.diagnostics.blocked_rot)));
    for k in 0..3 { t.output_slot(indexed("obs.p_dot[#]", &[k]), "m/s", "obstacle avoidance velocity p_dot_obs (Eq. 27), F_W", NO_INPUTS, slot::OBS_P_DOT + k); }
    t.output_slot("obs.min_clearance", "m", "smallest distance between the system's spheres and the obstacles", NO_INPUTS, slot::OBS_MIN_CLEARANCE);
    for i in 0..M {
        t.output_slot(indexed("cable[#].eta_ref", &[i]),   "rad", "reference elevation ^P eta_ref,i of N_ref (Eq. 29-30), payload frame", NO_INPUTS, slot::cable_angles(i)).shown_in("deg");
        t.output_slot(indexed("cable[#].alpha_ref", &[i]), "rad", "reference azimuth ^P alpha_ref,i of N_ref (Eq. 29-30), payload frame",  NO_INPUTS, slot::cable_angles(i) + 1).shown_in("deg");
    }
}
