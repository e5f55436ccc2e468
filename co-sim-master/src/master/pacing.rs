//! Real-time pacing (`cosim run --real-time`): each step's results wait for the wall clock to reach
//! their time, deadline_k = start + (t_k - t0) / factor, counted from the start instant (never
//! accumulated from the previous step, so waits do not drift; a loop that fell behind catches up by
//! not waiting until it is on time again). It sleeps to [`SPIN`] before the deadline (a sleep ends
//! late by tens of microseconds, more on a loaded machine) and spins the rest.

use super::settings::RealTime;
use crate::interrupt;
use std::time::{Duration, Instant};

/// Spun, not slept, before a deadline.
const SPIN: Duration = Duration::from_micros(200);

/// The longest sleep between looks at the interrupt flag (a slow factor makes long waits).
const LOOK_EVERY: Duration = Duration::from_millis(20);

/// At most one "behind" warning this often (on a loaded machine a preempted step is common).
const WARN_EVERY: Duration = Duration::from_secs(1);

pub(super) struct Pacer {
    start: Instant,
    /// Simulated time at `start` (s).
    t0: f64,
    /// Simulated seconds per wall second.
    factor: f64,
    /// One base step in wall time: falling behind by more is warned about.
    step: Duration,
    overruns: u64,
    max_lag: Duration,
    /// When the last "behind" warning was given, and the overruns by more than a step since.
    warned: Option<Instant>,
    unwarned: u64,
}

impl Pacer {
    /// A pacer at `factor` for steps of `h` (s), started at simulated time `t0`.
    pub(super) fn new(t0: f64, h: f64, factor: f64) -> Pacer {
        Pacer {
            start: Instant::now(),
            t0,
            factor,
            step: Duration::try_from_secs_f64(h / factor).unwrap_or(Duration::ZERO),
            overruns: 0,
            max_lag: Duration::ZERO,
            warned: None,
            unwarned: 0,
        }
    }

    /// Restarts the clock: simulated time t0 is now.
    pub(super) fn start(&mut self) {
        self.start = Instant::now();
    }

    /// Waits until the wall clock reaches simulated time `t` (s); past it, counts an overrun.
    /// Returns early when a signal asks the run to end.
    pub(super) fn wait_for(&mut self, t: f64) {
        let Some(deadline) = Duration::try_from_secs_f64((t - self.t0) / self.factor)
            .ok()
            .and_then(|d| self.start.checked_add(d))
        else {
            return;
        };
        let now = Instant::now();
        if now > deadline {
            self.overran(now - deadline, t);
            return;
        }
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            if left <= SPIN {
                std::hint::spin_loop();
            } else if interrupt::received().is_some() {
                return;
            } else {
                std::thread::sleep((left - SPIN).min(LOOK_EVERY));
            }
        }
    }

    fn overran(&mut self, lag: Duration, t: f64) {
        self.overruns += 1;
        self.max_lag = self.max_lag.max(lag);
        if lag <= self.step {
            return;
        }
        self.unwarned += 1;
        if self.warned.is_none_or(|w| w.elapsed() >= WARN_EVERY) {
            log::warn!(
                "real time: {:.1} ms behind the wall clock at t = {t} s, more than a step ({:.3} ms \
                 at factor {}); {} such step(s) since the last warning",
                lag.as_secs_f64() * 1e3,
                self.step.as_secs_f64() * 1e3,
                self.factor,
                self.unwarned
            );
            (self.warned, self.unwarned) = (Some(Instant::now()), 0);
        }
    }

    pub(super) fn summary(&self) -> RealTime {
        RealTime {
            factor: self.factor,
            overruns: self.overruns,
            max_lag_seconds: self.max_lag.as_secs_f64(),
        }
    }
}
