//! The README's "Loop speed (cargo xtask bench)" block: ratios only, rendered from a [`Report`], and
//! put between its markers.

use std::fmt::Write as _;

use super::figures::{Machine, Report};
use super::goals::{step_rtf, times};

pub const BEGIN: &str =
    "<!-- bench:begin: written by `cargo xtask bench` from results/bench.json; do not edit -->";
pub const END: &str = "<!-- bench:end -->";

/// The block between the markers (markers included).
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
    let _ = writeln!(
        s,
        "\nGrowth in m (cosim, Gauss-Seidel, payload position and the m tensions recorded): each \
         FMU's step as real time over its busy time per step (cosim's summary), the loop's real-time \
         factor, and each cost over m = 8's.\n"
    );
    let _ = writeln!(
        s,
        "| m | plant step | controller step | loop | plant cost / m = 8 | controller / m = 8 | loop / m = 8 |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for row in &r.scaling {
        let rtf = |us| times(&step_rtf(us, r.step_s));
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
    for x in &r.excluded_m {
        let _ = writeln!(s, "\nNot built: m = {}: {}.", x.m, x.why);
    }
    let _ = writeln!(s, "{END}");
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
    let start = readme
        .find(BEGIN)
        .ok_or(format!("README.md has no line {BEGIN}"))?;
    let (head, rest) = readme.split_at(start);
    let after = rest
        .find(END)
        .map(|i| i + END.len())
        .ok_or(format!("README.md has no {END} after {BEGIN}"))?;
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
        assert!(
            block.contains("| 12 |") && block.contains("m = 4: ") && block.contains("m = 16: ")
        );
        // Seconds and microseconds stay in results/bench.json.
        assert!(
            !block.contains(" us |") && !block.contains(" s |"),
            "{block}"
        );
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
    fn splice_without_markers_is_an_error() {
        assert!(splice("# T\n", "x").is_err());
        assert!(splice(&format!("{END}\n{BEGIN}\n"), "x").is_err());
    }
}
