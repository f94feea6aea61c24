//! The closed loop: a [`Plant`] advanced over each controller period with
//! zero-order hold of `τ` (the scenario's: RK4 of the URDF
//! [`RigidBodyPlant`] at `dt`), the controller sampled every
//! `controller_period`, weights advanced per the scenario's
//! [`WeightScheme`]. [`Simulation`] separates setup (allocates) from
//! stepping (allocation-free) from post-processing; [`run`] does all three.
//!
//! A [`Simulation`] runs any [`Controller`] on any [`Plant`]:
//! [`Simulation::from_parts`] takes a plant (with its disturbance), a boxed
//! controller, a reference, the initial state and [`LoopOptions`];
//! [`Simulation::new`] is the scenario's way of building those parts (its
//! controller from the validated
//! [`ControllerSpec`](crate::build::ControllerSpec), its plant
//! `Integrated<RigidBodyPlant>`), and [`Simulation::with_plant`] swaps the
//! plant of a loop not yet stepped (a scenario's controller on your plant).
//! The model-dependent analysis (`V2(0)`, `λ(M)`, the approximation samples'
//! `F(Z)`) is an observer ([`crate::analysis`]) that asks the plant for its
//! model only when [`LoopOptions::model_analysis`] is on.
//!
//! At controller sample `k` (`t_k = k·T_c`):
//! 1. [`Plant::sample`]: the plant draws its noise `d(t_k)` (held until `t_{k+1}`);
//! 2. evaluate `x_d`, `ẋ_d`, `ẍ_d` at `t_k`; `compute` τ from `x(t_k)`
//!    with the weights `Ŵ(t_k)` (this also holds `S(Z)` and `z`); with a
//!    barrier centre `c` the controller is fed `x1 − c` and `x_d − c`
//!    (`ẋ_d`, `ẍ_d`, `x2` as they are), and the barrier metrics use `x1 − c`;
//! 3. record metrics / trace row / approximation sample (the observer) for `t_k`;
//! 4. advance the weights to `t_{k+1}`: `zoh_exact` — control's `adapt(T_c)`,
//!    the exact solution of (50) with `S`, `z` held; `rk4` — RK4 of
//!    `adaptive_derivative` at the plant step;
//! 5. [`Plant::advance`] from `t_k` to `t_{k+1}`, `τ` held (for
//!    [`Integrated`]: `substeps` RK4 steps of `dt`, the deterministic part
//!    of `f(t)` evaluated at each stage).
//!
//! With a sensing chain ([`Simulation::with_sensing`], a scenario's
//! `[sensing]`), step 2 feeds the controller the chain's `(q̂, v̂)`
//! (quantised, filtered, delayed: [`crate::sensing`]) instead of the
//! plant's state; the barrier metrics and the trace's `x1`, `x2` stay the
//! true state. With an actuator ([`Simulation::with_actuator`], a
//! scenario's `[actuator]`), right after `compute` the commanded τ goes
//! through [`Actuator::apply`]; the controller is told the delivered torque
//! ([`Controller::observe_applied`], called every sample, with the
//! commanded τ when there is no actuator) before it adapts, and step 5
//! holds the delivered torque. Neither changes a bit of a run without them.

use std::time::Instant;

use control::{Controller, Reference};

use crate::actuator::Actuator;
pub use crate::analysis::BoundGains;
use crate::config::WeightScheme;
use crate::error::SimError;
use crate::integrator::Rk4;
use crate::plant::{Integrated, Plant};
use crate::reference::SinusoidReference;
use crate::rigid_body::RigidBodyPlant;
use crate::scenario::Scenario;
use crate::sensing::Sensing;
use record::{End, Recorder};

pub(crate) mod indicator;
mod options;
pub(crate) mod record;
mod setup;

pub use options::{LoopOptions, RunOutput, STEP_TIMING_STRIDE};

/// A prepared closed loop over any controller `C` (default: the boxed
/// controller a scenario builds) and any plant `P` (default: the scenario's
/// URDF plant under sim's RK4). Construction allocates everything;
/// [`step`] and [`run_to_end`] allocate nothing; [`finish`] post-processes.
///
/// [`step`]: Simulation::step
/// [`run_to_end`]: Simulation::run_to_end
/// [`finish`]: Simulation::finish
pub struct Simulation<
    C: Controller + ?Sized = dyn Controller + Send,
    P: Plant = Integrated<RigidBodyPlant>,
> {
    opts: LoopOptions,
    plant: P,
    ctrl: Box<C>,
    reference: SinusoidReference,
    n: usize,
    /// Plant steps `dt` per controller period (the weights' RK4 steps).
    substeps: usize,
    /// `x2(0)` (rad/s), for [`Simulation::with_plant`].
    x2_0: Vec<f64>,
    /// `q − c`, the controller's `x1`.
    x1c: Vec<f64>,
    /// `x_d − c`, the controller's `x_d`.
    xdc: Vec<f64>,
    /// `[x1; x2]` at the current sample, copied from the plant (the
    /// observer borrows the plant mutably while it reads the state).
    y: Vec<f64>,
    tau: Vec<f64>,
    xd: Vec<f64>,
    xd_dot: Vec<f64>,
    xd_ddot: Vec<f64>,
    rk_w: Rk4,
    wbuf: Vec<f64>,
    k: usize,
    done: bool,
    /// The run's recorders (metrics, trace, analysis, outcome; `x1(0)`).
    rec: Recorder,
    actuator: Option<Actuator>,
    sensing: Option<Sensing>,
    /// True `q − c` (rad) for the barrier metrics when the controller's
    /// `x1c` is a sensed one.
    x1t: Vec<f64>,
    /// The moving bounds of a `[barrier]` section, if any.
    pub(crate) moving: Option<crate::barrier::MovingBarrier>,
}

impl<C: Controller + ?Sized, P: Plant> std::fmt::Debug for Simulation<C, P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field("name", &self.opts.name)
            .field("k", &self.k)
            .finish()
    }
}

impl<C: Controller + ?Sized, P: Plant> Simulation<C, P> {
    /// A closed loop of `plant` (its disturbance included) and `ctrl`
    /// tracking `reference` from `x1(0) = x1_0` (rad), `x2(0) = x2_0` (rad/s)
    /// (set into the plant with [`Plant::set_state`]).
    ///
    /// # Errors
    /// [`SimError::Dimension`] if the controller, reference, initial state or
    /// a per-joint option does not have the plant's `n`;
    /// [`SimError::Option`] for `dt ≤ 0`, a `controller_period` that is not
    /// a multiple of `dt` or that the plant refuses ([`Plant::check_period`]),
    /// or `periods`, `trace_decimation` or `approximation_stride` of 0.
    pub fn from_parts(
        mut plant: P,
        ctrl: Box<C>,
        reference: SinusoidReference,
        x1_0: &[f64],
        x2_0: &[f64],
        opts: LoopOptions,
    ) -> Result<Self, SimError> {
        let n = plant.dof();
        let dim = |what, got: usize| {
            if got == n {
                Ok(())
            } else {
                Err(SimError::Dimension {
                    what,
                    expected: n,
                    got,
                    n,
                })
            }
        };
        dim("controller dof", ctrl.dof())?;
        dim("reference", reference.dof())?;
        dim("x1_0", x1_0.len())?;
        dim("x2_0", x2_0.len())?;
        dim("ka", opts.ka.len())?;
        dim("centre", opts.centre.len())?;
        dim("kc1", opts.kc1.len())?;
        dim("joint_names", opts.joint_names.len())?;
        let bad = |what, value: String, reason| {
            Err(SimError::Option {
                what,
                value,
                reason,
            })
        };
        if !(opts.dt.is_finite() && opts.dt > 0.0) {
            return bad("dt", opts.dt.to_string(), "must be finite and > 0 s");
        }
        let Some(substeps) = crate::integrator::substeps(opts.controller_period, opts.dt) else {
            return bad(
                "controller_period",
                opts.controller_period.to_string(),
                "must be an integer multiple (≥ 1) of dt",
            );
        };
        plant.check_period(opts.controller_period)?;
        for (what, v) in [
            ("periods", opts.periods),
            ("trace_decimation", opts.trace_decimation),
            (
                "approximation_stride",
                opts.approximation_stride.unwrap_or(1),
            ),
        ] {
            if v == 0 {
                return bad(what, "0".into(), "must be ≥ 1");
            }
        }
        let has_model = plant.model().is_some();
        plant.set_state(x1_0, x2_0);
        let wlen = ctrl.adaptive_len();
        let rec = Recorder::new(n, &opts, has_model, x1_0, wlen);
        Ok(Self {
            plant,
            reference,
            n,
            substeps,
            x2_0: x2_0.to_vec(),
            x1c: vec![0.0; n],
            xdc: vec![0.0; n],
            y: vec![0.0; 2 * n],
            tau: vec![0.0; n],
            xd: vec![0.0; n],
            xd_dot: vec![0.0; n],
            xd_ddot: vec![0.0; n],
            rk_w: Rk4::new(wlen),
            wbuf: vec![0.0; wlen],
            k: 0,
            done: false,
            rec,
            actuator: None,
            sensing: None,
            x1t: vec![0.0; n],
            moving: None,
            ctrl,
            opts,
        })
    }

    /// The same loop (controller, reference, initial state, options) on
    /// `plant`, for a loop not yet stepped: a scenario's controller on your
    /// plant is `Simulation::new(&s)?.with_plant(mine)`. The plant is set to
    /// the initial state; the buffers are allocated again.
    ///
    /// # Errors
    /// As [`from_parts`](Self::from_parts) for `plant`;
    /// [`SimError::Option`] naming `plant` once the loop has been stepped.
    pub fn with_plant<Q: Plant>(self, plant: Q) -> Result<Simulation<C, Q>, SimError> {
        self.check_fresh()?;
        let mut sim = Simulation::from_parts(
            plant,
            self.ctrl,
            self.reference,
            &self.rec.x1_0,
            &self.x2_0,
            self.opts,
        )?;
        sim.rec.velocity_gain = self.rec.velocity_gain;
        let (act, sens) = (self.actuator, self.sensing);
        Self::carry_devices((act, sens, self.rec.dev.vel_limits, self.moving), sim)
    }

    /// The same loop with its [`LoopOptions`] edited by `edit`, for a loop
    /// not yet stepped (e.g. `|o| o.model_analysis = false`); the buffers
    /// are allocated again.
    ///
    /// # Errors
    /// As [`from_parts`](Self::from_parts) for the edited options;
    /// [`SimError::Option`] naming `plant` once the loop has been stepped.
    pub fn with_options(self, edit: impl FnOnce(&mut LoopOptions)) -> Result<Self, SimError> {
        self.check_fresh()?;
        let old_period = self.opts.controller_period;
        let mut opts = self.opts;
        edit(&mut opts);
        let period = opts.controller_period;
        let mut sim = Simulation::from_parts(
            self.plant,
            self.ctrl,
            self.reference,
            &self.rec.x1_0,
            &self.x2_0,
            opts,
        )?;
        sim.rec.velocity_gain = self.rec.velocity_gain;
        // devices are built for one period: refuse to change it under them
        if (self.actuator.is_some() || self.sensing.is_some()) && period != old_period {
            return Err(SimError::Option {
                what: "controller_period",
                value: format!("{period:?}"),
                reason: "cannot change under an actuator or sensing chain built for the old period",
            });
        }
        let (act, sens) = (self.actuator, self.sensing);
        Self::carry_devices((act, sens, self.rec.dev.vel_limits, self.moving), sim)
    }

    /// True once the run has ended (completed or stopped).
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// The plant's current state `(x1, x2) = (q, q̇)` (rad, rad/s).
    pub fn state(&self) -> (&[f64], &[f64]) {
        (self.plant.x1(), self.plant.x2())
    }

    /// The controller.
    pub fn controller(&self) -> &C {
        self.ctrl.as_ref()
    }

    /// One controller period (sample, record, adapt, integrate). Returns
    /// false once the run has ended. Allocation-free.
    pub fn step(&mut self) -> bool {
        if !self.sample() {
            return false;
        }
        let t = self.time();
        let tau = match &self.actuator {
            Some(a) => a.delivered(),
            None => &self.tau,
        };
        self.plant.advance(t, self.opts.controller_period, tau);
        let p = &self.plant;
        if p.x1().iter().chain(p.x2()).any(|x| !x.is_finite()) {
            self.rec.diverged(t);
            self.done = true;
            return false;
        }
        self.k += 1;
        true
    }

    /// Steps 1–4 of the module doc at `t_k = k·T_c` from the current state:
    /// noise, reference, `compute`, recording, the weights to `t_{k+1}`.
    /// Leaves `τ` to be held over `[t_k, t_{k+1})`; returns false (and ends
    /// the run) when the controller refuses the sample or `k` is the last
    /// sample. The one recording path of [`step`](Self::step) and of
    /// [`ExternalLoop`](crate::external::ExternalLoop). Allocation-free.
    pub(crate) fn sample(&mut self) -> bool {
        if self.done {
            return false;
        }
        let n = self.n;
        let k = self.k;
        let t = k as f64 * self.opts.controller_period;
        self.plant.sample(t);
        self.reference
            .eval_into(t, &mut self.xd, &mut self.xd_dot, &mut self.xd_ddot);
        self.y[..n].copy_from_slice(self.plant.x1());
        self.y[n..].copy_from_slice(self.plant.x2());
        let (q, v) = self.y.split_at(n);
        let sensed = self.sensing.is_some();
        // What the controller measures: the sensing chain's (q̂, v̂), or
        // the plant's state itself.
        let (qm, vm): (&[f64], &[f64]) = match &mut self.sensing {
            Some(s) => s.measure(q, v),
            None => (q, v),
        };
        // The change of coordinates of a centred barrier: the controller sees
        // x1 − c and x_d − c (ẋ_d, ẍ_d, x2 unchanged). With c = 0 the
        // subtraction is exact, so an uncentred run is bit-identical.
        for (i, c) in self.opts.centre.iter().enumerate() {
            self.x1c[i] = qm[i] - c;
            self.xdc[i] = self.xd[i] - c;
        }
        let x1c = &self.x1c;
        let rec = &mut self.rec;
        let violations_before = rec.acc.violations;
        // the barrier is on the true position
        if let Some(m) = &mut self.moving {
            let a = &mut rec.acc;
            let counts = (&mut a.violations_joint[..], &mut a.violations);
            m.sample(t, (q, v), &self.xd, &mut a.min_margin, counts);
        } else if sensed {
            for (i, c) in self.opts.centre.iter().enumerate() {
                self.x1t[i] = q[i] - c;
            }
            rec.acc.barrier(&self.x1t, &self.opts.ka);
        } else {
            rec.acc.barrier(x1c, &self.opts.ka);
        }
        let r = Reference {
            xd: &self.xdc,
            xd_dot: &self.xd_dot,
            xd_ddot: &self.xd_ddot,
        };
        let clock = k.is_multiple_of(STEP_TIMING_STRIDE).then(Instant::now);
        self.ctrl.set_time(t);
        let res = self.ctrl.compute(x1c, vm, &r, &mut self.tau);
        if let Err(e) = res {
            rec.refused(t, e, violations_before);
            self.done = true;
            return false;
        }
        // the actuator: the plant gets what it delivers, the controller is
        // told so before it adapts
        let applied: &[f64] = match &mut self.actuator {
            Some(a) => a.apply(&self.tau),
            None => &self.tau,
        };
        self.ctrl.observe_applied(applied);
        let last = k == self.opts.periods;
        if !last && self.opts.weights == WeightScheme::ZohExact {
            self.ctrl.adapt(self.opts.controller_period);
        }
        if let Some(clock) = clock {
            rec.timed(clock.elapsed().as_nanos() as u64);
        }
        let has_gravity = self
            .plant
            .model()
            .is_some_and(|m| m.gravity(q, rec.gravity_buf()));
        let sample = record::Accepted {
            k,
            t,
            q,
            v,
            x1c,
            xd: &self.xd,
            tau: &self.tau,
            d: self.ctrl.diagnostics(),
            actuator: self.actuator.as_ref(),
            measured: sensed.then_some((qm, vm)),
            last,
        };
        rec.accepted(&self.opts, &sample, has_gravity, self.plant.model());
        if last {
            self.done = true;
            return false;
        }
        if self.opts.weights == WeightScheme::Rk4 && !self.wbuf.is_empty() {
            self.wbuf.copy_from_slice(self.ctrl.adaptive_state());
            let ctrl = &self.ctrl;
            for s in 0..self.substeps {
                let ts = t + s as f64 * self.opts.dt;
                self.rk_w.step(
                    |_, w, dw| ctrl.adaptive_derivative(w, dw),
                    ts,
                    self.opts.dt,
                    &mut self.wbuf,
                );
            }
            self.ctrl.adaptive_state_mut().copy_from_slice(&self.wbuf);
        }
        true
    }

    /// The plant (its disturbance force included).
    pub fn plant(&self) -> &P {
        &self.plant
    }

    /// The plant, mutable (e.g. to change a parameter between steps).
    pub fn plant_mut(&mut self) -> &mut P {
        &mut self.plant
    }

    /// `t_k = k·T_c` (s): the time of the next controller sample.
    pub fn time(&self) -> f64 {
        self.k as f64 * self.opts.controller_period
    }

    /// The torque `τ` (N·m, length n) the plant receives from the last
    /// sample, held until the next: the actuator's delivered torque with an
    /// actuator, else the commanded one.
    pub fn tau(&self) -> &[f64] {
        match &self.actuator {
            Some(a) => a.delivered(),
            None => &self.tau,
        }
    }

    /// The torque `τ_c` (N·m, length n) the controller commanded at the
    /// last sample (the trace's `tau`).
    pub fn commanded_tau(&self) -> &[f64] {
        &self.tau
    }

    /// The actuator model, if the loop has one.
    pub fn actuator(&self) -> Option<&Actuator> {
        self.actuator.as_ref()
    }

    /// The sensing chain, if the loop has one.
    pub fn sensing(&self) -> Option<&Sensing> {
        self.sensing.as_ref()
    }

    /// For [`ExternalLoop`](crate::external::ExternalLoop): sets the state
    /// at `t_k` from outside, or ends the run as
    /// [`Outcome::PlantDiverged`] at `t_{k−1}` if it is not finite.
    /// Returns false if the run has ended. Allocation-free.
    pub(crate) fn set_external_state(&mut self, x1: &[f64], x2: &[f64]) -> bool {
        if self.done {
            return false;
        }
        if x1.iter().chain(x2).any(|x| !x.is_finite()) {
            let t = self.k.saturating_sub(1) as f64 * self.opts.controller_period;
            self.rec.diverged(t);
            self.done = true;
            return false;
        }
        self.plant.set_state(x1, x2);
        true
    }

    /// For [`ExternalLoop`](crate::external::ExternalLoop): the plant
    /// outside has been advanced to `t_{k+1}`.
    pub(crate) fn advance_external(&mut self) {
        self.k += 1;
    }

    /// Steps until the run ends. Allocation-free.
    pub fn run_to_end(&mut self) {
        let clock = Instant::now();
        while self.step() {}
        self.rec.wall += clock.elapsed().as_secs_f64();
    }

    /// Post-processes into a [`RunOutput`] (allocates; call once at the end).
    pub fn finish(mut self) -> RunOutput {
        // where the run stopped (the stability indicator visits it)
        let stop_q = self.plant.x1().to_vec();
        let t = self.time();
        let end = End {
            controller: self.ctrl.name(),
            final_weights: self.ctrl.adaptive_state().to_vec(),
            model: self.plant.model(),
            stop: (&stop_q, t),
            actuator: self.actuator.as_ref(),
            sensing: self.sensing.as_ref(),
            moving: self.moving.as_ref(),
            pass: None,
        };
        self.rec.finish(&self.opts, end)
    }
}

/// Runs a scenario from start to end.
///
/// # Errors
/// [`SimError`] if setup fails. A run that hits a barrier or diverges is not
/// an error: see [`RunOutput::outcome`].
pub fn run(s: &Scenario) -> Result<RunOutput, SimError> {
    let mut sim = Simulation::new(s)?;
    sim.run_to_end();
    Ok(sim.finish())
}
