//! What the reader makes of whole SSDs: sources, nested systems, parameter connectors.
#![allow(clippy::unwrap_used, clippy::indexing_slicing)]

use super::*;

#[test]
fn component_sources_are_uri_references() {
    assert_eq!(
        source_path("resources/a%20b.fmu"),
        PathBuf::from("resources/a b.fmu")
    );
    assert_eq!(
        source_path("file:///tmp/x.fmu"),
        PathBuf::from("///tmp/x.fmu")
    );
    assert_eq!(
        source_path("file://localhost/tmp/x.fmu"),
        PathBuf::from("/tmp/x.fmu")
    );
    assert_eq!(source_path("100%.fmu"), PathBuf::from("100%.fmu"));
    assert_eq!(
        Path::new("/base").join(source_path("file:///tmp/x.fmu")),
        PathBuf::from("/tmp/x.fmu")
    );
}

/// A root with a component and Outer { k, Inner { m } }; Outer binds "k.mode" and "Inner.m.mode".
const NESTED: &str = r#"<ssd:SystemStructureDescription xmlns:ssd="x" xmlns:ssc="y" xmlns:ssv="z" version="1.0" name="n">
<ssd:System name="root">
 <ssd:Connectors><ssd:Connector name="x" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>
 <ssd:Elements>
  <ssd:Component name="top" source="top.fmu"/>
  <ssd:System name="Outer">
   <ssd:Connectors><ssd:Connector name="in" kind="input"/></ssd:Connectors>
   <ssd:Elements>
<ssd:Component name="k" source="sub/k.fmu"/>
<ssd:System name="Inner"><ssd:Elements><ssd:Component name="m" source="m.fmu"/></ssd:Elements></ssd:System>
   </ssd:Elements>
   <ssd:Connections><ssd:Connection startElement="" startConnector="in" endElement="k" endConnector="u"/></ssd:Connections>
   <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
<ssv:Parameter name="k.mode"><ssv:Integer value="1"/></ssv:Parameter>
<ssv:Parameter name="Inner.m.mode"><ssv:Integer value="2"/></ssv:Parameter>
   </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
  </ssd:System>
 </ssd:Elements>
 <ssd:Connections>
  <ssd:Connection startConnector="x" endElement="Outer" endConnector="in"><ssc:LinearTransformation factor="2"/></ssd:Connection>
  <ssd:Connection startElement="top" startConnector="y" endElement="Outer" endConnector="in"/>
 </ssd:Connections>
</ssd:System>
</ssd:SystemStructureDescription>"#;

#[test]
fn nested_systems_flatten_into_dotted_components_bindings_and_connections() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("n.ssd");
    std::fs::write(&path, NESTED).unwrap();
    let e = read_ssd(&path).err().unwrap().to_string();
    // Outer.in is driven twice (from x and from top.y): one problem, at the inner connection.
    assert!(
        e.contains("1 problem(s)")
            && e.contains(
                "n.ssd:12: connector \"in\" of system \"Outer\" is driven by 2 connections ("
            ),
        "{e}"
    );
    std::fs::write(&path, NESTED.replace(r#"<ssd:Connection startElement="top" startConnector="y" endElement="Outer" endConnector="in"/>"#, "")).unwrap();
    let s = read_ssd(&path).unwrap();
    let names: Vec<&str> = s.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["top", "Outer.k", "Outer.Inner.m"]);
    assert_eq!(s.components[1].source, dir.path().join("sub/k.fmu"));
    assert_eq!(s.connectors.len(), 1);
    let c = &s.connections[0];
    assert_eq!(
        (c.start_element.as_str(), c.start_connector.as_str()),
        ("", "x")
    );
    assert_eq!(
        (c.end_element.as_str(), c.end_connector.as_str()),
        ("Outer.k", "u")
    );
    assert_eq!(
        c.transformation,
        Some(crate::system::Transformation::Linear {
            factor: 2.0,
            offset: 0.0
        })
    );
    let starts: Vec<(&str, &str)> = s
        .start_values
        .iter()
        .map(|v| (v.element.as_str(), v.variable.as_str()))
        .collect();
    assert_eq!(starts, [("Outer.k", "mode"), ("Outer.Inner", "m.mode")]);
    assert_eq!(
        s.split_qualified("Outer.Inner.m.mode")
            .map(|(i, v)| (i, v.to_owned())),
        Some((2, "mode".to_owned()))
    );
}

#[test]
fn parameter_connectors_their_values_and_links_are_read_apart_from_signals() {
    let text = r#"<ssd:SystemStructureDescription xmlns:ssd="x" xmlns:ssc="y" xmlns:ssv="z" version="1.0" name="n">
<ssd:System name="root">
 <ssd:Connectors><ssd:Connector name="world" kind="parameter"><ssc:String/></ssd:Connector></ssd:Connectors>
 <ssd:Elements>
  <ssd:Component name="top" source="top.fmu"/>
  <ssd:System name="Outer">
   <ssd:Connectors><ssd:Connector name="world" kind="parameter"/></ssd:Connectors>
   <ssd:Elements><ssd:Component name="k" source="k.fmu"/></ssd:Elements>
   <ssd:Connections><ssd:Connection startConnector="world" endElement="k" endConnector="world"/></ssd:Connections>
   <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
<ssv:Parameter name="world"><ssv:String value="inner.json"/></ssv:Parameter>
   </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
  </ssd:System>
 </ssd:Elements>
 <ssd:Connections>
  <ssd:Connection startConnector="world" endElement="top" endConnector="world"/>
  <ssd:Connection startElement="top" startConnector="y" endElement="Outer.k" endConnector="u"/>
 </ssd:Connections>
 <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
  <ssv:Parameter name="world"><ssv:String value="a.json"/></ssv:Parameter>
  <ssv:Parameter name="Outer.world"><ssv:String value="b.json"/></ssv:Parameter>
  <ssv:Parameter name="top.mode"><ssv:Integer value="1"/></ssv:Parameter>
 </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
</ssd:System>
</ssd:SystemStructureDescription>"#;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.ssd");
    std::fs::write(&path, text).unwrap();
    let s = read_ssd(&path).unwrap();
    let names: Vec<String> = s.parameters.iter().map(|p| p.qualified()).collect();
    assert_eq!(names, ["world", "Outer.world"]);
    let values: Vec<(&str, &str, usize, usize)> = s
        .parameter_values
        .iter()
        .map(|v| {
            (
                v.parameter.as_str(),
                v.value.as_str(),
                v.depth,
                v.origin.line,
            )
        })
        .collect();
    assert_eq!(
        values,
        [
            ("Outer.world", "inner.json", 1, 11),
            ("world", "a.json", 0, 20),
            ("Outer.world", "b.json", 0, 21)
        ]
    );
    let links: Vec<(&str, &str, &str)> = s
        .parameter_links
        .iter()
        .map(|l| {
            (
                l.from.as_str(),
                l.to_element.as_str(),
                l.to_connector.as_str(),
            )
        })
        .collect();
    assert_eq!(
        links,
        [
            ("Outer.world", "Outer.k", "world"),
            ("world", "top", "world")
        ]
    );
    assert_eq!(s.connections.len(), 1, "{:?}", s.connections);
    assert_eq!(s.start_values.len(), 1);
    assert_eq!(
        (
            s.start_values[0].element.as_str(),
            s.start_values[0].variable.as_str()
        ),
        ("top", "mode")
    );
}
