//! Alias sets: variables that share a value reference within one value space.
//!
//! fmpy does not check FMI 2.0 value references at all (only FMI 3.0 ones); aliases are legal. FMIL
//! builds alias sets and removes, with an error, every alias that brings a second `start` value.

use std::collections::HashMap;

use super::{Problem, Rule};
use crate::{BaseType, ModelDescription};

/// The `fmi2Get/Set*` family that serves a base type: Enumeration values go through the Integer calls,
/// so the two share one value-reference space.
fn value_space(ty: BaseType) -> BaseType {
    match ty {
        BaseType::Enumeration => BaseType::Integer,
        other => other,
    }
}

pub(super) fn check(md: &ModelDescription, out: &mut Vec<Problem>) {
    // (space, vr) -> name of the first variable of the set that has a start value.
    let mut with_start: HashMap<(BaseType, u32), &str> = HashMap::new();
    for v in md.model_variables.iter().filter(|v| v.kind.has_start()) {
        let key = (value_space(v.kind.base_type()), v.value_reference);
        match with_start.get(&key) {
            Some(first) => out.push(Problem::new(
                Rule::AliasStart,
                Some(&v.name),
                format!(
                    "shares value reference {} with \"{first}\"; only one variable of an alias set may \
                     have a start value",
                    v.value_reference
                ),
            )),
            None => {
                with_start.insert(key, &v.name);
            }
        }
    }
}
