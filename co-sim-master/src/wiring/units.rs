//! What factor and offset turn a value in one unit into another (FMI 2.0 Section 2.2.2
//! UnitDefinitions, or the SSD's Units)? A variable's own unit is `ModelDescription::real_unit`.

use super::VarRef;
use crate::fmu::Fmu;

/// `(factor, offset)` turning a value in `from`'s unit into `to`'s, via the SI base units of the two
/// FMUs' UnitDefinitions (or the SSD's Units) (value_SI = factor * value + offset, FMI 2.0 Section 2.2.2).
pub(super) fn unit_conversion(
    from: &VarRef,
    to: &VarRef,
    fmus: &[Fmu],
    system_units: &[model_description::Unit],
) -> Result<(f64, f64), String> {
    let (uf, ut) = match (&from.unit, &to.unit) {
        (Some(uf), Some(ut)) => (uf, ut),
        (None, None) => return Ok((1.0, 0.0)),
        (Some(u), None) | (None, Some(u)) => {
            let (with, without) = match &from.unit {
                Some(_) => (&from.qualified, &to.qualified),
                None => (&to.qualified, &from.qualified),
            };
            // FMI 2.0 lets a variable declare no unit; the value passes unchanged, but nothing
            // checks that the two sides mean the same quantity.
            log::warn!(
                "{without} declares no unit, {with} is in {u:?}: connected unchecked, values passed unchanged"
            );
            return Ok((1.0, 0.0));
        }
    };
    if uf == ut {
        return Ok((1.0, 0.0));
    }
    // The FMU's own definition first, then the SSD's <ssd:Units>.
    let base = |slot: usize, unit: &str| {
        let own = fmus
            .get(slot)
            .map_or(&[][..], |f| f.description.unit_definitions.as_slice());
        own.iter()
            .chain(system_units)
            .find(|u| u.name == unit)?
            .base_unit
            .clone()
    };
    let mismatch = || {
        format!(
            "unit mismatch: {} is in {uf:?} but {} is in {ut:?}, and no conversion is defined",
            from.qualified, to.qualified
        )
    };
    let undefined = |v: &VarRef, u: &str| {
        format!(
            "unit {u:?} of {} has no definition (no <Unit name={u:?}> with a BaseUnit in its \
             modelDescription.xml's UnitDefinitions nor in the SSD's Units), so it cannot be \
             compared with {:?} (FMI 2.0 Section 2.2.2 compares units by their BaseUnit)",
            v.qualified,
            if std::ptr::eq(v, from) { ut } else { uf }
        )
    };
    let (bf, bt) = match (base(from.slot, uf), base(to.slot, ut)) {
        (Some(bf), Some(bt)) => (bf, bt),
        (None, _) => return Err(undefined(from, uf)),
        (_, None) => return Err(undefined(to, ut)),
    };
    let exps = |b: &model_description::BaseUnit| {
        [b.kg, b.m, b.s, b.a, b.k, b.mol, b.cd, b.rad].map(|e| e.unwrap_or(0))
    };
    if exps(&bf) != exps(&bt) {
        return Err(mismatch());
    }
    let (ff, of) = (bf.factor.unwrap_or(1.0), bf.offset.unwrap_or(0.0));
    let (ft, ot) = (bt.factor.unwrap_or(1.0), bt.offset.unwrap_or(0.0));
    Ok((ff / ft, (of - ot) / ft))
}
