//! Which variables the plant contract names (docs/interface.md, "The plant contract"): each with its
//! causality, FMI type, physical quantity and whether a plant must have it. Names come from
//! `acts_interface::signals`, the single source both shipped FMUs use.

use acts_interface::{signals as sig, Signal, M};
use model_description::{BaseType, BaseUnit, Causality};

/// A physical quantity, as FMI 2.0 BaseUnit exponents (kg, m, s, A, K, mol, cd, rad).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Length,
    Velocity,
    AngularVelocity,
    Force,
    Torque,
    /// Quaternion components: no unit, or "1" / "".
    Dimensionless,
    /// Integers, Booleans, Strings.
    None,
}

impl Quantity {
    /// The contract's unit name, as the shipped FMUs declare it.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Length => "m",
            Quantity::Velocity => "m/s",
            Quantity::AngularVelocity => "rad/s",
            Quantity::Force => "N",
            Quantity::Torque => "N.m",
            Quantity::Dimensionless | Quantity::None => "",
        }
    }

    /// Whether `b` is this quantity: its exponents match (rad may be written or left out, it is
    /// dimensionless in SI).
    pub fn matches(self, b: &BaseUnit) -> bool {
        let e = |x: Option<i32>| x.unwrap_or(0);
        let (kg, m, s) = (e(b.kg), e(b.m), e(b.s));
        let others = [b.a, b.k, b.mol, b.cd].iter().all(|x| e(*x) == 0);
        let rad = e(b.rad);
        others
            && match self {
                Quantity::Length => (kg, m, s, rad) == (0, 1, 0, 0),
                Quantity::Velocity => (kg, m, s, rad) == (0, 1, -1, 0),
                Quantity::AngularVelocity => (kg, m, s) == (0, 0, -1) && (rad == 1 || rad == 0),
                Quantity::Force => (kg, m, s, rad) == (1, 1, -2, 0),
                Quantity::Torque => (kg, m, s) == (1, 2, -2) && (rad == 0 || rad == -1),
                Quantity::Dimensionless | Quantity::None => (kg, m, s, rad) == (0, 0, 0, 0),
            }
    }
}

/// A plant must have it, or may.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Need {
    Required,
    Optional,
}

/// One variable of the contract.
#[derive(Clone, Debug)]
pub struct Port {
    pub name: String,
    pub causality: Causality,
    pub ty: BaseType,
    pub quantity: Quantity,
    pub need: Need,
    /// The section of docs/interface.md that states it.
    pub section: &'static str,
}

pub const OUTPUTS: &str = "Plant outputs";
pub const INPUTS: &str = "Plant inputs";
pub const PARAMETERS: &str = "Plant parameters";

fn port(name: String, causality: Causality, quantity: Quantity, need: Need) -> Port {
    let section = match causality {
        Causality::Output => OUTPUTS,
        Causality::Input => INPUTS,
        _ => PARAMETERS,
    };
    Port {
        name,
        causality,
        ty: BaseType::Real,
        quantity,
        need,
        section,
    }
}

impl Quantity {
    /// The quantity of a contract unit name (`acts_interface::signals`).
    fn of_unit(unit: &str) -> Quantity {
        match unit {
            "m" => Quantity::Length,
            "m/s" => Quantity::Velocity,
            "rad/s" => Quantity::AngularVelocity,
            "N" => Quantity::Force,
            "N.m" => Quantity::Torque,
            _ => Quantity::Dimensionless,
        }
    }
}

fn ports(signals: Vec<Signal>, causality: Causality, need: Need) -> Vec<Port> {
    signals
        .into_iter()
        .map(|s| port(s.name, causality, Quantity::of_unit(s.unit), need))
        .collect()
}

/// The measured state the controller reads: required outputs, continuous Reals.
pub fn measured_state() -> Vec<Port> {
    ports(sig::measured_state(M), Causality::Output, Need::Required)
}

/// The actuator commands: required inputs (Eq. 23-24).
pub fn commands() -> Vec<Port> {
    ports(sig::actuator_commands(M), Causality::Input, Need::Required)
}

/// What a plant may offer besides: measured tensions, disturbance inputs (Section 5.2).
pub fn optional() -> Vec<Port> {
    let mut v = ports(sig::plant_diagnostics(M), Causality::Output, Need::Optional);
    for k in 0..3 {
        v.push(port(
            sig::payload_disturbance(k),
            Causality::Input,
            Quantity::Force,
            Need::Optional,
        ));
        for i in 0..M {
            v.push(port(
                sig::quad_disturbance(i, k),
                Causality::Input,
                Quantity::Force,
                Need::Optional,
            ));
        }
    }
    v
}

/// The parameters the packaged systems bind on the plant.
pub fn parameters() -> Vec<Port> {
    let p = |name: &str, ty, need| Port {
        name: name.to_owned(),
        causality: Causality::Parameter,
        ty,
        quantity: Quantity::None,
        need,
        section: PARAMETERS,
    };
    vec![
        p("world", BaseType::String, Need::Required),
        p("start.hover_attitude", BaseType::Boolean, Need::Optional),
    ]
}
