//! How the rounds of one figure are summarized: the median and the range (min-max) over the rounds.

use serde::{Deserialize, Serialize};

/// A figure over the benchmark's rounds, in the unit of the samples it was made from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    pub median: f64,
    pub min: f64,
    pub max: f64,
}

impl Spread {
    /// The median (the mean of the middle two for an even count) and the range of `samples`;
    /// `None` without samples or with a NaN among them (a figure that was not measured).
    pub fn of(samples: &[f64]) -> Option<Spread> {
        if samples.is_empty() || samples.iter().any(|x| x.is_nan()) {
            return None;
        }
        let mut sorted = samples.to_vec();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len();
        let median = match (sorted.get((n - 1) / 2), sorted.get(n / 2)) {
            (Some(a), Some(b)) => 0.5 * (a + b),
            _ => return None,
        };
        Some(Spread {
            median,
            min: *sorted.first()?,
            max: *sorted.last()?,
        })
    }

    /// Each sample's figure through `f` (e.g. wall time to real-time factor), summarized.
    pub fn of_each(samples: &[f64], f: impl Fn(f64) -> f64) -> Option<Spread> {
        Spread::of(&samples.iter().map(|&x| f(x)).collect::<Vec<_>>())
    }

    /// `a[r] / b[r]` round by round (two figures measured in the same minutes), summarized.
    pub fn of_ratios(a: &[f64], b: &[f64]) -> Option<Spread> {
        if a.len() != b.len() {
            return None;
        }
        Spread::of(&a.iter().zip(b).map(|(x, y)| x / y).collect::<Vec<_>>())
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn odd_count_takes_the_middle_sample() {
        let s = Spread::of(&[3.0, 1.0, 2.0, 10.0, 0.5]).unwrap();
        assert_eq!(
            s,
            Spread {
                median: 2.0,
                min: 0.5,
                max: 10.0
            }
        );
    }

    #[test]
    fn even_count_takes_the_mean_of_the_middle_two() {
        let s = Spread::of(&[4.0, 1.0, 2.0, 3.0]).unwrap();
        assert_eq!((s.median, s.min, s.max), (2.5, 1.0, 4.0));
    }

    #[test]
    fn nothing_or_nan_is_no_figure() {
        assert_eq!(Spread::of(&[]), None);
        assert_eq!(Spread::of(&[1.0, f64::NAN]), None);
    }

    #[test]
    fn ratios_are_taken_round_by_round_before_the_median() {
        // Round 2 is slow for both: its ratio is still 2, which medians of each would not give.
        let fast = [1.0, 3.0, 1.0];
        let slow = [2.0, 6.0, 2.0];
        let r = Spread::of_ratios(&slow, &fast).unwrap();
        assert_eq!((r.median, r.min, r.max), (2.0, 2.0, 2.0));
        assert_eq!(Spread::of_ratios(&[1.0], &[1.0, 2.0]), None);
    }

    #[test]
    fn of_each_maps_before_summarizing() {
        let rtf = Spread::of_each(&[0.5, 0.25, 1.0], |wall| 10.0 / wall).unwrap();
        assert_eq!((rtf.median, rtf.min, rtf.max), (20.0, 10.0, 40.0));
    }
}
