#![no_main]
//! Fuzz target `model_description`: see `acts_fuzz_entries::model_description`.

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(why) = acts_fuzz_entries::run("model_description", data) {
        panic!("model_description: {why}");
    }
});
