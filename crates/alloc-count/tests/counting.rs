//! The counter's own properties, in a binary that installs it: it sees a
//! `Vec`'s allocation, reallocation and zeroed allocation exactly once each,
//! it does not count other threads' allocations (even while they allocate
//! during the measurement), guards nest and run in sequence, and a thread's
//! teardown may allocate.

use neurobarrier_alloc_count::{Counting, CountingAllocator, count_allocations, is_armed};
use std::hint::black_box;
use std::sync::Barrier;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn the_counter_sees_a_vec_allocation_realloc_and_zeroed_allocation() {
    // `with_capacity` is one `alloc`.
    let (mut v, n) = count_allocations(|| black_box(Vec::<u64>::with_capacity(16)));
    assert_eq!(n, 1);
    assert!(v.capacity() >= 16);
    // Growing an allocated Vec is one `realloc`.
    let ((), n) = count_allocations(|| v.reserve_exact(4096));
    assert_eq!(n, 1);
    // `vec![0; n]` is one `alloc_zeroed`.
    let (z, n) = count_allocations(|| black_box(vec![0u8; 1 << 12]));
    assert_eq!(n, 1);
    // Pure arithmetic and pushes within capacity: none.
    let ((), n) = count_allocations(|| {
        for k in 0..16 {
            v.push(black_box(k));
        }
    });
    assert_eq!(n, 0);
    // Freeing is not counted.
    let ((), n) = count_allocations(|| drop(black_box(z)));
    assert_eq!(n, 0);
    // Ten boxes are ten.
    let (boxes, n) = count_allocations(|| {
        (0..10)
            .map(|k| black_box(Box::new(k)))
            .fold(0, |a, b| a + *b)
    });
    assert_eq!((boxes, n), (45, 10));
}

#[test]
fn another_threads_allocations_while_armed_are_not_counted() {
    const THEIRS: usize = 1000;
    const OURS: usize = 7;
    // Both threads exist before anything is armed (spawning allocates on the
    // spawning thread); the barriers do not allocate.
    let start = Barrier::new(2);
    let end = Barrier::new(2);
    std::thread::scope(|s| {
        let other = s.spawn(|| {
            start.wait();
            // Armed on its own thread too: it counts exactly its own calls.
            let g = Counting::arm();
            for k in 0..THEIRS {
                black_box(Box::new(k));
            }
            let n = g.count();
            drop(g);
            end.wait();
            n
        });
        let g = Counting::arm();
        start.wait();
        // Both threads are armed and allocating at the same time.
        for k in 0..OURS {
            black_box(vec![k; 3]);
        }
        end.wait();
        let ours = g.count();
        drop(g);
        assert_eq!(ours, OURS, "the other thread's allocations leaked in");
        assert_eq!(other.join().unwrap(), THEIRS);
    });
}

#[test]
fn guards_nest_and_run_in_sequence() {
    assert!(!is_armed());
    let outer = Counting::arm();
    black_box(Box::new(1u32));
    let inner = Counting::arm();
    black_box(Box::new(2u32));
    black_box(Box::new(3u32));
    assert_eq!(inner.count(), 2);
    drop(inner);
    // Still armed by the outer guard, which saw all three and this one.
    assert!(is_armed());
    black_box(Box::new(4u32));
    assert_eq!(outer.count(), 4);
    drop(outer);
    assert!(!is_armed());
    // Unarmed allocations are not counted by the next guard.
    black_box(Box::new(5u32));
    let next = Counting::arm();
    assert_eq!(next.count(), 0);
    black_box(Box::new(6u32));
    assert_eq!(next.count(), 1);
    drop(next);
    // Dropped out of order, the thread stays armed until the last one goes.
    let a = Counting::arm();
    let b = Counting::arm();
    drop(a);
    assert!(is_armed());
    black_box(Box::new(7u32));
    assert_eq!(b.count(), 1);
    drop(b);
    assert!(!is_armed());
}

/// A thread-local whose destructor allocates: it runs during the thread's
/// teardown, when the counter's own thread-locals may already be gone.
struct AllocatesOnDrop(Vec<u8>);

impl Drop for AllocatesOnDrop {
    fn drop(&mut self) {
        let grown: Vec<u8> = black_box(self.0.repeat(64));
        assert_eq!(grown.len(), 64 * self.0.len());
    }
}

thread_local! {
    static LATE: AllocatesOnDrop = AllocatesOnDrop(vec![1, 2, 3]);
}

#[test]
fn allocations_during_thread_teardown_are_forwarded() {
    let h = std::thread::spawn(|| {
        let _g = Counting::arm();
        LATE.with(|l| assert_eq!(l.0.len(), 3));
        // The guard goes before the thread-locals; LATE's destructor then
        // allocates on a thread that is shutting down.
    });
    h.join()
        .expect("the thread's teardown allocated without a panic");
}
