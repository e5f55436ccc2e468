//! FMI 2.0 Co-Simulation importer: the C ABI ([`ffi`]), the loaded binary ([`library`]), the logger
//! ([`logger`]) and the instance handle ([`instance`]).

pub mod ffi;
pub mod instance;
pub mod library;
pub mod logger;
pub mod python;
pub mod status;

pub use instance::{FmuState, Instance, InstantiateArgs};
pub use library::{preload_global, Library, LibraryError};
pub use logger::LogRecord;
pub use status::{CallError, Status};
