//! One macro step: which components step (per-FMU multiples), Jacobi or Gauss-Seidel, and the
//! rollback with step halving after fmi2Discard.

use super::run::{Fault, Run, Span};
use super::settings::Algorithm;
use super::slot::{Slot, Values};

use crate::fmi2::{CallError, Status};
use std::time::Instant;

impl Run {
    /// Base step k of n: every component with k % multiple == 0 steps from t_k to t_{min(k+m, n)}.
    pub(super) fn macro_step(&mut self, k: u64, n: u64) -> Result<(), Fault> {
        let mut spans = std::mem::take(&mut self.spans);
        spans.clear();
        for &i in &self.order {
            let Some(slot) = self.slots.get(i) else {
                continue;
            };
            if k.is_multiple_of(slot.multiple) {
                let t = self.time_of(k, n);
                let end = self.time_of(k.saturating_add(slot.multiple).min(n), n);
                spans.push(Span {
                    slot: i,
                    t,
                    h: end - t,
                });
            }
        }
        let result = self.advance(&spans, 0);
        self.spans = spans;
        result?;
        self.publish_slow(k, n)
    }

    /// A component stepping every m base steps shows its outputs when its step ends (after base step
    /// k + m - 1), never earlier: the others see its held outputs in between, as in libcosim.
    fn publish_slow(&mut self, k: u64, n: u64) -> Result<(), Fault> {
        for (i, (slot, out)) in self
            .slots
            .iter_mut()
            .zip(self.outputs.iter_mut())
            .enumerate()
        {
            if slot.multiple > 1 && ((k + 1).is_multiple_of(slot.multiple) || k + 1 == n) {
                out.read(&mut slot.instance)
                    .map_err(|error| Fault::Failed { slot: i, error })?;
            }
        }
        Ok(())
    }

    /// Tries the spans; on fmi2Discard (not terminated) with rollback possible, restores every stepped
    /// FMU and does the spans as two halves, recursively up to `max_retries` levels.
    fn advance(&mut self, spans: &[Span], depth: u32) -> Result<(), Fault> {
        if self.rollback {
            self.save(spans)?;
        }
        match self.attempt(spans) {
            Err(Fault::Discard { slot }) if self.rollback && depth < self.settings.max_retries => {
                self.restore(spans)?;
                self.retries += 1;
                log::info!(
                    "{}: fmi2Discard at t = {}; retrying with half the step",
                    self.slots.get(slot).map_or("?", |s| s.name.as_str()),
                    spans.first().map_or(f64::NAN, |s| s.t)
                );
                let first: Vec<Span> = spans.iter().map(|s| Span { h: s.h / 2.0, ..*s }).collect();
                let second: Vec<Span> = spans
                    .iter()
                    .map(|s| Span {
                        t: s.t + s.h / 2.0,
                        h: s.h / 2.0,
                        ..*s
                    })
                    .collect();
                self.advance(&first, depth + 1)?;
                self.advance(&second, depth + 1)
            }
            other => other,
        }
    }

    fn save(&mut self, spans: &[Span]) -> Result<(), Fault> {
        for s in spans {
            let Some(slot) = self.slots.get_mut(s.slot) else {
                continue;
            };
            let reuse = slot.state.take();
            let state = slot
                .instance
                .get_state(reuse)
                .map_err(|error| Fault::Failed {
                    slot: s.slot,
                    error,
                })?;
            slot.state = Some(state);
        }
        Ok(())
    }

    fn restore(&mut self, spans: &[Span]) -> Result<(), Fault> {
        for s in spans {
            let Some(slot) = self.slots.get_mut(s.slot) else {
                continue;
            };
            if let Some(state) = &slot.state {
                slot.instance
                    .set_state(state)
                    .map_err(|error| Fault::Failed {
                        slot: s.slot,
                        error,
                    })?;
            }
        }
        Ok(())
    }

    fn attempt(&mut self, spans: &[Span]) -> Result<(), Fault> {
        let no_set_prior = !self.rollback;
        match self.settings.algorithm {
            Algorithm::GaussSeidel => {
                for s in spans {
                    self.apply_signals(s.t, s.slot);
                    let Some(slot) = self.slots.get_mut(s.slot) else {
                        continue;
                    };
                    slot.pull(&self.outputs);
                    let Some(out) = self.outputs.get_mut(s.slot) else {
                        continue;
                    };
                    let status = step_slot(slot, out, s.t, s.h, no_set_prior);
                    self.judge(s.slot, status)?;
                }
                Ok(())
            }
            Algorithm::Jacobi => {
                for s in spans {
                    self.apply_signals(s.t, s.slot);
                    if let Some(slot) = self.slots.get_mut(s.slot) {
                        slot.pull(&self.outputs);
                    }
                }
                if self.helper.is_some() && spans.len() > 1 {
                    self.step_parallel(spans, no_set_prior);
                    for s in spans {
                        let status = self.slots.get_mut(s.slot).and_then(|x| x.outcome.take());
                        self.judge(s.slot, status.unwrap_or(Ok(Status::Ok)))?;
                    }
                } else {
                    // Every input was pulled above, so stepping and judging one by one is still Jacobi.
                    for s in spans {
                        let (Some(slot), Some(out)) =
                            (self.slots.get_mut(s.slot), self.outputs.get_mut(s.slot))
                        else {
                            continue;
                        };
                        let status = step_slot(slot, out, s.t, s.h, no_set_prior);
                        self.judge(s.slot, status)?;
                    }
                }
                Ok(())
            }
        }
    }

    /// Steps the spans' components in two halves at once, the later half on the helper thread
    /// (nothing spawned or allocated per step; this thread steps it too if the helper has not
    /// started it by the time the first half is done); each slot keeps its status in `outcome`.
    fn step_parallel(&mut self, spans: &[Span], no_set_prior: bool) {
        for s in spans {
            if let Some(slot) = self.slots.get_mut(s.slot) {
                slot.pending = Some((s.t, s.h));
            }
        }
        let Some(helper) = &mut self.helper else {
            return;
        };
        // The first slot past half of the stepping ones starts the helper's half.
        let mut seen = 0;
        let mid = self
            .slots
            .iter()
            .position(|slot| {
                seen += usize::from(slot.pending.is_some());
                2 * seen > spans.len()
            })
            .unwrap_or(self.slots.len());
        let (mine, theirs) = self.slots.split_at_mut(mid);
        let (my_outputs, their_outputs) = self.outputs.split_at_mut(mid);
        let helped = helper.join(
            &mut || step_pending(theirs, their_outputs, no_set_prior),
            || step_pending(mine, my_outputs, no_set_prior),
        );
        self.parallel_steps += u64::from(helped);
    }

    /// Turns a component's step status into a fault: Discard asks fmi2Terminated.
    fn judge(&mut self, slot: usize, status: Result<Status, CallError>) -> Result<(), Fault> {
        match status {
            Ok(Status::Discard) => {
                let Some(s) = self.slots.get_mut(slot) else {
                    return Err(Fault::Discard { slot });
                };
                let terminated = s.instance.terminated();
                log::debug!(
                    "{}: fmi2Discard; fmi2GetBooleanStatus(fmi2Terminated) = {terminated:?}",
                    s.name
                );
                match terminated {
                    Ok(true) => {
                        let time = s.instance.last_successful_time().unwrap_or(f64::NAN);
                        Err(Fault::Terminated { slot, time })
                    }
                    _ => Err(Fault::Discard { slot }),
                }
            }
            Ok(_) => Ok(()),
            Err(error) => Err(Fault::Failed { slot, error }),
        }
    }
}

/// Steps every slot that has a step pending.
fn step_pending(slots: &mut [Slot], outputs: &mut [Values], no_set_prior: bool) {
    for (slot, out) in slots.iter_mut().zip(outputs) {
        if let Some((t, h)) = slot.pending.take() {
            slot.outcome = Some(step_slot(slot, out, t, h, no_set_prior));
        }
    }
}

/// Set inputs, fmi2DoStep, get outputs (only after a successful step), timing the FMU's share.
fn step_slot(
    slot: &mut Slot,
    out: &mut Values,
    t: f64,
    h: f64,
    no_set_prior: bool,
) -> Result<Status, CallError> {
    let started = Instant::now();
    let result = (|| {
        slot.inputs.write(&mut slot.instance)?;
        let status = slot.instance.do_step(t, h, no_set_prior)?;
        if slot.multiple == 1 && matches!(status, Status::Ok | Status::Warning) {
            out.read(&mut slot.instance)?;
        }
        Ok(status)
    })();
    slot.busy += started.elapsed();
    slot.steps += 1;
    result
}
