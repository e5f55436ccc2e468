//! The external forces of the paper's robustness test (Section 5.2): the system hovers, without
//! operator commands or obstacles, through four sequences separated by quiet intervals in which it
//! can return to its nominal configuration:
//!
//! - D1: a step of 5 N along x of F_W on the payload;
//! - D2: D1 plus a step of 2 N along x on every quadrotor;
//! - D3: sinusoids of amplitude 2 N along x and along y of F_W on the payload;
//! - D4: D3 plus sinusoids of 1 N along x and along y on every quadrotor.
//!
//! Every sinusoid is A sin(w (t - t_start) + phi) with its own w uniform in [0.5, 1.5] rad/s and phi
//! uniform in [-pi, pi] (the paper's distributions), so that the forces on the parts are not
//! coordinated. The paper gives neither the durations nor its random draws: here 5 s of hover, D1
//! and D2 last 10 s, D3 and D4 15 s, with 5 s between (75 s in all), and the draws come from a fixed
//! seed so that the schedule and its input file are the same on every build.
//!
//! The forces act at the centres of mass through the plant inputs [`signals::payload_disturbance`]
//! and [`signals::quad_disturbance`]; [`Schedule::input_csv`] writes them as an input table for the
//! master (`cosim run --input`, fmpy's convention: steps as two rows at the same time).

use std::f64::consts::PI;

use crate::signals;

/// The seed of the paper schedule's frequencies and phases.
pub const SEED: u64 = 2021;
/// Sampling interval of the sinusoids in the input table (s): linear interpolation between samples
/// is then within A (w dt)^2 / 8 = 2.3e-4 N of the sinusoid at A = 2 N, w = 1.5 rad/s.
pub const SAMPLE: f64 = 0.02;
/// Hover before the first sequence and between sequences (s).
const QUIET: f64 = 5.0;

/// How a sequence's forces vary in time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Profile {
    /// Constant over the sequence: the amplitudes along x and y.
    Step,
    /// A sin(w (t - start) + phi) per part and axis, amplitudes along x and y.
    Sinusoid,
}

/// One disturbance sequence: amplitudes (N, along x and y of F_W) on the payload and on every
/// quadrotor, between `start` and `end` (s).
#[derive(Clone, Debug, PartialEq)]
pub struct Sequence {
    pub name: &'static str,
    pub start: f64,
    pub end: f64,
    pub profile: Profile,
    pub payload: [f64; 2],
    pub quad: [f64; 2],
}

/// One sinusoid's draw: w (rad/s) and phi (rad).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Wave {
    omega: f64,
    phase: f64,
}

/// The disturbance forces over a run, for m quadrotors.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    m: usize,
    sequences: Vec<Sequence>,
    /// Per sequence, per part (0 the payload, 1..=m the quadrotors), per axis (x, y).
    waves: Vec<Vec<[Wave; 2]>>,
    stop_time: f64,
}

/// splitmix64: a small, well-mixed generator, enough for a handful of reproducible draws.
struct SplitMix(u64);

impl SplitMix {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

impl Schedule {
    /// The paper's D1-D4 for m quadrotors, sinusoids drawn from `seed`.
    pub fn paper(m: usize, seed: u64) -> Schedule {
        let mut t = QUIET;
        let mut next = |name, length, profile, payload, quad| {
            let s = Sequence {
                name,
                start: t,
                end: t + length,
                profile,
                payload,
                quad,
            };
            t += length + QUIET;
            s
        };
        let sequences = vec![
            next("D1", 10.0, Profile::Step, [5.0, 0.0], [0.0, 0.0]),
            next("D2", 10.0, Profile::Step, [5.0, 0.0], [2.0, 0.0]),
            next("D3", 15.0, Profile::Sinusoid, [2.0, 2.0], [0.0, 0.0]),
            next("D4", 15.0, Profile::Sinusoid, [2.0, 2.0], [1.0, 1.0]),
        ];
        let mut rng = SplitMix(seed);
        let mut wave = || Wave {
            omega: rng.uniform(0.5, 1.5),
            phase: rng.uniform(-PI, PI),
        };
        let waves = sequences
            .iter()
            .map(|_| (0..=m).map(|_| [wave(), wave()]).collect())
            .collect();
        let stop_time = sequences.last().map_or(QUIET, |s| s.end + QUIET);
        Schedule {
            m,
            sequences,
            waves,
            stop_time,
        }
    }

    /// The same draws with only the sequences named in `names` (in the schedule's order), laid
    /// out again from the start: [`QUIET`] of hover, each kept sequence with its own length, the
    /// quiet interval after each. A kept sequence's forces are those of the full schedule shifted in
    /// time, so the D3 of `paper(m, seed).only(&["D3"])` is the D3 of `paper(m, seed)`. Errors
    /// name an unknown sequence, or an empty selection.
    pub fn only(&self, names: &[&str]) -> Result<Schedule, String> {
        if let Some(unknown) = names
            .iter()
            .find(|n| !self.sequences.iter().any(|s| s.name == **n))
        {
            let known: Vec<&str> = self.sequences.iter().map(|s| s.name).collect();
            return Err(format!(
                "no sequence {unknown:?} in the schedule (it has {})",
                known.join(", ")
            ));
        }
        let mut t = QUIET;
        let (mut sequences, mut waves) = (Vec::new(), Vec::new());
        for (s, w) in self.sequences.iter().zip(&self.waves) {
            if names.contains(&s.name) {
                let length = s.end - s.start;
                sequences.push(Sequence {
                    start: t,
                    end: t + length,
                    ..s.clone()
                });
                waves.push(w.clone());
                t += length + QUIET;
            }
        }
        if sequences.is_empty() {
            return Err("no sequence selected".to_string());
        }
        Ok(Schedule {
            m: self.m,
            sequences,
            waves,
            stop_time: t,
        })
    }

    pub fn sequences(&self) -> &[Sequence] {
        &self.sequences
    }

    /// End of the run (s): the last sequence plus a quiet interval.
    pub fn stop_time(&self) -> f64 {
        self.stop_time
    }

    /// Force on `part` (0 the payload, 1..=m quadrotor part) at t (N, F_W).
    pub fn force(&self, part: usize, t: f64) -> [f64; 3] {
        match self
            .sequences
            .iter()
            .position(|s| s.start <= t && t < s.end)
        {
            Some(j) => self.force_in(j, part, t),
            None => [0.0; 3],
        }
    }

    /// Force on `part` at t from sequence j, whether or not t lies inside it.
    fn force_in(&self, j: usize, part: usize, t: f64) -> [f64; 3] {
        let (Some(s), Some(waves)) = (self.sequences.get(j), self.waves.get(j)) else {
            return [0.0; 3];
        };
        let amplitude = if part == 0 { s.payload } else { s.quad };
        let mut f = [0.0; 3];
        for (k, (fk, a)) in f.iter_mut().zip(amplitude).enumerate() {
            *fk = match s.profile {
                Profile::Step => a,
                Profile::Sinusoid => {
                    let w = waves.get(part).and_then(|w| w.get(k));
                    w.map_or(0.0, |w| a * (w.omega * (t - s.start) + w.phase).sin())
                }
            };
        }
        f
    }

    /// The input table of the forces along x and y for the plant component `element` (names
    /// `element.payload.f_ext[1]`, ...): one row per sample of a sinusoid ([`SAMPLE`]), two rows
    /// at each start and end (the values just before and just after).
    pub fn input_csv(&self, element: &str) -> String {
        let mut names = Vec::with_capacity(2 + 2 * self.m);
        for k in 0..2 {
            names.push(signals::payload_disturbance(k));
        }
        for i in 0..self.m {
            for k in 0..2 {
                names.push(signals::quad_disturbance(i, k));
            }
        }
        let mut out = String::from("\"time\"");
        for n in &names {
            out.push_str(&format!(",\"{element}.{n}\""));
        }
        out.push('\n');
        let mut row = |t: f64, forces: &dyn Fn(usize) -> [f64; 3]| {
            out.push_str(&format!("{t}"));
            for part in 0..=self.m {
                let f = forces(part);
                out.push_str(&format!(",{},{}", f[0], f[1]));
            }
            out.push('\n');
        };
        let zero = |_: usize| [0.0; 3];
        row(0.0, &zero);
        for (j, s) in self.sequences.iter().enumerate() {
            let inside = |t: f64| move |part: usize| self.force_in(j, part, t);
            row(s.start, &zero);
            let samples = match s.profile {
                Profile::Step => 1,
                Profile::Sinusoid => ((s.end - s.start) / SAMPLE).round().max(1.0) as usize,
            };
            for n in 0..=samples {
                let t = s.start + (s.end - s.start) * n as f64 / samples as f64;
                row(t, &inside(t));
            }
            row(s.end, &zero);
        }
        row(self.stop_time, &zero);
        out
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_schedule_has_its_four_sequences() {
        let s = Schedule::paper(8, SEED);
        let names: Vec<_> = s.sequences().iter().map(|q| q.name).collect();
        assert_eq!(names, ["D1", "D2", "D3", "D4"]);
        assert_eq!(s.force(0, 2.0), [0.0; 3]);
        assert_eq!(s.force(0, 6.0), [5.0, 0.0, 0.0]);
        assert_eq!(s.force(3, 6.0), [0.0; 3]);
        assert_eq!(s.force(3, 21.0), [2.0, 0.0, 0.0]);
        assert_eq!(s.stop_time(), 75.0);
        // D3 on the payload only, D4 on everything, never above the amplitudes.
        for k in 0..1500 {
            let t = 35.0 + k as f64 * 0.02;
            let (p, q) = (s.force(0, t), s.force(1, t));
            assert!(p[0].abs() <= 2.0 && p[1].abs() <= 2.0 && p[2] == 0.0);
            assert!(if t < 50.0 {
                q == [0.0; 3]
            } else {
                q[0].abs() <= 1.0
            });
        }
    }

    #[test]
    fn the_draws_follow_the_papers_distributions_and_differ_per_part() {
        let s = Schedule::paper(12, SEED);
        let waves: Vec<Wave> = s.waves.iter().flatten().flatten().copied().collect();
        assert_eq!(waves.len(), 4 * 13 * 2);
        assert!(waves
            .iter()
            .all(|w| (0.5..1.5).contains(&w.omega) && (-PI..PI).contains(&w.phase)));
        let mut omegas: Vec<f64> = waves.iter().map(|w| w.omega).collect();
        omegas.sort_by(f64::total_cmp);
        omegas.dedup();
        assert_eq!(omegas.len(), waves.len());
        assert_eq!(Schedule::paper(12, SEED), s);
        assert_ne!(Schedule::paper(12, SEED + 1), s);
    }

    #[test]
    fn a_selection_keeps_its_sequences_draws_shifted_in_time() {
        let full = Schedule::paper(8, SEED);
        let part = full.only(&["D4", "D3"]).unwrap();
        let spans: Vec<_> = part
            .sequences()
            .iter()
            .map(|q| (q.name, q.start, q.end))
            .collect();
        assert_eq!(spans, [("D3", 5.0, 20.0), ("D4", 25.0, 40.0)]);
        assert_eq!(part.stop_time(), 45.0);
        for (q, shift) in [(&full.sequences()[2], 30.0), (&full.sequences()[3], 30.0)] {
            for k in 0..750 {
                let t = q.start + k as f64 * 0.02;
                for part_index in [0, 1, 8] {
                    assert_eq!(
                        part.force(part_index, t - shift),
                        full.force(part_index, t),
                        "{} at {t}",
                        q.name
                    );
                }
            }
        }
        assert_eq!(part.force(0, 22.0), [0.0; 3], "the pause between them");
        assert_ne!(
            Schedule::paper(8, SEED + 1).only(&["D3"]).unwrap(),
            full.only(&["D3"]).unwrap()
        );
        assert!(full.only(&["D5"]).unwrap_err().contains("\"D5\""));
        assert!(full.only(&[]).is_err());
    }

    #[test]
    fn the_input_table_matches_the_schedule_between_its_rows() {
        let m = 6;
        let s = Schedule::paper(m, SEED);
        let csv = s.input_csv("plant");
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(header.len(), 1 + 2 + 2 * m);
        assert_eq!(header[1], "\"plant.payload.f_ext[1]\"");
        assert_eq!(header[4], "\"plant.quad[1].f_ext[2]\"");
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
            .collect();
        assert!(
            rows.windows(2).all(|w| w[0][0] <= w[1][0]),
            "times increase"
        );
        // Away from the edges, every row is the schedule's value.
        for r in &rows {
            let t = r[0];
            let edge = s.sequences().iter().any(|q| t == q.start || t == q.end);
            if !edge {
                assert_eq!(r[1], s.force(0, t)[0], "t = {t}");
                assert_eq!(r[2 + 2 * m], s.force(m, t)[1], "t = {t}");
            }
        }
        // Linear interpolation between the rows stays within 1e-3 N of the sinusoids.
        let d3 = &s.sequences()[2];
        let (t0, t1) = (d3.start + 3.0 * SAMPLE, d3.start + 4.0 * SAMPLE);
        let r0 = rows.iter().find(|r| (r[0] - t0).abs() < 1e-9).unwrap();
        let r1 = rows.iter().find(|r| (r[0] - t1).abs() < 1e-9).unwrap();
        let mid = 0.5 * (r0[1] + r1[1]);
        assert!((mid - s.force(0, 0.5 * (t0 + t1))[0]).abs() < 1e-3);
    }
}
