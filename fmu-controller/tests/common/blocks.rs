//! The block FMUs through the export layer's FMI functions: every output read, values set by name,
//! bit-identical comparisons, ModelStructure checked by perturbation, steps that allocate nothing
//! (in a test binary with the counting allocator) and saved states restored.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_test_support::alloc::Counting;
use fmi_export::harness::Harness;
use fmi_export::{Access, Causality, Model};
use nalgebra::{Vector3, Vector6};

use super::random::Rng;
use super::{restore, serialized_state, step};

pub const TRIALS: usize = 200;

/// Every Real output of the FMU, in value-reference order; Booleans as 0 or 1.
pub fn outputs<M: Model>(h: &mut Harness<M>) -> Vec<f64> {
    let (mut reals, mut booleans) = (Vec::new(), Vec::new());
    for v in M::variables()
        .into_iter()
        .filter(|v| v.causality == Causality::Output)
    {
        match v.access {
            Access::Boolean { .. } => booleans.push(v.name),
            _ => reals.push(v.name),
        }
    }
    let vrs = h.value_references(&reals).unwrap();
    let mut out = vec![f64::NAN; vrs.len()];
    h.get_reals(&vrs, &mut out).unwrap();
    for name in booleans {
        out.push(f64::from(u8::from(h.boolean(&name).unwrap())));
    }
    out
}

/// Sets every value; names ending in `reading` are Integers.
pub fn set_all<M: Model>(h: &mut Harness<M>, values: &[(String, f64)]) {
    for (name, x) in values {
        if name.ends_with("reading") {
            h.set_integer(name, *x as i32).unwrap();
        } else {
            h.set_real(name, *x).unwrap();
        }
    }
}

/// Bit-identical, with the trial that differs.
pub fn assert_bits(fmu: &[f64], library: &[f64], what: &str) {
    assert_eq!(fmu.len(), library.len(), "{what}");
    for (k, (a, b)) in fmu.iter().zip(library).enumerate() {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "{what}: output {k}: FMU {a}, library {b}"
        );
    }
}

/// Instantiated with `parameters`, initialized, then every trial's inputs set (outputs compared
/// after the set and after a doStep with them held).
pub fn compare<M: Model>(
    parameters: &[(String, f64)],
    mut trial: impl FnMut(&mut Rng) -> (Vec<(String, f64)>, Vec<f64>),
) {
    let mut h = Harness::<M>::instantiate("test", None).unwrap();
    set_all(&mut h, parameters);
    h.initialize(0.0, None).unwrap();
    let mut rng = Rng(13);
    for k in 0..TRIALS {
        let (inputs, expected) = trial(&mut rng);
        set_all(&mut h, &inputs);
        assert_bits(&outputs(&mut h), &expected, "after the set");
        step(&mut h, k as f64 * 0.002, 0.002);
        assert_bits(&outputs(&mut h), &expected, "after doStep");
    }
}

/// For random inputs, perturbing input j changes output i iff output i declares input j.
pub fn dependencies_are_exact<M: Model>(
    parameters: &[(String, f64)],
    inputs: impl Fn(&mut Rng) -> Vec<(String, f64)>,
) {
    check_dependencies::<M>(parameters, inputs, true)
}

/// Perturbing input j changes output i only if (`exact`: iff) output i declares input j.
pub fn check_dependencies<M: Model>(
    parameters: &[(String, f64)],
    inputs: impl Fn(&mut Rng) -> Vec<(String, f64)>,
    exact: bool,
) {
    let vars = M::variables();
    let mut h = Harness::<M>::instantiate("test", None).unwrap();
    set_all(&mut h, parameters);
    h.initialize(0.0, None).unwrap();
    let mut rng = Rng(5);
    let base = inputs(&mut rng);
    set_all(&mut h, &base);
    let before = outputs(&mut h);
    // In the order `outputs` reads them: Reals, then Booleans.
    let is_bool = |v: &&fmi_export::Variable<M>| matches!(v.access, Access::Boolean { .. });
    let all: Vec<_> = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let outs: Vec<_> = all
        .iter()
        .filter(|v| !is_bool(v))
        .chain(all.iter().filter(|v| is_bool(v)))
        .collect();
    for (name, x) in &base {
        h.set_real(name, x + 0.37).unwrap();
        let after = outputs(&mut h);
        h.set_real(name, *x).unwrap();
        for (o, (a, b)) in outs.iter().zip(after.iter().zip(&before)) {
            let declared = o.depends_on.as_ref().unwrap().contains(name);
            let changed = a.to_bits() != b.to_bits();
            if exact || changed {
                assert_eq!(
                    changed, declared,
                    "{} on {name}: declared {declared}",
                    o.name
                );
            }
        }
    }
    assert_bits(&outputs(&mut h), &before, "the base point again");
}

/// Setting every input, stepping and saving over a saved state allocate nothing once built.
pub fn steps_without_allocating<M: Model>(inputs: impl Fn(&mut Rng) -> Vec<(String, f64)>) {
    let mut rng = Rng(9);
    let mut h = Harness::<M>::instantiate("test", None).unwrap();
    h.initialize(0.0, None).unwrap();
    let values = inputs(&mut rng);
    let names: Vec<&str> = values.iter().map(|(n, _)| n.as_str()).collect();
    let vrs = h.value_references(&names).unwrap();
    let mut x: Vec<f64> = values.iter().map(|(_, x)| *x).collect();
    let mut out = vec![0.0; vrs.len()];
    let mut state = h.get_state().unwrap();
    let allocations = Counting::count_on_this_thread(|| {
        for k in 0..200 {
            x.iter_mut().for_each(|v| *v += 1e-3);
            h.set_reals(&vrs, &x).unwrap();
            step(&mut h, k as f64 * 0.002, 0.002);
            h.get_reals(&vrs, &mut out).unwrap();
            h.get_state_into(&mut state).unwrap();
        }
    });
    assert_eq!(allocations, 0);
    h.free_state(state).unwrap();
}

/// Outputs after a restore are those saved, in this instance and in a fresh one.
pub fn state_restores<M: Model>(inputs: impl Fn(&mut Rng) -> Vec<(String, f64)>) {
    let mut rng = Rng(7);
    let mut h = Harness::<M>::instantiate("test", None).unwrap();
    h.initialize(0.0, None).unwrap();
    set_all(&mut h, &inputs(&mut rng));
    step(&mut h, 0.0, 0.01);
    let (saved, expected) = (serialized_state(&mut h), outputs(&mut h));
    set_all(&mut h, &inputs(&mut rng));
    step(&mut h, 0.01, 0.01);
    assert_ne!(outputs(&mut h), expected);
    restore(&mut h, &saved).unwrap();
    assert_bits(&outputs(&mut h), &expected, "restored");
    let mut fresh = Harness::<M>::instantiate("test", None).unwrap();
    restore(&mut fresh, &saved).unwrap();
    assert_bits(
        &outputs(&mut fresh),
        &expected,
        "restored in a fresh instance",
    );
}

pub fn named(pattern: &str, v: &[f64]) -> Vec<(String, f64)> {
    v.iter()
        .enumerate()
        .map(|(k, x)| (pattern.replace('#', &(k + 1).to_string()), *x))
        .collect()
}

pub fn vec6(rng: &mut Rng, s: f64) -> Vector6<f64> {
    Vector6::from_fn(|_, _| rng.uniform(-s, s))
}

pub fn vec3(rng: &mut Rng, s: f64) -> Vector3<f64> {
    Vector3::from_fn(|_, _| rng.uniform(-s, s))
}

/// A random, not normalised quaternion (the blocks normalise, as SharedController does).
pub fn quaternion(rng: &mut Rng) -> [f64; 4] {
    [
        rng.uniform(0.5, 1.5),
        rng.uniform(-0.4, 0.4),
        rng.uniform(-0.4, 0.4),
        rng.uniform(-1.0, 1.0),
    ]
}
