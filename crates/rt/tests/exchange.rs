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

fn check_concurrent(len: usize, writes: u64) {
    let (mut tx, rx) = channel(len);
    let writer = std::thread::spawn(move || {
        let mut msg = vec![0.0; len];
        for s in 1..=writes {
            for (i, m) in msg.iter_mut().enumerate() {
                *m = value(s, i);
            }
            tx.publish(s, &msg);
        }
    });
    let mut out = vec![0.0; len];
    let (mut last, mut reads, mut torn_attempts) = (0u64, 0u64, 0u64);
    while last < writes {
        // raw attempts: a failed attempt is allowed (it is retried), a
        // successful one must be consistent
        match rx.try_read(&mut out) {
            None => torn_attempts += 1,
            Some((stamp, n)) => {
                assert!(stamp >= last, "stamp went back: {stamp} after {last}");
                assert_eq!(n, stamp, "one write per stamp");
                if stamp > 0 {
                    for (i, o) in out.iter().enumerate() {
                        assert_eq!(
                            *o,
                            value(stamp, i),
                            "torn message at value {i} of stamp {stamp}"
                        );
                    }
                }
                last = stamp;
                reads += 1;
            }
        }
        let r = rx.read(&mut out);
        if r.stamp > 0 {
            for (i, o) in out.iter().enumerate() {
                assert_eq!(*o, value(r.stamp, i), "torn message from read()");
            }
        }
        assert!(r.stamp >= last);
        last = r.stamp;
    }
    writer.join().unwrap();
    assert!(reads > 0);
    let _ = torn_attempts;
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]
    #[test]
    fn a_reader_never_sees_a_torn_message(len in 1usize..48, writes in 1_000u64..20_000) {
        check_concurrent(len, writes);
    }
}

#[test]
fn a_long_message_under_heavy_writing() {
    // 14 values = the Panda's state; many writes so attempts overlap often
    check_concurrent(14, 200_000);
}
