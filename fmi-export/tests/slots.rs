//! Slotted Real outputs (`Table::output_slot`): fmi2GetReal reads them from `Model::real_outputs`
//! without calling their getters, and gives what the getters give, in any order of value
//! references, mixed with ordinary outputs, before and after steps; a slot past the model's slice
//! reads as NaN both ways.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use fmi_export::harness::Harness;
use fmi_export::table::{Table, NO_INPUTS};
use fmi_export::{place, Access, Context, Model, ModelInfo, StepOutcome, Variable};

/// x' = u; outputs x, 2x (slots 0, 1), x + 1 (a getter), and slot 2, past the slice.
struct Slots {
    u: f64,
    x: f64,
    reals: [f64; 2],
}

impl Model for Slots {
    fn info() -> ModelInfo {
        fmi_export::model_info!("Slots", "test model", 0.1)
    }

    fn variables() -> Vec<Variable<Self>> {
        let mut t = Table::<Self>::new();
        t.input("u", "1", "input", place!(m.u));
        t.output_slot("x", "1", "state", NO_INPUTS, 0);
        t.output("x_plus_1", "1", "a getter", NO_INPUTS, |m: &Self| m.x + 1.0);
        t.output_slot("two_x", "1", "twice the state", NO_INPUTS, 1);
        t.output_slot("missing", "1", "past the slice", NO_INPUTS, 2);
        t.into_vec()
    }

    fn new(_ctx: &Context) -> Result<Self, String> {
        Ok(Slots {
            u: 0.0,
            x: 0.5,
            reals: [0.5, 1.0],
        })
    }

    fn real_outputs(&self) -> &[f64] {
        &self.reals
    }

    fn do_step(&mut self, _ctx: &Context, _t: f64, h: f64) -> Result<StepOutcome, String> {
        self.x += self.u * h;
        self.reals = [self.x, 2.0 * self.x];
        Ok(StepOutcome::Completed)
    }
}

/// Every output through fmi2GetReal, in `order`, and through its getter on `model`.
fn both_ways(h: &mut Harness<Slots>, order: &[&str], model: &Slots) -> (Vec<f64>, Vec<f64>) {
    let vrs = h.value_references(order).unwrap();
    let mut got = vec![0.0; vrs.len()];
    h.get_reals(&vrs, &mut got).unwrap();
    let vars = Slots::variables();
    let getter = |name: &str| match &vars.iter().find(|v| v.name == name).unwrap().access {
        Access::Real { get, .. } => get(model),
        _ => panic!("{name} is not a Real"),
    };
    (got, order.iter().map(|n| getter(n)).collect())
}

fn same(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

#[test]
fn slotted_outputs_read_as_their_getters() {
    let ctx_log = |_: fmi_export::LogLevel, _: &str| {};
    let ctx = Context::new("slots", None, &ctx_log);
    let mut model = Slots::new(&ctx).unwrap();
    let mut h = Harness::<Slots>::instantiate("slots", None).unwrap();
    h.initialize(0.0, None).unwrap();
    let order = ["two_x", "x_plus_1", "missing", "x", "two_x"];
    let (got, want) = both_ways(&mut h, &order, &model);
    assert!(same(&got, &want), "{got:?} != {want:?}");
    assert_eq!(&got[..2], &[1.0, 1.5]);
    assert!(got[2].is_nan());

    let u = h.value_references(&["u"]).unwrap();
    for k in 0..3 {
        h.set_reals(&u, &[2.0]).unwrap();
        h.do_step(f64::from(k) * 0.1, 0.1).unwrap();
        model.u = 2.0;
        model.do_step(&ctx, f64::from(k) * 0.1, 0.1).unwrap();
    }
    let (got, want) = both_ways(&mut h, &order, &model);
    assert!(same(&got, &want), "{got:?} != {want:?}");
    assert!((got[3] - 1.1).abs() < 1e-12, "x = {}", got[3]);
    assert!((got[0] - 2.2).abs() < 1e-12, "2x = {}", got[0]);
}
