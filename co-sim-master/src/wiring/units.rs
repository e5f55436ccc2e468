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
    let (Some(uf), Some(ut)) = (&from.unit, &to.unit) else {
        return Ok((1.0, 0.0));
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
    let (Some(bf), Some(bt)) = (base(from.slot, uf), base(to.slot, ut)) else {
        return Err(mismatch());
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
