//! What the rounds say: every figure of results/bench.json (its schema is these types), computed from
//! the samples, and issue 11's goals checked against them.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::contenders::{self as c, Contender, Sample};
use super::stats::Spread;

/// results/bench.json.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// Bumped when a field changes meaning.
    pub schema: u32,
    /// The system every run of the m = 8 table simulates, relative to the workspace root.
    pub system: String,
    /// Simulated time of each run (s).
    pub stop_time_s: f64,
    /// Communication step h (s).
    pub step_s: f64,
    pub rounds: usize,
    /// The machine the rounds ran on, and how busy it was.
    pub machine: Machine,
    /// Every contender, in the order of the table.
    pub runs: Vec<Run>,
    /// The id of cosim's fastest configuration among those recording the same signals as libcosim.
    pub best_cosim: String,
    /// The growth table.
    pub growth: Growth,
    /// Issue 11's goals at m = 8 (the growth table's is [`Growth::goal`]).
    pub goals: Vec<Goal>,
}

/// 2: the growth table's figures moved into [`Growth`].
pub const SCHEMA: u32 = 2;

/// Issue 11's growth in m: the costs by m, the m not built, and the goal on them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Growth {
    /// The FMUs' step costs and the loop's, by m.
    pub scaling: Vec<Scaling>,
    /// The m of issue 11's table that were not built, and why.
    pub excluded_m: Vec<Excluded>,
    pub goal: Goal,
}

/// results/bench-scaling.json (`cargo xtask bench --only scaling`): the growth table alone.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GrowthReport {
    pub schema: u32,
    pub stop_time_s: f64,
    pub step_s: f64,
    pub rounds: usize,
    pub machine: Machine,
    pub growth: Growth,
}

impl Growth {
    /// The rows of the scaling contenders among `contenders` (and m = 8's [`c::SIGNALS`]).
    pub fn new(
        contenders: &[Contender],
        samples: &BTreeMap<String, Vec<Sample>>,
    ) -> Result<Growth, String> {
        let scaling = scaling(contenders, samples)?;
        let goal = super::goals::growth(&scaling);
        Ok(Growth {
            scaling,
            excluded_m: super::scaling::EXCLUDED
                .iter()
                .map(|(m, why)| Excluded {
                    m: *m,
                    why: why.to_string(),
                })
                .collect(),
            goal,
        })
    }
}

/// How many cores the bench had and how loaded they were (other work shares the machine).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Machine {
    pub cores: usize,
    /// The 1-minute load average (/proc/loadavg) before the first round and after the last.
    pub load_before: Option<f64>,
    pub load_after: Option<f64>,
}

/// One contender over the rounds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Run {
    pub id: String,
    pub label: String,
    pub m: usize,
    /// The master's wall time of each round (s), from initialization to the last step.
    pub wall_s: Vec<f64>,
    /// Simulated time over wall time.
    pub real_time_factor: Spread,
    /// libcosim's wall time over this run's, round by round (> 1: this run is faster).
    pub vs_libcosim: Option<Spread>,
    /// The fmpy master's (getReal/setReal) wall time over this run's, round by round.
    pub vs_fmpy: Option<Spread>,
    /// Busy time per step (us) of each FMU, where the master reports it.
    pub fmu_step_us: BTreeMap<String, Spread>,
}

/// The costs at one m (cosim, Gauss-Seidel, payload position and m tensions recorded).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Scaling {
    pub m: usize,
    /// Busy time per step (us) of the plant FMU and of the controller FMU, and the loop's wall time
    /// per step (us).
    pub plant_step_us: Spread,
    pub controller_step_us: Spread,
    pub loop_step_us: Spread,
    /// The same over m = 8's, round by round.
    pub plant_vs_m8: Spread,
    pub controller_vs_m8: Spread,
    pub loop_vs_m8: Spread,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Excluded {
    pub m: usize,
    pub why: String,
}

/// One goal of issue 11 and what was measured for it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Goal {
    pub goal: String,
    /// The measured figure as the README prints it.
    pub measured: String,
    /// `None`: not measurable here.
    pub met: Option<bool>,
}

/// The FMU names of the closed loop's SSD (its components).
const PLANT: &str = crate::closed_loop::PLANT;
const CONTROLLER: &str = crate::closed_loop::CONTROLLER;

impl Report {
    /// Every figure from the samples: `samples[id][round]` for every contender of `contenders`.
    pub fn new(
        system: &str,
        contenders: &[Contender],
        samples: &BTreeMap<String, Vec<Sample>>,
        rounds: usize,
        machine: Machine,
    ) -> Result<Report, String> {
        let of = |id: &str| samples.get(id).ok_or(format!("no samples of {id}"));
        let walls = |id: &str| -> Result<Vec<f64>, String> {
            Ok(of(id)?.iter().map(|x| x.wall_s).collect())
        };
        let libcosim = walls(c::LIBCOSIM)?;
        let fmpy = walls(c::FMPY)?;
        let stop = c::STOP_TIME;
        let mut runs = Vec::new();
        for k in contenders {
            let wall = walls(&k.id)?;
            let own = of(&k.id)?;
            let fmu_step_us = [PLANT, CONTROLLER]
                .iter()
                .filter_map(|n| Some((n.to_string(), Spread::of(&fmu_steps(own, n)?)?)))
                .collect();
            runs.push(Run {
                id: k.id.clone(),
                label: k.label.clone(),
                m: k.m,
                real_time_factor: Spread::of_each(&wall, |w| stop / w)
                    .ok_or(format!("{}: no wall times", k.id))?,
                vs_libcosim: Spread::of_ratios(&libcosim, &wall),
                vs_fmpy: Spread::of_ratios(&fmpy, &wall),
                wall_s: wall,
                fmu_step_us,
            });
        }
        let best_cosim = c::BEST_CANDIDATES
            .iter()
            .filter_map(|id| runs.iter().find(|r| r.id == *id))
            .max_by(|a, b| {
                a.real_time_factor
                    .median
                    .total_cmp(&b.real_time_factor.median)
            })
            .map(|r| r.id.clone())
            .ok_or("no candidate for cosim's best configuration")?;
        let growth = Growth::new(contenders, samples)?;
        let mut report = Report {
            schema: SCHEMA,
            system: system.to_string(),
            stop_time_s: stop,
            step_s: crate::closed_loop::STEP,
            rounds,
            machine,
            runs,
            best_cosim,
            growth,
            goals: Vec::new(),
        };
        report.goals = super::goals::check(&report);
        Ok(report)
    }

    pub fn run(&self, id: &str) -> Option<&Run> {
        self.runs.iter().find(|r| r.id == id)
    }
}

/// The busy time per step (us) of FMU `name` in each round; `None` where a round lacks it.
fn fmu_steps(samples: &[Sample], name: &str) -> Option<Vec<f64>> {
    samples
        .iter()
        .map(|s| s.fmu_step_us.iter().find(|(n, _)| n == name).map(|x| x.1))
        .collect()
}

/// One row per m of the scaling contenders (those named `cosim-m<m>`, and m = 8's
/// [`c::SIGNALS`], which records the same signals).
fn scaling(
    contenders: &[Contender],
    samples: &BTreeMap<String, Vec<Sample>>,
) -> Result<Vec<Scaling>, String> {
    let costs = |id: &str| -> Result<[Vec<f64>; 3], String> {
        let s = samples.get(id).ok_or(format!("no samples of {id}"))?;
        let fmu = |n| fmu_steps(s, n).ok_or(format!("{id}: no busy time of the {n}"));
        let steps = c::STOP_TIME / crate::closed_loop::STEP;
        let lp = s.iter().map(|x| 1e6 * x.wall_s / steps).collect();
        Ok([fmu(PLANT)?, fmu(CONTROLLER)?, lp])
    };
    let base = costs(c::SIGNALS)?;
    let mut rows = Vec::new();
    for k in contenders {
        let id = if k.m == 8 && k.id == c::SIGNALS {
            c::SIGNALS
        } else if k.id == format!("cosim-m{}", k.m) {
            &k.id
        } else {
            continue;
        };
        let [p, ctl, lp] = costs(id)?;
        let spread = |x: &[f64]| Spread::of(x).ok_or(format!("m = {}: no figure", k.m));
        let ratio = |x: &[f64], b: &[f64]| {
            Spread::of_ratios(x, b).ok_or(format!("m = {}: rounds differ", k.m))
        };
        rows.push(Scaling {
            m: k.m,
            plant_step_us: spread(&p)?,
            controller_step_us: spread(&ctl)?,
            loop_step_us: spread(&lp)?,
            plant_vs_m8: ratio(&p, &base[0])?,
            controller_vs_m8: ratio(&ctl, &base[1])?,
            loop_vs_m8: ratio(&lp, &base[2])?,
        });
    }
    rows.sort_by_key(|r| r.m);
    Ok(rows)
}

/// A report from made-up samples: 3 rounds, every m = 8 contender, m = 12; cosim's defaults take
/// 0.5 s, libcosim 0.75 s, the fmpy master 1 s, Jacobi `--parallel` the least.
#[cfg(test)]
#[allow(clippy::unwrap_used)]
pub fn example() -> Report {
    let ssd = std::path::Path::new("dist/ClosedLoop/ClosedLoop.ssd");
    let mut contenders = c::at_m8(ssd);
    contenders.push(c::at_m(12, ssd));
    let wall = |id: &str| match id {
        c::DEFAULTS => 0.5,
        c::LIBCOSIM => 0.75,
        c::FMPY => 1.0,
        c::JACOBI_PARALLEL => 0.1,
        "cosim-m12" => 0.3,
        _ => 0.2,
    };
    let mut samples = BTreeMap::new();
    for k in &contenders {
        let rounds = (0..3)
            .map(|r| Sample {
                wall_s: wall(&k.id),
                fmu_step_us: vec![
                    (
                        PLANT.to_string(),
                        if k.m == 12 { 30.0 } else { 20.0 } + r as f64,
                    ),
                    (CONTROLLER.to_string(), 10.0),
                ],
                final_values: BTreeMap::new(),
            })
            .collect();
        samples.insert(k.id.clone(), rounds);
    }
    let machine = Machine {
        cores: 2,
        load_before: Some(1.5),
        load_after: None,
    };
    Report::new(
        &ssd.display().to_string(),
        &contenders,
        &samples,
        3,
        machine,
    )
    .unwrap()
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn figures_of_the_example() {
        let r = example();
        let defaults = r.run(c::DEFAULTS).unwrap();
        assert_eq!(defaults.real_time_factor.median, 20.0);
        assert_eq!(defaults.vs_libcosim.unwrap().median, 1.5);
        assert_eq!(defaults.vs_fmpy.unwrap().median, 2.0);
        assert_eq!(defaults.fmu_step_us[PLANT].median, 21.0);
        assert_eq!(defaults.fmu_step_us[PLANT].min, 20.0);
        assert_eq!(r.best_cosim, c::JACOBI_PARALLEL);
        let ms: Vec<usize> = r.growth.scaling.iter().map(|s| s.m).collect();
        assert_eq!(ms, [8, 12]);
        let m12 = &r.growth.scaling[1];
        assert_eq!(m12.plant_vs_m8.median, 31.0 / 21.0);
        assert_eq!(m12.loop_vs_m8.median, 1.5);
        assert_eq!(m12.loop_step_us.median, 60.0);
        assert_eq!(r.growth.scaling[0].plant_vs_m8.median, 1.0);
    }

    #[test]
    fn the_goals_follow_the_medians() {
        let r = example();
        let met = |start: &str| {
            r.goals
                .iter()
                .find(|g| g.goal.starts_with(start))
                .unwrap()
                .met
        };
        assert_eq!(met("cosim's defaults"), Some(false)); // 20x < 100x
        assert_eq!(met("11 signals recorded: >= 3x libcosim"), Some(true)); // 0.75 / 0.2
        assert_eq!(met("cosim's best configuration"), Some(false)); // 100x < 150x
        assert_eq!(met("plant step"), Some(false)); // 21 us
        assert_eq!(r.growth.goal.met, None); // m = 12 only: not the goal's m = 16
        assert!(r.growth.goal.measured.contains("m = 16 not measured"));
    }

    #[test]
    fn the_json_round_trips_and_names_its_fields() {
        let r = example();
        let json = serde_json::to_string_pretty(&r).unwrap();
        let back: Report = serde_json::from_str(&json).unwrap();
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        // serde_json's float parsing may differ in the last bit: equal up to that.
        assert!(close(
            &serde_json::to_value(&back).unwrap(),
            &serde_json::to_value(&r).unwrap()
        ));
        assert_eq!(v["schema"], SCHEMA);
        assert_eq!(v["runs"][0]["id"], c::DEFAULTS);
        assert_eq!(v["runs"][0]["real_time_factor"]["median"], 20.0);
        assert_eq!(v["runs"][0]["wall_s"].as_array().unwrap().len(), 3);
        assert_eq!(v["growth"]["scaling"][1]["m"], 12);
        assert!(v["growth"]["excluded_m"][0]["why"]
            .as_str()
            .unwrap()
            .contains("rank"));
    }

    fn close(a: &serde_json::Value, b: &serde_json::Value) -> bool {
        use serde_json::Value::{Array, Number, Object};
        match (a, b) {
            (Number(x), Number(y)) => {
                let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                (x - y).abs() <= 1e-12 * x.abs().max(y.abs())
            }
            (Array(x), Array(y)) => x.len() == y.len() && x.iter().zip(y).all(|(p, q)| close(p, q)),
            (Object(x), Object(y)) => {
                x.len() == y.len() && x.iter().all(|(k, p)| y.get(k).is_some_and(|q| close(p, q)))
            }
            _ => a == b,
        }
    }

    #[test]
    fn a_contender_without_samples_is_an_error() {
        let ssd = std::path::Path::new("x.ssd");
        let machine = Machine::default();
        let err = Report::new("x", &c::at_m8(ssd), &BTreeMap::new(), 3, machine).unwrap_err();
        assert!(err.contains("no samples"), "{err}");
    }
}
