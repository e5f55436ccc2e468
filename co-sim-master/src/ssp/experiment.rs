//! What the system's experiment is and which units it declares: `ssd:DefaultExperiment` (start, stop;
//! the step from libcosim's `osp:FixedStepAlgorithm baseStepSize`, else OMSimulator's
//! `oms:FixedStepMaster stepSize` on the system), each component's `osp:StepSizeHint` as a multiple
//! of that step, and `ssd:Units`.

use super::dom::Element;
use super::Reader;
use crate::system::{Experiment, System};

impl Reader {
    /// `<ssd:Units>`: `ssc:Unit` with `ssc:BaseUnit`, the same shape as FMI's UnitDefinitions.
    pub(super) fn units(&mut self, root: &Element) -> Vec<model_description::Unit> {
        let mut out = Vec::new();
        for u in root
            .child("Units")
            .into_iter()
            .flat_map(|u| u.children_named("Unit"))
        {
            let Some(name) = u.attr("name") else {
                self.problem(u, "<ssc:Unit> without name".into());
                continue;
            };
            let base_unit = u.child("BaseUnit").map(|b| {
                let mut exp = |a: &str| match b.attr(a).map(|v| v.trim().parse::<i32>()) {
                    Some(Ok(e)) => Some(e),
                    Some(Err(_)) => {
                        self.problem(b, format!("{a}: not an integer exponent"));
                        None
                    }
                    None => None,
                };
                let (kg, m, s, a, k, mol, cd, rad) = (
                    exp("kg"),
                    exp("m"),
                    exp("s"),
                    exp("A"),
                    exp("K"),
                    exp("mol"),
                    exp("cd"),
                    exp("rad"),
                );
                model_description::BaseUnit {
                    kg,
                    m,
                    s,
                    a,
                    k,
                    mol,
                    cd,
                    rad,
                    factor: self.num(b, "factor"),
                    offset: self.num(b, "offset"),
                }
            });
            out.push(model_description::Unit {
                name: name.to_owned(),
                base_unit,
                display_units: Vec::new(),
            });
        }
        out
    }

    pub(super) fn experiment(&mut self, root: &Element, sys: &Element) -> Experiment {
        let mut ex = Experiment::default();
        if let Some(de) = root.child("DefaultExperiment") {
            ex.start_time = self.num(de, "startTime");
            ex.stop_time = self.num(de, "stopTime");
            for a in de.annotations("com.opensimulationplatform") {
                if let Some(f) = a.find("FixedStepAlgorithm") {
                    ex.step_size = self
                        .num(f, "baseStepSize")
                        .or_else(|| self.num(f, "stepSize"));
                }
            }
        }
        if ex.step_size.is_none() {
            for a in sys.annotations("org.openmodelica") {
                if let Some(f) = a.find("FixedStepMaster") {
                    ex.step_size = self.num(f, "stepSize");
                }
            }
        }
        ex
    }

    /// Notes a component's osp:StepSizeHint (applied once the base step is known).
    pub(super) fn hint(&mut self, e: &Element, full: &str) {
        let Some(hint_el) = e
            .annotations("com.opensimulationplatform")
            .find_map(|a| a.find("StepSizeHint"))
        else {
            return;
        };
        if let Some(hint) = self.num(hint_el, "value") {
            let o = self.origin(hint_el);
            self.hints.push((full.to_owned(), hint, o));
        }
    }

    /// osp:StepSizeHint per component -> step multiple of the base step (rounded, at least 1).
    pub(super) fn step_multiples(&mut self, system: &mut System) {
        for (name, hint, origin) in std::mem::take(&mut self.hints) {
            let Some(base) = system.experiment.step_size else {
                self.problems.push((
                    origin,
                    "osp:StepSizeHint without a base step (osp:FixedStepAlgorithm baseStepSize)"
                        .into(),
                ));
                continue;
            };
            let multiple = (hint / base).round().max(1.0);
            if ((multiple * base) - hint).abs() > 1e-9 * hint.abs().max(1e-300) {
                log::warn!(
                    "{origin}: step size hint {hint} rounded to {multiple} x base step {base}"
                );
            }
            if let Some(c) = system.components.iter_mut().find(|c| c.name == name) {
                c.step_multiple = multiple as u64;
            }
        }
    }
}
