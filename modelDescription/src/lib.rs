//! FMI 2.0 model descriptions: the types ([`model`]), a reader that names the line of every error
//! ([`read`]), a writer that follows the XSD's element order and number formats ([`write`]), a validator
//! that reports what `fmpy validate` and FMI Library (libcosim) would reject ([`validate()`]), and the
//! interface hash used as GUID ([`guid`]).

pub mod guid;
pub mod model;
pub mod read;
pub mod shared_parameter;
pub mod validate;
pub mod write;

pub use model::*;
pub use read::{from_str, ReadError};
pub use validate::{validate, Origin, Problem, Rule};
pub use write::to_string;
