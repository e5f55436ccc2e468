//! Reader and writer together: read -> write -> read is the identity on real descriptions, the values read
//! are the ones in the files, and errors name the right line.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::path::{Path, PathBuf};

use model_description::{
    from_str, to_string, BaseType, Causality, DependencyKind, Initial, ModelDescription,
    NamingConvention, TypeKind, Variability, VariableKind,
};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn fixture(name: &str) -> String {
    std::fs::read_to_string(data(name)).unwrap()
}

fn read(xml: &str) -> ModelDescription {
    from_str(xml).unwrap_or_else(|e| panic!("{e}\n{xml}"))
}

/// read -> write -> read gives the same value, and writing is a fixpoint (same bytes twice).
fn assert_round_trip(xml: &str) -> ModelDescription {
    let md = read(xml);
    let written = to_string(&md);
    let again = read(&written);
    assert_eq!(
        md, again,
        "round trip changed the description; written:\n{written}"
    );
    assert_eq!(written, to_string(&again), "writer is not deterministic");
    md
}

const FIXTURES: [&str; 3] = ["pythonfmu_slave.xml", "full_cs.xml", "me_derivatives.xml"];

#[test]
fn fixtures_round_trip() {
    for f in FIXTURES {
        assert_round_trip(&fixture(f));
    }
}

#[test]
fn pythonfmu_values() {
    let md = assert_round_trip(&fixture("pythonfmu_slave.xml"));
    assert_eq!(md.model_name, "PythonSlave");
    assert_eq!(
        md.description.as_deref(),
        Some("Fixture with Real, Integer, Boolean and String variables & entities <x>")
    );
    assert_eq!(
        md.variable_naming_convention,
        Some(NamingConvention::Structured)
    );
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.common.model_identifier, "PythonSlave");
    assert_eq!(cs.common.needs_execution_tool, Some(true));
    assert_eq!(cs.can_interpolate_inputs, Some(false));
    assert_eq!(md.log_categories.len(), 5);
    let kinds: Vec<BaseType> = md
        .model_variables
        .iter()
        .map(|v| v.kind.base_type())
        .collect();
    use BaseType::*;
    assert_eq!(kinds, [Real, Real, Real, Integer, Boolean, String]);
    let gain = md.variable_by_name("gain").unwrap();
    assert_eq!(gain.causality, Some(Causality::Parameter));
    assert_eq!(gain.variability, Some(Variability::Tunable));
    assert!(matches!(gain.kind, VariableKind::Real { start: Some(s), .. } if s == 2.5));
    let y = md.variable_by_name("y").unwrap();
    assert_eq!(
        (y.causality, y.variability),
        (Some(Causality::Output), None)
    );
    assert!(!y.kind.has_start());
    assert!(matches!(
        &md.variable_by_name("label").unwrap().kind,
        VariableKind::String { start: Some(s), .. } if s == "hello"
    ));
    assert_eq!(md.model_structure.outputs.len(), 1);
    assert_eq!(md.model_structure.outputs[0].index, 3);
    assert_eq!(md.model_structure.outputs[0].dependencies, None);
    assert!(md.model_structure.initial_unknowns.is_empty());
}

#[test]
fn full_cs_header_and_capabilities() {
    let md = assert_round_trip(&fixture("full_cs.xml"));
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.guid, "{01234567-89ab-cdef-0123-456789abcdef}");
    assert_eq!(
        md.description.as_deref(),
        Some("All elements & attributes: <every> one, \"quoted\" and 'single'")
    );
    assert_eq!(md.license.as_deref(), Some("MIT OR Apache-2.0"));
    assert_eq!(
        md.generation_date_and_time.as_deref(),
        Some("2026-12-13T12:00:00Z")
    );
    assert_eq!(md.number_of_event_indicators, Some(0));
    assert!(md.model_exchange.is_none());
    let cs = md.co_simulation.unwrap();
    assert_eq!(cs.max_output_derivative_order, Some(0));
    assert_eq!(cs.can_run_asynchronuously, Some(false));
    assert_eq!(cs.common.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.common.provides_directional_derivative, Some(false));
    assert_eq!(
        cs.common.source_files,
        Some(vec!["all.c".into(), "sub/extra.c".into()])
    );
    let de = md.default_experiment.unwrap();
    assert_eq!((de.start_time, de.stop_time), (Some(0.0), Some(10.0)));
    assert_eq!((de.tolerance, de.step_size), (Some(1e-6), Some(0.001)));
    assert_eq!(md.log_categories[1].description, None);
}

#[test]
fn full_cs_units_and_types() {
    let md = read(&fixture("full_cs.xml"));
    let n = &md.unit_definitions[0];
    let b = n.base_unit.as_ref().unwrap();
    assert_eq!(
        (b.kg, b.m, b.s, b.a, b.rad),
        (Some(1), Some(1), Some(-2), Some(0), Some(0))
    );
    assert_eq!(n.display_units[1].factor, Some(1000.0));
    assert_eq!(n.display_units[1].offset, None);
    assert_eq!(
        md.unit_definitions[1].base_unit.as_ref().unwrap().offset,
        Some(273.15)
    );
    assert!(md.unit_definitions[2].base_unit.is_none());
    let TypeKind::Real(force) = &md.type_definitions[0].kind else {
        panic!("Force is Real")
    };
    assert_eq!(force.max, Some(f64::INFINITY));
    assert_eq!(force.display_unit.as_deref(), Some("kN"));
    let TypeKind::Integer(count) = &md.type_definitions[1].kind else {
        panic!("Count is Integer")
    };
    assert_eq!(count.max, Some(i32::MAX));
    assert_eq!(md.type_definitions[2].kind, TypeKind::Boolean);
    let TypeKind::Enumeration { items, .. } = &md.type_definitions[4].kind else {
        panic!()
    };
    let values: Vec<i32> = items.iter().map(|i| i.value).collect();
    assert_eq!(values, [1, 2, -3]);
}

#[test]
fn full_cs_variables() {
    let md = read(&fixture("full_cs.xml"));
    let u = md.variable_by_name("u.f[1]").unwrap();
    assert_eq!(u.can_handle_multiple_set_per_time_instant, Some(false));
    let VariableKind::Real {
        declared_type,
        attributes,
        start,
        ..
    } = &u.kind
    else {
        panic!()
    };
    assert_eq!(declared_type.as_deref(), Some("Force"));
    assert_eq!(
        (attributes.min, attributes.max),
        (Some(-1500.0), Some(1500.0))
    );
    assert_eq!(
        (attributes.relative_quantity, attributes.unbounded),
        (Some(true), Some(true))
    );
    assert_eq!(*start, Some(0.0));
    assert_eq!(u.annotations.len(), 2);
    assert_eq!(
        u.annotations[0].content,
        r#"<acts:port xmlns:acts="urn:acts" side="left"/>"#
    );
    assert_eq!(u.annotations[1].content, "");
    let der = md.variable_by_index(5).unwrap();
    assert!(matches!(
        der.kind,
        VariableKind::Real {
            derivative: Some(4),
            reinit: Some(true),
            ..
        }
    ));
    assert_eq!(
        md.variable_by_name("x").unwrap().initial,
        Some(Initial::Exact)
    );
    let label = &md.variable_by_name("label").unwrap().kind;
    assert!(
        matches!(label, VariableKind::String { start: Some(s), .. } if s == "  two spaces & <tag>")
    );
    let mode = &md.variable_by_name("mode").unwrap().kind;
    assert!(
        matches!(mode, VariableKind::Enumeration { declared_type, start: Some(2), .. } if declared_type == "Mode")
    );
    assert_eq!(
        md.variable_by_index(10).unwrap().causality,
        Some(Causality::CalculatedParameter)
    );
}

#[test]
fn vendor_annotations_are_kept_verbatim() {
    let xml = fixture("full_cs.xml");
    let md = assert_round_trip(&xml);
    let tool = &md.vendor_annotations[0];
    assert_eq!(tool.name, "acts");
    let start = xml.find(r#"<Tool name="acts">"#).unwrap() + r#"<Tool name="acts">"#.len();
    let end = start + xml[start..].find("</Tool>").unwrap();
    assert_eq!(tool.content, &xml[start..end]);
    assert!(tool.content.contains("<!-- a comment kept verbatim -->"));
    assert!(tool.content.contains("text &amp; more"));
    assert_eq!(md.vendor_annotations[1].content, "");
}

#[test]
fn model_exchange_and_derivatives() {
    let md = assert_round_trip(&fixture("me_derivatives.xml"));
    assert!(md.co_simulation.is_none());
    let me = md.model_exchange.unwrap();
    assert_eq!(me.completed_integrator_step_not_needed, Some(true));
    assert_eq!(me.common.source_files, Some(vec!["bouncing.c".into()]));
    let d = &md.model_structure.derivatives;
    assert_eq!(d.iter().map(|u| u.index).collect::<Vec<_>>(), [2, 4]);
    assert_eq!(d[1].dependencies, Some(vec![5]));
    assert_eq!(d[1].dependencies_kind, Some(vec![DependencyKind::Fixed]));
    assert_eq!(md.variable_naming_convention, Some(NamingConvention::Flat));
}

#[test]
fn absent_and_empty_dependencies_stay_distinct() {
    let md = assert_round_trip(&fixture("full_cs.xml"));
    let outputs = &md.model_structure.outputs;
    assert_eq!(outputs[0].dependencies, Some(vec![2, 4]));
    let kinds = Some(vec![DependencyKind::Dependent, DependencyKind::Fixed]);
    assert_eq!(outputs[0].dependencies_kind, kinds);
    assert_eq!(outputs[1].dependencies, Some(vec![]));
    assert_eq!(outputs[1].dependencies_kind, Some(vec![]));
    assert_eq!(outputs[2].dependencies, None);
    assert_eq!(outputs[2].dependencies_kind, None);
    assert_eq!(
        md.model_structure.initial_unknowns[1].dependencies,
        Some(vec![6, 9])
    );
    let written = to_string(&md);
    assert!(written.contains(r#"<Unknown index="11" dependencies="" dependenciesKind=""/>"#));
    assert!(written.contains(r#"<Unknown index="12"/>"#));
    assert!(written.contains(r#"dependencies="6 9" dependenciesKind="constant dependent""#));
}

/// A description with one variable, for tests that only care about a detail.
fn one_variable(real: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g">
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" causality="parameter" variability="tunable">
      {real}
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
"#
    )
}

#[test]
fn infinities_and_nan_round_trip() {
    let md = read(&one_variable(
        r#"<Real min="-INF" max="INF" nominal="+INF" start="NaN"/>"#,
    ));
    let written = to_string(&md);
    assert!(
        written.contains(r#"min="-INF" max="INF" nominal="INF" start="NaN""#),
        "{written}"
    );
    assert!(!written.contains("inf"), "Rust spelling leaked: {written}");
    let again = read(&written);
    let VariableKind::Real {
        attributes, start, ..
    } = &again.model_variables[0].kind
    else {
        panic!()
    };
    assert_eq!(attributes.min, Some(f64::NEG_INFINITY));
    assert_eq!(attributes.max, Some(f64::INFINITY));
    assert!(start.unwrap().is_nan());
}

#[test]
fn doubles_keep_every_bit() {
    let values = [
        0.1,
        1.0 / 3.0,
        -2.5e-300,
        1e21,
        6.02214076e23,
        1e-7,
        -0.0,
        f64::MAX,
        f64::MIN_POSITIVE,
    ];
    for x in values {
        let md = read(&one_variable(&format!(r#"<Real start="{x:e}"/>"#)));
        let again = read(&to_string(&md));
        let VariableKind::Real { start: Some(s), .. } = again.model_variables[0].kind else {
            panic!()
        };
        assert_eq!(s.to_bits(), x.to_bits(), "{x}");
    }
}

#[test]
fn writer_follows_xsd_order_and_omits_empty_containers() {
    let xml = to_string(&read(&fixture("full_cs.xml")));
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"acts.full\" guid="));
    let order = [
        "<CoSimulation ",
        "<SourceFiles>",
        "<UnitDefinitions>",
        "<TypeDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment ",
        "<VendorAnnotations>",
        "<ModelVariables>",
        "<ModelStructure>",
        "<Outputs>",
        "<InitialUnknowns>",
        "</fmiModelDescription>",
    ];
    let at: Vec<usize> = order
        .iter()
        .map(|t| xml.find(t).unwrap_or_else(|| panic!("{t}")))
        .collect();
    assert!(at.windows(2).all(|w| w[0] < w[1]), "{xml}");
    assert!(!xml.contains("<Derivatives"), "empty Derivatives written");
    assert!(xml.contains(
        r#"<BaseUnit kg="1" m="1" s="-2" A="0" K="0" mol="0" cd="0" rad="0" factor="1.0" offset="0.0"/>"#
    ));

    let empty = to_string(&ModelDescription::default());
    assert!(empty.contains("<ModelVariables/>\n"), "{empty}");
    assert!(empty.contains("<ModelStructure/>\n"), "{empty}");
    for absent in [
        "UnitDefinitions",
        "TypeDefinitions",
        "LogCategories",
        "VendorAnnotations",
        "Outputs",
    ] {
        assert!(
            !empty.contains(absent),
            "{absent} written for an empty list"
        );
    }
}

#[test]
fn empty_containers_of_other_exporters_read_as_absent() {
    let xml = one_variable("<Real/>").replace(
        "<ModelStructure/>",
        "<ModelStructure><Outputs/><InitialUnknowns></InitialUnknowns></ModelStructure>",
    );
    let md = assert_round_trip(&xml);
    assert!(md.model_structure.outputs.is_empty());
    assert!(to_string(&md).contains("<ModelStructure/>"));
}

#[test]
fn escapes_survive_a_round_trip() {
    let mut md = read(&fixture("pythonfmu_slave.xml"));
    md.description = Some("line 1\nline 2\ttab \r & < > \" ' é ∑".into());
    md.author = Some(String::new());
    let written = to_string(&md);
    assert!(written
        .contains(r#"description="line 1&#10;line 2&#9;tab &#13; &amp; &lt; &gt; &quot; ' é ∑""#));
    assert_eq!(read(&written), md);
}

#[test]
fn bom_crlf_comments_and_doctype_are_tolerated() {
    let xml = one_variable("<!-- a comment -->\n      <Real start=\"1\"/>")
        .replace('\n', "\r\n")
        .replacen(
            "?>",
            "?>\r\n<!DOCTYPE fmiModelDescription>\r\n<?pi data?>",
            1,
        );
    let md = read(&format!("\u{feff}{xml}"));
    assert_eq!(md.model_variables.len(), 1);
    let bad = xml.replace(r#"start="1""#, r#"start="one""#);
    let err = from_str(&format!("\u{feff}{bad}")).unwrap_err();
    let expected = bad
        .lines()
        .position(|l| l.contains("start=\"one\""))
        .unwrap()
        + 1;
    assert_eq!(err.line, expected, "{err}");
}

#[test]
fn unknown_elements_and_attributes_are_skipped() {
    let xml = one_variable(r#"<Real vendor:extra="1" start="2"><vendor:x/></Real>"#)
        .replace(
            "<ModelVariables>",
            "<vendor:Settings a=\"b\"><deep><deeper/></deep></vendor:Settings>\n  <ModelVariables>",
        )
        .replace(
            "<ModelStructure/>",
            "<ModelStructure><Extra/></ModelStructure><Trailer/>",
        );
    let md = read(&xml);
    assert!(
        matches!(md.model_variables[0].kind, VariableKind::Real { start: Some(s), .. } if s == 2.0)
    );
    assert_eq!(md, read(&one_variable(r#"<Real start="2"/>"#)));
}

fn error_of(xml: &str) -> (usize, String) {
    let e = from_str(xml).unwrap_err();
    assert_eq!(e.to_string(), format!("line {}: {}", e.line, e.message));
    (e.line, e.message)
}

#[test]
fn malformed_xml_names_its_line() {
    let xml =
        one_variable("<Real start=\"1\">").replace("</ScalarVariable>", "</ScalarVariable>\n");
    let (line, message) = error_of(&xml);
    assert_eq!(line, 6, "{message}");
    assert!(message.starts_with("malformed XML"), "{message}");

    let (line, message) = error_of("<fmiModelDescription fmiVersion=\"2.0\">\n<ModelVariables>\n");
    assert_eq!(line, 3, "{message}");
    assert!(message.contains("never closed"), "{message}");

    let (line, _) = error_of(&one_variable(r#"<Real start="1" start="2"/>"#));
    assert_eq!(line, 5);
    let (line, message) = error_of(&one_variable(r#"<Real declaredType="&unknown;"/>"#));
    assert_eq!(line, 5, "{message}");
}

#[test]
fn missing_value_reference_names_the_variable_and_its_line() {
    let xml = one_variable("<Real/>").replace(r#" valueReference="1""#, "");
    let (line, message) = error_of(&xml);
    assert_eq!(line, 4);
    assert_eq!(
        message,
        r#"<ScalarVariable name="x">: missing attribute valueReference"#
    );
}

#[test]
fn bad_numbers_name_the_attribute_and_its_line() {
    let xml = one_variable("<Real/>").replace(r#"valueReference="1""#, r#"valueReference="abc""#);
    let (line, message) = error_of(&xml);
    assert_eq!(line, 4);
    assert_eq!(
        message,
        r#"<ScalarVariable name="x">: attribute valueReference: invalid unsigned integer "abc""#
    );
    let multi_line = one_variable("<Real\n        unit=\"m\"\n        start=\"1.0.0\"/>");
    let (line, message) = error_of(&multi_line);
    assert_eq!(line, 7, "{message}");
    assert_eq!(
        message,
        r#"<Real>: attribute start: invalid double "1.0.0""#
    );
    let (_, message) = error_of(&one_variable(r#"<Real start="inf"/>"#));
    assert!(message.contains(r#"invalid double "inf""#));
    let (_, message) = error_of(&one_variable(r#"<Boolean start="yes"/>"#));
    assert!(message.contains(r#"invalid boolean "yes""#));
}

#[test]
fn structural_errors_are_rejected() {
    let (line, message) =
        error_of("<?xml version=\"1.0\"?>\n<fmiModelDescriptionX fmiVersion=\"2.0\"/>");
    assert_eq!(line, 2);
    assert!(
        message.contains("expected <fmiModelDescription>"),
        "{message}"
    );
    let (_, message) = error_of(&one_variable("<Real/>").replace("<ModelStructure/>", ""));
    assert!(
        message.contains("missing element <ModelStructure>"),
        "{message}"
    );
    let (_, message) =
        error_of(&one_variable("<Real/>").replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\""));
    assert!(message.contains("unsupported fmiVersion"), "{message}");
    let (line, message) = error_of(&one_variable("<Real/><Integer/>"));
    assert_eq!(line, 4);
    assert!(message.contains("more than one type element"), "{message}");
    let (_, message) = error_of(&one_variable("<Enumeration start=\"1\"/>"));
    assert!(
        message.contains("<Enumeration>: missing attribute declaredType"),
        "{message}"
    );
    let (_, message) = error_of(&one_variable("").replace("\n      \n", "\n"));
    assert!(message.contains("missing type element"), "{message}");
}

/// The written XML is what fmpy (0.3.32, with XSD validation) accepts. Needs a Python with fmpy:
/// `$FMPY_PYTHON`, else /tmp/venvtest/bin/python; without one this test checks nothing (the project's
/// Python suite does the authoritative check).
#[test]
fn fmpy_accepts_written_xml_when_available() {
    let python = std::env::var("FMPY_PYTHON").unwrap_or_else(|_| "/tmp/venvtest/bin/python".into());
    if !Path::new(&python).exists() {
        eprintln!("no Python with fmpy at {python}: skipped");
        return;
    }
    let dir = std::env::temp_dir().join(format!("md-roundtrip-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for f in FIXTURES {
        let path = dir.join(f);
        std::fs::write(&path, to_string(&read(&fixture(f)))).unwrap();
        let script = "import sys\nfrom fmpy.model_description import read_model_description\n\
                      md = read_model_description(sys.argv[1], validate=True)\n\
                      print(len(md.modelVariables))";
        let out = std::process::Command::new(&python)
            .args(["-c", script])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "fmpy rejected {f}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let n: usize = String::from_utf8_lossy(&out.stdout).trim().parse().unwrap();
        assert_eq!(n, read(&fixture(f)).model_variables.len(), "{f}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
