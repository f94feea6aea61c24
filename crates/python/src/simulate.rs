//! `simulate(scenario)` and `load_scenario(path)`: sim's closed loop from
//! Python, with the GIL released while it steps and Ctrl-C honoured.
//!
//! A scenario is a path to a TOML file or a dict of the same shape (the
//! format of docs/scenario-format.md; unknown keys raise `ScenarioError`
//! naming the key). The run is sim's steppable `Simulation`: it advances
//! `CHUNK` controller periods at a time with the GIL released
//! (`Python::detach`), then checks for signals, so a long run can be
//! interrupted with Ctrl-C (`KeyboardInterrupt`) and other Python threads run
//! meanwhile. The result is a dict: `trace` (NumPy arrays), `metrics` (the
//! dict `metrics.json` holds, without `provenance`), `outcome`,
//! `final_weights` and `network`.

use std::path::{Path, PathBuf};
use std::time::Instant;

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use sim::{RunOutput, Scenario, Signal, Simulation};

use crate::arrays::{col_major_out, row_major_out, vec_out};
use crate::errors::{ScenarioError, scenario_error, sim_error};

/// Controller periods stepped between two signal checks: about 2–20 ms of
/// work for the shipped scenarios, so Ctrl-C answers promptly.
const CHUNK: usize = 2000;

/// Deepest nesting of dicts and lists in a scenario dict: 32 levels (a
/// scenario has 3). Deeper is refused before the recursion could exhaust
/// the stack.
pub const MAX_SCENARIO_DEPTH: usize = 32;

/// Most values (dict entries, list items, scalars) in one scenario dict:
/// 1 048 576.
pub const MAX_SCENARIO_VALUES: usize = 1 << 20;

/// The state of one bounded conversion of a scenario dict: the containers
/// on the current path (for cycles) and the values seen so far.
struct Convert {
    /// `id()` of each dict or list from the root to the current value.
    path_ids: Vec<usize>,
    /// Values converted so far.
    values: usize,
}

/// A Python value (from a scenario dict) as a TOML value; `path` names it
/// (`controller.k1[0]`) in errors. The conversion is bounded: nesting
/// deeper than [`MAX_SCENARIO_DEPTH`], more than [`MAX_SCENARIO_VALUES`]
/// values and a container that contains itself are refused with a
/// `ScenarioError` naming the path; a value of an unsupported type (also a
/// `tolist()` whose result again needs `tolist()`) with a `TypeError`. A dict is read from a snapshot of its items, so a value's
/// `__float__` that changes the dict cannot break the iteration; an
/// entry's own exception is kept as the cause.
fn to_toml(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<toml::Value> {
    let mut c = Convert {
        path_ids: Vec::new(),
        values: 0,
    };
    c.value(obj, path, true)
}

/// `path` for messages: the root is `<dict>`.
fn shown(path: &str) -> &str {
    if path.is_empty() { "<dict>" } else { path }
}

impl Convert {
    fn value(&mut self, obj: &Bound<'_, PyAny>, path: &str, tolist: bool) -> PyResult<toml::Value> {
        self.values += 1;
        if self.values > MAX_SCENARIO_VALUES {
            return Err(ScenarioError::new_err(format!(
                "scenario {}: more than {MAX_SCENARIO_VALUES} values in the dict (the limit)",
                shown(path)
            )));
        }
        let py = obj.py();
        let typed = |what: &'static str| {
            move |cause: PyErr| {
                let e = ScenarioError::new_err(format!(
                    "scenario {}: {what} ({})",
                    shown(path),
                    crate::errors::capped(&cause.to_string())
                ));
                e.set_cause(py, Some(cause));
                e
            }
        };
        if obj.is_instance_of::<PyBool>() {
            return Ok(toml::Value::Boolean(obj.extract()?));
        }
        if obj.is_instance_of::<PyInt>() {
            let i: i64 = obj.extract().map_err(|_| {
                ScenarioError::new_err(format!(
                    "scenario {}: integer out of the 64-bit range",
                    shown(path)
                ))
            })?;
            return Ok(toml::Value::Integer(i));
        }
        if obj.is_instance_of::<PyFloat>() {
            return Ok(toml::Value::Float(
                obj.extract().map_err(typed("expected a float"))?,
            ));
        }
        if obj.is_instance_of::<PyString>() {
            return Ok(toml::Value::String(obj.extract()?));
        }
        let is_dict = obj.cast::<PyDict>().is_ok();
        let is_list = obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>();
        if is_dict || is_list {
            let id = obj.as_ptr() as usize;
            if self.path_ids.contains(&id) {
                return Err(ScenarioError::new_err(format!(
                    "scenario {}: the {} contains itself",
                    shown(path),
                    if is_dict { "dict" } else { "list" }
                )));
            }
            if self.path_ids.len() >= MAX_SCENARIO_DEPTH {
                return Err(ScenarioError::new_err(format!(
                    "scenario {}: nested deeper than {MAX_SCENARIO_DEPTH} levels (the limit)",
                    shown(path)
                )));
            }
            self.path_ids.push(id);
            let v = if let Ok(d) = obj.cast::<PyDict>() {
                self.table(d, path)
            } else {
                self.array(obj, path)
            };
            self.path_ids.pop();
            return v;
        }
        if tolist && obj.hasattr("tolist")? {
            // A NumPy array or scalar: its Python equivalent, converted once
            // (a `tolist()` that returns itself, or another such object, is refused).
            let plain = obj
                .call_method0("tolist")
                .map_err(typed("tolist() failed"))?;
            return self.value(&plain, path, false);
        }
        Err(PyTypeError::new_err(format!(
            "scenario {}: unsupported value of type {}{}",
            shown(path),
            obj.get_type().name()?,
            if tolist {
                ""
            } else {
                " (returned by tolist())"
            }
        )))
    }

    fn table(&mut self, d: &Bound<'_, PyDict>, path: &str) -> PyResult<toml::Value> {
        let mut t = toml::Table::new();
        // a snapshot: a value's __float__ or __eq__ may change the dict
        for item in d.items().iter() {
            let (k, v): (Bound<'_, PyAny>, Bound<'_, PyAny>) = item.extract()?;
            let key: String = k.extract().map_err(|_| {
                ScenarioError::new_err(format!(
                    "scenario {}: keys must be str, got {}",
                    shown(path),
                    crate::errors::capped(&k.repr().map_or_else(|_| "?".into(), |r| r.to_string()))
                ))
            })?;
            let sub = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            let value = self.value(&v, &sub, true)?;
            t.insert(key, value);
        }
        Ok(toml::Value::Table(t))
    }

    fn array(&mut self, obj: &Bound<'_, PyAny>, path: &str) -> PyResult<toml::Value> {
        let mut a = Vec::new();
        for (i, v) in obj.try_iter()?.enumerate() {
            a.push(self.value(&v?, &format!("{path}[{i}]"), true)?);
        }
        Ok(toml::Value::Array(a))
    }
}

/// A TOML value as a Python object.
fn from_toml<'py>(py: Python<'py>, v: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        toml::Value::String(s) => s.into_pyobject(py)?.into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(f) => f.into_pyobject(py)?.into_any(),
        toml::Value::Boolean(b) => b.into_pyobject(py)?.to_owned().into_any(),
        toml::Value::Datetime(d) => d.to_string().into_pyobject(py)?.into_any(),
        toml::Value::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(from_toml(py, x)?)?;
            }
            l.into_any()
        }
        toml::Value::Table(t) => {
            let d = PyDict::new(py);
            for (k, x) in t {
                d.set_item(k, from_toml(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// A JSON value as a Python object (`null` — also a NaN metric — is `None`).
pub(crate) fn from_json<'py>(
    py: Python<'py>,
    v: &serde_json::Value,
) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        serde_json::Value::Null => py.None().into_bound(py),
        serde_json::Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        serde_json::Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any()
            }
        }
        serde_json::Value::String(s) => s.into_pyobject(py)?.into_any(),
        serde_json::Value::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(from_json(py, x)?)?;
            }
            l.into_any()
        }
        serde_json::Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, from_json(py, x)?)?;
            }
            d.into_any()
        }
    })
}

pub(crate) fn to_json<T: serde::Serialize>(x: &T) -> PyResult<serde_json::Value> {
    serde_json::to_value(x).map_err(|e| PyValueError::new_err(format!("serialising: {e}")))
}

/// The scenario a Python argument describes.
pub(crate) fn scenario_of(obj: &Bound<'_, PyAny>, base_dir: Option<PathBuf>) -> PyResult<Scenario> {
    if let Ok(d) = obj.cast::<PyDict>() {
        let value = to_toml(d.as_any(), "")?;
        let base = match base_dir {
            Some(b) => b,
            None => std::env::current_dir().map_err(|e| {
                PyValueError::new_err(format!("base_dir: cannot read the current directory: {e}"))
            })?,
        };
        return Scenario::from_toml_value(value, &base, "<dict>").map_err(|e| scenario_error(&e));
    }
    let path: PathBuf = obj.extract().map_err(|_| {
        PyTypeError::new_err("scenario: expected a path (str or os.PathLike) or a dict")
    })?;
    Scenario::from_file(&path).map_err(|e| scenario_error(&e))
}

/// Reads a scenario TOML file into a dict of the same shape, with
/// `robot.urdf` made absolute (relative to the file), so that
/// `simulate(load_scenario(p))` runs from any directory.
#[pyfunction]
pub fn load_scenario<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, PyAny>> {
    let text = sim::limits::read_scenario_text(&path, sim::limits::MAX_SCENARIO_BYTES)
        .map_err(|e| scenario_error(&e))?;
    let mut table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        ScenarioError::new_err(format!("{}: {}", path.display(), e.message().trim()))
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    if let Some(toml::Value::Table(robot)) = table.get_mut("robot")
        && let Some(toml::Value::String(u)) = robot.get_mut("urdf")
    {
        let abs = dir.join(&*u);
        let abs = std::path::absolute(&abs).unwrap_or(abs);
        *u = abs.display().to_string();
    }
    from_toml(py, &toml::Value::Table(table))
}

/// Steps `sim` to its end, `CHUNK` periods at a time with the GIL released,
/// checking for Ctrl-C in between. Returns the stepping wall time (s).
fn step_to_end(py: Python<'_>, sim: &mut Simulation) -> PyResult<f64> {
    let clock = Instant::now();
    loop {
        let more = py.detach(|| {
            for _ in 0..CHUNK {
                if !sim.step() {
                    return false;
                }
            }
            true
        });
        if !more {
            return Ok(clock.elapsed().as_secs_f64());
        }
        py.check_signals()?;
    }
}

fn trace_dict<'py>(py: Python<'py>, out: &RunOutput) -> PyResult<Bound<'py, PyDict>> {
    let tr = &out.trace;
    let (rows, n) = (tr.len(), tr.dof());
    let d = PyDict::new(py);
    d.set_item("t", vec_out(py, &tr.t))?;
    for sig in Signal::ALL {
        d.set_item(sig.stem(), row_major_out(py, rows, n, tr.raw(sig))?)?;
    }
    d.set_item("v1", vec_out(py, &tr.v1))?;
    // the optional signals of an [actuator] / [sensing] run
    // (`tau_delivered`, `x1_measured`, `x2_measured`), (rows, n)
    for stem in tr.extra_stems() {
        if let Some(v) = tr.extra(stem) {
            d.set_item(stem, row_major_out(py, rows, n, v)?)?;
        }
    }
    Ok(d)
}

/// A Python callable as a bound function of one joint (issue 28):
/// `f(t)` returns `(k_l, dk_l/dt, d²k_l/dt², k_u, dk_u/dt, d²k_u/dt²)`
/// (six floats, rad, rad/s, rad/s²). Called once per control step with
/// the GIL taken (the step itself runs with it released); an exception
/// raised inside is kept in `raised` and re-raised by `simulate` as it is.
struct PyBoundFn {
    func: Py<PyAny>,
    joint: String,
    raised: std::sync::Arc<std::sync::Mutex<Option<PyErr>>>,
}

impl control::barrier::BoundFn for PyBoundFn {
    fn bounds(
        &self,
        t: f64,
    ) -> Result<control::barrier::BoundSample, control::barrier::BoundFnError> {
        Python::attach(|py| {
            let r = self
                .func
                .call1(py, (t,))
                .and_then(|v| v.extract::<(f64, f64, f64, f64, f64, f64)>(py));
            match r {
                Ok((l, dl, ddl, u, du, ddu)) => Ok(control::barrier::BoundSample {
                    lower: (l, dl, ddl),
                    upper: (u, du, ddu),
                }),
                Err(e) => {
                    let msg = format!("barrier_fn[{:?}] at t = {t}: {e}", self.joint);
                    if let Ok(mut slot) = self.raised.lock()
                        && slot.is_none()
                    {
                        *slot = Some(e);
                    }
                    Err(control::barrier::BoundFnError(msg))
                }
            }
        })
    }
}

/// The exception a bound function raised, if any (taken out of the slot).
fn raised(slot: &std::sync::Mutex<Option<PyErr>>) -> Option<PyErr> {
    slot.lock().ok().and_then(|mut s| s.take())
}

/// Runs a scenario (a path or a dict, relative paths in a dict taken from
/// `base_dir`, default the current directory) and returns a dict:
/// `trace` (`t` (rows,), s; `x1`, `xd`, `x2`, `alpha`, `alpha_dot`, `e`, `z`,
/// `tau`, `w_norm` (rows, n); `v1` (rows,); with an `[actuator]` also
/// `tau_delivered`, with `[sensing]` `x1_measured` and `x2_measured`
/// (rows, n)), `metrics`, `outcome`, `final_weights` (nodes, n) and
/// `network` (`nodes`, `weights`).
#[pyfunction]
///
/// `barrier_fn`: a dict `{joint name: f}` of bound functions (issue 28) for
/// a scenario with a `[barrier]` section: `f(t)` returns the six floats
/// `(k_l, k̇_l, k̈_l, k_u, k̇_u, k̈_u)` of that joint at `t` (s), in absolute
/// joint coordinates (or of the error with `on = "error"`); it replaces the
/// joint's bounds of the section. It is checked on the sample grid before
/// the run and called once per control step; an exception raised inside it
/// propagates out of `simulate` unchanged.
#[pyo3(signature = (scenario, base_dir=None, barrier_fn=None))]
pub fn simulate<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    base_dir: Option<PathBuf>,
    barrier_fn: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut s = scenario_of(scenario, base_dir)?;
    let slot = std::sync::Arc::new(std::sync::Mutex::new(None));
    if let Some(fns) = barrier_fn {
        for (k, f) in fns.iter() {
            let joint: String = k
                .extract()
                .map_err(|_| PyTypeError::new_err("barrier_fn: keys must be joint names (str)"))?;
            if !f.is_callable() {
                return Err(PyTypeError::new_err(format!(
                    "barrier_fn[{joint:?}]: expected a callable f(t) -> 6 floats"
                )));
            }
            let bf = PyBoundFn {
                func: f.clone().unbind(),
                joint: joint.clone(),
                raised: std::sync::Arc::clone(&slot),
            };
            s = match s.with_barrier_profile(&joint, control::barrier::Profile::custom(bf)) {
                Ok(s) => s,
                Err(e) => return Err(raised(&slot).unwrap_or_else(|| scenario_error(&e))),
            };
        }
    }
    let mut sim = Simulation::new(&s).map_err(|e| sim_error(&e))?;
    let wall = step_to_end(py, &mut sim)?;
    if let Some(e) = raised(&slot) {
        return Err(e);
    }
    let mut out = sim.finish();
    // As `cargo xtask simulate`: the wall time of the stepping loop.
    out.metrics.set_wall_time(wall);
    result_dict(py, &out, s.dof())
}

/// The dict [`simulate`] returns, for any run's output (also
/// `ExternalLoop.finish`'s).
pub(crate) fn result_dict<'py>(
    py: Python<'py>,
    out: &RunOutput,
    n: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let result = PyDict::new(py);
    result.set_item("trace", trace_dict(py, out)?)?;
    result.set_item("metrics", from_json(py, &to_json(&out.metrics)?)?)?;
    result.set_item("outcome", from_json(py, &to_json(&out.outcome)?)?)?;
    result.set_item(
        "final_weights",
        col_major_out(py, out.network.nodes, n, &out.final_weights)?,
    )?;
    result.set_item("network", from_json(py, &to_json(&out.network)?)?)?;
    Ok(result)
}
