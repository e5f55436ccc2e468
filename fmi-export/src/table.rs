//! Variables stated as a table: one line a variable (or an index family in a loop), each naming its
//! causality, unit, description and where the value lives in the model.
//!
//! ```
//! use fmi_export::{place, table::{Table, NO_INPUTS}};
//! # #[derive(Default)] struct Payload { mass: f64, b: Vec<[f64; 3]>, p: [f64; 3] }
//! let mut t = Table::<Payload>::new();
//! t.fixed("payload.mass", "kg", "payload mass m_P", place!(s.mass)).min(0.0);
//! for i in 0..2 {
//!     for k in 0..3 {
//!         t.fixed(fmi_export::table::indexed("cable[#].b[#]", &[i, k]), "m", "attachment point", place!(s.b[i][k]));
//!     }
//! }
//! for k in 0..3 {
//!     t.output(fmi_export::table::indexed("p[#]", &[k]), "m", "position", NO_INPUTS, move |s: &Payload| s.p[k]);
//! }
//! assert_eq!(t.into_vec().len(), 10);
//! ```
//!
//! [`place!`](crate::place) turns one path into both accessors (`[i]` reads with `get(i)`, writes
//! with `get_mut(i)`), so a vector component is spelled once; a component that is absent reads as
//! NaN (0, false, "") and ignores writes. Units follow [`crate::variable::declared_unit`]: "1" and ""
//! declare none.

use crate::variable::{Access, Getter, Setter, Variable};
use crate::Variability;

/// A value type FMI can carry: Real, Integer, Boolean or String.
pub trait Scalar: Clone + Send + Sync + 'static {
    /// What an absent component reads as.
    fn missing() -> Self;
    /// The accessors as the export layer stores them.
    fn access<M>(get: Getter<M, Self>, set: Option<Setter<M, Self>>) -> Access<M>;
}

impl Scalar for f64 {
    fn missing() -> Self {
        f64::NAN
    }
    fn access<M>(get: Getter<M, Self>, set: Option<Setter<M, Self>>) -> Access<M> {
        Access::Real { get, set }
    }
}

impl Scalar for i32 {
    fn missing() -> Self {
        0
    }
    fn access<M>(get: Getter<M, Self>, set: Option<Setter<M, Self>>) -> Access<M> {
        Access::Integer { get, set }
    }
}

impl Scalar for bool {
    fn missing() -> Self {
        false
    }
    fn access<M>(get: Getter<M, Self>, set: Option<Setter<M, Self>>) -> Access<M> {
        Access::Boolean { get, set }
    }
}

impl Scalar for String {
    fn missing() -> Self {
        String::new()
    }
    fn access<M>(get: Getter<M, Self>, set: Option<Setter<M, Self>>) -> Access<M> {
        Access::String { get, set }
    }
}

/// Where a writable variable lives: a reader and a writer of one value of type `T`.
struct Place<M, T> {
    get: Getter<M, T>,
    set: Setter<M, T>,
}

impl<M: 'static, T: Scalar> Place<M, T> {
    /// A place reached through references (the pair [`place!`](crate::place) writes).
    fn at(
        get: impl for<'a> Fn(&'a M) -> Option<&'a T> + Send + Sync + 'static,
        set: impl for<'a> Fn(&'a mut M) -> Option<&'a mut T> + Send + Sync + 'static,
    ) -> Self {
        Place {
            get: Box::new(move |m| get(m).cloned().unwrap_or_else(T::missing)),
            set: Box::new(move |m, x| {
                if let Some(slot) = set(m) {
                    *slot = x;
                }
            }),
        }
    }
}

/// Both accessors of one path into the model: `place!(s.params.b[i][k])` reads
/// `s.params.b.get(i)?.get(k)?` and writes through `get_mut`. The first identifier names the model.
#[macro_export]
macro_rules! place {
    ($s:ident $($path:tt)*) => {
        (
            move |$s| $crate::__place_path!(@ref [$s] $($path)*),
            move |$s| $crate::__place_path!(@mut [$s] $($path)*),
        )
    };
}

#[doc(hidden)]
#[macro_export]
macro_rules! __place_path {
    (@ref [$($acc:tt)*] . $field:ident $($rest:tt)*) => {
        $crate::__place_path!(@ref [$($acc)* . $field] $($rest)*)
    };
    (@ref [$($acc:tt)*] [$idx:expr] $($rest:tt)*) => {
        $crate::__place_path!(@ref [(*($($acc)*).get($idx)?)] $($rest)*)
    };
    (@ref [$($acc:tt)*]) => {
        Some(&$($acc)*)
    };
    (@mut [$($acc:tt)*] . $field:ident $($rest:tt)*) => {
        $crate::__place_path!(@mut [$($acc)* . $field] $($rest)*)
    };
    (@mut [$($acc:tt)*] [$idx:expr] $($rest:tt)*) => {
        $crate::__place_path!(@mut [(*($($acc)*).get_mut($idx)?)] $($rest)*)
    };
    (@mut [$($acc:tt)*]) => {
        Some(&mut $($acc)*)
    };
}

/// An output that depends on no input at its communication point.
pub const NO_INPUTS: &[&str] = &[];

/// A structured name with 1-based indices: each `#` of `pattern` takes the next 0-based index + 1
/// (`indexed("cable[#].b[#]", &[0, 2])` is `cable[1].b[3]`).
pub fn indexed(pattern: &str, indices: &[usize]) -> String {
    let mut out = String::with_capacity(pattern.len() + 4);
    let mut next = indices.iter();
    for c in pattern.chars() {
        match (c, c == '#') {
            (_, true) => match next.next() {
                Some(i) => out.push_str(&(i + 1).to_string()),
                None => out.push('#'),
            },
            (c, false) => out.push(c),
        }
    }
    out
}

/// One method of [`Table`] per kind of writable variable: the same signature (the place is the
/// pair [`place!`](crate::place) writes), `$kind` setting causality and variability.
macro_rules! writable_kind {
    ($(#[$doc:meta])* $name:ident, |$v:ident| $kind:expr) => {
        $(#[$doc])*
        pub fn $name<T: Scalar, G, S>(
            &mut self,
            name: impl Into<String>,
            unit: &str,
            text: impl Into<String>,
            (get, set): (G, S),
        ) -> &mut Variable<M>
        where
            G: for<'a> Fn(&'a M) -> Option<&'a T> + Send + Sync + 'static,
            S: for<'a> Fn(&'a mut M) -> Option<&'a mut T> + Send + Sync + 'static,
        {
            let $v = self.writable(name.into(), unit, text.into(), Place::at(get, set));
            $kind;
            $v
        }
    };
}

/// The variables of a model in value-reference order, stated a line each.
pub struct Table<M> {
    vars: Vec<Variable<M>>,
}

impl<M: 'static> Default for Table<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: 'static> Table<M> {
    pub fn new() -> Self {
        Table { vars: Vec::new() }
    }

    /// The variables, numbered by the export layer in this order.
    pub fn into_vec(self) -> Vec<Variable<M>> {
        self.vars
    }

    /// Appends a variable stated the long way (a builder on [`Variable`]).
    pub fn push(&mut self, v: Variable<M>) -> &mut Variable<M> {
        let i = self.vars.len();
        self.vars.push(v);
        // Just pushed: the index exists.
        #[allow(clippy::indexing_slicing)]
        &mut self.vars[i]
    }

    fn writable<T: Scalar>(
        &mut self,
        name: String,
        unit: &str,
        text: String,
        place: Place<M, T>,
    ) -> &mut Variable<M> {
        let mut v = Variable::new(name, T::access(place.get, Some(place.set)));
        if !matches!(v.access, Access::Real { .. }) {
            v.variability = Variability::Discrete;
        }
        v.description = Some(text);
        self.push(v.unit(unit))
    }

    writable_kind!(
        /// A fixed parameter: set before initialization only; changing one rebuilds the model.
        fixed,
        |v| {
            v.causality = crate::Causality::Parameter;
            v.variability = Variability::Fixed;
        }
    );

    writable_kind!(
        /// A tunable parameter: may change between steps; changing one retunes the model.
        tunable,
        |v| {
            v.causality = crate::Causality::Parameter;
            v.variability = Variability::Tunable;
        }
    );

    writable_kind!(
        /// An input (Reals continuous, other types discrete).
        input,
        |v| v.causality = crate::Causality::Input
    );

    /// An output depending directly on the named inputs (`NO_INPUTS`: on none).
    pub fn output<T: Scalar, D: AsRef<str>>(
        &mut self,
        name: impl Into<String>,
        unit: &str,
        text: impl Into<String>,
        depends_on: &[D],
        get: impl Fn(&M) -> T + Send + Sync + 'static,
    ) -> &mut Variable<M> {
        let mut v = Variable::new(name, T::access(Box::new(get), None));
        if !matches!(v.access, Access::Real { .. }) {
            v.variability = Variability::Discrete;
        }
        v.description = Some(text.into());
        v.causality = crate::Causality::Output;
        v.depends_on = Some(depends_on.iter().map(|d| d.as_ref().to_string()).collect());
        self.push(v.unit(unit))
    }
}

impl<M: crate::Model> Table<M> {
    /// A Real output depending directly on the named inputs, whose value the model keeps at
    /// `M::real_outputs()[slot]` (read there by fmi2GetReal; NaN if the slice is shorter).
    pub fn output_slot<D: AsRef<str>>(
        &mut self,
        name: impl Into<String>,
        unit: &str,
        text: impl Into<String>,
        depends_on: &[D],
        slot: usize,
    ) -> &mut Variable<M> {
        let get = move |m: &M| m.real_outputs().get(slot).copied().unwrap_or(f64::NAN);
        let v = self.output(name, unit, text, depends_on, get);
        v.slot = Some(slot);
        v
    }
}

impl<M> Variable<M> {
    /// Inclusive lower bound of a Real; a set below it is refused.
    pub fn min(&mut self, min: f64) -> &mut Self {
        self.min = Some(min);
        self
    }

    /// Inclusive upper bound of a Real; a set above it is refused.
    pub fn max(&mut self, max: f64) -> &mut Self {
        self.max = Some(max);
        self
    }

    /// Marks a parameter that every connected peer with a parameter of the same name must be given
    /// the same value of ([`model_description::shared_parameter`]).
    pub fn shared_with_peers(&mut self) -> &mut Self {
        self.shared_with_peers = true;
        self
    }

    /// The unit shown to people (e.g. "deg" for a variable in "rad").
    pub fn shown_in(&mut self, display_unit: &str) -> &mut Self {
        self.display_unit = Some(display_unit.to_string());
        self
    }
}
