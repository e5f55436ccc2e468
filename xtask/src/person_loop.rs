//! The shared-control loop with the person in it, as an SSP 1.0 system:
//! `dist/PersonInTheLoop/PersonInTheLoop.ssd`, generated from the interface's signal lists and
//! the operator's and device's variable names, never written by hand.
//!
//! ```text
//!   Operator --hand.f, buttons, mode--> HapticDevice --hmn.*, haptic.q_dot--> SharedController <--> CablePlant
//!      ^  <--q, q_dot, rendered force--      ^  <-- PassivityLayer <-- haptic.tau (Eq. 47) --'            |
//!      '------------------------- payload pose, clearance (what the person sees) -------------------------'
//! ```
//!
//! The PassivityLayer (passive set-position modulation, the paper's ref. [27]) renders the
//! controller's Eq. 47 command within its energy budget, in the mode the person selects (the
//! translational part of Eq. 47 in mode 0, the rotational in mode 1), as the device does.
//!
//! The controller <-> plant half is `ClosedLoop.ssd`'s (every measured-state signal, every actuator
//! command). The operator's commands that the scripted run reads from a CSV come from the device
//! here. The world is given once, in `PersonInTheLoop.ssv`, bound first by every component that
//! reads it (controller, plant, operator), as in ClosedLoop (libcosim applies only the first binding).

use std::path::{Path, PathBuf};

use acts_interface::{signals, M};

use crate::closed_loop::{
    component, connection, connections, default_experiment, ports, ssv_for, Port, CONTROLLER, PLANT,
};
use crate::Result;

pub const OPERATOR: &str = "operator";
pub const DEVICE: &str = "device";
pub const PASSIVITY: &str = "passivity";
/// The system's name: its folder, .ssd and .ssv under dist/.
pub const SYSTEM: &str = "PersonInTheLoop";
/// Simulated time of the system's default experiment (s): the translation task.
pub const STOP_TIME: f64 = 120.0;

pub fn ssd_path(dist_dir: &Path) -> PathBuf {
    dist_dir.join(SYSTEM).join(format!("{SYSTEM}.ssd"))
}

/// Writes the system and its parameter file beside the FMUs of `dist_dir`; returns the system.
pub fn write(dist_dir: &Path) -> Result<PathBuf> {
    let path = ssd_path(dist_dir);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
        std::fs::write(dir.join(format!("{SYSTEM}.ssv")), ssv_for(SYSTEM))?;
    }
    std::fs::write(&path, ssd())?;
    Ok(path)
}

fn indexed(pattern: &str, n: usize) -> impl Iterator<Item = String> + '_ {
    (1..=n).map(move |k| pattern.replace('#', &k.to_string()))
}

/// The device's outputs the operator reads, with the operator's input each one feeds.
fn stylus_links() -> Vec<(String, String, &'static str)> {
    let mut v = Vec::new();
    for k in 1..=3 {
        v.push((format!("q[{k}]"), format!("stylus.q[{k}]"), "m"));
        v.push((format!("q_dot[{k}]"), format!("stylus.q_dot[{k}]"), "m/s"));
        v.push((
            format!("tau_rendered[{k}]"),
            format!("stylus.feedback[{k}]"),
            "N",
        ));
    }
    v
}

/// What the person does with the device: hand force, buttons, mode.
fn hand_ports() -> Vec<Port> {
    let mut v: Vec<Port> = indexed("hand.f[#]", 3)
        .map(|n| Port::real(n, "N"))
        .collect();
    v.push(Port::of("button.up", "Boolean"));
    v.push(Port::of("button.down", "Boolean"));
    v.push(Port::of("mode", "Integer"));
    v
}

/// What the person sees of the plant: the payload's pose and the clearance.
fn seen() -> Vec<Port> {
    let mut v: Vec<Port> = (0..3)
        .map(|k| Port::real(signals::payload_position(k), "m"))
        .collect();
    v.extend((0..4).map(|k| Port::real(signals::payload_quaternion(k), "")));
    v
}

/// The SystemStructureDescription, deterministic.
pub fn ssd() -> String {
    let measured = ports(signals::measured_state(M));
    let commands = ports(signals::actuator_commands(M));
    let operator_commands = ports(signals::operator_commands());
    let haptic = ports(signals::haptic_commands());
    let (hand, seen) = (hand_ports(), seen());
    let stylus = stylus_links();
    let stylus_out: Vec<Port> = stylus
        .iter()
        .map(|(d, _, u)| Port::real(d.as_str(), u))
        .collect();
    let stylus_in: Vec<Port> = stylus
        .iter()
        .map(|(_, o, u)| Port::real(o.as_str(), u))
        .collect();
    let clearance_out = vec![Port::real("clearance.min", "m")];
    let clearance_in = vec![
        Port::real("clearance", "m"),
        Port::real("formation.eta", "rad"),
    ];
    let formation_out = vec![Port::real("cable[1].eta_des", "rad")];
    let layer_q: Vec<Port> = (1..=3)
        .map(|k| Port::real(format!("haptic.q[{k}]"), "m"))
        .collect();
    let layer_cmd: Vec<Port> = signals::haptic_commands()
        .into_iter()
        .map(|s| Port::real(s.name.replace("haptic.tau[", "haptic.tau_cmd["), s.unit))
        .collect();
    let rendered = ports(signals::haptic_commands());
    let mode = vec![Port::of("mode", "Integer")];
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<!-- Generated by `cargo xtask dist` (xtask/src/person_loop.rs) from acts_interface::signals: do not edit. -->\n");
    x.push_str(&format!(
        "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\" \
         version=\"1.0\" name=\"{SYSTEM}\">\n"
    ));
    x.push_str(&format!("  <ssd:System name=\"{SYSTEM}\" description=\"A modelled person on the haptic device steering SharedController.fmu holding CablePlant.fmu (Masone and Stegagno, JIRS 2021, Section 5)\">\n"));
    x.push_str("    <ssd:Elements>\n");
    let ssv = format!("{SYSTEM}.ssv");
    component(
        &mut x,
        OPERATOR,
        "../Operator.fmu",
        &[
            (&stylus_in, "input"),
            (&seen, "input"),
            (&clearance_in, "input"),
            (&hand, "output"),
        ],
        &[],
        Some(&ssv),
    );
    component(
        &mut x,
        DEVICE,
        "../HapticDevice.fmu",
        &[
            (&hand, "input"),
            (&rendered, "input"),
            (&stylus_out, "output"),
            (&operator_commands, "output"),
        ],
        &[],
        None,
    );
    component(
        &mut x,
        PASSIVITY,
        "../PassivityLayer.fmu",
        &[
            (&layer_q, "input"),
            (&layer_cmd, "input"),
            (&mode, "input"),
            (&rendered, "output"),
        ],
        &[],
        None,
    );
    component(
        &mut x,
        CONTROLLER,
        "../SharedController.fmu",
        &[
            (&measured, "input"),
            (&operator_commands, "input"),
            (&commands, "output"),
            (&haptic, "output"),
            (&formation_out, "output"),
        ],
        &[],
        Some(&ssv),
    );
    component(
        &mut x,
        PLANT,
        "../CablePlant.fmu",
        &[
            (&measured, "output"),
            (&clearance_out, "output"),
            (&commands, "input"),
        ],
        &[("start.hover_attitude", "Boolean", "true")],
        Some(&ssv),
    );
    x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    connections(&mut x, &measured, PLANT, CONTROLLER);
    connections(&mut x, &commands, CONTROLLER, PLANT);
    for (from, to) in haptic.iter().zip(&layer_cmd) {
        connection(&mut x, (CONTROLLER, &from.name), (PASSIVITY, &to.name));
    }
    connections(&mut x, &rendered, PASSIVITY, DEVICE);
    connections(&mut x, &mode, OPERATOR, PASSIVITY);
    for (from, to) in stylus
        .iter()
        .filter(|(d, _, _)| d.starts_with("q["))
        .zip(&layer_q)
    {
        connection(&mut x, (DEVICE, &from.0), (PASSIVITY, &to.name));
    }
    connections(&mut x, &operator_commands, DEVICE, CONTROLLER);
    connections(&mut x, &hand, OPERATOR, DEVICE);
    for (d, o, _) in &stylus {
        connection(&mut x, (DEVICE, d), (OPERATOR, o));
    }
    connections(&mut x, &seen, PLANT, OPERATOR);
    connection(&mut x, (PLANT, "clearance.min"), (OPERATOR, "clearance"));
    connection(
        &mut x,
        (CONTROLLER, "cable[1].eta_des"),
        (OPERATOR, "formation.eta"),
    );
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    default_experiment(&mut x, STOP_TIME);
    x.push_str("</ssd:SystemStructureDescription>\n");
    x
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn every_input_of_the_loop_has_one_source() {
        let x = ssd();
        let ends: Vec<(String, String)> = x
            .lines()
            .filter(|l| l.contains("<ssd:Connection "))
            .map(|l| {
                let attr = |a: &str| {
                    let at = l.find(&format!("{a}=\"")).unwrap() + a.len() + 2;
                    l[at..][..l[at..].find('"').unwrap()].to_string()
                };
                (attr("endElement"), attr("endConnector"))
            })
            .collect();
        let mut unique = ends.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), ends.len(), "an input driven twice");
        for name in ["hand.f[3]", "button.up", "mode", "haptic.tau[6]"] {
            assert!(ends.contains(&(DEVICE.into(), name.into())), "{name}");
        }
        for name in [
            "stylus.feedback[1]",
            "clearance",
            "payload.q[4]",
            "formation.eta",
        ] {
            assert!(ends.contains(&(OPERATOR.into(), name.into())), "{name}");
        }
        assert!(ends.contains(&(CONTROLLER.into(), "hmn.eta_rate".into())));
        for name in ["haptic.q[1]", "haptic.tau_cmd[6]", "mode"] {
            assert!(ends.contains(&(PASSIVITY.into(), name.into())), "{name}");
        }
        assert_eq!(x, ssd(), "deterministic");
    }
}
