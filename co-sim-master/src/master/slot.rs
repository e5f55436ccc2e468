//! One component at run time: its instance, the value buffers of the variables the master moves, and
//! the incoming wires. Buffers are sized once when the run is built: stepping allocates nothing for
//! Real, Integer and Boolean values.

use crate::fmi2::{CallError, FmuState, Instance, Status};
use crate::output::Value;
use crate::wiring::{ValueMap, VarRef};
use model_description::BaseType;
use std::time::Duration;

/// Value references and values of one type, in the same order.
#[derive(Default)]
pub struct Buffer<T> {
    pub vrs: Vec<u32>,
    pub values: Vec<T>,
}

impl<T: Clone + Default> Buffer<T> {
    /// Index of `vr`, adding it if new.
    pub fn slot_of(&mut self, vr: u32) -> usize {
        if let Some(i) = self.vrs.iter().position(|v| *v == vr) {
            return i;
        }
        self.vrs.push(vr);
        self.values.push(T::default());
        self.vrs.len() - 1
    }
}

/// The variables of one component, grouped by type.
#[derive(Default)]
pub struct Values {
    pub real: Buffer<f64>,
    pub integer: Buffer<i32>,
    /// fmi2Boolean ints (0 false, else true), so no conversion buffer per call.
    pub boolean: Buffer<i32>,
    pub string: Buffer<String>,
}

/// Where a variable sits in a [`Values`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Place {
    pub base: BaseType,
    pub index: usize,
}

impl Values {
    pub fn place(&mut self, v: &VarRef) -> Place {
        let index = match v.base {
            BaseType::Real => self.real.slot_of(v.vr),
            BaseType::Integer | BaseType::Enumeration => self.integer.slot_of(v.vr),
            BaseType::Boolean => self.boolean.slot_of(v.vr),
            BaseType::String => self.string.slot_of(v.vr),
        };
        Place {
            base: v.base,
            index,
        }
    }

    /// A recorded column's number: a Real, or an Integer or Boolean (0/1) exactly as f64; NaN for a
    /// String or a place out of range.
    pub fn number(&self, p: Place) -> f64 {
        let found = match p.base {
            BaseType::Real => self.real.values.get(p.index).copied(),
            BaseType::Integer | BaseType::Enumeration => {
                self.integer.values.get(p.index).map(|x| f64::from(*x))
            }
            BaseType::Boolean => self
                .boolean
                .values
                .get(p.index)
                .map(|x| f64::from(u8::from(*x != 0))),
            BaseType::String => None,
        };
        found.unwrap_or(f64::NAN)
    }

    /// A String variable's text.
    pub fn text(&self, p: Place) -> Option<&str> {
        match p.base {
            BaseType::String => self.string.values.get(p.index).map(String::as_str),
            _ => None,
        }
    }

    /// Reads every buffered variable from the FMU (one call per non-empty type).
    pub fn read(&mut self, instance: &mut Instance) -> Result<Status, CallError> {
        let mut worst = Status::Ok;
        if !self.real.vrs.is_empty() {
            worst = worst.max(instance.get_real(&self.real.vrs, &mut self.real.values)?);
        }
        if !self.integer.vrs.is_empty() {
            worst = worst.max(instance.get_integer(&self.integer.vrs, &mut self.integer.values)?);
        }
        if !self.boolean.vrs.is_empty() {
            worst =
                worst.max(instance.get_boolean_raw(&self.boolean.vrs, &mut self.boolean.values)?);
        }
        if !self.string.vrs.is_empty() {
            let (s, strings) = instance.get_string(&self.string.vrs)?;
            self.string.values = strings;
            worst = worst.max(s);
        }
        Ok(worst)
    }

    /// Writes every buffered variable to the FMU.
    pub fn write(&self, instance: &mut Instance) -> Result<Status, CallError> {
        let mut worst = Status::Ok;
        if !self.real.vrs.is_empty() {
            worst = worst.max(instance.set_real(&self.real.vrs, &self.real.values)?);
        }
        if !self.integer.vrs.is_empty() {
            worst = worst.max(instance.set_integer(&self.integer.vrs, &self.integer.values)?);
        }
        if !self.boolean.vrs.is_empty() {
            worst = worst.max(instance.set_boolean_raw(&self.boolean.vrs, &self.boolean.values)?);
        }
        if !self.string.vrs.is_empty() {
            let refs: Vec<&str> = self.string.values.iter().map(String::as_str).collect();
            worst = worst.max(instance.set_string(&self.string.vrs, &refs)?);
        }
        Ok(worst)
    }

    /// Writes one value into its place; false if the types disagree.
    pub fn put(&mut self, p: Place, value: &Value) -> bool {
        match (p.base, value) {
            (BaseType::Real, Value::Real(x)) => {
                self.real.values.get_mut(p.index).map(|v| *v = *x).is_some()
            }
            (BaseType::Integer | BaseType::Enumeration, Value::Integer(x)) => self
                .integer
                .values
                .get_mut(p.index)
                .map(|v| *v = *x)
                .is_some(),
            (BaseType::Boolean, Value::Boolean(x)) => self
                .boolean
                .values
                .get_mut(p.index)
                .map(|v| *v = i32::from(*x))
                .is_some(),
            (BaseType::String, Value::String(x)) => self
                .string
                .values
                .get_mut(p.index)
                .map(|v| v.clone_from(x))
                .is_some(),
            _ => false,
        }
    }
}

/// A connection at run time: `inputs[to] = factor * outputs_of(source)[from] + offset` (Reals),
/// `inputs[to] = map(outputs_of(source)[from])` (Integers, Booleans with a mapping transformation).
#[derive(Clone, Debug)]
pub struct Link {
    pub source: usize,
    pub from: Place,
    pub to: Place,
    pub factor: f64,
    pub offset: f64,
    pub map: Option<ValueMap>,
}

pub struct Slot {
    pub name: String,
    pub instance: Instance,
    /// Steps every `multiple` base steps.
    pub multiple: u64,
    /// Inputs written before each step (connected inputs and inputs from the input file).
    pub inputs: Values,
    pub links: Vec<Link>,
    /// Saved before each step when rolling back is possible.
    pub state: Option<FmuState>,
    /// Time spent in this FMU's calls (set inputs, doStep, get outputs).
    pub busy: Duration,
    pub steps: u64,
    /// Parallel stepping: the step (t, h) this slot is to take, and its result.
    pub pending: Option<(f64, f64)>,
    pub outcome: Option<Result<Status, CallError>>,
}

impl Slot {
    /// Fills this slot's inputs from the sources' output buffers (`outputs[source]`).
    pub fn pull(&mut self, all_outputs: &[Values]) {
        for link in &self.links {
            let Some(src) = all_outputs.get(link.source) else {
                continue;
            };
            match link.from.base {
                BaseType::Real => {
                    if let (Some(x), Some(y)) = (
                        src.real.values.get(link.from.index),
                        self.inputs.real.values.get_mut(link.to.index),
                    ) {
                        *y = link.factor * *x + link.offset;
                    }
                }
                BaseType::Integer | BaseType::Enumeration => {
                    if let (Some(x), Some(y)) = (
                        src.integer.values.get(link.from.index),
                        self.inputs.integer.values.get_mut(link.to.index),
                    ) {
                        *y = link.map.as_ref().map_or(*x, |m| m.apply(*x));
                    }
                }
                BaseType::Boolean => {
                    if let (Some(x), Some(y)) = (
                        src.boolean.values.get(link.from.index),
                        self.inputs.boolean.values.get_mut(link.to.index),
                    ) {
                        *y = link.map.as_ref().map_or(*x, |m| m.apply(*x));
                    }
                }
                BaseType::String => {
                    if let (Some(x), Some(y)) = (
                        src.string.values.get(link.from.index),
                        self.inputs.string.values.get_mut(link.to.index),
                    ) {
                        y.clone_from(x);
                    }
                }
            }
        }
    }
}
