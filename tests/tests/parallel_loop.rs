//! Jacobi `--parallel` on the packaged closed loop (`dist/ClosedLoop/ClosedLoop.ssd`): the plant
//! and the controller step at once on two threads (the master's helper thread; the summary counts
//! those steps), and every output of every step is bit for bit what sequential Jacobi gives: the
//! result files are byte-identical.
//! 4 s of the operator's script (hover, then the start of the +x translation), every output
//! recorded.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use acts_test_support::{cosim, dist};
use co_sim_master::input::InputTable;
use co_sim_master::master::Algorithm;

#[test]
fn parallel_jacobi_equals_sequential_jacobi_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let (system, _unpacked) = cosim::read(&dist::closed_loop_file("ClosedLoop.ssd"));
    let inputs = InputTable::read(&acts_tests::script("translate-and-yaw.csv")).unwrap();
    let run = |parallel: bool| {
        let csv = dir.path().join(format!("parallel-{parallel}.csv"));
        let outcome = cosim::run(
            &system,
            cosim::Run {
                algorithm: Algorithm::Jacobi,
                stop_time: Some(4.0),
                inputs: Some(&inputs),
                parallel,
                ..cosim::Run::to(&csv)
            },
        );
        assert_eq!(outcome.summary.steps, 2000);
        // On two threads, but for steps where the helper had no core in time (a busy machine).
        assert_eq!(outcome.summary.parallel_steps > 0, parallel);
        std::fs::read(&csv).unwrap()
    };
    let (sequential, parallel) = (run(false), run(true));
    assert!(sequential.len() > 1_000_000, "every output recorded");
    assert!(
        sequential == parallel,
        "the CSVs differ from byte {:?}",
        sequential.iter().zip(&parallel).position(|(a, b)| a != b)
    );
}
