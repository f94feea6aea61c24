//! A scenario's closed loop one controller period at a time, driven from
//! outside: the environment of a reinforcement-learning agent
//! (Gymnasium/Safety-Gymnasium conventions, used by `neurobarrier.gym`).
//!
//! An [`Env`] holds a [`Simulation`] of the scenario whose controller is an
//! [`Injected`] wrapper: in [`ActionMode::Torque`] the action *is* the
//! commanded torque (the scenario's controller is not built); in
//! [`ActionMode::Residual`] the torque is the scenario's controller's plus
//! the action, so a zero action reproduces the project's controller
//! exactly (a baseline policy) and a policy learns a correction to it. The
//! plant, its disturbance, the actuator and sensing models, the measurement
//! noise and the weights' integration are the scenario's, unchanged.
//!
//! Per step `k` (time `t_k = k·T_c`, `T_c` the controller period):
//! - **observation** (length `5n`): `[q, q̇, x_d, ẋ_d, m]` at `t_{k+1}`, with
//!   the barrier margin `m_i = k_a,i − |q_i − c_i|` (rad; `c` the barrier
//!   centre, negative past the barrier), or, with a `[barrier]` section's
//!   moving bounds, `m_i = min(q_i − k_l,i(t), k_u,i(t) − q_i)`;
//! - **reward** `r = −Σ_i e_i² ` with `e = q − x_d` at `t_{k+1}` (rad²): the
//!   tracking error's square, the quadratic cost of safe-control-gym's
//!   tracking tasks;
//! - **cost** `c = Σ_i [clamp(1 − m_i / (p·k_a,i), 0, 1) + 1{m_i ≤ 0}]`: a
//!   ramp from 0 at a margin of `p·k_a` (`p` = [`EnvOptions::proximity`],
//!   default 0.1, "within 10 % of the barrier") to 1 at the barrier, plus 1
//!   per joint past it (Safety-Gymnasium: a non-negative cost per step);
//!   with moving bounds, half their width at `t` takes the place of `k_a`;
//! - **terminated** when a joint reaches its barrier (`m_i ≤ 0`), the
//!   controller refuses the sample, or the state stops being finite;
//!   **truncated** after the scenario's `duration / T_c` steps. A state
//!   that stops being finite ends the episode with reward 0, cost `2n` and
//!   the observation's non-finite entries set to 0.
//!
//! The observation is the plant's true state: an `[sensing]` chain and the
//! measurement noise act on what the scenario's controller measures
//! (residual mode), not on the observation.
//!
//! Construction and [`Env::reset`] allocate (the loop is rebuilt from the
//! scenario, so weights, filters and noise start afresh); [`Env::step`]
//! allocates nothing.

use control::{Controller, Diagnostics, Reference, StepError};

use crate::error::SimError;
use crate::metrics::Outcome;
use crate::plant::Integrated;
use crate::reference::SinusoidReference;
use crate::rigid_body::RigidBodyPlant;
use crate::run::{LoopOptions, Simulation};
use crate::scenario::Scenario;

/// What an action means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ActionMode {
    /// The action is the commanded torque `τ` (N·m, length n); the
    /// scenario's controller is not used.
    #[default]
    Torque,
    /// `τ = τ_ctrl + a`: the action `a` (N·m) is added to the torque of the
    /// scenario's `[controller]`; `a = 0` is that controller.
    Residual,
}

impl ActionMode {
    /// `"torque"` or `"residual"`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "torque" => Some(Self::Torque),
            "residual" => Some(Self::Residual),
            _ => None,
        }
    }
}

/// Options of an [`Env`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvOptions {
    /// What an action means (default [`ActionMode::Torque`]).
    pub action: ActionMode,
    /// The cost's proximity band as a fraction of `k_a` (default 0.1): the
    /// cost ramps from 0 at a margin of `proximity·k_a` to 1 at the
    /// barrier. In (0, 1].
    pub proximity: f64,
    /// Half-width (rad) of a uniform perturbation of each joint's initial
    /// position at every [`Env::reset`], drawn from the episode's seed
    /// (ChaCha8) and kept at least 10 % of `k_a` inside the barrier; 0
    /// (the default) starts every episode at the scenario's state. ≥ 0.
    pub init_noise: f64,
}

impl Default for EnvOptions {
    fn default() -> Self {
        Self {
            action: ActionMode::Torque,
            proximity: 0.1,
            init_noise: 0.0,
        }
    }
}

/// What one [`Env::step`] returned (the observation is in
/// [`Env::observation`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Transition {
    /// `−‖e‖²` at the new state (rad²).
    pub reward: f64,
    /// Barrier proximity and violation cost (module doc), ≥ 0.
    pub cost: f64,
    /// The episode ended at the barrier, by a refused sample or a
    /// non-finite state.
    pub terminated: bool,
    /// The episode reached the scenario's duration.
    pub truncated: bool,
    /// Some joint is at or past its barrier at the new state.
    pub violation: bool,
}

/// The controller of an [`Env`]'s loop: the action, or the scenario's
/// controller plus the action ([`ActionMode`]).
pub struct Injected {
    inner: Option<Box<dyn Controller + Send>>,
    action: Vec<f64>,
    diag: Diagnostics,
}

impl std::fmt::Debug for Injected {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Injected")
            .field("inner", &self.inner.as_ref().map(|c| c.name()))
            .field("action", &self.action)
            .finish()
    }
}

impl Injected {
    /// The action (N·m, length n) the next `compute` uses.
    pub fn action_mut(&mut self) -> &mut [f64] {
        &mut self.action
    }
}

impl Controller for Injected {
    fn dof(&self) -> usize {
        self.action.len()
    }

    fn name(&self) -> &'static str {
        match &self.inner {
            Some(_) => "residual",
            None => "torque",
        }
    }

    fn compute(
        &mut self,
        x1: &[f64],
        x2: &[f64],
        r: &Reference<'_>,
        tau: &mut [f64],
    ) -> Result<(), StepError> {
        match &mut self.inner {
            Some(c) => {
                c.compute(x1, x2, r, tau)?;
                for (t, a) in tau.iter_mut().zip(&self.action) {
                    *t += a;
                }
            }
            None => {
                tau.copy_from_slice(&self.action);
                let d = &mut self.diag;
                for i in 0..tau.len() {
                    d.e[i] = x1[i] - r.xd[i];
                    d.z[i] = x2[i] - r.xd_dot[i];
                    d.alpha[i] = r.xd_dot[i];
                    d.alpha_dot[i] = r.xd_ddot[i];
                    d.tau2[i] = tau[i];
                }
                d.v1 = 0.5 * d.e.iter().map(|e| e * e).sum::<f64>();
            }
        }
        Ok(())
    }

    fn adapt(&mut self, dt: f64) {
        if let Some(c) = &mut self.inner {
            c.adapt(dt);
        }
    }

    fn adaptive_len(&self) -> usize {
        self.inner.as_ref().map_or(0, |c| c.adaptive_len())
    }

    fn adaptive_state(&self) -> &[f64] {
        self.inner.as_ref().map_or(&[], |c| c.adaptive_state())
    }

    fn adaptive_state_mut(&mut self) -> &mut [f64] {
        match &mut self.inner {
            Some(c) => c.adaptive_state_mut(),
            None => &mut [],
        }
    }

    fn adaptive_derivative(&self, w: &[f64], out: &mut [f64]) {
        if let Some(c) = &self.inner {
            c.adaptive_derivative(w, out);
        }
    }

    fn diagnostics(&self) -> &Diagnostics {
        match &self.inner {
            Some(c) => c.diagnostics(),
            None => &self.diag,
        }
    }

    fn observe_applied(&mut self, applied: &[f64]) {
        if let Some(c) = &mut self.inner {
            c.observe_applied(applied);
        }
    }

    fn set_time(&mut self, t: f64) {
        if let Some(c) = &mut self.inner {
            c.set_time(t);
        }
    }
}

/// A scenario's closed loop stepped by an agent (module doc).
pub struct Env {
    scenario: Scenario,
    opts: EnvOptions,
    sim: Simulation<Injected, Integrated<RigidBodyPlant>>,
    reference: SinusoidReference,
    n: usize,
    period: f64,
    steps: usize,
    k: usize,
    ka: Vec<f64>,
    centre: Vec<f64>,
    /// A `[barrier]` section's moving bounds in absolute coordinates, and
    /// whether they bound the error (shifted by `x_d`).
    moving: Option<(control::barrier::Barrier, bool)>,
    /// The bounds `(k_l, k_u)` (rad) at the observation's time.
    bounds: Vec<(f64, f64)>,
    /// Half the bounds' width (rad): the cost's scale (`k_a` for a constant
    /// symmetric barrier).
    half: Vec<f64>,
    obs: Vec<f64>,
    xd: Vec<f64>,
    xd_dot: Vec<f64>,
    xd_ddot: Vec<f64>,
    ended: bool,
}

impl std::fmt::Debug for Env {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Env")
            .field("scenario", &self.scenario.name())
            .field("action", &self.opts.action)
            .field("k", &self.k)
            .finish()
    }
}

/// The loop of `s` with an [`Injected`] controller, traces and analyses
/// reduced to what an episode needs.
fn build(
    s: &Scenario,
    action: ActionMode,
    x0: Option<(&[f64], &[f64])>,
) -> Result<Simulation<Injected, Integrated<RigidBodyPlant>>, SimError> {
    let (x1_0, x2_0) = x0.unwrap_or((s.x1_0(), s.x2_0()));
    let (ctrl, opts) = Simulation::scenario_parts(s)?;
    let n = s.dof();
    let inner = match action {
        ActionMode::Residual => Some(ctrl),
        ActionMode::Torque => None,
    };
    let injected = Injected {
        inner,
        action: vec![0.0; n],
        diag: Diagnostics::zeros(n, 0),
    };
    let periods = opts.periods;
    let opts = LoopOptions {
        // one trace row: an episode is read through the observations
        trace_decimation: periods.max(1),
        approximation_stride: None,
        model_analysis: false,
        ..opts
    };
    let plant = Integrated::new(s.plant(), s.dt())?;
    Simulation::from_parts(
        plant,
        Box::new(injected),
        s.reference().clone(),
        x1_0,
        x2_0,
        opts,
    )?
    .with_scenario_devices(s)
}

impl Env {
    /// The environment of scenario `s` (its noise seed as given).
    ///
    /// # Errors
    /// [`SimError::Option`] for a `proximity` outside (0, 1]; any error of
    /// building the scenario's loop ([`Simulation::new`]).
    pub fn new(s: &Scenario, opts: EnvOptions) -> Result<Self, SimError> {
        if !(opts.proximity > 0.0 && opts.proximity <= 1.0) {
            return Err(SimError::Option {
                what: "proximity",
                value: format!("{:?}", opts.proximity),
                reason: "must lie in (0, 1] (a fraction of k_a)",
            });
        }
        if !(opts.init_noise >= 0.0 && opts.init_noise.is_finite()) {
            return Err(SimError::Option {
                what: "init_noise",
                value: format!("{:?}", opts.init_noise),
                reason: "must be finite and ≥ 0 (rad)",
            });
        }
        let sim = build(s, opts.action, None)?;
        let n = s.dof();
        let period = s.controller_period();
        let mut env = Self {
            scenario: s.clone(),
            opts,
            sim,
            reference: s.reference().clone(),
            n,
            period,
            steps: s.periods(),
            k: 0,
            ka: s.ka().to_vec(),
            moving: s.moving_barrier().map(|m| (m.absolute.clone(), m.on_error)),
            bounds: vec![(0.0, 0.0); n],
            half: s.ka().to_vec(),
            centre: s.barrier_centre().to_vec(),
            obs: vec![0.0; 5 * n],
            xd: vec![0.0; n],
            xd_dot: vec![0.0; n],
            xd_ddot: vec![0.0; n],
            ended: false,
        };
        env.observe();
        Ok(env)
    }

    /// Number of joints n (the action's length).
    pub fn dof(&self) -> usize {
        self.n
    }

    /// Steps per episode: the scenario's `duration / T_c`.
    pub fn episode_steps(&self) -> usize {
        self.steps
    }

    /// The controller period `T_c` (s): the time one step advances.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// `k_a` per joint (rad).
    pub fn ka(&self) -> &[f64] {
        &self.ka
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The options.
    pub fn options(&self) -> EnvOptions {
        self.opts
    }

    /// The observation `[q, q̇, x_d, ẋ_d, m]` (length `5n`, module doc) at
    /// the current time.
    pub fn observation(&self) -> &[f64] {
        &self.obs
    }

    /// The time of the current observation (s).
    pub fn time(&self) -> f64 {
        self.k as f64 * self.period
    }

    /// Whether the episode has ended (a step returned terminated or
    /// truncated); [`Env::step`] then refuses until [`Env::reset`].
    pub fn is_done(&self) -> bool {
        self.ended
    }

    /// Starts a new episode from the scenario's initial state (perturbed by
    /// [`EnvOptions::init_noise`]), with noise seed `seed` (`None`: the
    /// scenario's own seed). Allocates (the loop is rebuilt).
    ///
    /// # Errors
    /// Those of building the scenario's loop.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<&[f64], SimError> {
        if self.opts.init_noise == 0.0 {
            return self.reset_to(seed, None);
        }
        let seed = seed.unwrap_or(self.scenario.seed);
        let mut x1 = vec![0.0; self.n];
        let s = &self.scenario;
        initial_position(s, self.opts.init_noise, seed, &mut x1);
        let x2 = s.x2_0().to_vec();
        self.reset_to(Some(seed), Some((&x1, &x2)))
    }

    /// As [`Env::reset`], from the initial state `x0 = (x1(0), x2(0))`
    /// (rad, rad/s, length n each) instead of the scenario's.
    ///
    /// # Errors
    /// [`SimError::Dimension`] for a state of the wrong length;
    /// [`SimError::Option`] for a non-finite entry or a position at or past
    /// its barrier (`|x1_i − c_i| ≥ k_a,i`), naming the joint; those of
    /// building the loop. On an error the environment is unchanged.
    pub fn reset_to(
        &mut self,
        seed: Option<u64>,
        x0: Option<(&[f64], &[f64])>,
    ) -> Result<&[f64], SimError> {
        if let Some((x1, x2)) = x0 {
            for (what, x) in [("x1_0", x1), ("x2_0", x2)] {
                if x.len() != self.n {
                    return Err(SimError::Dimension {
                        what,
                        expected: self.n,
                        got: x.len(),
                        n: self.n,
                    });
                }
                if let Some(j) = x.iter().position(|v| !v.is_finite()) {
                    return Err(SimError::Option {
                        what,
                        value: format!("{:?} at joint {j}", x[j]),
                        reason: "must be finite",
                    });
                }
            }
            self.reference
                .eval_into(0.0, &mut self.xd, &mut self.xd_dot, &mut self.xd_ddot);
            self.bounds_at(0.0);
            if let Some(j) =
                (0..self.n).find(|&j| !(x1[j] > self.bounds[j].0 && x1[j] < self.bounds[j].1))
            {
                return Err(SimError::Option {
                    what: "x1_0",
                    value: format!(
                        "{:?} at joint {j} (bounds ({:?}, {:?}) rad at t = 0)",
                        x1[j], self.bounds[j].0, self.bounds[j].1
                    ),
                    reason: "must lie strictly inside the barrier",
                });
            }
        }
        let mut scenario = self.scenario.clone();
        if let Some(seed) = seed {
            scenario.seed = seed;
        }
        self.sim = build(&scenario, self.opts.action, x0)?;
        self.scenario = scenario;
        self.k = 0;
        self.ended = false;
        self.observe();
        Ok(&self.obs)
    }

    /// Applies `action` (N·m, length n, [`ActionMode`]) over one controller
    /// period and returns the transition; the new observation is
    /// [`Env::observation`]. Allocation-free.
    ///
    /// # Errors
    /// [`SimError::Dimension`] for an action of the wrong length,
    /// [`SimError::Option`] for a non-finite action (naming the joint) or a
    /// step after the episode ended.
    pub fn step(&mut self, action: &[f64]) -> Result<Transition, SimError> {
        if action.len() != self.n {
            return Err(SimError::Dimension {
                what: "action",
                expected: self.n,
                got: action.len(),
                n: self.n,
            });
        }
        if let Some(j) = action.iter().position(|a| !a.is_finite()) {
            return Err(SimError::Option {
                what: "action",
                value: format!("{:?} at joint {j}", action[j]),
                reason: "must be finite (N·m)",
            });
        }
        if self.ended {
            return Err(SimError::Option {
                what: "step",
                value: format!("t = {} s", self.time()),
                reason: "the episode has ended: call reset first",
            });
        }
        self.sim
            .controller_mut()
            .action_mut()
            .copy_from_slice(action);
        let advanced = self.sim.step();
        if advanced {
            self.k += 1;
        }
        self.observe();
        let refused = !advanced && !matches!(self.sim.outcome(), Outcome::Completed);
        let end = StepEnd {
            advanced,
            refused,
            k: self.k,
            steps: self.steps,
        };
        let tr = transition(&mut self.obs, &self.half, self.opts.proximity, end);
        self.ended = tr.terminated || tr.truncated;
        Ok(tr)
    }

    /// Writes the observation at the current state and time.
    fn observe(&mut self) {
        let n = self.n;
        let t = self.time();
        self.reference
            .eval_into(t, &mut self.xd, &mut self.xd_dot, &mut self.xd_ddot);
        let (q, v) = self.sim.state();
        let signals = Signals {
            q,
            v,
            xd: &self.xd,
            xd_dot: &self.xd_dot,
        };
        if self.moving.is_none() {
            observe_constant(&mut self.obs, signals, &self.ka, &self.centre);
            return;
        }
        write_signals(&mut self.obs, signals);
        self.bounds_at(t);
        let (q, _) = self.sim.state();
        let m = &mut self.obs[4 * n..];
        for (i, &(lo, hi)) in self.bounds.iter().enumerate() {
            m[i] = (q[i] - lo).min(hi - q[i]);
        }
    }

    /// The bounds and half-widths at `t` (with `x_d(t)` in `self.xd`): the
    /// moving ones of a `[barrier]` section, else `c ± k_a`. A moving bound
    /// that cannot be evaluated (its function failed) reads NaN, which ends
    /// the episode as a non-finite state. Allocation-free.
    fn bounds_at(&mut self, t: f64) {
        match &mut self.moving {
            None => {
                for (i, b) in self.bounds.iter_mut().enumerate() {
                    *b = (self.centre[i] - self.ka[i], self.centre[i] + self.ka[i]);
                }
            }
            Some((barrier, on_error)) => {
                let ok = crate::barrier::MovingBarrierSpec::position_bounds(
                    barrier,
                    *on_error,
                    t,
                    &self.xd,
                    &mut self.bounds,
                );
                if ok.is_err() {
                    self.bounds.fill((f64::NAN, f64::NAN));
                }
                for (h, &(lo, hi)) in self.half.iter_mut().zip(&self.bounds) {
                    *h = 0.5 * (hi - lo);
                }
            }
        }
    }
}

/// The state and reference of one observation (rad, rad/s; length n each).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Signals<'a> {
    /// `q` (rad).
    pub q: &'a [f64],
    /// `q̇` (rad/s).
    pub v: &'a [f64],
    /// `x_d` (rad).
    pub xd: &'a [f64],
    /// `ẋ_d` (rad/s).
    pub xd_dot: &'a [f64],
}

/// Writes `[q, q̇, x_d, ẋ_d]` into the first `4n` entries of `obs`
/// (length `5n`; the margins are the caller's).
fn write_signals(obs: &mut [f64], s: Signals<'_>) {
    let n = s.q.len();
    for (o, src) in obs.chunks_exact_mut(n).zip([s.q, s.v, s.xd, s.xd_dot]) {
        o.copy_from_slice(src);
    }
}

/// The observation `[q, q̇, x_d, ẋ_d, m]` (length `5n`, module doc) of a
/// constant barrier: `m_i = k_a,i − |q_i − c_i|` (rad). Allocation-free;
/// [`Env`] and the lane-parallel [`VecEnv`](crate::batch::VecEnv) both
/// observe through it.
pub(crate) fn observe_constant(obs: &mut [f64], s: Signals<'_>, ka: &[f64], centre: &[f64]) {
    let n = s.q.len();
    write_signals(obs, s);
    let m = &mut obs[4 * n..5 * n];
    for i in 0..n {
        m[i] = ka[i] - (s.q[i] - centre[i]).abs();
    }
}

/// How one step of the loop went, for [`transition`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct StepEnd {
    /// The plant advanced over the period (the sample was accepted and the
    /// state stayed finite).
    pub advanced: bool,
    /// The run stopped short of its last sample: a refused sample or a
    /// diverged plant.
    pub refused: bool,
    /// Steps taken in the episode after this one.
    pub k: usize,
    /// Steps per episode.
    pub steps: usize,
}

/// The transition of a step from its new observation `obs` (`[q, q̇, x_d,
/// ẋ_d, m]`, length `5n`; module doc): reward, cost (scale `half` per
/// joint, band `proximity`), violation, and the episode's end; a
/// non-finite observation scores reward 0 and cost `2n` and has its
/// non-finite entries set to 0. Allocation-free; shared by [`Env`] and
/// [`VecEnv`](crate::batch::VecEnv).
pub(crate) fn transition(
    obs: &mut [f64],
    half: &[f64],
    proximity: f64,
    end: StepEnd,
) -> Transition {
    let n = half.len();
    let mut tr = Transition::default();
    let (q, rest) = obs.split_at(n);
    let xd = &rest[n..2 * n];
    let m = &rest[3 * n..4 * n];
    for (i, (&mi, &half)) in m.iter().zip(half).enumerate() {
        let e = q[i] - xd[i];
        tr.reward -= e * e;
        let ramp = 1.0 - mi / (proximity * half);
        tr.cost += ramp.clamp(0.0, 1.0);
        if mi <= 0.0 {
            tr.cost += 1.0;
            tr.violation = true;
        }
    }
    let finite = obs.iter().all(|x| x.is_finite());
    if !finite {
        // the plant diverged: every joint counts as past its barrier,
        // and the observation's non-finite entries read 0
        tr.reward = 0.0;
        tr.cost = 2.0 * n as f64;
        tr.violation = true;
        for x in obs.iter_mut() {
            if !x.is_finite() {
                *x = 0.0;
            }
        }
    }
    tr.terminated = tr.violation || end.refused || !finite;
    tr.truncated = !tr.terminated && (end.k >= end.steps || !end.advanced);
    tr
}

/// The initial position of an episode with seed `seed` into `x1` (rad,
/// length n): the scenario's `x1(0)` plus a uniform draw in
/// `[−w, w]` per joint (`w` = [`EnvOptions::init_noise`]) from a ChaCha8
/// stream of its own (`seed ^ 0x6e62_2d65_6e76_2d78`, apart from the
/// scenario's noise streams), clamped to 90 % of `k_a` about the barrier
/// centre; `w = 0` gives `x1(0)` unchanged. Allocation-free.
pub(crate) fn initial_position(s: &Scenario, w: f64, seed: u64, x1: &mut [f64]) {
    x1.copy_from_slice(s.x1_0());
    if w == 0.0 {
        return;
    }
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed ^ 0x6e62_2d65_6e76_2d78);
    for (j, x) in x1.iter_mut().enumerate() {
        let (c, ka) = (s.barrier_centre()[j], s.ka()[j]);
        *x = (*x + rng.random_range(-w..=w)).clamp(c - 0.9 * ka, c + 0.9 * ka);
    }
}
