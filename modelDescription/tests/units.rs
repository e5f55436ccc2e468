//! `ModelDescription::real_unit`: a Real's own unit wins over its declared type's; other types
//! and Reals without either have none.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="m"/>
  <UnitDefinitions><Unit name="m"/><Unit name="N"/><Unit name="km"/></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Length"><Real unit="m"/></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="own" valueReference="0" causality="output"><Real unit="N"/></ScalarVariable>
    <ScalarVariable name="typed" valueReference="1" causality="output"><Real declaredType="Length"/></ScalarVariable>
    <ScalarVariable name="both" valueReference="2" causality="output"><Real declaredType="Length" unit="km"/></ScalarVariable>
    <ScalarVariable name="none" valueReference="3" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="count" valueReference="0" causality="output"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/><Unknown index="2"/><Unknown index="3"/><Unknown index="4"/><Unknown index="5"/></Outputs></ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn a_reals_own_unit_wins_over_its_declared_types() {
    let md = model_description::from_str(XML).unwrap();
    let unit = |name: &str| md.real_unit(md.variable_by_name(name).unwrap());
    assert_eq!(unit("own"), Some("N"));
    assert_eq!(unit("typed"), Some("m"));
    assert_eq!(unit("both"), Some("km"));
    assert_eq!(unit("none"), None);
    assert_eq!(unit("count"), None);
}
