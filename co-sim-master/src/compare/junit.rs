//! The comparison as JUnit XML, the format CI systems (GitLab, Jenkins, GitHub test reporters) show:
//! one test case per signal, a failure element for each signal outside its tube.

use super::SignalReport;

/// A `<testsuite>` of one test case per signal; `suite` names it (the result file).
pub fn junit(suite: &str, reports: &[SignalReport]) -> String {
    let failures = reports.iter().filter(|r| !r.passed()).count();
    let mut xml = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuite name=\"{}\" tests=\"{}\" failures=\"{failures}\" errors=\"0\">\n",
        escape(suite),
        reports.len()
    );
    for r in reports {
        let name = escape(&r.name);
        if r.passed() {
            xml.push_str(&format!(
                "  <testcase classname=\"{}\" name=\"{name}\"/>\n",
                escape(suite)
            ));
        } else {
            let message = escape(&r.to_string());
            xml.push_str(&format!(
                "  <testcase classname=\"{}\" name=\"{name}\">\n    <failure message=\"{message}\">{message}</failure>\n  </testcase>\n",
                escape(suite)
            ));
        }
    }
    xml.push_str("</testsuite>\n");
    xml
}

/// Text for an XML attribute or element (quick-xml's escaping, as the SSP reader's crate).
fn escape(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}
