//! SSD text builders for system tests: the document head with the SSP and OSP namespaces, a
//! DefaultExperiment with libcosim's base step, components and connections.

use std::path::Path;

/// The document head (the caller closes `</ssd:SystemStructureDescription>`).
pub const HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="test"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
"#;

pub fn experiment(stop: f64, step: f64) -> String {
    format!(
        r#"  <ssd:DefaultExperiment startTime="0" stopTime="{stop}">
    <ssd:Annotations><ssc:Annotation type="com.opensimulationplatform">
      <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{step}"/></osp:Algorithm>
    </ssc:Annotation></ssd:Annotations>
  </ssd:DefaultExperiment>
"#
    )
}

pub fn component(name: &str, source: &Path, extra: &str) -> String {
    format!(
        "<ssd:Component name=\"{name}\" source=\"{}\">{extra}</ssd:Component>\n",
        source.display()
    )
}

/// A connection "a.x" -> "b.y"; an end without a dot is a connector of the enclosing system.
pub fn connection(from: &str, to: &str, extra: &str) -> String {
    let attrs = |which: &str, end: &str| match end.split_once('.') {
        Some((e, c)) => format!("{which}Element=\"{e}\" {which}Connector=\"{c}\""),
        None => format!("{which}Connector=\"{end}\""),
    };
    format!(
        "<ssd:Connection {} {}>{extra}</ssd:Connection>\n",
        attrs("start", from),
        attrs("end", to)
    )
}
