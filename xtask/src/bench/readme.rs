//! The README's "Loop speed (cargo xtask bench)" blocks: ratios only, rendered from a [`Report`]
//! (the m = 8 table) and its [`Growth`] (the growth table, which `--only scaling` renders alone),
//! each put between its markers.

use std::fmt::Write as _;

use super::figures::{Growth, Machine, Report};
use super::goals::{step_rtf, times};

pub const BEGIN: &str =
    "<!-- bench:begin: written by `cargo xtask bench` from results/bench.json; do not edit -->";
pub const END: &str = "<!-- bench:end -->";
pub const GROWTH_BEGIN: &str = "<!-- bench-growth:begin: written by `cargo xtask bench` (or `--only scaling`, results/bench-scaling.json); do not edit -->";
pub const GROWTH_END: &str = "<!-- bench-growth:end -->";

/// The m = 8 block between its markers (markers included).
pub fn render(r: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{BEGIN}");
    let _ = writeln!(
        s,
        "{} s of `{}` at h = {} ms (m = 8), each run in its own process, {} rounds with the runs \
         interleaved; medians (min-max over the rounds), ratios taken round by round. Wall time from \
         initialization to the last step: cosim's `--summary`; libcosim's `execution.step`, the fmpy \
         master's loop timed in `xtask/python/bench_*.py` (loading and instantiation not counted). \
         The 11 signals: payload position p[1..3] and the 8 cable tensions. {}\n",
        r.stop_time_s,
        r.system,
        r.step_s * 1e3,
        r.rounds,
        machine(&r.machine),
    );
    let _ = writeln!(
        s,
        "| run | real-time factor | vs libcosim | vs fmpy master |"
    );
    let _ = writeln!(s, "|---|---|---|---|");
    let or_dash = |x: Option<String>| x.unwrap_or_else(|| "-".to_string());
    for run in r.runs.iter().filter(|x| x.m == 8) {
        let best = if run.id == r.best_cosim {
            " **(best)**"
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "| {}{best} | {} | {} | {} |",
            run.label,
            times(&run.real_time_factor),
            or_dash(run.vs_libcosim.as_ref().map(times)),
            or_dash(run.vs_fmpy.as_ref().map(times)),
        );
    }
    let _ = writeln!(s, "\n| goal (issue 11) | measured | met |\n|---|---|---|");
    for g in &r.goals {
        let met = match g.met {
            Some(true) => "yes",
            Some(false) => "no",
            None => "-",
        };
        let _ = writeln!(s, "| {} | {} | {met} |", g.goal, g.measured);
    }
    let _ = writeln!(s, "{END}");
    s
}

/// The growth block between its markers, from `rounds` rounds of `stop_time_s` at h = `step_s`.
pub fn render_growth(
    g: &Growth,
    stop_time_s: f64,
    step_s: f64,
    rounds: usize,
    m: &Machine,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{GROWTH_BEGIN}");
    let met = match g.goal.met {
        Some(true) => "met",
        Some(false) => "not met",
        None => "not judged",
    };
    let _ = writeln!(
        s,
        "Growth in m (cosim, Gauss-Seidel, payload position and the m tensions recorded; {stop_time_s} s \
         of each m's closed loop at h = {} ms, {rounds} rounds interleaved, ratios round by round; \
         every run must end with the payload held at the start): each FMU's step as real time over \
         its busy time per step (cosim's summary), the loop's real-time factor, and each cost over \
         m = 8's. {}\n\nGoal (issue 11): {}: {}, {met}.\n",
        step_s * 1e3,
        machine(m),
        g.goal.goal,
        g.goal.measured,
    );
    let _ = writeln!(
        s,
        "| m | plant step | controller step | loop | plant cost / m = 8 | controller / m = 8 | loop / m = 8 |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for row in &g.scaling {
        let rtf = |us| times(&step_rtf(us, step_s));
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} |",
            row.m,
            rtf(&row.plant_step_us),
            rtf(&row.controller_step_us),
            rtf(&row.loop_step_us),
            times(&row.plant_vs_m8),
            times(&row.controller_vs_m8),
            times(&row.loop_vs_m8),
        );
    }
    for x in &g.excluded_m {
        let _ = writeln!(s, "\nNot built: m = {}: {}.", x.m, x.why);
    }
    let _ = writeln!(s, "{GROWTH_END}");
    s
}

/// "2 cores, load average 7.1 before the rounds and 6.8 after." (the load says how far the
/// figures are from a quiet machine's).
fn machine(m: &Machine) -> String {
    let load = |x: Option<f64>| x.map_or("?".to_string(), |x| format!("{x:.1}"));
    format!(
        "Machine: {} cores, 1-minute load average {} before the rounds and {} after.",
        m.cores,
        load(m.load_before),
        load(m.load_after)
    )
}

/// `readme` with the text from [`BEGIN`] to [`END`] replaced by `block`; an error when the markers
/// are missing or out of order (the section is written once by hand, then only regenerated).
pub fn splice(readme: &str, block: &str) -> Result<String, String> {
    splice_between(readme, (BEGIN, END), block)
}

/// [`splice`] for the growth block, between [`GROWTH_BEGIN`] and [`GROWTH_END`].
pub fn splice_growth(readme: &str, block: &str) -> Result<String, String> {
    splice_between(readme, (GROWTH_BEGIN, GROWTH_END), block)
}

fn splice_between(readme: &str, (begin, end): (&str, &str), block: &str) -> Result<String, String> {
    let start = readme
        .find(begin)
        .ok_or(format!("README.md has no line {begin}"))?;
    let (head, rest) = readme.split_at(start);
    let after = rest
        .find(end)
        .map(|i| i + end.len())
        .ok_or(format!("README.md has no {end} after {begin}"))?;
    let (_, tail) = rest.split_at(after);
    let tail = tail.strip_prefix('\n').unwrap_or(tail);
    Ok(format!("{head}{block}{tail}"))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use crate::bench::figures::example;

    #[test]
    fn the_block_has_every_run_goal_and_m_and_no_absolute_time() {
        let r = example();
        let block = render(&r);
        assert!(block.starts_with(BEGIN) && block.trim_end().ends_with(END));
        for run in &r.runs {
            assert_eq!(block.contains(&run.label), run.m == 8, "{}", run.label);
        }
        for g in &r.goals {
            assert!(block.contains(&g.goal), "{}", g.goal);
        }
        let growth = render_growth(&r.growth, r.stop_time_s, r.step_s, r.rounds, &r.machine);
        assert!(growth.starts_with(GROWTH_BEGIN) && growth.trim_end().ends_with(GROWTH_END));
        assert!(
            growth.contains("| 12 |") && growth.contains("m = 4: "),
            "{growth}"
        );
        assert!(growth.contains(&r.growth.goal.goal) && !block.contains("| 12 |"));
        // Seconds and microseconds stay in results/bench.json.
        for b in [&block, &growth] {
            assert!(!b.contains(" us |") && !b.contains(" s |"), "{b}");
        }
        // The m = 8 table: the defaults at 20x real time, libcosim's wall 1.5x theirs... (example()).
        assert!(
            block.contains(
                "| cosim, every output recorded (Gauss-Seidel) | 20x (20-20) | 1.50x (1.50-1.50) |"
            ),
            "{block}"
        );
    }

    #[test]
    fn splice_replaces_only_the_block() {
        let readme = format!("# T\n\nbefore\n{BEGIN}\nold table\n{END}\nafter\n");
        let out = splice(&readme, &format!("{BEGIN}\nnew\n{END}\n")).unwrap();
        assert_eq!(out, format!("# T\n\nbefore\n{BEGIN}\nnew\n{END}\nafter\n"));
        // Idempotent: splicing the same block again changes nothing.
        assert_eq!(
            splice(&out, &format!("{BEGIN}\nnew\n{END}\n")).unwrap(),
            out
        );
    }

    #[test]
    fn the_growth_block_is_spliced_alone() {
        let readme = format!("{BEGIN}\nm8\n{END}\n{GROWTH_BEGIN}\nold\n{GROWTH_END}\n");
        let block = format!("{GROWTH_BEGIN}\nnew\n{GROWTH_END}\n");
        let out = splice_growth(&readme, &block).unwrap();
        assert_eq!(out, format!("{BEGIN}\nm8\n{END}\n{block}"));
        assert!(splice_growth(&format!("{BEGIN}\n{END}\n"), &block).is_err());
    }

    #[test]
    fn splice_without_markers_is_an_error() {
        assert!(splice("# T\n", "x").is_err());
        assert!(splice(&format!("{END}\n{BEGIN}\n"), "x").is_err());
    }
}
