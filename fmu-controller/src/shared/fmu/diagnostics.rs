//! What `SharedController.fmu` reports besides its commands: the references it tracks (states,
//! advanced in doStep, so they read no input), the closed loop's intermediate quantities (task
//! wrench Eq. 35, reference tensions Eq. 38-42, measured cable angles) and the reference chain's
//! (DIB Eq. 33-34, obstacle avoidance Eq. 27, N_ref Eq. 29-30).

use acts_interface::{signals as sig, M};
use fmi_export::place;
use fmi_export::table::{indexed, Table, NO_INPUTS};
use nalgebra::Vector3;

use super::signals::{payload_inputs, tension_inputs};
use super::{read, SharedControllerFmu as Fmu};
use crate::model::rotation::rpy_from_rotation;

/// Payload reference (Eq. 48), anchor references (Eq. 2) and the desired configuration N_des.
pub(super) fn references(t: &mut Table<Fmu>) {
    for k in 0..3 {
        let name = indexed("ref.p[#]", &[k]);
        let text = "payload reference position p_ref, F_W";
        let p = read(place!(s.controller.references.payload.p[k]));
        t.output(name, "m", text, NO_INPUTS, p);
    }
    for k in 0..3 {
        let name = indexed("ref.rpy[#]", &[k]);
        let text = "payload reference roll-pitch-yaw (Z-Y-X)";
        let rpy = move |s: &Fmu| {
            let rpy = rpy_from_rotation(&s.controller.references.payload.r);
            rpy.get(k).copied().unwrap_or(f64::NAN)
        };
        t.output(name, "rad", text, NO_INPUTS, rpy);
    }
    // x_dot and x_ddot stack the translational and rotational parts (6-vectors, F_W).
    for k in 0..3 {
        let name = indexed("ref.v[#]", &[k]);
        let text = "payload reference velocity, F_W";
        let v = read(place!(s.controller.references.payload.x_dot[k]));
        t.output(name, "m/s", text, NO_INPUTS, v);
    }
    for k in 0..3 {
        let name = indexed("ref.omega[#]", &[k]);
        let text = "payload reference angular velocity, F_W";
        let omega = read(place!(s.controller.references.payload.x_dot[k + 3]));
        t.output(name, "rad/s", text, NO_INPUTS, omega);
    }
    for k in 0..3 {
        let name = indexed("ref.a[#]", &[k]);
        let text = "payload reference acceleration, F_W";
        let a = read(place!(s.controller.references.payload.x_ddot[k]));
        t.output(name, "m/s2", text, NO_INPUTS, a);
    }
    for k in 0..3 {
        let name = indexed("ref.omega_dot[#]", &[k]);
        let text = "payload reference angular acceleration, F_W";
        let omega_dot = read(place!(s.controller.references.payload.x_ddot[k + 3]));
        t.output(name, "rad/s2", text, NO_INPUTS, omega_dot);
    }
    for i in 0..M {
        for k in 0..3 {
            let name = indexed("quad[#].a_ref[#]", &[i, k]);
            let text = "anchor reference a_i,ref (Eq. 2), F_W";
            let a = read(place!(s.controller.references.cables[i].uav.a[k]));
            t.output(name, "m", text, NO_INPUTS, a);
        }
        let name = indexed("cable[#].eta_des", &[i]);
        let text = "desired elevation ^P eta_des,i (payload frame)";
        let eta = read(place!(s.controller.references.cables[i].eta_des));
        t.output(name, "rad", text, NO_INPUTS, eta).shown_in("deg");
        let name = indexed("cable[#].alpha_des", &[i]);
        let text = "desired azimuth ^P alpha_des,i (payload frame)";
        let alpha = read(place!(s.controller.references.cables[i].alpha_des));
        t.output(name, "rad", text, NO_INPUTS, alpha)
            .shown_in("deg");
    }
}

/// Elevation and azimuth (rad) of the measured cable i in F_P (Eq. 26 inverted).
fn measured_angles(s: &Fmu, i: usize) -> (f64, f64) {
    let out = &s.controller.out;
    let n = out.n.get(i).copied().unwrap_or_else(Vector3::z);
    let n_p = s.measured.payload.r.transpose() * n;
    (n_p.z.clamp(-1.0, 1.0).asin(), n_p.y.atan2(n_p.x))
}

/// Task wrench f_r (Eq. 35), reference tensions t_r (Eq. 38-42) and their solve, measured cable
/// angles.
pub(super) fn closed_loop(t: &mut Table<Fmu>) {
    let wrench_deps = payload_inputs(true, true);
    for k in 0..6 {
        let unit = if k < 3 { "N" } else { "N.m" };
        let name = indexed("wrench.f_r[#]", &[k]);
        let text = "task-space wrench f_r (Eq. 35), F_W";
        let f_r = read(place!(s.controller.out.wrench[k]));
        t.output(name, unit, text, &wrench_deps, f_r);
    }
    let tension_deps = tension_inputs();
    for i in 0..M {
        let name = indexed("cable[#].t_ref", &[i]);
        let text = "reference tension t_r,i (Eq. 38-42)";
        let t_r = read(place!(s.controller.out.tensions[i]));
        t.output(name, "N", text, &tension_deps, t_r);
        let mut angle_deps = payload_inputs(true, false);
        angle_deps.extend((0..3).map(|k| sig::quad_position(i, k)));
        let name = indexed("cable[#].eta_meas", &[i]);
        let text = "measured elevation of cable i in F_P";
        let eta = move |s: &Fmu| measured_angles(s, i).0;
        t.output(name, "rad", text, &angle_deps, eta)
            .shown_in("deg");
        let name = indexed("cable[#].alpha_meas", &[i]);
        let text = "measured azimuth of cable i in F_P";
        let alpha = move |s: &Fmu| measured_angles(s, i).1;
        t.output(name, "rad", text, &angle_deps, alpha)
            .shown_in("deg");
    }
    let text = "tension distribution: 0 optimal, 1 infeasible (last valid kept), 2 rank deficient, 3 solver failure, 4 invalid input";
    let status = read(place!(s.controller.out.status));
    t.output("tension.status", "", text, &tension_deps, status);
    let text = "active-set changes or interior-point iterations of the last solve";
    let iterations = |s: &Fmu| i32::try_from(s.controller.out.iterations).unwrap_or(i32::MAX);
    t.output("tension.iterations", "", text, &tension_deps, iterations);
}

/// The reference chain's terms: DIB ratios and flags (Eq. 33-34), obstacle avoidance (Eq. 27),
/// N_ref (Eq. 29-30).
pub(super) fn reference_chain(t: &mut Table<Fmu>) {
    let text = "Eq. 33 ratio f(d, N_ref) / f(d, N_des), 1 when undefined";
    let ratio = read(place!(s.controller.references.diagnostics.ratio_trn));
    t.output("dib.ratio_trn", "1", text, NO_INPUTS, ratio);
    let text = "Eq. 34 ratio tau(d, N_ref) / tau(d, N_des), 1 when undefined";
    let ratio = read(place!(s.controller.references.diagnostics.ratio_rot));
    t.output("dib.ratio_rot", "1", text, NO_INPUTS, ratio);
    let text = "Eq. 33 blocked the translational command";
    let blocked = read(place!(s.controller.references.diagnostics.blocked_trn));
    t.output("dib.blocked_trn", "", text, NO_INPUTS, blocked);
    let text = "Eq. 34 blocked the rotational command";
    let blocked = read(place!(s.controller.references.diagnostics.blocked_rot));
    t.output("dib.blocked_rot", "", text, NO_INPUTS, blocked);
    for k in 0..3 {
        let name = indexed("obs.p_dot[#]", &[k]);
        let text = "obstacle avoidance velocity p_dot_obs (Eq. 27), F_W";
        let p_dot = read(place!(s.controller.references.diagnostics.p_dot_obs[k]));
        t.output(name, "m/s", text, NO_INPUTS, p_dot);
    }
    let text = "smallest distance between the system's spheres and the obstacles";
    let clearance = read(place!(s.controller.references.diagnostics.min_clearance));
    t.output("obs.min_clearance", "m", text, NO_INPUTS, clearance);
    for i in 0..M {
        let name = indexed("cable[#].eta_ref", &[i]);
        let text = "reference elevation ^P eta_ref,i of N_ref (Eq. 29-30), payload frame";
        let eta = read(place!(s.controller.references.cables[i].eta_ref));
        t.output(name, "rad", text, NO_INPUTS, eta).shown_in("deg");
        let name = indexed("cable[#].alpha_ref", &[i]);
        let text = "reference azimuth ^P alpha_ref,i of N_ref (Eq. 29-30), payload frame";
        let alpha = read(place!(s.controller.references.cables[i].alpha_ref));
        t.output(name, "rad", text, NO_INPUTS, alpha)
            .shown_in("deg");
    }
}
