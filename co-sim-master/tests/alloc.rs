//! No heap allocation per step: a counting global allocator sees the same number of allocations for a
//! run of 100 and of 2100 steps, but for one-time allocations whose count depends on timing (Jacobi,
//! Gauss-Seidel, parallel Jacobi with its helper thread; three connected FMUs, FMU states saved
//! before every step for rollback, CSV rows of Reals and Integers handed to the writer thread every
//! step).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]
mod common;

use acts_test_support::alloc::Counting;
use co_sim_master::master::{Algorithm, Recording, Run, Settings};
use co_sim_master::session;
use co_sim_master::ssp;

#[global_allocator]
static COUNTING: Counting = Counting;

#[test]
fn stepping_allocates_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let clock = common::c_fmu(dir.path(), "Clock", &common::CFmu::default());
    // Every FMU can get and set its state, so the master also saves states before each step.
    let pass = common::c_fmu(dir.path(), "Pass", &common::CFmu::default());
    let ssd = dir.path().join("s.ssd");
    std::fs::write(
        &ssd,
        format!(
            r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="a">
  <ssd:System name="s"><ssd:Elements>
    <ssd:Component name="src" source="{}"><ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters><ssv:Parameter name="mode"><ssv:Integer value="1"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings></ssd:Component>
    <ssd:Component name="a" source="{}"/>
    <ssd:Component name="b" source="{}"/>
  </ssd:Elements><ssd:Connections>
    <ssd:Connection startElement="src" startConnector="y" endElement="a" endConnector="u"/>
    <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
  </ssd:Connections></ssd:System>
</ssd:SystemStructureDescription>"#,
            clock.display(),
            pass.display(),
            pass.display()
        ),
    )
    .unwrap();
    let (system, _) = ssp::read_system(&ssd).unwrap();
    let fmus = session::load_fmus(&system, &Default::default()).unwrap();
    let wiring = session::check(&system, &fmus).unwrap();
    let csv = dir.path().join("o.csv");
    for (algorithm, parallel) in [
        (Algorithm::Jacobi, false),
        (Algorithm::GaussSeidel, false),
        (Algorithm::Jacobi, true),
    ] {
        let count = |steps: u32| {
            let settings = Settings {
                stop_time: f64::from(steps) * 0.01,
                step_size: 0.01,
                algorithm,
                parallel,
                // Rollback on (opt-in): the states are saved before every step, allocating nothing.
                max_retries: 4,
                ..Settings::default()
            };
            let recording = Recording {
                csv: Some(&csv),
                ..Recording::default()
            };
            let mut run = Run::build(&system, &fmus, &wiring, settings, &recording).unwrap();
            // Globally: the helper thread of parallel Jacobi and the CSV writer's thread too. (How
            // many steps the helper takes depends on the machine's load: with these no-op FMUs,
            // this thread's half is done in a microsecond and it takes the other half back
            // whenever the helper has not started it. Either way nothing is allocated.)
            Counting::count_global(|| {
                let summary = run.execute(&wiring.starts, &mut |_| {});
                assert!(summary.end.is_success());
                assert!(parallel || summary.parallel_steps == 0);
            })
        };
        count(10); // warm-up: what the first run allocates once (this thread's handle)
        let (short, long) = (count(100), count(2100));
        // The threads a run starts are running (their start-up allocations done) when it is built,
        // and the stepping thread never waits inside a channel (which allocates a wait entry).
        let extra = long.abs_diff(short);
        assert!(
            extra == 0,
            "{algorithm:?}, parallel {parallel}: {extra} allocations per 2000 extra steps"
        );
    }
}
