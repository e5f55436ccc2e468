//! SI base-unit exponents of the unit names this project uses, so that `<UnitDefinitions>` tells
//! importers what each unit is (and unit-aware masters can convert), plus the display units we offer.

use model_description::{BaseUnit, DisplayUnit};

/// The base unit of a unit name, or `None` for a name outside the table (declared without BaseUnit).
pub fn base_unit(name: &str) -> Option<BaseUnit> {
    // (kg, m, s, rad)
    let (kg, m, s, rad) = match name {
        "1" => (0, 0, 0, 0),
        "kg" => (1, 0, 0, 0),
        "m" => (0, 1, 0, 0),
        "s" => (0, 0, 1, 0),
        "1/s" | "Hz" => (0, 0, -1, 0),
        "1/s2" => (0, 0, -2, 0),
        "m/s" => (0, 1, -1, 0),
        "m/s2" => (0, 1, -2, 0),
        "m/s3" => (0, 1, -3, 0),
        "rad" => (0, 0, 0, 1),
        "rad/s" => (0, 0, -1, 1),
        "rad/s2" => (0, 0, -2, 1),
        "N" => (1, 1, -2, 0),
        "N/m" => (1, 0, -2, 0),
        "N.s/m" => (1, 0, -1, 0),
        "N.m" => (1, 2, -2, 0),
        "J" => (1, 2, -2, 0),
        "kg.m2" => (1, 2, 0, 0),
        "N.s/rad" => (1, 1, -1, -1),
        "N/rad" => (1, 1, -2, -1),
        "rad/(m.s)" => (0, -1, -1, 1),
        _ => return None,
    };
    let nz = |e: i32| (e != 0).then_some(e);
    Some(BaseUnit {
        kg: nz(kg),
        m: nz(m),
        s: nz(s),
        rad: nz(rad),
        ..BaseUnit::default()
    })
}

/// A display unit offered for `unit`: e.g. "deg" for "rad" (value_deg = 180/pi * value_rad).
pub fn display_unit(unit: &str, display: &str) -> Option<DisplayUnit> {
    let factor = match (unit, display) {
        ("rad", "deg") | ("rad/s", "deg/s") | ("rad/s2", "deg/s2") => 180.0 / std::f64::consts::PI,
        _ => return None,
    };
    Some(DisplayUnit {
        name: display.to_string(),
        factor: Some(factor),
        offset: None,
    })
}
