#![doc = include_str!("../README.md")]
// The workspace denies unsafe code, but `GlobalAlloc` is an unsafe trait: an
// allocator cannot be written without `unsafe impl` and `unsafe fn`. Every
// method here forwards its arguments unchanged to `System` (the caller's
// contract is passed on as is); the only other work is reading and writing
// thread-local `Cell`s, which cannot allocate or unwind.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::marker::PhantomData;
use std::sync::atomic::{AtomicBool, Ordering};

thread_local! {
    /// How many [`Counting`] guards of this thread are alive: the thread's
    /// allocations are counted while it is above 0.
    static ARMED: Cell<usize> = const { Cell::new(0) };
    /// Allocation calls (`alloc`, `alloc_zeroed`, `realloc`) this thread made
    /// while armed, since the thread started. Guards take differences.
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

/// Set by the first call into a [`CountingAllocator`]: tells [`Counting::arm`]
/// that the binary's global allocator is one (any program allocates before
/// `main`, so it is set before any test runs). Written once, never reset.
static INSTALLED: AtomicBool = AtomicBool::new(false);

/// Counts one allocation call of the current thread if the thread is armed.
///
/// `try_with`: during a thread's teardown its thread-locals may be gone; the
/// call is then forwarded without being counted (a guard cannot be alive
/// then). Const-initialised `Cell`s without `Drop` are never lazily
/// initialised, so this never allocates (no re-entry into the allocator).
#[inline]
fn note() {
    if !INSTALLED.load(Ordering::Relaxed) {
        INSTALLED.store(true, Ordering::Relaxed);
    }
    let armed = ARMED.try_with(Cell::get).unwrap_or(0);
    if armed > 0 {
        let _ = COUNT.try_with(|c| c.set(c.get().wrapping_add(1)));
    }
}

/// The current thread's count of allocation calls made while armed.
fn current() -> usize {
    COUNT.try_with(Cell::get).unwrap_or(0)
}

/// A [`GlobalAlloc`] that forwards every call to [`System`] and counts
/// `alloc`, `alloc_zeroed` and `realloc` calls (of any size, including zero)
/// of threads armed by a [`Counting`] guard. `dealloc` is not counted.
///
/// Install it in a test binary with
/// `#[global_allocator] static GLOBAL: CountingAllocator = CountingAllocator;`.
#[derive(Debug, Clone, Copy, Default)]
pub struct CountingAllocator;

// SAFETY: every method forwards its arguments unchanged to `System`, which
// upholds the `GlobalAlloc` contract; `note` only touches thread-local `Cell`s
// and an atomic flag (no allocation, no unwinding).
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: the caller's contract for `alloc`, passed on unchanged.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: the caller's contract for `alloc_zeroed`, passed on unchanged.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        // SAFETY: the caller's contract for `realloc` (`ptr` came from this
        // allocator, i.e. from `System`), passed on unchanged.
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract for `dealloc`, passed on unchanged.
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// A guard that arms allocation counting for the current thread while it
/// lives; [`Counting::count`] is the number of allocation calls (`alloc`,
/// `alloc_zeroed`, `realloc`) the thread made since [`Counting::arm`].
///
/// Only the arming thread is counted: allocations of other threads (the test
/// harness's, other tests', or threads the measured code spawns) are not.
/// Guards nest and may be dropped in any order; the thread stays armed while
/// any of its guards lives. The guard is neither `Send` nor `Sync` (it belongs
/// to its thread's counters).
#[derive(Debug)]
#[must_use = "counting stops when the guard is dropped"]
pub struct Counting {
    /// The thread's count when the guard was armed.
    start: usize,
    /// Not `Send`/`Sync`: the counters are the arming thread's.
    _thread: PhantomData<*const ()>,
}

impl Counting {
    /// Arms counting for the current thread until the guard is dropped.
    ///
    /// # Panics
    /// If the binary's `#[global_allocator]` is not a [`CountingAllocator`]
    /// (every count would be 0, and a test asserting 0 could not fail), or if
    /// called during the thread's teardown (its thread-locals are gone).
    pub fn arm() -> Self {
        assert!(
            INSTALLED.load(Ordering::Relaxed),
            "neurobarrier-alloc-count: this binary's #[global_allocator] is not a CountingAllocator; \
             add `#[global_allocator] static GLOBAL: CountingAllocator = CountingAllocator;`"
        );
        ARMED.with(|a| a.set(a.get() + 1));
        Self {
            start: current(),
            _thread: PhantomData,
        }
    }

    /// Allocation calls of this thread since the guard was armed (including
    /// those made under guards nested inside it).
    pub fn count(&self) -> usize {
        current().wrapping_sub(self.start)
    }
}

impl Drop for Counting {
    fn drop(&mut self) {
        let _ = ARMED.try_with(|a| a.set(a.get().saturating_sub(1)));
    }
}

/// Runs `f` with counting armed for the current thread and returns its result
/// and the number of allocation calls the thread made inside it.
///
/// # Panics
/// As [`Counting::arm`]; a panic of `f` propagates (the guard is dropped on
/// the way out).
pub fn count_allocations<R>(f: impl FnOnce() -> R) -> (R, usize) {
    let guard = Counting::arm();
    let r = f();
    let n = guard.count();
    drop(guard);
    (r, n)
}

/// Whether the current thread is armed (some [`Counting`] guard of it lives).
pub fn is_armed() -> bool {
    ARMED.try_with(Cell::get).unwrap_or(0) > 0
}

/// Whether the binary's `#[global_allocator]` is a [`CountingAllocator`]
/// (it has been called at least once, which any program does before
/// `main`). A tool that reports an allocation count checks this first:
/// without it every count would be 0.
pub fn is_installed() -> bool {
    INSTALLED.load(Ordering::Relaxed)
}
