//! A Monte Carlo over noise seeds × scenario values ([`sweep`]; the runner's
//! `cargo xtask sweep SCENARIO.toml --seeds N [--vary key=v1,v2,…]…`).
//!
//! Every combination of the `--vary` values (dotted key paths into the
//! scenario's TOML, see [`crate::sweep_vary`]) is validated up front by
//! [`sim::Scenario::from_toml_value`], so a bad key or value stops the sweep
//! before anything runs, with the scenario parser's message. Each
//! combination then runs with seeds `s₀, s₀+1, …, s₀+N−1` (`s₀` = the file's
//! `seed` unless `first_seed` is given), all runs in parallel with rayon,
//! with an optional progress callback. A run whose setup fails or that
//! panics is recorded with its seed, values and message, and never aborts the
//! sweep; a run that stops at a barrier (or diverges) is recorded with its
//! outcome and counted in the violations.
//!
//! The engine is split so that other backends share it: [`SweepPlan`]
//! (`sweep_plan`) is the counted, canonical run list and runs any part of
//! it; [`SweepSession`] (`sweep_journal`) owns the output folder, journals
//! finished runs (`journal.jsonl`, for [`SweepControl::resume`]) and writes
//! the outputs from records gathered in any order. [`sweep_with`] is the
//! rayon backend; the Python package's Ray backend drives the same plan and
//! session from a cluster. Runs are listed in canonical order (combination,
//! then seed) in every output.
//!
//! Outputs (each written atomically, in [`SweepOptions::out`]; the folder is
//! replaced as a whole):
//! * `summary.md`, `summary.json` — per value combination: runs, completed,
//!   failed, mean and max over seeds of the RMS tracking error `e` over the
//!   scenario's metrics window (per joint), max `|e|` in the window, total
//!   violation samples, the minimum barrier margin `k_a − |x_1|` (per joint),
//!   and every failure;
//! * `runs.csv` — one row per run;
//! * `sweep.png`, `sweep.svg` — RMS error and minimum margin of every run
//!   against the varied value (or the combination index), with the means;
//! * `journal.jsonl` — the finished runs, one JSON line each.
//!
//! Fig. 6 sample collection is switched off in the swept scenarios (it only
//! feeds an output the sweep does not write; it does not change a trajectory).

use anyhow::Context as _;
use plot::log::{Panel, Series, write_panels};
use rayon::prelude::*;
use serde::{Deserialize, Deserializer, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Instant;

pub use crate::sweep_journal::{Interrupted, RunInfo, SweepSession};
pub use crate::sweep_plan::{PlanSpec, SweepPlan};
use crate::sweep_vary::{Vary, label};

/// Options of [`sweep`].
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOptions {
    /// The scenario file (TOML, docs/scenario-format.md).
    pub scenario: PathBuf,
    /// Number of noise seeds per value combination (≥ 1).
    pub seeds: u64,
    /// First seed; default: the scenario's `seed`.
    pub first_seed: Option<u64>,
    /// `key=v1,v2,…`: a dotted key path into the scenario TOML and its values
    /// (e.g. `disturbance.noise_sigma=0,0.1,0.5`,
    /// `robot.payloads.0.mass=0,1,2`). Several make a Cartesian product.
    pub vary: Vec<String>,
    /// Override the scenario's `duration` (s) in every run.
    pub duration: Option<f64>,
    /// Output directory; default `out/sweep/<scenario name>` (relative to
    /// the current directory).
    pub out: Option<PathBuf>,
    /// Largest number of runs (combinations × seeds) accepted (the runner's
    /// default: `sim::limits::DEFAULT_MAX_SWEEP_RUNS`).
    pub max_runs: u64,
}

/// What [`sweep`] ran and wrote.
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

/// What a caller may add to a [`sweep`]: resume from the journal, a
/// cancellation flag, progress, the worker threads. The default is a plain
/// sweep (no resume, never cancelled, no progress, rayon's global pool).
#[derive(Default, Clone, Copy)]
pub struct SweepControl<'a> {
    /// Skip the runs the output folder's journal holds
    /// ([`crate::sweep_journal`]); a journal of another plan is refused.
    pub resume: bool,
    /// Checked before each run starts: once set, no new run starts, the
    /// runs in flight finish and are journaled, and the sweep returns
    /// [`crate::sweep_journal::Interrupted`].
    pub cancel: Option<&'a AtomicBool>,
    /// `progress("sweep", runs done, total runs)`, called as runs end
    /// (runs resumed from the journal count as done).
    pub progress: Option<crate::Progress<'a>>,
    /// Worker threads; default rayon's global pool (one per core).
    pub jobs: Option<usize>,
}

/// Validates every combination, runs them all (in parallel) and writes the
/// outputs. `progress("sweep", runs done, total runs)` is called as runs end.
/// Same as [`sweep_with`] with only `progress` set.
///
/// # Errors
/// `seeds = 0`, an unreadable scenario, a bad `vary`, too many runs or an
/// invalid combination (before anything runs), or a failed write. A run that
/// fails is recorded, not an error.
pub fn sweep(
    args: &SweepOptions,
    progress: Option<crate::Progress<'_>>,
) -> anyhow::Result<SweepResult> {
    sweep_with(
        args,
        &SweepControl {
            progress,
            ..SweepControl::default()
        },
    )
}

/// [`sweep`] with the options of [`SweepControl`]: the plan
/// ([`SweepPlan`]) is counted and every combination validated, the output
/// folder is checked and its journal opened ([`SweepSession`]), the pending
/// runs run in parallel (rayon) and are journaled as they end, and the
/// outputs are written in canonical order.
///
/// # Errors
/// As [`sweep`]; [`crate::sweep_journal::Interrupted`] when cancelled; a
/// journal of another plan with `resume`.
pub fn sweep_with(args: &SweepOptions, ctl: &SweepControl<'_>) -> anyhow::Result<SweepResult> {
    let plan = Arc::new(SweepPlan::new(PlanSpec::from_options(args)?)?);
    // Validate every combination before running anything.
    plan.validate_all()?;
    let out = args.out.clone().unwrap_or_else(|| plan.default_out());
    // The output folder is checked before the runs and replaced as a whole.
    let session = SweepSession::begin(Arc::clone(&plan), &out, ctl.resume)?;
    let pending = session.pending();
    let total = plan.total();
    let finished = AtomicU64::new(session.done());
    let session = Mutex::new(session);
    let failure: Mutex<Option<anyhow::Error>> = Mutex::new(None);
    let stop = AtomicBool::new(false);
    let t0 = Instant::now();
    let work = || {
        pending.par_iter().for_each(|&i| {
            let cancelled = ctl.cancel.is_some_and(|c| c.load(Ordering::Relaxed));
            if cancelled || stop.load(Ordering::Relaxed) {
                return;
            }
            let res = plan.run(i).and_then(|r| lock(&session).record(r));
            if let Err(e) = res {
                stop.store(true, Ordering::Relaxed);
                lock(&failure).get_or_insert(e);
                return;
            }
            let k = finished.fetch_add(1, Ordering::Relaxed) + 1;
            if let Some(p) = ctl.progress {
                p("sweep", k, total);
            }
        });
    };
    let workers = match ctl.jobs {
        Some(j) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(j)
                .build()
                .context("creating the sweep's thread pool")?;
            pool.install(work);
            j
        }
        None => {
            work();
            rayon::current_num_threads()
        }
    };
    let wall = t0.elapsed().as_secs_f64();
    if let Some(e) = failure.into_inner().unwrap_or_else(PoisonError::into_inner) {
        return Err(e);
    }
    let session = session.into_inner().unwrap_or_else(PoisonError::into_inner);
    session.finish(&RunInfo {
        backend: "local".into(),
        workers,
        wall_s: wall,
    })
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Writes `summary.md`, `summary.json`, `runs.csv` and `sweep.{png,svg}`
/// of `records` (every run of `plan`, in canonical order) into `dir`;
/// returns the Markdown and the per-combination summaries.
///
/// # Errors
/// A failed write.
pub(crate) fn write_outputs(
    dir: &Path,
    plan: &SweepPlan,
    records: &[RunRecord],
    info: &RunInfo,
) -> anyhow::Result<(String, Vec<ComboSummary>)> {
    let varies = plan.varies();
    let combos: Vec<Vec<usize>> = (0..plan.combinations())
        .map(|c| plan.combo_values(c))
        .collect();
    // Records are sorted by combination: each one's runs are contiguous.
    let groups = by_combo(records, combos.len());
    let summaries: Vec<ComboSummary> = combos
        .iter()
        .enumerate()
        .map(|(i, c)| summarise(varies, c, i, groups[i]))
        .collect();
    let joints = plan.joints();
    let source = &plan.spec().source;
    let sinfo = SweepInfo {
        name: plan.name(),
        source,
        joints,
        seeds: plan.seeds(),
        first_seed: plan.first_seed(),
        wall: info.wall_s,
        backend: &info.backend,
        workers: info.workers,
    };
    let md = markdown(&sinfo, varies, &summaries);
    plot::atomic::write(&dir.join("summary.md"), md.as_bytes())?;
    let base = &plan.spec().base_dir;
    let json = serde_json::json!({
        "scenario": source,
        "name": plan.name(),
        "seeds": plan.seeds(),
        "first_seed": plan.first_seed(),
        "vary": varies.iter().map(|v| serde_json::json!({"key": v.key, "values": v.values.iter().map(label).collect::<Vec<_>>()})).collect::<Vec<_>>(),
        "joints": joints,
        "plan_hash": plan.hash(),
        "backend": info.backend,
        "wall_time_s": info.wall_s,
        "threads": info.workers,
        "provenance": {
            "neurobarrier_version": env!("CARGO_PKG_VERSION"),
            "git_commit": sim::output::git_commit(base),
            "git_dirty": sim::output::git_dirty(base),
        },
        "combinations": summaries,
        "runs": records,
    });
    plot::atomic::write(
        &dir.join("summary.json"),
        (serde_json::to_string_pretty(&json)? + "\n").as_bytes(),
    )?;
    plot::atomic::write(
        &dir.join("runs.csv"),
        runs_csv(varies, &combos, records, joints.len()).as_bytes(),
    )?;
    plot(dir, varies, &combos, &groups, joints)?;
    Ok((md, summaries))
}

/// The runs of each combination, as slices of the canonically sorted records.
fn by_combo(records: &[RunRecord], n: usize) -> Vec<&[RunRecord]> {
    let mut out = Vec::with_capacity(n);
    let mut rest = records;
    for c in 0..n {
        let k = rest.iter().take_while(|r| r.combo == c).count();
        let (head, tail) = rest.split_at(k);
        out.push(head);
        rest = tail;
    }
    out
}

/// Aggregates the runs of combination `index`.
pub fn summarise(
    varies: &[Vary],
    c: &[usize],
    index: usize,
    records: &[RunRecord],
) -> ComboSummary {
    let runs: Vec<&RunRecord> = records.iter().filter(|r| r.combo == index).collect();
    let with: Vec<&RunMetrics> = runs.iter().filter_map(|r| r.metrics.as_ref()).collect();
    let n = with.first().map_or(0, |m| m.rms_e_window.len());
    // Aggregates over the runs' finite values; NaN when there are none.
    let per_joint = |f: &dyn Fn(&RunMetrics, usize) -> f64, agg: fn(&[f64]) -> f64| -> Vec<f64> {
        (0..n)
            .map(|j| {
                let v: Vec<f64> = with
                    .iter()
                    .map(|m| f(m, j))
                    .filter(|x| x.is_finite())
                    .collect();
                if v.is_empty() { f64::NAN } else { agg(&v) }
            })
            .collect()
    };
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let max = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    ComboSummary {
        values: varies
            .iter()
            .zip(c)
            .map(|(v, &i)| (v.key.clone(), label(&v.values[i])))
            .collect(),
        runs: runs.len(),
        completed: runs
            .iter()
            .filter(|r| r.status == Status::Completed)
            .count(),
        stopped: runs.iter().filter(|r| r.status == Status::Stopped).count(),
        failed: runs.iter().filter(|r| r.status == Status::Failed).count(),
        rms_e_window_mean: per_joint(&|m, j| m.rms_e_window[j], mean),
        rms_e_window_max: per_joint(&|m, j| m.rms_e_window[j], max),
        max_abs_e_window_max: per_joint(&|m, j| m.max_abs_e_window[j], max),
        violations_total: with.iter().map(|m| m.violations).sum(),
        min_barrier_margin: per_joint(&|m, j| m.min_barrier_margin[j], min),
        not_completed: runs
            .iter()
            .filter(|r| r.status != Status::Completed)
            .map(|r| (r.seed, r.status, r.message.clone()))
            .collect(),
    }
}

fn vec_fmt(v: &[f64]) -> String {
    if v.is_empty() {
        return "—".into();
    }
    v.iter()
        .map(|x| {
            if x.is_finite() {
                format!("{x:.4}")
            } else {
                "—".into()
            }
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// What the summary's heading states about a sweep.
struct SweepInfo<'a> {
    name: &'a str,
    source: &'a str,
    joints: &'a [String],
    seeds: u64,
    first_seed: u64,
    /// Wall time of all runs, s.
    wall: f64,
    /// `local` or `ray`.
    backend: &'a str,
    /// Threads (local) or CPUs (Ray).
    workers: usize,
}

fn markdown(info: &SweepInfo<'_>, varies: &[Vary], sums: &[ComboSummary]) -> String {
    let SweepInfo {
        name,
        source,
        joints,
        seeds,
        first_seed,
        wall,
        backend,
        workers,
    } = *info;
    let on = if backend == "local" {
        format!("{workers} threads")
    } else {
        format!("{backend} ({workers} CPUs)")
    };
    let mut s = format!(
        "# Sweep: {name}\n\nScenario `{source}`; {seeds} seeds per combination ({first_seed}…{}); {} runs in {wall:.1} s wall on {on}.\nPer-joint values are listed in joint order ({}); e over the scenario's metrics window.\n\n",
        first_seed.wrapping_add(seeds - 1),
        sums.iter().map(|c| c.runs).sum::<usize>(),
        joints.join(", ")
    );
    let keys: Vec<&str> = varies.iter().map(|v| v.key.as_str()).collect();
    s += "| ";
    for k in &keys {
        s += &format!("`{k}` | ");
    }
    s += "runs | completed | stopped | failed | mean RMS e (rad) | max RMS e (rad) | max \\|e\\| (rad) | violations | min margin (rad) |\n|";
    for _ in 0..keys.len() + 9 {
        s += "---|";
    }
    s += "\n";
    for c in sums {
        s += "| ";
        for (_, v) in &c.values {
            s += &format!("{v} | ");
        }
        s += &format!(
            "{} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            c.runs,
            c.completed,
            c.stopped,
            c.failed,
            vec_fmt(&c.rms_e_window_mean),
            vec_fmt(&c.rms_e_window_max),
            vec_fmt(&c.max_abs_e_window_max),
            c.violations_total,
            vec_fmt(&c.min_barrier_margin)
        );
    }
    let bad: Vec<_> = sums
        .iter()
        .flat_map(|c| c.not_completed.iter().map(move |f| (c, f)))
        .collect();
    if !bad.is_empty() {
        s += "\n## Runs that did not complete\n\n";
        for (c, (seed, status, msg)) in bad {
            let vals = c
                .values
                .iter()
                .map(|(k, v)| format!("{k} = {v}"))
                .collect::<Vec<_>>()
                .join(", ");
            s += &format!(
                "- seed {seed} ({}) {status:?}: {msg}\n",
                if vals.is_empty() {
                    "no varied key".into()
                } else {
                    vals
                }
            );
        }
    }
    s
}

/// Quotes a CSV field when it needs it.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A number for `runs.csv`: an absent (non-finite) value is an empty cell.
fn csv_num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:e}")
    } else {
        String::new()
    }
}

fn runs_csv(varies: &[Vary], combos: &[Vec<usize>], records: &[RunRecord], n: usize) -> String {
    let mut h: Vec<String> = vec!["combo".into()];
    h.extend(varies.iter().map(|v| v.key.clone()));
    h.extend(["seed".into(), "status".into()]);
    for name in ["rms_e_window", "max_abs_e_window", "min_barrier_margin"] {
        h.extend((0..n).map(|j| format!("{name}_{j}")));
    }
    h.extend([
        "violations".into(),
        "real_time_factor".into(),
        "message".into(),
    ]);
    let mut s = h.iter().map(|x| csv_field(x)).collect::<Vec<_>>().join(",") + "\n";
    for r in records {
        let mut row: Vec<String> = vec![r.combo.to_string()];
        row.extend(
            varies
                .iter()
                .zip(&combos[r.combo])
                .map(|(v, &i)| label(&v.values[i])),
        );
        row.push(r.seed.to_string());
        row.push(format!("{:?}", r.status).to_lowercase());
        match &r.metrics {
            Some(m) => {
                for v in [&m.rms_e_window, &m.max_abs_e_window, &m.min_barrier_margin] {
                    row.extend(v.iter().map(|x| csv_num(*x)));
                }
                row.push(m.violations.to_string());
                row.push(csv_num(m.real_time_factor));
            }
            None => row.extend(std::iter::repeat_n(String::new(), 3 * n + 2)),
        }
        row.push(r.message.clone());
        s += &(row
            .iter()
            .map(|x| csv_field(x))
            .collect::<Vec<_>>()
            .join(",")
            + "\n");
    }
    s
}

/// x of combination `c`: the varied value when exactly one numeric key is
/// varied, else the combination index.
fn combo_x(varies: &[Vary], c: &[usize], index: usize) -> f64 {
    if let ([v], [i]) = (varies, c) {
        match &v.values[*i] {
            toml::Value::Float(f) => return *f,
            toml::Value::Integer(k) => return *k as f64,
            _ => {}
        }
    }
    index as f64
}

fn plot(
    dir: &Path,
    varies: &[Vary],
    combos: &[Vec<usize>],
    groups: &[&[RunRecord]],
    joints: &[String],
) -> anyhow::Result<()> {
    let records = || groups.iter().flat_map(|g| g.iter());
    let numeric = varies.len() == 1
        && combos.iter().all(|c| {
            matches!(
                varies[0].values[c[0]],
                toml::Value::Float(_) | toml::Value::Integer(_)
            )
        });
    // One combination: every run against its seed (offset from the first),
    // the mean as a level line.
    let by_seed = combos.len() == 1;
    let s0 = records().map(|r| r.seed).min().unwrap_or(0);
    let x_label = if by_seed {
        format!("noise seed − {s0}")
    } else if numeric {
        varies[0].key.clone()
    } else {
        "value combination (index, see summary.md)".into()
    };
    let run_x = |r: &RunRecord| {
        if by_seed {
            (r.seed - s0) as f64
        } else {
            combo_x(varies, &combos[r.combo], r.combo)
        }
    };
    let (s_lo, s_hi) = records().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
        (a.min((r.seed - s0) as f64), b.max((r.seed - s0) as f64))
    });
    let mut rms = Vec::new();
    let mut margin = Vec::new();
    for (j, jn) in joints.iter().enumerate() {
        let pts = |f: &dyn Fn(&RunMetrics) -> f64| -> Vec<(f64, f64)> {
            records()
                .filter_map(|r| r.metrics.as_ref().map(|m| (run_x(r), f(m))))
                .collect()
        };
        let means = |f: &dyn Fn(&RunMetrics) -> f64| -> Vec<(f64, f64)> {
            combos
                .iter()
                .enumerate()
                .filter_map(|(i, c)| {
                    let v: Vec<f64> = groups[i]
                        .iter()
                        .filter_map(|r| r.metrics.as_ref().map(f))
                        .collect();
                    (!v.is_empty()).then(|| {
                        (
                            combo_x(varies, c, i),
                            v.iter().sum::<f64>() / v.len() as f64,
                        )
                    })
                })
                .flat_map(|(x, m)| {
                    if by_seed {
                        vec![(s_lo, m), (s_hi, m)]
                    } else {
                        vec![(x, m)]
                    }
                })
                .collect()
        };
        let e = move |m: &RunMetrics| m.rms_e_window[j];
        let g = move |m: &RunMetrics| m.min_barrier_margin[j];
        rms.push(Series {
            label: format!("{jn}: runs"),
            colour: j,
            points: pts(&e),
            hollow: true,
        });
        rms.push(Series {
            label: format!("{jn}: mean"),
            colour: j,
            points: means(&e),
            hollow: false,
        });
        margin.push(Series {
            label: format!("{jn}: runs"),
            colour: j,
            points: pts(&g),
            hollow: true,
        });
        margin.push(Series {
            label: format!("{jn}: mean"),
            colour: j,
            points: means(&g),
            hollow: false,
        });
    }
    let p1 = Panel {
        title: "RMS tracking error over the metrics window".into(),
        x_label: x_label.clone(),
        y_label: "RMS e (rad)".into(),
        log_y: true,
        series: rms,
        hlines: vec![],
        integer_x: by_seed || !numeric,
        legend: Default::default(),
    };
    let p2 = Panel {
        title: "Minimum barrier margin k_a − |x1|".into(),
        x_label,
        y_label: "margin (rad)".into(),
        log_y: false,
        series: margin,
        hlines: vec![(0.0, "barrier".into())],
        integer_x: by_seed || !numeric,
        legend: Default::default(),
    };
    write_panels(dir, "sweep", &[p1, p2])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rec(
        combo: usize,
        seed: u64,
        status: Status,
        rms: [f64; 2],
        margin: [f64; 2],
        viol: u64,
    ) -> RunRecord {
        RunRecord {
            combo,
            seed,
            status,
            message: String::new(),
            metrics: (status != Status::Failed).then(|| RunMetrics {
                rms_e_window: rms.to_vec(),
                max_abs_e_window: rms.iter().map(|r| 2.0 * r).collect(),
                violations: viol,
                min_barrier_margin: margin.to_vec(),
                real_time_factor: 100.0,
            }),
        }
    }

    #[test]
    fn summary_means_maxima_minima_and_failures() {
        let records = vec![
            rec(0, 1, Status::Completed, [0.1, 0.4], [0.5, 0.2], 0),
            rec(0, 2, Status::Completed, [0.3, 0.2], [0.3, 0.6], 0),
            rec(0, 3, Status::Failed, [9.0, 9.0], [9.0, 9.0], 0),
            rec(1, 1, Status::Stopped, [0.5, 0.5], [-0.1, 0.1], 3),
        ];
        let s = summarise(&[], &[], 0, &records);
        assert_eq!((s.runs, s.completed, s.stopped, s.failed), (3, 2, 0, 1));
        assert!(
            (s.rms_e_window_mean[0] - 0.2).abs() < 1e-15
                && (s.rms_e_window_mean[1] - 0.3).abs() < 1e-15
        );
        assert_eq!(s.rms_e_window_max, vec![0.3, 0.4]);
        assert_eq!(s.max_abs_e_window_max, vec![0.6, 0.8]);
        assert_eq!(s.min_barrier_margin, vec![0.3, 0.2]);
        assert_eq!(s.violations_total, 0);
        assert_eq!(s.not_completed.len(), 1);
        assert_eq!(s.not_completed[0].0, 3);
        let s1 = summarise(&[], &[], 1, &records);
        assert_eq!((s1.stopped, s1.violations_total), (1, 3));
        assert_eq!(s1.min_barrier_margin, vec![-0.1, 0.1]);
    }

    #[test]
    fn csv_quotes_fields_and_keeps_failed_rows_aligned() {
        let mut r = rec(0, 7, Status::Failed, [0.0; 2], [0.0; 2], 0);
        r.message = "bad, \"very\" bad".into();
        let csv = runs_csv(
            &[],
            &[vec![]],
            &[r, rec(0, 8, Status::Completed, [0.1, 0.2], [0.3, 0.4], 0)],
            2,
        );
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3);
        let cols = lines[0].split(',').count();
        assert_eq!(cols, 1 + 2 + 6 + 3);
        assert!(
            lines[1].ends_with("\"bad, \"\"very\"\" bad\""),
            "{}",
            lines[1]
        );
        assert_eq!(lines[2].split(',').count(), cols);
    }

    #[test]
    fn empty_window_is_null_in_json_and_a_dash_in_markdown() {
        let mut r = rec(0, 1, Status::Completed, [f64::NAN, f64::NAN], [0.5, 0.5], 0);
        if let Some(m) = r.metrics.as_mut() {
            m.max_abs_e_window = vec![f64::NAN; 2];
        }
        let s = summarise(&[], &[], 0, &[r]);
        assert!(s.rms_e_window_mean.iter().all(|x| x.is_nan()));
        let v = serde_json::to_value(&s).unwrap();
        assert!(v["rms_e_window_mean"][0].is_null());
        assert_eq!(v["min_barrier_margin"][1], 0.5);
        let joints = ["a".to_string(), "b".to_string()];
        let info = SweepInfo {
            name: "x",
            source: "x.toml",
            joints: &joints,
            seeds: 1,
            first_seed: 5,
            wall: 0.1,
            backend: "local",
            workers: 2,
        };
        let md = markdown(&info, &[], &[s]);
        assert!(md.contains("| —, — |"), "{md}");
    }

    #[test]
    fn end_to_end_on_the_paper_scenario_writes_every_output() {
        let root = crate::models_dir().join("..");
        let tmp = tempfile::Builder::new()
            .prefix("nb-sweep-e2e-")
            .tempdir()
            .unwrap();
        let out = tmp.path().join("sweep");
        let args = SweepOptions {
            scenario: root.join("models/xia2019-2link/paper-dcrbf.toml"),
            seeds: 2,
            first_seed: Some(11),
            vary: vec!["disturbance.noise_sigma=0.1,0.2".into()],
            duration: Some(0.5),
            out: Some(out.clone()),
            max_runs: sim::limits::DEFAULT_MAX_SWEEP_RUNS,
        };
        sweep(&args, None).unwrap();
        let j: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap())
                .unwrap();
        assert_eq!(j["combinations"].as_array().unwrap().len(), 2);
        let runs = j["runs"].as_array().unwrap();
        assert_eq!(runs.len(), 4);
        let seeds: Vec<u64> = runs.iter().map(|r| r["seed"].as_u64().unwrap()).collect();
        assert_eq!(seeds, [11, 12, 11, 12]);
        assert!(runs.iter().all(|r| r["status"] == "completed"));
        // 0.5 s is before the [5, 30] s window: no window figures, but margins.
        assert!(j["combinations"][0]["rms_e_window_mean"][0].is_null());
        assert!(
            j["combinations"][0]["min_barrier_margin"][0]
                .as_f64()
                .unwrap()
                > 0.0
        );
        assert_eq!(
            std::fs::read_to_string(out.join("runs.csv"))
                .unwrap()
                .lines()
                .count(),
            5
        );
        for f in ["summary.md", "sweep.png", "sweep.svg"] {
            assert!(out.join(f).is_file(), "{f}");
        }
        let stray: Vec<_> = std::fs::read_dir(&out)
            .unwrap()
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .filter(|n| n.starts_with('.') && n != sim::output::OUTPUT_MARKER)
            .collect();
        assert!(stray.is_empty(), "temporary files left: {stray:?}");
        tmp.close().unwrap();
    }

    #[test]
    fn too_many_runs_and_seed_overflow_stop_before_any_run_or_output() {
        let root = crate::models_dir().join("..");
        // Never created (the test asserts so): a path in a directory of its own.
        let tmp = tempfile::Builder::new()
            .prefix("nb-sweep-big-")
            .tempdir()
            .unwrap();
        let out = tmp.path().join("sweep");
        let values = (0..1000)
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(",");
        let args = |seeds, first_seed, max_runs| SweepOptions {
            scenario: root.join("models/xia2019-2link/paper-dcrbf.toml"),
            seeds,
            first_seed,
            vary: vec![
                format!("seed={values}"),
                format!("disturbance.noise_sigma={values}"),
            ],
            duration: Some(0.5),
            out: Some(out.clone()),
            max_runs,
        };
        // 1000 × 1000 values × 1000 seeds = 10⁹ runs.
        let e = format!(
            "{:#}",
            sweep(&args(1000, None, sim::limits::DEFAULT_MAX_SWEEP_RUNS), None).unwrap_err()
        );
        assert!(
            e.contains("1000000000 runs") && e.contains("--max-runs"),
            "{e}"
        );
        let one = SweepOptions {
            vary: vec![],
            ..args(3, Some(u64::MAX - 1), 10)
        };
        let e = format!("{:#}", sweep(&one, None).unwrap_err());
        assert!(e.contains("pass the largest seed"), "{e}");
        assert!(!out.exists());
    }

    #[test]
    fn a_bad_vary_stops_before_any_run_or_output() {
        let root = crate::models_dir().join("..");
        let tmp = tempfile::Builder::new()
            .prefix("nb-sweep-bad-")
            .tempdir()
            .unwrap();
        let out = tmp.path().join("sweep");
        let args = SweepOptions {
            scenario: root.join("models/xia2019-2link/paper-dcrbf.toml"),
            seeds: 2,
            first_seed: None,
            vary: vec!["disturbance.noise_sigma=-1".into()],
            duration: Some(0.5),
            out: Some(out.clone()),
            max_runs: sim::limits::DEFAULT_MAX_SWEEP_RUNS,
        };
        let e = format!("{:#}", sweep(&args, None).unwrap_err());
        assert!(
            e.contains("disturbance.noise_sigma = -1") && e.contains("noise_sigma"),
            "{e}"
        );
        assert!(!out.exists());
    }

    fn records_equal_but_timing(a: &[RunRecord], b: &[RunRecord]) {
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(b) {
            assert_eq!((x.combo, x.seed, x.status), (y.combo, y.seed, y.status));
            assert_eq!(x.message, y.message);
            let (mx, my) = (x.metrics.as_ref().unwrap(), y.metrics.as_ref().unwrap());
            let bits = |v: &[f64]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&mx.rms_e_window), bits(&my.rms_e_window));
            assert_eq!(bits(&mx.max_abs_e_window), bits(&my.max_abs_e_window));
            assert_eq!(bits(&mx.min_barrier_margin), bits(&my.min_barrier_margin));
            assert_eq!(mx.violations, my.violations);
        }
    }

    #[test]
    fn journal_lines_read_back_bit_for_bit() {
        let mut r = rec(
            3,
            9,
            Status::Stopped,
            [0.1 + 0.2, 5e-324],
            [f64::MAX, -1e-300],
            4,
        );
        if let Some(m) = r.metrics.as_mut() {
            m.max_abs_e_window = vec![f64::NAN, 2.0 / 3.0];
            m.real_time_factor = f64::INFINITY;
        }
        let line = serde_json::to_string(&r).unwrap();
        let back: RunRecord = serde_json::from_str(&line).unwrap();
        let (a, b) = (r.metrics.unwrap(), back.metrics.unwrap());
        for (x, y) in [
            (&a.rms_e_window, &b.rms_e_window),
            (&a.min_barrier_margin, &b.min_barrier_margin),
        ] {
            assert_eq!(
                x.iter().map(|f| f.to_bits()).collect::<Vec<_>>(),
                y.iter().map(|f| f.to_bits()).collect::<Vec<_>>()
            );
        }
        // serde_json writes NaN and infinities as null: they come back as NaN.
        assert!(b.max_abs_e_window[0].is_nan());
        assert_eq!(b.max_abs_e_window[1].to_bits(), (2.0f64 / 3.0).to_bits());
        assert!(b.real_time_factor.is_nan());
        assert_eq!(
            (back.combo, back.seed, back.status),
            (3, 9, Status::Stopped)
        );
    }

    #[test]
    fn a_cancelled_sweep_resumes_to_the_uninterrupted_records() {
        let root = crate::models_dir().join("..");
        let tmp = tempfile::Builder::new()
            .prefix("nb-sweep-resume-")
            .tempdir()
            .unwrap();
        let base = tmp.path().to_path_buf();
        let args = |out: &str, seeds| SweepOptions {
            scenario: root.join("models/xia2019-2link/paper-dcrbf.toml"),
            seeds,
            first_seed: Some(5),
            vary: vec![
                "disturbance.noise_sigma=0.1,0.5".into(),
                "output.metrics_window=[0.0, 0.2]".into(),
            ],
            duration: Some(0.2),
            out: Some(base.join(out)),
            max_runs: 100,
        };
        let full = sweep(&args("full", 3), None).unwrap();
        let cancel = AtomicBool::new(false);
        let stop = |_: &str, k: u64, _: u64| {
            if k >= 2 {
                cancel.store(true, Ordering::Relaxed);
            }
        };
        let cut = args("cut", 3);
        let e = sweep_with(
            &cut,
            &SweepControl {
                cancel: Some(&cancel),
                progress: Some(&stop),
                jobs: Some(1),
                ..SweepControl::default()
            },
        )
        .unwrap_err();
        let i = e.downcast_ref::<Interrupted>().unwrap();
        assert_eq!((i.done, i.total), (2, 6));
        assert!(e.to_string().contains("--resume"), "{e}");
        let journal = base.join("cut").join(crate::sweep_journal::JOURNAL);
        assert_eq!(
            std::fs::read_to_string(&journal).unwrap().lines().count(),
            3
        );
        assert!(!base.join("cut/summary.json").exists());
        let resume = SweepControl {
            resume: true,
            ..SweepControl::default()
        };
        // Another plan (one more seed) does not resume this journal.
        let e = format!("{:#}", sweep_with(&args("cut", 4), &resume).unwrap_err());
        assert!(e.contains("different sweep"), "{e}");
        let done = sweep_with(&cut, &resume).unwrap();
        records_equal_but_timing(&done.records, &full.records);
        assert_eq!(
            serde_json::to_value(&done.summaries).unwrap(),
            serde_json::to_value(&full.summaries).unwrap()
        );
        assert_eq!(
            std::fs::read_to_string(&journal).unwrap().lines().count(),
            7
        );
        // Resuming a finished sweep reruns nothing.
        let again = sweep_with(&cut, &resume).unwrap();
        records_equal_but_timing(&again.records, &full.records);
        tmp.close().unwrap();
    }
}
