//! The sweep engine of `neurobarrier-experiments` for Python's two backends
//! (`neurobarrier.sweep(..., backend="local" | "ray")`):
//!
//! * [`sweep`] — the local backend: `experiments::sweep::sweep_with` (rayon)
//!   on a helper thread, with the GIL released; the calling thread checks for
//!   Ctrl-C and calls the Python `progress(done, total)` every 0.1 s. Either
//!   raising cancels the sweep (no new run starts, the runs in flight are
//!   journaled) and the exception propagates; `resume=True` then finishes it.
//! * [`PySweepSession`] — the driver of the Ray backend: it counts and
//!   validates the plan, locks the output folder, opens the journal, hands
//!   out the pending run indices and the plan's JSON for the workers, takes
//!   the workers' records (JSON lines) as they arrive and writes the outputs
//!   (`SweepSession::finish`) exactly as the local backend does.
//! * [`sweep_run_batch`] — what a Ray task calls in the worker: runs a batch
//!   of run indices of a plan (GIL released, one thread: the task holds one
//!   CPU) and returns each record as a JSON line. The plan is cached per
//!   worker process by its hash, so its scenarios are built once per worker.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Duration;

use ::experiments::sweep::{
    PlanSpec, RunInfo, RunRecord, SweepControl, SweepOptions, SweepPlan, SweepResult, SweepSession,
    sweep_with,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::NeurobarrierError;
use crate::simulate::{from_json, to_json};

/// An experiments-crate error as a `NeurobarrierError` with the whole cause chain.
fn sweep_error(e: &anyhow::Error) -> PyErr {
    NeurobarrierError::new_err(format!("sweep: {e:#}"))
}

/// The dict a sweep returns: `{"out", "markdown", "summaries", "records",
/// "wall_s", "journal"}`.
fn result_dict<'py>(py: Python<'py>, r: &SweepResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("out", r.out.display().to_string())?;
    d.set_item("markdown", &r.markdown)?;
    d.set_item("summaries", from_json(py, &to_json(&r.summaries)?)?)?;
    d.set_item("records", from_json(py, &to_json(&r.records)?)?)?;
    d.set_item("wall_s", r.wall_s)?;
    d.set_item(
        "journal",
        r.out
            .join(::experiments::sweep::journal::JOURNAL)
            .display()
            .to_string(),
    )?;
    Ok(d)
}

/// The sweep options of the Python arguments (same names, same meaning).
#[allow(clippy::too_many_arguments)]
fn options(
    scenario: PathBuf,
    seeds: u64,
    vary: Vec<String>,
    first_seed: Option<u64>,
    duration: Option<f64>,
    out: Option<PathBuf>,
    max_runs: u64,
    engine: &str,
) -> PyResult<SweepOptions> {
    let engine = engine
        .parse::<experiments::sweep::Engine>()
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(format!("engine: {e}")))?;
    Ok(SweepOptions {
        scenario,
        seeds,
        first_seed,
        vary,
        duration,
        out,
        max_runs,
        engine,
    })
}

/// A Monte Carlo sweep of one scenario file on this machine (rayon), as
/// `cargo xtask sweep`: every combination of the `vary` values
/// (`"key=v1,v2,…"`, a dotted path into the scenario TOML, e.g.
/// `"disturbance.noise_sigma=0,0.5"`) times `seeds` noise seeds starting at
/// `first_seed` (default the file's `seed`); `duration` (s) overrides the
/// file's; `out` defaults to `out/sweep/<name>`; `max_runs` refuses a larger
/// sweep before anything runs (default `sim::limits::DEFAULT_MAX_SWEEP_RUNS`);
/// `resume` skips the runs in `out/journal.jsonl`; `jobs` sets the worker
/// threads (default one per core); `progress(done, total)` is called from
/// this thread about every 0.1 s while runs finish. Writes `runs.csv`,
/// `summary.json`, `summary.md`, the sweep figure and the journal. Returns
/// `{"out", "markdown", "summaries", "records", "wall_s", "journal"}`; a run
/// that stops at a barrier is a record with its status, not an exception.
#[pyfunction]
#[pyo3(signature = (scenario, seeds, vary=Vec::new(), first_seed=None, duration=None, out=None, max_runs=sim::limits::DEFAULT_MAX_SWEEP_RUNS, resume=false, jobs=None, progress=None, engine="batched"))]
#[allow(clippy::too_many_arguments)]
pub fn sweep<'py>(
    py: Python<'py>,
    scenario: PathBuf,
    seeds: u64,
    vary: Vec<String>,
    first_seed: Option<u64>,
    duration: Option<f64>,
    out: Option<PathBuf>,
    max_runs: u64,
    resume: bool,
    jobs: Option<usize>,
    progress: Option<Bound<'py, PyAny>>,
    engine: &str,
) -> PyResult<Bound<'py, PyDict>> {
    if let Some(j) = jobs {
        sim::limits::check_jobs(j)
            .map_err(|e| NeurobarrierError::new_err(format!("sweep: {e}")))?;
    }
    let opts = options(
        scenario, seeds, vary, first_seed, duration, out, max_runs, engine,
    )?;
    let cancel = AtomicBool::new(false);
    let done = AtomicU64::new(0);
    let total = AtomicU64::new(0);
    let count = |_: &str, k: u64, n: u64| {
        total.store(n, Ordering::Relaxed);
        done.fetch_max(k, Ordering::Relaxed);
    };
    let ctl = SweepControl {
        resume,
        cancel: Some(&cancel),
        progress: Some(&count),
        jobs,
    };
    let progress = progress.map(Bound::unbind);
    let mut raised: Option<PyErr> = None;
    let result = py.detach(|| {
        std::thread::scope(|scope| {
            let worker = scope.spawn(|| sweep_with(&opts, &ctl));
            let mut shown = u64::MAX;
            while !worker.is_finished() {
                std::thread::sleep(Duration::from_millis(100));
                if raised.is_some() {
                    continue;
                }
                let (k, n) = (done.load(Ordering::Relaxed), total.load(Ordering::Relaxed));
                let r = Python::attach(|py| -> PyResult<()> {
                    py.check_signals()?;
                    if let Some(p) = &progress
                        && n > 0
                        && k != shown
                    {
                        p.call1(py, (k, n))?;
                    }
                    Ok(())
                });
                shown = k;
                if let Err(e) = r {
                    cancel.store(true, Ordering::Relaxed);
                    raised = Some(e);
                }
            }
            worker
                .join()
                .unwrap_or_else(|_| Err(anyhow::anyhow!("the sweep thread panicked")))
        })
    });
    if let Some(e) = raised {
        return Err(e);
    }
    let r = result.map_err(|e| sweep_error(&e))?;
    if let Some(p) = &progress {
        p.call1(py, (r.records.len() as u64, r.records.len() as u64))?;
    }
    py.check_signals()?;
    result_dict(py, &r)
}

/// The driver of a distributed sweep (the Ray backend of
/// `neurobarrier.sweep`): the same plan, journal and outputs as the local
/// backend, with the runs executed elsewhere.
///
/// `SweepSession(scenario, seeds, vary, first_seed, duration, out, max_runs,
/// resume)` counts the runs (refusing more than `max_runs` before anything
/// else), validates every combination, locks and checks the output folder
/// and opens its journal. Then: `pending()` (run indices still to do,
/// canonical order), `plan_json` / `plan_hash` for [`sweep_run_batch`],
/// `record(lines)` for each batch's result, `finish(backend, workers,
/// wall_s)` to write the outputs, or `close()` to stop (the journal stays).
#[pyclass(name = "SweepSession", module = "neurobarrier._native")]
pub struct PySweepSession {
    plan: Arc<SweepPlan>,
    plan_json: String,
    session: Mutex<Option<SweepSession>>,
}

impl PySweepSession {
    fn with<T>(&self, f: impl FnOnce(&mut SweepSession) -> PyResult<T>) -> PyResult<T> {
        let mut g = self.session.lock().unwrap_or_else(PoisonError::into_inner);
        match g.as_mut() {
            Some(s) => f(s),
            None => Err(NeurobarrierError::new_err(
                "sweep: this session is finished or closed",
            )),
        }
    }
}

#[pymethods]
impl PySweepSession {
    #[new]
    #[pyo3(signature = (scenario, seeds, vary=Vec::new(), first_seed=None, duration=None, out=None, max_runs=sim::limits::DEFAULT_MAX_SWEEP_RUNS, resume=false, engine="batched"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        scenario: PathBuf,
        seeds: u64,
        vary: Vec<String>,
        first_seed: Option<u64>,
        duration: Option<f64>,
        out: Option<PathBuf>,
        max_runs: u64,
        resume: bool,
        engine: &str,
    ) -> PyResult<Self> {
        let opts = options(
            scenario, seeds, vary, first_seed, duration, out, max_runs, engine,
        )?;
        let (plan, session) = py
            .detach(|| -> anyhow::Result<_> {
                let spec = PlanSpec::from_options(&opts)?;
                let plan = Arc::new(SweepPlan::new(spec)?);
                plan.validate_all()?;
                let out = opts.out.clone().unwrap_or_else(|| plan.default_out());
                let session = SweepSession::begin(Arc::clone(&plan), &out, resume)?;
                Ok((plan, session))
            })
            .map_err(|e| sweep_error(&e))?;
        let plan_json = serde_json::to_string(plan.spec())
            .map_err(|e| NeurobarrierError::new_err(format!("sweep: {e}")))?;
        Ok(Self {
            plan,
            plan_json,
            session: Mutex::new(Some(session)),
        })
    }

    /// The plan as JSON (scenario text, base directory, seeds, vary, …),
    /// what [`sweep_run_batch`] takes.
    #[getter]
    fn plan_json(&self) -> &str {
        &self.plan_json
    }

    /// `fnv1a64:…`, the hash of what determines the results.
    #[getter]
    fn plan_hash(&self) -> &str {
        self.plan.hash()
    }

    /// Runs of the plan.
    #[getter]
    fn total(&self) -> u64 {
        self.plan.total()
    }

    /// Runs finished (journaled), including resumed ones.
    #[getter]
    fn done(&self) -> PyResult<u64> {
        self.with(|s| Ok(s.done()))
    }

    /// The journal's path.
    #[getter]
    fn journal(&self) -> PyResult<String> {
        self.with(|s| Ok(s.journal_path().display().to_string()))
    }

    /// The run indices not finished yet, canonical order.
    fn pending(&self) -> PyResult<Vec<u64>> {
        self.with(|s| Ok(s.pending()))
    }

    /// Journals the records of a finished batch (JSON lines from
    /// [`sweep_run_batch`]).
    fn record(&self, lines: Vec<String>) -> PyResult<()> {
        self.with(|s| {
            for l in &lines {
                let r: RunRecord = serde_json::from_str(l).map_err(|e| {
                    NeurobarrierError::new_err(format!(
                        "sweep: a worker's record is not valid: {e}"
                    ))
                })?;
                s.record(r).map_err(|e| sweep_error(&e))?;
            }
            Ok(())
        })
    }

    /// Writes the outputs (every run must be recorded) and returns the dict
    /// `neurobarrier.sweep` returns. `backend` and `workers` (CPUs) are
    /// stated in the summary; `wall_s` is the wall time of the runs.
    fn finish<'py>(
        &self,
        py: Python<'py>,
        backend: String,
        workers: usize,
        wall_s: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let s = self
            .session
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .take()
            .ok_or_else(|| {
                NeurobarrierError::new_err("sweep: this session is finished or closed")
            })?;
        let info = RunInfo {
            backend,
            workers,
            wall_s,
        };
        let r = py.detach(|| s.finish(&info)).map_err(|e| sweep_error(&e))?;
        result_dict(py, &r)
    }

    /// Stops without writing outputs: the output folder's lock is released
    /// and the journal stays for a resume.
    fn close(&self) {
        drop(
            self.session
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .take(),
        );
    }

    /// The interruption message for the current state (what finished, how
    /// to resume).
    fn interrupted_message(&self) -> PyResult<String> {
        self.with(|s| Ok(s.interrupted().to_string()))
    }
}

/// The plan a worker process last ran, by hash.
static WORKER_PLAN: Mutex<Option<Arc<SweepPlan>>> = Mutex::new(None);

/// Runs the runs `indices` of the plan `plan_json` (from
/// `SweepSession.plan_json`) one after the other, with the GIL released,
/// and returns each record as a JSON line. `plan_hash` must equal the
/// plan's hash as this process computes it (a worker with another
/// neurobarrier version is refused rather than mixed in).
#[pyfunction]
pub fn sweep_run_batch(
    py: Python<'_>,
    plan_json: &str,
    plan_hash: &str,
    indices: Vec<u64>,
) -> PyResult<Vec<String>> {
    py.detach(|| -> anyhow::Result<Vec<String>> {
        let cached = WORKER_PLAN
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
            .filter(|p| p.hash() == plan_hash);
        let plan = match cached {
            Some(p) => p,
            None => {
                let spec: PlanSpec = serde_json::from_str(plan_json)?;
                let p = Arc::new(SweepPlan::new(spec)?);
                if p.hash() != plan_hash {
                    anyhow::bail!(
                        "this worker computes plan {} for the driver's plan {plan_hash}: its neurobarrier version ({}) differs from the driver's",
                        p.hash(),
                        env!("CARGO_PKG_VERSION")
                    );
                }
                *WORKER_PLAN.lock().unwrap_or_else(PoisonError::into_inner) = Some(Arc::clone(&p));
                p
            }
        };
        plan.run_batch(&indices)?
            .iter()
            .map(|r| Ok(serde_json::to_string(r)?))
            .collect()
    })
    .map_err(|e| sweep_error(&e))
}
