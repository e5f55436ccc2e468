//! `documentation/index.html` of an FMU, generated from its model description: a readable table of
//! every variable (causality, variability, unit, start, description) and the model's capabilities.

use std::fmt::Write;

use model_description::{Initial, ModelDescription, VariableKind};

/// The page for `md`; every text taken from the description is HTML-escaped.
pub fn index_html(md: &ModelDescription) -> String {
    let title = escape(&md.model_name);
    let mut page = String::new();
    page.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    let _ = writeln!(page, "<title>{title}</title>");
    page.push_str(STYLE);
    page.push_str("</head>\n<body>\n");
    let _ = writeln!(page, "<h1>{title}</h1>");
    if let Some(d) = &md.description {
        let _ = writeln!(page, "<p>{}</p>", escape(d));
    }
    facts(&mut page, md);
    variables(&mut page, md);
    page.push_str("</body>\n</html>\n");
    page
}

const STYLE: &str = "<style>\nbody { font-family: sans-serif; margin: 2em; }\n\
table { border-collapse: collapse; }\nth, td { border: 1px solid #999; padding: 0.2em 0.6em; \
text-align: left; vertical-align: top; }\nth { background: #eee; }\n</style>\n";

fn facts(page: &mut String, md: &ModelDescription) {
    let mut rows: Vec<(&str, String)> = vec![
        ("FMI version", md.fmi_version.clone()),
        ("GUID", md.guid.clone()),
    ];
    if let Some(cs) = &md.co_simulation {
        rows.push((
            "Co-Simulation model identifier",
            cs.common.model_identifier.clone(),
        ));
        let flag = |b: Option<bool>| b.unwrap_or(false).to_string();
        rows.push((
            "canGetAndSetFMUstate",
            flag(cs.common.can_get_and_set_fmu_state),
        ));
        rows.push((
            "canSerializeFMUstate",
            flag(cs.common.can_serialize_fmu_state),
        ));
    }
    let optional = [
        ("Version", &md.version),
        ("Author", &md.author),
        ("License", &md.license),
        ("Generation tool", &md.generation_tool),
    ];
    for (name, value) in optional {
        if let Some(v) = value {
            rows.push((name, v.clone()));
        }
    }
    if let Some(de) = &md.default_experiment {
        let num = |x: Option<f64>| x.map_or_else(|| "-".to_string(), |x| x.to_string());
        let text = format!(
            "start {} s, stop {} s, step {} s, tolerance {}",
            num(de.start_time),
            num(de.stop_time),
            num(de.step_size),
            num(de.tolerance)
        );
        rows.push(("Default experiment", text));
    }
    page.push_str("<table>\n");
    for (name, value) in rows {
        let _ = writeln!(
            page,
            "<tr><th>{}</th><td>{}</td></tr>",
            escape(name),
            escape(&value)
        );
    }
    page.push_str("</table>\n");
}

fn variables(page: &mut String, md: &ModelDescription) {
    let _ = writeln!(page, "<h2>Variables ({})</h2>", md.model_variables.len());
    page.push_str(
        "<table>\n<tr><th>Name</th><th>Value reference</th><th>Type</th><th>Causality</th>\
<th>Variability</th><th>Initial</th><th>Unit</th><th>Start</th><th>Description</th></tr>\n",
    );
    for v in &md.model_variables {
        let cells = [
            v.name.clone(),
            v.value_reference.to_string(),
            format!("{:?}", v.kind.base_type()),
            v.causality().xml_name().to_string(),
            v.variability().xml_name().to_string(),
            v.resolved_initial()
                .map_or("", Initial::xml_name)
                .to_string(),
            md.real_unit(v).unwrap_or_default().to_owned(),
            start(&v.kind),
            v.description.clone().unwrap_or_default(),
        ];
        page.push_str("<tr>");
        for cell in cells {
            let _ = write!(page, "<td>{}</td>", escape(&cell));
        }
        page.push_str("</tr>\n");
    }
    page.push_str("</table>\n");
}

fn start(kind: &VariableKind) -> String {
    match kind {
        VariableKind::Real { start, .. } => start.map(|x| x.to_string()),
        VariableKind::Integer { start, .. } | VariableKind::Enumeration { start, .. } => {
            start.map(|x| x.to_string())
        }
        VariableKind::Boolean { start, .. } => start.map(|x| x.to_string()),
        VariableKind::String { start, .. } => start.as_ref().map(|s| format!("\"{s}\"")),
    }
    .unwrap_or_default()
}

/// Escapes text for HTML element content and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
#[allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod tests {
    use super::*;
    use model_description::{Causality, CoSimulation, RealAttributes, ScalarVariable, Variability};

    fn real(
        name: &str,
        causality: Causality,
        unit: Option<&str>,
        start: Option<f64>,
    ) -> ScalarVariable {
        ScalarVariable {
            name: name.to_string(),
            value_reference: 7,
            description: Some("speed <limit> & \"bound\"".to_string()),
            causality: Some(causality),
            variability: Some(Variability::Fixed),
            initial: None,
            can_handle_multiple_set_per_time_instant: None,
            kind: VariableKind::Real {
                declared_type: None,
                attributes: RealAttributes {
                    unit: unit.map(str::to_string),
                    ..Default::default()
                },
                start,
                derivative: None,
                reinit: None,
            },
            annotations: Vec::new(),
        }
    }

    #[test]
    fn the_table_shows_every_column_and_escapes_text() {
        let mut md = ModelDescription {
            fmi_version: "2.0".into(),
            model_name: "A<B>".into(),
            guid: "{g}".into(),
            co_simulation: Some(CoSimulation::default()),
            ..Default::default()
        };
        md.model_variables
            .push(real("V", Causality::Parameter, Some("m/s"), Some(1.5)));
        let html = index_html(&md);
        assert!(html.contains("<title>A&lt;B&gt;</title>"), "{html}");
        assert!(html.contains(
            "<tr><td>V</td><td>7</td><td>Real</td><td>parameter</td><td>fixed</td><td>exact</td>\
<td>m/s</td><td>1.5</td><td>speed &lt;limit&gt; &amp; &quot;bound&quot;</td></tr>"
        ), "{html}");
        assert!(!html.contains("<limit>"));
    }

    #[test]
    fn escape_covers_the_five_special_characters() {
        assert_eq!(
            escape(r#"<a href='x'>&"#),
            "&lt;a href=&#39;x&#39;&gt;&amp;"
        );
    }
}
