//! The root element, the interfaces, annotations and the DefaultExperiment.

use quick_xml::events::Event;
use quick_xml::Reader;

use super::{Problem, Rule};
use crate::{CommonCapabilities, DefaultExperiment, ModelDescription, ToolAnnotation};

pub(super) fn check(md: &ModelDescription, out: &mut Vec<Problem>) {
    check_root(md, out);
    check_interfaces(md, out);
    if md.model_variables.is_empty() {
        out.push(Problem::new(
            Rule::EmptyElement,
            Some("ModelVariables"),
            "<ModelVariables> needs at least one <ScalarVariable>",
        ));
    }
    check_tools(&md.vendor_annotations, "VendorAnnotations", out);
    for v in &md.model_variables {
        check_tools(&v.annotations, &v.name, out);
    }
    if let Some(de) = &md.default_experiment {
        check_default_experiment(de, out);
    }
}

fn check_root(md: &ModelDescription, out: &mut Vec<Problem>) {
    if md.fmi_version != "2.0" {
        out.push(Problem::new(
            Rule::FmiVersion,
            None,
            format!("fmiVersion is \"{}\", must be \"2.0\"", md.fmi_version),
        ));
    }
    if md.guid.trim().is_empty() {
        out.push(Problem::new(Rule::GuidEmpty, None, "guid is empty"));
    }
    if md.model_name.trim().is_empty() {
        out.push(Problem::new(
            Rule::ModelNameEmpty,
            None,
            "modelName is empty",
        ));
    }
    if let Some(t) = &md.generation_date_and_time {
        if !is_xsd_date_time(t) {
            out.push(Problem::new(
                Rule::DateTime,
                None,
                format!(
                    "generationDateAndTime \"{t}\" is not an xs:dateTime (YYYY-MM-DDThh:mm:ss)"
                ),
            ));
        }
    }
}

fn check_interfaces(md: &ModelDescription, out: &mut Vec<Problem>) {
    let me = md
        .model_exchange
        .as_ref()
        .map(|m| ("ModelExchange", &m.common));
    let cs = md
        .co_simulation
        .as_ref()
        .map(|c| ("CoSimulation", &c.common));
    if me.is_none() && cs.is_none() {
        out.push(Problem::new(
            Rule::NoInterface,
            None,
            "neither <ModelExchange> nor <CoSimulation> is present",
        ));
    }
    for (element, common) in me.into_iter().chain(cs) {
        check_common(element, common, out);
    }
}

fn check_common(element: &str, common: &CommonCapabilities, out: &mut Vec<Problem>) {
    if !is_c_identifier(&common.model_identifier) {
        out.push(Problem::new(
            Rule::ModelIdentifier,
            Some(element),
            format!(
                "modelIdentifier \"{}\" is not a C identifier ([A-Za-z_][A-Za-z0-9_]*)",
                common.model_identifier
            ),
        ));
    }
    if common.source_files.as_ref().is_some_and(Vec::is_empty) {
        out.push(Problem::new(
            Rule::EmptyElement,
            Some(&format!("{element}/SourceFiles")),
            "<SourceFiles> needs at least one <File>",
        ));
    }
}

/// `[A-Za-z_][A-Za-z0-9_]*`.
fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn check_tools(tools: &[ToolAnnotation], owner: &str, out: &mut Vec<Problem>) {
    for tool in tools {
        if let Err(why) = check_tool_content(&tool.content) {
            out.push(Problem::new(
                Rule::ToolContent,
                Some(&format!("{owner}/Tool[{}]", tool.name)),
                why,
            ));
        }
    }
}

/// The XSD gives `<Tool>` an `xs:any` with `minOccurs="0"` (and the default `maxOccurs="1"`) in an
/// element-only content model: at most one child element, only whitespace beside it.
fn check_tool_content(content: &str) -> Result<(), String> {
    let mut reader = Reader::from_str(content);
    let mut depth = 0usize;
    let mut elements = 0usize;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("content is not well-formed XML: {e}"))?;
        let top = depth == 0;
        match event {
            Event::Eof if depth > 0 => return Err("content has an unclosed element".into()),
            Event::Eof => break,
            Event::Start(_) => {
                elements += usize::from(top);
                depth += 1;
            }
            Event::End(_) => depth = depth.saturating_sub(1),
            Event::Empty(_) => elements += usize::from(top),
            Event::Text(t) if top && !t.trim_ascii().is_empty() => {
                return Err("character data is not allowed directly in <Tool>".into());
            }
            Event::CData(_) | Event::GeneralRef(_) if top => {
                return Err("character data is not allowed directly in <Tool>".into());
            }
            _ => {}
        }
    }
    if elements > 1 {
        return Err(format!(
            "<Tool> holds {elements} elements, the schema allows one"
        ));
    }
    Ok(())
}

fn check_default_experiment(de: &DefaultExperiment, out: &mut Vec<Problem>) {
    let subject = Some("DefaultExperiment");
    let values = [
        ("startTime", de.start_time),
        ("stopTime", de.stop_time),
        ("tolerance", de.tolerance),
        ("stepSize", de.step_size),
    ];
    for (attr, value) in values {
        if let Some(x) = value.filter(|x| !x.is_finite()) {
            out.push(Problem::new(
                Rule::NotFinite,
                subject,
                format!("{attr} is {x}"),
            ));
        }
    }
    let finite = |x: Option<f64>| x.filter(|x| x.is_finite());
    if let (Some(start), Some(stop)) = (finite(de.start_time), finite(de.stop_time)) {
        if stop < start {
            out.push(Problem::new(
                Rule::StopBeforeStart,
                subject,
                format!("stopTime {stop} is before startTime {start}"),
            ));
        }
    }
    if let Some(h) = finite(de.step_size).filter(|h| *h <= 0.0) {
        out.push(Problem::new(
            Rule::StepSize,
            subject,
            format!("stepSize {h} is not > 0"),
        ));
    }
    if let Some(tol) = finite(de.tolerance).filter(|t| *t <= 0.0) {
        out.push(Problem::new(
            Rule::Tolerance,
            subject,
            format!("tolerance {tol} is not > 0"),
        ));
    }
}

/// The lexical space of `xs:dateTime` as libxml2 checks it (the cases of the unit test below were run
/// through lxml): `-?YYYY-MM-DDThh:mm:ss(.s+)?` with an
/// optional `Z` or `±hh:mm`, a day that exists in its month, and `24:00:00` as the only hour 24.
fn is_xsd_date_time(s: &str) -> bool {
    let s = s.strip_prefix('-').unwrap_or(s);
    let Some((date, time)) = s.split_once('T') else {
        return false;
    };
    let mut date_parts = date.split('-');
    let (Some(y), Some(m), Some(d), None) = (
        date_parts.next(),
        date_parts.next(),
        date_parts.next(),
        date_parts.next(),
    ) else {
        return false;
    };
    let year_ok = y.len() >= 4 && (y.len() == 4 || !y.starts_with('0'));
    let (Some(year), Some(month), Some(day)) = (digits(y, y.len()), digits(m, 2), digits(d, 2))
    else {
        return false;
    };
    year_ok
        && year != 0
        && (1..=12).contains(&month)
        && day >= 1
        && day <= days_in_month(year, month)
        && is_time(time)
}

fn is_time(t: &str) -> bool {
    let (clock, zone) = split_zone(t);
    if !zone.is_empty() && zone != "Z" && !is_zone_offset(zone) {
        return false;
    }
    let (hms, fraction) = match clock.split_once('.') {
        Some((hms, f)) => (hms, Some(f)),
        None => (clock, None),
    };
    if fraction.is_some_and(|f| f.is_empty() || !f.bytes().all(|b| b.is_ascii_digit())) {
        return false;
    }
    let mut parts = hms.split(':');
    let (Some(h), Some(m), Some(sec), None) =
        (parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return false;
    };
    match (digits(h, 2), digits(m, 2), digits(sec, 2)) {
        (Some(24), Some(0), Some(0)) => fraction.is_none_or(|f| f.bytes().all(|b| b == b'0')),
        (Some(h), Some(m), Some(s)) => h < 24 && m < 60 && s < 60,
        _ => false,
    }
}

/// Splits `hh:mm:ss[.f]` from its time zone suffix (`Z`, `+hh:mm`, `-hh:mm` or nothing).
fn split_zone(t: &str) -> (&str, &str) {
    if let Some(clock) = t.strip_suffix('Z') {
        return (clock, "Z");
    }
    match t.rfind(['+', '-']) {
        Some(i) => t.split_at(i),
        None => (t, ""),
    }
}

fn is_zone_offset(zone: &str) -> bool {
    let Some(hm) = zone.strip_prefix(['+', '-']) else {
        return false;
    };
    match hm.split_once(':') {
        Some((h, m)) => match (digits(h, 2), digits(m, 2)) {
            (Some(h), Some(m)) => (h < 14 && m < 60) || (h == 14 && m == 0),
            _ => false,
        },
        None => false,
    }
}

/// `s` as a number when it is exactly `len` ASCII digits.
fn digits(s: &str, len: usize) -> Option<u64> {
    if s.len() != len || len == 0 || !s.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    s.parse().ok()
}

fn days_in_month(year: u64, month: u64) -> u64 {
    let leap = (year.is_multiple_of(4) && !year.is_multiple_of(100)) || year.is_multiple_of(400);
    match month {
        2 if leap => 29,
        2 => 28,
        4 | 6 | 9 | 11 => 30,
        _ => 31,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn date_times_as_libxml2_reads_them() {
        for ok in [
            "2024-01-01T00:00:00Z",
            "2024-01-01T00:00:00",
            "2024-02-29T23:59:59.125+01:00",
            "2000-02-29T24:00:00",
            "12024-01-01T00:00:00-14:00",
            "-2024-01-01T00:00:00",
        ] {
            assert!(is_xsd_date_time(ok), "{ok}");
        }
        for bad in [
            "2024-01-01",
            "2023-02-29T00:00:00",
            "2024-13-01T00:00:00",
            "2024-01-01T25:00:00",
            "2024-01-01T00:00",
            "2024-01-01T00:00:00.",
            "2024-01-01T00:00:00+15:00",
            "24-01-01T00:00:00",
            "2024-1-01T00:00:00",
            "2024-01-01 00:00:00",
            "0000-01-01T00:00:00",
            "02024-01-01T00:00:00",
            "2024-01-01T24:00:00.5",
            "2024-01-01T00:00:60",
            " 2024-01-01T00:00:00",
            "2024-01-01T00:00:00+14:30",
            "2024-01-01T00:00:00+1:00",
        ] {
            assert!(!is_xsd_date_time(bad), "{bad}");
        }
    }

    #[test]
    fn c_identifiers() {
        assert!(is_c_identifier("InputShaper_2"));
        assert!(is_c_identifier("_x"));
        assert!(!is_c_identifier(""));
        assert!(!is_c_identifier("2x"));
        assert!(!is_c_identifier("a-b"));
        assert!(!is_c_identifier("a b"));
    }
}
