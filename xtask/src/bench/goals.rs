//! Issue 11's goals, checked against the medians of a [`Report`].

use super::contenders as c;
use super::figures::{Goal, Report};
use super::stats::Spread;

/// Plant step at m = 8: at least 250x real time (<= 8 us at h = 2 ms); controller <= 5 us.
const PLANT_STEP_US: f64 = 8.0;
const CONTROLLER_STEP_US: f64 = 5.0;

/// "27x (22-30)": a median and its range over the rounds.
pub fn times(s: &Spread) -> String {
    let d = if s.median < 10.0 { 2 } else { 0 };
    format!("{:.d$}x ({:.d$}-{:.d$})", s.median, s.min, s.max)
}

/// A step cost (us) as the real-time factor of that part alone: h over its cost per step.
pub fn step_rtf(us: &Spread, step_s: f64) -> Spread {
    let f = |x: f64| 1e6 * step_s / x;
    Spread {
        median: f(us.median),
        min: f(us.max),
        max: f(us.min),
    }
}

pub fn check(r: &Report) -> Vec<Goal> {
    let mut goals = Vec::new();
    let mut add = |goal: &str, s: Option<Spread>, at_least: f64, extra: String| {
        goals.push(Goal {
            goal: goal.to_string(),
            measured: s.map_or("not measured".to_string(), |s| times(&s) + &extra),
            met: s.map(|s| s.median >= at_least),
        });
    };
    let run = |id: &str| r.run(id);
    let rtf = |id: &str| run(id).map(|x| x.real_time_factor);
    add(
        "cosim's defaults (every output recorded) >= 100x real time",
        rtf(c::DEFAULTS),
        100.0,
        String::new(),
    );
    let signals = run(c::SIGNALS);
    add(
        "11 signals recorded: >= 3x libcosim",
        signals.and_then(|x| x.vs_libcosim),
        3.0,
        String::new(),
    );
    let raw = match (run(c::FMPY_RAW), signals) {
        (Some(raw), Some(s)) => Spread::of_ratios(&raw.wall_s, &s.wall_s)
            .map_or(String::new(), |x| {
                format!("; {} the fmpy master on raw buffers", times(&x))
            }),
        _ => String::new(),
    };
    add(
        "11 signals recorded: >= 10x a competent fmpy master",
        signals.and_then(|x| x.vs_fmpy),
        10.0,
        raw,
    );
    let best = run(&r.best_cosim);
    add(
        "cosim's best configuration >= 150x real time",
        best.map(|x| x.real_time_factor),
        150.0,
        best.map_or(String::new(), |b| format!(" ({})", b.label)),
    );
    let fmu = |name: &str| {
        signals
            .and_then(|x| x.fmu_step_us.get(name))
            .map(|us| step_rtf(us, r.step_s))
    };
    let h_us = r.step_s * 1e6;
    add(
        "plant step at m = 8 <= 8 us: >= 250x real time",
        fmu(crate::closed_loop::PLANT),
        h_us / PLANT_STEP_US,
        String::new(),
    );
    add(
        "controller step <= 5 us: >= 400x real time",
        fmu(crate::closed_loop::CONTROLLER),
        h_us / CONTROLLER_STEP_US,
        String::new(),
    );
    let largest = r.scaling.iter().max_by_key(|s| s.m);
    goals.push(Goal {
        goal: "growth in m: loop cost(16) / cost(8) <= 2.2".to_string(),
        measured: largest.map_or("not measured".to_string(), |s| {
            format!(
                "m = 16 not buildable; cost({}) / cost(8) = {}",
                s.m,
                times(&s.loop_vs_m8)
            )
        }),
        met: None,
    });
    goals
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn times_keeps_two_digits_below_ten() {
        let s = |median, min, max| Spread { median, min, max };
        assert_eq!(times(&s(27.4, 22.2, 30.6)), "27x (22-31)");
        assert_eq!(times(&s(1.234, 1.1, 1.5)), "1.23x (1.10-1.50)");
        assert_eq!(times(&s(12.0, 9.4, 14.0)), "12x (9-14)");
    }

    #[test]
    fn a_step_cost_becomes_a_real_time_factor_with_its_range_swapped() {
        let us = Spread {
            median: 8.0,
            min: 4.0,
            max: 10.0,
        };
        let rtf = step_rtf(&us, 0.002);
        assert!((rtf.median - 250.0).abs() < 1e-9);
        assert!((rtf.min - 200.0).abs() < 1e-9 && (rtf.max - 500.0).abs() < 1e-9);
    }
}
