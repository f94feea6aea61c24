//! A Monte Carlo over noise seeds × scenario values ([`sweep`]; the runner's
//! `cargo xtask sweep SCENARIO.toml --seeds N [--vary key=v1,v2,…]…`).
//!
//! Every combination of the `--vary` values (dotted key paths into the
//! scenario's TOML, see [`crate::sweep::vary`]) is validated up front by
//! [`sim::Scenario::from_toml_value`], so a bad key or value stops the sweep
//! before anything runs, with the scenario parser's message. Each
//! combination then runs with seeds `s₀, s₀+1, …, s₀+N−1` (`s₀` = the file's
//! `seed` unless `first_seed` is given), all runs in parallel with rayon,
//! with an optional progress callback. By default ([`Engine::Batched`]) each
//! rayon task takes [`control::batch::LANES`] runs and steps those that
//! share a structure in lockstep ([`sim::batch::BatchSimulation`]);
//! [`Engine::Single`] runs each on the single-run engine. The records are
//! the same either way (tested). A run whose setup fails or that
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
//! **The folder.** Like every study's, the output folder is replaced as a
//! whole ([`SweepSession`] holds its [`sim::output::StagedDir`] and its lock
//! for the whole sweep). One file is the exception: the journal is appended
//! in the output folder itself while the runs go, not in the staging
//! folder, because resuming ([`SweepControl::resume`]) must find it after
//! the driver was killed, when the staging folder is gone. Until the sweep
//! finishes, the folder therefore holds the previous output set untouched
//! plus the journal; at the end the new set, journal included, replaces it.
//!
//! Fig. 6 sample collection is switched off in the swept scenarios (it only
//! feeds an output the sweep does not write; it does not change a trajectory).
//!
//! Modules: [`types`] (options and records), [`plan`], [`journal`],
//! [`vary`] (the dotted paths) and [`outputs`] (summaries, CSV, figure).

use anyhow::Context as _;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Instant;

pub mod journal;
pub mod outputs;
pub mod plan;
pub mod types;
pub mod vary;

pub use journal::{Interrupted, SweepSession};
pub use outputs::summarise;
pub use plan::{PlanSpec, SweepPlan};
pub use types::{
    ComboSummary, Engine, RunInfo, RunMetrics, RunRecord, Status, SweepOptions, SweepResult,
};

/// What a caller may add to a [`sweep`]: resume from the journal, a
/// cancellation flag, progress, the worker threads. The default is a plain
/// sweep (no resume, never cancelled, no progress, rayon's global pool).
#[derive(Default, Clone, Copy)]
pub struct SweepControl<'a> {
    /// Skip the runs the output folder's journal holds
    /// ([`crate::sweep::journal`]); a journal of another plan is refused.
    pub resume: bool,
    /// Checked before each run starts: once set, no new run starts, the
    /// runs in flight finish and are journaled, and the sweep returns
    /// [`crate::sweep::journal::Interrupted`].
    pub cancel: Option<&'a AtomicBool>,
    /// `progress("sweep", runs done, total runs)`, called as runs end
    /// (runs resumed from the journal count as done).
    pub progress: Option<crate::harness::Progress<'a>>,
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
    progress: Option<crate::harness::Progress<'_>>,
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
/// As [`sweep`]; [`crate::sweep::journal::Interrupted`] when cancelled; a
/// journal of another plan with `resume`.
pub fn sweep_with(args: &SweepOptions, ctl: &SweepControl<'_>) -> anyhow::Result<SweepResult> {
    if let Some(j) = ctl.jobs {
        sim::limits::check_jobs(j).map_err(|e| anyhow::anyhow!("sweep: {e}"))?;
    }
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
    // A batched sweep hands each task a batch of whole lane groups (they
    // share a structure unless a varied key changes it:
    // SweepPlan::run_batch), up to four groups, whose reference and
    // disturbance force are then evaluated once for all of them
    // (sim::batch), while every thread still gets two tasks or more; the
    // single engine one run.
    let chunk = match plan.spec().engine {
        Engine::Batched => {
            let lanes = control::batch::LANES;
            let threads = ctl.jobs.unwrap_or_else(rayon::current_num_threads).max(1);
            pending
                .len()
                .div_ceil(2 * threads)
                .next_multiple_of(lanes)
                .clamp(lanes, 4 * lanes)
        }
        Engine::Single => 1,
    };
    let work = || {
        pending.par_chunks(chunk).for_each(|runs| {
            let cancelled = ctl.cancel.is_some_and(|c| c.load(Ordering::Relaxed));
            if cancelled || stop.load(Ordering::Relaxed) {
                return;
            }
            let res = plan.run_batch(runs).and_then(|records| {
                for r in records {
                    lock(&session).record(r)?;
                    let k = finished.fetch_add(1, Ordering::Relaxed) + 1;
                    if let Some(p) = ctl.progress {
                        p("sweep", k, total);
                    }
                }
                Ok(())
            });
            if let Err(e) = res {
                stop.store(true, Ordering::Relaxed);
                lock(&failure).get_or_insert(e);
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

#[cfg(test)]
mod tests {
    use super::outputs::{SweepInfo, markdown, runs_csv};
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
        let root = crate::harness::models_dir().join("..");
        let out_tmp = tempfile::Builder::new()
            .prefix("nb-sweep-e2e-")
            .tempdir()
            .unwrap();
        let out = out_tmp.path().join("e2e");
        let args = SweepOptions {
            scenario: root.join("models/xia2019-2link/paper-dcrbf.toml"),
            seeds: 2,
            first_seed: Some(11),
            vary: vec!["disturbance.noise_sigma=0.1,0.2".into()],
            duration: Some(0.5),
            out: Some(out.clone()),
            max_runs: sim::limits::DEFAULT_MAX_SWEEP_RUNS,
            engine: Engine::Batched,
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
        std::fs::remove_dir_all(&out).unwrap();
    }

    #[test]
    fn too_many_runs_and_seed_overflow_stop_before_any_run_or_output() {
        let root = crate::harness::models_dir().join("..");
        let out_tmp = tempfile::Builder::new()
            .prefix("nb-sweep-big-")
            .tempdir()
            .unwrap();
        let out = out_tmp.path().join("big");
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
            engine: Engine::Batched,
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
        let root = crate::harness::models_dir().join("..");
        let out_tmp = tempfile::Builder::new()
            .prefix("nb-sweep-bad-")
            .tempdir()
            .unwrap();
        let out = out_tmp.path().join("bad");
        let args = SweepOptions {
            scenario: root.join("models/xia2019-2link/paper-dcrbf.toml"),
            seeds: 2,
            first_seed: None,
            vary: vec!["disturbance.noise_sigma=-1".into()],
            duration: Some(0.5),
            out: Some(out.clone()),
            max_runs: sim::limits::DEFAULT_MAX_SWEEP_RUNS,
            engine: Engine::Batched,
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

    /// As [`records_equal_but_timing`] within `|a − b| ≤ tol·(1 + |b|)`
    /// (the batch's lane-parallel plant sums in another order than the
    /// single run's nalgebra ABA; `sim`'s tests/batch.rs states the
    /// tolerance).
    fn records_close(a: &[RunRecord], b: &[RunRecord], tol: f64) {
        assert_eq!(a.len(), b.len());
        let close = |what: &str, x: &[f64], y: &[f64]| {
            assert_eq!(x.len(), y.len());
            for (p, q) in x.iter().zip(y) {
                let ok =
                    p == q || (p.is_nan() && q.is_nan()) || (p - q).abs() <= tol * (1.0 + q.abs());
                assert!(ok, "{what}: batched {p:?}, single {q:?}");
            }
        };
        for (x, y) in a.iter().zip(b) {
            assert_eq!((x.combo, x.seed, x.status), (y.combo, y.seed, y.status));
            let (mx, my) = (x.metrics.as_ref().unwrap(), y.metrics.as_ref().unwrap());
            close("rms_e_window", &mx.rms_e_window, &my.rms_e_window);
            close(
                "max_abs_e_window",
                &mx.max_abs_e_window,
                &my.max_abs_e_window,
            );
            close(
                "min_barrier_margin",
                &mx.min_barrier_margin,
                &my.min_barrier_margin,
            );
            assert_eq!(mx.violations, my.violations);
        }
    }

    #[test]
    fn the_batched_and_single_engines_give_equal_records() {
        // The paper scenario's quick sweep (0.5 s, 3 seeds × 2 noise levels,
        // a window inside the run) plus keys that change the structure
        // (network kind: two batches) and leave it to the single-run
        // fallback (RK4 weights), and a barrier pulled in so that some runs
        // stop: every record equals the single engine's within 1e-12 (the
        // lane-parallel plant's rounding; the statuses and counts exactly).
        let root = crate::harness::models_dir().join("..");
        let base_tmp = tempfile::Builder::new()
            .prefix("nb-sweep-engines-")
            .tempdir()
            .unwrap();
        let args = |out: &str, engine| SweepOptions {
            scenario: root.join("models/xia2019-2link/paper-dcrbf.toml"),
            seeds: 3,
            first_seed: Some(40),
            vary: vec![
                "disturbance.noise_sigma=0.1,2.0".into(),
                "network.kind=dcrbf,rbf".into(),
                "integrator.weights=zoh_exact,rk4".into(),
                "controller.k_a=[1.1, 2.1],[1.1, 2.0005]".into(),
                "output.metrics_window=[0.0, 0.5]".into(),
            ],
            duration: Some(0.5),
            out: Some(base_tmp.path().join(out)),
            max_runs: 1000,
            engine,
        };
        let batched = sweep(&args("batched", Engine::Batched), None).unwrap();
        let single = sweep(&args("single", Engine::Single), None).unwrap();
        assert_eq!(batched.records.len(), 48);
        records_close(&batched.records, &single.records, 1e-12);
        let stopped = single
            .records
            .iter()
            .filter(|r| r.status == Status::Stopped)
            .count();
        assert!(stopped > 0 && stopped < 48, "{stopped} runs stopped");
        // the single-engine plan runs the same indices to the same records
        let plan =
            SweepPlan::new(PlanSpec::from_options(&args("x", Engine::Batched)).unwrap()).unwrap();
        // combination 0 is batched, 2 (the first with RK4 weights) runs alone
        assert_eq!(sim::batch::fallback_reason(plan.scenario(0).unwrap()), None);
        assert!(sim::batch::fallback_reason(plan.scenario(2).unwrap()).is_some());
        let idx = [7, 0, 13, 2, 46];
        let b = plan.run_batch(&idx).unwrap();
        let s: Vec<RunRecord> = idx.iter().map(|&i| plan.run(i).unwrap()).collect();
        records_close(&b, &s, 1e-12);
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
        let root = crate::harness::models_dir().join("..");
        let base_tmp = tempfile::Builder::new()
            .prefix("nb-sweep-resume-")
            .tempdir()
            .unwrap();
        let base = base_tmp.path().to_path_buf();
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
            engine: Engine::Batched,
        };
        // The uninterrupted reference on the same engine as the cut sweep,
        // so that the resumed records must equal it bit for bit (the two
        // engines' agreement, within the stated tolerance, is
        // the_batched_and_single_engines_give_equal_records).
        let full = sweep(
            &SweepOptions {
                engine: Engine::Single,
                ..args("full", 3)
            },
            None,
        )
        .unwrap();
        let cancel = AtomicBool::new(false);
        let stop = |_: &str, k: u64, _: u64| {
            if k >= 2 {
                cancel.store(true, Ordering::Relaxed);
            }
        };
        // Cancellation is checked per task: one run per task on the single
        // engine (a batched task holds LANES runs).
        let cut = SweepOptions {
            engine: Engine::Single,
            ..args("cut", 3)
        };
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
        let journal = base.join("cut").join(crate::sweep::journal::JOURNAL);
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
        std::fs::remove_dir_all(&base).unwrap();
    }
}
