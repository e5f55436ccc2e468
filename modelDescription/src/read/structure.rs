//! `<ModelStructure>`: the `<Unknown>`s of `<Outputs>`, `<Derivatives>` and `<InitialUnknowns>`.

use super::dom::Element;
use super::{list, values, ReadError};
use crate::{ModelStructure, Unknown};

pub(super) fn model_structure(el: &Element<'_>) -> Result<ModelStructure, ReadError> {
    Ok(ModelStructure {
        outputs: list(el, "Outputs", "Unknown", unknown)?,
        derivatives: list(el, "Derivatives", "Unknown", unknown)?,
        initial_unknowns: list(el, "InitialUnknowns", "Unknown", unknown)?,
    })
}

/// `<Unknown index dependencies dependenciesKind>`; an absent list is `None` (depends on all),
/// an empty one `Some(vec![])` (depends on none). Indices are 1-based, checked by the validator.
fn unknown(el: &Element<'_>) -> Result<Unknown, ReadError> {
    Ok(Unknown {
        index: el.req("index", values::unsigned)?,
        dependencies: el.opt("dependencies", values::unsigned_list)?,
        dependencies_kind: el.opt("dependenciesKind", values::dependency_kind_list)?,
    })
}
