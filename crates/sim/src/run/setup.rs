//! Building a [`Simulation`]: from a [`Scenario`] ([`Simulation::new`],
//! its controller, measurement noise and [`LoopOptions`]), and the devices
//! put on any loop not yet stepped — the actuator model, the sensing chain
//! and the velocity limits the metrics count against (issue 23).

use control::Controller;

use super::{BoundGains, LoopOptions, Simulation};
use crate::actuator::Actuator;
use crate::error::{ScenarioError, SimError};
use crate::metrics::DeviceAccumulator;
use crate::plant::{Integrated, Plant};
use crate::scenario::Scenario;
use crate::sensing::Sensing;

impl Simulation {
    /// Sets up the plant, controller, buffers and recorders for `s`; the
    /// controller is built from [`Scenario::controller_spec`], the plant is
    /// [`Scenario::plant`] under RK4 at [`Scenario::dt`], and the
    /// model-dependent analysis is on.
    ///
    /// # Errors
    /// [`SimError::Scenario`] if the controller cannot be built (cannot
    /// happen for a scenario that validated, except when memory runs out).
    pub fn new(s: &Scenario) -> Result<Self, SimError> {
        let (ctrl, opts) = Self::scenario_parts(s)?;
        let plant = Integrated::new(s.plant(), s.dt())?;
        Simulation::from_parts(plant, ctrl, s.reference().clone(), s.x1_0(), s.x2_0(), opts)?
            .with_scenario_devices(s)
    }

    /// The scenario's controller (built from [`Scenario::controller_spec`],
    /// wrapped in the measurement noise when the scenario has some) and its
    /// [`LoopOptions`] (model analysis on): what [`new`](Self::new) and
    /// [`ExternalLoop`](crate::ExternalLoop) put around their plants.
    pub(crate) fn scenario_parts(
        s: &Scenario,
    ) -> Result<(Box<dyn Controller + Send>, LoopOptions), SimError> {
        let spec = s.controller_spec();
        let ctrl = spec.build().map_err(|error| {
            crate::scenario::name_joints(
                ScenarioError::Control {
                    source_name: s.source_name().to_owned(),
                    joint: None,
                    error,
                },
                &s.joint_names(),
            )
        })?;
        let cfg = s.config();
        let (n1, n2) = (
            cfg.disturbance.measurement_noise_x1,
            cfg.disturbance.measurement_noise_x2,
        );
        let ctrl: Box<dyn Controller + Send> = if n1 > 0.0 || n2 > 0.0 {
            Box::new(crate::measurement::NoisyMeasurement::new(
                ctrl, n1, n2, s.seed,
            ))
        } else {
            ctrl
        };
        let opts = LoopOptions {
            name: s.name().to_owned(),
            joint_names: s.joint_names(),
            network: spec.network_name().to_owned(),
            dt: s.dt(),
            controller_period: s.controller_period(),
            periods: s.periods(),
            duration: cfg.duration,
            weights: cfg.integrator.weights,
            ka: s.ka().to_vec(),
            centre: s.barrier_centre().to_vec(),
            kc1: s.kc1().to_vec(),
            trace_decimation: cfg.output.trace_decimation,
            metrics_window: cfg.output.metrics_window,
            approximation_stride: cfg
                .output
                .approximation_samples
                .then_some(cfg.output.approximation_stride),
            model_analysis: true,
            layout: spec.layout,
            bound_gains: spec.law.uses_gains().then(|| BoundGains {
                iblf: spec.law.is_iblf(),
                k1: spec.k1.clone(),
                k2: spec.k2.clone(),
                sigma: spec
                    .network
                    .as_ref()
                    .map(|n| (n.q.clone(), n.theta.clone())),
            }),
        };
        Ok((ctrl, opts))
    }
}

impl<C: Controller + ?Sized, P: Plant> Simulation<C, P> {
    /// The controller, mutable (e.g. to set an externally chosen action
    /// between steps, as [`crate::env::Env`] does).
    pub fn controller_mut(&mut self) -> &mut C {
        self.ctrl.as_mut()
    }

    /// How the run stands: [`Outcome::Completed`](crate::metrics::Outcome::Completed) until it stops, then why
    /// it stopped.
    pub fn outcome(&self) -> &crate::metrics::Outcome {
        &self.rec.outcome
    }

    /// `Ok` for a loop not yet stepped.
    pub(super) fn check_fresh(&self) -> Result<(), SimError> {
        if self.k != 0 || self.done {
            return Err(SimError::Option {
                what: "plant",
                value: format!("after sample {}", self.k),
                reason: "the loop's parts can only be replaced before the first step",
            });
        }
        Ok(())
    }

    /// The scenario's `[actuator]`, `[sensing]`, URDF velocity limits and
    /// its law's velocity gain (for `max_lambda_dt`:
    /// [`crate::stability::velocity_gain`]) on this loop (not yet stepped):
    /// what [`Simulation::new`] and
    /// [`ExternalLoop`](crate::ExternalLoop) add to
    /// [`from_parts`](Self::from_parts).
    ///
    /// # Errors
    /// As [`with_actuator`](Self::with_actuator) and
    /// [`with_sensing`](Self::with_sensing) (not for a validated scenario).
    pub fn with_scenario_devices(mut self, s: &Scenario) -> Result<Self, SimError> {
        self.check_fresh()?;
        self.rec.velocity_gain = crate::stability::velocity_gain(s.controller_spec());
        self.moving = s
            .moving_barrier()
            .cloned()
            .map(crate::barrier::MovingBarrier::new);
        let (n, period) = (self.n, self.opts.controller_period);
        let mut sim = self.with_velocity_limits(s.velocity_limits())?;
        if let Some(a) = s.actuator() {
            sim = sim.with_actuator(Actuator::new(a.clone(), n, period)?)?;
        }
        if let Some(x) = s.sensing() {
            sim = sim.with_sensing(Sensing::new(x.clone(), n, period)?)?;
        }
        Ok(sim)
    }

    /// The loop with the actuator model `a` between the controller and the
    /// plant (module doc); the trace gains the columns `tau_delivered_1…n`
    /// and the metrics [`Metrics::actuator`]. For a loop not yet stepped.
    ///
    /// # Errors
    /// [`SimError::Dimension`] if `a` is not for the plant's `n` joints;
    /// [`SimError::Option`] naming `actuator` if its period is not the
    /// loop's controller period, or once the loop has been stepped.
    pub fn with_actuator(mut self, a: Actuator) -> Result<Self, SimError> {
        self.check_fresh()?;
        self.check_device("actuator", a.dof(), a.period())?;
        if self.actuator.is_none() {
            self.rec.trace.add_extra("tau_delivered", self.rec.rows);
        }
        self.actuator = Some(a);
        Ok(self)
    }

    /// The loop with the sensing chain `s` between the plant and the
    /// controller (module doc); the trace gains `x1_measured_1…n` and
    /// `x2_measured_1…n`, the metrics [`Metrics::sensing`]. For a loop not
    /// yet stepped.
    ///
    /// # Errors
    /// As [`with_actuator`](Self::with_actuator), naming `sensing`.
    pub fn with_sensing(mut self, s: Sensing) -> Result<Self, SimError> {
        self.check_fresh()?;
        self.check_device("sensing", s.dof(), self.opts.controller_period)?;
        if self.sensing.is_none() {
            self.rec.trace.add_extra("x1_measured", self.rec.rows);
            self.rec.trace.add_extra("x2_measured", self.rec.rows);
        }
        self.sensing = Some(s);
        Ok(self)
    }

    /// The loop with per-joint velocity limits (rad/s; `None`: no limit on
    /// that joint) for [`Metrics::velocity_limits`]; default none (the
    /// scenario's URDF limits under [`Simulation::new`]).
    ///
    /// # Errors
    /// [`SimError::Dimension`] if `limits` does not have `n` entries;
    /// [`SimError::Option`] once the loop has been stepped.
    pub fn with_velocity_limits(mut self, limits: Vec<Option<f64>>) -> Result<Self, SimError> {
        self.check_fresh()?;
        if limits.len() != self.n && !limits.is_empty() {
            return Err(SimError::Dimension {
                what: "velocity_limits",
                expected: self.n,
                got: limits.len(),
                n: self.n,
            });
        }
        self.rec.dev = DeviceAccumulator::new(self.n, self.opts.metrics_window, limits);
        Ok(self)
    }

    fn check_device(&self, what: &'static str, n: usize, period: f64) -> Result<(), SimError> {
        if n != self.n {
            return Err(SimError::Dimension {
                what,
                expected: self.n,
                got: n,
                n: self.n,
            });
        }
        if period != self.opts.controller_period {
            return Err(SimError::Option {
                what,
                value: format!("period {period:?} s"),
                reason: "must be built for the loop's controller_period",
            });
        }
        Ok(())
    }

    /// The devices of `self` moved onto `sim` (for the rebuilding methods).
    pub(super) fn carry_devices<Q: Plant>(
        (actuator, sensing, vel, moving): (
            Option<Actuator>,
            Option<Sensing>,
            Vec<Option<f64>>,
            Option<crate::barrier::MovingBarrier>,
        ),
        sim: Simulation<C, Q>,
    ) -> Result<Simulation<C, Q>, SimError> {
        let mut sim = sim.with_velocity_limits(vel)?;
        sim.moving = moving;
        if let Some(a) = actuator {
            sim = sim.with_actuator(a)?;
        }
        if let Some(s) = sensing {
            sim = sim.with_sensing(s)?;
        }
        Ok(sim)
    }
}
