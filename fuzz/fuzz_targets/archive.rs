#![no_main]
//! Fuzz target `archive`: see `acts_fuzz_entries::archive`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(why) = acts_fuzz_entries::run("archive", data) {
        panic!("archive: {why}");
    }
});
