//! The closed loop with the controller composed from its blocks, as an SSP 1.0 system:
//! `dist/ComposedLoop/ComposedLoop.ssd`, `ClosedLoop.ssd` with `SharedController.fmu` replaced by
//! the block FMUs of Fig. 5 wired as the monolith wires their components (Fig. 3 and 5), generated
//! from the blocks' connector names, never written by hand:
//!
//! ```text
//!   human (4.1.1) --p_dot_hmn, omega_hmn--> dib (Eq. 31-34) --p_dot_DIB, omega_DIB--> trajectory (4.2.3)
//!     |  eta_dot_hmn        ^ p_dot_obs, N_ref, N_des                                   | x_ref (sample k)
//!     v                     |                                                           v
//!   internal (Eq. 29-30) <--omega_obs-- obstacles (Eq. 27-28) <--p_ref, R_ref, N_ref-- anchors (Eq. 2, 4, 5)
//!     '--N_ref, N_dot_ref, N_ddot_ref--> anchors --a_ref,i--> quad[i] (Eq. 43-44) --thrust, torque--> plant
//!   plant --measured--> configuration (Eq. 1, 21) --W--> tension (Eq. 38-42) <--f_r-- task (Eq. 35)
//!         configuration --n_i--> quad[i] <--t_r,i-- tension;  haptic (Eq. 47) <--p_dot_hmn, omega_hmn, twist
//! ```
//!
//! No algebraic loop: the blocks with memory (trajectory, internal's N_ref, obstacles' filters)
//! give sample k from their state, so the master's Gauss-Seidel order from the ModelStructure of
//! each block computes the whole chain of sample k at the communication point t_k, and its
//! initialization fixed point the chain at t_0, the references starting at the plant's measured
//! pose as `SharedController`'s do (trajectory and internal read it in Initialization Mode only).
//!
//! The operator's commands enter at `human` (`hmn.v[k]`, `hmn.rpy_rate[k]`, `hmn.eta_rate`): the
//! scripts of operator-scripts/ address `controller.hmn.*`, so `cargo xtask dist` writes the
//! translation script for this system beside it with its columns renamed
//! (`dist/ComposedLoop/translate-and-yaw.csv`). The world is given once, in `ComposedLoop.ssv`,
//! bound first by every component that reads it (plant, obstacles), as in ClosedLoop.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use acts_interface::{signals as sig, M};

use crate::closed_loop::{component, connection, default_experiment, escape, ssv_for, Port, PLANT};
use crate::Result;

/// The system's name: its folder, .ssd and .ssv under dist/.
pub const SYSTEM: &str = "ComposedLoop";
/// The operator's commands of the scripts address this component in ClosedLoop.
const SCRIPT_COMPONENT: &str = "controller.";
/// The component the operator's commands enter here.
pub const HUMAN: &str = "human";
/// The translation script (operator-scripts/), written for this system beside it.
pub const SCRIPT: &str = "translate-and-yaw.csv";
/// Simulated time of the system's default experiment (s): the translation script's.
pub const STOP_TIME: f64 = 20.0;

/// Where the system goes: `dist/ComposedLoop/ComposedLoop.ssd`.
pub fn ssd_path(dist_dir: &Path) -> PathBuf {
    dist_dir.join(SYSTEM).join(format!("{SYSTEM}.ssd"))
}

/// Writes the system, its parameter file and the translation script for it beside the FMUs of
/// `dist_dir` (`scripts`: operator-scripts/); returns the system.
pub fn write(dist_dir: &Path, scripts: &Path) -> Result<PathBuf> {
    let path = ssd_path(dist_dir);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
        std::fs::write(dir.join(format!("{SYSTEM}.ssv")), ssv_for(SYSTEM))?;
        let script = std::fs::read_to_string(scripts.join(SCRIPT))?;
        std::fs::write(dir.join(SCRIPT), script_for_blocks(&script))?;
    }
    std::fs::write(&path, ssd(&Blocks::default())?)?;
    Ok(path)
}

/// A script of operator-scripts/ with its `controller.` columns addressed to [`HUMAN`].
pub fn script_for_blocks(script: &str) -> String {
    let (header, rows) = script.split_once('\n').unwrap_or((script, ""));
    let header = header.replace(&format!("\"{SCRIPT_COMPONENT}"), &format!("\"{HUMAN}."));
    format!("{header}\n{rows}")
}

/// Where each block comes from (sources relative to the .ssd): a copy of the system may take
/// another FMU for one block.
pub struct Blocks {
    pub tension: String,
}

impl Default for Blocks {
    fn default() -> Self {
        Blocks {
            tension: "../TensionDistribution.fmu".into(),
        }
    }
}

/// One connection: (component, connector) to (component, connector), with the unit.
struct Link {
    from: (String, String),
    to: (String, String),
    unit: &'static str,
}

#[derive(Default)]
struct Links(Vec<Link>);

impl Links {
    fn add(&mut self, from: (&str, &str), to: (&str, &str), unit: &'static str) {
        self.0.push(Link {
            from: (from.0.to_string(), from.1.to_string()),
            to: (to.0.to_string(), to.1.to_string()),
            unit,
        });
    }

    /// `name` from `from` to each of `to`, the same connector name at both ends.
    fn fan(&mut self, from: &str, name: &str, to: &[&str], unit: &'static str) {
        for t in to {
            self.add((from, name), (t, name), unit);
        }
    }

    /// The connectors of `element`: its outputs (starts) then its inputs (ends), once each.
    fn ports(&self, element: &str) -> (Vec<Port>, Vec<Port>) {
        let mut outs: Vec<Port> = Vec::new();
        let mut ins: Vec<Port> = Vec::new();
        for l in &self.0 {
            if l.from.0 == element && !outs.iter().any(|p| p.name == l.from.1) {
                outs.push(Port::real(l.from.1.clone(), l.unit));
            }
            if l.to.0 == element && !ins.iter().any(|p| p.name == l.to.1) {
                ins.push(Port::real(l.to.1.clone(), l.unit));
            }
        }
        (outs, ins)
    }
}

/// A payload signal's name from its component, and a quadrotor's from the quadrotor's and its.
type Signal = fn(usize) -> String;
type QuadSignal = fn(usize, usize) -> String;

const TRAJECTORY: &str = "trajectory";
const OBSTACLES: &str = "obstacles";
const INTERNAL: &str = "internal";
const DIB: &str = "dib";
const ANCHORS: &str = "anchors";
const TASK: &str = "task";
const CONFIGURATION: &str = "configuration";
const TENSION: &str = "tension";
const HAPTIC: &str = "haptic";

fn quad(i: usize) -> String {
    format!("quad{}", i + 1)
}

fn ix(pattern: &str, k: usize) -> String {
    pattern.replacen('#', &(k + 1).to_string(), 1)
}

fn ix2(pattern: &str, a: usize, b: usize) -> String {
    ix(&ix(pattern, a), b)
}

/// The payload reference of the sample: trajectory -> every block that reads it.
fn reference_links(l: &mut Links) {
    for r in 0..3 {
        for c in 0..3 {
            let to = [HUMAN, OBSTACLES, INTERNAL, DIB, ANCHORS, TASK];
            l.fan(TRAJECTORY, &ix2("R_ref[#,#]", r, c), &to, "1");
        }
    }
    for k in 0..3 {
        l.fan(
            TRAJECTORY,
            &ix("p_ref[#]", k),
            &[OBSTACLES, ANCHORS, TASK],
            "m",
        );
    }
    for k in 0..6 {
        let (v, a) = if k < 3 {
            ("m/s", "m/s2")
        } else {
            ("rad/s", "rad/s2")
        };
        let mut to = vec![ANCHORS, TASK];
        if k >= 3 {
            to.push(INTERNAL);
        }
        l.fan(TRAJECTORY, &ix("x_dot_ref[#]", k), &to, v);
        l.fan(TRAJECTORY, &ix("x_ddot_ref[#]", k), &to, a);
    }
    for i in 0..M {
        l.add((TRAJECTORY, "rpy_ref[3]"), (&quad(i), "yaw_ref"), "rad");
    }
}

/// Human inputs, obstacle avoidance, internal motions and the DIB (Fig. 5's left half).
fn chain_links(l: &mut Links) {
    for k in 0..3 {
        l.fan(HUMAN, &ix("p_dot_hmn[#]", k), &[DIB, HAPTIC], "m/s");
        l.fan(HUMAN, &ix("omega_hmn[#]", k), &[DIB, HAPTIC], "rad/s");
        l.fan(OBSTACLES, &ix("p_dot_obs[#]", k), &[DIB], "m/s");
        l.fan(DIB, &ix("p_dot_DIB[#]", k), &[TRAJECTORY], "m/s");
        l.fan(DIB, &ix("omega_DIB[#]", k), &[TRAJECTORY], "rad/s");
    }
    l.fan(HUMAN, "eta_dot_hmn", &[INTERNAL], "rad/s");
    for i in 0..M {
        for k in 0..3 {
            l.fan(
                OBSTACLES,
                &ix2("cable[#].omega_obs[#]", i, k),
                &[INTERNAL],
                "rad/s",
            );
            l.fan(
                OBSTACLES,
                &ix2("cable[#].omega_dot_obs[#]", i, k),
                &[INTERNAL],
                "rad/s2",
            );
            let n_ref = ix2("cable[#].n_ref[#]", i, k);
            l.fan(
                INTERNAL,
                &n_ref,
                &[OBSTACLES, DIB, ANCHORS, CONFIGURATION],
                "1",
            );
            l.fan(INTERNAL, &ix2("cable[#].n_des[#]", i, k), &[DIB], "1");
            l.fan(
                INTERNAL,
                &ix2("cable[#].n_dot_ref[#]", i, k),
                &[ANCHORS],
                "1/s",
            );
            l.fan(
                INTERNAL,
                &ix2("cable[#].n_ddot_ref[#]", i, k),
                &[ANCHORS],
                "1/s2",
            );
        }
    }
}

/// Anchor references, measured configuration, tension distribution, quadrotor controllers and
/// the plant (Fig. 3's closed loop).
fn control_links(l: &mut Links) {
    // The payload's pose to the task-space controller, the configuration and the blocks that start
    // at it (read in Initialization Mode only), its twist to the task-space controller and Eq. 47.
    let pose: &[&str] = &[TASK, CONFIGURATION, TRAJECTORY];
    let payload: [(Signal, &str, usize, &[&str]); 4] = [
        (sig::payload_position, "m", 3, pose),
        (
            sig::payload_quaternion,
            "1",
            4,
            &[TASK, CONFIGURATION, TRAJECTORY, INTERNAL],
        ),
        (sig::payload_velocity, "m/s", 3, &[TASK, HAPTIC]),
        (sig::payload_angular_velocity, "rad/s", 3, &[TASK, HAPTIC]),
    ];
    for (name, unit, n, to) in payload {
        for k in 0..n {
            l.fan(PLANT, &name(k), to, unit);
        }
    }
    for k in 0..6 {
        let unit = if k < 3 { "N" } else { "N.m" };
        l.add((TASK, &ix("f_r[#]", k)), (TENSION, &ix("w_r[#]", k)), unit);
    }
    for c in 0..M {
        for r in 0..6 {
            l.fan(
                CONFIGURATION,
                &ix2("W[#,#]", r, c),
                &[TENSION],
                if r < 3 { "1" } else { "m" },
            );
        }
    }
    for i in 0..M {
        quad_links(l, i);
    }
}

/// Quadrotor i's controller: its references, its measured state, its cable, and its commands.
fn quad_links(l: &mut Links, i: usize) {
    let q = quad(i);
    for (d, unit) in [("", "m"), ("_dot", "m/s"), ("_ddot", "m/s2")] {
        for k in 0..3 {
            let from = ix2(&format!("quad[#].a{d}_ref[#]"), i, k);
            l.add(
                (ANCHORS, &from),
                (&q, &ix(&format!("a{d}_ref[#]"), k)),
                unit,
            );
        }
    }
    let state: [(QuadSignal, &str, &str, usize); 4] = [
        (sig::quad_position, "quad.p[#]", "m", 3),
        (sig::quad_velocity, "quad.v[#]", "m/s", 3),
        (sig::quad_quaternion, "quad.q[#]", "1", 4),
        (sig::quad_body_rates, "quad.omega[#]", "rad/s", 3),
    ];
    for (name, to, unit, n) in state {
        for k in 0..n {
            l.add((PLANT, &name(i, k)), (&q, &ix(to, k)), unit);
        }
    }
    for k in 0..3 {
        l.fan(PLANT, &sig::quad_position(i, k), &[CONFIGURATION], "m");
    }
    for k in 0..3 {
        l.add(
            (CONFIGURATION, &ix2("cable[#].n[#]", i, k)),
            (&q, &ix("n[#]", k)),
            "1",
        );
    }
    l.add((TENSION, &ix("t_r[#]", i)), (&q, "t_r"), "N");
    l.add((&q, "quad.thrust"), (PLANT, &sig::quad_thrust(i)), "N");
    for k in 0..3 {
        l.add(
            (&q, &ix("quad.torque[#]", k)),
            (PLANT, &sig::quad_torque(i, k)),
            "N.m",
        );
    }
}

fn links() -> Links {
    let mut l = Links::default();
    reference_links(&mut l);
    chain_links(&mut l);
    control_links(&mut l);
    l
}

/// The operator's commands: inputs of `human` (and of `haptic`, the device's velocity) that no
/// connection feeds, so that an input table reaches them.
fn operator_ports() -> Vec<Port> {
    sig::operator_commands()
        .into_iter()
        .filter(|s| s.name.starts_with("hmn."))
        .map(|s| Port::real(s.name, s.unit))
        .collect()
}

/// The SystemStructureDescription, deterministic (same blocks, same bytes).
pub fn ssd(blocks: &Blocks) -> Result<String> {
    let l = links();
    let ssv = format!("{SYSTEM}.ssv");
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<!-- Generated by `cargo xtask dist` (xtask/src/composed_loop.rs) from the block FMUs' connector names: do not edit. -->\n");
    let _ = writeln!(
        x,
        "<ssd:SystemStructureDescription xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\" \
         version=\"1.0\" name=\"{SYSTEM}\">"
    );
    let _ = writeln!(x, "  <ssd:System name=\"{SYSTEM}\" description=\"{}\">", escape("The block FMUs of Fig. 5 in place of SharedController.fmu, holding CablePlant.fmu (Masone and Stegagno, JIRS 2021)"));
    x.push_str("    <ssd:Elements>\n");
    // (name, FMU): the plant binds the world and starts in equilibrium, the obstacles read the world.
    let mut elements: Vec<(String, String)> = [
        (PLANT, "CablePlant"),
        (HUMAN, "HumanInputs"),
        (OBSTACLES, "ObstacleAvoidance"),
        (INTERNAL, "InternalMotion"),
        (DIB, "DynamicInputBoundary"),
        (TRAJECTORY, "PayloadTrajectory"),
        (ANCHORS, "AnchorReferences"),
        (TASK, "TaskSpaceController"),
        (CONFIGURATION, "MeasuredConfiguration"),
    ]
    .iter()
    .map(|(name, fmu)| (name.to_string(), format!("../{fmu}.fmu")))
    .collect();
    elements.push((TENSION.to_string(), blocks.tension.clone()));
    elements.extend((0..M).map(|i| (quad(i), "../QuadrotorController.fmu".to_string())));
    elements.push((HAPTIC.to_string(), "../HapticFeedback.fmu".to_string()));
    for (name, source) in &elements {
        let (outs, mut ins) = l.ports(name);
        if name == HUMAN {
            ins.extend(operator_ports());
        }
        let parameters: &[(&str, &str, &str)] = if name == PLANT {
            &[("start.hover_attitude", "Boolean", "true")]
        } else {
            &[]
        };
        let shared = (name == PLANT || name == OBSTACLES).then_some(ssv.as_str());
        component(
            &mut x,
            name,
            source,
            &[(&outs, "output"), (&ins, "input")],
            parameters,
            shared,
        );
    }
    x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for link in &l.0 {
        connection(
            &mut x,
            (&link.from.0, &link.from.1),
            (&link.to.0, &link.to.1),
        );
    }
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    default_experiment(&mut x, STOP_TIME);
    x.push_str("</ssd:SystemStructureDescription>\n");
    Ok(x)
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
    fn every_input_is_fed_once_and_every_quadrotor_is_wired() {
        let l = links();
        let mut ends: Vec<(&str, &str)> =
            l.0.iter()
                .map(|k| (k.to.0.as_str(), k.to.1.as_str()))
                .collect();
        let n = ends.len();
        ends.sort_unstable();
        ends.dedup();
        assert_eq!(ends.len(), n, "an input fed by two connections");
        for i in 0..M {
            let (outs, ins) = l.ports(&quad(i));
            // a_ref, a_dot_ref, a_ddot_ref, yaw_ref, the state (13), n (3), t_r.
            assert_eq!((outs.len(), ins.len()), (4, 9 + 1 + 13 + 3 + 1), "quad {i}");
        }
        let (_, plant_in) = l.ports(PLANT);
        assert_eq!(
            plant_in.len(),
            4 * M,
            "every actuator command reaches the plant"
        );
    }

    #[test]
    fn generation_is_deterministic_and_takes_the_block_sources() {
        let ours = ssd(&Blocks::default()).unwrap();
        assert_eq!(ours, ssd(&Blocks::default()).unwrap());
        let other = Blocks {
            tension: "/elsewhere/MyTension.fmu".into(),
        };
        let swapped = ssd(&other).unwrap();
        assert!(swapped.contains("name=\"tension\" type=\"application/x-fmu-sharedlibrary\" source=\"/elsewhere/MyTension.fmu\""));
        assert_eq!(
            ours.replace("../TensionDistribution.fmu", "/elsewhere/MyTension.fmu"),
            swapped
        );
    }

    #[test]
    fn the_script_is_addressed_to_the_human_inputs() {
        let script = "\"time\",\"controller.hmn.v[1]\"\n0,0\n3,0.3\n";
        assert_eq!(
            script_for_blocks(script),
            "\"time\",\"human.hmn.v[1]\"\n0,0\n3,0.3\n"
        );
    }
}
