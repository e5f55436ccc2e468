//! fmi2SetReal's fast path. Masters set every input of an FMU every step (the shared controller
//! takes 117 Reals a step in the closed loop), and the full check of each value (look up its
//! variable, match causality, variability and initial against the state, compare its bounds)
//! cost as much as a fifth of the controller's step. Here the answer for each value reference is
//! worked out once, at instantiation, into a dense table of small rules; a set whose every value
//! its rule accepts skips the full check. A value the rule refuses goes to the full check, which
//! refuses it too and words the error: the fast path never accepts what the full check refuses
//! (tested value by value in every state, `tests::fast_path_agrees_with_the_full_check`).

use model_description::{Causality, Variability};

use crate::instance::check_settable;
use crate::state::Mode;
use crate::variable::{Access, Variable};

/// What setting a variable leaves pending for the model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Effect {
    None,
    /// A tunable parameter: `Model::retune` before the next step.
    Retune,
    /// A fixed parameter: `Model::rebuild` before the next step.
    Rebuild,
}

/// One settable Real: the states it may be set in and its bounds.
#[derive(Clone, Copy, Debug)]
struct RealRule {
    /// In Instantiated and InitializationMode (it has a start value).
    before_init: bool,
    /// After initialization (an input or a tunable parameter).
    after_init: bool,
    min: f64,
    max: f64,
    effect: Effect,
}

/// By value reference: the rule of a settable Real, `None` for anything else.
pub(crate) struct RealRules(Vec<Option<RealRule>>);

impl RealRules {
    /// The rules of `vars`, indexed by value reference, as `Instance::check_settable` and
    /// fmi2SetReal's value check judge them.
    pub(crate) fn new<M: 'static>(vars: &[Variable<M>]) -> Self {
        RealRules(vars.iter().map(rule).collect())
    }

    /// The effect of setting `x` into `vr` (`initialized`: after fmi2ExitInitializationMode), or
    /// `None` when the full check must judge it.
    #[inline]
    pub(crate) fn accepts(&self, vr: u32, x: f64, initialized: bool) -> Option<Effect> {
        let rule = self.0.get(usize::try_from(vr).ok()?)?.as_ref()?;
        let when = if initialized {
            rule.after_init
        } else {
            rule.before_init
        };
        // NaN fails both comparisons; infinities fail the finite test.
        (when && x.is_finite() && x >= rule.min && x <= rule.max).then_some(rule.effect)
    }
}

/// The rule of `v`, its states taken from the full check itself (`check_settable`) so that the
/// two cannot disagree on when a variable may be set.
fn rule<M: 'static>(v: &Variable<M>) -> Option<RealRule> {
    let Access::Real { set: Some(_), .. } = &v.access else {
        return None;
    };
    let settable_in = |mode| check_settable("fmi2SetReal", 0, v, mode).is_ok();
    let (before_init, after_init) = (
        settable_in(Mode::Instantiated),
        settable_in(Mode::StepComplete),
    );
    if !(before_init || after_init) {
        return None;
    }
    let effect = match (v.causality, v.variability) {
        (Causality::Parameter, Variability::Tunable) => Effect::Retune,
        (Causality::Parameter, _) => Effect::Rebuild,
        _ => Effect::None,
    };
    Some(RealRule {
        before_init,
        after_init,
        min: v.min.unwrap_or(f64::NEG_INFINITY),
        max: v.max.unwrap_or(f64::INFINITY),
        effect,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use crate::instance::check_real_value;
    use model_description::Initial;

    /// Every causality, variability and initial, with and without a setter and bounds, and an
    /// Integer.
    fn variables() -> Vec<Variable<()>> {
        use Causality as C;
        use Variability as V;
        let mut vars = Vec::new();
        for c in [
            C::Parameter,
            C::CalculatedParameter,
            C::Input,
            C::Output,
            C::Local,
            C::Independent,
        ] {
            for var in [
                V::Constant,
                V::Fixed,
                V::Tunable,
                V::Discrete,
                V::Continuous,
            ] {
                for initial in [
                    None,
                    Some(Initial::Exact),
                    Some(Initial::Approx),
                    Some(Initial::Calculated),
                ] {
                    for (settable, bounds) in [(true, false), (true, true), (false, false)] {
                        let mut v = Variable::real(format!("v{}", vars.len()), |_: &()| 0.0);
                        if settable {
                            v = v.set_real(|_, _| {});
                        }
                        (v.causality, v.variability, v.initial) = (c, var, initial);
                        if bounds {
                            (v.min, v.max) = (Some(-1.0), Some(2.0));
                        }
                        vars.push(v);
                    }
                }
            }
        }
        let integer = Variable {
            access: Access::Integer {
                get: Box::new(|_| 0),
                set: Some(Box::new(|_, _| {})),
            },
            ..Variable::real("i", |_: &()| 0.0)
        };
        vars.push(integer);
        vars
    }

    #[test]
    fn fast_path_agrees_with_the_full_check() {
        let vars = variables();
        let rules = RealRules::new(&vars);
        let modes = [
            Mode::Instantiated,
            Mode::InitializationMode,
            Mode::StepComplete,
            Mode::StepFailed,
        ];
        let values = [
            0.0,
            -1.0,
            2.0,
            -1.5,
            2.5,
            1e300,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        let mut accepted = 0;
        for (i, v) in vars.iter().enumerate() {
            let vr = u32::try_from(i).unwrap();
            for mode in modes {
                let initialized = !matches!(mode, Mode::Instantiated | Mode::InitializationMode);
                for x in values {
                    let full = check_settable("fmi2SetReal", vr, v, mode)
                        .and_then(|()| check_real_value(v, vr, x));
                    let fast = rules.accepts(vr, x, initialized);
                    assert_eq!(
                        fast.is_some(),
                        full.is_ok(),
                        "{} {:?} {:?} {mode:?} {x}",
                        v.name,
                        v.causality,
                        v.variability
                    );
                    accepted += usize::from(fast.is_some());
                    let effect = match (v.causality, v.variability) {
                        (Causality::Parameter, Variability::Tunable) => Effect::Retune,
                        (Causality::Parameter, _) => Effect::Rebuild,
                        _ => Effect::None,
                    };
                    assert!(fast.is_none_or(|e| e == effect));
                }
            }
        }
        assert!(
            accepted > 100,
            "the fast path takes the common sets: {accepted}"
        );
        assert_eq!(rules.accepts(u32::MAX, 0.0, true), None);
    }
}
