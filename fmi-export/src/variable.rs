//! What a component declares about each of its variables: name, type, causality, variability, unit,
//! description, output dependencies, and how to read and write it. Models state them as a table
//! ([`crate::table`]); the few builders here are for a variable whose setter does more than store
//! (`Table::push(Variable::real(..).set_real(..).parameter(..))`).
//!
//! Value references are not written by hand: the export layer numbers the variables in declaration
//! order (0, 1, 2, ...), unique across all types. Start values are read from a freshly constructed
//! instance, so the `start` in modelDescription.xml is by construction the value the FMU starts with.

use model_description::{Causality, Initial, Variability};

/// Reads a variable from the model.
pub type Getter<M, T> = Box<dyn Fn(&M) -> T + Send + Sync>;
/// Writes a variable into the model.
pub type Setter<M, T> = Box<dyn Fn(&mut M, T) + Send + Sync>;

/// The type of a variable and its accessors. A `None` setter makes the variable read-only.
pub enum Access<M> {
    Real {
        get: Getter<M, f64>,
        set: Option<Setter<M, f64>>,
    },
    Integer {
        get: Getter<M, i32>,
        set: Option<Setter<M, i32>>,
    },
    Boolean {
        get: Getter<M, bool>,
        set: Option<Setter<M, bool>>,
    },
    String {
        get: Getter<M, String>,
        set: Option<Setter<M, String>>,
    },
}

/// One scalar variable of a component.
pub struct Variable<M> {
    pub name: String,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    /// `None`: the standard's default for (causality, variability).
    pub initial: Option<Initial>,
    /// Unit name for Real variables (e.g. "m/s"); declared in UnitDefinitions automatically.
    pub unit: Option<String>,
    /// Display unit (e.g. "deg" for a variable in "rad").
    pub display_unit: Option<String>,
    /// Inclusive bounds for Real values; a set outside them is refused with fmi2Error.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For outputs: the names of the inputs it depends on directly (feedthrough) within one
    /// communication point. `None` = depends on all inputs; `Some(vec![])` = on none.
    pub depends_on: Option<Vec<String>>,
    /// A parameter every connected peer that has one of the same name must be given the same
    /// value (the obstacle world of the closed loop): declared in modelDescription.xml as the tool
    /// annotation of [`model_description::shared_parameter`] so that a master can check it.
    pub shared_with_peers: bool,
    /// A Real output whose value is `Model::real_outputs()[slot]`
    /// ([`crate::table::Table::output_slot`]): fmi2GetReal copies it from there instead of calling
    /// its getter (which reads the same element).
    pub slot: Option<usize>,
    pub access: Access<M>,
}

/// The unit a variable declares for `unit`: none for a dimensionless quantity ("1" or "").
pub fn declared_unit(unit: &str) -> Option<String> {
    (!(unit.is_empty() || unit == "1")).then(|| unit.to_string())
}

impl<M: 'static> Variable<M> {
    pub(crate) fn new(name: impl Into<String>, access: Access<M>) -> Self {
        Variable {
            name: name.into(),
            description: None,
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            depends_on: None,
            shared_with_peers: false,
            slot: None,
            access,
        }
    }

    /// A Real variable read through `get`.
    pub fn real(name: impl Into<String>, get: impl Fn(&M) -> f64 + Send + Sync + 'static) -> Self {
        Self::new(
            name,
            Access::Real {
                get: Box::new(get),
                set: None,
            },
        )
    }

    /// Makes the variable writable for a Real variable.
    pub fn set_real(mut self, set: impl Fn(&mut M, f64) + Send + Sync + 'static) -> Self {
        if let Access::Real { set: s, .. } = &mut self.access {
            *s = Some(Box::new(set));
        }
        self
    }

    pub fn describe(mut self, text: impl Into<String>) -> Self {
        self.description = Some(text.into());
        self
    }

    /// Declares the unit of a Real variable. A dimensionless quantity ("1" or "") carries none:
    /// the one rule for every FMU, so that no `unit="1"` needs a definition of its own.
    pub fn unit(mut self, unit: &str) -> Self {
        self.unit = declared_unit(unit);
        self
    }

    /// causality = parameter with the given variability (fixed or tunable); initial = exact.
    pub fn parameter(mut self, variability: Variability) -> Self {
        self.causality = Causality::Parameter;
        self.variability = variability;
        self
    }

    /// Whether an importer may write this variable at all (in some state).
    pub fn is_settable(&self) -> bool {
        match &self.access {
            Access::Real { set, .. } => set.is_some(),
            Access::Integer { set, .. } => set.is_some(),
            Access::Boolean { set, .. } => set.is_some(),
            Access::String { set, .. } => set.is_some(),
        }
    }
}
