//! [`VecEnv`]: B environments of one scenario ([`crate::Env`]'s semantics
//! per environment) stepped together on the batched engine, the native
//! engine of `neurobarrier.gym`'s `VectorEnv`.
//!
//! # Lanes
//! The environments are laid out in groups of [`LANES`] (the last group
//! padded with lanes that never step), each group one [`LanePlant`]
//! ([`group_plant`]: the lane-parallel [`LaneRigidBodyPlant`] for a
//! rigid-body scenario) and, in [`ActionMode::Residual`], one
//! [`LaneController`] ([`group_controller`]: [`control::batch::IblfLanes`]
//! for the iBLF and log-BLF laws, under [`NoisyLanes`] with measurement
//! noise). Lane `l` of group `g` is environment `4g + l`.
//!
//! # One step of one environment
//! Exactly [`Env::step`]'s, which is one controller period of
//! [`Simulation::step`](crate::Simulation::step) at `t_k = k·T_c` (`k` the
//! environment's own step counter: the lanes of a group restart their
//! episodes independently, so they run at different times): the plant's
//! held noise ([`LanePlant::sample`]); the reference at `t_k`, `x1 − c` and
//! `x_d − c`; the torque: the action ([`ActionMode::Torque`]) or the
//! controller's plus the action (residual; a refused sample ends the
//! episode as terminated); the controller told the applied torque and its
//! weights adapted over `T_c` (not at the scenario's last sample); the
//! plant advanced over `T_c` from the lane's own time
//! ([`LanePlant::advance_at`]), a state that stops being finite ending the
//! episode. The observation, reward, cost and flags are computed by the
//! same functions as [`Env`]'s (`env::observe_constant`,
//! `env::transition`). The plant's states equal the single-run plant's
//! within the tolerance of crates/sim/tests/batch.rs (the lane ABA's
//! operation order differs from nalgebra's, ≈ 1e-13 relative); the lane
//! controller is the single-run controller bit for bit; so every transition
//! equals [`Env`]'s within about `1e-12·(1 + |x|)` (crates/sim/tests/batch_env.rs).
//!
//! # Autoreset and seeds
//! [`VecEnv::step`] follows Gymnasium's `NEXT_STEP` autoreset: an
//! environment whose episode ended at the previous step ignores its action,
//! starts a new episode with its seed advanced by B and returns the new
//! episode's first observation with reward 0, cost 0 and no flag set.
//! [`VecEnv::reset`]`(s)` gives environment `i` seed `s + i` (wrapping).
//! The seed is the episode's noise seed (the disturbance's stream, the
//! measurement noise's) and draws [`EnvOptions::init_noise`]'s initial
//! perturbation, as [`Env::reset`]`(Some(seed))`.
//!
//! A reset is in place: the lane's plant state and disturbance stream
//! ([`LanePlant::reset_lane`]), its controller's weights, filters and noise
//! streams ([`LaneController::reset_lane`]) and its step counter are
//! re-initialised, without rebuilding anything from the scenario, so the
//! episode equals that of a fresh [`Env::reset`] with the same seed.
//! Neither [`VecEnv::step`] nor [`VecEnv::reset`] allocates on this path.
//!
//! # Threads
//! With more than [`PARALLEL_GROUPS`] groups, a step splits the groups into
//! contiguous halves recursively (rayon's `join`) down to
//! [`PARALLEL_GROUPS`] groups per task. A group's lanes never depend on
//! another group's, so the results are the same whatever the number of
//! threads.
//!
//! # Fallback
//! A scenario the lanes do not cover runs as B independent [`Env`]s behind
//! the same API (the same semantics; a reset then rebuilds the
//! environment's loop and allocates): one with a feature the batch loop
//! lacks ([`fallback_reason`]: an `[actuator]`, a `[sensing]` chain, a
//! moving `[barrier]`, RK4 weights; the approximation samples do not
//! count, an environment records none), or whose group
//! plant or controller cannot re-initialise a lane in place (the per-lane
//! [`PerLanePlant`](super::PerLanePlant) of a model the lane ABA does not
//! cover, the [`PerLane`](control::batch::PerLane) controller of a law
//! other than the iBLF and log-BLF in residual mode).
//! [`VecEnv::fallback_reason`] says which.

use control::StepError;
use control::batch::{LANES, LaneController, LaneReference, Lanes, Mask};

use super::plant::LanePlant;
use super::run::{fallback_reason, group_controller, group_plant};
use crate::config::WeightScheme;
use crate::env::{
    ActionMode, Env, EnvOptions, Signals, StepEnd, Transition, initial_position, observe_constant,
    transition,
};
use crate::error::SimError;
use crate::reference::SinusoidReference;
use crate::run::Simulation;
use crate::scenario::Scenario;

#[cfg(doc)]
use super::rigid_lanes::LaneRigidBodyPlant;
#[cfg(doc)]
use crate::measurement::NoisyLanes;

/// Groups per parallel task: a step with more groups than this is split
/// over rayon's threads (module doc).
pub const PARALLEL_GROUPS: usize = 16;

/// Where one step or reset of a [`VecEnv`] writes, one row or entry per
/// environment (B environments, n joints).
#[derive(Debug)]
pub struct StepOut<'a> {
    /// Observations `[q, q̇, x_d, ẋ_d, m]`, row-major `(B, 5n)`.
    pub obs: &'a mut [f64],
    /// Rewards `−‖e‖²` (rad²), length B.
    pub reward: &'a mut [f64],
    /// Costs (≥ 0), length B.
    pub cost: &'a mut [f64],
    /// The episode ended at the barrier, a refused sample or a non-finite
    /// state, length B.
    pub terminated: &'a mut [bool],
    /// The episode reached the scenario's duration, length B.
    pub truncated: &'a mut [bool],
    /// Some joint is at or past its barrier, length B.
    pub violation: &'a mut [bool],
}

impl<'a> StepOut<'a> {
    /// The outputs of the first `envs` environments and of the rest
    /// (`w` = 5n entries per observation row).
    fn split_at(self, envs: usize, w: usize) -> (StepOut<'a>, StepOut<'a>) {
        let (o0, o1) = self.obs.split_at_mut(envs * w);
        let (r0, r1) = self.reward.split_at_mut(envs);
        let (c0, c1) = self.cost.split_at_mut(envs);
        let (t0, t1) = self.terminated.split_at_mut(envs);
        let (u0, u1) = self.truncated.split_at_mut(envs);
        let (v0, v1) = self.violation.split_at_mut(envs);
        (
            StepOut {
                obs: o0,
                reward: r0,
                cost: c0,
                terminated: t0,
                truncated: u0,
                violation: v0,
            },
            StepOut {
                obs: o1,
                reward: r1,
                cost: c1,
                terminated: t1,
                truncated: u1,
                violation: v1,
            },
        )
    }

    /// Environment `i`'s transition `tr` (its observation row is written
    /// by the caller).
    fn put(&mut self, i: usize, tr: &Transition) {
        self.reward[i] = tr.reward;
        self.cost[i] = tr.cost;
        self.terminated[i] = tr.terminated;
        self.truncated[i] = tr.truncated;
        self.violation[i] = tr.violation;
    }
}

/// The per-environment inputs and state a step reads and updates, for a
/// contiguous range of environments.
struct Io<'a> {
    /// Actions, row-major (envs, n).
    actions: &'a [f64],
    /// Each environment's current episode seed.
    seeds: &'a mut [u64],
    /// Whether the environment's episode ended at the previous step.
    ended: &'a mut [bool],
    out: StepOut<'a>,
}

impl<'a> Io<'a> {
    fn split_at(self, envs: usize, n: usize) -> (Io<'a>, Io<'a>) {
        let (a0, a1) = self.actions.split_at(envs * n);
        let (s0, s1) = self.seeds.split_at_mut(envs);
        let (e0, e1) = self.ended.split_at_mut(envs);
        let (o0, o1) = self.out.split_at(envs, 5 * n);
        (
            Io {
                actions: a0,
                seeds: s0,
                ended: e0,
                out: o0,
            },
            Io {
                actions: a1,
                seeds: s1,
                ended: e1,
                out: o1,
            },
        )
    }
}

/// What every group's step reads: the scenario and the options.
struct Ctx {
    scenario: Scenario,
    reference: SinusoidReference,
    ka: Vec<f64>,
    centre: Vec<f64>,
    proximity: f64,
    init_noise: f64,
    period: f64,
    /// Steps per episode (truncation).
    steps: usize,
    /// The loop's last sample (`LoopOptions::periods`): no adaptation at
    /// it, and the run completes there.
    last: usize,
    /// The seed advance of an autoreset (B).
    stride: u64,
}

/// One group of up to [`LANES`] environments on the lanes.
struct Group {
    plant: Box<dyn LanePlant + Send>,
    /// The scenario's controller on the lanes (residual mode only).
    ctrl: Option<Box<dyn LaneController + Send>>,
    /// Environments in the group (the others are padding).
    count: usize,
    /// Each lane's step counter in its episode.
    k: [usize; LANES],
    x1c: Vec<Lanes>,
    xdc: Vec<Lanes>,
    tau: Vec<Lanes>,
    status: [Result<(), StepError>; LANES],
    /// The reference `x_d`, `ẋ_d`, `ẍ_d` per joint and lane at each lane's
    /// observation time `k·T_c`: the next step's sample time, so the step
    /// reuses it (the same function at the same time: the same bits).
    r0: Vec<Lanes>,
    r1: Vec<Lanes>,
    r2: Vec<Lanes>,
    /// One lane's `q`, `q̇`, `x_d`, `ẋ_d`, `ẍ_d` (n each).
    q: Vec<f64>,
    v: Vec<f64>,
    xd: Vec<f64>,
    xd1: Vec<f64>,
    xd2: Vec<f64>,
}

enum Engine {
    Lanes(Vec<Group>),
    Single(Vec<Env>),
}

/// B environments of one scenario on the batched engine (module doc).
pub struct VecEnv {
    ctx: Ctx,
    opts: EnvOptions,
    n: usize,
    seeds: Vec<u64>,
    ended: Vec<bool>,
    engine: Engine,
    fallback: Option<&'static str>,
}

impl std::fmt::Debug for VecEnv {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VecEnv")
            .field("scenario", &self.ctx.scenario.name())
            .field("envs", &self.seeds.len())
            .field("action", &self.opts.action)
            .field("fallback", &self.fallback)
            .finish()
    }
}

impl VecEnv {
    /// `num_envs` environments of scenario `s` (each as [`Env::new`]: the
    /// scenario's seed and initial state), on the lanes where the scenario
    /// allows (module doc).
    ///
    /// # Errors
    /// [`SimError::Option`] for `num_envs` = 0; those of [`Env::new`].
    pub fn new(s: &Scenario, opts: EnvOptions, num_envs: usize) -> Result<Self, SimError> {
        if num_envs == 0 {
            return Err(SimError::Option {
                what: "num_envs",
                value: "0".into(),
                reason: "a vector environment needs at least one environment",
            });
        }
        // the single environment checks the options and the scenario
        let first = Env::new(s, opts)?;
        let (_, lo) = Simulation::scenario_parts(s)?;
        let mut v = Self {
            ctx: Ctx {
                scenario: s.clone(),
                reference: s.reference().clone(),
                ka: s.ka().to_vec(),
                centre: s.barrier_centre().to_vec(),
                proximity: opts.proximity,
                init_noise: opts.init_noise,
                period: first.period(),
                steps: first.episode_steps(),
                last: lo.periods,
                stride: num_envs as u64,
            },
            opts,
            n: s.dof(),
            seeds: vec![s.seed; num_envs],
            ended: vec![false; num_envs],
            engine: Engine::Single(Vec::new()),
            fallback: None,
        };
        let why = match lane_fallback_reason(s) {
            Some(why) => Some(why),
            None => match v.lane_groups(num_envs)? {
                Ok(groups) => {
                    v.engine = Engine::Lanes(groups);
                    None
                }
                Err(why) => Some(why),
            },
        };
        if let Some(why) = why {
            let mut envs = Vec::with_capacity(num_envs);
            envs.push(first);
            for _ in 1..num_envs {
                envs.push(Env::new(s, opts)?);
            }
            v.engine = Engine::Single(envs);
            v.fallback = Some(why);
        }
        Ok(v)
    }

    /// The lane groups of `b` environments, or why the scenario's groups
    /// cannot reset a lane in place.
    fn lane_groups(&self, b: usize) -> Result<Result<Vec<Group>, &'static str>, SimError> {
        let s = &self.ctx.scenario;
        let four = [s; LANES];
        let n = self.n;
        let mut groups = Vec::with_capacity(b.div_ceil(LANES));
        for g in 0..b.div_ceil(LANES) {
            let mut plant = group_plant(four)?;
            plant.check_period(self.ctx.period)?;
            for l in 0..LANES {
                if !plant.reset_lane(l, s.x1_0(), s.x2_0(), s.seed) {
                    return Ok(Err("the group plant cannot reset a lane in place"));
                }
            }
            let ctrl = match self.opts.action {
                ActionMode::Torque => None,
                ActionMode::Residual => {
                    let mut ctrls = Vec::with_capacity(LANES);
                    for _ in 0..LANES {
                        ctrls.push(Simulation::scenario_parts(s)?.0);
                    }
                    let ctrls = ctrls
                        .try_into()
                        .unwrap_or_else(|_| unreachable!("LANES controllers were built"));
                    let mut c = group_controller(four, ctrls);
                    if !(0..LANES).all(|l| c.reset_lane(l, s.seed)) {
                        return Ok(Err(
                            "the scenario's law has no lane-parallel controller that resets in place",
                        ));
                    }
                    Some(c)
                }
            };
            let soa = || vec![[0.0; LANES]; n];
            let z = || vec![0.0; n];
            groups.push(Group {
                plant,
                ctrl,
                count: (b - g * LANES).min(LANES),
                k: [0; LANES],
                x1c: soa(),
                xdc: soa(),
                tau: soa(),
                r0: soa(),
                r1: soa(),
                r2: soa(),
                status: [Ok(()); LANES],
                q: z(),
                v: z(),
                xd: z(),
                xd1: z(),
                xd2: z(),
            });
        }
        Ok(Ok(groups))
    }

    /// Number of environments B.
    pub fn len(&self) -> usize {
        self.seeds.len()
    }

    /// Always false: a vector environment has at least one environment.
    pub fn is_empty(&self) -> bool {
        self.seeds.is_empty()
    }

    /// Number of joints n (each environment's action length).
    pub fn dof(&self) -> usize {
        self.n
    }

    /// Steps per episode: the scenario's `duration / T_c`.
    pub fn episode_steps(&self) -> usize {
        self.ctx.steps
    }

    /// The controller period `T_c` (s): the time one step advances.
    pub fn period(&self) -> f64 {
        self.ctx.period
    }

    /// `k_a` per joint (rad).
    pub fn ka(&self) -> &[f64] {
        &self.ctx.ka
    }

    /// The scenario (its own seed as given).
    pub fn scenario(&self) -> &Scenario {
        &self.ctx.scenario
    }

    /// The options.
    pub fn options(&self) -> EnvOptions {
        self.opts
    }

    /// Each environment's current episode seed.
    pub fn seeds(&self) -> &[u64] {
        &self.seeds
    }

    /// Why the environments run as independent [`Env`]s (module doc), or
    /// `None` when they run on the lanes.
    pub fn fallback_reason(&self) -> Option<&'static str> {
        self.fallback
    }

    fn check_out(&self, out: &StepOut<'_>) -> Result<(), SimError> {
        let (b, n) = (self.len(), self.n);
        let lens = [
            ("obs", out.obs.len(), 5 * n * b),
            ("reward", out.reward.len(), b),
            ("cost", out.cost.len(), b),
            ("terminated", out.terminated.len(), b),
            ("truncated", out.truncated.len(), b),
            ("violation", out.violation.len(), b),
        ];
        for (what, got, expected) in lens {
            if got != expected {
                return Err(SimError::Dimension {
                    what,
                    expected,
                    got,
                    n,
                });
            }
        }
        Ok(())
    }

    /// Starts a new episode in every environment, environment `i` with seed
    /// `seed + i` (wrapping), and writes the first observations into
    /// `out.obs` (the transitions read 0 and false). In place and
    /// allocation-free on the lanes; the fallback rebuilds each [`Env`].
    ///
    /// # Errors
    /// [`SimError::Dimension`] for an output of the wrong length; those of
    /// [`Env::reset`] in the fallback.
    pub fn reset(&mut self, seed: u64, mut out: StepOut<'_>) -> Result<(), SimError> {
        self.check_out(&out)?;
        for (i, s) in self.seeds.iter_mut().enumerate() {
            *s = seed.wrapping_add(i as u64);
        }
        let ctx = &self.ctx;
        let w = 5 * self.n;
        let seeds = &self.seeds;
        match &mut self.engine {
            Engine::Lanes(groups) => {
                for (g, group) in groups.iter_mut().enumerate() {
                    for l in 0..group.count {
                        let i = g * LANES + l;
                        group.reset_lane(ctx, l, seeds[i], &mut out.obs[i * w..(i + 1) * w]);
                    }
                }
            }
            Engine::Single(envs) => {
                for (i, e) in envs.iter_mut().enumerate() {
                    let o = e.reset(Some(seeds[i]))?;
                    out.obs[i * w..(i + 1) * w].copy_from_slice(o);
                }
            }
        }
        self.ended.fill(false);
        for i in 0..self.seeds.len() {
            out.put(i, &Transition::default());
        }
        Ok(())
    }

    /// One step of every environment (module doc: `NEXT_STEP` autoreset):
    /// `actions` row-major `(B, n)` (N·m, [`ActionMode`]), finite. Writes
    /// every environment's observation and transition into `out`.
    /// Allocation-free on the lanes.
    ///
    /// # Errors
    /// [`SimError::Dimension`] for `actions` or an output of the wrong
    /// length; [`SimError::Option`] for a non-finite action (naming the
    /// environment and the joint). Nothing is stepped on an error.
    pub fn step(&mut self, actions: &[f64], out: StepOut<'_>) -> Result<(), SimError> {
        let (b, n) = (self.len(), self.n);
        if actions.len() != b * n {
            return Err(SimError::Dimension {
                what: "actions",
                expected: b * n,
                got: actions.len(),
                n,
            });
        }
        if let Some(j) = actions.iter().position(|a| !a.is_finite()) {
            return Err(SimError::Option {
                what: "actions",
                value: format!(
                    "{:?} at environment {}, joint {}",
                    actions[j],
                    j / n.max(1),
                    j % n.max(1)
                ),
                reason: "must be finite (N·m)",
            });
        }
        self.check_out(&out)?;
        let ctx = &self.ctx;
        let io = Io {
            actions,
            seeds: &mut self.seeds,
            ended: &mut self.ended,
            out,
        };
        match &mut self.engine {
            Engine::Lanes(groups) => {
                split_units(groups, LANES, n, io, &|g: &mut Group, io| g.step(ctx, io));
                Ok(())
            }
            Engine::Single(envs) => {
                // the first error seen (a rebuilt loop that fails fails for
                // every environment of the scenario alike)
                let res = std::sync::Mutex::new(Ok(()));
                split_units(envs, 1, n, io, &|e: &mut Env, io| {
                    if let Err(err) = step_single(e, ctx.stride, io) {
                        let mut r = res.lock().unwrap_or_else(|p| p.into_inner());
                        if r.is_ok() {
                            *r = Err(err);
                        }
                    }
                });
                res.into_inner().unwrap_or_else(|p| p.into_inner())
            }
        }
    }
}

/// Why scenario `s`'s environments cannot run on the lanes
/// ([`fallback_reason`]'s features of the loop), or `None`: the
/// approximation samples that make a batched *run* fall back are not part
/// of an environment's loop (an [`Env`] records none), so they do not count.
fn lane_fallback_reason(s: &Scenario) -> Option<&'static str> {
    let loop_feature = s.actuator().is_some()
        || s.sensing().is_some()
        || s.moving_barrier().is_some()
        || s.config().integrator.weights == WeightScheme::Rk4;
    if loop_feature {
        fallback_reason(s)
    } else {
        None
    }
}

/// `f` on every unit (a group of `per` environments, the last one possibly
/// fewer) with its environments' part of `io`: sequentially for up to
/// [`PARALLEL_GROUPS`]·(4 / `per`) units, else split into halves over
/// rayon's threads (module doc: the results do not depend on the split).
fn split_units<U: Send>(
    units: &mut [U],
    per: usize,
    n: usize,
    io: Io<'_>,
    f: &(dyn Fn(&mut U, Io<'_>) + Sync),
) {
    let chunk = PARALLEL_GROUPS * LANES / per;
    if units.len() > chunk {
        let mid = units.len() / 2;
        let (a, b) = units.split_at_mut(mid);
        let envs = (mid * per).min(io.seeds.len());
        let (ia, ib) = io.split_at(envs, n);
        rayon::join(
            || split_units(a, per, n, ia, f),
            || split_units(b, per, n, ib, f),
        );
        return;
    }
    let mut io = io;
    for u in units {
        let envs = per.min(io.seeds.len());
        let (head, rest) = io.split_at(envs, n);
        f(u, head);
        io = rest;
    }
}

/// One fallback environment's step (as the lanes': `NEXT_STEP` autoreset).
fn step_single(e: &mut Env, stride: u64, mut io: Io<'_>) -> Result<(), SimError> {
    let tr = if io.ended[0] {
        io.seeds[0] = io.seeds[0].wrapping_add(stride);
        e.reset(Some(io.seeds[0]))?;
        io.ended[0] = false;
        Transition::default()
    } else {
        let tr = e.step(io.actions)?;
        io.ended[0] = tr.terminated || tr.truncated;
        tr
    };
    io.out.obs.copy_from_slice(e.observation());
    io.out.put(0, &tr);
    Ok(())
}

impl Group {
    /// Lane `l`'s new episode with seed `seed` (in place, module doc); its
    /// first observation into `obs` (length 5n).
    fn reset_lane(&mut self, ctx: &Ctx, l: usize, seed: u64, obs: &mut [f64]) {
        let s = &ctx.scenario;
        initial_position(s, ctx.init_noise, seed, &mut self.q);
        let reset = self.plant.reset_lane(l, &self.q, s.x2_0(), seed);
        debug_assert!(reset, "checked at construction");
        if let Some(c) = &mut self.ctrl {
            let reset = c.reset_lane(l, seed);
            debug_assert!(reset, "checked at construction");
        }
        self.k[l] = 0;
        self.observe(ctx, l, obs);
    }

    /// Lane `l`'s observation at its current state and time into `obs`.
    fn observe(&mut self, ctx: &Ctx, l: usize, obs: &mut [f64]) {
        let t = self.k[l] as f64 * ctx.period;
        ctx.reference
            .eval_into(t, &mut self.xd, &mut self.xd1, &mut self.xd2);
        let (x1, x2) = (self.plant.x1(), self.plant.x2());
        for i in 0..self.q.len() {
            self.q[i] = x1[i][l];
            self.v[i] = x2[i][l];
            self.r0[i][l] = self.xd[i];
            self.r1[i][l] = self.xd1[i];
            self.r2[i][l] = self.xd2[i];
        }
        let signals = Signals {
            q: &self.q,
            v: &self.v,
            xd: &self.xd,
            xd_dot: &self.xd1,
        };
        observe_constant(obs, signals, &ctx.ka, &ctx.centre);
    }

    /// One step of the group's environments (module doc).
    fn step(&mut self, ctx: &Ctx, mut io: Io<'_>) {
        let n = self.q.len();
        let w = 5 * n;
        let mut stepping: Mask = [false; LANES];
        for (l, on) in stepping.iter_mut().enumerate().take(self.count) {
            if io.ended[l] {
                io.seeds[l] = io.seeds[l].wrapping_add(ctx.stride);
                self.reset_lane(ctx, l, io.seeds[l], &mut io.out.obs[l * w..(l + 1) * w]);
                io.out.put(l, &Transition::default());
                io.ended[l] = false;
            } else {
                *on = true;
            }
        }
        if !stepping.contains(&true) {
            return;
        }
        let times: Lanes = std::array::from_fn(|l| self.k[l] as f64 * ctx.period);
        // the held noise, one call per distinct time among the lanes
        let mut sampled = [false; LANES];
        for l in 0..LANES {
            if stepping[l] && !sampled[l] {
                let mut same = [false; LANES];
                for m in l..LANES {
                    same[m] = stepping[m] && !sampled[m] && times[m] == times[l];
                    sampled[m] |= same[m];
                }
                self.plant.sample(same, times[l]);
            }
        }
        let x1 = self.plant.x1();
        for l in 0..LANES {
            if !stepping[l] {
                continue;
            }
            // the reference at t_k, as the observation evaluated it
            for (i, c) in ctx.centre.iter().enumerate() {
                // the change of coordinates of a centred barrier (exact for c = 0)
                self.x1c[i][l] = x1[i][l] - c;
                self.xdc[i][l] = self.r0[i][l] - c;
            }
        }
        let mut ok = stepping;
        match &mut self.ctrl {
            Some(c) => {
                let r = LaneReference {
                    xd: &self.xdc,
                    xd_dot: &self.r1,
                    xd_ddot: &self.r2,
                };
                c.compute(
                    stepping,
                    &self.x1c,
                    self.plant.x2(),
                    &r,
                    &mut self.tau,
                    &mut self.status,
                );
                for l in 0..LANES {
                    ok[l] &= self.status[l].is_ok();
                    if ok[l] {
                        for (i, t) in self.tau.iter_mut().enumerate() {
                            t[l] += io.actions[l * n + i];
                        }
                    }
                }
                c.observe_applied(ok, &self.tau);
                let adapt: Mask = std::array::from_fn(|l| ok[l] && self.k[l] != ctx.last);
                // the batched scenarios have the zero-order-hold weights (fallback_reason)
                c.adapt(adapt, ctx.period);
            }
            None => {
                for l in 0..LANES {
                    if stepping[l] {
                        for (i, t) in self.tau.iter_mut().enumerate() {
                            t[l] = io.actions[l * n + i];
                        }
                    }
                }
            }
        }
        let mut advanced: Mask = std::array::from_fn(|l| ok[l] && self.k[l] != ctx.last);
        self.plant
            .advance_at(advanced, times, ctx.period, &self.tau);
        let (x1, x2) = (self.plant.x1(), self.plant.x2());
        let mut refused = [false; LANES];
        for l in 0..LANES {
            if !stepping[l] {
                continue;
            }
            refused[l] = !ok[l];
            if advanced[l] && x1.iter().chain(x2).any(|x| !x[l].is_finite()) {
                // the plant diverged: the run ends short of its last sample
                advanced[l] = false;
                refused[l] = true;
            }
            if advanced[l] {
                self.k[l] += 1;
            }
        }
        for l in 0..LANES {
            if !stepping[l] {
                continue;
            }
            let row = &mut io.out.obs[l * w..(l + 1) * w];
            self.observe(ctx, l, row);
            let end = StepEnd {
                advanced: advanced[l],
                refused: refused[l],
                k: self.k[l],
                steps: ctx.steps,
            };
            let tr = transition(row, &ctx.ka, ctx.proximity, end);
            io.out.put(l, &tr);
            io.ended[l] = tr.terminated || tr.truncated;
        }
    }
}
