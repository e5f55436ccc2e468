//! Every model's own state restores into its instance: the fuzz seeds are made by saving, setting
//! and stepping (`acts_fuzz_entries::state_seeds`). Found by making them: Operator's states were
//! all refused (its task, saved with bincode, did not read back). And the `fmu_state` target
//! covers every FMU of dist/.
#![allow(clippy::unwrap_used)]

#[test]
fn every_model_restores_its_own_state() {
    let seeds = acts_fuzz_entries::state_seeds().unwrap();
    assert_eq!(seeds.len(), 2 * acts_fuzz_entries::MODELS.len());
    for (name, bytes) in &seeds {
        assert!(bytes.len() > 1, "{name}: an empty state");
    }
}

#[test]
fn every_fmu_of_dist_has_a_state_model() {
    let mut packaged: Vec<String> = acts_test_support::dist::fmus()
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    let mut fuzzed: Vec<String> = acts_fuzz_entries::MODELS
        .iter()
        .map(|m| m.to_string())
        .collect();
    packaged.sort();
    fuzzed.sort();
    assert_eq!(fuzzed, packaged, "the fmu_state target's models vs dist/");
}
