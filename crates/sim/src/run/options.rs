//! The types of a run that the loop and its recorder share: what a run
//! produces ([`RunOutput`]), the options of a closed loop
//! ([`LoopOptions`]) and the stride of the step timing
//! ([`STEP_TIMING_STRIDE`]); re-exported by [`crate::run`].

use control::InputLayout;

use crate::analysis::BoundGains;
use crate::build::NetworkSize;
use crate::config::WeightScheme;
use crate::metrics::{Metrics, Outcome};
use crate::trace::{ApproximationSamples, Trace};

/// The controller's wall-clock time (`compute` + `adapt`) is taken on every
/// `STEP_TIMING_STRIDE`-th sample (`k = 0, 8, 16, …`), so that the two clock
/// reads (≈ 50 ns on the machines of docs/performance.md, 1–2 % of a 7-DOF
/// period) are not paid on every period; the median and 90th percentile of
/// [`Metrics`](crate::Metrics)`::step_time_ns_*` are over those samples.
pub const STEP_TIMING_STRIDE: usize = 8;

/// Everything a run produces.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The recorded time series.
    pub trace: Trace,
    /// Statistics and bounds.
    pub metrics: Metrics,
    /// How the run ended (also in `metrics.outcome`).
    pub outcome: Outcome,
    /// The approximation samples `(Z, F(Z))` (the paper's Fig. 6) when
    /// `output.approximation_samples = true` and the model-dependent
    /// analysis ran (else `None`, with the reason in `metrics.absent`).
    pub approximation: Option<ApproximationSamples>,
    /// Network size.
    pub network: NetworkSize,
    /// Final weights `Ŵ(T)`, column-major (`nodes × n`); empty without a network.
    pub final_weights: Vec<f64>,
}

/// Everything of a closed loop that is not the plant, the controller or the
/// reference. Times in s, angles in rad, per-joint vectors of length `n`.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopOptions {
    /// Run name (`metrics.scenario`).
    pub name: String,
    /// Joint names, model order (`metrics.joints`).
    pub joint_names: Vec<String>,
    /// Network label for `metrics.network` (`"dcrbf"`, `"rbf"`, `"none"` or
    /// any name of a custom controller's approximator).
    pub network: String,
    /// The step (s), > 0, of the weights' RK4 under `WeightScheme::Rk4`;
    /// the scenario's plant RK4 step (the plant's own step is the plant's:
    /// [`Integrated::new`]).
    pub dt: f64,
    /// Controller period (s): an integer multiple (≥ 1) of `dt` (and
    /// accepted by [`Plant::check_period`]); `τ` is held over it.
    pub controller_period: f64,
    /// Controller periods simulated (≥ 1); `periods + 1` samples.
    pub periods: usize,
    /// The requested simulated time `T` (s), named in the metrics' notes
    /// when a statistic has no sample.
    pub duration: f64,
    /// How the adaptive weights are advanced.
    pub weights: WeightScheme,
    /// Barrier `k_a` per joint (rad) for metrics and violations.
    pub ka: Vec<f64>,
    /// Barrier centre `c` per joint (rad): the controller sees `x1 − c`,
    /// `x_d − c`. All 0 for the paper's eq. (6).
    pub centre: Vec<f64>,
    /// `k_c1`, the bound of `|x_d − c|` per joint (rad), Assumption 1.
    pub kc1: Vec<f64>,
    /// Keep every N-th controller sample in the trace (≥ 1).
    pub trace_decimation: usize,
    /// Metrics window `[t0, t1]` (s).
    pub metrics_window: [f64; 2],
    /// Collect the approximation samples `(Z, F(Z))` (the paper's Fig. 6)
    /// every N-th controller sample (≥ 1); `None`: do not collect. Needs
    /// `model_analysis`.
    pub approximation_stride: Option<usize>,
    /// Switch on the model-dependent analysis ([`crate::analysis`]): `V2(0)`,
    /// `λ(M)` and the terms of the bounds report that need them, and the
    /// approximation samples' `F(Z)` (eq. 47), from [`Plant::model`]. Off, or
    /// on with a plant without a model: those are absent and
    /// `Metrics::absent` says why; nothing else of the run changes.
    /// `Simulation::new` switches it on.
    pub model_analysis: bool,
    /// Which `Z` to record when the controller reports no network input.
    pub layout: InputLayout,
    /// Gains for the bounds report; `None` (a custom controller): the report
    /// carries no `p` and no lower bounds of the theorem's sets.
    pub bound_gains: Option<BoundGains>,
}

impl LoopOptions {
    /// Whether controller sample `k` is a trace row: every
    /// [`trace_decimation`](Self::trace_decimation)-th sample, and the run's
    /// `last`.
    pub(crate) fn trace_row(&self, k: usize, last: bool) -> bool {
        k.is_multiple_of(self.trace_decimation) || last
    }
}
