//! What an SSP transformation on a connection asks for: a linear map of Reals, or a table of
//! Boolean, Integer or Enumeration values ([`ValueMap`], applied every step).

use super::VarRef;
use crate::fmu::Fmu;
use crate::system::Transformation;
use model_description::{BaseType, VariableKind};

/// The linear part and the map of a connection (factor, offset, map).
pub(super) type Conversion = (f64, f64, Option<ValueMap>);

/// A mapping transformation at run time (SSP 1.0 Boolean-, Integer- and
/// EnumerationMappingTransformation, enumeration item names already turned into values): (source,
/// target) pairs over fmi2Integer values, Booleans as 0/1, sorted by source. A value without an entry
/// passes unchanged: the standard's schema and text define a table of entries and nothing for other
/// values, and passing them on is what a table that lists only the values to change means.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ValueMap {
    entries: Vec<(i32, i32)>,
    boolean: bool,
}

impl ValueMap {
    fn new(mut entries: Vec<(i32, i32)>, boolean: bool) -> ValueMap {
        entries.sort_unstable_by_key(|e| e.0);
        ValueMap { entries, boolean }
    }

    /// The target of `x` (binary search, no allocation: this runs every step).
    pub fn apply(&self, x: i32) -> i32 {
        let x = if self.boolean { i32::from(x != 0) } else { x };
        match self.entries.binary_search_by_key(&x, |e| e.0) {
            Ok(i) => self.entries.get(i).map_or(x, |e| e.1),
            Err(_) => x,
        }
    }
}

/// The conversion a transformation asks for, checked against the types of its ends.
pub(super) fn transformation(
    from: &VarRef,
    to: &VarRef,
    t: Option<&Transformation>,
    fmus: &[Fmu],
) -> Result<Option<Conversion>, String> {
    let ends = || format!("{} -> {}", from.qualified, to.qualified);
    let fits = |bases: &[BaseType], what: &str| {
        if bases.contains(&from.base) && bases.contains(&to.base) {
            Ok(())
        } else {
            Err(format!(
                "{what} on a {:?} -> {:?} connection {}",
                from.base,
                to.base,
                ends()
            ))
        }
    };
    let int = |x: i64| {
        i32::try_from(x)
            .map_err(|_| format!("map entry {x} does not fit an fmi2Integer ({})", ends()))
    };
    match t {
        None => Ok(None),
        Some(Transformation::Linear { factor, offset }) => {
            fits(&[BaseType::Real], "LinearTransformation")
                .map_err(|_| format!("LinearTransformation on non-Real connection {}", ends()))?;
            Ok(Some((*factor, *offset, None)))
        }
        Some(Transformation::Boolean(entries)) => {
            fits(&[BaseType::Boolean], "BooleanMappingTransformation")?;
            let e = entries
                .iter()
                .map(|(s, t)| (i32::from(*s), i32::from(*t)))
                .collect();
            Ok(Some((1.0, 0.0, Some(ValueMap::new(e, true)))))
        }
        Some(Transformation::Integer(entries)) => {
            fits(
                &[BaseType::Integer, BaseType::Enumeration],
                "IntegerMappingTransformation",
            )?;
            let e = entries
                .iter()
                .map(|(s, t)| Ok((int(*s)?, int(*t)?)))
                .collect::<Result<_, String>>()?;
            Ok(Some((1.0, 0.0, Some(ValueMap::new(e, false)))))
        }
        Some(Transformation::Enumeration(entries)) => {
            fits(&[BaseType::Enumeration], "EnumerationMappingTransformation")?;
            let e = entries
                .iter()
                .map(|(s, t)| Ok((enum_value(fmus, from, s)?, enum_value(fmus, to, t)?)))
                .collect::<Result<_, String>>()?;
            Ok(Some((1.0, 0.0, Some(ValueMap::new(e, false)))))
        }
    }
}

/// The value of enumeration item `item` in the declared type of `v`.
fn enum_value(fmus: &[Fmu], v: &VarRef, item: &str) -> Result<i32, String> {
    let md = fmus.get(v.slot).map(|f| &f.description);
    let declared = md
        .and_then(|md| md.variable_by_name(&v.name))
        .and_then(|var| match &var.kind {
            VariableKind::Enumeration { declared_type, .. } => Some(declared_type),
            _ => None,
        });
    let items = md.zip(declared).and_then(|(md, d)| {
        md.type_definitions
            .iter()
            .find(|t| &t.name == d)
            .and_then(|t| match &t.kind {
                model_description::TypeKind::Enumeration { items, .. } => Some(items),
                _ => None,
            })
    });
    items
        .and_then(|items| items.iter().find(|i| i.name == item))
        .map(|i| i.value)
        .ok_or_else(|| format!("{}: its enumeration type has no item {item:?}", v.qualified))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn value_maps_pass_values_without_an_entry() {
        let m = ValueMap::new(vec![(3, 30), (1, 10), (-2, 7)], false);
        assert_eq!([m.apply(1), m.apply(3), m.apply(-2)], [10, 30, 7]);
        assert_eq!(m.apply(2), 2, "no entry: unchanged");
        let not = ValueMap::new(vec![(1, 0), (0, 1)], true);
        assert_eq!(
            [not.apply(0), not.apply(1), not.apply(-1)],
            [1, 0, 0],
            "any nonzero is true"
        );
        let only_true = ValueMap::new(vec![(1, 0)], true);
        assert_eq!(only_true.apply(0), 0);
    }
}
