//! Every model's own state restores into its instance: the fuzz seeds are made by saving, setting
//! and stepping (`acts_fuzz_entries::state_seeds`). Found by making them: Operator's states were
//! all refused (its task, saved with bincode, did not read back).
#![allow(clippy::unwrap_used)]

#[test]
fn every_model_restores_its_own_state() {
    let seeds = acts_fuzz_entries::state_seeds().unwrap();
    assert_eq!(seeds.len(), 2 * acts_fuzz_entries::MODELS.len());
    for (name, bytes) in &seeds {
        assert!(bytes.len() > 1, "{name}: an empty state");
    }
}
