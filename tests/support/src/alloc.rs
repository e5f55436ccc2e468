//! The counting global allocator of the allocation tests ("no heap allocation per step").
//!
//! Install it once per test binary:
//!
//! ```ignore
//! #[global_allocator]
//! static A: acts_test_support::alloc::Counting = acts_test_support::alloc::Counting;
//! ```
//!
//! It forwards to the system allocator and counts every allocation and reallocation twice: for the
//! whole process and for the calling thread. Count on this thread ([`Counting::count_on_this_thread`])
//! where other tests of the same binary run at the same time; count globally
//! ([`Counting::count_global`]) where the measured code uses threads of its own (a thread pool), and
//! keep such a binary to that one test or serialize its tests.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The allocator: a unit struct, so that `static A: Counting = Counting;` installs it.
pub struct Counting;

/// Allocations of the whole process since it started.
static TOTAL: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // `const` and without a destructor: reading it never allocates, so the allocator may use it.
    static ON_THIS_THREAD: Cell<usize> = const { Cell::new(0) };
}

fn count_one() {
    TOTAL.fetch_add(1, Ordering::Relaxed);
    // try_with: nothing to count into while the thread is being torn down.
    let _ = ON_THIS_THREAD.try_with(|n| n.set(n.get() + 1));
}

// SAFETY: forwards every call to the system allocator unchanged; it only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count_one();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count_one();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count_one();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

impl Counting {
    /// Allocations made by the whole process so far.
    pub fn total() -> usize {
        TOTAL.load(Ordering::Relaxed)
    }

    /// Allocations made on the calling thread so far.
    pub fn on_this_thread() -> usize {
        ON_THIS_THREAD.with(Cell::get)
    }

    /// Runs `f` and returns how many allocations the calling thread made meanwhile (other threads
    /// do not count: tests running beside it cannot disturb the figure).
    pub fn count_on_this_thread(f: impl FnOnce()) -> usize {
        Self::assert_installed();
        let before = Self::on_this_thread();
        f();
        Self::on_this_thread() - before
    }

    /// Runs `f` and returns how many allocations the whole process made meanwhile (threads `f`
    /// starts or wakes included, and whatever else runs at the same time).
    pub fn count_global(f: impl FnOnce()) -> usize {
        Self::assert_installed();
        let before = Self::total();
        f();
        Self::total() - before
    }

    /// Whether this is the global allocator of the running binary (else every count is 0).
    pub fn is_installed() -> bool {
        let before = Self::on_this_thread();
        drop(std::hint::black_box(Box::new(0u64)));
        Self::on_this_thread() > before
    }

    /// A test that counts with an allocator that is not installed would pass for nothing.
    fn assert_installed() {
        assert!(
            Self::is_installed(),
            "acts_test_support::alloc::Counting is not this binary's global allocator: \
             add `#[global_allocator] static A: Counting = Counting;` to the test"
        );
    }
}
