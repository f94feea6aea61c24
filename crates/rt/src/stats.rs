//! The statistics of a rehearsal: exact order statistics of recorded
//! durations ([`Summary`]: nearest-rank percentiles over every sample, no
//! binning error) and a log-binned histogram for the figure and the report
//! ([`LogHistogram`]).
//!
//! The loop records raw durations (ns) into buffers allocated and written
//! before it starts ([`Recorder`]); everything here runs after the loop.

use serde::Serialize;

/// A fixed-capacity record of durations (ns, saturated at `u32::MAX` ≈
/// 4.29 s), allocated and pre-faulted (every element written) at
/// construction, so [`push`](Self::push) in the loop neither allocates nor
/// takes a first-touch page fault.
#[derive(Debug, Clone)]
pub struct Recorder {
    buf: Vec<u32>,
    len: usize,
}

impl Recorder {
    /// Room for `capacity` samples, every page written once.
    pub fn with_capacity(capacity: usize) -> Self {
        // `vec![u32::MAX; n]` writes every element (unlike a zeroed
        // allocation, which the kernel may map lazily).
        let buf = vec![u32::MAX; capacity];
        std::hint::black_box(&buf);
        Self { buf, len: 0 }
    }

    /// Records `ns` (saturated to `u32::MAX`); a sample past the capacity is
    /// dropped (and counted by [`dropped`](Self::dropped)): never allocates.
    #[inline]
    pub fn push(&mut self, ns: u64) {
        if let Some(slot) = self.buf.get_mut(self.len) {
            *slot = u32::try_from(ns).unwrap_or(u32::MAX);
        }
        self.len += 1;
    }

    /// The samples recorded (at most the capacity).
    pub fn samples(&self) -> &[u32] {
        &self.buf[..self.len.min(self.buf.len())]
    }

    /// Samples pushed past the capacity (0 when the capacity was right).
    pub fn dropped(&self) -> usize {
        self.len.saturating_sub(self.buf.len())
    }
}

/// Order statistics of a set of durations, in µs. Percentiles are
/// nearest-rank: `p_q` is the smallest sample such that at least `q` % of
/// the samples are ≤ it (`sorted[⌈q/100 · N⌉ − 1]`), so every reported value
/// is a measured one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Summary {
    /// Number of samples.
    pub count: usize,
    /// Smallest sample, µs.
    pub min_us: f64,
    /// Arithmetic mean, µs.
    pub mean_us: f64,
    /// Median (p50), µs.
    pub p50_us: f64,
    /// 99th percentile, µs.
    pub p99_us: f64,
    /// 99.9th percentile, µs.
    pub p999_us: f64,
    /// Largest sample, µs.
    pub max_us: f64,
}

/// The nearest-rank `q`-th percentile (`0 < q ≤ 100`) of `sorted`
/// (ascending, non-empty): `sorted[⌈q/100 · N⌉ − 1]`. The rank is computed
/// in integers (`q` in thousandths of a percent) so that e.g. p99.9 of 1000
/// samples is the 999th, not the 1000th through rounding.
///
/// # Panics
/// If `sorted` is empty or `q` is outside `(0, 100]` (programmer errors).
pub fn percentile(sorted: &[u32], q: f64) -> u32 {
    assert!(!sorted.is_empty(), "percentile of no samples");
    assert!(q > 0.0 && q <= 100.0, "percentile q = {q} outside (0, 100]");
    let milli = (q * 1000.0).round() as u128; // q in 1/1000 %
    let n = sorted.len() as u128;
    let rank = (milli * n).div_ceil(100_000).max(1); // ⌈q·N/100⌉, 1-based
    sorted[(rank - 1) as usize]
}

impl Summary {
    /// The statistics of `samples` (ns); `None` when there are none.
    pub fn of(samples: &[u32]) -> Option<Self> {
        if samples.is_empty() {
            return None;
        }
        let mut s = samples.to_vec();
        s.sort_unstable();
        let us = |ns: u32| f64::from(ns) / 1e3;
        let sum: u128 = s.iter().map(|&x| u128::from(x)).sum();
        Some(Self {
            count: s.len(),
            min_us: us(s[0]),
            mean_us: sum as f64 / s.len() as f64 / 1e3,
            p50_us: us(percentile(&s, 50.0)),
            p99_us: us(percentile(&s, 99.0)),
            p999_us: us(percentile(&s, 99.9)),
            max_us: us(s[s.len() - 1]),
        })
    }
}

/// A histogram of durations on logarithmic bins: bin `i` holds the samples
/// `x` (ns) with `lo · 10^{i/b} ≤ x < lo · 10^{(i+1)/b}` (`b` bins per
/// decade), plus an underflow (`x < lo`) and an overflow (`x ≥` the last
/// edge) count. Edges are computed once as `lo · 10^{i/b}` (not by
/// repeated multiplication), and a sample is placed by comparison with the
/// edges, so a sample equal to an edge is in the bin that starts there.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LogHistogram {
    /// The bin edges, ns (ascending; `bins + 1` of them).
    pub edges_ns: Vec<f64>,
    /// Samples per bin (`bins` of them).
    pub counts: Vec<u64>,
    /// Samples below the first edge.
    pub underflow: u64,
    /// Samples at or above the last edge.
    pub overflow: u64,
}

impl LogHistogram {
    /// Empty bins from `lo_ns` (> 0) over `decades` decades, `per_decade`
    /// bins each.
    ///
    /// # Panics
    /// If `lo_ns ≤ 0` or a count is 0 (programmer errors).
    pub fn new(lo_ns: f64, decades: usize, per_decade: usize) -> Self {
        assert!(
            lo_ns > 0.0 && decades > 0 && per_decade > 0,
            "histogram shape"
        );
        let bins = decades * per_decade;
        let edges_ns = (0..=bins)
            .map(|i| lo_ns * 10f64.powf(i as f64 / per_decade as f64))
            .collect();
        Self {
            edges_ns,
            counts: vec![0; bins],
            underflow: 0,
            overflow: 0,
        }
    }

    /// The histogram of the rehearsal's durations: 100 ns to 1 s, 10 bins
    /// per decade, filled with `samples` (ns).
    pub fn of(samples: &[u32]) -> Self {
        let mut h = Self::new(100.0, 7, 10);
        for &x in samples {
            h.add(f64::from(x));
        }
        h
    }

    /// Adds one sample (ns).
    pub fn add(&mut self, x_ns: f64) {
        let e = &self.edges_ns;
        if x_ns < e[0] {
            self.underflow += 1;
        } else if x_ns >= e[e.len() - 1] {
            self.overflow += 1;
        } else {
            // the last edge ≤ x: edges are ascending, so partition_point
            // gives the number of edges ≤ x; the bin is one less.
            let i = e.partition_point(|&edge| edge <= x_ns) - 1;
            self.counts[i] += 1;
        }
    }

    /// All samples counted (bins, underflow and overflow).
    pub fn total(&self) -> u64 {
        self.counts.iter().sum::<u64>() + self.underflow + self.overflow
    }

    /// The non-empty bins as `(lower edge µs, upper edge µs, count)`.
    pub fn nonempty_us(&self) -> Vec<(f64, f64, u64)> {
        self.counts
            .iter()
            .enumerate()
            .filter(|(_, c)| **c > 0)
            .map(|(i, &c)| (self.edges_ns[i] / 1e3, self.edges_ns[i + 1] / 1e3, c))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_percentiles_of_one_to_a_thousand() {
        // sorted 1..=1000: the q-th percentile is ⌈10 q⌉ exactly.
        let s: Vec<u32> = (1..=1000).collect();
        assert_eq!(percentile(&s, 50.0), 500);
        assert_eq!(percentile(&s, 99.0), 990);
        assert_eq!(percentile(&s, 99.9), 999);
        assert_eq!(percentile(&s, 100.0), 1000);
        assert_eq!(percentile(&s, 0.05), 1);
        // one sample: every percentile is it
        assert_eq!(percentile(&[42], 0.1), 42);
        assert_eq!(percentile(&[42], 100.0), 42);
    }

    #[test]
    fn percentiles_of_a_two_valued_sequence() {
        // 9990 samples of 10 and 10 of 1000 (0.1 %): p99.9 is still 10 (the
        // 9990th sample), the max is 1000 — the tail is exactly 0.1 %.
        let mut s = vec![10u32; 9990];
        s.extend(std::iter::repeat_n(1000, 10));
        assert_eq!(percentile(&s, 99.9), 10);
        assert_eq!(percentile(&s, 99.91), 1000);
        let sum = Summary::of(&s).unwrap();
        assert_eq!(sum.count, 10_000);
        assert_eq!(sum.p50_us, 0.010);
        assert_eq!(sum.max_us, 1.0);
        // mean = (9990·10 + 10·1000)/10⁴ ns = 10.99 ns
        assert!((sum.mean_us - 0.01099).abs() < 1e-15);
    }

    #[test]
    fn summary_is_independent_of_order() {
        let mut s: Vec<u32> = (0..5000u32).map(|i| (i * 7919) % 5000 + 1).collect();
        let a = Summary::of(&s).unwrap();
        s.sort_unstable();
        assert_eq!(a, Summary::of(&s).unwrap());
        assert_eq!(a.min_us, 0.001);
        assert_eq!(a.max_us, 5.0);
        assert_eq!(a.p50_us, 2.5);
        assert!(Summary::of(&[]).is_none());
    }

    #[test]
    fn one_bin_per_decade_counts_the_integers_of_each_decade() {
        // 1..=1000 on [1, 10), [10, 100), [100, 1000), [1000, 10⁴): 9, 90, 900, 1.
        let mut h = LogHistogram::new(1.0, 4, 1);
        for x in 1..=1000 {
            h.add(f64::from(x));
        }
        assert_eq!(h.counts, vec![9, 90, 900, 1]);
        assert_eq!((h.underflow, h.overflow), (0, 0));
        h.add(0.5);
        h.add(1e4);
        assert_eq!((h.underflow, h.overflow, h.total()), (1, 1, 1002));
    }

    #[test]
    fn ten_bins_per_decade_have_geometric_edges() {
        let h = LogHistogram::new(100.0, 7, 10);
        assert_eq!(h.edges_ns.len(), 71);
        assert_eq!(h.edges_ns[0], 100.0);
        assert_eq!(h.edges_ns[10], 1000.0);
        assert!((h.edges_ns[70] - 1e9).abs() < 1e-3);
        for w in h.edges_ns.windows(2) {
            // ratio 10^0.1 between neighbours
            assert!((w[1] / w[0] - 10f64.powf(0.1)).abs() < 1e-12);
        }
        // 2 µs is in the bin [10^3.3, 10^3.4) ns = [1995, 2512) ns
        let h = LogHistogram::of(&[2000]);
        let b = h.nonempty_us();
        assert_eq!(b.len(), 1);
        assert!((b[0].0 - 1.9953).abs() < 1e-4 && (b[0].1 - 2.5119).abs() < 1e-4);
    }

    #[test]
    fn the_recorder_saturates_and_never_grows() {
        let mut r = Recorder::with_capacity(2);
        r.push(5);
        r.push(u64::MAX);
        r.push(7);
        assert_eq!(r.samples(), &[5, u32::MAX]);
        assert_eq!(r.dropped(), 1);
    }
}
