//! The runtime std would otherwise provide, for Linux with its C library:
//! the entry point (`main`, called by the C start-up code), output through
//! `write(2)`, the panic handler (message to stderr, then `abort(3)`), and
//! the global allocator: a bump allocator over a static 1 MiB array that
//! counts its allocations (so the program can check that the steps make
//! none) and never frees (the controller allocates once, at construction).
//!
//! This is the only module with `unsafe`: the C calls and the allocator.

#![allow(unsafe_code)]

use core::alloc::{GlobalAlloc, Layout};
use core::cell::UnsafeCell;
use core::ffi::{c_char, c_int};
use core::sync::atomic::{AtomicUsize, Ordering};

#[link(name = "c")]
unsafe extern "C" {
    fn write(fd: c_int, buf: *const u8, count: usize) -> isize;
    fn abort() -> !;
}

/// The C entry point: runs [`crate::program`] and returns its exit status.
#[unsafe(no_mangle)]
extern "C" fn main(_argc: c_int, _argv: *const *const c_char) -> c_int {
    crate::program()
}

/// Writes the panic message to stderr and aborts.
#[panic_handler]
fn panic(info: &core::panic::PanicInfo<'_>) -> ! {
    use core::fmt::Write;
    let mut err = Out::stderr();
    let _ = writeln!(err, "nostd-consumer: panic: {info}");
    err.flush();
    // SAFETY: abort(3) takes no arguments and does not return.
    unsafe { abort() }
}

/// The unwinder's entry points, which the precompiled `alloc` (built for
/// `panic = "unwind"`) references from its landing pads. With `panic =
/// "abort"` (this crate's profiles) no frame ever unwinds, so they are never
/// called; if one were, it aborts. Stable Rust cannot set the
/// `eh_personality` lang item, and linking libgcc_s for symbols that are
/// never used would add a dependency for nothing.
#[unsafe(no_mangle)]
extern "C" fn rust_eh_personality() {
    // SAFETY: as in `panic`.
    unsafe { abort() }
}

/// See [`rust_eh_personality`].
#[unsafe(no_mangle)]
extern "C" fn _Unwind_Resume() -> ! {
    // SAFETY: as in `panic`.
    unsafe { abort() }
}

/// A buffered writer to a file descriptor (4 KiB, flushed when full and by
/// [`Out::flush`]).
pub struct Out {
    fd: c_int,
    buf: [u8; 4096],
    len: usize,
    ok: bool,
}

impl Out {
    /// Standard output.
    pub fn stdout() -> Self {
        Self::new(1)
    }

    /// Standard error.
    pub fn stderr() -> Self {
        Self::new(2)
    }

    fn new(fd: c_int) -> Self {
        Self {
            fd,
            buf: [0; 4096],
            len: 0,
            ok: true,
        }
    }

    /// Writes out the buffer; `false` if any write so far failed.
    pub fn flush(&mut self) -> bool {
        let mut done = 0;
        while done < self.len {
            let rest = &self.buf[done..self.len];
            // SAFETY: `rest` is a live, initialised byte slice of
            // `rest.len()` bytes for the duration of the call.
            let n = unsafe { write(self.fd, rest.as_ptr(), rest.len()) };
            if n <= 0 {
                self.ok = false;
                break;
            }
            done += n.unsigned_abs();
        }
        self.len = 0;
        self.ok
    }
}

impl core::fmt::Write for Out {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        for chunk in s.as_bytes().chunks(self.buf.len()) {
            if self.len + chunk.len() > self.buf.len() {
                self.flush();
            }
            self.buf[self.len..self.len + chunk.len()].copy_from_slice(chunk);
            self.len += chunk.len();
        }
        if self.ok {
            Ok(())
        } else {
            Err(core::fmt::Error)
        }
    }
}

/// Bytes of the heap.
const HEAP_BYTES: usize = 1 << 20;

/// The heap: a static array handed out front to back.
#[repr(C, align(64))]
struct Heap(UnsafeCell<[u8; HEAP_BYTES]>);

// SAFETY: disjoint ranges of the array are handed out by an atomic offset,
// so no two threads (there is one here anyway) get the same bytes.
unsafe impl Sync for Heap {}

static HEAP: Heap = Heap(UnsafeCell::new([0; HEAP_BYTES]));

/// The bump allocator: `next` is the offset of the first free byte.
struct Bump {
    next: AtomicUsize,
    count: AtomicUsize,
}

#[global_allocator]
static ALLOC: Bump = Bump {
    next: AtomicUsize::new(0),
    count: AtomicUsize::new(0),
};

/// Allocations made so far (every `alloc` call, successful or not).
pub fn allocations() -> usize {
    ALLOC.count.load(Ordering::Relaxed)
}

// SAFETY: `alloc` returns either null or the start of `layout.size()` bytes
// of HEAP aligned to `layout.align()` that no other call returned (the
// compare-exchange reserves them); `dealloc` frees nothing, which is sound.
unsafe impl GlobalAlloc for Bump {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        self.count.fetch_add(1, Ordering::Relaxed);
        let base = HEAP.0.get().cast::<u8>();
        let mut cur = self.next.load(Ordering::Relaxed);
        loop {
            let addr = base as usize + cur;
            let start = addr.next_multiple_of(layout.align()) - base as usize;
            let Some(end) = start.checked_add(layout.size()) else {
                return core::ptr::null_mut();
            };
            if end > HEAP_BYTES {
                return core::ptr::null_mut();
            }
            match self
                .next
                .compare_exchange_weak(cur, end, Ordering::Relaxed, Ordering::Relaxed)
            {
                // SAFETY: start + size ≤ HEAP_BYTES: inside the array.
                Ok(_) => return unsafe { base.add(start) },
                Err(now) => cur = now,
            }
        }
    }

    unsafe fn dealloc(&self, _ptr: *mut u8, _layout: Layout) {}
}
