//! The closed loop of issue 4 as an SSP 1.0 system: `dist/ClosedLoop/ClosedLoop.ssd`, generated from
//! the interface's signal lists (`acts_interface::signals`), never written by hand.
//!
//! Two components, sources relative to the .ssd (`../CablePlant.fmu`, `../SharedController.fmu`):
//! every measured-state signal plant -> controller, every actuator command controller -> plant.
//! Parameter bindings state the system both FMUs describe: the plant starts in equilibrium
//! (`start.hover_attitude`: quadrotors tilted along their static hover thrust, cables taut), and both
//! read the same obstacle world from their resources ([`WORLD`]: obstacles and start pose). These
//! are the FMUs' defaults too (docs/interface.md, "World and start"); the bindings keep the
//! system explicit.
//!
//! The world is given once, for both: in `ClosedLoop.ssv` beside the .ssd ([`ssv`]), which each
//! component binds (`<ssd:ParameterBinding source="ClosedLoop.ssv"/>`). SSP's own form for "one
//! value, several components" (a `kind="parameter"` connector on the system, bound at the system and
//! connected to both components) is read by our master, but libcosim (libcosimpy 0.0.6) refuses
//! the whole file on the first connection without startElement ("No such node
//! (<xmlattr>.startElement)") and ignores system-level connectors and bindings; a shared `.ssv`
//! is the form both read as one value. libcosim applies only a component's first ParameterBinding,
//! so the shared one comes first on each component: libcosim then gives both the same world and
//! leaves the plant's `start.hover_attitude` at its FMU default (true, the value bound here).
//! Our master refuses a run whose connected components start with different worlds (a
//! SharedParameter in the FMUs' descriptions), whatever bound or `--set` them.
//!
//! The DefaultExperiment carries the step in libcosim's annotation (osp:Algorithm/osp:FixedStepAlgorithm),
//! which `cosim` and libcosim read.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use acts_interface::disturbances::{self, Schedule};
use acts_interface::{signals, M};

use crate::Result;

/// Component names: the CSV columns are `plant.<variable>` and `controller.<variable>`.
pub const PLANT: &str = "plant";
pub const CONTROLLER: &str = "controller";
/// The world both FMUs read (interface/worlds, shipped in both FMUs' resources): the paper's
/// translation task, starting at rest at (15, 0, 4), the obstacles 5 m away or more.
pub const WORLD: &str = acts_interface::world::DEFAULT_WORLD;
/// The name of the parameter both FMUs read the obstacle world from.
pub const WORLD_PARAMETER: &str = "world";
/// The parameter file both components bind, beside the .ssd.
pub const SSV_FILE: &str = "ClosedLoop.ssv";
/// Communication step h (s): the controller's sample time T and the plant's nominal step.
pub const STEP: f64 = 0.002;
/// Simulated time of the scripted run (s).
pub const STOP_TIME: f64 = 20.0;

/// Where the system goes: `dist/ClosedLoop/ClosedLoop.ssd`.
pub fn ssd_path(dist_dir: &Path) -> PathBuf {
    dist_dir.join("ClosedLoop").join("ClosedLoop.ssd")
}

/// Where the parameters both components bind go: `dist/ClosedLoop/ClosedLoop.ssv`.
pub fn ssv_path(dist_dir: &Path) -> PathBuf {
    dist_dir.join("ClosedLoop").join(SSV_FILE)
}

/// Writes the system and the parameters it binds next to the FMUs in `dist_dir`; returns the
/// system's path.
pub fn write(dist_dir: &Path) -> Result<PathBuf> {
    let path = ssd_path(dist_dir);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(ssv_path(dist_dir), ssv())?;
    std::fs::write(&path, ssd())?;
    Ok(path)
}

/// Where the disturbance script goes: `dist/ClosedLoop/disturbances-d1-d4.csv`.
pub fn disturbances_path(dist_dir: &Path) -> PathBuf {
    dist_dir.join("ClosedLoop").join("disturbances-d1-d4.csv")
}

/// Writes the input table of the paper's robustness test (Section 5.2, D1-D4: forces on the plant's
/// payload and quadrotors, `acts_interface::disturbances`) beside the system; returns its path.
pub fn write_disturbances(dist_dir: &Path) -> Result<PathBuf> {
    let path = disturbances_path(dist_dir);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let schedule = Schedule::paper(M, disturbances::SEED);
    std::fs::write(&path, schedule.input_csv(PLANT))?;
    Ok(path)
}

/// One connector or connection end: name, unit and SSP type (`Real`, `Integer`, `Boolean`).
pub(crate) struct Port {
    pub name: String,
    pub unit: &'static str,
    pub ty: &'static str,
}

impl Port {
    pub fn real(name: impl Into<String>, unit: &'static str) -> Port {
        Port {
            name: name.into(),
            unit,
            ty: "Real",
        }
    }

    pub fn of(name: impl Into<String>, ty: &'static str) -> Port {
        Port {
            name: name.into(),
            unit: "",
            ty,
        }
    }
}

/// The interface's signals as Real ports.
pub(crate) fn ports(list: Vec<signals::Signal>) -> Vec<Port> {
    list.into_iter()
        .map(|s| Port::real(s.name, s.unit))
        .collect()
}

/// The SystemStructureDescription, deterministic (same interface, same bytes).
pub fn ssd() -> String {
    let measured = ports(signals::measured_state(M));
    let commands = ports(signals::actuator_commands(M));
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(
        "<!-- Generated by `cargo xtask dist` (xtask/src/closed_loop.rs) from acts_interface::signals: do not edit. -->\n",
    );
    x.push_str(
        "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\" \
         version=\"1.0\" name=\"ClosedLoop\">\n",
    );
    x.push_str("  <ssd:System name=\"ClosedLoop\" description=\"SharedController.fmu holding CablePlant.fmu (Masone and Stegagno, JIRS 2021)\">\n");
    x.push_str("    <ssd:Elements>\n");
    component(
        &mut x,
        PLANT,
        "../CablePlant.fmu",
        &[(&measured, "output"), (&commands, "input")],
        &[("start.hover_attitude", "Boolean", "true")],
        Some(SSV_FILE),
    );
    component(
        &mut x,
        CONTROLLER,
        "../SharedController.fmu",
        &[(&measured, "input"), (&commands, "output")],
        &[],
        Some(SSV_FILE),
    );
    x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    connections(&mut x, &measured, PLANT, CONTROLLER);
    connections(&mut x, &commands, CONTROLLER, PLANT);
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    default_experiment(&mut x, STOP_TIME);
    x.push_str("</ssd:SystemStructureDescription>\n");
    x
}

/// The DefaultExperiment, its step in libcosim's annotation (which `cosim` reads too).
pub(crate) fn default_experiment(x: &mut String, stop_time: f64) {
    let _ = write!(
        x,
        "  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{stop_time}\">\n\
         \x20   <ssd:Annotations>\n\
         \x20     <ssc:Annotation type=\"com.opensimulationplatform\">\n\
         \x20       <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{STEP}\"/></osp:Algorithm>\n\
         \x20     </ssc:Annotation>\n\
         \x20   </ssd:Annotations>\n\
         \x20 </ssd:DefaultExperiment>\n"
    );
}

/// The parameters both components bind, each component's first binding: the obstacle world.
pub fn ssv() -> String {
    ssv_for("ClosedLoop")
}

/// The obstacle world every component of `system` that reads it binds first, given once.
pub(crate) fn ssv_for(system: &str) -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(
        &format!("<!-- Generated by `cargo xtask dist` (xtask/src/closed_loop.rs): the obstacle world of the components of {system}.ssd, given once. -->\n"),
    );
    x.push_str("<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"world\">\n");
    let _ = writeln!(
        x,
        "  <ssv:Parameters>\n    <ssv:Parameter name=\"{}\"><ssv:String value=\"{}\"/></ssv:Parameter>\n  </ssv:Parameters>",
        escape(WORLD_PARAMETER),
        escape(WORLD)
    );
    x.push_str("</ssv:ParameterSet>\n");
    x
}

/// A component with its connectors (ports and their kind), the shared parameter file (first:
/// libcosim applies only a component's first binding) and inline parameter values (name, SSV type,
/// value).
pub(crate) fn component(
    x: &mut String,
    name: &str,
    source: &str,
    groups: &[(&Vec<Port>, &str)],
    parameters: &[(&str, &str, &str)],
    shared: Option<&str>,
) {
    let _ = writeln!(
        x,
        "      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" source=\"{source}\">"
    );
    x.push_str("        <ssd:Connectors>\n");
    for (ports, kind) in groups {
        for p in ports.iter() {
            // Dimensionless signals carry no unit in either FMU.
            let unit = match p.unit {
                "" | "1" => String::new(),
                u => format!(" unit=\"{}\"", escape(u)),
            };
            let _ = writeln!(
                x,
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{}{unit}/></ssd:Connector>",
                escape(&p.name),
                p.ty
            );
        }
    }
    x.push_str("        </ssd:Connectors>\n");
    if shared.is_none() && parameters.is_empty() {
        x.push_str("      </ssd:Component>\n");
        return;
    }
    x.push_str("        <ssd:ParameterBindings>\n");
    if let Some(file) = shared {
        let _ = writeln!(
            x,
            "          <ssd:ParameterBinding source=\"{}\"/>",
            escape(file)
        );
    }
    if !parameters.is_empty() {
        x.push_str("          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n");
        let _ = writeln!(
            x,
            "              <ssv:ParameterSet version=\"1.0\" name=\"{name}\">\n                <ssv:Parameters>"
        );
        for (p, ty, value) in parameters {
            let _ = writeln!(
                x,
                "                  <ssv:Parameter name=\"{}\"><ssv:{ty} value=\"{}\"/></ssv:Parameter>",
                escape(p),
                escape(value)
            );
        }
        x.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n");
        x.push_str("            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n");
    }
    x.push_str("        </ssd:ParameterBindings>\n      </ssd:Component>\n");
}

/// One connection per port, the same connector name at both ends.
pub(crate) fn connections(x: &mut String, ports: &[Port], from: &str, to: &str) {
    for p in ports {
        let n = escape(&p.name);
        let _ = writeln!(
            x,
            "      <ssd:Connection startElement=\"{from}\" startConnector=\"{n}\" endElement=\"{to}\" endConnector=\"{n}\"/>"
        );
    }
}

/// One connection between differently named connectors: (element, connector) at both ends.
pub(crate) fn connection(x: &mut String, from: (&str, &str), to: (&str, &str)) {
    let _ = writeln!(
        x,
        "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>",
        from.0,
        escape(from.1),
        to.0,
        escape(to.1)
    );
}

/// XML attribute escaping.
pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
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

    #[test]
    fn every_interface_signal_is_connected_once() {
        let x = ssd();
        let n = x.matches("<ssd:Connection ").count();
        assert_eq!(
            n,
            signals::measured_state(M).len() + signals::actuator_commands(M).len()
        );
        for s in signals::actuator_commands(M) {
            let c = format!(
                "startElement=\"controller\" startConnector=\"{0}\" endElement=\"plant\" endConnector=\"{0}\"",
                s.name
            );
            assert_eq!(x.matches(&c).count(), 1, "{}", s.name);
        }
        assert!(x.contains("baseStepSize=\"0.002\""));
        assert!(x.contains("<ssv:Boolean value=\"true\"/>"));
    }

    #[test]
    fn the_world_is_given_once_and_bound_first_by_both_components() {
        let (x, v) = (ssd(), ssv());
        assert!(!x.contains(WORLD), "the world is not written in the .ssd");
        assert_eq!(
            v.matches(&format!(
                "<ssv:Parameter name=\"{WORLD_PARAMETER}\"><ssv:String value=\"{WORLD}\"/></ssv:Parameter>"
            ))
            .count(),
            1
        );
        for name in [PLANT, CONTROLLER] {
            let at = x.find(&format!("<ssd:Component name=\"{name}\"")).unwrap();
            let bindings = &x[at..][..x[at..].find("</ssd:Component>").unwrap()];
            let list = &bindings[bindings.find("<ssd:ParameterBindings>").unwrap()..];
            let first = list["<ssd:ParameterBindings>".len()..].trim_start();
            assert!(
                first.starts_with(&format!("<ssd:ParameterBinding source=\"{SSV_FILE}\"/>")),
                "{name}: libcosim applies only the first binding"
            );
        }
        assert_eq!(v, ssv(), "deterministic");
    }

    #[test]
    fn generation_is_deterministic() {
        assert_eq!(ssd(), ssd());
    }
}
