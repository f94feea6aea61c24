//! The studies' one calibrate-then-batch timing loop: calibrate a batch,
//! then time batches.
//!
//! A [`Workload`] is something that can perform `batch` calls and say how
//! long they took. [`Workload::calibrate`] warms it up and sizes its batch
//! to a wall-clock target; each [`Workload::round`] then times one batch
//! and records the mean ns per call. [`run_rounds`] interleaves the rounds
//! of several workloads (a load change on a shared machine hits all
//! alike); [`median_ns`] is the one-workload case. The scaling study
//! ([`crate::scaling`](mod@crate::scaling)) and `bench-step` ([`crate::scaling::bench`]) both
//! time through here; `bench-dynamics` times fixed repetitions over a set
//! of random states instead (one call per state, no batch to calibrate)
//! and only shares [`Timing`].
//!
//! Calibration: one call, then doubling batches until a batch lasts at
//! least [`CALIBRATION_NS`] (or [`MAX_CALIBRATION_CALLS`] calls); the batch
//! is the target over the measured ns per call, clamped to
//! `1..=`[`MAX_BATCH`]. A call slower than the target gives a batch of one.
//!
//! The times are those of whatever profile the caller was built with
//! (`cargo xtask` builds with `--release`).

use std::hint::black_box;
use std::time::Instant;

/// A calibration batch at least this long (ns) sets the per-call estimate.
pub const CALIBRATION_NS: f64 = 1e6;

/// Calibration stops doubling at this many calls per batch.
pub const MAX_CALIBRATION_CALLS: usize = 1 << 16;

/// The largest batch a calibration chooses.
pub const MAX_BATCH: usize = 10_000_000;

/// Median of `v` (mean of the two middle values for even lengths); NaN if
/// empty. Sorts `v` in place (`f64::total_cmp` order).
pub fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

/// Median of `xs` without reordering it: [`median`] on a copy.
pub fn median_of(xs: &[f64]) -> f64 {
    median(&mut xs.to_vec())
}

/// The timing of one workload: the mean ns per call of each timed round,
/// in the order they ran.
#[derive(Debug, Clone, PartialEq)]
pub struct Timing {
    /// Workload name (`rnea`, `crba`, `aba`, `nle`; or `step_n2`, `aba_n7`, …).
    pub name: String,
    /// ns per call, one value per round (repetition).
    pub per_call_ns: Vec<f64>,
}

impl Timing {
    /// Median over rounds of the ns per call (NaN if none ran).
    pub fn median(&self) -> f64 {
        median_of(&self.per_call_ns)
    }

    /// Fastest round, ns per call (+∞ if none ran).
    pub fn min(&self) -> f64 {
        self.per_call_ns
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
    }

    /// Slowest round, ns per call (−∞ if none ran).
    pub fn max(&self) -> f64 {
        self.per_call_ns
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// The closure of a [`Workload`]: performs `batch` calls, returns their
/// elapsed wall time in ns.
type BatchFn<'a> = Box<dyn FnMut(usize) -> anyhow::Result<f64> + 'a>;

/// A timed workload: a named closure that performs a batch of calls and
/// returns the elapsed ns, with its calibrated batch size and the ns per
/// call of every round so far.
pub struct Workload<'a> {
    name: String,
    batch: usize,
    run: BatchFn<'a>,
    per_call_ns: Vec<f64>,
}

impl std::fmt::Debug for Workload<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Workload")
            .field("name", &self.name)
            .field("batch", &self.batch)
            .field("per_call_ns", &self.per_call_ns)
            .finish_non_exhaustive()
    }
}

impl<'a> Workload<'a> {
    /// A workload whose `run(batch)` performs `batch` calls and returns the
    /// elapsed ns; it times itself, so untimed set-up between batches (a
    /// fresh simulation, say) stays out of the figure. Batch size 1 until
    /// [`calibrate`](Self::calibrate)d.
    pub fn new(
        name: impl Into<String>,
        run: impl FnMut(usize) -> anyhow::Result<f64> + 'a,
    ) -> Self {
        Self {
            name: name.into(),
            batch: 1,
            run: Box::new(run),
            per_call_ns: Vec::new(),
        }
    }

    /// A workload of one call `call(k)`, `k` counting the calls from 0 over
    /// every batch (index inputs with `k % len`); the whole batch is timed.
    pub fn per_call(
        name: impl Into<String>,
        mut call: impl FnMut(usize) -> anyhow::Result<()> + 'a,
    ) -> Self {
        let mut k = 0usize;
        Self::new(name, move |batch| {
            let t0 = Instant::now();
            for _ in 0..batch {
                call(black_box(k))?;
                k += 1;
            }
            Ok(t0.elapsed().as_nanos() as f64)
        })
    }

    /// The workload's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Calls per timed batch (1 before calibration).
    pub fn batch(&self) -> usize {
        self.batch
    }

    /// Warms the workload up and sizes its batch to about `target_ns` (see
    /// the module doc).
    ///
    /// # Errors
    /// The workload's own error.
    pub fn calibrate(&mut self, target_ns: f64) -> anyhow::Result<()> {
        let mut calls = 1usize;
        let mut ns = (self.run)(calls)?;
        while ns < CALIBRATION_NS && calls < MAX_CALIBRATION_CALLS {
            calls *= 2;
            ns = (self.run)(calls)?;
        }
        let per = ns / calls as f64;
        self.batch = ((target_ns / per.max(1.0)).round() as usize).clamp(1, MAX_BATCH);
        Ok(())
    }

    /// Times one batch and records its mean ns per call.
    ///
    /// # Errors
    /// The workload's own error.
    pub fn round(&mut self) -> anyhow::Result<()> {
        let ns = (self.run)(self.batch)?;
        self.per_call_ns.push(ns / self.batch as f64);
        Ok(())
    }

    /// Median over the rounds so far of the ns per call (NaN if none).
    pub fn median_ns(&self) -> f64 {
        median_of(&self.per_call_ns)
    }

    /// The rounds so far, as a [`Timing`].
    pub fn into_timing(self) -> Timing {
        Timing {
            name: self.name,
            per_call_ns: self.per_call_ns,
        }
    }
}

/// Calibrates every workload to about `target_ns` per batch, then runs
/// `rounds` rounds, each timing one batch of every workload in turn.
///
/// # Errors
/// The first workload error.
pub fn run_rounds(
    workloads: &mut [Workload<'_>],
    target_ns: f64,
    rounds: usize,
) -> anyhow::Result<()> {
    for w in workloads.iter_mut() {
        w.calibrate(target_ns)?;
    }
    for _ in 0..rounds {
        for w in workloads.iter_mut() {
            w.round()?;
        }
    }
    Ok(())
}

/// Median over `rounds` batches (each calibrated to about `target_ns`) of
/// the ns per call of `call(k)` ([`Workload::per_call`]).
///
/// # Errors
/// The first error of `call`.
pub fn median_ns(
    rounds: usize,
    target_ns: f64,
    call: impl FnMut(usize) -> anyhow::Result<()>,
) -> anyhow::Result<f64> {
    let mut w = Workload::per_call("", call);
    run_rounds(std::slice::from_mut(&mut w), target_ns, rounds)?;
    Ok(w.median_ns())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_odd_and_even_lengths() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 3.0, 2.0]), 2.5);
        assert_eq!(median(&mut [7.0]), 7.0);
        assert!(median(&mut []).is_nan());
        let xs = [5.0, 1.0, 4.0];
        assert_eq!(median_of(&xs), 4.0);
        assert_eq!(xs, [5.0, 1.0, 4.0], "median_of leaves its input alone");
    }

    #[test]
    fn timing_min_median_max() {
        let t = Timing {
            name: "x".into(),
            per_call_ns: vec![5.0, 1.0, 3.0],
        };
        assert_eq!((t.min(), t.median(), t.max()), (1.0, 3.0, 5.0));
        assert_eq!(t.per_call_ns, [5.0, 1.0, 3.0], "the order is kept");
    }

    #[test]
    fn calibration_sizes_the_batch_from_the_reported_time() {
        // A fake clock: every call "takes" 1000 ns, so a 1 ms target is
        // 1000 calls, whatever the machine.
        let mut calls = Vec::new();
        let mut w = Workload::new("fake", |batch| {
            calls.push(batch);
            Ok(1000.0 * batch as f64)
        });
        w.calibrate(1e6).unwrap();
        assert_eq!(w.batch(), 1000);
        w.round().unwrap();
        w.round().unwrap();
        assert_eq!(w.median_ns(), 1000.0);
        let t = w.into_timing();
        assert_eq!(t.per_call_ns, vec![1000.0, 1000.0]);
        // Doubling from one call until a batch lasts ≥ 1 ms (1024 calls),
        // then the two rounds.
        assert_eq!(
            calls,
            vec![1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 1000, 1000]
        );
    }

    #[test]
    fn a_call_slower_than_the_target_gets_a_batch_of_one() {
        let mut w = Workload::new("slow", |batch| Ok(5e6 * batch as f64));
        w.calibrate(1e6).unwrap();
        assert_eq!(w.batch(), 1);
    }

    #[test]
    fn per_call_counts_calls_across_batches_and_passes_errors_on() {
        let mut seen = Vec::new();
        {
            let mut w = Workload::per_call("count", |k| {
                seen.push(k);
                Ok(())
            });
            w.round().unwrap();
            w.round().unwrap();
        }
        assert_eq!(seen, vec![0, 1]);
        let err = median_ns(3, 1e3, |k| {
            anyhow::ensure!(k < 2, "call {k} failed");
            Ok(())
        })
        .unwrap_err();
        assert_eq!(err.to_string(), "call 2 failed");
    }
}
