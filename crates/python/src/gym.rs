//! `Env` and `VecEnv`: sim's agent-driven environment ([`sim::Env`]) from
//! Python, the native half of `neurobarrier.gym` (Gymnasium and
//! Safety-Gymnasium conventions; the observation, reward, cost and episode
//! ends are documented in `sim::env`).
//!
//! `VecEnv` steps `num_envs` environments of one scenario in one call on
//! sim's lane-parallel vector environment ([`sim::batch::VecEnv`]: four
//! environments per lane group on the batched plant and controller, the
//! groups spread over rayon's threads), with the GIL released, and
//! resets an environment whose episode ended on its next step (Gymnasium's
//! `NEXT_STEP` autoreset: that step's action is ignored and it returns the
//! reset observation with reward 0, cost 0 and neither flag set).

use std::sync::Mutex;

use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use sim::batch::{StepOut, VecEnv};
use sim::{ActionMode, Env, EnvOptions, Scenario};

use crate::arrays::{read_vec, vec_out};
use crate::errors::sim_error;
use crate::simulate::scenario_of;

fn options(action: &str, proximity: f64, init_noise: f64) -> PyResult<EnvOptions> {
    let action = ActionMode::parse(action).ok_or_else(|| {
        PyValueError::new_err(format!(
            "action: {:?} is not \"torque\" or \"residual\"",
            crate::errors::capped(action)
        ))
    })?;
    Ok(EnvOptions {
        action,
        proximity,
        init_noise,
    })
}

/// A `sim::Env` error as a Python exception: the environment's own
/// argument checks (`proximity`, `init_noise`, `x1_0`, `x2_0`, `action`:
/// `SimError::Option`, made in `sim::env`, the one place they are checked)
/// are `ValueError`s; everything else as [`sim_error`].
fn env_error(e: &sim::SimError) -> PyErr {
    match e {
        sim::SimError::Option {
            what: what @ ("proximity" | "init_noise" | "x1_0" | "x2_0" | "action"),
            value,
            reason,
        } => PyValueError::new_err(format!("{what}: {value} {reason}")),
        other => sim_error(other),
    }
}

/// The URDF's effort limit per joint (N·m or N; NaN where none).
fn effort(s: &Scenario) -> Vec<f64> {
    s.effort_limits()
        .into_iter()
        .map(|e| e.unwrap_or(f64::NAN))
        .collect()
}

/// What `Env.step` returns: `(observation, reward, cost, terminated,
/// truncated, violation)`.
type StepResult<'py> = (Bound<'py, PyArray1<f64>>, f64, f64, bool, bool, bool);

/// One environment: `Env(scenario, action="torque", proximity=0.1,
/// init_noise=0.0, base_dir=None)`; `scenario` a path or a dict (as
/// `simulate`).
#[pyclass(name = "Env", module = "neurobarrier._native")]
pub struct PyEnv {
    /// Behind a mutex only because a pyclass must be `Sync` (the methods
    /// take `&mut self`, so `get_mut` never locks).
    env: Mutex<Env>,
    action: Vec<f64>,
    effort: Vec<f64>,
}

/// The value behind a pyclass's mutex (a poisoned one still holds a
/// usable value: no step leaves an environment half-updated).
fn inner<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

/// As [`inner`], through `&mut` (no locking).
fn inner_mut<T>(m: &mut Mutex<T>) -> &mut T {
    m.get_mut().unwrap_or_else(|p| p.into_inner())
}

#[pymethods]
impl PyEnv {
    #[new]
    #[pyo3(signature = (scenario, action="torque", proximity=0.1, init_noise=0.0, base_dir=None))]
    fn new(
        scenario: &Bound<'_, PyAny>,
        action: &str,
        proximity: f64,
        init_noise: f64,
        base_dir: Option<std::path::PathBuf>,
    ) -> PyResult<Self> {
        let o = options(action, proximity, init_noise)?;
        let s = scenario_of(scenario, base_dir)?;
        let env = Env::new(&s, o).map_err(|e| env_error(&e))?;
        Ok(Self {
            action: vec![0.0; env.dof()],
            effort: effort(&s),
            env: Mutex::new(env),
        })
    }

    /// Number of joints n.
    #[getter]
    fn dof(&self) -> usize {
        inner(&self.env).dof()
    }

    /// Steps per episode (`duration / controller_period`).
    #[getter]
    fn episode_steps(&self) -> usize {
        inner(&self.env).episode_steps()
    }

    /// The controller period (s) one step advances.
    #[getter]
    fn period(&self) -> f64 {
        inner(&self.env).period()
    }

    /// `k_a` per joint (rad), shape `(n,)`.
    #[getter]
    fn ka<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, inner(&self.env).ka())
    }

    /// The URDF's effort limits (N·m or N, NaN where none), shape `(n,)`.
    #[getter]
    fn effort_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, &self.effort)
    }

    /// The current observation `[q, q̇, x_d, ẋ_d, margin]`, shape `(5n,)`.
    #[getter]
    fn observation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, inner(&self.env).observation())
    }

    /// Starts an episode (noise seed `seed`, default the scenario's) from
    /// the scenario's initial state perturbed by `init_noise`, or from `x1`
    /// (rad) and `x2` (rad/s, default zeros) when `x1` is given; returns the
    /// observation.
    #[pyo3(signature = (seed=None, x1=None, x2=None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
        x1: Option<&Bound<'py, PyAny>>,
        x2: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let env = inner_mut(&mut self.env);
        let n = env.dof();
        let o = match (x1, x2) {
            (None, None) => env.reset(seed),
            (None, Some(_)) => {
                return Err(PyValueError::new_err(
                    "x2: give x1 with it (the initial position, rad)",
                ));
            }
            (Some(x1), x2) => {
                let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
                read_vec(x1, "x1", &mut a)?;
                if let Some(x2) = x2 {
                    read_vec(x2, "x2", &mut b)?;
                }
                env.reset_to(seed, Some((&a, &b)))
            }
        }
        .map_err(|e| env_error(&e))?;
        Ok(vec_out(py, o))
    }

    /// One step: `(observation, reward, cost, terminated, truncated,
    /// violation)`. `action`: float64 `(n,)`, finite (N·m).
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: &Bound<'py, PyAny>,
    ) -> PyResult<StepResult<'py>> {
        read_vec(action, "action", &mut self.action)?;
        let env = inner_mut(&mut self.env);
        if env.is_done() {
            return Err(PyValueError::new_err(
                "step: the episode has ended (terminated or truncated): call reset first",
            ));
        }
        let tr = env.step(&self.action).map_err(|e| sim_error(&e))?;
        Ok((
            vec_out(py, env.observation()),
            tr.reward,
            tr.cost,
            tr.terminated,
            tr.truncated,
            tr.violation,
        ))
    }
}

/// `num_envs` environments of one scenario stepped together:
/// `VecEnv(scenario, num_envs, action="torque", proximity=0.1,
/// init_noise=0.0, base_dir=None)`, on sim's lane-parallel vector
/// environment ([`sim::batch::VecEnv`]: groups of four environments on the
/// batched plant and controller, split over rayon's threads; independent
/// `sim::Env`s for a scenario the lanes do not cover).
#[pyclass(name = "VecEnv", module = "neurobarrier._native")]
pub struct PyVecEnv {
    /// Behind a mutex only because a pyclass must be `Sync` (the methods
    /// take `&mut self`, so `get_mut` never locks).
    env: Mutex<VecEnv>,
    n: usize,
    effort: Vec<f64>,
}

/// What `VecEnv.step` returns: `(observations (B, 5n), rewards, costs,
/// terminated, truncated, violation)`.
type VecStepResult<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
);

/// Fresh NumPy arrays for one step's outputs, written in place by `f`
/// (with the GIL released) through their slices: no intermediate Rust
/// buffer, no per-element Python object.
fn with_outputs<'py>(
    py: Python<'py>,
    b: usize,
    n: usize,
    f: impl FnOnce(StepOut<'_>) -> Result<(), sim::SimError> + Send,
) -> PyResult<VecStepResult<'py>> {
    let obs = PyArray2::<f64>::zeros(py, [b, 5 * n], false);
    let reward = PyArray1::<f64>::zeros(py, b, false);
    let cost = PyArray1::<f64>::zeros(py, b, false);
    let terminated = PyArray1::<bool>::zeros(py, b, false);
    let truncated = PyArray1::<bool>::zeros(py, b, false);
    let violation = PyArray1::<bool>::zeros(py, b, false);
    {
        let mut o = obs.readwrite();
        let mut r = reward.readwrite();
        let mut c = cost.readwrite();
        let mut te = terminated.readwrite();
        let mut tr = truncated.readwrite();
        let mut vi = violation.readwrite();
        let contiguous = |e: numpy::AsSliceError| {
            PyValueError::new_err(format!("internal: a new array is not contiguous ({e})"))
        };
        let out = StepOut {
            obs: o.as_slice_mut().map_err(contiguous)?,
            reward: r.as_slice_mut().map_err(contiguous)?,
            cost: c.as_slice_mut().map_err(contiguous)?,
            terminated: te.as_slice_mut().map_err(contiguous)?,
            truncated: tr.as_slice_mut().map_err(contiguous)?,
            violation: vi.as_slice_mut().map_err(contiguous)?,
        };
        py.detach(|| f(out)).map_err(|e| sim_error(&e))?;
    }
    Ok((obs, reward, cost, terminated, truncated, violation))
}

#[pymethods]
impl PyVecEnv {
    #[new]
    #[pyo3(signature = (scenario, num_envs, action="torque", proximity=0.1, init_noise=0.0, base_dir=None))]
    fn new(
        scenario: &Bound<'_, PyAny>,
        num_envs: usize,
        action: &str,
        proximity: f64,
        init_noise: f64,
        base_dir: Option<std::path::PathBuf>,
    ) -> PyResult<Self> {
        if num_envs == 0 || num_envs > 1 << 20 {
            return Err(PyValueError::new_err(format!(
                "num_envs: {num_envs} is not in 1..=1048576"
            )));
        }
        let o = options(action, proximity, init_noise)?;
        let s = scenario_of(scenario, base_dir)?;
        let env = VecEnv::new(&s, o, num_envs).map_err(|e| env_error(&e))?;
        Ok(Self {
            n: env.dof(),
            effort: effort(&s),
            env: Mutex::new(env),
        })
    }

    /// Number of environments.
    #[getter]
    fn num_envs(&self) -> usize {
        inner(&self.env).len()
    }

    /// Number of joints n.
    #[getter]
    fn dof(&self) -> usize {
        self.n
    }

    /// Steps per episode.
    #[getter]
    fn episode_steps(&self) -> usize {
        inner(&self.env).episode_steps()
    }

    /// `k_a` per joint (rad), shape `(n,)`.
    #[getter]
    fn ka<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, inner(&self.env).ka())
    }

    /// The URDF's effort limits (N·m or N, NaN where none), shape `(n,)`.
    #[getter]
    fn effort_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, &self.effort)
    }

    /// Why the environments run as independent single environments (a
    /// scenario feature the lanes do not cover), or `None` on the lanes.
    #[getter]
    fn fallback_reason(&self) -> Option<&'static str> {
        inner(&self.env).fallback_reason()
    }

    /// Resets every environment (environment `i` gets noise seed `seed + i`
    /// when `seed` is given, else environment 0's current seed + i);
    /// returns the observations, shape `(num_envs, 5n)`.
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let env = inner_mut(&mut self.env);
        let base = seed.unwrap_or(env.seeds()[0]);
        let (b, n) = (env.len(), self.n);
        let (obs, ..) = with_outputs(py, b, n, |out| env.reset(base, out))?;
        Ok(obs)
    }

    /// One step of every environment: `actions` float64 `(num_envs, n)`,
    /// finite (N·m). Returns `(observations (num_envs, 5n), rewards,
    /// costs, terminated, truncated, violation)` (the last five shape
    /// `(num_envs,)`), new arrays written in place by the engine. An
    /// environment whose episode ended at the previous step is reset
    /// instead (its seed advanced by `num_envs`).
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<VecStepResult<'py>> {
        let env = inner_mut(&mut self.env);
        let (b, n) = (env.len(), self.n);
        if actions.shape() != [b, n] {
            return Err(PyValueError::new_err(format!(
                "actions: expected a float64 array of shape ({b}, {n}), got shape {:?}",
                actions.shape()
            )));
        }
        let a = actions.as_array();
        if let Some(((i, j), x)) = a.indexed_iter().find(|(_, x)| !x.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "actions: entry ({i}, {j}) is {x}: actions must be finite (N·m)"
            )));
        }
        // a C-contiguous array (the Python wrapper passes one) is read in
        // place; any other layout is copied once
        let copied: Vec<f64>;
        let flat: &[f64] = match actions.as_slice() {
            Ok(v) => v,
            Err(_) => {
                copied = a.iter().copied().collect();
                &copied
            }
        };
        with_outputs(py, b, n, |out| env.step(flat, out))
    }
}
