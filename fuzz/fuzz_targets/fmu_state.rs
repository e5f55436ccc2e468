#![no_main]
//! Fuzz target `fmu_state`: see `acts_fuzz_entries::fmu_state`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(why) = acts_fuzz_entries::run("fmu_state", data) {
        panic!("fmu_state: {why}");
    }
});
