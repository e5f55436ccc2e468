#![allow(clippy::unwrap_used, clippy::indexing_slicing, clippy::panic)]

use super::*;

fn table(times: &[f64], columns: &[(&str, Vec<f64>)]) -> InputTable {
    InputTable {
        names: columns.iter().map(|(n, _)| (*n).to_owned()).collect(),
        times: times.to_vec(),
        columns: columns.iter().map(|(_, c)| c.clone()).collect(),
    }
}

fn grid(n: usize, h: f64) -> Vec<f64> {
    (0..n).map(|i| i as f64 * h).collect()
}

fn sine(times: &[f64], shift: f64) -> Vec<f64> {
    times.iter().map(|t| (t - shift).sin()).collect()
}

/// A unit step at `at` (s).
fn step(times: &[f64], at: f64) -> Vec<f64> {
    times
        .iter()
        .map(|t| if *t >= at { 1.0 } else { 0.0 })
        .collect()
}

#[test]
fn a_result_inside_its_tube_passes_and_says_how_close_it_came() {
    let t = grid(101, 0.01);
    let reference = table(&t, &[("y", sine(&t, 0.0))]);
    let noisy: Vec<f64> = sine(&t, 0.0).iter().map(|y| y + 5e-4).collect();
    let result = table(&t, &[("y", noisy), ("extra", vec![0.0; 101])]);
    let r = compare(&result, &reference, &Tolerance::default(), None);
    assert_eq!(r.len(), 1, "extra result columns are ignored");
    let Verdict::Pass { worst } = r[0].verdict else {
        panic!("{}", r[0])
    };
    assert!(worst > 0.4 && worst <= 1.0, "{worst}");
}

#[test]
fn a_result_that_leaves_its_tube_fails_at_the_first_time_it_does() {
    let t = grid(101, 0.01);
    let reference = table(&t, &[("y", sine(&t, 0.0))]);
    let mut y = sine(&t, 0.0);
    y[60] += 0.01;
    y[80] += 0.01;
    let result = table(&t, &[("y", y)]);
    let r = compare(&result, &reference, &Tolerance::default(), None);
    match r[0].verdict {
        Verdict::Left { time, .. } => assert_eq!(time, t[60]),
        ref v => panic!("{v:?}"),
    }
    assert!(
        r[0].to_string().contains("leaves its tube at t = 0.6"),
        "{}",
        r[0]
    );
}

#[test]
fn a_missing_column_fails_by_name() {
    let t = grid(11, 0.1);
    let reference = table(&t, &[("a", vec![1.0; 11]), ("b", vec![2.0; 11])]);
    let result = table(&t, &[("a", vec![1.0; 11])]);
    let r = compare(&result, &reference, &Tolerance::default(), None);
    assert!(r[0].passed());
    assert_eq!(r[1].verdict, Verdict::Missing);
    assert!(r[1].to_string().contains("b: missing in the result"));
}

#[test]
fn another_time_grid_is_compared_through_the_reference_in_between() {
    // The reference every 10 ms, the result every 3 ms (times the reference does not have).
    let (tr, tx) = (grid(101, 0.01), grid(335, 0.003));
    let reference = table(&tr, &[("y", sine(&tr, 0.0))]);
    let result = table(&tx, &[("y", sine(&tx, 0.0))]);
    // Linear interpolation of a sine at 10 ms errs by up to h^2/8 = 1.25e-5: inside 1e-3 of the range.
    assert!(compare(&result, &reference, &Tolerance::default(), None)[0].passed());
    // A result that stops early does not cover the reference.
    let short = table(&tx[..200], &[("y", sine(&tx[..200], 0.0))]);
    assert!(matches!(
        compare(&short, &reference, &Tolerance::default(), None)[0].verdict,
        Verdict::Short { .. }
    ));
}

#[test]
fn the_time_tolerance_lets_a_step_move_a_little_and_no_more() {
    let t = grid(201, 0.005);
    let reference = table(&t, &[("y", step(&t, 0.5))]);
    let result = table(&t, &[("y", step(&t, 0.51))]);
    let strict = Tolerance::default();
    assert!(!compare(&result, &reference, &strict, None)[0].passed());
    let shifted = Tolerance {
        time: 0.02,
        ..strict
    };
    assert!(compare(&result, &reference, &shifted, None)[0].passed());
    let late = table(&t, &[("y", step(&t, 0.6))]);
    assert!(!compare(&late, &reference, &shifted, None)[0].passed());
}

#[test]
fn only_the_named_signals_are_compared_and_junit_lists_each() {
    let t = grid(11, 0.1);
    let reference = table(&t, &[("a", vec![1.0; 11]), ("b", vec![2.0; 11])]);
    let result = table(&t, &[("a", vec![1.0; 11]), ("b", vec![3.0; 11])]);
    let only_a = ["a".to_owned()];
    assert!(
        compare(&result, &reference, &Tolerance::default(), Some(&only_a))
            .iter()
            .all(SignalReport::passed)
    );
    let unknown = ["c".to_owned()];
    let r = compare(&result, &reference, &Tolerance::default(), Some(&unknown));
    assert_eq!(r.len(), 1);
    assert_eq!(r[0].verdict, Verdict::NoReference);
    let r = compare(&result, &reference, &Tolerance::default(), None);
    let xml = junit::junit("out<1>.csv", &r);
    assert!(xml.contains("tests=\"2\" failures=\"1\""), "{xml}");
    assert!(
        xml.contains("<testcase classname=\"out&lt;1&gt;.csv\" name=\"a\"/>"),
        "{xml}"
    );
    assert!(
        xml.contains("<failure message=\"FAIL  b: leaves its tube at t = 0 s"),
        "{xml}"
    );
}
