//! Every committed fuzz input, replayed on stable through the function its fuzz target calls:
//! `fuzz/corpus/<target>/*` (the minimised corpora) and `fuzz/regressions/<target>/*` (the inputs
//! that once failed). A panic or a broken property names the file; a panic counts even where the
//! export layer catches it at the C boundary (the fuzzer's panic hook aborts on it too).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::print_stdout,
    clippy::indexing_slicing
)]

use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::Once;

thread_local! {
    /// Panics on this thread seen by the hook, caught or not (tests run on threads of their own).
    static PANICS: Cell<usize> = const { Cell::new(0) };
}

fn panics() -> usize {
    PANICS.with(Cell::get)
}

fn count_panics() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            PANICS.with(|n| n.set(n.get() + 1));
            default(info);
        }));
    });
}

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz")
}

/// The files of `dir`, sorted; none if it does not exist.
fn inputs(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| d.filter_map(Result::ok).map(|e| e.path()).collect())
        .unwrap_or_default();
    files.retain(|p| p.is_file());
    files.sort();
    files
}

fn replay(target: &str) {
    let corpus = inputs(&fuzz_dir().join("corpus").join(target));
    assert!(
        !corpus.is_empty(),
        "fuzz/corpus/{target} is empty: the smoke would test nothing"
    );
    let regressions = inputs(&fuzz_dir().join("regressions").join(target));
    count_panics();
    let mut failures = Vec::new();
    for file in corpus.iter().chain(&regressions) {
        let data = std::fs::read(file).unwrap();
        let before = panics();
        let outcome = catch_unwind(AssertUnwindSafe(|| acts_fuzz_entries::run(target, &data)));
        match outcome {
            Ok(Ok(())) if panics() != before => {
                failures.push(format!("{}: panicked (caught)", file.display()))
            }
            Ok(Ok(())) => {}
            Ok(Err(why)) => failures.push(format!("{}: {why}", file.display())),
            Err(_) => failures.push(format!("{}: panicked", file.display())),
        }
    }
    println!(
        "{target}: {} corpus and {} regression inputs replayed",
        corpus.len(),
        regressions.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn model_description_corpus() {
    replay("model_description");
}

#[test]
fn ssp_corpus() {
    replay("ssp");
}

#[test]
fn input_csv_corpus() {
    replay("input_csv");
}

#[test]
fn archive_corpus() {
    replay("archive");
}

#[test]
fn fmu_state_corpus() {
    replay("fmu_state");
}

#[test]
fn every_target_has_a_test() {
    assert_eq!(
        acts_fuzz_entries::TARGETS,
        [
            "model_description",
            "ssp",
            "input_csv",
            "archive",
            "fmu_state"
        ]
    );
}

/// The `fmu_state` corpus reaches every model, framed by the target (selector high bit clear) and
/// as whole buffers (set), so the replay above restores a state of each.
#[test]
fn fmu_state_corpus_covers_every_model() {
    let models = acts_fuzz_entries::MODELS;
    let mut seen = vec![[false; 2]; models.len()];
    for file in inputs(&fuzz_dir().join("corpus/fmu_state")) {
        if let Some(&selector) = std::fs::read(&file).unwrap().first() {
            let model = usize::from(selector & 0x7f) % models.len();
            seen[model][usize::from(selector >> 7)] = true;
        }
    }
    let missing: Vec<&str> = models
        .iter()
        .zip(&seen)
        .filter(|(_, s)| !(s[0] && s[1]))
        .map(|(m, _)| *m)
        .collect();
    assert!(
        missing.is_empty(),
        "no framed or no raw input for {missing:?}"
    );
}

/// The known, unfixed finds (`fuzz/known/<target>/`): each must still panic, or it belongs in
/// `regressions/`.
#[test]
fn the_known_finds_still_panic() {
    count_panics();
    for target in acts_fuzz_entries::TARGETS {
        for file in inputs(&fuzz_dir().join("known").join(target)) {
            let data = std::fs::read(&file).unwrap();
            let before = panics();
            let _ = catch_unwind(AssertUnwindSafe(|| acts_fuzz_entries::run(target, &data)));
            assert!(
                panics() > before,
                "{} no longer panics: move it to fuzz/regressions/{target}/",
                file.display()
            );
        }
    }
}
