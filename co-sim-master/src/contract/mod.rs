//! Does an FMU keep the plant contract of docs/interface.md ("The plant contract")? `cosim
//! check-plant` answers with every violation, each naming the document's section: the declared
//! interface ([`statics`]), the state the plant serves after initialization ([`start`]), and a
//! short hover with the project's controller ([`hover`]).

mod hover;
pub mod ports;
mod results;
mod start;
mod statics;

use crate::fmu::{Fmu, LoadError};
use crate::LoadOptions;
use std::path::Path;

/// One broken rule, with the section of docs/interface.md that states it.
#[derive(Clone, Debug, PartialEq)]
pub struct Violation {
    pub section: &'static str,
    pub message: String,
}

impl Violation {
    pub fn new(section: &'static str, message: String) -> Self {
        Violation { section, message }
    }
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} (docs/interface.md, \"{}\")",
            self.message, self.section
        )
    }
}

/// What to check.
#[derive(Clone, Debug)]
pub struct PlantCheck<'a> {
    pub plant: &'a Path,
    /// SharedController.fmu for the hover run; `None`: the hover is skipped (and said so).
    pub controller: Option<&'a Path>,
    /// The world both FMUs are given (the `world` parameter's text).
    pub world: &'a str,
    /// Length of the hover run (s).
    pub hover_seconds: f64,
    pub load: LoadOptions,
}

impl PlantCheck<'_> {
    /// The start value that gives `element` the world of this check.
    fn world_for(&self, element: &str) -> crate::system::StartValue {
        crate::system::StartValue {
            element: element.into(),
            variable: "world".into(),
            value: self.world.into(),
            origin: crate::system::Origin::default(),
        }
    }
}

/// The verdict: violations (empty: the plant keeps the contract) and what was checked.
#[derive(Clone, Debug, Default)]
pub struct Report {
    pub violations: Vec<Violation>,
    pub checked: Vec<String>,
}

/// Checks `c.plant` against the contract. A plant that cannot be loaded at all is an error; the
/// runs are only made when the declared interface allows them.
pub fn check_plant(c: &PlantCheck<'_>) -> Result<Report, LoadError> {
    let fmu = Fmu::load(c.plant, &c.load)?;
    let mut report = Report {
        violations: statics::check(&fmu.description),
        checked: Vec::new(),
    };
    report
        .checked
        .push("declared variables, types, units and ModelStructure".into());
    if report
        .violations
        .iter()
        .any(|v| v.section != statics::STRUCTURE)
    {
        report
            .checked
            .push("runs skipped: the declared interface is broken".into());
        return Ok(report);
    }
    report.violations.extend(start::check(c));
    report
        .checked
        .push(format!("state after initialization in world {:?}", c.world));
    match c.controller {
        Some(controller) => {
            report
                .violations
                .extend(hover::check(c, &fmu.description, controller));
            report.checked.push(format!(
                "{} s of hover with {}",
                c.hover_seconds,
                controller.display()
            ));
        }
        None => report
            .checked
            .push("hover skipped: no controller FMU (--controller)".into()),
    }
    Ok(report)
}
