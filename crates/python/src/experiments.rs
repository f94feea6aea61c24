//! `reproduce_paper`, `compare` and `scaling`: the experiments crate
//! (`neurobarrier-experiments`) from Python, the same functions `cargo xtask`
//! calls, with the same defaults (the sweep is in [`crate::sweep`]).
//!
//! Each call runs with the GIL released (`Python::detach`), so other Python
//! threads go on meanwhile; the work itself is parallel (rayon, one worker
//! per core unless `jobs` says otherwise). The experiments have no
//! cancellation point, so Ctrl-C is delivered as `KeyboardInterrupt` when the
//! call returns (the signal is checked right after). Every output is written
//! atomically into `out` by the experiments crate; the returned dicts carry
//! what the files hold.

use std::path::PathBuf;

use ::experiments::compare::{CompareOptions, Condition, Robot, compare as run_compare};
use ::experiments::scaling::{ScalingOptions, scaling as run_scaling};
use ::experiments::{ReproduceOptions, reproduce_paper as run_reproduce};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::NeurobarrierError;
use crate::simulate::{from_json, to_json};

/// An experiments-crate error as a `NeurobarrierError` with the whole cause chain.
fn experiment_error(what: &str, e: &anyhow::Error) -> PyErr {
    NeurobarrierError::new_err(format!("{what}: {e:#}"))
}

/// Runs the paper's five Section 4 runs (`dcrbf`, `rbf`, `no_nn`, `log_blf`,
/// `dcrbf_smooth_tau2`), the Fig. 6 analysis, and writes the figures,
/// `report.md`, `metrics.json` and `provenance.json` into `out_dir`, as
/// `cargo xtask reproduce-paper` does. `models` is the directory holding
/// `paper-dcrbf.toml` and `paper-rbf.toml` (default: the workspace's
/// `models/xia2019-2link`, relative to the current directory); `seed`
/// replaces every file's noise seed; `jobs` sets the worker threads (default
/// one per core). Returns `{"out", "table", "metrics"}`: the output folder,
/// the report's main table (Markdown) and the `metrics.json` document.
#[pyfunction]
#[pyo3(signature = (out_dir, models=None, seed=None, jobs=None))]
pub fn reproduce_paper<'py>(
    py: Python<'py>,
    out_dir: PathBuf,
    models: Option<PathBuf>,
    seed: Option<u64>,
    jobs: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let opts = ReproduceOptions {
        out: out_dir,
        models: models.unwrap_or_else(|| PathBuf::from("models/xia2019-2link")),
        seed,
        jobs,
    };
    let table = py
        .detach(|| run_reproduce(&opts, None).map(|r| r.table))
        .map_err(|e| experiment_error("reproduce_paper", &e))?;
    py.check_signals()?;
    let path = opts.out.join("metrics.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| NeurobarrierError::new_err(format!("reading back {}: {e}", path.display())))?;
    // Python's own parser: correctly rounded, so the dict equals what
    // `json.loads` of the file gives, digit for digit.
    let metrics = py.import("json")?.call_method1("loads", (text,))?;
    let d = PyDict::new(py);
    d.set_item("out", opts.out.display().to_string())?;
    d.set_item("table", table)?;
    d.set_item("metrics", metrics)?;
    Ok(d)
}

/// The scaling study, as `cargo xtask scaling` (same defaults): the DCRBF
/// against the conventional RBF for n = 1..=`max_dof` joints — nodes,
/// weights, memory, the median step time of `repetitions` repetitions of
/// about `repetition_ms` ms each, and the closed-loop real-time factor over
/// `rtf_seconds` of simulated time (skipped past `rtf_budget` s of estimated
/// wall time); networks over `max_bytes` are reported infeasible. The chain is
/// the first n joints of `urdf` (default the Panda) or a `generated_chain`.
/// Writes `scaling.md`, `scaling.json` and the plot into `out`. Returns
/// `{"entries", "markdown", "notes"}`. Timings depend on the machine and its
/// load; sizes do not.
#[pyfunction]
#[pyo3(signature = (out="out/scaling".into(), max_dof=7, max_bytes=1 << 30, repetitions=7, repetition_ms=100.0, rtf_seconds=2.0, rtf_budget=60.0, urdf=None, generated_chain=false, normalise=true))]
#[allow(clippy::too_many_arguments)]
pub fn scaling<'py>(
    py: Python<'py>,
    out: PathBuf,
    max_dof: usize,
    max_bytes: u64,
    repetitions: usize,
    repetition_ms: f64,
    rtf_seconds: f64,
    rtf_budget: f64,
    urdf: Option<PathBuf>,
    generated_chain: bool,
    normalise: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let opts = ScalingOptions {
        max_dof,
        out,
        max_bytes,
        repetitions,
        repetition_ms,
        rtf_seconds,
        rtf_budget,
        urdf,
        generated_chain,
        normalise,
    };
    let r = py
        .detach(|| run_scaling(&opts, None))
        .map_err(|e| experiment_error("scaling", &e))?;
    py.check_signals()?;
    let d = PyDict::new(py);
    d.set_item("entries", from_json(py, &to_json(&r.entries)?)?)?;
    d.set_item("markdown", &r.markdown)?;
    d.set_item("notes", r.notes)?;
    Ok(d)
}

/// The condition's key in `compare(conditions=[...])`: its `metrics.json` name.
fn condition_key(c: Condition) -> &'static str {
    c.key()
}

/// The entries of `names` looked up in `all` by `key`; an unknown name is a
/// `ValueError` naming the argument and listing the valid names.
fn pick<T: Copy>(
    arg: &str,
    names: Vec<String>,
    all: &[T],
    key: fn(T) -> &'static str,
) -> PyResult<Vec<T>> {
    names
        .iter()
        .map(|n| {
            all.iter().copied().find(|&t| key(t) == n).ok_or_else(|| {
                let valid: Vec<&str> = all.iter().map(|&t| key(t)).collect();
                pyo3::exceptions::PyValueError::new_err(format!(
                    "{arg}: unknown name {:?}; the valid ones are {}",
                    crate::errors::capped(n),
                    valid.join(", ")
                ))
            })
        })
        .collect()
}

/// The controller comparison study, as `cargo xtask compare` (same defaults,
/// docs/compare.md): every law tuned on training scenarios and measured on
/// held-out scenarios, on the robots `robots` (`"2-link"`, `"panda"`; default
/// both) under the conditions `conditions` (`"nominal"`, `"near_barrier"`,
/// `"impulsive"`, `"actuator_limits"`, `"stress"`; default all), runs of
/// `duration_two_link` (s, default 12) and `duration_panda` (s, default 8). `models` is the models
/// directory holding `xia2019-2link/` and `panda/` (the Python wrapper passes
/// the shipped models by default). Writes `report.md`, `metrics.json` and the
/// figures into `out`, replaced as a whole. `engine` is `"batched"` (the
/// default: each evaluation's scenarios in lane groups of four) or
/// `"single"` (one run per task), as `cargo xtask compare --engine`; the
/// metrics are the same (docs/compare.md, "Engines"). Returns `{"out",
/// "markdown", "metrics"}`.
#[pyfunction]
#[pyo3(signature = (out="out/compare".into(), models=None, robots=None, conditions=None, duration_two_link=None, duration_panda=None, engine="batched"))]
#[allow(clippy::too_many_arguments)]
pub fn compare<'py>(
    py: Python<'py>,
    out: PathBuf,
    models: Option<PathBuf>,
    robots: Option<Vec<String>>,
    conditions: Option<Vec<String>>,
    duration_two_link: Option<f64>,
    duration_panda: Option<f64>,
    engine: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let mut opts = CompareOptions::new(out, models.unwrap_or_else(|| PathBuf::from("models")));
    opts.engine = engine
        .parse::<experiments::sweep::Engine>()
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(format!("engine: {e}")))?;
    if let Some(r) = robots {
        opts.robots = pick("robots", r, &Robot::ALL, Robot::name)?;
    }
    if let Some(c) = conditions {
        opts.conditions = pick("conditions", c, &Condition::ALL, condition_key)?;
    }
    for (name, value, slot) in [
        (
            "duration_two_link",
            duration_two_link,
            &mut opts.sizes.duration_two_link,
        ),
        (
            "duration_panda",
            duration_panda,
            &mut opts.sizes.duration_panda,
        ),
    ] {
        if let Some(v) = value {
            if !(v.is_finite() && v > opts.window_start) {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "{name}: {v:?} s must be finite and longer than the metrics window's start ({} s)",
                    opts.window_start
                )));
            }
            *slot = v;
        }
    }
    if opts.robots.is_empty() || opts.conditions.is_empty() {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "robots and conditions need at least one entry each",
        ));
    }
    let r = py
        .detach(|| run_compare(&opts, None))
        .map_err(|e| experiment_error("compare", &e))?;
    py.check_signals()?;
    let path = r.out.join("metrics.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| NeurobarrierError::new_err(format!("reading back {}: {e}", path.display())))?;
    let metrics = py.import("json")?.call_method1("loads", (text,))?;
    let d = PyDict::new(py);
    d.set_item("out", r.out.display().to_string())?;
    d.set_item("markdown", &r.markdown)?;
    d.set_item("metrics", metrics)?;
    Ok(d)
}
