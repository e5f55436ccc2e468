#![no_main]
//! Fuzz target `input_csv`: see `acts_fuzz_entries::input_csv`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(why) = acts_fuzz_entries::run("input_csv", data) {
        panic!("input_csv: {why}");
    }
});
