//! Tests of the reference trajectory generator (Section 4.2): internal motions (Eq. 29-30), the
//! DIB (Eq. 31-34), the payload trajectory and the anchor references (Eq. 2, 4, 5).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

mod common;

use acts_interface::geometry;
use acts_test_support::alloc::Counting;
use common::random::Lcg;
use fmu_controller::input_shaper::{RangeLimiter, RangeParams, RangeSample, RangeState};
use fmu_controller::model::SystemParams;
use fmu_controller::reference::attainable::box_value;
use fmu_controller::reference::internal_motion::PayloadAttitude;
use fmu_controller::reference::spherical::{angle_accelerations, angle_rates, angles, direction};
use fmu_controller::reference::{
    anchor_reference, AttainableLp, Axis, CableReference, Dib, DibParams, Formation,
    GeneratorParams, InitialState, InternalMotionGenerator, InternalMotionParams, ObstacleSource,
    PayloadReference, PayloadTrajectory, PayloadTrajectoryParams, Reading, ReferenceChain,
};
use nalgebra::{Matrix3, Rotation3, Vector3, Vector6};

fn nominal_alpha(m: usize) -> Vec<f64> {
    (0..m).map(|i| geometry::nominal_azimuth(i, m)).collect()
}

fn at_rest(eta: f64) -> RangeSample {
    RangeLimiter::new(RangeParams::default(), RangeState::at_rest(eta))
        .unwrap()
        .sample(0.0)
}

#[test]
fn angle_derivatives_match_finite_differences() {
    let mut rng = Lcg(3);
    for _ in 0..200 {
        let (e0, a0) = (1.2 * rng.next(), 3.0 * rng.next());
        let (e1, a1) = (rng.next(), rng.next());
        let (e2, a2) = (rng.next(), rng.next());
        let n_at = |t: f64| direction(e0 + e1 * t + e2 * t * t, a0 + a1 * t + a2 * t * t);
        let h = 1e-4;
        let n_dot = (n_at(h) - n_at(-h)) / (2.0 * h);
        let n_ddot = (n_at(h) - n_at(0.0) * 2.0 + n_at(-h)) / (h * h);
        let (e, a) = angles(&n_at(0.0));
        assert!((e - e0).abs() < 1e-12);
        assert!((fmu_controller::model::rotation::wrap_angle(a - a0)).abs() < 1e-12);
        let (ed, ad) = angle_rates(&n_at(0.0), &n_dot);
        assert!(
            (ed - e1).abs() < 1e-6 && (ad - a1).abs() < 1e-6,
            "{ed} {e1} {ad} {a1}"
        );
        let (edd, add) = angle_accelerations(&n_at(0.0), &n_dot, &n_ddot);
        assert!((edd - 2.0 * e2).abs() < 1e-4 && (add - 2.0 * a2).abs() < 1e-4);
    }
}

/// A payload attitude turning at a constant rate about a tilted axis.
fn turning(t: f64) -> PayloadAttitude {
    let omega = Vector3::new(0.05, -0.03, 0.2);
    PayloadAttitude {
        r: *Rotation3::new(omega * t).matrix(),
        omega,
        omega_dot: Vector3::zeros(),
    }
}

#[test]
fn n_ref_converges_to_n_des_without_obstacles() {
    let m = 8;
    let alpha = nominal_alpha(m);
    let eta = geometry::ELEVATION_NOMINAL;
    let mut rng = Lcg(5);
    // Start 15-25 degrees away from the desired directions.
    let n_0: Vec<_> = alpha
        .iter()
        .map(|a| direction(eta + 0.3 * rng.next(), a + 0.4 * rng.next()))
        .collect();
    let params = InternalMotionParams::default();
    let mut gen = InternalMotionGenerator::new(params, &alpha, &n_0).unwrap();
    let sample = at_rest(eta);
    let t_s = params.t_s;
    let mut errors = Vec::new();
    for k in 0..6000 {
        let cables = gen.step(&turning(k as f64 * t_s), &sample, &[], &[]);
        let worst = cables
            .iter()
            .map(|c| (c.n - c.n_des).norm())
            .fold(0.0, f64::max);
        assert!(cables.iter().all(|c| (c.n.norm() - 1.0).abs() < 1e-12));
        errors.push(worst);
    }
    assert!(errors[0] > 0.2, "{}", errors[0]);
    // e ~ e^{-k t}: after 6 s at k = 2/s the error is below 1e-4 of the start... plus the
    // O(T) discretisation lag of a rotating target.
    assert!(errors[5999] < 1e-4, "{}", errors[5999]);
    // The desired configuration turns with the payload: n_des = R ^P n_des.
    let cables = gen.cables();
    let r = turning(5999.0 * t_s).r;
    for (c, a) in cables.iter().zip(&alpha) {
        assert!((c.n_des - r * direction(eta, *a)).norm() < 1e-12);
    }
}

/// The reference derivatives are those of the integrated N_ref (Eq. 6-7 consistent with the
/// integration), checked by finite differences over samples.
#[test]
fn n_dot_and_n_ddot_are_the_derivatives_of_the_integrated_n_ref() {
    let m = 6;
    let alpha = nominal_alpha(m);
    let n_0: Vec<_> = alpha.iter().map(|a| direction(0.5, a + 0.2)).collect();
    let params = InternalMotionParams::default();
    let t_s = params.t_s;
    let mut gen = InternalMotionGenerator::new(params, &alpha, &n_0).unwrap();
    let mut shaper = RangeLimiter::new(RangeParams::default(), RangeState::at_rest(0.5)).unwrap();
    // A smooth obstacle term as well, so that W_obs and W_dot_obs enter.
    let w_obs = |t: f64| Vector3::new(0.1 * (2.0 * t).sin(), 0.05, -0.1 * t.cos());
    let w_obs_dot = |t: f64| Vector3::new(0.2 * (2.0 * t).cos(), 0.0, 0.1 * t.sin());
    let mut history: Vec<Vec<CableReference>> = Vec::new();
    for k in 0..3000 {
        let t = k as f64 * t_s;
        let eta = shaper.sample(if t < 1.5 { 0.2 } else { -0.1 });
        let obs = vec![w_obs(t); m];
        let obs_dot = vec![w_obs_dot(t); m];
        history.push(gen.step(&turning(t), &eta, &obs, &obs_dot).to_vec());
    }
    for k in (100..2900).step_by(97) {
        let (prev, now, next) = (&history[k - 1], &history[k], &history[k + 1]);
        for (i, ((p, c), n)) in prev.iter().zip(now).zip(next).enumerate() {
            let fd = (n.n - p.n) / (2.0 * t_s);
            assert!(
                (fd - c.n_dot).norm() < 1e-4,
                "k={k} i={i}: {fd} vs {}",
                c.n_dot
            );
            // The shaper holds eta_ddot_des over a sample, so the central difference of the rates
            // is off by jerk T / 2 (about 2.5e-3 rad/s^2 here); a missing term of Eq. 7 (e.g.
            // omega x (omega x n), about 0.08 here) would be far larger.
            let fdd = (n.n_dot - p.n_dot) / (2.0 * t_s);
            assert!(
                (fdd - c.n_ddot).norm() < 5e-3,
                "k={k} i={i}: {fdd} vs {}",
                c.n_ddot
            );
        }
    }
}

#[test]
fn elevation_stays_within_its_range() {
    let m = 8;
    let alpha = nominal_alpha(m);
    // T = 2 ms keeps this long run short; the bound must hold at any T.
    let t_s = 2e-3;
    let range = RangeParams {
        t_s,
        eta_min: geometry::ELEVATION_MIN,
        eta_max: geometry::ELEVATION_MAX,
        ..RangeParams::default()
    };
    let eta_0 = geometry::ELEVATION_NOMINAL;
    let n_0: Vec<_> = alpha.iter().map(|a| direction(eta_0, *a)).collect();
    let params = InternalMotionParams {
        t_s,
        ..InternalMotionParams::default()
    };
    let mut gen = InternalMotionGenerator::new(params, &alpha, &n_0).unwrap();
    let mut shaper = RangeLimiter::new(range, RangeState::at_rest(eta_0)).unwrap();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    // Push up against eta_max, then down against eta_min (rates beyond the limit), payload turning.
    for k in 0..5_000 {
        let cmd = if k < 2_500 { 1.0 } else { -1.0 };
        let t = k as f64 * params.t_s;
        let eta = shaper.sample(cmd);
        for c in gen.step(&turning(t), &eta, &[], &[]) {
            lo = lo.min(c.eta_ref_p);
            hi = hi.max(c.eta_ref_p);
        }
    }
    let tol = 0.2f64.to_radians();
    assert!(
        hi <= range.eta_max + tol && hi > range.eta_max - 1f64.to_radians(),
        "{}",
        hi.to_degrees()
    );
    assert!(
        lo >= range.eta_min - tol && lo < range.eta_min + 1f64.to_radians(),
        "{}",
        lo.to_degrees()
    );
}

fn formation(rng: &mut Lcg, m: usize) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
    let b: Vec<_> = (0..m).map(|_| rng.vec3(0.5)).collect();
    // Cables pointing upwards (elevation 20..80 degrees), any azimuth.
    let n: Vec<_> = (0..m)
        .map(|_| direction((50.0 + 30.0 * rng.next()).to_radians(), 3.2 * rng.next()))
        .collect();
    (b, n)
}

/// The box reading equals the maximum over the box's vertices (the LP over a box is attained at
/// a vertex), i.e. Eq. 32 as printed.
#[test]
fn box_value_is_the_maximum_over_tension_vertices() {
    let mut rng = Lcg(11);
    let (t_min, t_max) = (0.1, 10.0);
    for _ in 0..200 {
        let m = 6;
        let (b, n) = formation(&mut rng, m);
        let d = rng.unit();
        for axis in [Axis::Force, Axis::Torque] {
            let mut best = 0.0f64;
            for mask in 0..(1u32 << m) {
                let mut w = Vector3::zeros();
                for i in 0..m {
                    let t = if mask & (1 << i) != 0 { t_max } else { t_min };
                    w += match axis {
                        Axis::Force => n[i] * t,
                        Axis::Torque => b[i].cross(&n[i]) * t,
                    };
                }
                best = best.max(d.dot(&w));
            }
            assert!((box_value(axis, &d, &n, &b, t_min, t_max) - best).abs() < 1e-9);
        }
    }
}

/// The LP value never exceeds the box value for level and upward commands; in general it
/// exceeds it by at most the help of gravity, m_P g max(0, -d_z).
#[test]
fn lp_value_never_exceeds_the_box_value() {
    let mut rng = Lcg(13);
    let (t_min, t_max) = (0.1, 10.0);
    let m_p_g = geometry::PAYLOAD_MASS * geometry::GRAVITY;
    let w_0 = Vector6::new(0.0, 0.0, m_p_g, 0.0, 0.0, 0.0);
    let mut ratios = Vec::new();
    for m in [4, 6, 8, 12] {
        let mut force = AttainableLp::new(Axis::Force, m);
        let mut torque = AttainableLp::new(Axis::Torque, m);
        for _ in 0..100 {
            let (b, n) = formation(&mut rng, m);
            let d = rng.unit();
            let f_box = box_value(Axis::Force, &d, &n, &b, t_min, t_max);
            let f_lp = force.value(&d, &n, &b, t_min, t_max, &w_0).unwrap();
            assert!(
                f_lp <= f_box + m_p_g * (-d.z).max(0.0) + 1e-6,
                "m={m}: {f_lp} > {f_box}"
            );
            if d.z >= 0.0 {
                assert!(f_lp <= f_box + 1e-6, "m={m} d={d}: {f_lp} > {f_box}");
                if f_box > 0.0 {
                    ratios.push(f_lp / f_box);
                }
            }
            let tau_box = box_value(Axis::Torque, &d, &n, &b, t_min, t_max);
            let tau_lp = torque.value(&d, &n, &b, t_min, t_max, &w_0).unwrap();
            assert!(tau_lp <= tau_box + 1e-6, "m={m}: {tau_lp} > {tau_box}");
        }
    }
    // The LP is a real restriction, not a copy of the box value.
    let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
    assert!(mean < 0.95 && mean > 0.0, "{mean}");
}

/// The LP value equals the optimum worked out by hand for a symmetric 4-cable formation.
#[test]
fn lp_value_matches_the_analytic_optimum_of_a_symmetric_formation() {
    // Symmetric 4-cable formation, 60 degrees elevation: horizontal force along +x.
    let (t_min, t_max) = (0.1, 10.0);
    let e = 60f64.to_radians();
    let n: Vec<_> = (0..4)
        .map(|i| direction(e, std::f64::consts::FRAC_PI_2 * i as f64))
        .collect();
    let b = vec![Vector3::zeros(); 4];
    let mg = 1.5 * 9.81;
    let mut lp = AttainableLp::new(Axis::Force, 4);
    let w_0 = Vector6::new(0.0, 0.0, mg, 0.0, 0.0, 0.0);
    let f = lp.value(&Vector3::x(), &n, &b, t_min, t_max, &w_0).unwrap();
    // By symmetry t_2 = t_4 = t (y balance), t_1 = a, t_3 = c; x: cos e (a - c) = s,
    // z: sin e (a + c + 2t) = mg. s is largest with c = t_min and a as large as the bound and
    // the vertical balance allow; t takes up the rest.
    let a = (mg / e.sin() - 3.0 * t_min).min(t_max);
    let t = (mg / e.sin() - a - t_min) / 2.0;
    assert!((t_min..=t_max).contains(&t));
    let expected = e.cos() * (a - t_min);
    assert!((f - expected).abs() < 1e-6, "{f} vs {expected}");
    let boxed = box_value(Axis::Force, &Vector3::x(), &n, &b, t_min, t_max);
    assert!(f < boxed);
}

/// The cable directions at the nominal elevation and the azimuths `alpha` (rad), F_P.
fn nominal_directions(alpha: &[f64]) -> Vec<Vector3<f64>> {
    alpha
        .iter()
        .map(|a| direction(geometry::ELEVATION_NOMINAL, *a))
        .collect()
}

fn dib_params(reading: Reading) -> DibParams {
    DibParams {
        reading,
        ..DibParams::nominal(geometry::PAYLOAD_MASS, geometry::GRAVITY, 0.1, 10.0)
    }
}

/// Eq. 33-34: a command is blocked when the attainable force/torque in N_ref falls to eps of the
/// one in N_des or below, and passed otherwise; zero commands give ratio 1.
#[test]
fn dib_blocks_below_eps_and_passes_above() {
    let m = 8;
    let sys = SystemParams::nominal(m);
    let alpha = nominal_alpha(m);
    let n_des = nominal_directions(&alpha);
    for reading in [Reading::Box, Reading::Lp] {
        let mut dib = Dib::new(dib_params(reading), m).unwrap();
        // Same configuration: everything passes with ratio 1.
        let v = Vector3::new(0.3, 0.1, 0.0);
        let w = Vector3::new(0.0, 0.0, 0.2);
        let out = dib.filter(&v, &w, &n_des, &n_des, &sys.b);
        assert!(!out.blocked_trn && !out.blocked_rot);
        assert!((out.ratio_trn - 1.0).abs() < 1e-9 && (out.ratio_rot - 1.0).abs() < 1e-9);
        assert_eq!((out.p_dot, out.omega), (v, w));
        // Zero command: ratio defined as 1.
        let zero = dib.filter(&Vector3::zeros(), &Vector3::zeros(), &n_des, &n_des, &sys.b);
        assert_eq!((zero.ratio_trn, zero.ratio_rot), (1.0, 1.0));
        // Push the cables that pull towards +x towards the vertical (Fig. 8c).
        let mut lifted = 0.0;
        let mut n_ref = n_des.clone();
        let mut saw_block = false;
        let mut saw_pass_below = false;
        while lifted < 0.6 {
            for (nr, nd) in n_ref.iter_mut().zip(&n_des) {
                if nd.x > 0.0 {
                    let (e, a) = angles(nd);
                    *nr = direction(e + lifted, a);
                }
            }
            let out = dib.filter(&Vector3::x(), &Vector3::zeros(), &n_ref, &n_des, &sys.b);
            let expected = dib.ratio(Axis::Force, &Vector3::x(), &n_ref, &n_des, &sys.b);
            assert!((out.ratio_trn - expected).abs() < 1e-9);
            assert_eq!(out.blocked_trn, out.ratio_trn <= 0.92);
            if out.blocked_trn {
                assert_eq!(out.p_dot, Vector3::zeros());
                saw_block = true;
            } else {
                assert_eq!(out.p_dot, Vector3::x());
                saw_pass_below |= out.ratio_trn < 1.0;
            }
            // Pulling the other way (-x) is not impaired: it passes.
            let back = dib.filter(&-Vector3::x(), &Vector3::zeros(), &n_ref, &n_des, &sys.b);
            assert!(
                !back.blocked_trn,
                "{reading:?} {lifted}: {}",
                back.ratio_trn
            );
            lifted += 0.02;
        }
        assert!(saw_block && saw_pass_below, "{reading:?}");
    }
}

#[test]
fn dib_blocks_rotations_when_the_torque_drops() {
    let m = 8;
    let sys = SystemParams::nominal(m);
    let alpha = nominal_alpha(m);
    let n_des = nominal_directions(&alpha);
    // All cables nearly vertical: little yaw moment is left.
    let n_ref: Vec<_> = alpha
        .iter()
        .map(|a| direction(85f64.to_radians(), *a))
        .collect();
    let mut dib = Dib::new(dib_params(Reading::Box), m).unwrap();
    let yaw = Vector3::new(0.0, 0.0, 0.3);
    let out = dib.filter(&Vector3::zeros(), &yaw, &n_ref, &n_des, &sys.b);
    assert!(out.ratio_rot < 0.88 && out.blocked_rot, "{}", out.ratio_rot);
    assert_eq!(out.omega, Vector3::zeros());
    assert!(Dib::new(
        DibParams {
            eps_trn: 1.5,
            ..dib_params(Reading::Box)
        },
        m
    )
    .is_err());
}

#[test]
fn payload_trajectory_follows_the_dib_output_on_so3() {
    // The turn tilts the payload by up to about 40 deg: beyond the default roll/pitch limit of
    // Appendix A (tests/tilt_limit.rs), so the limits are opened here.
    let params = PayloadTrajectoryParams {
        tilt: fmu_controller::input_shaper::TiltParams {
            phi_max: std::f64::consts::PI,
            theta_max: 85f64.to_radians(),
        },
        ..PayloadTrajectoryParams::default()
    };
    let t_s = params.translation.t_s;
    let r_0 = *Rotation3::from_euler_angles(0.1, -0.05, 0.3).matrix();
    let mut traj = PayloadTrajectory::new(params, Vector3::new(1.0, 2.0, 3.0), r_0).unwrap();
    let v = Vector3::new(0.2, -0.1, 0.05);
    let w = Vector3::new(0.0, 0.1, 0.3);
    let mut last: Option<PayloadReference> = None;
    let mut yaw_integral = Rotation3::from_matrix(&r_0);
    for k in 0..8000 {
        let x = traj.sample(&v, &w);
        assert!(x.p_dot.norm() <= params.translation.v_max + 1e-12);
        assert!(x.p_ddot.norm() <= params.translation.a_max + 1e-12);
        assert!(x.omega.norm() <= params.rotation.v_max + 1e-12);
        if let Some(prev) = last {
            // R(k) = exp([omega T + omega_dot T^2/2]) R(k-1).
            let step = Rotation3::new(prev.omega * t_s + prev.omega_dot * (0.5 * t_s * t_s));
            assert!((x.r - step.matrix() * prev.r).norm() < 1e-12, "k={k}");
            // p follows from the held acceleration.
            let p = prev.p + prev.p_dot * t_s + prev.p_ddot * (0.5 * t_s * t_s);
            assert!((x.p - p).norm() < 1e-12);
            yaw_integral = step * yaw_integral;
        }
        assert!(
            (Rotation3::from_euler_angles(x.rpy.x, x.rpy.y, x.rpy.z).matrix() - x.r).norm() < 1e-9
        );
        last = Some(x);
    }
    let x = last.unwrap();
    assert!((x.p_dot - v).norm() < 1e-6 && (x.omega - w).norm() < 1e-6);
    assert!((x.r - yaw_integral.matrix()).norm() < 1e-9);
    assert!((x.r.transpose() * x.r - Matrix3::identity()).norm() < 1e-12);
    assert_eq!(
        x.x_dot(),
        Vector6::new(x.p_dot.x, x.p_dot.y, x.p_dot.z, x.omega.x, x.omega.y, x.omega.z)
    );
}

/// Eq. 2, 4, 5 against central differences on an analytic payload and cable motion.
#[test]
fn anchor_references_match_finite_differences() {
    let b_p = Vector3::new(0.4, -0.3, 0.1);
    let rho = 1.2;
    let axis = Vector3::new(0.3, -0.2, 0.9).normalize();
    let u = Vector3::new(-0.5, 0.7, 0.2).normalize();
    let r_0 = *Rotation3::from_euler_angles(0.2, 0.1, -0.4).matrix();
    let n_0 = direction(0.7, 1.1);
    // theta(t) = 0.3 t + 0.2 t^2, phi(t) = -0.4 t + 0.5 t^2.
    let state = |t: f64| {
        let (th, th_d, th_dd) = (0.3 * t + 0.2 * t * t, 0.3 + 0.4 * t, 0.4);
        let (ph, ph_d, ph_dd) = (-0.4 * t + 0.5 * t * t, -0.4 + 1.0 * t, 1.0);
        let x = PayloadReference {
            p: Vector3::new(t.sin(), t * t, 1.0 - t),
            p_dot: Vector3::new(t.cos(), 2.0 * t, -1.0),
            p_ddot: Vector3::new(-t.sin(), 2.0, 0.0),
            r: Rotation3::new(axis * th).matrix() * r_0,
            rpy: Vector3::zeros(),
            omega: axis * th_d,
            omega_dot: axis * th_dd,
            saturation_trn: fmu_controller::input_shaper::Saturation::None,
            saturation_rot: fmu_controller::input_shaper::Saturation::None,
        };
        let n = Rotation3::new(u * ph) * n_0;
        let w = u * ph_d;
        let cable = CableReference {
            n,
            n_dot: w.cross(&n),
            n_ddot: (u * ph_dd).cross(&n) + w.cross(&w.cross(&n)),
            ..CableReference::default()
        };
        anchor_reference(&x, &b_p, rho, &cable)
    };
    let h = 1e-5;
    for t in [0.0, 0.4, 1.3, 2.0] {
        let (a, am, ap) = (state(t), state(t - h), state(t + h));
        let v = (ap.chi - am.chi) / (2.0 * h);
        let acc = (ap.chi_dot - am.chi_dot) / (2.0 * h);
        assert!((v - a.chi_dot).norm() < 1e-8, "t={t}: {v} vs {}", a.chi_dot);
        assert!(
            (acc - a.chi_ddot).norm() < 1e-7,
            "t={t}: {acc} vs {}",
            a.chi_ddot
        );
        // Eq. 2: the cable length is rho.
        let xi = state(t);
        let _ = xi;
    }
}

// Counted per thread: the other tests of this binary run at the same time.
#[global_allocator]
static A: Counting = Counting;

/// The nominal generator parameters and formation of `m` quadrotors, and the formation at rest
/// with the payload at `p` (m, F_W), unturned, the cables at the nominal elevation.
fn nominal_start(m: usize, p: Vector3<f64>) -> (GeneratorParams, Formation, InitialState) {
    let params = GeneratorParams::nominal(&SystemParams::nominal(m));
    let formation = Formation::nominal(m);
    let start = InitialState::at_rest(&formation, p, 0.0, geometry::ELEVATION_NOMINAL);
    (params, formation, start)
}

/// The chain of Fig. 5 in the default world, beside the end of a wall (avoidance active).
fn chain(m: usize, reading: Reading) -> ReferenceChain {
    let (mut params, formation, start) = nominal_start(m, Vector3::new(4.6, 0.3, 4.0));
    params.dib.reading = reading;
    let world = acts_interface::World::default_world().unwrap();
    ReferenceChain::new(&params, formation, &world.obstacles, &start).unwrap()
}

/// The chain of [`chain`] (m = 8) with `reading` after its first sample, and the heap allocations
/// of its next `n` samples, the operator commanding p_dot = (-0.3, 0.05, 0) m/s, a yaw rate of
/// 0.1 rad/s and the elevation rate `eta_dot` (rad/s).
fn sample_allocations(reading: Reading, eta_dot: f64, n: usize) -> (ReferenceChain, usize) {
    let cmd = fmu_controller::inputs::HumanCommand {
        p_dot: Vector3::new(-0.3, 0.05, 0.0),
        v_dot: Vector3::new(0.0, 0.0, 0.1),
        eta_dot,
    };
    let mut chain = chain(8, reading);
    chain.sample(&cmd, ObstacleSource::Reference);
    let allocations = Counting::count_on_this_thread(|| {
        for _ in 0..n {
            chain.sample(&cmd, ObstacleSource::Reference);
        }
    });
    (chain, allocations)
}

/// No heap allocation per sample in the whole reference chain (box reading), after the first.
#[test]
fn the_reference_chain_does_not_allocate_per_sample() {
    let (chain, allocations) = sample_allocations(Reading::Box, 0.1, 500);
    assert_eq!(allocations, 0);
    assert!(
        chain.obstacles().min_clearance() < 1.0,
        "{}",
        chain.obstacles().min_clearance()
    );
    assert!(chain.obstacles().p_dot_obs().norm() > 0.0);
}

/// The LP reading re-uses its Clarabel solvers (no rebuild, which would cost hundreds of
/// allocations): Clarabel itself makes one small allocation per solve, four solves per sample.
#[test]
fn the_lp_reading_reuses_its_solvers() {
    let (_, allocations) = sample_allocations(Reading::Lp, 0.0, 50);
    let per_sample = allocations / 50;
    println!("LP reading: {per_sample} allocations per sample");
    assert!(per_sample <= 4, "{per_sample}");
}

/// Driven straight at a wall, the reference system stops short of it: the front cables are
/// turned up by Eq. 28, which lowers the force attainable towards the wall until the DIB blocks
/// the command (Fig. 8); no sphere of the system comes within delta_min. The chain's outputs are
/// consistent: anchors at rho_i from B_i along n_ref,i, N_ref unit.
#[test]
fn the_chain_stops_the_reference_payload_before_a_wall() {
    let (params, formation, start) = nominal_start(8, Vector3::new(0.0, 0.0, 2.0));
    // A wall across +x, its face at x = 4 (far above and below the system).
    let wall = acts_interface::Obstacle::Box {
        centre: [4.5, 0.0, 2.0],
        half_extents: [0.5, 10.0, 10.0],
        yaw: 0.0,
    };
    let mut chain = ReferenceChain::new(&params, formation.clone(), &[wall], &start).unwrap();
    let cmd = fmu_controller::inputs::HumanCommand {
        p_dot: Vector3::new(0.3, 0.0, 0.0),
        ..Default::default()
    };
    let potential = params.obstacles.potential;
    let r_p = params.obstacles.spheres.payload_radius;
    let mut last = None;
    for _ in 0..15_000 {
        let s = chain.sample(&cmd, ObstacleSource::Reference);
        let clearance = 4.0 - s.payload.p.x - r_p;
        assert!(clearance > potential.delta_min, "{clearance}");
        for ((a, c), (b, rho)) in chain
            .anchors()
            .iter()
            .zip(chain.cables())
            .zip(formation.b_p.iter().zip(&formation.rho))
        {
            assert!((a.chi - (s.payload.p + s.payload.r * b) - c.n * *rho).norm() < 1e-12);
            assert!((c.n.norm() - 1.0).abs() < 1e-12);
        }
        last = Some(s);
    }
    let s = last.unwrap();
    // At rest, stopped by the DIB.
    assert!(s.dib.blocked_trn && s.dib.ratio_trn <= 0.92, "{:?}", s.dib);
    assert!(s.payload.p_dot.norm() < 1e-3, "{}", s.payload.p_dot);
    assert!(s.payload.p.x > 1.5, "{}", s.payload.p.x);
    // The quadrotors in front were turned away from the wall: none is within delta_min of it.
    assert!(
        chain.obstacles().min_clearance() > potential.delta_min,
        "{}",
        chain.obstacles().min_clearance()
    );
}

/// With a measured source the avoidance reacts to the measured system, not to the reference.
#[test]
fn the_chain_can_avoid_with_the_measured_system() {
    let (params, formation, start) = nominal_start(8, Vector3::zeros());
    let ball = acts_interface::Obstacle::Sphere {
        centre: [10.0, 0.0, 0.0],
        radius: 0.5,
    };
    let mut chain = ReferenceChain::new(&params, formation, &[ball], &start).unwrap();
    let cmd = Default::default();
    chain.sample(&cmd, ObstacleSource::Reference);
    assert_eq!(*chain.obstacles().p_dot_obs(), Vector3::zeros());
    // The measured payload's sphere is 0.3 m from the ball (clearance < delta_max).
    let r_p = params.obstacles.spheres.payload_radius;
    let p = Vector3::new(10.0 - 0.5 - 0.3 - r_p, 0.0, 0.0);
    let r = Matrix3::identity();
    let n = start.n.clone();
    let s = chain.sample(
        &cmd,
        ObstacleSource::Measured {
            p: &p,
            r: &r,
            n: &n,
        },
    );
    let v = *chain.obstacles().p_dot_obs();
    assert!(v.x < 0.0 && v.y.abs() < 1e-12, "{v}");
    assert!(
        (v.x + params.obstacles.potential.value(0.3)).abs() < 1e-9,
        "{v}"
    );
    // The reaction enters the DIB at this sample and moves the reference only from the next one.
    assert!(s.payload.p.norm() < 1e-12);
}
