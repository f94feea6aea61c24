//! Run metrics ([`Metrics`]), accumulated over every controller sample, and
//! the ultimate bounds (59)–(60) of Theorem 3.1 as far as they can be
//! computed ([`BoundsReport`], [`ultimate_bounds`]).

use serde::Serialize;

mod bounds;
mod lanes;
mod study;

pub use bounds::{BoundsReport, ultimate_bounds};
pub(crate) use bounds::{omega_e, omega_z};
pub(crate) use lanes::LaneAccumulator;
pub use study::{EffortMetrics, NEAR_BARRIER_FRACTION, ProximityMetrics, TransientMetrics};

/// How a run ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Outcome {
    /// Ran for the whole duration.
    Completed,
    /// The controller refused a sample at or past its barrier
    /// (`control::StepError::BarrierReached`); the run stopped at `t` and the
    /// sample counts as a violation. `x1` is in the controller's coordinates,
    /// `q − c` (the joint position is `x1 + barrier_centre[joint]`).
    BarrierReached {
        /// Time of the refused sample (s).
        t: f64,
        /// 0-based joint index.
        joint: usize,
        /// `x_1` of that joint (rad).
        x1: f64,
        /// The barrier the controller reports (rad).
        ka: f64,
    },
    /// The controller reported a non-finite input or result.
    NonFinite {
        /// Time (s).
        t: f64,
        /// Which quantity.
        what: String,
        /// 0-based joint index.
        joint: usize,
    },
    /// The reference reached the barrier at run time.
    ReferenceOutsideBarrier {
        /// Time (s).
        t: f64,
        /// 0-based joint index.
        joint: usize,
        /// `x_d − c` (rad), the controller's coordinates.
        xd: f64,
        /// `k_a` (rad).
        ka: f64,
    },
    /// The plant state became non-finite during integration (after `t`).
    PlantDiverged {
        /// Start of the controller period in which it happened (s).
        t: f64,
    },
    /// The sampled loop was unstable and the run stopped: it stopped
    /// (barrier reached, non-finite, or plant diverged: `stopped_by`) and
    /// `T·λ_max(M(q)⁻¹K(q))` exceeded [`LAMBDA_DT_LIMIT`](crate::stability::LAMBDA_DT_LIMIT)
    /// (= 2) at a state at or before the stop ([`crate::stability`]): the
    /// velocity gain `K` is too high for the controller period `T`. A run
    /// that stops with the indicator at or below 2 keeps its own outcome.
    Diverged {
        /// Time the run stopped (s), as in `stopped_by`.
        t: f64,
        /// 0-based joint index the stop names (`null` for a plant divergence).
        joint: Option<usize>,
        /// The largest `T·λ_max(M⁻¹K)` over the run (dimensionless, > 2).
        max_lambda_dt: f64,
        /// Plain-language cause and remedy.
        reason: String,
        /// The outcome the run would report without the indicator.
        stopped_by: Box<Outcome>,
    },
}

impl Outcome {
    /// True for [`Outcome::Completed`].
    pub fn is_completed(&self) -> bool {
        matches!(self, Outcome::Completed)
    }
}

/// Accumulators updated at each controller sample (allocation-free).
#[derive(Debug, Clone)]
pub(crate) struct Accumulator {
    n: usize,
    window: [f64; 2],
    pub(crate) samples: u64,
    pub(crate) samples_window: u64,
    pub(crate) sum_e2: Vec<f64>,
    pub(crate) sum_z2: Vec<f64>,
    pub(crate) max_e: Vec<f64>,
    pub(crate) max_z: Vec<f64>,
    pub(crate) sum_e2_w: Vec<f64>,
    pub(crate) sum_z2_w: Vec<f64>,
    pub(crate) max_e_w: Vec<f64>,
    pub(crate) max_z_w: Vec<f64>,
    pub(crate) min_margin: Vec<f64>,
    pub(crate) violations_joint: Vec<u64>,
    pub(crate) violations: u64,
    pub(crate) max_tau: Vec<f64>,
    /// min over samples and joints of `(k_ai − |x_1i − c_i|)/k_ai`.
    pub(crate) min_margin_ratio: f64,
    /// Samples (barrier checks) with some joint within
    /// [`NEAR_BARRIER_FRACTION`] of its barrier.
    pub(crate) near_barrier: u64,
    /// Barrier checks counted.
    pub(crate) barrier_samples: u64,
    /// Transient window `[0, window[0])`: samples, `Σ e²`, max `|e|`.
    pub(crate) samples_transient: u64,
    pub(crate) sum_e2_t: Vec<f64>,
    pub(crate) max_e_t: Vec<f64>,
    /// `Σ_k ‖τ_k‖² T`, `Σ_k ‖τ_k − G(q_k)‖² T`, `Σ_k ‖(τ_k − τ_{k−1})/T‖² T`.
    pub(crate) int_tau2: f64,
    pub(crate) int_tau_g2: f64,
    pub(crate) int_tau_dot2: f64,
    /// False once a sample had no gravity (the plant has no model).
    pub(crate) gravity_known: bool,
    /// `τ` of the previous accepted sample (for `τ̇`); `None` before the first.
    pub(crate) prev_tau: Vec<f64>,
    pub(crate) has_prev_tau: bool,
}

impl Accumulator {
    pub(crate) fn new(n: usize, window: [f64; 2]) -> Self {
        let z = || vec![0.0; n];
        Self {
            n,
            window,
            samples: 0,
            samples_window: 0,
            sum_e2: z(),
            sum_z2: z(),
            max_e: z(),
            max_z: z(),
            sum_e2_w: z(),
            sum_z2_w: z(),
            max_e_w: z(),
            max_z_w: z(),
            min_margin: vec![f64::INFINITY; n],
            violations_joint: vec![0; n],
            violations: 0,
            max_tau: z(),
            min_margin_ratio: f64::INFINITY,
            near_barrier: 0,
            barrier_samples: 0,
            samples_transient: 0,
            sum_e2_t: z(),
            max_e_t: z(),
            int_tau2: 0.0,
            int_tau_g2: 0.0,
            int_tau_dot2: 0.0,
            gravity_known: true,
            prev_tau: z(),
            has_prev_tau: false,
        }
    }

    /// Barrier bookkeeping for one sample's positions relative to the
    /// barrier centre, `x1 − c`.
    pub(crate) fn barrier(&mut self, x1: &[f64], ka: &[f64]) {
        let mut any = false;
        let mut near = false;
        for i in 0..self.n {
            let m = ka[i] - x1[i].abs();
            self.min_margin[i] = self.min_margin[i].min(m);
            let ratio = m / ka[i];
            self.min_margin_ratio = self.min_margin_ratio.min(ratio);
            if ratio < NEAR_BARRIER_FRACTION {
                near = true;
            }
            if m <= 0.0 {
                self.violations_joint[i] += 1;
                any = true;
            }
        }
        self.barrier_samples += 1;
        if near {
            self.near_barrier += 1;
        }
        if any {
            self.violations += 1;
        }
    }

    /// A sample the controller refused at its barrier: counted once.
    pub(crate) fn count_refusal(&mut self, joint: usize, violations_before: u64) {
        if self.violations == violations_before {
            self.violations += 1;
            if joint < self.n {
                self.violations_joint[joint] += 1;
            }
        }
    }

    /// Error/torque bookkeeping for one accepted sample.
    pub(crate) fn sample(&mut self, t: f64, e: &[f64], z: &[f64], tau: &[f64]) {
        self.samples += 1;
        let inw = t >= self.window[0] && t <= self.window[1];
        if inw {
            self.samples_window += 1;
        }
        let intr = t < self.window[0];
        if intr {
            self.samples_transient += 1;
        }
        for i in 0..self.n {
            let (ae, az) = (e[i].abs(), z[i].abs());
            if intr {
                self.sum_e2_t[i] += e[i] * e[i];
                self.max_e_t[i] = self.max_e_t[i].max(ae);
            }
            self.sum_e2[i] += e[i] * e[i];
            self.sum_z2[i] += z[i] * z[i];
            self.max_e[i] = self.max_e[i].max(ae);
            self.max_z[i] = self.max_z[i].max(az);
            self.max_tau[i] = self.max_tau[i].max(tau[i].abs());
            if inw {
                self.sum_e2_w[i] += e[i] * e[i];
                self.sum_z2_w[i] += z[i] * z[i];
                self.max_e_w[i] = self.max_e_w[i].max(ae);
                self.max_z_w[i] = self.max_z_w[i].max(az);
            }
        }
    }
}

/// `v` when it summarises `count > 0` samples, else NaN per joint: a
/// statistic of no sample is absent (`null` in `metrics.json`, with the
/// reason in [`Metrics::absent`]), never the accumulator's start value 0.
pub(crate) fn present(v: &[f64], count: u64) -> Vec<f64> {
    if count == 0 {
        vec![f64::NAN; v.len()]
    } else {
        v.to_vec()
    }
}

/// The minimum barrier margins, NaN (absent) for a joint that had no
/// sample with a finite position (its running minimum is still the start
/// value +∞: the plant diverged, or no sample was taken), with the note that
/// says so for [`Metrics::absent`]; `names` are the joints' names.
pub(crate) fn margin_or_absent(min_margin: &[f64], names: &[String]) -> (Vec<f64>, Option<String>) {
    let missing: Vec<&str> = min_margin
        .iter()
        .zip(names)
        .filter(|(m, _)| m.is_infinite())
        .map(|(_, n)| n.as_str())
        .collect();
    let margins = min_margin
        .iter()
        .map(|&m| if m.is_infinite() { f64::NAN } else { m })
        .collect();
    let note = (!missing.is_empty()).then(|| {
        format!(
            "min_barrier_margin: absent for joint(s) {}: no sample had a finite position (see outcome)",
            missing.join(", ")
        )
    });
    (margins, note)
}

/// Why statistics of a run are absent or cover less than asked: one line
/// per group (`Metrics::absent`). `window` is the scenario's metrics window,
/// `t_end` the time of the last accepted sample, `duration` the scenario's.
pub(crate) fn absent_notes(
    samples: u64,
    samples_window: u64,
    window: [f64; 2],
    t_end: f64,
    duration: f64,
) -> Vec<String> {
    let mut notes = Vec::new();
    if samples == 0 {
        notes.push(
            "rms_e, max_abs_e, rms_z, max_abs_z, max_abs_tau, step_time_ns_*: absent, \
             the controller refused the first sample (see outcome)"
                .to_owned(),
        );
    }
    let [w0, w1] = window;
    if samples_window == 0 {
        let why = if w0 > duration {
            format!("the run lasts {duration} s and the window starts after it")
        } else if w0 > t_end {
            format!("the run stopped at t = {t_end} s, before the window")
        } else {
            "no controller sample falls inside it".to_owned()
        };
        notes.push(format!(
            "rms_e_window, max_abs_e_window, rms_z_window, max_abs_z_window: absent, \
             no sample in the metrics window [{w0}, {w1}] s: {why}"
        ));
    } else if w1 - t_end > 1e-9 * w1.abs().max(1.0) {
        notes.push(format!(
            "*_window: the metrics window [{w0}, {w1}] s extends past the last sample \
             (t = {t_end} s); the statistics cover [{w0}, {t_end}] s ({samples_window} samples)"
        ));
    }
    notes
}

/// Per-joint RMS from sums of squares over `count` samples (NaN for none).
pub(crate) fn rms(sum: &[f64], count: u64) -> Vec<f64> {
    sum.iter()
        .map(|s| {
            if count == 0 {
                f64::NAN
            } else {
                (s / count as f64).sqrt()
            }
        })
        .collect()
}

/// Metrics of a run (per-joint vectors have length n; rad, rad/s, N·m).
/// Errors are statistics over every controller sample, not only the traced
/// ones. Written to `metrics.json` (with provenance).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Metrics {
    /// Scenario name.
    pub scenario: String,
    /// Controller `name()` (e.g. `iblf`).
    pub controller: String,
    /// `dcrbf` | `rbf` | `none`.
    pub network: String,
    /// Regressor length.
    pub nodes: usize,
    /// Adaptive weights (`nodes·n`).
    pub weights: usize,
    /// Joint names (model order).
    pub joints: Vec<String>,
    /// Barrier `k_a` (rad).
    pub ka: Vec<f64>,
    /// Barrier centre `c` (rad): the constraint is `|x1_i − c_i| < k_a,i`
    /// (`x1` = the joint position `q`); all 0 unless the scenario centres it.
    /// Plots draw `c ± k_a`.
    pub barrier_centre: Vec<f64>,
    /// How the run ended.
    pub outcome: Outcome,
    /// Accepted controller samples.
    pub samples: u64,
    /// Why statistics are absent (NaN in memory, `null` in JSON) or cover
    /// less than asked, one line per group; empty when every statistic is
    /// present and covers what its name says.
    pub absent: Vec<String>,
    /// Time of the last accepted sample (s).
    pub t_end: f64,
    /// RMS of `e` over the whole run.
    pub rms_e: Vec<f64>,
    /// max `|e|` over the whole run.
    pub max_abs_e: Vec<f64>,
    /// RMS of `z` over the whole run.
    pub rms_z: Vec<f64>,
    /// max `|z|` over the whole run.
    pub max_abs_z: Vec<f64>,
    /// The metrics window `[t0, t1]` (s), default `[5, 30]`.
    pub window: [f64; 2],
    /// Samples inside the window.
    pub samples_window: u64,
    /// RMS of `e` over the window (NaN when the window holds no sample).
    pub rms_e_window: Vec<f64>,
    /// max `|e|` over the window (NaN when the window holds no sample).
    pub max_abs_e_window: Vec<f64>,
    /// RMS of `z` over the window.
    pub rms_z_window: Vec<f64>,
    /// max `|z|` over the window.
    pub max_abs_z_window: Vec<f64>,
    /// min over samples of `k_ai − |x_1i − c_i|` (rad); ≤ 0 means a violation.
    pub min_barrier_margin: Vec<f64>,
    /// Samples with `|x_1i − c_i| ≥ k_ai`, per joint.
    pub violations_per_joint: Vec<u64>,
    /// Samples with `|x_1i − c_i| ≥ k_ai` for some joint (a refused barrier sample counts).
    pub violations: u64,
    /// max `|τ_i|` (N·m).
    pub max_abs_tau: Vec<f64>,
    /// Effort of the commanded torque (`∫‖τ‖²`, `∫‖τ − G‖²`, `∫‖τ̇‖²`).
    pub effort: EffortMetrics,
    /// Barrier proximity (margin / `k_a`, time near the barrier).
    pub barrier_proximity: ProximityMetrics,
    /// The error over the transient window before `window`.
    pub transient: TransientMetrics,
    /// Theorem 3.1's bounds, as far as computable.
    pub bounds: BoundsReport,
    /// The largest `T·λ_max(M(q)⁻¹K(q))` over `x1(0)`, the trace rows and
    /// the state where the run stopped (dimensionless; `T` the controller
    /// period, `K` the law's velocity gain: [`crate::stability`]); above 2
    /// the sampled loop is unstable. `None` (`null`) when the law declares
    /// no gain or the model-dependent analysis did not run (why: `absent`).
    pub max_lambda_dt: Option<f64>,
    /// The gain `K` and the `λ_max` behind `max_lambda_dt`; `None` (`null`)
    /// with it.
    pub velocity_gain: Option<crate::stability::VelocityGainReport>,
    /// Median wall time of one control step (`compute` + weight update), ns,
    /// over every [`STEP_TIMING_STRIDE`](crate::run::STEP_TIMING_STRIDE)-th
    /// sample. Measured, never asserted; NaN (`null`) with no accepted sample.
    pub step_time_ns_median: f64,
    /// 90th percentile of the same, ns.
    pub step_time_ns_p90: f64,
    /// Wall time of the whole run loop (s).
    pub wall_time_s: f64,
    /// Simulated time / wall time; NaN (`null`) when the wall time is 0.
    pub real_time_factor: f64,
    /// The actuator's statistics; `None` (`null`) when the run has no
    /// actuator model (no `[actuator]` section: the plant received the
    /// commanded τ, and `max_abs_tau` is also what it received).
    pub actuator: Option<ActuatorMetrics>,
    /// Samples whose (true) joint velocity exceeded the URDF's velocity
    /// limit; reported with or without an actuator whenever the model gives
    /// a velocity limit for some joint; `None` (`null`) when it gives none
    /// (or the loop was built without a model's limits).
    pub velocity_limits: Option<VelocityLimitMetrics>,
    /// Statistics of the true tracking error when the controller measured
    /// through a `[sensing]` chain (then `rms_e` etc. above are of the
    /// error the controller computed from its measurement); `None` (`null`)
    /// without `[sensing]` (the controller's error is the true one, up to
    /// the measurement noise).
    pub sensing: Option<SensingMetrics>,
    /// The moving bounds of a `[barrier]` section (issue 28): form, margin
    /// ratio, samples outside; absent (not written) otherwise, and then
    /// `min_barrier_margin` and the violations are against `c ± k_a`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub moving_barrier: Option<crate::barrier::MovingBarrierMetrics>,
}

/// What the actuator did over the run's accepted samples (N·m, s; per-joint
/// vectors of length n). A sample is *saturated* on joint `i` when
/// `|τ_c,i| > L_i`; *rate-limited* when the saturated command was changed
/// by the rate limit. Fractions are of `samples`; NaN (`null`) with no
/// accepted sample.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ActuatorMetrics {
    /// Torque limits `L` (N·m) per joint (`null`: no saturation).
    pub limits: Option<Vec<f64>>,
    /// Torque-rate limits (N·m/s) per joint (`null`: none).
    pub rate_limit: Option<Vec<f64>>,
    /// Lag time constants (s) per joint (`null`: no lag).
    pub time_constant: Option<Vec<f64>>,
    /// Fraction of samples with some joint saturated.
    pub saturated_fraction: f64,
    /// Fraction of samples with joint `i` saturated.
    pub saturated_fraction_per_joint: Vec<f64>,
    /// Longest run of consecutive samples with some joint saturated, times
    /// the controller period (s): the longest interval the arm was driven
    /// at a limit.
    pub longest_saturated_s: f64,
    /// Fraction of samples with some joint rate-limited.
    pub rate_limited_fraction: f64,
    /// Fraction of samples with joint `i` rate-limited.
    pub rate_limited_fraction_per_joint: Vec<f64>,
    /// max `|τ_c,i|` commanded by the controller (N·m).
    pub max_abs_demanded: Vec<f64>,
    /// max `|τ_i|` delivered to the plant (N·m).
    pub max_abs_delivered: Vec<f64>,
}

/// URDF velocity-limit exceedances over the run's accepted samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VelocityLimitMetrics {
    /// The URDF's velocity limit per joint (rad/s or m/s; `null` where the
    /// URDF gives none).
    pub limits: Vec<Option<f64>>,
    /// Samples with `|q̇_i| > limit_i` (true velocity), per joint (`null`
    /// where the joint has no limit).
    pub exceedances_per_joint: Vec<Option<u64>>,
    /// Samples with some joint above its limit.
    pub exceedances: u64,
}

/// The true tracking error `e = q − x_d` (rad) with a `[sensing]` chain.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensingMetrics {
    /// The delay `d` (controller samples).
    pub delay_samples: usize,
    /// Encoder step `Δ = 2π/N` per joint (rad); `null` without quantisation.
    pub encoder_step: Option<Vec<f64>>,
    /// RMS of the true `e` over the run.
    pub rms_e_true: Vec<f64>,
    /// max `|e|` (true) over the run.
    pub max_abs_e_true: Vec<f64>,
    /// RMS of the true `e` over the metrics window (NaN without a sample in it).
    pub rms_e_true_window: Vec<f64>,
}

/// Accumulators of [`ActuatorMetrics`], [`VelocityLimitMetrics`] and
/// [`SensingMetrics`] (allocation-free per sample).
#[derive(Debug, Clone)]
pub(crate) struct DeviceAccumulator {
    n: usize,
    window: [f64; 2],
    pub(crate) samples: u64,
    pub(crate) samples_window: u64,
    pub(crate) saturated_any: u64,
    pub(crate) saturated: Vec<u64>,
    pub(crate) rate_limited_any: u64,
    pub(crate) rate_limited: Vec<u64>,
    pub(crate) run: u64,
    pub(crate) longest_run: u64,
    pub(crate) max_demanded: Vec<f64>,
    pub(crate) max_delivered: Vec<f64>,
    pub(crate) vel_limits: Vec<Option<f64>>,
    pub(crate) vel_exceed: Vec<u64>,
    pub(crate) vel_exceed_any: u64,
    pub(crate) sum_e2: Vec<f64>,
    pub(crate) max_e: Vec<f64>,
    pub(crate) sum_e2_w: Vec<f64>,
}

impl DeviceAccumulator {
    pub(crate) fn new(n: usize, window: [f64; 2], vel_limits: Vec<Option<f64>>) -> Self {
        let z = || vec![0.0; n];
        Self {
            n,
            window,
            samples: 0,
            samples_window: 0,
            saturated_any: 0,
            saturated: vec![0; n],
            rate_limited_any: 0,
            rate_limited: vec![0; n],
            run: 0,
            longest_run: 0,
            max_demanded: z(),
            max_delivered: z(),
            vel_limits,
            vel_exceed: vec![0; n],
            vel_exceed_any: 0,
            sum_e2: z(),
            max_e: z(),
            sum_e2_w: z(),
        }
    }

    /// One accepted sample at `t`: true `q̇` against the velocity limits and
    /// the true error `q − x_d`.
    pub(crate) fn state(&mut self, t: f64, qd: &[f64], q: &[f64], xd: &[f64]) {
        self.samples += 1;
        let inw = t >= self.window[0] && t <= self.window[1];
        if inw {
            self.samples_window += 1;
        }
        let mut any = false;
        for i in 0..self.n {
            if let Some(v) = self.vel_limits.get(i).copied().flatten()
                && qd[i].abs() > v
            {
                self.vel_exceed[i] += 1;
                any = true;
            }
            let e = q[i] - xd[i];
            self.sum_e2[i] += e * e;
            self.max_e[i] = self.max_e[i].max(e.abs());
            if inw {
                self.sum_e2_w[i] += e * e;
            }
        }
        if any {
            self.vel_exceed_any += 1;
        }
    }

    /// One accepted sample's actuator: commanded and delivered τ, flags.
    pub(crate) fn actuator(
        &mut self,
        demanded: &[f64],
        delivered: &[f64],
        saturated: &[bool],
        rate_limited: &[bool],
    ) {
        let (mut sat, mut rate) = (false, false);
        for i in 0..self.n {
            self.max_demanded[i] = self.max_demanded[i].max(demanded[i].abs());
            self.max_delivered[i] = self.max_delivered[i].max(delivered[i].abs());
            if saturated[i] {
                self.saturated[i] += 1;
                sat = true;
            }
            if rate_limited[i] {
                self.rate_limited[i] += 1;
                rate = true;
            }
        }
        if sat {
            self.saturated_any += 1;
            self.run += 1;
            self.longest_run = self.longest_run.max(self.run);
        } else {
            self.run = 0;
        }
        if rate {
            self.rate_limited_any += 1;
        }
    }

    fn fraction(&self, count: u64) -> f64 {
        if self.samples == 0 {
            f64::NAN
        } else {
            count as f64 / self.samples as f64
        }
    }

    /// The actuator's metrics; `period` is the controller period (s).
    pub(crate) fn actuator_metrics(
        &self,
        a: &crate::actuator::Actuator,
        period: f64,
    ) -> ActuatorMetrics {
        ActuatorMetrics {
            limits: a.limits().map(<[f64]>::to_vec),
            rate_limit: a.rate_limits(),
            time_constant: a.time_constants().map(<[f64]>::to_vec),
            saturated_fraction: self.fraction(self.saturated_any),
            saturated_fraction_per_joint: self
                .saturated
                .iter()
                .map(|c| self.fraction(*c))
                .collect(),
            longest_saturated_s: self.longest_run as f64 * period,
            rate_limited_fraction: self.fraction(self.rate_limited_any),
            rate_limited_fraction_per_joint: self
                .rate_limited
                .iter()
                .map(|c| self.fraction(*c))
                .collect(),
            max_abs_demanded: present(&self.max_demanded, self.samples),
            max_abs_delivered: present(&self.max_delivered, self.samples),
        }
    }

    /// The velocity-limit exceedances; `None` when no joint has a limit.
    pub(crate) fn velocity_metrics(&self) -> Option<VelocityLimitMetrics> {
        self.vel_limits
            .iter()
            .any(Option::is_some)
            .then(|| VelocityLimitMetrics {
                limits: self.vel_limits.clone(),
                exceedances_per_joint: self
                    .vel_limits
                    .iter()
                    .zip(&self.vel_exceed)
                    .map(|(l, c)| l.map(|_| *c))
                    .collect(),
                exceedances: self.vel_exceed_any,
            })
    }

    /// The true-error statistics of a run with `[sensing]`.
    pub(crate) fn sensing_metrics(&self, s: &crate::sensing::Sensing) -> SensingMetrics {
        let step = s.encoder_step();
        SensingMetrics {
            delay_samples: s.delay_samples(),
            encoder_step: (!step.is_empty()).then(|| step.to_vec()),
            rms_e_true: rms(&self.sum_e2, self.samples),
            max_abs_e_true: present(&self.max_e, self.samples),
            rms_e_true_window: rms(&self.sum_e2_w, self.samples_window),
        }
    }
}

impl Metrics {
    /// Records the wall time (s) of the loop that stepped the run:
    /// `wall_time_s`, and `real_time_factor = t_end / wall` (NaN when the
    /// wall time is 0). A caller that drives a [`crate::Simulation`] itself
    /// times its own loop and calls this after `finish`.
    pub fn set_wall_time(&mut self, wall_s: f64) {
        self.wall_time_s = wall_s;
        self.real_time_factor = if wall_s > 0.0 {
            self.t_end / wall_s
        } else {
            f64::NAN
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accumulator_matches_direct_statistics() {
        let mut acc = Accumulator::new(1, [1.0, 2.0]);
        let es = [0.5, -1.0, 0.25, 2.0];
        let ts = [0.0, 1.0, 1.5, 3.0];
        for (t, e) in ts.iter().zip(es) {
            acc.sample(*t, &[e], &[2.0 * e], &[-3.0 * e]);
            acc.barrier(&[e], &[1.0]);
        }
        let all = ((0.25 + 1.0 + 0.0625 + 4.0) / 4.0f64).sqrt();
        assert!((rms(&acc.sum_e2, acc.samples)[0] - all).abs() < 1e-15);
        let in_window = ((1.0 + 0.0625) / 2.0f64).sqrt();
        assert!((rms(&acc.sum_e2_w, acc.samples_window)[0] - in_window).abs() < 1e-15);
        assert_eq!(acc.max_e, vec![2.0]);
        assert_eq!(acc.max_e_w, vec![1.0]);
        assert_eq!(acc.max_z_w, vec![2.0]);
        assert_eq!(acc.max_tau, vec![6.0]);
        // |x1| ≥ 1 at e = −1 and e = 2.
        assert_eq!(acc.violations, 2);
        assert_eq!(acc.min_margin, vec![-1.0]);
    }

    #[test]
    fn a_margin_without_a_finite_sample_is_absent_with_a_reason() {
        let names = vec!["j1".to_owned(), "j2".to_owned()];
        // j1 saw a finite position, j2 only NaN ones (min(∞, NaN) = ∞)
        let (m, note) = margin_or_absent(&[0.25, f64::INFINITY], &names);
        assert_eq!(m[0], 0.25);
        assert!(m[1].is_nan());
        let note = note.expect("a reason");
        assert!(
            note.starts_with("min_barrier_margin") && note.contains("j2") && !note.contains("j1"),
            "{note}"
        );
        let (m, note) = margin_or_absent(&[0.25, -0.5], &names);
        assert_eq!(m, vec![0.25, -0.5]);
        assert!(note.is_none());
    }

    #[test]
    fn empty_statistics_are_absent_with_a_reason() {
        let acc = Accumulator::new(2, [5.0, 30.0]);
        assert!(
            present(&acc.max_e_w, acc.samples_window)
                .iter()
                .all(|x| x.is_nan())
        );
        assert_eq!(present(&[1.0, 2.0], 3), [1.0, 2.0]);
        // A 0.5 s run and the default window: absent, because it starts later.
        let n = absent_notes(501, 0, [5.0, 30.0], 0.5, 0.5);
        assert_eq!(n.len(), 1);
        assert!(
            n[0].contains("max_abs_e_window") && n[0].contains("starts after"),
            "{n:?}"
        );
        // Stopped at 2 s, before the window.
        let n = absent_notes(2001, 0, [5.0, 30.0], 2.0, 30.0);
        assert!(n[0].contains("stopped at t = 2 s"), "{n:?}");
        // A window past the end is said to be clipped.
        let n = absent_notes(20001, 15001, [5.0, 30.0], 20.0, 20.0);
        assert!(n[0].contains("cover [5, 20] s"), "{n:?}");
        assert!(absent_notes(30001, 25001, [5.0, 30.0], 30.0, 30.0).is_empty());
        assert_eq!(absent_notes(0, 0, [0.0, 1.0], 0.0, 1.0).len(), 2);
    }
}
