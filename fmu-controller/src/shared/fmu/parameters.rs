//! The parameters of `SharedController.fmu`, one line each: the physical system (Section 5), the
//! tension distribution (Eq. 38-42), the shapers (Eq. 48-49), the gains (Eq. 35, 43-44, 47) and
//! the reference generation (world, DIB Eq. 31-34, internal motions Eq. 30, obstacle avoidance
//! Eq. 27-28). The gains are tunable (copied into the running controller); everything else is
//! fixed (the controller is rebuilt from it).

use acts_interface::M;
use fmi_export::table::indexed;
use fmi_export::{place, Table, Variability, Variable};

use super::SharedControllerFmu as Fmu;

pub(super) fn physical(t: &mut Table<Fmu>) {
    let name = "payload.mass";
    let text = "payload mass m_P";
    t.fixed(name, "kg", text, place!(s.params.system.payload.mass))
        .min(0.0);
    for k in 0..3 {
        let name = indexed("payload.inertia[#]", &[k]);
        let text = "payload inertia about its centre of mass, diagonal of ^C I_C in F_P";
        t.fixed(
            name,
            "kg.m2",
            text,
            place!(s.params.system.payload.inertia_c[(k, k)]),
        )
        .min(0.0);
    }
    for k in 0..3 {
        let name = indexed("payload.c[#]", &[k]);
        let text = "centre-of-mass offset ^P c_P from the origin of F_P, in F_P";
        t.fixed(name, "m", text, place!(s.params.system.payload.c_p[k]));
    }
    let name = "quad.mass";
    let text = "quadrotor mass m_i (all)";
    t.fixed(name, "kg", text, place!(s.params.system.quad.mass))
        .min(0.0);
    for k in 0..3 {
        let name = indexed("quad.inertia[#]", &[k]);
        let text = "quadrotor inertia J_i (diagonal, NWU body frame), as used by the controller";
        t.fixed(name, "kg.m2", text, place!(s.params.system.quad.inertia[k]))
            .min(0.0);
    }
    t.fixed("g", "m/s2", "gravity", place!(s.params.system.g))
        .min(0.0);
    // One length for every cable: reads the first, writes all.
    t.push(
        Variable::real("cable.length", |s: &Fmu| {
            s.params.system.rho.first().copied().unwrap_or(f64::NAN)
        })
        .set_real(|s, x| s.params.system.rho.iter_mut().for_each(|r| *r = x))
        .parameter(Variability::Fixed)
        .unit("m")
        .describe("cable length rho_i (all cables)"),
    )
    .min(0.0);
    for i in 0..M {
        for k in 0..3 {
            let name = indexed("cable[#].b[#]", &[i, k]);
            let text = "attachment point ^P b_i on the payload, F_P";
            t.fixed(name, "m", text, place!(s.params.system.b[i][k]));
        }
        let name = indexed("cable[#].alpha", &[i]);
        let text = "desired azimuth ^P alpha_i (Eq. 26), constant";
        t.fixed(name, "rad", text, place!(s.params.azimuths[i]))
            .shown_in("deg");
    }
}

pub(super) fn tension(t: &mut Table<Fmu>) {
    let text = "lower tension bound (Eq. 22)";
    t.fixed("tension.t_min", "N", text, place!(s.params.system.t_min))
        .min(0.0);
    let text = "upper tension bound (Eq. 22)";
    t.fixed("tension.t_max", "N", text, place!(s.params.system.t_max))
        .min(0.0);
    let text = "alpha of Eq. 39 (0.5: furthest from the bounds)";
    t.fixed("tension.alpha", "1", text, place!(s.params.alpha))
        .min(0.0)
        .max(1.0);
    let text = "tension solver: 0 active set (exact, fast), 1 Clarabel full QP, 2 Clarabel reduced (App. B)";
    t.fixed("tension.solver", "", text, place!(s.solver_code));
}

pub(super) fn shapers(t: &mut Table<Fmu>) {
    // T is the grid of every block: setting it sets every shaper's sample time.
    t.push(
        Variable::real("T", |s: &Fmu| s.params.t_s)
            .set_real(|s, x| s.params.set_sample_time(x))
            .parameter(Variability::Fixed)
            .unit("s")
            .describe("controller sample time (grid of the input shapers)"),
    )
    .min(0.0);
    let text = "Eq. 48 gain, translation";
    t.fixed("shaper.k_r", "1/s", text, place!(s.params.shaper_trn.k_r))
        .min(0.0);
    let text = "payload speed limit V";
    t.fixed("shaper.V", "m/s", text, place!(s.params.shaper_trn.v_max))
        .min(0.0);
    let text = "payload acceleration limit A";
    t.fixed("shaper.A", "m/s2", text, place!(s.params.shaper_trn.a_max))
        .min(0.0);
    let text = "low-pass time constant, translation";
    t.fixed("shaper.tau", "s", text, place!(s.params.shaper_trn.tau))
        .min(0.0);
    let name = "shaper.k_r_rot";
    let text = "Eq. 48 gain, rotation";
    t.fixed(name, "1/s", text, place!(s.params.shaper_rot.k_r))
        .min(0.0);
    let name = "shaper.V_rot";
    let text = "payload angular speed limit";
    t.fixed(name, "rad/s", text, place!(s.params.shaper_rot.v_max))
        .min(0.0);
    let name = "shaper.A_rot";
    let text = "payload angular acceleration limit";
    t.fixed(name, "rad/s2", text, place!(s.params.shaper_rot.a_max))
        .min(0.0);
    let text = "low-pass time constant, rotation";
    t.fixed("shaper.tau_rot", "s", text, place!(s.params.shaper_rot.tau))
        .min(0.0);
    let text = "initial desired elevation ^P eta_des(t_0), every cable";
    t.fixed("eta_0", "rad", text, place!(s.params.eta_0))
        .shown_in("deg");
    let text = "lowest commanded elevation";
    t.fixed("eta_min", "rad", text, place!(s.params.shaper_eta.eta_min))
        .shown_in("deg");
    let text = "highest commanded elevation";
    t.fixed("eta_max", "rad", text, place!(s.params.shaper_eta.eta_max))
        .shown_in("deg");
    let name = "eta_dot_max";
    let text = "elevation rate limit";
    t.fixed(name, "rad/s", text, place!(s.params.shaper_eta.eta_dot_max))
        .min(0.0);
    let name = "eta_ddot_max";
    let text = "elevation acceleration limit";
    t.fixed(
        name,
        "rad/s2",
        text,
        place!(s.params.shaper_eta.eta_ddot_max),
    )
    .min(0.0);
    let name = "k_eta_shaper";
    let text = "Eq. 49 gain";
    t.fixed(name, "1/s", text, place!(s.params.shaper_eta.k_eta))
        .min(0.0);
    let text = "low-pass time constant, elevation";
    t.fixed("tau_eta", "s", text, place!(s.params.shaper_eta.tau))
        .min(0.0);
}

pub(super) fn gains(t: &mut Table<Fmu>) {
    for k in 0..6 {
        let name = indexed("task.K1[#]", &[k]);
        let text = "Eq. 35 velocity gain K_1 (diagonal)";
        t.tunable(name, "1/s", text, place!(s.params.task.k1[k]))
            .min(0.0);
    }
    for k in 0..6 {
        let name = indexed("task.K2[#]", &[k]);
        let text = "Eq. 35 pose gain K_2 (diagonal)";
        t.tunable(name, "1/s2", text, place!(s.params.task.k2[k]))
            .min(0.0);
    }
    let text = "Eq. 43 velocity gain k_1";
    t.tunable("joint.k1", "1/s", text, place!(s.params.joint.k1))
        .min(0.0);
    let text = "Eq. 43 position gain k_2";
    t.tunable("joint.k2", "1/s2", text, place!(s.params.joint.k2))
        .min(0.0);
    let text = "Eq. 44 attitude gain k_p";
    t.tunable("joint.kp", "1/s2", text, place!(s.params.joint.kp))
        .min(0.0);
    let text = "Eq. 44 rate gain k_d";
    t.tunable("joint.kd", "1/s", text, place!(s.params.joint.kd))
        .min(0.0);
    let name = "joint.max_tilt";
    let text = "largest commanded roll or pitch";
    t.tunable(name, "rad", text, place!(s.params.joint.max_tilt))
        .min(0.0)
        .shown_in("deg");
    let text = "Eq. 47 damping k_1";
    t.tunable("haptic.k1", "N.s/m", text, place!(s.params.haptic.k1))
        .min(0.0);
    let text = "Eq. 47 mismatch gain k_2";
    t.tunable("haptic.k2", "N.s/m", text, place!(s.params.haptic.k2))
        .min(0.0);
}

pub(super) fn references(t: &mut Table<Fmu>) {
    let text = "obstacles, the same world as the plant's: a file in the FMU's resources (default.json, columns.json) or an absolute path, inline JSON starting with {, or empty for none (docs/interface.md)";
    t.fixed("world", "", text, place!(s.world))
        .shared_with_peers();
    let text = "Eq. 33 threshold eps_trn";
    t.fixed("dib.eps_trn", "1", text, place!(s.params.dib.eps_trn))
        .min(0.0)
        .max(1.0);
    let text = "Eq. 34 threshold eps_rot";
    t.fixed("dib.eps_rot", "1", text, place!(s.params.dib.eps_rot))
        .min(0.0)
        .max(1.0);
    let text =
        "Eq. 32 reading: 0 box bound as printed, 1 wrench-feasible LP keeping the gravity balance";
    t.fixed("dib.reading", "", text, place!(s.dib_reading));
    let name = "internal.k_eta";
    let text = "Eq. 30 elevation gain k_eta";
    t.fixed(name, "1/s", text, place!(s.params.internal.k_eta))
        .min(0.0);
    let name = "internal.k_alpha";
    let text = "Eq. 30 azimuth gain k_alpha";
    t.fixed(name, "1/s", text, place!(s.params.internal.k_alpha))
        .min(0.0);
    obstacle_avoidance(t);
}

/// Eq. 27-28: the potential U, the derivative filter and the sphere model of the system.
fn obstacle_avoidance(t: &mut Table<Fmu>) {
    let name = "obstacle.k";
    let text = "potential gain k of U (Fig. 4b)";
    t.fixed(name, "m3/s", text, place!(s.params.obstacles.potential.k))
        .min(0.0);
    let name = "obstacle.delta_min";
    let text = "clearance where U is unbounded";
    t.fixed(
        name,
        "m",
        text,
        place!(s.params.obstacles.potential.delta_min),
    )
    .min(0.0);
    let name = "obstacle.delta_max";
    let text = "clearance beyond which U = 0";
    t.fixed(
        name,
        "m",
        text,
        place!(s.params.obstacles.potential.delta_max),
    )
    .min(0.0);
    let name = "obstacle.U_max";
    let text = "saturation of U";
    t.fixed(
        name,
        "m/s",
        text,
        place!(s.params.obstacles.potential.u_max),
    )
    .min(0.0);
    let name = "obstacle.tau_d";
    let text = "filter time constant of the numerical derivatives";
    t.fixed(name, "s", text, place!(s.params.obstacles.tau_d))
        .min(0.0);
    let name = "obstacle.r_payload";
    let text = "radius of the payload's sphere";
    t.fixed(
        name,
        "m",
        text,
        place!(s.params.obstacles.spheres.payload_radius),
    )
    .min(0.0);
    let name = "obstacle.r_cable";
    let text = "radius of each cable sphere";
    t.fixed(
        name,
        "m",
        text,
        place!(s.params.obstacles.spheres.cable_radius),
    )
    .min(0.0);
    let name = "obstacle.r_quad";
    let text = "radius of each quadrotor's sphere";
    t.fixed(
        name,
        "m",
        text,
        place!(s.params.obstacles.spheres.quad_radius),
    )
    .min(0.0);
}
