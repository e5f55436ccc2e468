//! Issue 11's goals, checked against the medians of a [`Report`].

use super::contenders as c;
use super::figures::{Goal, Report, Scaling};
use super::stats::Spread;

/// Plant step at m = 8: at least 250x real time (<= 8 us at h = 2 ms); controller <= 5 us.
const PLANT_STEP_US: f64 = 8.0;
const CONTROLLER_STEP_US: f64 = 5.0;
/// The loop's cost at m = 16 over its cost at m = 8.
const GROWTH_16_OVER_8: f64 = 2.2;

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
    goals
}

/// Issue 11's growth goal: the loop at m = 16 at most [`GROWTH_16_OVER_8`] times as costly as at
/// m = 8 (round by round); without an m = 16 row, the largest m measured, not judged.
pub fn growth(scaling: &[Scaling]) -> Goal {
    let goal = format!("growth in m: loop cost(16) / cost(8) <= {GROWTH_16_OVER_8}");
    let at = |m: usize| scaling.iter().find(|s| s.m == m);
    if let Some(s) = at(16) {
        return Goal {
            goal,
            measured: times(&s.loop_vs_m8),
            met: Some(s.loop_vs_m8.median <= GROWTH_16_OVER_8),
        };
    }
    let largest = scaling.iter().filter(|s| s.m != 8).max_by_key(|s| s.m);
    Goal {
        goal,
        measured: largest.map_or("not measured".to_string(), |s| {
            format!(
                "m = 16 not measured; cost({}) / cost(8) = {}",
                s.m,
                times(&s.loop_vs_m8)
            )
        }),
        met: None,
    }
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

    #[test]
    fn the_growth_goal_is_judged_at_m_16_only() {
        let s = |median| Spread {
            median,
            min: median - 0.1,
            max: median + 0.1,
        };
        let row = |m, loop_vs_m8| Scaling {
            m,
            plant_step_us: s(10.0),
            controller_step_us: s(10.0),
            loop_step_us: s(20.0),
            plant_vs_m8: s(1.0),
            controller_vs_m8: s(1.0),
            loop_vs_m8: s(loop_vs_m8),
        };
        let g = growth(&[row(8, 1.0), row(12, 1.5)]);
        assert_eq!(g.met, None);
        assert_eq!(
            g.measured,
            "m = 16 not measured; cost(12) / cost(8) = 1.50x (1.40-1.60)"
        );
        assert_eq!(growth(&[row(8, 1.0), row(16, 2.1)]).met, Some(true));
        let g = growth(&[row(8, 1.0), row(12, 1.5), row(16, 2.3)]);
        assert_eq!(
            (g.met, g.measured.as_str()),
            (Some(false), "2.30x (2.20-2.40)")
        );
    }
}
