//! The run: initialization (FMI 2.0 Section 4.2.4 calling sequence) and the fixed-step loop on the
//! integer time base t_k = t0 + k h (the last step ends exactly at the stop time).

use super::helper::Helper;
use super::pacing::Pacer;
use super::settings::{Algorithm, End, FmuSummary, Settings, Summary};
use super::slot::{Place, Slot, Values};
use super::table::Table;
use crate::fmi2::{CallError, Status};
use crate::input::InputTable;
use crate::output::{CsvWriter, Row, Value};
use crate::wiring::StartSetting;
use model_description::BaseType;
use std::ops::ControlFlow;
use std::time::Instant;

/// A column of the input file driving an input of a component.
#[derive(Clone, Copy, Debug)]
pub struct InputSignal {
    pub slot: usize,
    pub place: Place,
    pub column: usize,
    /// Zero-order hold (Integer/Boolean) instead of linear interpolation.
    pub hold: bool,
}

/// Recorded columns and the CSV they go to.
pub struct Recorder {
    /// The recorded columns' types, in column order.
    kinds: Vec<BaseType>,
    /// The columns as copies: consecutive Real columns of one component merged.
    copies: Vec<ColumnCopy>,
    pub headers: Vec<String>,
    writer: Option<CsvWriter>,
    pub rows: u64,
    /// The last row, when recording in memory (no CSV).
    pub last: Row,
    /// Every row, when asked for ([`Run::keep_rows`]).
    pub table: Option<Table>,
}

impl Recorder {
    pub fn new(
        columns: Vec<(usize, Place)>,
        headers: Vec<String>,
        writer: Option<CsvWriter>,
    ) -> Recorder {
        Recorder {
            last: Row::with_capacity(columns.len()),
            kinds: columns.iter().map(|(_, p)| p.base).collect(),
            copies: copies(&columns),
            headers,
            writer,
            rows: 0,
            table: None,
        }
    }

    /// The recorded columns' types, in column order.
    pub fn kinds(&self) -> &[BaseType] {
        &self.kinds
    }

    /// Writes the buffered rows to the file.
    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.writer {
            Some(w) => w.flush(),
            None => Ok(()),
        }
    }

    /// The recorded outputs, copied straight into the writer's row buffer.
    fn record(&mut self, time: f64, outputs: &[Values]) -> std::io::Result<()> {
        let copies = &self.copies;
        let fill = |row: &mut Row| {
            row.clear();
            for copy in copies {
                match *copy {
                    ColumnCopy::Reals { slot, start, len } => {
                        let reals = outputs
                            .get(slot)
                            .and_then(|o| o.real.values.get(start..start + len));
                        match reals {
                            Some(x) => row.push_numbers(x),
                            None => (0..len).for_each(|_| row.push_number(f64::NAN)),
                        }
                    }
                    ColumnCopy::One(slot, place) => {
                        let values = outputs.get(slot);
                        if place.base == BaseType::String {
                            row.push_text(values.and_then(|o| o.text(place)).unwrap_or_default());
                        } else {
                            row.push_number(values.map_or(f64::NAN, |o| o.number(place)));
                        }
                    }
                }
            }
        };
        match &mut self.writer {
            Some(w) => w.row(time, fill)?,
            None => {
                fill(&mut self.last);
                if let Some(table) = &mut self.table {
                    table.push(time, &self.last);
                }
            }
        }
        self.rows += 1;
        Ok(())
    }
}

/// How the recorder copies columns into a row: the recording of every output is a few long
/// stretches of each component's Real buffer, copied as slices rather than value by value (a
/// row of the closed loop's 495 columns cost 17 000 instructions of the stepping thread).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ColumnCopy {
    /// `len` consecutive Reals of component `slot` from index `start`.
    Reals {
        slot: usize,
        start: usize,
        len: usize,
    },
    /// Any other column.
    One(usize, Place),
}

/// `columns` as copies, in column order.
fn copies(columns: &[(usize, Place)]) -> Vec<ColumnCopy> {
    let mut out: Vec<ColumnCopy> = Vec::new();
    for &(slot, place) in columns {
        if place.base != BaseType::Real {
            out.push(ColumnCopy::One(slot, place));
            continue;
        }
        match out.last_mut() {
            Some(ColumnCopy::Reals {
                slot: s,
                start,
                len,
            }) if *s == slot && *start + *len == place.index => {
                *len += 1;
            }
            _ => out.push(ColumnCopy::Reals {
                slot,
                start: place.index,
                len: 1,
            }),
        }
    }
    out
}

/// A step of one component: from `t` for `h`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Span {
    pub slot: usize,
    pub t: f64,
    pub h: f64,
}

/// Why a step attempt did not complete.
pub(super) enum Fault {
    Discard { slot: usize },
    Terminated { slot: usize, time: f64 },
    Failed { slot: usize, error: CallError },
}

pub struct Run {
    pub(super) slots: Vec<Slot>,
    pub(super) outputs: Vec<Values>,
    pub(super) order: Vec<usize>,
    pub(super) settings: Settings,
    pub recorder: Recorder,
    signals: Vec<InputSignal>,
    table: Option<InputTable>,
    pub(super) rollback: bool,
    pub(super) retries: u64,
    pub(super) parallel_steps: u64,
    pub(super) spans: Vec<Span>,
    /// The second stepping thread of Jacobi `--parallel`.
    pub(super) helper: Option<Helper>,
    /// The wall clock the loop keeps to (`Settings::real_time`).
    pacer: Option<Pacer>,
}

impl Run {
    #[allow(clippy::too_many_arguments)]
    pub(super) fn new(
        slots: Vec<Slot>,
        outputs: Vec<Values>,
        order: Vec<usize>,
        settings: Settings,
        recorder: Recorder,
        signals: Vec<InputSignal>,
        rollback: bool,
        table: Option<InputTable>,
    ) -> Run {
        let spans = Vec::with_capacity(slots.len());
        let parallel =
            settings.parallel && settings.algorithm == Algorithm::Jacobi && slots.len() > 1;
        let helper = if parallel {
            Helper::start()
                .map_err(|e| log::warn!("--parallel: no helper thread ({e}); stepping in turn"))
                .ok()
        } else {
            None
        };
        let pacer = settings
            .real_time
            .map(|f| Pacer::new(settings.start_time, settings.step_size, f));
        Run {
            pacer,
            slots,
            outputs,
            order,
            settings,
            recorder,
            signals,
            table,
            rollback,
            retries: 0,
            parallel_steps: 0,
            spans,
            helper,
        }
    }

    /// Number of base steps: the last one may be shorter so the run ends exactly at the stop time.
    pub fn step_count(&self) -> u64 {
        let s = &self.settings;
        let n = ((s.stop_time - s.start_time) / s.step_size - 1e-9).ceil();
        if n.is_finite() && n > 0.0 {
            n as u64
        } else {
            0
        }
    }

    /// t_k = t0 + k h, and exactly the stop time for k = n.
    pub(super) fn time_of(&self, k: u64, n: u64) -> f64 {
        if k >= n {
            self.settings.stop_time
        } else {
            self.settings.start_time + k as f64 * self.settings.step_size
        }
    }

    /// Writes the input-file values at time `t` into the input buffers.
    pub(super) fn apply_signals(&mut self, t: f64, slot: usize) {
        let Some(table) = &self.table else { return };
        for s in self.signals.iter().filter(|s| s.slot == slot) {
            let (Some(x), Some(target)) =
                (table.value(s.column, t, s.hold), self.slots.get_mut(s.slot))
            else {
                continue;
            };
            let v = match s.place.base {
                BaseType::Real => Value::Real(x),
                BaseType::Boolean => Value::Boolean(x != 0.0),
                _ => Value::Integer(x.round() as i32),
            };
            target.inputs.put(s.place, &v);
        }
    }

    /// Instantiated -> setup -> start values -> Initialization Mode (inputs, fixed point over the
    /// connections) -> exit; then the outputs at t0 are read and recorded. Start values come after
    /// fmi2SetupExperiment, as fmpy and libcosim set them: FMUs that (re)initialize their parameters
    /// in fmi2SetupExperiment would lose values set before it.
    pub fn initialize(&mut self, starts: &[StartSetting]) -> Result<(), (usize, CallError)> {
        let (tol, t0, stop) = (
            self.settings.tolerance,
            self.settings.start_time,
            self.settings.stop_time,
        );
        for (i, slot) in self.slots.iter_mut().enumerate() {
            slot.instance
                .setup_experiment(tol, t0, Some(stop))
                .map_err(|e| (i, e))?;
        }
        for s in starts {
            let Some(slot) = self.slots.get_mut(s.target.slot) else {
                continue;
            };
            set_one(&mut slot.instance, s.target.base, s.target.vr, &s.value)
                .map_err(|e| (s.target.slot, e))?;
        }
        for (i, slot) in self.slots.iter_mut().enumerate() {
            slot.instance
                .enter_initialization_mode()
                .map_err(|e| (i, e))?;
        }
        for i in 0..self.slots.len() {
            self.apply_signals(t0, i);
        }
        self.fixed_point()?;
        for (i, slot) in self.slots.iter_mut().enumerate() {
            slot.instance
                .exit_initialization_mode()
                .map_err(|e| (i, e))?;
        }
        self.read_all()
    }

    /// Repeats outputs -> connected inputs until no input changes (or the pass bound is reached), so that
    /// the initial outputs are consistent with the initial inputs.
    fn fixed_point(&mut self) -> Result<(), (usize, CallError)> {
        let any_links = self.slots.iter().any(|s| !s.links.is_empty());
        for (i, s) in self.slots.iter_mut().enumerate() {
            s.inputs.write(&mut s.instance).map_err(|e| (i, e))?;
        }
        if !any_links {
            return Ok(());
        }
        for pass in 0..self.settings.init_iterations {
            self.read_all()?;
            let mut changed = false;
            for (i, s) in self.slots.iter_mut().enumerate() {
                let before = (
                    s.inputs.real.values.clone(),
                    s.inputs.integer.values.clone(),
                    s.inputs.boolean.values.clone(),
                    s.inputs.string.values.clone(),
                );
                s.pull(&self.outputs);
                let after = (
                    &s.inputs.real.values,
                    &s.inputs.integer.values,
                    &s.inputs.boolean.values,
                    &s.inputs.string.values,
                );
                if (&before.0, &before.1, &before.2, &before.3) != after {
                    changed = true;
                    s.inputs.write(&mut s.instance).map_err(|e| (i, e))?;
                }
            }
            if !changed {
                log::debug!(
                    "initialization fixed point reached after {} pass(es)",
                    pass + 1
                );
                return Ok(());
            }
        }
        log::warn!(
            "initialization: connections not consistent after {} passes",
            self.settings.init_iterations
        );
        Ok(())
    }

    pub(super) fn read_all(&mut self) -> Result<(), (usize, CallError)> {
        for (i, (s, o)) in self
            .slots
            .iter_mut()
            .zip(self.outputs.iter_mut())
            .enumerate()
        {
            o.read(&mut s.instance).map_err(|e| (i, e))?;
        }
        Ok(())
    }

    fn record(&mut self, t: f64) -> Result<(), End> {
        self.recorder
            .record(t, &self.outputs)
            .map_err(|e| End::OutputError {
                message: e.to_string(),
                time: t,
            })
    }

    /// Keeps every recorded row in [`Recorder::table`] (when the run writes no CSV), with room
    /// reserved for the rows the run will record, up to [`Table::RESERVED`] values (a long run grows
    /// the table as it goes rather than asking for all of its memory before the first step).
    pub fn keep_rows(&mut self) {
        let rows = self.step_count() / self.settings.output_every.max(1) + 2;
        let columns = self.recorder.kinds.len();
        let cap = Table::RESERVED / columns.max(1);
        let rows = usize::try_from(rows).unwrap_or(usize::MAX).min(cap);
        self.recorder.table = Some(Table::with_capacity(columns, rows));
    }

    /// Initializes (with `starts`), runs to the stop time and ends the instances; `progress` sees each
    /// recorded time.
    pub fn execute(&mut self, starts: &[StartSetting], progress: &mut dyn FnMut(f64)) -> Summary {
        self.execute_until(starts, &mut |t| {
            progress(t);
            ControlFlow::Continue(())
        })
    }

    /// [`Run::execute`] whose `progress` may stop the run after a recorded row by returning
    /// `Break(reason)`: the run then ends as [`End::Cancelled`], its instances terminated.
    pub fn execute_until(
        &mut self,
        starts: &[StartSetting],
        progress: &mut dyn FnMut(f64) -> ControlFlow<String>,
    ) -> Summary {
        let wall = Instant::now();
        let t0 = self.settings.start_time;
        let (mut end, steps, final_time) = match self.initialize(starts) {
            Err((slot, error)) => (self.failure(slot, error, t0), 0, t0),
            Ok(()) => match self.record(t0) {
                Err(end) => (end, 0, t0),
                Ok(()) => self.loop_steps(progress),
            },
        };
        self.finish(&end);
        // The rows still buffered reach the file whatever the end; a write error there is the run's
        // end only if nothing else ended it.
        if let Err(e) = self.recorder.flush() {
            if matches!(end, End::Completed | End::TerminatedByModel { .. }) {
                end = End::OutputError {
                    message: e.to_string(),
                    time: final_time,
                };
            }
        }
        let wall_seconds = wall.elapsed().as_secs_f64();
        let simulated = final_time - t0;
        Summary {
            settings: self.settings.clone(),
            end,
            steps,
            retries: self.retries,
            parallel_steps: self.parallel_steps,
            rows: self.recorder.rows,
            final_time,
            wall_seconds,
            real_time_factor: if wall_seconds > 0.0 {
                simulated / wall_seconds
            } else {
                f64::INFINITY
            },
            fmus: self
                .slots
                .iter()
                .map(|s| FmuSummary {
                    name: s.name.clone(),
                    busy_seconds: s.busy.as_secs_f64(),
                    steps: s.steps,
                })
                .collect(),
            algebraic_loops: Vec::new(),
            real_time: self.pacer.as_ref().map(Pacer::summary),
        }
    }

    /// The stepping loop: (end, base steps done, final time).
    fn loop_steps(
        &mut self,
        progress: &mut dyn FnMut(f64) -> ControlFlow<String>,
    ) -> (End, u64, f64) {
        let n = self.step_count();
        let every = self.settings.output_every.max(1);
        // Result time strictly increases: an end at a time already recorded adds no row.
        let mut last_row = self.settings.start_time;
        if let Some(p) = &mut self.pacer {
            p.start();
        }
        for k in 0..n {
            let t = self.time_of(k, n);
            if let Some(signal) = crate::interrupt::received() {
                let end = End::Interrupted {
                    signal: crate::interrupt::name(signal),
                    time: t,
                };
                return (self.last_row(t, last_row).err().unwrap_or(end), k, t);
            }
            match self.macro_step(k, n) {
                Ok(()) => {}
                Err(Fault::Terminated { slot, time }) => {
                    let _ = self.read_all();
                    let end = End::TerminatedByModel {
                        instance: self.slot_name(slot),
                        time,
                    };
                    return (self.last_row(time, last_row).err().unwrap_or(end), k, time);
                }
                Err(Fault::Discard { slot }) => {
                    let end = End::Discarded {
                        instance: self.slot_name(slot),
                        time: t,
                        reason: self.discard_reason(),
                    };
                    return (end, k, t);
                }
                Err(Fault::Failed { slot, error }) => return (self.failure(slot, error, t), k, t),
            }
            let t_next = self.time_of(k + 1, n);
            if let Some(p) = &mut self.pacer {
                p.wait_for(t_next);
            }
            if (k + 1).is_multiple_of(every) || k + 1 == n {
                if let Err(end) = self.record(t_next) {
                    return (end, k + 1, t_next);
                }
                last_row = t_next;
                if let ControlFlow::Break(reason) = progress(t_next) {
                    let end = End::Cancelled {
                        time: t_next,
                        reason,
                    };
                    return (end, k + 1, t_next);
                }
            }
        }
        (End::Completed, n, self.time_of(n, n))
    }

    /// Why a discarded step ended the run.
    fn discard_reason(&self) -> String {
        if self.rollback {
            format!(
                "fmi2Discard persists after {} step halvings",
                self.settings.max_retries
            )
        } else if self.settings.max_retries == 0 {
            "fmi2Discard; rollback is off (--max-retries N turns it on)".to_owned()
        } else {
            "fmi2Discard, and not every FMU can get and set its state to retry".to_owned()
        }
    }

    /// The row of an early end at `time`, unless that time is recorded already (`last_row`): result
    /// time strictly increases.
    fn last_row(&mut self, time: f64, last_row: f64) -> Result<(), End> {
        if time > last_row {
            self.record(time)
        } else {
            Ok(())
        }
    }

    fn slot_name(&self, slot: usize) -> String {
        self.slots
            .get(slot)
            .map(|s| s.name.clone())
            .unwrap_or_default()
    }

    fn failure(&self, slot: usize, error: CallError, time: f64) -> End {
        let (function, status, reason) = match error {
            CallError::Failed {
                function,
                status,
                reason,
                ..
            } => (
                function.to_string(),
                status.to_string(),
                reason.map(String::into_boxed_str),
            ),
            CallError::Missing { function, .. } => (function.to_string(), "missing".into(), None),
            CallError::Usage {
                function, message, ..
            } => (function.to_string(), message, None),
        };
        let log = self
            .slots
            .get(slot)
            .map(|s| s.instance.log())
            .unwrap_or_default();
        End::Failed {
            instance: self.slot_name(slot),
            function,
            status,
            reason,
            time,
            log,
        }
    }

    /// fmi2Terminate for every instance that may still take it, saved states freed; the instances are
    /// freed when the run is dropped. After fmi2Error the failed instance may only be reset or freed, and
    /// after fmi2Fatal no instance may be called at all (FMI 2.0, Section 2.1.3).
    fn finish(&mut self, end: &End) {
        let (failed, fatal) = match end {
            End::Failed {
                instance, status, ..
            } => (Some(instance.clone()), status == Status::Fatal.as_str()),
            _ => (None, false),
        };
        if fatal {
            return;
        }
        for s in &mut self.slots {
            if failed.as_deref() == Some(s.name.as_str()) {
                continue;
            }
            if let Some(state) = s.state.take() {
                let _ = s.instance.free_state(state);
            }
            match s.instance.terminate() {
                Ok(status) => log::debug!("{}: fmi2Terminate returned {status}", s.name),
                Err(e) => log::debug!("{e}"),
            }
        }
    }
}

/// Sets one start value.
fn set_one(
    instance: &mut crate::fmi2::Instance,
    base: BaseType,
    vr: u32,
    value: &Value,
) -> Result<Status, CallError> {
    match (base, value) {
        (BaseType::Real, Value::Real(x)) => instance.set_real(&[vr], &[*x]),
        (BaseType::Integer | BaseType::Enumeration, Value::Integer(x)) => {
            instance.set_integer(&[vr], &[*x])
        }
        (BaseType::Boolean, Value::Boolean(x)) => instance.set_boolean(&[vr], &[*x]),
        (_, Value::String(x)) => instance.set_string(&[vr], &[x.as_str()]),
        _ => Err(CallError::Usage {
            instance: instance.name().to_owned(),
            function: "fmi2Set*",
            message: format!("value {value} does not fit the variable's type {base:?}"),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn consecutive_reals_of_one_component_are_one_copy() {
        let real = |index| Place {
            base: BaseType::Real,
            index,
        };
        let int = Place {
            base: BaseType::Integer,
            index: 0,
        };
        let columns = [
            (0, real(0)),
            (0, real(1)),
            (0, real(2)),
            (1, real(3)),
            (1, real(4)),
            (1, int),
            (1, real(5)),
            (1, real(7)),
            (0, real(3)),
        ];
        assert_eq!(
            copies(&columns),
            [
                ColumnCopy::Reals {
                    slot: 0,
                    start: 0,
                    len: 3
                },
                ColumnCopy::Reals {
                    slot: 1,
                    start: 3,
                    len: 2
                },
                ColumnCopy::One(1, int),
                ColumnCopy::Reals {
                    slot: 1,
                    start: 5,
                    len: 1
                },
                ColumnCopy::Reals {
                    slot: 1,
                    start: 7,
                    len: 1
                },
                ColumnCopy::Reals {
                    slot: 0,
                    start: 3,
                    len: 1
                },
            ]
        );
    }
}
