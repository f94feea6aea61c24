//! The lock-free state exchange between the plant thread and the control
//! thread: a single-writer sequence lock ("seqlock") over a fixed vector of
//! `f64` and a stamp.
//!
//! The writer ([`Publisher`]) makes the sequence odd, stores the values,
//! makes it even again; a reader ([`Subscriber`]) copies the values between
//! two reads of the sequence and keeps the copy only if both reads are the
//! same even number — otherwise a write overlapped and it tries again. The
//! writer never waits for a reader (a robot's state publisher must not be
//! held up by a slow controller, nor the reverse), no mutex is taken, and
//! nothing is allocated after [`channel`]. The values are stored as
//! `AtomicU64` bit patterns (relaxed), so the overlapping accesses a
//! seqlock tolerates are not data races in Rust's model and the module has
//! no `unsafe` code; the fences give the ordering (the pattern of
//! Boehm, "Can seqlocks get along with programming language memory
//! models?", MSPC 2012: release fence before the data stores, acquire fence
//! after the data loads).

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering, fence};

/// The shared slot: sequence, stamp, values.
#[derive(Debug)]
struct Slot {
    /// Even: stable; odd: a write is in progress. Counts writes × 2.
    seq: AtomicU64,
    /// The message's stamp (the cycle index it belongs to).
    stamp: AtomicU64,
    /// The values' bit patterns.
    data: Box<[AtomicU64]>,
}

/// A new exchange of `len` values (all 0.0, stamp 0, not yet written):
/// the one writer and a reader (clone it for more readers). Allocates the
/// slot once.
pub fn channel(len: usize) -> (Publisher, Subscriber) {
    let slot = Arc::new(Slot {
        seq: AtomicU64::new(0),
        stamp: AtomicU64::new(0),
        data: (0..len).map(|_| AtomicU64::new(0)).collect(),
    });
    (Publisher { slot: slot.clone() }, Subscriber { slot })
}

/// The writing end; there is exactly one (not `Clone`), which is what makes
/// the seqlock's writer side lock-free.
#[derive(Debug)]
pub struct Publisher {
    slot: Arc<Slot>,
}

impl Publisher {
    /// Number of values per message.
    pub fn len(&self) -> usize {
        self.slot.data.len()
    }

    /// True for an exchange of no values.
    pub fn is_empty(&self) -> bool {
        self.slot.data.is_empty()
    }

    /// Publishes `values` (length [`len`](Self::len)) with `stamp`. Wait-free
    /// (a fixed number of stores), allocation-free.
    ///
    /// # Panics
    /// If `values` has the wrong length (a programmer error).
    pub fn publish(&mut self, stamp: u64, values: &[f64]) {
        let s = &self.slot;
        assert_eq!(values.len(), s.data.len(), "seqlock message length");
        let seq = s.seq.load(Ordering::Relaxed);
        s.seq.store(seq.wrapping_add(1), Ordering::Relaxed);
        // the odd sequence is visible before any of the data stores
        fence(Ordering::Release);
        s.stamp.store(stamp, Ordering::Relaxed);
        for (d, v) in s.data.iter().zip(values) {
            d.store(v.to_bits(), Ordering::Relaxed);
        }
        // the data stores are visible before the even sequence
        s.seq.store(seq.wrapping_add(2), Ordering::Release);
    }
}

/// A reading end.
#[derive(Debug, Clone)]
pub struct Subscriber {
    slot: Arc<Slot>,
}

/// A consistent message read by [`Subscriber::read`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Read {
    /// The stamp the message was published with.
    pub stamp: u64,
    /// How many messages had been published when it was read (0: none yet;
    /// `out` then holds the initial zeros).
    pub writes: u64,
    /// How many attempts overlapped a write and were retried.
    pub retries: u32,
}

impl Subscriber {
    /// Number of values per message.
    pub fn len(&self) -> usize {
        self.slot.data.len()
    }

    /// True for an exchange of no values.
    pub fn is_empty(&self) -> bool {
        self.slot.data.is_empty()
    }

    /// One attempt: copies the latest message into `out` (length
    /// [`len`](Self::len)) and returns `(stamp, writes)`, or `None` when a
    /// write overlapped (then `out` holds a torn mix and must not be used).
    ///
    /// # Panics
    /// If `out` has the wrong length (a programmer error).
    pub fn try_read(&self, out: &mut [f64]) -> Option<(u64, u64)> {
        let s = &self.slot;
        assert_eq!(out.len(), s.data.len(), "seqlock message length");
        let before = s.seq.load(Ordering::Acquire);
        if before % 2 == 1 {
            return None;
        }
        let stamp = s.stamp.load(Ordering::Relaxed);
        for (o, d) in out.iter_mut().zip(s.data.iter()) {
            *o = f64::from_bits(d.load(Ordering::Relaxed));
        }
        // the data loads happen before the second sequence load
        fence(Ordering::Acquire);
        let after = s.seq.load(Ordering::Relaxed);
        (before == after).then_some((stamp, before / 2))
    }

    /// Copies the latest consistent message into `out`, retrying while a
    /// write overlaps (the writer holds the slot for a few stores only, so
    /// the retries are bounded in practice by the writer's preemption).
    /// Allocation-free.
    ///
    /// # Panics
    /// If `out` has the wrong length (a programmer error).
    pub fn read(&self, out: &mut [f64]) -> Read {
        let mut retries = 0u32;
        loop {
            if let Some((stamp, writes)) = self.try_read(out) {
                return Read {
                    stamp,
                    writes,
                    retries,
                };
            }
            retries = retries.saturating_add(1);
            std::hint::spin_loop();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_message_reads_back_with_its_stamp() {
        let (mut p, s) = channel(3);
        let mut out = [9.0; 3];
        let r = s.read(&mut out);
        assert_eq!((r.stamp, r.writes), (0, 0));
        assert_eq!(out, [0.0; 3]);
        p.publish(7, &[1.0, -2.5, f64::MIN_POSITIVE]);
        let r = s.read(&mut out);
        assert_eq!((r.stamp, r.writes, r.retries), (7, 1, 0));
        assert_eq!(out, [1.0, -2.5, f64::MIN_POSITIVE]);
        assert_eq!(p.len(), 3);
        assert!(!s.is_empty());
    }
}
