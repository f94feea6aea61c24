//! The sweep's shared types: its options ([`SweepOptions`]), one run's
//! record ([`RunRecord`], [`Status`], [`RunMetrics`]; a line of the
//! journal), a combination's summary ([`ComboSummary`]), how the runs were
//! executed ([`RunInfo`]) and the result ([`SweepResult`]). Types only, used by the plan, the journal, the
//! outputs and the rayon backend alike.

use serde::{Deserialize, Deserializer, Serialize};
use std::path::PathBuf;

/// Options of [`crate::sweep::sweep`] (and of every backend: [`crate::sweep::SweepPlan`]
/// is counted from them).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOptions {
    /// The scenario file (TOML, docs/scenario-format.md). Default the
    /// paper's `models/xia2019-2link/paper-dcrbf.toml` (relative to the
    /// current directory: the workspace root).
    pub scenario: PathBuf,
    /// Number of noise seeds per value combination (≥ 1). Default 1.
    pub seeds: u64,
    /// First seed; default: the scenario's `seed`.
    pub first_seed: Option<u64>,
    /// `key=v1,v2,…`: a dotted key path into the scenario TOML and its values
    /// (e.g. `disturbance.noise_sigma=0,0.1,0.5`,
    /// `robot.payloads.0.mass=0,1,2`). Several make a Cartesian product.
    /// Default none (the seeds alone).
    pub vary: Vec<String>,
    /// Override the scenario's `duration` (s) in every run. Default none.
    pub duration: Option<f64>,
    /// Output directory; default `out/sweep/<scenario name>` (relative to
    /// the current directory).
    pub out: Option<PathBuf>,
    /// Largest number of runs (combinations × seeds) accepted. Default (and
    /// the runner's) [`sim::limits::DEFAULT_MAX_SWEEP_RUNS`].
    pub max_runs: u64,
    /// The engine the runs go through; default [`Engine::Batched`]. The
    /// records are the same with either (only `real_time_factor`, a
    /// timing, differs), so it is not part of the plan's hash.
    pub engine: Engine,
}

/// Which simulation engine runs a sweep's runs.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Engine {
    /// [`sim::batch::BatchSimulation`]: the runs of a batch that share a
    /// structure ([`sim::batch::Structure`]) step in lockstep groups of
    /// [`control::batch::LANES`]; the others, and the runs whose scenario
    /// has a feature the batched loop does not cover
    /// ([`sim::batch::fallback_reason`]), run one at a time.
    #[default]
    Batched,
    /// [`sim::run`] for every run, one at a time.
    Single,
}

impl std::str::FromStr for Engine {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "batched" => Ok(Self::Batched),
            "single" => Ok(Self::Single),
            _ => Err(format!("engine {s:?}: expected \"batched\" or \"single\"")),
        }
    }
}

impl Default for SweepOptions {
    fn default() -> Self {
        Self {
            scenario: PathBuf::from("models/xia2019-2link/paper-dcrbf.toml"),
            seeds: 1,
            first_seed: None,
            vary: Vec::new(),
            duration: None,
            out: None,
            max_runs: sim::limits::DEFAULT_MAX_SWEEP_RUNS,
            engine: Engine::Batched,
        }
    }
}

/// What [`crate::sweep::sweep`] ran and wrote.
#[derive(Debug, Clone)]
pub struct SweepResult {
    /// The output directory.
    pub out: PathBuf,
    /// `summary.md`'s text.
    pub markdown: String,
    /// Per value combination.
    pub summaries: Vec<ComboSummary>,
    /// Every run.
    pub records: Vec<RunRecord>,
    /// Wall time of the runs (s).
    pub wall_s: f64,
}

/// One run's result (a line of the journal; JSON with `null` for NaN).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RunRecord {
    /// Index of the value combination.
    pub combo: usize,
    /// Noise seed.
    pub seed: u64,
    /// `completed`, `stopped` (barrier / divergence / reference), `failed`.
    pub status: Status,
    /// The outcome or error text (empty for a completed run).
    pub message: String,
    /// Per-joint metrics (absent for a failed run).
    pub metrics: Option<RunMetrics>,
}

impl RunRecord {
    /// The first of the run's metrics that is null (NaN) while the record
    /// gives no reason (an empty `message`), e.g. `"min_barrier_margin[1]"`;
    /// `None` when every null is explained or there is none. A sweep always
    /// writes the reason (the absent notes of a completed run, the outcome
    /// of a stopped one); `real_time_factor`, a timing, is not checked.
    pub fn unexplained_null(&self) -> Option<String> {
        let m = self.metrics.as_ref()?;
        if !self.message.trim().is_empty() {
            return None;
        }
        [
            ("rms_e_window", &m.rms_e_window),
            ("max_abs_e_window", &m.max_abs_e_window),
            ("min_barrier_margin", &m.min_barrier_margin),
        ]
        .into_iter()
        .find_map(|(name, v)| {
            v.iter()
                .position(|x| x.is_nan())
                .map(|i| format!("{name}[{i}]"))
        })
    }
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Ran the whole duration.
    Completed,
    /// Stopped early by the simulation (barrier refused, plant diverged, …).
    Stopped,
    /// Could not be set up, or panicked: no metrics.
    Failed,
}

/// The metrics a sweep keeps from [`sim::Metrics`]. Every field but
/// `real_time_factor` (a timing) is a function of the run's scenario,
/// values and seed alone, equal bit for bit on every backend.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RunMetrics {
    /// RMS of `e` over the metrics window, per joint (rad); NaN (JSON null)
    /// when the window holds no sample.
    #[serde(deserialize_with = "nan_vec")]
    pub rms_e_window: Vec<f64>,
    /// max `|e|` over the metrics window, per joint (rad).
    #[serde(deserialize_with = "nan_vec")]
    pub max_abs_e_window: Vec<f64>,
    /// Samples with `|x_1i| ≥ k_ai` for some joint.
    pub violations: u64,
    /// min `k_ai − |x_1i|`, per joint (rad).
    #[serde(deserialize_with = "nan_vec")]
    pub min_barrier_margin: Vec<f64>,
    /// Simulated time / wall time.
    #[serde(deserialize_with = "nan_f64")]
    pub real_time_factor: f64,
}

/// JSON `null` (serde_json's NaN and infinities) read back as NaN.
fn nan_vec<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    let v: Vec<Option<f64>> = Vec::deserialize(d)?;
    Ok(v.into_iter().map(|x| x.unwrap_or(f64::NAN)).collect())
}

/// JSON `null` read back as NaN.
fn nan_f64<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Summary of one value combination.
#[derive(Debug, Clone, Serialize)]
pub struct ComboSummary {
    /// `(key, value)` of every varied key.
    pub values: Vec<(String, String)>,
    /// Runs (= seeds).
    pub runs: usize,
    /// Runs that ran the whole duration.
    pub completed: usize,
    /// Runs stopped early by the simulation.
    pub stopped: usize,
    /// Runs that failed (no metrics).
    pub failed: usize,
    /// Mean over runs with metrics of the window RMS error, per joint (rad).
    pub rms_e_window_mean: Vec<f64>,
    /// Max over runs of the window RMS error, per joint (rad).
    pub rms_e_window_max: Vec<f64>,
    /// Max over runs of max `|e|` in the window, per joint (rad).
    pub max_abs_e_window_max: Vec<f64>,
    /// Sum over runs of the violation samples.
    pub violations_total: u64,
    /// Min over runs of the minimum barrier margin, per joint (rad).
    pub min_barrier_margin: Vec<f64>,
    /// `(seed, status, message)` of every run that did not complete.
    pub not_completed: Vec<(u64, Status, String)>,
}

/// How a set of runs was executed, for the summary's heading and
/// `summary.json` (`backend`, `workers`, `wall_time_s`).
#[derive(Debug, Clone, PartialEq)]
pub struct RunInfo {
    /// `local` (rayon) or `ray`.
    pub backend: String,
    /// Worker threads (local) or CPUs of the Ray cluster.
    pub workers: usize,
    /// Wall time of this session's runs (s); a resumed sweep counts only
    /// the runs it ran.
    pub wall_s: f64,
}
