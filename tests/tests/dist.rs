//! Our own FMUs (built by `cargo xtask dist` into ACTS_DIST): each validates, runs alone through our
//! master's library as `cosim run-single --strict` runs it (1 s at h = 10 ms, every output
//! recorded), and agrees with `fmpy simulate` on the same grid to 1e-9.
//!
//! The library, not the `cosim` binary: cargo builds the binary only for co-sim-master's own tests
//! (whose CLI tests cover it), and the binary is a thin CLI over the same calls.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use acts_test_support::table::Table;
use acts_test_support::{cosim, dist, thirdparty};

#[test]
fn our_fmus_validate_run_and_agree_with_fmpy() {
    for fmu in dist::fmus() {
        let name = fmu.file_stem().unwrap().to_string_lossy().into_owned();
        let problems = cosim::problems(&fmu);
        assert!(problems.is_empty(), "{name}: {problems:#?}");
        let dir = tempfile::tempdir().unwrap();
        let (ours, theirs) = (dir.path().join("cosim.csv"), dir.path().join("fmpy.csv"));
        cosim::run(
            &cosim::single(&fmu),
            cosim::Run {
                stop_time: Some(1.0),
                step_size: Some(0.01),
                strict: true,
                ..cosim::Run::to(&ours)
            },
        );
        let grid = ["--stop-time", "1", "--output-interval", "0.01"];
        thirdparty::fmpy_simulate(&fmu, &grid, &theirs);
        let (a, b) = (
            Table::read_text_as_nan(&ours),
            Table::read_text_as_nan(&theirs),
        );
        assert_eq!(a.names(), b.names(), "{name}: same columns");
        assert_eq!(a.len(), 101, "{name}");
        assert_eq!(a.len(), b.len(), "{name}: same rows");
        for col in a.names() {
            let worst = a.max_difference(&b, col);
            assert!(worst <= 1e-9, "{name}: {col} differs by {worst}");
        }
    }
}
