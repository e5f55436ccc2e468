//! The parameters of `SharedController.fmu`, one line each: the physical system (Section 5), the
//! tension distribution (Eq. 38-42), the shapers (Eq. 48-49), the gains (Eq. 35, 43-44, 47) and
//! the reference generation (world, DIB Eq. 31-34, internal motions Eq. 30, obstacle avoidance
//! Eq. 27-28). The gains are tunable (copied into the running controller); everything else is
//! fixed (the controller is rebuilt from it).

use acts_interface::M;
use fmi_export::table::indexed;
use fmi_export::{place, Table, Variability, Variable};

use super::SharedControllerFmu as Fmu;

const INERTIA_P: &str = "payload inertia about its centre of mass, diagonal of ^C I_C in F_P";
const INERTIA_Q: &str =
    "quadrotor inertia J_i (diagonal, NWU body frame), as used by the controller";
const SOLVER: &str =
    "tension solver: 0 active set (exact, fast), 1 Clarabel full QP, 2 Clarabel reduced (App. B)";
const WORLD: &str = "obstacles, the same world as the plant's: a file in the FMU's resources \
                     (default.json, columns.json) or an absolute path, inline JSON starting with {, \
                     or empty for none (docs/interface.md)";
const DIB_READING: &str =
    "Eq. 32 reading: 0 box bound as printed, 1 wrench-feasible LP keeping the gravity balance";

/// `cable.length` reads the first cable's rho_i (m).
fn cable_length(s: &Fmu) -> f64 {
    s.params.system.rho.first().copied().unwrap_or(f64::NAN)
}

/// `cable.length` is one length for every cable: a set writes all.
fn set_cable_length(s: &mut Fmu, x: f64) {
    s.params.system.rho.iter_mut().for_each(|r| *r = x)
}

// A table reads by rows: rustfmt would break every row over several lines.
#[rustfmt::skip]
pub(super) fn physical(t: &mut Table<Fmu>) {
    t.fixed("payload.mass", "kg", "payload mass m_P", place!(s.params.system.payload.mass)).min(0.0);
    for k in 0..3 { t.fixed(indexed("payload.inertia[#]", &[k]), "kg.m2", INERTIA_P, place!(s.params.system.payload.inertia_c[(k, k)])).min(0.0); }
    for k in 0..3 { t.fixed(indexed("payload.c[#]", &[k]), "m", "centre-of-mass offset ^P c_P from the origin of F_P, in F_P", place!(s.params.system.payload.c_p[k])); }
    t.fixed("quad.mass", "kg", "quadrotor mass m_i (all)", place!(s.params.system.quad.mass)).min(0.0);
    for k in 0..3 { t.fixed(indexed("quad.inertia[#]", &[k]), "kg.m2", INERTIA_Q, place!(s.params.system.quad.inertia[k])).min(0.0); }
    t.fixed("g", "m/s2", "gravity", place!(s.params.system.g)).min(0.0);
    t.push(Variable::real("cable.length", cable_length).set_real(set_cable_length).parameter(Variability::Fixed).unit("m").describe("cable length rho_i (all cables)")).min(0.0);
    for i in 0..M {
        for k in 0..3 { t.fixed(indexed("cable[#].b[#]", &[i, k]), "m", "attachment point ^P b_i on the payload, F_P", place!(s.params.system.b[i][k])); }
        t.fixed(indexed("cable[#].alpha", &[i]), "rad", "desired azimuth ^P alpha_i (Eq. 26), constant", place!(s.params.azimuths[i])).shown_in("deg");
    }
}

#[rustfmt::skip]
pub(super) fn tension(t: &mut Table<Fmu>) {
    t.fixed("tension.t_min",  "N", "lower tension bound (Eq. 22)",                    place!(s.params.system.t_min)).min(0.0);
    t.fixed("tension.t_max",  "N", "upper tension bound (Eq. 22)",                    place!(s.params.system.t_max)).min(0.0);
    t.fixed("tension.alpha",  "1", "alpha of Eq. 39 (0.5: furthest from the bounds)", place!(s.params.alpha)).min(0.0).max(1.0);
    t.fixed("tension.solver", "",  SOLVER,                                            place!(s.solver_code));
}

#[rustfmt::skip]
pub(super) fn shapers(t: &mut Table<Fmu>) {
    // T is the grid of every block: setting it sets every shaper's sample time.
    t.push(Variable::real("T", |s: &Fmu| s.params.t_s).set_real(|s, x| s.params.set_sample_time(x)).parameter(Variability::Fixed).unit("s").describe("controller sample time (grid of the input shapers)")).min(0.0);
    t.fixed("shaper.k_r",     "1/s",    "Eq. 48 gain, translation",                               place!(s.params.shaper_trn.k_r)).min(0.0);
    t.fixed("shaper.V",       "m/s",    "payload speed limit V",                                  place!(s.params.shaper_trn.v_max)).min(0.0);
    t.fixed("shaper.A",       "m/s2",   "payload acceleration limit A",                           place!(s.params.shaper_trn.a_max)).min(0.0);
    t.fixed("shaper.tau",     "s",      "low-pass time constant, translation",                    place!(s.params.shaper_trn.tau)).min(0.0);
    t.fixed("shaper.k_r_rot", "1/s",    "Eq. 48 gain, rotation",                                  place!(s.params.shaper_rot.k_r)).min(0.0);
    t.fixed("shaper.V_rot",   "rad/s",  "payload angular speed limit",                            place!(s.params.shaper_rot.v_max)).min(0.0);
    t.fixed("shaper.A_rot",   "rad/s2", "payload angular acceleration limit",                     place!(s.params.shaper_rot.a_max)).min(0.0);
    t.fixed("shaper.tau_rot", "s",      "low-pass time constant, rotation",                       place!(s.params.shaper_rot.tau)).min(0.0);
    t.fixed("shaper.phi_max",   "rad",  "App. A roll limit of the reference: |roll_ref| <= phi_max",    place!(s.params.shaper_tilt.phi_max)).shown_in("deg").min(0.0).max(core::f64::consts::PI);
    t.fixed("shaper.theta_max", "rad",  "App. A pitch limit of the reference: |pitch_ref| <= theta_max", place!(s.params.shaper_tilt.theta_max)).shown_in("deg").min(0.0).max(crate::input_shaper::tilt_limit::THETA_MAX_LIMIT);
    t.fixed("eta_0",          "rad",    "initial desired elevation ^P eta_des(t_0), every cable", place!(s.params.eta_0)).shown_in("deg");
    t.fixed("eta_min",        "rad",    "lowest commanded elevation",                             place!(s.params.shaper_eta.eta_min)).shown_in("deg");
    t.fixed("eta_max",        "rad",    "highest commanded elevation",                            place!(s.params.shaper_eta.eta_max)).shown_in("deg");
    t.fixed("eta_dot_max",    "rad/s",  "elevation rate limit",                                   place!(s.params.shaper_eta.eta_dot_max)).min(0.0);
    t.fixed("eta_ddot_max",   "rad/s2", "elevation acceleration limit",                           place!(s.params.shaper_eta.eta_ddot_max)).min(0.0);
    t.fixed("k_eta_shaper",   "1/s",    "Eq. 49 gain",                                            place!(s.params.shaper_eta.k_eta)).min(0.0);
    t.fixed("tau_eta",        "s",      "low-pass time constant, elevation",                      place!(s.params.shaper_eta.tau)).min(0.0);
}

#[rustfmt::skip]
pub(super) fn gains(t: &mut Table<Fmu>) {
    for k in 0..6 { t.tunable(indexed("task.K1[#]", &[k]), "1/s",  "Eq. 35 velocity gain K_1 (diagonal)", place!(s.params.task.k1[k])).min(0.0); }
    for k in 0..6 { t.tunable(indexed("task.K2[#]", &[k]), "1/s2", "Eq. 35 pose gain K_2 (diagonal)",     place!(s.params.task.k2[k])).min(0.0); }
    t.tunable("joint.k1",       "1/s",   "Eq. 43 velocity gain k_1",        place!(s.params.joint.k1)).min(0.0);
    t.tunable("joint.k2",       "1/s2",  "Eq. 43 position gain k_2",        place!(s.params.joint.k2)).min(0.0);
    t.tunable("joint.kp",       "1/s2",  "Eq. 44 attitude gain k_p",        place!(s.params.joint.kp)).min(0.0);
    t.tunable("joint.kd",       "1/s",   "Eq. 44 rate gain k_d",            place!(s.params.joint.kd)).min(0.0);
    t.tunable("joint.max_tilt", "rad",   "largest commanded roll or pitch", place!(s.params.joint.max_tilt)).min(0.0).shown_in("deg");
    t.tunable("haptic.k1",      "N.s/m", "Eq. 47 damping k_1",              place!(s.params.haptic.k1)).min(0.0);
    t.tunable("haptic.k2",      "N.s/m", "Eq. 47 mismatch gain k_2",        place!(s.params.haptic.k2)).min(0.0);
}

#[rustfmt::skip]
pub(super) fn references(t: &mut Table<Fmu>) {
    t.fixed("world",            "",    WORLD,                         place!(s.world)).shared_with_peers();
    t.fixed("dib.eps_trn",      "1",   "Eq. 33 threshold eps_trn",    place!(s.params.dib.eps_trn)).min(0.0).max(1.0);
    t.fixed("dib.eps_rot",      "1",   "Eq. 34 threshold eps_rot",    place!(s.params.dib.eps_rot)).min(0.0).max(1.0);
    t.fixed("dib.reading",      "",    DIB_READING,                   place!(s.dib_reading));
    t.fixed("internal.k_eta",   "1/s", "Eq. 30 elevation gain k_eta", place!(s.params.internal.k_eta)).min(0.0);
    t.fixed("internal.k_alpha", "1/s", "Eq. 30 azimuth gain k_alpha", place!(s.params.internal.k_alpha)).min(0.0);
    obstacle_avoidance(t);
}

/// Eq. 27-28: the potential U, the derivative filter and the sphere model of the system.
#[rustfmt::skip]
fn obstacle_avoidance(t: &mut Table<Fmu>) {
    t.fixed("obstacle.k",         "m3/s", "potential gain k of U (Fig. 4b)",                   place!(s.params.obstacles.potential.k)).min(0.0);
    t.fixed("obstacle.delta_min", "m",    "clearance where U is unbounded",                    place!(s.params.obstacles.potential.delta_min)).min(0.0);
    t.fixed("obstacle.delta_max", "m",    "clearance beyond which U = 0",                      place!(s.params.obstacles.potential.delta_max)).min(0.0);
    t.fixed("obstacle.U_max",     "m/s",  "saturation of U",                                   place!(s.params.obstacles.potential.u_max)).min(0.0);
    t.fixed("obstacle.tau_d",     "s",    "filter time constant of the numerical derivatives", place!(s.params.obstacles.tau_d)).min(0.0);
    t.fixed("obstacle.r_payload", "m",    "radius of the payload's sphere",                    place!(s.params.obstacles.spheres.payload_radius)).min(0.0);
    t.fixed("obstacle.r_cable",   "m",    "radius of each cable sphere",                       place!(s.params.obstacles.spheres.cable_radius)).min(0.0);
    t.fixed("obstacle.r_quad",    "m",    "radius of each quadrotor's sphere",                 place!(s.params.obstacles.spheres.quad_radius)).min(0.0);
}
