//! Building a run: instances, buffers, links, recorded columns and input signals from a checked wiring.

use super::run::{InputSignal, Recorder, Run};
use super::settings::{Algorithm, Settings};
use super::slot::{Link, Slot, Values};
use crate::fmu::Fmu;
use crate::input::InputTable;
use crate::output::CsvWriter;
use crate::system::System;
use crate::wiring::{self, Wiring};
use model_description::{BaseType, Causality};
use std::path::Path;

#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    #[error(transparent)]
    Call(#[from] crate::fmi2::CallError),
    #[error("{0}")]
    Setup(String),
    #[error("cannot write {path}: {message}")]
    Output { path: String, message: String },
}

/// What to record and where.
#[derive(Clone, Debug, Default)]
pub struct Recording<'a> {
    /// Variables by CSV name; `None`: every output of every component.
    pub variables: Option<Vec<String>>,
    pub csv: Option<&'a Path>,
    pub inputs: Option<&'a InputTable>,
}

/// The CSV column name of a variable: bare for `run-single` (as fmpy writes it), "element.variable"
/// otherwise.
fn column_name(system: &System, slot: usize, variable: &str) -> String {
    match system.components.get(slot) {
        Some(c) if !system.bare_names => format!("{}.{variable}", c.name),
        _ => variable.to_owned(),
    }
}

/// Splits a column name into (component index, variable name), inverse of [`column_name`] (nested
/// components have dotted names: the longest component path wins).
fn split_name(system: &System, name: &str) -> Option<(usize, String)> {
    if system.bare_names && system.components.len() == 1 {
        return Some((0, name.to_owned()));
    }
    let (slot, variable) = system.split_qualified(name)?;
    Some((slot, variable.to_owned()))
}

impl Run {
    pub fn build(
        system: &System,
        fmus: &[Fmu],
        wiring: &Wiring,
        settings: Settings,
        recording: &Recording<'_>,
    ) -> Result<Run, BuildError> {
        // Library callers get the master's rules too (the CLI has warned already).
        settings.check().map_err(BuildError::Setup)?;
        let mut slots = Vec::with_capacity(fmus.len());
        for (component, fmu) in system.components.iter().zip(fmus) {
            slots.push(Slot {
                name: component.name.clone(),
                instance: fmu.instantiate(&component.name, settings.fmu_logging)?,
                multiple: component.step_multiple.max(1),
                inputs: Values::default(),
                links: Vec::new(),
                state: None,
                busy: std::time::Duration::ZERO,
                steps: 0,
                pending: None,
                outcome: None,
            });
        }
        let mut outputs: Vec<Values> = fmus.iter().map(|_| Values::default()).collect();
        for w in &wiring.wires {
            let from = outputs.get_mut(w.from.slot).map(|o| o.place(&w.from));
            let slot = slots.get_mut(w.to.slot);
            if let (Some(from), Some(slot)) = (from, slot) {
                let to = slot.inputs.place(&w.to);
                slot.links.push(Link {
                    source: w.from.slot,
                    from,
                    to,
                    factor: w.factor,
                    offset: w.offset,
                    map: w.map.clone(),
                });
            }
        }
        let recorder = recorder(system, fmus, wiring, &mut outputs, recording)?;
        let signals = match recording.inputs {
            Some(table) => input_signals(system, fmus, wiring, &mut slots, table)?,
            None => Vec::new(),
        };
        undriven_root_inputs(wiring, recording.inputs)?;
        let rollback = settings.max_retries > 0 && fmus.iter().all(Fmu::can_get_and_set_state);
        let order = match settings.algorithm {
            Algorithm::GaussSeidel => wiring.gauss_seidel_order.clone(),
            Algorithm::Jacobi => (0..slots.len()).collect(),
        };
        Ok(Run::new(
            slots,
            outputs,
            order,
            settings,
            recorder,
            signals,
            rollback,
            recording.inputs.cloned(),
        ))
    }
}

fn recorder(
    system: &System,
    fmus: &[Fmu],
    wiring: &Wiring,
    outputs: &mut [Values],
    recording: &Recording<'_>,
) -> Result<Recorder, BuildError> {
    // (component, variable, header); root output connectors are columns named after themselves.
    let root = |o: &wiring::RootOutput| (o.from.slot, o.from.name.clone(), o.name.clone());
    let names: Vec<(usize, String, String)> = match &recording.variables {
        Some(list) => list
            .iter()
            .map(|n| {
                if let Some(o) = wiring.root_outputs.iter().find(|o| o.name == *n) {
                    return Ok(root(o));
                }
                split_name(system, n)
                    .map(|(slot, v)| (slot, v, n.clone()))
                    .ok_or_else(|| BuildError::Setup(format!("unknown variable {n:?} to record")))
            })
            .collect::<Result<_, _>>()?,
        None => all_outputs(fmus)
            .into_iter()
            .map(|(slot, v)| {
                let header = column_name(system, slot, &v);
                (slot, v, header)
            })
            .chain(wiring.root_outputs.iter().map(root))
            .collect(),
    };
    let mut columns = Vec::with_capacity(names.len());
    let mut headers = Vec::with_capacity(names.len());
    for (slot, variable, header) in names {
        let v = wiring::lookup(system, fmus, slot, &variable).map_err(BuildError::Setup)?;
        let place = outputs
            .get_mut(slot)
            .map(|o| o.place(&v))
            .ok_or_else(|| BuildError::Setup(format!("no component #{slot}")))?;
        columns.push((slot, place));
        headers.push(header);
    }
    let kinds: Vec<BaseType> = columns.iter().map(|(_, p): &(usize, _)| p.base).collect();
    let writer = match recording.csv {
        Some(path) => {
            Some(
                CsvWriter::create(path, &headers, &kinds).map_err(|e| BuildError::Output {
                    path: path.display().to_string(),
                    message: e.to_string(),
                })?,
            )
        }
        None => None,
    };
    Ok(Recorder::new(columns, headers, writer))
}

/// Every output of every component; per component Reals first, then Integers/Enumerations, Booleans,
/// Strings (stable within a type), the column order fmpy writes.
fn all_outputs(fmus: &[Fmu]) -> Vec<(usize, String)> {
    let rank = |b: BaseType| match b {
        BaseType::Real => 0,
        BaseType::Integer | BaseType::Enumeration => 1,
        BaseType::Boolean => 2,
        BaseType::String => 3,
    };
    let mut out = Vec::new();
    for (slot, f) in fmus.iter().enumerate() {
        let mut vars: Vec<_> = f
            .description
            .model_variables
            .iter()
            .filter(|v| v.causality() == Causality::Output)
            .collect();
        vars.sort_by_key(|v| rank(v.kind.base_type()));
        out.extend(vars.into_iter().map(|v| (slot, v.name.clone())));
    }
    out
}

/// Every root input connector needs a value: `--set NAME=VALUE` or an input column NAME.
fn undriven_root_inputs(wiring: &Wiring, table: Option<&InputTable>) -> Result<(), BuildError> {
    let mut named: Vec<&str> = Vec::new();
    let mut undriven: Vec<String> = Vec::new();
    for r in &wiring.root_inputs {
        let driven = wiring.root_inputs_set.contains(&r.name)
            || table.is_some_and(|t| t.names.contains(&r.name));
        if !driven && !named.contains(&r.name.as_str()) {
            named.push(&r.name);
            undriven.push(format!(
                "{}: input connector {:?} of the root system has no source: give --set {}=VALUE or an --input column {:?}",
                r.origin, r.name, r.name, r.name
            ));
        }
    }
    if undriven.is_empty() {
        Ok(())
    } else {
        Err(BuildError::Setup(undriven.join("\n  ")))
    }
}

fn input_signals(
    system: &System,
    fmus: &[Fmu],
    wiring: &Wiring,
    slots: &mut [Slot],
    table: &InputTable,
) -> Result<Vec<InputSignal>, BuildError> {
    let mut signals = Vec::new();
    for (column, name) in table.names.iter().enumerate() {
        // A root input connector: its component inputs, which must take the value unchanged.
        let root: Vec<&wiring::RootInput> = wiring
            .root_inputs
            .iter()
            .filter(|r| r.name == *name)
            .collect();
        let targets: Vec<(usize, String)> = if root.is_empty() {
            vec![split_name(system, name).ok_or_else(|| {
                BuildError::Setup(format!("input column {name:?} names no component"))
            })?]
        } else {
            if root
                .iter()
                .any(|r| r.factor != 1.0 || r.offset != 0.0 || r.map.is_some())
            {
                return Err(BuildError::Setup(format!(
                    "input column {name:?}: the root input's connection has a transformation, which input columns do not apply; use --set or drop the transformation"
                )));
            }
            root.iter()
                .map(|r| (r.to.slot, r.to.name.clone()))
                .collect()
        };
        for (slot, variable) in targets {
            signals.push(input_signal(
                system, fmus, slots, name, column, slot, &variable,
            )?);
        }
    }
    Ok(signals)
}

/// The input column `name` driving `variable` of component `slot`.
fn input_signal(
    system: &System,
    fmus: &[Fmu],
    slots: &mut [Slot],
    name: &str,
    column: usize,
    slot: usize,
    variable: &str,
) -> Result<InputSignal, BuildError> {
    {
        let v = wiring::lookup(system, fmus, slot, variable).map_err(BuildError::Setup)?;
        if v.causality != Causality::Input {
            return Err(BuildError::Setup(format!(
                "input column {name:?} is not an input variable"
            )));
        }
        if v.base == BaseType::String {
            return Err(BuildError::Setup(format!(
                "input column {name:?}: String inputs are not read from CSV"
            )));
        }
        let s = slots
            .get_mut(slot)
            .ok_or_else(|| BuildError::Setup(format!("no component #{slot}")))?;
        if s.links
            .iter()
            .any(|l| l.to.base == v.base && s.inputs.place(&v) == l.to)
        {
            return Err(BuildError::Setup(format!(
                "input column {name:?} drives an input that is also connected"
            )));
        }
        let place = s.inputs.place(&v);
        Ok(InputSignal {
            slot,
            place,
            column,
            hold: v.base != BaseType::Real,
        })
    }
}
