//! The study metrics of a run (issue 24): effort of the commanded torque
//! ([`EffortMetrics`]), barrier proximity ([`ProximityMetrics`]) and the
//! transient window ([`TransientMetrics`]), and their bookkeeping on
//! [`Accumulator`] (allocation-free per sample).

use serde::Serialize;

use super::{Accumulator, present, rms};

/// A joint is *near* its barrier when its margin `k_a − |x_1 − c|` is below
/// this fraction of `k_a` (10 %): [`ProximityMetrics::near_barrier_s`].
pub const NEAR_BARRIER_FRACTION: f64 = 0.1;

/// Control effort of the commanded torque `τ_k` (the law's output, before
/// any actuator), each held over its controller period `T`: measures that
/// differ between laws where `∫‖τ‖²` does not (gravity dominates it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EffortMetrics {
    /// `∫ ‖τ‖² dt = Σ_k ‖τ_k‖² T` (N²·m²·s); NaN (`null`) with no sample.
    pub int_tau2: f64,
    /// `∫ ‖τ − G(q)‖² dt = Σ_k ‖τ_k − G(q_k)‖² T` (N²·m²·s), `G` the plant's
    /// gravity torque at the true `q_k` (its model, payload included): the
    /// effort beyond holding the arm up. `None` (`null`) when the plant has
    /// no model ([`crate::plant::PlantModel::gravity`]) or no sample.
    pub int_tau_minus_gravity2: Option<f64>,
    /// `∫ ‖τ̇‖² dt ≈ Σ_{k≥1} ‖(τ_k − τ_{k−1})/T‖² T` (N²·m²/s): the
    /// commanded torque's roughness (noise amplification, chattering); NaN
    /// (`null`) with fewer than two samples.
    pub int_tau_dot2: f64,
}

/// How close the arm came to its barrier (on the true position).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProximityMetrics {
    /// min over samples and joints of `(k_ai − |x_1i − c_i|)/k_ai`
    /// (dimensionless: 1 at the centre, 0 at the barrier, < 0 past it); NaN
    /// (`null`) without a finite sample.
    pub min_margin_ratio: f64,
    /// Time with some joint's margin below [`NEAR_BARRIER_FRACTION`]` · k_a`
    /// (s): checked samples × the controller period.
    pub near_barrier_s: f64,
    /// The same as a fraction of the checked samples.
    pub near_barrier_fraction: f64,
}

/// Tracking error over the transient window `[0, t0)` before the metrics
/// window `[t0, t1]` (the adaptation transient).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransientMetrics {
    /// `[0, t0]` (s); samples with `t < t0` count.
    pub window: [f64; 2],
    /// Samples in it.
    pub samples: u64,
    /// RMS of `e` over it (rad), NaN (`null`) when empty.
    pub rms_e: Vec<f64>,
    /// max `|e|` over it (rad), NaN (`null`) when empty.
    pub max_abs_e: Vec<f64>,
}

impl Accumulator {
    /// Effort bookkeeping for one accepted sample's commanded torque `tau`
    /// (N·m), held over the controller period `period` (s), with the
    /// plant's gravity torque `gravity = G(q_k)` (N·m) when its model gives
    /// it: rectangle rule for `∫‖τ‖²` and `∫‖τ − G(q)‖²`; the finite
    /// difference `(τ_k − τ_{k−1})/T` for `∫‖τ̇‖²` (from the second sample).
    pub(crate) fn effort_with(&mut self, tau: &[f64], gravity: Option<&[f64]>, period: f64) {
        let mut s2 = 0.0;
        let mut sg = 0.0;
        let mut sd = 0.0;
        for i in 0..self.n {
            s2 += tau[i] * tau[i];
            if let Some(g) = gravity {
                let d = tau[i] - g[i];
                sg += d * d;
            }
            let d = (tau[i] - self.prev_tau[i]) / period;
            sd += d * d;
        }
        self.int_tau2 += s2 * period;
        match gravity {
            Some(_) => self.int_tau_g2 += sg * period,
            None => self.gravity_known = false,
        }
        if self.has_prev_tau {
            self.int_tau_dot2 += sd * period;
        }
        self.prev_tau.copy_from_slice(tau);
        self.has_prev_tau = true;
    }

    /// The effort metrics of the run so far.
    pub(crate) fn effort_metrics(&self) -> EffortMetrics {
        let none = self.samples == 0;
        EffortMetrics {
            int_tau2: if none { f64::NAN } else { self.int_tau2 },
            int_tau_minus_gravity2: (self.gravity_known && !none).then_some(self.int_tau_g2),
            int_tau_dot2: if self.samples < 2 {
                f64::NAN
            } else {
                self.int_tau_dot2
            },
        }
    }

    /// The barrier-proximity metrics; `period` is the controller period (s).
    pub(crate) fn proximity_metrics(&self, period: f64) -> ProximityMetrics {
        let none = self.barrier_samples == 0;
        ProximityMetrics {
            min_margin_ratio: if none || self.min_margin_ratio.is_infinite() {
                f64::NAN
            } else {
                self.min_margin_ratio
            },
            near_barrier_s: self.near_barrier as f64 * period,
            near_barrier_fraction: if none {
                f64::NAN
            } else {
                self.near_barrier as f64 / self.barrier_samples as f64
            },
        }
    }

    /// The transient-window metrics (`[0, window[0])`).
    pub(crate) fn transient_metrics(&self) -> TransientMetrics {
        TransientMetrics {
            window: [0.0, self.window[0]],
            samples: self.samples_transient,
            rms_e: rms(&self.sum_e2_t, self.samples_transient),
            max_abs_e: present(&self.max_e_t, self.samples_transient),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn effort_integrals_have_their_closed_forms() {
        let period = 1e-3;
        // a constant torque: ∫‖τ̇‖² = 0, ∫‖τ‖² = N‖τ‖²T; τ = G gives ∫‖τ − G‖² = 0
        let mut acc = Accumulator::new(2, [5.0, 30.0]);
        let tau = [3.0, -4.0];
        for k in 0..100 {
            acc.sample(k as f64 * period, &[0.0; 2], &[0.0; 2], &tau);
            acc.effort_with(&tau, Some(&tau), period);
        }
        let m = acc.effort_metrics();
        assert_eq!(m.int_tau_dot2, 0.0);
        assert_eq!(m.int_tau_minus_gravity2, Some(0.0));
        assert!((m.int_tau2 - 100.0 * 25.0 * period).abs() < 1e-12);
        // a ramp τ = a t: τ̇ = a on each of the N − 1 intervals, so
        // ∫‖τ̇‖² = a² (N − 1) T; against G = 0, ∫‖τ − G‖² = Σ (a k T)² T
        let (a, n) = (7.0, 50);
        let mut acc = Accumulator::new(1, [5.0, 30.0]);
        let mut direct = 0.0;
        for k in 0..n {
            let t = k as f64 * period;
            acc.sample(t, &[0.0], &[0.0], &[a * t]);
            acc.effort_with(&[a * t], Some(&[0.0]), period);
            direct += (a * t) * (a * t) * period;
        }
        let m = acc.effort_metrics();
        assert!((m.int_tau_dot2 - a * a * (n - 1) as f64 * period).abs() < 1e-9);
        let g = m.int_tau_minus_gravity2.expect("gravity given");
        assert!((g - direct).abs() < 1e-15 * direct.max(1.0));
        // without gravity, that term is absent
        let mut acc = Accumulator::new(1, [5.0, 30.0]);
        acc.sample(0.0, &[0.0], &[0.0], &[1.0]);
        acc.effort_with(&[1.0], None, period);
        let m = acc.effort_metrics();
        assert_eq!(m.int_tau_minus_gravity2, None);
        assert!(m.int_tau_dot2.is_nan(), "one sample has no τ̇");
    }

    #[test]
    fn proximity_and_transient_window() {
        let period = 0.5;
        let mut acc = Accumulator::new(2, [1.0, 3.0]);
        // k_a = 1 and 2; margins / k_a: (0.5, 1), (0.05, 0.75), (0.8, 0.02), (1, 1)
        let x1 = [[0.5, 0.0], [0.95, 0.5], [-0.2, -1.96], [0.0, 0.0]];
        for (k, x) in x1.iter().enumerate() {
            acc.barrier(x, &[1.0, 2.0]);
            acc.sample(k as f64 * period, &[x[0], 2.0 * x[0]], &[0.0; 2], &[0.0; 2]);
        }
        let p = acc.proximity_metrics(period);
        assert!((p.min_margin_ratio - 0.02).abs() < 1e-12);
        // two samples have some joint with margin < 10 % of k_a
        assert_eq!(p.near_barrier_s, 2.0 * period);
        assert_eq!(p.near_barrier_fraction, 0.5);
        // t = 0, 0.5 are before the window start 1 s
        let tr = acc.transient_metrics();
        assert_eq!(tr.window, [0.0, 1.0]);
        assert_eq!(tr.samples, 2);
        let r0 = ((0.25 + 0.9025) / 2.0f64).sqrt();
        assert!((tr.rms_e[0] - r0).abs() < 1e-15);
        assert!((tr.rms_e[1] - 2.0 * r0).abs() < 1e-15);
        assert_eq!(tr.max_abs_e, vec![0.95, 1.9]);
        // a window from 0: no transient, absent
        let acc = Accumulator::new(1, [0.0, 3.0]);
        assert!(acc.transient_metrics().rms_e[0].is_nan());
        assert!(acc.proximity_metrics(period).min_margin_ratio.is_nan());
    }
}
