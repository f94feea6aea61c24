//! `Env` and `VecEnv`: sim's agent-driven environment ([`sim::Env`]) from
//! Python, the native half of `neurobarrier.gym` (Gymnasium and
//! Safety-Gymnasium conventions; the observation, reward, cost and episode
//! ends are documented in `sim::env`).
//!
//! `VecEnv` steps `num_envs` environments of one scenario in one call, with
//! the GIL released and the environments spread over rayon's threads, and
//! resets an environment whose episode ended on its next step (Gymnasium's
//! `NEXT_STEP` autoreset: that step's action is ignored and it returns the
//! reset observation with reward 0, cost 0 and neither flag set).

use std::sync::Mutex;

use numpy::{PyArray1, PyArray2, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;
use sim::{ActionMode, Env, EnvOptions, Scenario, Transition};

use crate::arrays::{read_vec, row_major_out, vec_out};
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
/// init_noise=0.0, base_dir=None)`.
#[pyclass(name = "VecEnv", module = "neurobarrier._native")]
pub struct PyVecEnv {
    /// Behind a mutex only because a pyclass must be `Sync`.
    envs: Mutex<Vec<Env>>,
    /// Noise seed of each environment's current episode.
    seeds: Vec<u64>,
    /// Whether the environment's episode ended at the last step.
    ended: Vec<bool>,
    out: Vec<Transition>,
    obs: Vec<f64>,
    n: usize,
    effort: Vec<f64>,
}

impl PyVecEnv {
    fn gather(&mut self) {
        let w = 5 * self.n;
        let envs = inner_mut(&mut self.envs);
        for (row, e) in self.obs.chunks_exact_mut(w).zip(envs.iter()) {
            row.copy_from_slice(e.observation());
        }
    }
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
        let first = Env::new(&s, o).map_err(|e| env_error(&e))?;
        let n = first.dof();
        let mut envs = Vec::new();
        envs.try_reserve_exact(num_envs).map_err(|_| {
            PyValueError::new_err(format!(
                "num_envs: {num_envs} environments cannot be allocated"
            ))
        })?;
        envs.push(first);
        for _ in 1..num_envs {
            envs.push(Env::new(&s, o).map_err(|e| env_error(&e))?);
        }
        let mut v = Self {
            seeds: vec![s.seed; num_envs],
            ended: vec![false; num_envs],
            out: vec![Transition::default(); num_envs],
            obs: vec![0.0; num_envs * 5 * n],
            effort: effort(&s),
            envs: Mutex::new(envs),
            n,
        };
        v.gather();
        Ok(v)
    }

    /// Number of environments.
    #[getter]
    fn num_envs(&self) -> usize {
        self.seeds.len()
    }

    /// Number of joints n.
    #[getter]
    fn dof(&self) -> usize {
        self.n
    }

    /// Steps per episode.
    #[getter]
    fn episode_steps(&self) -> usize {
        inner(&self.envs)[0].episode_steps()
    }

    /// `k_a` per joint (rad), shape `(n,)`.
    #[getter]
    fn ka<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, inner(&self.envs)[0].ka())
    }

    /// The URDF's effort limits (N·m or N, NaN where none), shape `(n,)`.
    #[getter]
    fn effort_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_out(py, &self.effort)
    }

    /// Resets every environment (environment `i` gets noise seed `seed + i`
    /// when `seed` is given, else the scenario's seed + i); returns the
    /// observations, shape `(num_envs, 5n)`.
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let base = seed.unwrap_or(self.seeds[0]);
        let b = self.seeds.len();
        for (i, s) in self.seeds.iter_mut().enumerate() {
            *s = base.wrapping_add(i as u64);
        }
        let seeds = &self.seeds;
        let envs = inner_mut(&mut self.envs);
        py.detach(|| {
            envs.par_iter_mut()
                .zip(seeds.par_iter())
                .try_for_each(|(e, s)| e.reset(Some(*s)).map(|_| ()))
        })
        .map_err(|e| sim_error(&e))?;
        self.ended.iter_mut().for_each(|x| *x = false);
        self.gather();
        row_major_out(py, b, 5 * self.n, &self.obs)
    }

    /// One step of every environment: `actions` float64 `(num_envs, n)`,
    /// finite (N·m). Returns `(observations (num_envs, 5n), rewards,
    /// costs, terminated, truncated, violation)` (the last five shape
    /// `(num_envs,)`). An environment whose episode ended at the previous
    /// step is reset instead (its seed advanced by `num_envs`).
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<(
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray1<bool>>,
    )> {
        let (b, n) = (self.seeds.len(), self.n);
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
        let stride = b as u64;
        let envs = inner_mut(&mut self.envs);
        let res = py.detach(|| {
            envs.par_iter_mut()
                .zip(self.out.par_iter_mut())
                .zip(self.ended.par_iter_mut())
                .zip(self.seeds.par_iter_mut())
                .zip(flat.par_chunks_exact(n.max(1)))
                .try_for_each(|((((e, out), ended), seed), act)| {
                    if *ended {
                        *seed = seed.wrapping_add(stride);
                        e.reset(Some(*seed))?;
                        *out = Transition::default();
                        *ended = false;
                    } else {
                        *out = e.step(act)?;
                        *ended = out.terminated || out.truncated;
                    }
                    Ok::<(), sim::SimError>(())
                })
        });
        res.map_err(|e| sim_error(&e))?;
        self.gather();
        let pick = |f: fn(&Transition) -> f64| self.out.iter().map(f).collect::<Vec<f64>>();
        let flag = |f: fn(&Transition) -> bool| self.out.iter().map(f).collect::<Vec<bool>>();
        Ok((
            row_major_out(py, b, 5 * n, &self.obs)?,
            PyArray1::from_vec(py, pick(|t| t.reward)),
            PyArray1::from_vec(py, pick(|t| t.cost)),
            PyArray1::from_vec(py, flag(|t| t.terminated)),
            PyArray1::from_vec(py, flag(|t| t.truncated)),
            PyArray1::from_vec(py, flag(|t| t.violation)),
        ))
    }
}
