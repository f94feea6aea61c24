//! The seqlock exchange under a concurrent writer: a reader never sees a
//! torn message (values from two different writes), and stamps never go
//! backwards.

use neurobarrier_rt::exchange::channel;
use proptest::prelude::*;

/// The message of write `s`: every value is determined by the stamp, so a
/// mix of two writes is detectable in any single value.
fn value(stamp: u64, i: usize) -> f64 {
    stamp as f64 * (i as f64 + 1.0) + 0.25 * i as f64
}

/// A writer publishes messages 1, 2, 3, … for as long as the reader is
/// reading (`reads` consistent reads through both `try_read` and `read`),
/// so the two overlap in time however the threads are scheduled; every
/// consistent read must hold one message whole.
fn check_concurrent(len: usize, reads: u64) {
    use std::sync::Arc;
    use std::sync::atomic::{AtomicBool, Ordering};
    let (mut tx, rx) = channel(len);
    let done = Arc::new(AtomicBool::new(false));
    let d = done.clone();
    let writer = std::thread::spawn(move || {
        let mut msg = vec![0.0; len];
        let mut s = 0u64;
        while !d.load(Ordering::Relaxed) {
            s += 1;
            for (i, m) in msg.iter_mut().enumerate() {
                *m = value(s, i);
            }
            tx.publish(s, &msg);
        }
        s
    });
    let mut out = vec![0.0; len];
    let (mut last, mut ok, mut overlapped) = (0u64, 0u64, 0u64);
    let check = |stamp: u64, out: &[f64], last: u64| {
        assert!(stamp >= last, "stamp went back: {stamp} after {last}");
        if stamp > 0 {
            for (i, o) in out.iter().enumerate() {
                assert_eq!(
                    *o,
                    value(stamp, i),
                    "torn message at value {i} of stamp {stamp}"
                );
            }
        }
    };
    while ok < reads {
        // a raw attempt may fail (it overlapped a write); a success must be whole
        match rx.try_read(&mut out) {
            None => overlapped += 1,
            Some((stamp, n)) => {
                check(stamp, &out, last);
                assert_eq!(n, stamp, "one write per stamp");
                last = stamp;
                ok += 1;
            }
        }
        let r = rx.read(&mut out);
        check(r.stamp, &out, last);
        overlapped += u64::from(r.retries);
        last = r.stamp;
        ok += 1;
    }
    done.store(true, Ordering::Relaxed);
    let written = writer.join().unwrap();
    assert!(last <= written);
    let _ = overlapped;
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]
    #[test]
    fn a_reader_never_sees_a_torn_message(len in 1usize..48, reads in 1_000u64..20_000) {
        check_concurrent(len, reads);
    }
}

#[test]
fn a_long_message_under_heavy_writing() {
    // 14 values = the Panda's state; many writes so attempts overlap often
    check_concurrent(14, 200_000);
}
