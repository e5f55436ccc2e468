//! `HapticDevice.fmu` (Eq. 45-46, Section 5) driven through the export layer's FMI functions
//! (`fmi_export::harness`): terminal velocity f/D and the position lag B/D, the workspace wall,
//! the peak-force clamp, the two modes of Eq. 46, the buttons, energy loss by damping, refused
//! parameters, bit-exact save/restore, and no allocation per step.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_test_support::alloc::Counting;
use fmi_export::harness::{Harness, Step};
use fmu_controller::haptic_device::HapticDeviceFmu;

// Counted per thread: the other tests of this binary run at the same time.
#[global_allocator]
static A: Counting = Counting;

const B: f64 = 0.045;
const D: f64 = 2.0;
const H: f64 = 0.01;

type Hd = Harness<HapticDeviceFmu>;

fn instance() -> Hd {
    Harness::instantiate("hd", None).unwrap()
}

fn device() -> Hd {
    let mut hd = instance();
    hd.initialize(0.0, None).unwrap();
    hd
}

/// `n` steps of `H` from `t`; returns the time reached.
fn run(hd: &mut Hd, t: f64, n: usize) -> f64 {
    let mut t = t;
    for _ in 0..n {
        assert!(matches!(hd.do_step(t, H).unwrap(), Step::Completed));
        t += H;
    }
    t
}

fn real(hd: &mut Hd, name: &str) -> f64 {
    hd.real(name).unwrap()
}

#[test]
fn a_constant_hand_force_reaches_f_over_d_and_the_position_lags_by_b_over_d() {
    let mut hd = device();
    let (f_x, f_y) = (0.1, -0.05);
    hd.set_real("hand.f[1]", f_x).unwrap();
    hd.set_real("hand.f[2]", f_y).unwrap();
    let t = run(&mut hd, 0.0, 100);
    for (k, f) in [(1, f_x), (2, f_y)] {
        let v_t = f / D;
        let v = real(&mut hd, &format!("haptic.q_dot[{k}]"));
        assert!(
            (v - v_t).abs() < 1e-12 * v_t.abs(),
            "axis {k}: {v} vs {v_t}"
        );
        // The semi-implicit scheme keeps the continuous lag B/D exactly (up to r^n, here e^-43).
        let q = real(&mut hd, &format!("q[{k}]"));
        let q_expected = v_t * (t - B / D);
        assert!(
            (q - q_expected).abs() < 1e-9,
            "axis {k}: q = {q} vs {q_expected}"
        );
    }
    assert_eq!(real(&mut hd, "q[3]"), 0.0);
    assert_eq!(real(&mut hd, "haptic.q_dot[3]"), 0.0);
    for k in 4..=6 {
        assert_eq!(
            real(&mut hd, &format!("haptic.q_dot[{k}]")),
            0.0,
            "passive wrist"
        );
    }
}

#[test]
fn a_step_longer_than_dt_max_is_sub_stepped() {
    let (mut one, mut many) = (device(), device());
    for hd in [&mut one, &mut many] {
        hd.set_real("hand.f[1]", 0.3).unwrap();
    }
    one.do_step(0.0, 0.05).unwrap();
    let mut t = 0.0;
    for _ in 0..50 {
        many.do_step(t, 0.001).unwrap();
        t += 0.001;
    }
    for name in ["q[1]", "haptic.q_dot[1]"] {
        let (a, b) = (real(&mut one, name), real(&mut many, name));
        assert!((a - b).abs() < 1e-12, "{name}: {a} vs {b}");
    }
}

#[test]
fn the_workspace_wall_stops_the_stylus() {
    let mut hd = device();
    hd.set_real("hand.f[1]", 1.0).unwrap();
    hd.set_real("hand.f[3]", -1.0).unwrap();
    let t = run(&mut hd, 0.0, 100);
    assert_eq!(real(&mut hd, "q[1]"), 0.080);
    assert_eq!(real(&mut hd, "haptic.q_dot[1]"), 0.0);
    assert_eq!(real(&mut hd, "q[3]"), -0.035);
    assert_eq!(real(&mut hd, "haptic.q_dot[3]"), 0.0);
    // Still pushed: it stays on the wall.
    let t = run(&mut hd, t, 10);
    assert_eq!(real(&mut hd, "q[1]"), 0.080);
    assert_eq!(real(&mut hd, "haptic.q_dot[1]"), 0.0);
    // Pulled back: it leaves the wall at once.
    hd.set_real("hand.f[1]", -1.0).unwrap();
    run(&mut hd, t, 1);
    assert!(real(&mut hd, "q[1]") < 0.080);
    assert!(real(&mut hd, "haptic.q_dot[1]") < 0.0);
}

#[test]
fn the_feedback_is_clamped_to_the_peak_force_and_the_clamp_says_so() {
    let mut hd = device();
    hd.set_real("haptic.tau[1]", 5.0).unwrap();
    hd.set_real("haptic.tau[2]", -5.0).unwrap();
    hd.set_real("haptic.tau[3]", 1.0).unwrap();
    assert_eq!(real(&mut hd, "tau_rendered[1]"), 3.3);
    assert_eq!(real(&mut hd, "tau_rendered[2]"), -3.3);
    assert_eq!(real(&mut hd, "tau_rendered[3]"), 1.0);
    assert!(hd.boolean("tau_clamped").unwrap());
    // The dynamics feel the clamped force: the same motion as a 3.3 N hand force.
    let mut pushed = device();
    pushed.set_real("hand.f[1]", 3.3).unwrap();
    run(&mut hd, 0.0, 2);
    run(&mut pushed, 0.0, 2);
    assert_eq!(
        real(&mut hd, "haptic.q_dot[1]").to_bits(),
        real(&mut pushed, "haptic.q_dot[1]").to_bits()
    );
    for k in 1..=3 {
        hd.set_real(&format!("haptic.tau[{k}]"), -3.3).unwrap();
    }
    assert!(
        !hd.boolean("tau_clamped").unwrap(),
        "at the peak is not over it"
    );
    assert_eq!(real(&mut hd, "tau_rendered[1]"), -3.3);
}

#[test]
fn mode_0_commands_translation_and_mode_1_rotation() {
    let mut hd = instance();
    let q_0 = [0.02, -0.01, 0.005];
    for (k, q) in q_0.iter().enumerate() {
        hd.set_real(&format!("q_0[{}]", k + 1), *q).unwrap();
    }
    hd.initialize(0.0, None).unwrap();
    for (k, q) in q_0.iter().enumerate() {
        assert_eq!(real(&mut hd, &format!("q[{}]", k + 1)), *q);
        assert_eq!(real(&mut hd, &format!("hmn.v[{}]", k + 1)), 5.0 * q);
        assert_eq!(real(&mut hd, &format!("hmn.rpy_rate[{}]", k + 1)), 0.0);
    }
    hd.set_integer("mode", 1).unwrap();
    for (k, q) in q_0.iter().enumerate() {
        assert_eq!(real(&mut hd, &format!("hmn.v[{}]", k + 1)), 0.0);
        assert_eq!(real(&mut hd, &format!("hmn.rpy_rate[{}]", k + 1)), 2.5 * q);
    }
    // The feedback and Eq. 47's q_dot follow the mode: the rotational part in mode 1.
    hd.set_real("haptic.tau[1]", 0.5).unwrap();
    hd.set_real("haptic.tau[4]", -0.25).unwrap();
    assert_eq!(real(&mut hd, "tau_rendered[1]"), -0.25);
    hd.set_integer("mode", 0).unwrap();
    assert_eq!(real(&mut hd, "tau_rendered[1]"), 0.5);
    hd.set_real("hand.f[1]", 1.0).unwrap();
    hd.do_step(0.0, H).unwrap();
    let v = real(&mut hd, "q_dot[1]");
    assert!(v > 0.0);
    assert_eq!(
        (
            real(&mut hd, "haptic.q_dot[1]"),
            real(&mut hd, "haptic.q_dot[4]")
        ),
        (v, 0.0)
    );
    hd.set_integer("mode", 1).unwrap();
    assert_eq!(
        (
            real(&mut hd, "haptic.q_dot[1]"),
            real(&mut hd, "haptic.q_dot[4]")
        ),
        (0.0, v)
    );
    hd.set_real("lambda_rot[2]", 1.0).unwrap();
    assert_eq!(real(&mut hd, "hmn.rpy_rate[2]"), -0.01);
    // Neither mode: refused.
    let refused = hd
        .set_integer("mode", 2)
        .and_then(|()| hd.do_step(0.0, H).map(|_| ()));
    assert!(refused.is_err(), "mode 2 was accepted");
}

#[test]
fn the_buttons_give_plus_minus_eta_rate_and_both_give_zero() {
    let mut hd = device();
    let eta = |hd: &mut Hd| real(hd, "hmn.eta_rate");
    assert_eq!(eta(&mut hd), 0.0);
    hd.set_boolean("button.up", true).unwrap();
    assert_eq!(eta(&mut hd), 0.1);
    hd.set_boolean("button.down", true).unwrap();
    assert_eq!(eta(&mut hd), 0.0);
    hd.set_boolean("button.up", false).unwrap();
    assert_eq!(eta(&mut hd), -0.1);
    hd.set_real("eta_rate_button", 0.2).unwrap();
    assert_eq!(eta(&mut hd), -0.2);
}

#[test]
fn without_forces_a_moving_stylus_only_loses_kinetic_energy() {
    let mut hd = device();
    hd.set_real("hand.f[1]", 0.2).unwrap();
    hd.set_real("hand.f[2]", -0.1).unwrap();
    hd.set_real("hand.f[3]", 0.05).unwrap();
    let mut t = run(&mut hd, 0.0, 5);
    for k in 1..=3 {
        hd.set_real(&format!("hand.f[{k}]"), 0.0).unwrap();
    }
    let energy = |hd: &mut Hd| {
        (1..=3)
            .map(|k| 0.5 * B * real(hd, &format!("haptic.q_dot[{k}]")).powi(2))
            .sum::<f64>()
    };
    let mut e = energy(&mut hd);
    let e_0 = e;
    assert!(e > 1e-5, "it moves: {e} J");
    let q_before = real(&mut hd, "q[1]");
    for _ in 0..20 {
        t = run(&mut hd, t, 1);
        let e_next = energy(&mut hd);
        assert!(e_next < e, "{e_next} J after {e} J");
        e = e_next;
    }
    assert!(real(&mut hd, "q[1]") > q_before, "it coasts on");
    // Each 1 ms internal step scales every velocity by B / (B + dt D): 200 of them.
    let decay = (B / (B + 1e-3 * D)).powi(2 * 200);
    assert!(
        e <= e_0 * decay * (1.0 + 1e-9),
        "{e} J after 0.2 s, from {e_0} J"
    );
    assert!(
        e >= e_0 * decay * (1.0 - 1e-9),
        "{e} J after 0.2 s: only damping removes energy"
    );
}

#[test]
fn parameters_the_dynamics_cannot_run_with_are_refused() {
    for (name, value) in [
        ("B[1]", 0.0),
        ("q_max[2]", 0.0),
        ("dt_max", 0.0),
        ("q_0[3]", 0.04),
    ] {
        let mut hd = instance();
        let refused = hd
            .set_real(name, value)
            .and_then(|()| hd.initialize(0.0, None));
        assert!(refused.is_err(), "{name} = {value} was accepted");
    }
}

#[test]
fn a_restored_state_continues_bit_exactly() {
    let mut hd = device();
    hd.set_real("hand.f[1]", 0.3).unwrap();
    hd.set_real("haptic.tau[2]", -4.0).unwrap();
    hd.set_boolean("button.up", true).unwrap();
    let t = run(&mut hd, 0.0, 7);
    let saved = hd.get_state().unwrap();
    let bytes = hd.serialize_state(&saved).unwrap();
    let names = [
        "q[1]",
        "q[2]",
        "haptic.q_dot[1]",
        "haptic.q_dot[2]",
        "hmn.v[1]",
        "hmn.eta_rate",
    ];
    let trace = |hd: &mut Hd| -> Vec<u64> {
        let mut out = Vec::new();
        let mut t = t;
        for _ in 0..30 {
            t = run(hd, t, 1);
            out.extend(names.iter().map(|n| real(hd, n).to_bits()));
        }
        out
    };
    let first = trace(&mut hd);
    hd.set_state(&saved).unwrap();
    assert_eq!(trace(&mut hd), first, "restored in place");
    let mut other = device();
    let state = other.deserialize_state(&bytes).unwrap();
    other.set_state(&state).unwrap();
    assert_eq!(
        trace(&mut other),
        first,
        "deserialized into another instance"
    );
}

#[test]
fn a_step_allocates_nothing() {
    let mut hd = device();
    let inputs = hd
        .value_references(&["hand.f[1]", "hand.f[2]", "haptic.tau[3]"])
        .unwrap();
    let outputs = hd
        .value_references(&["q[1]", "hmn.v[1]", "hmn.eta_rate", "tau_rendered[3]"])
        .unwrap();
    let mut state = hd.get_state().unwrap();
    let mut out = [0.0; 4];
    let mut t = 0.0;
    let n = Counting::count_on_this_thread(|| {
        for i in 0..100 {
            let x = f64::from(i) * 0.01;
            hd.set_reals(&inputs, &[x, -x, 5.0 * x]).unwrap();
            hd.get_state_into(&mut state).unwrap();
            hd.do_step(t, H).unwrap();
            hd.get_reals(&outputs, &mut out).unwrap();
            t += H;
        }
    });
    assert_eq!(n, 0, "allocations in 100 steps");
    assert!(out.iter().all(|x| x.is_finite()));
}
