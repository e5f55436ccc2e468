//! Compiles the C shim that turns the FMU's variadic logger call into a finished string (see csrc/logger.c).
fn main() {
    println!("cargo:rerun-if-changed=csrc/logger.c");
    cc::Build::new()
        .file("csrc/logger.c")
        .warnings(true)
        .compile("cosim_logger_shim");
}
