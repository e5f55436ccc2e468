//! The second core for Jacobi `--parallel`: one persistent helper thread, handed a job per macro
//! step through an atomic state that both sides spin on for up to [`SPIN`] before they park. The
//! FMUs of the closed loop step in 10-30 us; a hand-off through the OS (rayon's pool waking its
//! threads: about 18 us a macro step) cost as much as the step it moved, a spinning one costs
//! well under a microsecond while both threads are awake. Parking after [`SPIN`] gives the core
//! back when the run pauses (the CSV writer, other processes). A job the helper has not started
//! when the caller's own part is done, the caller runs itself (the helper was asleep or had no
//! core): a busy machine makes `--parallel` sequential, never slower by a wake-up.

use std::cell::UnsafeCell;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicU8, Ordering::SeqCst};
use std::sync::Arc;
use std::thread::{JoinHandle, Thread};
use std::time::{Duration, Instant};

/// How long a side waits busily before it parks: longer than the gap between two macro steps
/// (recording a row, pulling inputs: a few us), far shorter than a pause worth a core.
pub const SPIN: Duration = Duration::from_micros(50);

const IDLE: u8 = 0;
/// A job is published; whoever moves JOB on first runs it (the helper: RUNNING, the caller: TAKEN).
const JOB: u8 = 1;
const RUNNING: u8 = 2;
const TAKEN: u8 = 3;
const DONE: u8 = 4;
const EXIT: u8 = 5;

/// The job, its borrow's lifetime erased: [`Helper::join`] does not return before the helper has
/// run it (also when the caller's own part panics), as a scoped thread.
struct Job(*mut (dyn FnMut() + Send + 'static));

struct Shared {
    state: AtomicU8,
    /// Written by the owner before it sets JOB, taken by the helper after it sees JOB: never both.
    job: UnsafeCell<Option<Job>>,
    /// The owner's thread, to wake it when it parked waiting for DONE (same protocol as `job`).
    owner: UnsafeCell<Option<Thread>>,
    helper_parked: AtomicBool,
    owner_parked: AtomicBool,
    panicked: AtomicBool,
}

// SAFETY: `job` and `owner` are only touched by one side at a time, ordered by `state` (SeqCst):
// the owner writes them while the state is IDLE and publishes with JOB; then only the side whose
// compare-exchange moved JOB on reads them (the helper until it stores DONE). The job itself is
// `Send`.
unsafe impl Sync for Shared {}
unsafe impl Send for Job {}

pub struct Helper {
    shared: Arc<Shared>,
    thread: Option<JoinHandle<()>>,
}

impl Helper {
    pub fn start() -> std::io::Result<Helper> {
        let shared = Arc::new(Shared {
            state: AtomicU8::new(IDLE),
            job: UnsafeCell::new(None),
            owner: UnsafeCell::new(None),
            helper_parked: AtomicBool::new(false),
            owner_parked: AtomicBool::new(false),
            panicked: AtomicBool::new(false),
        });
        let thread = crate::threads::spawn_running("cosim-helper", {
            let shared = Arc::clone(&shared);
            move || serve(&shared)
        })?;
        Ok(Helper {
            shared,
            thread: Some(thread),
        })
    }

    /// Runs `there` on the helper thread and `here` on this one at the same time; returns when
    /// both are done, and whether the helper ran `there` (else this thread did, after `here`). A
    /// panic of `there` is resumed here.
    pub fn join(&mut self, there: &mut (dyn FnMut() + Send), here: impl FnOnce()) -> bool {
        let s = &*self.shared;
        let job: *mut (dyn FnMut() + Send + '_) = there;
        // SAFETY: only the lifetime changes; `Wait` below keeps this call from returning (or
        // unwinding) before the helper is done with the job.
        let job: *mut (dyn FnMut() + Send + 'static) = unsafe { std::mem::transmute(job) };
        // SAFETY: the state is IDLE (every join waits for DONE and resets it): the helper does
        // not touch these now.
        unsafe {
            *s.job.get() = Some(Job(job));
            *s.owner.get() = Some(std::thread::current());
        }
        signal(
            &s.state,
            JOB,
            &s.helper_parked,
            self.thread.as_ref().map(JoinHandle::thread),
        );
        let mut wait = Wait {
            shared: s,
            finished: false,
        };
        here();
        let helped = wait.finish();
        if s.panicked.swap(false, SeqCst) {
            resume_unwind(Box::new("a job on the helper thread panicked"));
        }
        helped
    }
}

/// Finishes the job, at the latest when dropped (when the caller's part unwinds).
struct Wait<'a> {
    shared: &'a Shared,
    finished: bool,
}

impl Wait<'_> {
    /// Runs the job here if the helper has not started it, else waits for its DONE; leaves the
    /// state IDLE. Whether the helper ran it.
    fn finish(&mut self) -> bool {
        let s = self.shared;
        self.finished = true;
        let helped = if s.state.compare_exchange(JOB, TAKEN, SeqCst, SeqCst).is_ok() {
            // SAFETY: the state is TAKEN: the helper does not touch these.
            let job = unsafe {
                (*s.owner.get()).take();
                (*s.job.get()).take()
            };
            run(s, job);
            false
        } else {
            wait_for(&s.state, |x| x == DONE, &s.owner_parked);
            true
        };
        s.state.store(IDLE, SeqCst);
        helped
    }
}

impl Drop for Wait<'_> {
    /// The caller's part is unwinding: its panic goes on, the job's (if any) is dropped with it.
    fn drop(&mut self) {
        if !self.finished {
            self.finish();
            self.shared.panicked.store(false, SeqCst);
        }
    }
}

/// Runs a job, noting a panic for the caller.
fn run(s: &Shared, job: Option<Job>) {
    if let Some(Job(job)) = job {
        // SAFETY: the caller of `join` keeps the job's borrows alive until the job is done.
        if catch_unwind(AssertUnwindSafe(|| unsafe { (*job)() })).is_err() {
            s.panicked.store(true, SeqCst);
        }
    }
}

impl Drop for Helper {
    fn drop(&mut self) {
        let s = &*self.shared;
        signal(
            &s.state,
            EXIT,
            &s.helper_parked,
            self.thread.as_ref().map(JoinHandle::thread),
        );
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The helper thread: runs each job it gets to first, reports DONE, until EXIT.
fn serve(s: &Shared) {
    while wait_for(&s.state, |x| x == JOB || x == EXIT, &s.helper_parked) == JOB {
        if s.state
            .compare_exchange(JOB, RUNNING, SeqCst, SeqCst)
            .is_err()
        {
            // The caller took it back; wait for the next.
            continue;
        }
        // SAFETY: the state is RUNNING: the owner wrote these and waits for DONE.
        let (job, owner) = unsafe { ((*s.job.get()).take(), (*s.owner.get()).take()) };
        run(s, job);
        signal(&s.state, DONE, &s.owner_parked, owner.as_ref());
    }
}

/// Sets `state` and wakes the waiter if it parked. With `wait_for` this is Dekker's pattern in
/// SeqCst: the waiter marks itself parked and then reads the state, the signaller writes the
/// state and then reads the mark, so at least one sees the other (a wake-up with nobody parked
/// only makes one later park return at once).
fn signal(state: &AtomicU8, to: u8, parked: &AtomicBool, waiter: Option<&Thread>) {
    state.store(to, SeqCst);
    if parked.load(SeqCst) {
        if let Some(t) = waiter {
            t.unpark();
        }
    }
}

/// Spins until `state` satisfies `until`, for [`SPIN`] at most, then parks until it does.
fn wait_for(state: &AtomicU8, until: impl Fn(u8) -> bool, parked: &AtomicBool) -> u8 {
    let start = Instant::now();
    let mut spins = 0u32;
    loop {
        let x = state.load(SeqCst);
        if until(x) {
            return x;
        }
        spins = spins.wrapping_add(1);
        // Reading the clock costs about 20 ns: every 64 spins is often enough.
        if spins.is_multiple_of(64) && start.elapsed() > SPIN {
            break;
        }
        std::hint::spin_loop();
    }
    parked.store(true, SeqCst);
    loop {
        let x = state.load(SeqCst);
        if until(x) {
            parked.store(false, SeqCst);
            return x;
        }
        std::thread::park();
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn both_parts_run_every_time_also_after_parking() {
        let mut helper = Helper::start().unwrap();
        let (mut a, mut b) = (0u64, 0u64);
        for k in 0..2000u64 {
            if k % 500 == 0 {
                // Long enough for the helper to park: the next job must wake it.
                std::thread::sleep(SPIN * 4);
            }
            helper.join(&mut || a += k, || b += 2 * k);
        }
        // Whichever thread ran each job, each ran once.
        assert_eq!((a, b), (1999 * 1000, 1999 * 2000));
    }

    #[test]
    fn the_two_parts_overlap() {
        let mut helper = Helper::start().unwrap();
        let seen = AtomicBool::new(false);
        let flag = AtomicBool::new(false);
        // Each part waits for the other's mark: this ends only if both run at once.
        helper.join(
            &mut || {
                flag.store(true, SeqCst);
                while !seen.load(SeqCst) {
                    std::hint::spin_loop();
                }
            },
            || {
                while !flag.load(SeqCst) {
                    std::hint::spin_loop();
                }
                seen.store(true, SeqCst);
            },
        );
        assert!(seen.load(SeqCst) && flag.load(SeqCst));
    }

    #[test]
    fn a_panic_on_the_helper_reaches_the_caller_and_the_helper_goes_on() {
        let mut helper = Helper::start().unwrap();
        let caught = catch_unwind(AssertUnwindSafe(|| {
            helper.join(&mut || panic!("in the job"), || {});
        }));
        assert!(caught.is_err());
        let mut ran = false;
        helper.join(&mut || ran = true, || {});
        assert!(ran);
    }

    #[test]
    fn a_panic_of_the_callers_part_waits_for_the_job_and_leaves_no_trace() {
        let mut helper = Helper::start().unwrap();
        let mut ran = false;
        let caught = catch_unwind(AssertUnwindSafe(|| {
            helper.join(&mut || ran = true, || panic!("in the caller's part"));
        }));
        assert!(caught.is_err());
        assert!(ran, "the job was done before join unwound");
        // Both parts panic: the caller's panic goes on, and nothing is left for the next join.
        let caught = catch_unwind(AssertUnwindSafe(|| {
            helper.join(&mut || panic!("in the job"), || {
                panic!("in the caller's part")
            });
        }));
        assert!(caught.is_err());
        helper.join(&mut || {}, || {});
    }
}
