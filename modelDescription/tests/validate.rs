//! One test per validator rule: a rich valid document, mutated so that it breaks exactly that rule, must
//! yield problems of that rule and of no other. The valid document itself must yield none.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use model_description::validate::{validate, Problem, Rule};
use model_description::*;

// ---------------------------------------------------------------------------------------------
// The valid base document.
// ---------------------------------------------------------------------------------------------

fn sv(
    name: &str,
    vr: u32,
    causality: Option<Causality>,
    variability: Option<Variability>,
    initial: Option<Initial>,
    kind: VariableKind,
) -> ScalarVariable {
    ScalarVariable {
        name: name.into(),
        value_reference: vr,
        description: None,
        causality,
        variability,
        initial,
        can_handle_multiple_set_per_time_instant: None,
        kind,
        annotations: Vec::new(),
    }
}

fn real(start: Option<f64>) -> VariableKind {
    VariableKind::Real {
        declared_type: None,
        attributes: RealAttributes::default(),
        start,
        derivative: None,
        reinit: None,
    }
}

fn unknown(index: u32, deps: &[u32], kinds: Option<&[DependencyKind]>) -> Unknown {
    Unknown {
        index,
        dependencies: Some(deps.to_vec()),
        dependencies_kind: kinds.map(<[DependencyKind]>::to_vec),
    }
}

fn unit(name: &str, display: &[(&str, f64)]) -> Unit {
    Unit {
        name: name.into(),
        base_unit: Some(BaseUnit {
            m: Some(1),
            ..BaseUnit::default()
        }),
        display_units: display
            .iter()
            .map(|(n, f)| DisplayUnit {
                name: (*n).into(),
                factor: Some(*f),
                offset: None,
            })
            .collect(),
    }
}

fn simple_type(name: &str, kind: TypeKind) -> SimpleType {
    SimpleType {
        name: name.into(),
        description: None,
        kind,
    }
}

fn item(name: &str, value: i32) -> EnumerationItem {
    EnumerationItem {
        name: name.into(),
        value,
        description: None,
    }
}

fn common(id: &str) -> CommonCapabilities {
    CommonCapabilities {
        model_identifier: id.into(),
        can_get_and_set_fmu_state: Some(true),
        ..CommonCapabilities::default()
    }
}

/// Indices (1-based): 1 time, 2 x (state), 3 der(x), 4 u, 5 k, 6 y, 7 k2, 8 n, 9 mode, 10 flag,
/// 11 label, 12 y_alias (alias of y), 13 arm[1].q, 14 'quoted name'.
fn base() -> ModelDescription {
    use Causality as C;
    use DependencyKind as K;
    use Variability as V;
    let mut x = sv("x", 1, None, None, Some(Initial::Exact), real(Some(0.0)));
    if let VariableKind::Real { declared_type, .. } = &mut x.kind {
        *declared_type = Some("Position".into());
    }
    set_real(&mut x, |_, _, _, r| *r = Some(true));
    x.annotations.push(ToolAnnotation {
        name: "acts".into(),
        content: "<hint level=\"1\"/>".into(),
    });
    let mut der_x = sv("der(x)", 2, None, None, None, real(None));
    set_real(&mut der_x, |a, _, d, _| {
        a.unit = Some("m/s".into());
        *d = Some(2);
    });
    let mut u = sv("u", 3, Some(C::Input), None, None, real(Some(0.5)));
    u.can_handle_multiple_set_per_time_instant = Some(true);
    set_real(&mut u, |a, _, _, _| a.unit = Some("m/s".into()));
    let mut k = sv(
        "k",
        4,
        Some(C::Parameter),
        Some(V::Fixed),
        None,
        real(Some(2.0)),
    );
    set_real(&mut k, |a, _, _, _| {
        a.min = Some(0.0);
        a.max = Some(5.0);
        a.nominal = Some(2.0);
    });
    let mut y = sv("y", 5, Some(C::Output), None, None, real(None));
    set_real(&mut y, |a, _, _, _| {
        a.unit = Some("m".into());
        a.display_unit = Some("cm".into());
    });
    let mut y_alias = y.clone();
    y_alias.name = "y_alias".into();
    ModelDescription {
        fmi_version: "2.0".into(),
        model_name: "Rich".into(),
        guid: "{8c4e810f-3df3-4a00-8276-176fa3c9f000}".into(),
        description: Some("every kind of element".into()),
        generation_tool: Some("acts".into()),
        generation_date_and_time: Some("2026-12-13T15:00:00Z".into()),
        variable_naming_convention: Some(NamingConvention::Structured),
        number_of_event_indicators: Some(0),
        model_exchange: Some(ModelExchange {
            common: common("Rich"),
            completed_integrator_step_not_needed: Some(true),
        }),
        co_simulation: Some(CoSimulation {
            common: CommonCapabilities {
                source_files: Some(vec!["rich.c".into()]),
                ..common("Rich")
            },
            can_handle_variable_communication_step_size: Some(true),
            ..CoSimulation::default()
        }),
        unit_definitions: vec![
            unit("m", &[("mm", 1000.0), ("cm", 100.0)]),
            unit("m/s", &[("km/h", 3.6)]),
        ],
        type_definitions: vec![
            simple_type(
                "Position",
                TypeKind::Real(RealAttributes {
                    quantity: Some("Length".into()),
                    unit: Some("m".into()),
                    display_unit: Some("mm".into()),
                    min: Some(-10.0),
                    max: Some(10.0),
                    ..RealAttributes::default()
                }),
            ),
            simple_type(
                "Count",
                TypeKind::Integer(IntegerAttributes {
                    quantity: None,
                    min: Some(0),
                    max: Some(100),
                }),
            ),
            simple_type(
                "Mode",
                TypeKind::Enumeration {
                    quantity: None,
                    items: vec![item("Off", 1), item("On", 2)],
                },
            ),
            simple_type("Flag", TypeKind::Boolean),
            simple_type("Label", TypeKind::String),
        ],
        log_categories: vec![LogCategory {
            name: "logAll".into(),
            description: None,
        }],
        default_experiment: Some(DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(10.0),
            tolerance: Some(1e-6),
            step_size: Some(0.01),
        }),
        vendor_annotations: vec![ToolAnnotation {
            name: "acts".into(),
            content: "\n  <settings a=\"1\"><x/>text inside is fine</settings>\n".into(),
        }],
        model_variables: vec![
            sv("time", 0, Some(C::Independent), None, None, real(None)),
            x,
            der_x,
            u,
            k,
            y,
            sv(
                "k2",
                6,
                Some(C::CalculatedParameter),
                Some(V::Fixed),
                None,
                real(None),
            ),
            sv(
                "n",
                0,
                Some(C::Parameter),
                Some(V::Tunable),
                None,
                VariableKind::Integer {
                    declared_type: Some("Count".into()),
                    attributes: IntegerAttributes::default(),
                    start: Some(3),
                },
            ),
            sv(
                "mode",
                1,
                Some(C::Parameter),
                Some(V::Fixed),
                None,
                VariableKind::Enumeration {
                    declared_type: "Mode".into(),
                    attributes: IntegerAttributes::default(),
                    start: Some(1),
                },
            ),
            sv(
                "flag",
                0,
                Some(C::Output),
                Some(V::Discrete),
                Some(Initial::Exact),
                VariableKind::Boolean {
                    declared_type: Some("Flag".into()),
                    start: Some(true),
                },
            ),
            sv(
                "label",
                0,
                Some(C::Parameter),
                Some(V::Fixed),
                None,
                VariableKind::String {
                    declared_type: Some("Label".into()),
                    start: Some("hello".into()),
                },
            ),
            y_alias,
            sv("arm[1].q", 7, None, None, None, real(None)),
            sv(
                "'quoted name'",
                2,
                None,
                Some(V::Discrete),
                Some(Initial::Exact),
                VariableKind::Integer {
                    declared_type: None,
                    attributes: IntegerAttributes::default(),
                    start: Some(1),
                },
            ),
        ],
        model_structure: ModelStructure {
            outputs: vec![
                unknown(6, &[2, 4], Some(&[K::Dependent, K::Constant])),
                unknown(10, &[], None),
                unknown(12, &[2, 4], None),
            ],
            derivatives: vec![unknown(3, &[2, 4], Some(&[K::Dependent, K::Dependent]))],
            initial_unknowns: vec![
                unknown(3, &[2, 4], None),
                unknown(6, &[2, 4], Some(&[K::Dependent, K::Constant])),
                unknown(7, &[5], None),
                unknown(12, &[2, 4], None),
            ],
        },
        ..ModelDescription::default()
    }
}

// ---------------------------------------------------------------------------------------------
// Mutation helpers.
// ---------------------------------------------------------------------------------------------

fn var<'a>(md: &'a mut ModelDescription, name: &str) -> &'a mut ScalarVariable {
    md.model_variables
        .iter_mut()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

/// Edits the attributes, start, derivative and reinit of a Real variable.
fn set_real(
    v: &mut ScalarVariable,
    edit: impl FnOnce(&mut RealAttributes, &mut Option<f64>, &mut Option<u32>, &mut Option<bool>),
) {
    match &mut v.kind {
        VariableKind::Real {
            attributes,
            start,
            derivative,
            reinit,
            ..
        } => edit(attributes, start, derivative, reinit),
        _ => panic!("{} is not Real", v.name),
    }
}

fn simple_type_mut<'a>(md: &'a mut ModelDescription, name: &str) -> &'a mut SimpleType {
    md.type_definitions
        .iter_mut()
        .find(|t| t.name == name)
        .unwrap()
}

fn outputs(md: &mut ModelDescription) -> &mut Vec<Unknown> {
    &mut md.model_structure.outputs
}

fn initial_unknowns(md: &mut ModelDescription) -> &mut Vec<Unknown> {
    &mut md.model_structure.initial_unknowns
}

fn cs(md: &mut ModelDescription) -> &mut CommonCapabilities {
    &mut md.co_simulation.as_mut().unwrap().common
}

fn experiment(md: &mut ModelDescription) -> &mut DefaultExperiment {
    md.default_experiment.as_mut().unwrap()
}

fn mutated(mutate: impl FnOnce(&mut ModelDescription)) -> ModelDescription {
    let mut md = base();
    mutate(&mut md);
    md
}

fn show(problems: &[Problem]) -> String {
    problems
        .iter()
        .map(|p| format!("\n  {p}"))
        .collect::<String>()
}

/// At least one problem, and every problem of `rule`.
fn assert_only(md: &ModelDescription, rule: Rule) {
    let problems = validate(md);
    assert!(!problems.is_empty(), "expected {rule}, got no problem");
    assert!(
        problems.iter().all(|p| p.rule == rule),
        "expected only {rule}, got:{}",
        show(&problems)
    );
}

// ---------------------------------------------------------------------------------------------
// The tests.
// ---------------------------------------------------------------------------------------------

#[test]
fn the_rich_document_is_valid() {
    let problems = validate(&base());
    assert!(problems.is_empty(), "{}", show(&problems));
}

#[test]
fn problems_name_rule_subject_and_message() {
    let md = mutated(|md| set_real(var(md, "y"), |_, s, _, _| *s = Some(1.0)));
    let problems = validate(&md);
    assert_eq!(problems.len(), 1, "{}", show(&problems));
    let p = &problems[0];
    assert_eq!(p.rule, Rule::StartCalculated);
    assert_eq!(p.rule.code(), "start_calculated");
    assert_eq!(p.subject.as_deref(), Some("y"));
    assert_eq!(
        p.to_string(),
        "[start_calculated] y: has initial=\"calculated\" but provides a start value"
    );
}

#[test]
fn rule_codes_are_unique_snake_case() {
    let mut codes: Vec<&str> = Rule::ALL.iter().map(|r| r.code()).collect();
    assert!(codes
        .iter()
        .all(|c| c.bytes().all(|b| b.is_ascii_lowercase() || b == b'_')));
    codes.sort_unstable();
    codes.dedup();
    assert_eq!(codes.len(), Rule::ALL.len());
}

/// `name: Rule => mutation;` makes one test per line, plus a test that every rule has a line.
macro_rules! rule_tests {
    ($($test:ident: $rule:ident => $mutate:expr;)*) => {
        $(
            #[test]
            fn $test() {
                assert_only(&mutated($mutate), Rule::$rule);
            }
        )*

        #[test]
        fn every_rule_has_a_test() {
            let covered = [$(Rule::$rule),*];
            for rule in Rule::ALL {
                assert!(covered.contains(&rule), "no test breaks {rule}");
            }
        }
    };
}

rule_tests! {
    fmi_version_3: FmiVersion => |md| md.fmi_version = "3.0".into();
    guid_empty: GuidEmpty => |md| md.guid.clear();
    model_name_empty: ModelNameEmpty => |md| md.model_name = " ".into();
    no_interface: NoInterface => |md| {
        md.model_exchange = None;
        md.co_simulation = None;
    };
    model_identifier_leading_digit: ModelIdentifier => |md| cs(md).model_identifier = "2Rich".into();
    model_identifier_dash: ModelIdentifier => |md| cs(md).model_identifier = "ri-ch".into();
    date_without_time: DateTime => |md| md.generation_date_and_time = Some("2024-01-01".into());
    date_february_30: DateTime => |md| {
        md.generation_date_and_time = Some("2024-02-30T00:00:00Z".into());
    };
    empty_source_files: EmptyElement => |md| cs(md).source_files = Some(Vec::new());
    empty_enumeration_type: EmptyElement => |md| {
        if let TypeKind::Enumeration { items, .. } = &mut simple_type_mut(md, "Mode").kind {
            items.clear();
        }
    };
    empty_model_variables: EmptyElement => |md| {
        md.model_variables.clear();
        md.model_structure = ModelStructure::default();
    };
    tool_two_elements: ToolContent => |md| md.vendor_annotations[0].content = "<a/><b/>".into();
    tool_text: ToolContent => |md| var(md, "x").annotations[0].content = "text".into();
    tool_not_well_formed: ToolContent => |md| md.vendor_annotations[0].content = "<a>".into();
    duplicate_unit: DuplicateDefinition => |md| {
        let m = md.unit_definitions[0].clone();
        md.unit_definitions.push(m);
    };
    duplicate_display_unit: DuplicateDefinition => |md| {
        let mm = md.unit_definitions[0].display_units[0].clone();
        md.unit_definitions[0].display_units.push(mm);
    };
    duplicate_type: DuplicateDefinition => |md| {
        let t = md.type_definitions[1].clone();
        md.type_definitions.push(t);
    };
    enumeration_item_value_twice: EnumerationItems => |md| {
        if let TypeKind::Enumeration { items, .. } = &mut simple_type_mut(md, "Mode").kind {
            items.push(item("Standby", 2));
        }
    };
    name_twice: NameNotUnique => |md| var(md, "arm[1].q").name = "u".into();
    flat_name_with_tab: NameIllegalCharacter => |md| {
        md.variable_naming_convention = Some(NamingConvention::Flat);
        var(md, "arm[1].q").name = "arm\tq".into();
    };
    flat_is_the_default: NameIllegalCharacter => |md| {
        md.variable_naming_convention = None;
        var(md, "arm[1].q").name = "arm\nq".into();
    };
    structured_name_broken: NameNotStructured => |md| var(md, "arm[1].q").name = "arm[1]q".into();
    alias_with_two_starts: AliasStart => |md| {
        let mut k = md.model_variables[4].clone();
        k.name = "k_alias".into();
        md.model_variables.push(k);
    };
    enumeration_aliases_integer: AliasStart => |md| {
        let mut e = md.model_variables[8].clone();
        e.name = "n_alias".into();
        e.value_reference = 0;
        md.model_variables.push(e);
    };
    boolean_continuous: ContinuousNonReal => |md| var(md, "flag").variability = None;
    parameter_constant: IllegalCombination => |md| {
        var(md, "label").variability = Some(Variability::Constant);
    };
    input_approx: IllegalCombination => |md| var(md, "u").initial = Some(Initial::Approx);
    input_without_start: StartMissing => |md| set_real(var(md, "u"), |_, s, _, _| *s = None);
    parameter_without_start: StartMissing => |md| set_real(var(md, "k"), |_, s, _, _| *s = None);
    calculated_with_start: StartCalculated => |md| set_real(var(md, "y"), |_, s, _, _| *s = Some(1.0));
    independent_with_start: StartIndependent => |md| {
        set_real(var(md, "time"), |_, s, _, _| *s = Some(0.0));
    };
    two_independents: Independent => |md| {
        md.model_variables
            .push(sv("time2", 8, Some(Causality::Independent), None, None, real(None)));
    };
    declared_type_missing: DeclaredTypeUndefined => |md| {
        if let VariableKind::Real { declared_type, .. } = &mut var(md, "x").kind {
            *declared_type = Some("Nope".into());
        }
    };
    declared_type_of_other_base_type: DeclaredTypeMismatch => |md| {
        if let VariableKind::Integer { declared_type, .. } = &mut var(md, "n").kind {
            *declared_type = Some("Position".into());
        }
    };
    unit_of_variable_undefined: UnitUndefined => |md| {
        set_real(var(md, "u"), |a, _, _, _| a.unit = Some("km/s".into()));
    };
    unit_of_type_undefined: UnitUndefined => |md| {
        if let TypeKind::Real(a) = &mut simple_type_mut(md, "Position").kind {
            a.unit = Some("ft".into());
        }
    };
    display_unit_not_of_unit: DisplayUnitUndefined => |md| {
        set_real(var(md, "y"), |a, _, _, _| a.display_unit = Some("km/h".into()));
    };
    display_unit_without_unit: DisplayUnitUndefined => |md| {
        set_real(var(md, "k"), |a, _, _, _| a.display_unit = Some("mm".into()));
    };
    display_unit_of_type: DisplayUnitUndefined => |md| {
        if let TypeKind::Real(a) = &mut simple_type_mut(md, "Position").kind {
            a.display_unit = Some("inch".into());
        }
    };
    variable_min_above_max: MinMax => |md| {
        set_real(var(md, "y"), |a, _, _, _| {
            a.min = Some(6.0);
            a.max = Some(5.0);
        });
    };
    variable_min_above_inherited_max: MinMax => |md| {
        let y = var(md, "y");
        set_real(y, |a, _, _, _| a.min = Some(20.0));
        if let VariableKind::Real { declared_type, .. } = &mut y.kind {
            *declared_type = Some("Position".into());
        }
    };
    type_min_above_max: MinMax => |md| {
        md.type_definitions.push(simple_type(
            "Unused",
            TypeKind::Integer(IntegerAttributes { quantity: None, min: Some(1), max: Some(0) }),
        ));
    };
    start_above_max: StartOutOfRange => |md| set_real(var(md, "k"), |_, s, _, _| *s = Some(7.0));
    start_above_inherited_max: StartOutOfRange => |md| {
        if let VariableKind::Integer { start, .. } = &mut var(md, "n").kind {
            *start = Some(101);
        }
    };
    display_factor_nan: NotFinite => |md| md.unit_definitions[0].display_units[0].factor = Some(f64::NAN);
    nominal_infinite: NotFinite => |md| set_real(var(md, "k"), |a, _, _, _| a.nominal = Some(f64::INFINITY));
    min_nan: NotFinite => |md| set_real(var(md, "y"), |a, _, _, _| a.min = Some(f64::NAN));
    stop_time_infinite: NotFinite => |md| experiment(md).stop_time = Some(f64::INFINITY);
    derivative_out_of_range: DerivativeIndex => |md| {
        set_real(var(md, "arm[1].q"), |_, _, d, _| *d = Some(99));
    };
    derivative_of_a_string: DerivativeIndex => |md| {
        set_real(var(md, "arm[1].q"), |_, _, d, _| *d = Some(11));
    };
    derivative_on_discrete: DerivativeNotContinuous => |md| {
        let arm = var(md, "arm[1].q");
        arm.variability = Some(Variability::Discrete);
        set_real(arm, |_, _, d, _| *d = Some(2));
    };
    reinit_on_parameter: ReinitNotContinuous => |md| {
        set_real(var(md, "k"), |_, _, _, r| *r = Some(true));
    };
    reinit_without_model_exchange: ModelExchangeOnly => |md| {
        md.model_exchange = None;
        set_real(var(md, "x"), |_, _, _, r| *r = Some(true));
    };
    multiple_set_without_model_exchange: ModelExchangeOnly => |md| {
        md.model_exchange = None;
        var(md, "u").can_handle_multiple_set_per_time_instant = Some(false);
    };
    multiple_set_on_output: MultipleSetNonInput => |md| {
        var(md, "y").can_handle_multiple_set_per_time_instant = Some(true);
    };
    discrete_state: StateIllegal => |md| {
        let x = var(md, "x");
        x.variability = Some(Variability::Discrete);
        set_real(x, |_, _, _, r| *r = None);
    };
    output_index_out_of_range: UnknownIndex => |md| outputs(md).push(unknown(99, &[], None));
    initial_unknown_index_zero: UnknownIndex => |md| initial_unknowns(md).insert(0, unknown(0, &[], None));
    dependency_zero: DependencyIndex => |md| outputs(md)[2].dependencies = Some(vec![0, 2, 4]);
    dependency_out_of_range: DependencyIndex => |md| outputs(md)[2].dependencies = Some(vec![2, 4, 99]);
    kinds_without_dependencies: DependenciesKindWithoutDependencies => |md| {
        outputs(md)[1] = Unknown {
            index: 10,
            dependencies: None,
            dependencies_kind: Some(vec![DependencyKind::Dependent]),
        };
    };
    kinds_shorter: DependenciesKindLength => |md| {
        outputs(md)[0].dependencies_kind = Some(vec![DependencyKind::Dependent]);
    };
    output_not_listed: OutputsMismatch => |md| {
        outputs(md).pop();
    };
    outputs_descending: UnknownsOrder => |md| outputs(md).swap(0, 1);
    derivative_listed_twice: UnknownsOrder => |md| {
        let d = md.model_structure.derivatives[0].clone();
        md.model_structure.derivatives.push(d);
    };
    derivative_without_attribute: DerivativeAttributeMissing => |md| {
        md.model_structure.derivatives.push(unknown(13, &[], None));
    };
    calculated_parameter_not_initial_unknown: InitialUnknownsMismatch => |md| {
        initial_unknowns(md).remove(2);
    };
    exact_output_listed_as_initial_unknown: InitialUnknownsMismatch => |md| {
        initial_unknowns(md).insert(3, unknown(10, &[], None));
    };
    output_depends_on_parameter: DependencyNotKnown => |md| {
        outputs(md)[2].dependencies = Some(vec![2, 4, 5]);
    };
    initial_unknown_depends_on_calculated: DependencyNotKnown => |md| {
        initial_unknowns(md)[2].dependencies = Some(vec![5, 6]);
    };
    dependencies_descending: DependenciesOrder => |md| outputs(md)[2].dependencies = Some(vec![4, 2]);
    initial_unknown_kind_fixed: InitialUnknownKind => |md| {
        initial_unknowns(md)[1].dependencies_kind =
            Some(vec![DependencyKind::Dependent, DependencyKind::Fixed]);
    };
    boolean_output_constant_kind: DependencyKindNonReal => |md| {
        outputs(md)[1] = unknown(10, &[4], Some(&[DependencyKind::Constant]));
    };
    stop_before_start: StopBeforeStart => |md| experiment(md).stop_time = Some(-1.0);
    step_size_zero: StepSize => |md| experiment(md).step_size = Some(0.0);
    tolerance_negative: Tolerance => |md| experiment(md).tolerance = Some(-1e-3);
}

// ---------------------------------------------------------------------------------------------
// Things the validator must accept.
// ---------------------------------------------------------------------------------------------

#[test]
fn aliases_without_a_second_start_are_legal() {
    // y_alias in the base document shares y's value reference; a Boolean may reuse a Real's.
    let md = mutated(|md| {
        md.model_variables.push(sv(
            "b",
            4,
            Some(Causality::Parameter),
            Some(Variability::Fixed),
            None,
            VariableKind::Boolean {
                declared_type: None,
                start: Some(false),
            },
        ));
    });
    assert!(validate(&md).is_empty(), "{}", show(&validate(&md)));
}

#[test]
fn a_real_start_may_be_nan_or_infinite() {
    for s in [f64::NAN, f64::INFINITY] {
        let md = mutated(|md| {
            let arm = var(md, "arm[1].q");
            arm.initial = Some(Initial::Exact);
            set_real(arm, |_, start, _, _| *start = Some(s));
        });
        assert!(validate(&md).is_empty(), "{s}: {}", show(&validate(&md)));
    }
}

/// fmpy 0.3.32's verdicts on these names under `variableNamingConvention="structured"`, measured by
/// running its `_validate_variable_names` on each.
#[test]
fn structured_names_as_fmpy_judges_them() {
    let accepted = [
        "a",
        "_a1",
        "a.b",
        "a.b[1,2].c",
        "der(x)",
        "der(x,2)",
        "der(a.b[1])",
        "'a b'",
        r"'a\'b'",
        r"'a\\b'",
        r"'a\nb'",
        "'a\nb'",
        "'a\"b'",
        r"'a\?b'",
        r"'a\qb'",
        r"'\''",
        r"'a\'",
        "a.'b c'[3]",
        "'a'.b",
        "der(x,02)",
        "x[1].y[2,3]",
        "der('a b',1)",
        "der(x,0)",
        "'a\tb'",
    ];
    let rejected = [
        "1a",
        "a[1, 2]",
        "a[]",
        "a[1]b",
        "der(x, 2)",
        "der(der(x))",
        "der( x)",
        "''",
        "'a'b'",
        "'a\x07b'",
        "'ä'",
        "ä",
        "a..b",
        ".a",
        "a.",
        "a b",
        "",
        "der(x,)",
        "a[-1]",
        "'a`b'",
        "a.1b",
        "DER(x)",
        "der (x)",
        "der(x)y",
        "x[1][2]",
        "'a\x0bb'",
    ];
    for (names, legal) in [(&accepted[..], true), (&rejected[..], false)] {
        for name in names {
            let md = mutated(|md| var(md, "arm[1].q").name = (*name).into());
            let problems = validate(&md);
            let flagged = problems.iter().any(|p| p.rule == Rule::NameNotStructured);
            assert_eq!(flagged, !legal, "{name:?}:{}", show(&problems));
        }
    }
}

#[test]
fn several_faults_give_several_problems() {
    let md = mutated(|md| {
        md.guid.clear();
        experiment(md).step_size = Some(-1.0);
        set_real(var(md, "u"), |_, s, _, _| *s = None);
    });
    let mut rules: Vec<Rule> = validate(&md).iter().map(|p| p.rule).collect();
    rules.sort();
    assert_eq!(
        rules,
        vec![Rule::GuidEmpty, Rule::StartMissing, Rule::StepSize]
    );
}

// ---------------------------------------------------------------------------------------------
// Third-party descriptions, read from XML.
// ---------------------------------------------------------------------------------------------

/// What pythonfmu 0.7.0 writes for a small slave (two Real inputs, three parameters, one output); only
/// its list of log categories is shortened.
const PYTHONFMU_ADDER: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Adder" guid="a5404b40-f70d-11f1-a75c-02fc00000001" generationTool="PythonFMU 0.7.0" generationDateAndTime="2026-12-13T15:55:40+00:00" variableNamingConvention="structured" description="adds" author="test">
	<CoSimulation needsExecutionTool="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canSerializeFMUstate="false" modelIdentifier="Adder" canNotUseMemoryManagementFunctions="true"/>
	<LogCategories>
		<Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
		<Category name="logAll" description="Log all messages."/>
	</LogCategories>
	<ModelVariables>
		<ScalarVariable name="a" valueReference="0" causality="input">
			<Real start="1"/>
		</ScalarVariable>
		<ScalarVariable name="b" valueReference="1" causality="input">
			<Real start="2"/>
		</ScalarVariable>
		<ScalarVariable name="gain" valueReference="2" causality="parameter" variability="tunable">
			<Integer start="3"/>
		</ScalarVariable>
		<ScalarVariable name="on" valueReference="3" causality="parameter" variability="fixed">
			<Boolean start="true"/>
		</ScalarVariable>
		<ScalarVariable name="tag" valueReference="4" causality="parameter" variability="fixed">
			<String start="x"/>
		</ScalarVariable>
		<ScalarVariable name="c" valueReference="5" causality="output">
			<Real/>
		</ScalarVariable>
	</ModelVariables>
	<ModelStructure>
		<Outputs>
			<Unknown index="6"/>
		</Outputs>
	</ModelStructure>
</fmiModelDescription>
"#;

/// fmpy 0.3.32 reports exactly one problem for this file: "ModelStructure/InitialUnknowns does not
/// contain the expected set of variables. Expected {c} but was {}."
#[test]
fn pythonfmu_description_lacks_its_initial_unknowns_as_fmpy_says() {
    let md = from_str(PYTHONFMU_ADDER).unwrap();
    let problems = validate(&md);
    assert_eq!(problems.len(), 1, "{}", show(&problems));
    assert_eq!(problems[0].rule, Rule::InitialUnknownsMismatch);
    assert!(
        problems[0].message.contains("expected {c} but was {}"),
        "{}",
        problems[0]
    );
}

#[test]
fn pythonfmu_description_with_initial_unknowns_is_valid() {
    let xml = PYTHONFMU_ADDER.replace(
        "</Outputs>",
        "</Outputs>\n\t\t<InitialUnknowns>\n\t\t\t<Unknown index=\"6\" dependencies=\"1 2\"/>\n\t\t</InitialUnknowns>",
    );
    let problems = validate(&from_str(&xml).unwrap());
    assert!(problems.is_empty(), "{}", show(&problems));
}

/// The base document survives the writer and the reader, and stays valid.
#[test]
fn the_rich_document_is_valid_after_a_round_trip() {
    let md = from_str(&to_string(&base())).unwrap();
    let problems = validate(&md);
    assert!(problems.is_empty(), "{}", show(&problems));
}

#[test]
fn every_rule_names_where_it_comes_from() {
    use model_description::validate::Origin;
    for rule in Rule::ALL {
        assert!(!rule.origins().is_empty(), "{rule}");
    }
    assert_eq!(Rule::InitialUnknownsMismatch.origins(), &[Origin::Fmpy]);
    assert_eq!(Rule::AliasStart.origins(), &[Origin::Fmil]);
    assert_eq!(Rule::StepSize.origins(), &[Origin::Standard]);
}
