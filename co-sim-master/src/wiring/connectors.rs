//! Do the connectors an SSD declares on a component match the FMU's variables (existence,
//! causality, type, unit)?

use super::{lookup, Problem};
use crate::fmu::Fmu;
use crate::system::System;
use model_description::Causality;

/// Declared SSP connectors must exist in the FMU with a fitting causality, type and unit.
pub(super) fn check_connectors(system: &System, fmus: &[Fmu], problems: &mut Vec<Problem>) {
    for (slot, component) in system.components.iter().enumerate() {
        for c in &component.connectors {
            let mut bad = |message: String| {
                problems.push(Problem {
                    origin: c.origin.clone(),
                    message,
                })
            };
            let v = match lookup(system, fmus, slot, &c.name) {
                Ok(v) => v,
                Err(e) => {
                    bad(format!("connector: {e}"));
                    continue;
                }
            };
            let expected = match c.kind.as_str() {
                "input" => Some(Causality::Input),
                "output" => Some(Causality::Output),
                "parameter" => Some(Causality::Parameter),
                "calculatedParameter" => Some(Causality::CalculatedParameter),
                _ => None,
            };
            if expected.is_some_and(|k| k != v.causality) {
                bad(format!(
                    "connector {} has kind {:?} but the FMU says causality {:?}",
                    v.qualified, c.kind, v.causality
                ));
            }
            if let Some(t) = &c.type_name {
                if format!("{:?}", v.base) != *t {
                    bad(format!(
                        "connector {} has type {t} but the FMU variable is {:?}",
                        v.qualified, v.base
                    ));
                }
            }
            if let (Some(cu), Some(vu)) = (&c.unit, &v.unit) {
                if cu != vu {
                    bad(format!(
                        "connector {} has unit {cu:?} but the FMU variable has {vu:?}",
                        v.qualified
                    ));
                }
            }
        }
    }
}
