//! The FMI 2.0 C API as the importer sees it: the shared declarations ([`fmi2_abi`]) plus the C logger
//! shim this crate hands every FMU.

pub use fmi2_abi::*;

unsafe extern "C" {
    /// The variadic logger from csrc/logger.c; its environment must start with a [`super::logger`] sink.
    pub fn cosim_fmi2_logger(
        env: Fmi2ComponentEnvironment,
        instance: Fmi2String,
        status: Fmi2StatusRaw,
        category: Fmi2String,
        message: Fmi2String,
        ...
    );
}
