//! Loading real third-party (pythonfmu) FMUs into the Rust process and driving them through the FMI API.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing, clippy::panic)]
mod common;

use co_sim_master::{Fmu, LoadOptions};

#[test]
fn pythonfmu_fmu_runs_in_a_rust_process() {
    common::preload_python();
    let fmu = Fmu::load(&common::thirdparty("Mass1"), &LoadOptions::default()).unwrap();
    let mut inst = fmu.instantiate("m1", true).unwrap();
    inst.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[4], &[0.0]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut t = 0.0;
    for _ in 0..10 {
        inst.do_step(t, 0.01, true).unwrap();
        t += 0.01;
    }
    let mut x = [0.0; 2];
    inst.get_real(&[2, 3], &mut x).unwrap();
    // m x'' = -k x with x(0)=1: x = cos(2 t)
    assert!((x[0] - (2.0f64 * 0.1).cos()).abs() < 1e-3, "{x:?}");
    inst.terminate().unwrap();
}
