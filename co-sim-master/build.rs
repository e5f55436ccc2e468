//! Compiles the C shim that turns the FMU's variadic logger call into a finished string
//! (csrc/logger.c), and the minimal C test FMU used by the tests and the benchmark (csrc/test_fmu.c,
//! a shared library in OUT_DIR whose path is `COSIM_TEST_FMU_SO`).
use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=csrc/logger.c");
    println!("cargo:rerun-if-changed=csrc/test_fmu.c");
    cc::Build::new()
        .file("csrc/logger.c")
        .warnings(true)
        .compile("cosim_logger_shim");

    let out = PathBuf::from(std::env::var_os("OUT_DIR").unwrap_or_default());
    let so = out.join("cosim_test_fmu.so");
    let compiler = cc::Build::new().opt_level(2).get_compiler();
    let status = compiler
        .to_command()
        .args(["-shared", "-fPIC", "-fvisibility=hidden", "-Wall", "-o"])
        .arg(&so)
        .arg("csrc/test_fmu.c")
        .status();
    match status {
        Ok(s) if s.success() => println!("cargo:rustc-env=COSIM_TEST_FMU_SO={}", so.display()),
        other => println!("cargo:warning=test FMU not built ({other:?}); its tests will fail"),
    }
}
