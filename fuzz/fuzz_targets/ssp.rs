#![no_main]
//! Fuzz target `ssp`: see `acts_fuzz_entries::ssp`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(why) = acts_fuzz_entries::run("ssp", data) {
        panic!("ssp: {why}");
    }
});
