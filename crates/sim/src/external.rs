//! The closed loop with a plant integrated outside this crate (MuJoCo, a
//! robot, another simulator): [`ExternalLoop`], a [`Simulation`] on an
//! [`ExternalPlant`].
//!
//! [`ExternalPlant`] is the [`Plant`] whose state the caller sets and whose
//! [`advance`](Plant::advance) is the caller's own step. At controller
//! sample `k` (`t_k = k·T_c`) the caller passes the plant's state
//! `x1 = q` (rad), `x2 = q̇` (rad/s) at `t_k` — the controller's and the
//! paper's naming — to [`ExternalLoop::control`]; the loop runs steps 1–4 of
//! [`crate::run`] (noise `d(t_k)`, reference, `compute`, recording, weights
//! to `t_{k+1}`) on exactly the code path [`Simulation::step`] uses, and
//! returns `τ`, which the caller holds over `[t_k, t_{k+1})` while it
//! advances its plant by `T_c`. After the last sample (`k = periods`) or a
//! refused one, `control` returns `None`; [`ExternalLoop::finish`] gives the
//! same [`RunOutput`] (trace, metrics, approximation samples, final weights)
//! as [`Simulation::finish`], for [`crate::write_outputs`] like any run.
//!
//! What stays on this side: the controller, the reference, the disturbance
//! force `f(t)` with its seeded noise ([`ExternalLoop::force`], for the
//! caller to apply at [`ExternalLoop::disturbance_link`]), the trace and the
//! metrics. No URDF plant is integrated here. The model-dependent analysis
//! (`M(q)` for `V2(0)` and the bounds report, `F(Z)` of eq. (47) for the
//! approximation samples) needs a model: [`ExternalLoop::new`] switches it
//! on and keeps the scenario's [`RigidBodyPlant`] as that model only —
//! evaluated on the external plant's states, never integrated;
//! [`ExternalLoop::with_analysis`]`(s, false)` holds no model at all, and
//! its metrics say the analysis was switched off.
//!
//! Fed the internal plant's own RK4 states, the loop reproduces
//! [`Simulation`] bit for bit (`tests/external.rs`). No call allocates.

use control::Controller;

use crate::disturbance::Force;
use crate::error::SimError;
use crate::plant::{Plant, PlantModel};
use crate::rigid_body::RigidBodyPlant;
use crate::run::{RunOutput, Simulation};
use crate::scenario::Scenario;

/// Where the disturbance force lives: alone, or in the analysis model (so
/// its noise is drawn once, for both the caller and the model).
#[derive(Debug)]
enum Disturbance {
    Force(Box<Force>),
    Model(Box<RigidBodyPlant>),
}

/// A plant the caller advances: its state `x1 = q` (rad), `x2 = q̇` (rad/s)
/// is set at each sample ([`Plant::set_state`]) and
/// [`advance`](Plant::advance) does nothing (the caller has advanced it).
/// It holds the disturbance force `f(t)` with its seeded noise, drawn at
/// each sample ([`Plant::sample`]) for the caller to apply, and optionally a
/// [`RigidBodyPlant`] as the model of the analysis observer.
#[derive(Debug)]
pub struct ExternalPlant {
    n: usize,
    /// `[x1; x2]`.
    y: Vec<f64>,
    link: Option<String>,
    disturbance: Disturbance,
}

impl ExternalPlant {
    /// An external plant of `n` joints without a model, with the force
    /// `force` acting at the URDF link `link` (`None`: no force).
    pub fn new(n: usize, link: Option<String>, force: Force) -> Self {
        Self {
            n,
            y: vec![0.0; 2 * n],
            link,
            disturbance: Disturbance::Force(Box::new(force)),
        }
    }

    /// An external plant whose analysis model is `model` (never
    /// integrated); the force is the model's ([`RigidBodyPlant::force`]),
    /// acting at the URDF link `link` (`None`: no force).
    pub fn with_model(link: Option<String>, model: RigidBodyPlant) -> Self {
        let n = model.dof();
        Self {
            n,
            y: vec![0.0; 2 * n],
            link,
            disturbance: Disturbance::Model(Box::new(model)),
        }
    }

    /// The URDF link the disturbance force acts on, if any.
    pub fn disturbance_link(&self) -> Option<&str> {
        self.link.as_deref()
    }

    /// `f(t)` (N, world axes): the deterministic part at `t` (s) plus the
    /// noise `d(t_k)` drawn at the last sample; zeros without a link.
    pub fn force(&self, t: f64) -> [f64; 3] {
        if self.link.is_none() {
            return [0.0; 3];
        }
        match &self.disturbance {
            Disturbance::Force(f) => f.at(t),
            Disturbance::Model(m) => m.force().at(t),
        }
    }
}

impl Plant for ExternalPlant {
    fn dof(&self) -> usize {
        self.n
    }

    fn x1(&self) -> &[f64] {
        &self.y[..self.n]
    }

    fn x2(&self) -> &[f64] {
        &self.y[self.n..]
    }

    fn set_state(&mut self, x1: &[f64], x2: &[f64]) {
        self.y[..self.n].copy_from_slice(x1);
        self.y[self.n..].copy_from_slice(x2);
    }

    /// Draws the noise `d(t_k)`, held until the next sample.
    fn sample(&mut self, _t: f64) {
        match &mut self.disturbance {
            Disturbance::Force(f) => f.sample_noise(),
            Disturbance::Model(m) => m.force_mut().sample_noise(),
        }
    }

    /// Nothing: the caller advances its plant and sets the next state.
    fn advance(&mut self, _t: f64, _period: f64, _tau: &[f64]) {}

    fn model(&mut self) -> Option<&mut dyn PlantModel> {
        match &mut self.disturbance {
            Disturbance::Force(_) => None,
            Disturbance::Model(m) => Some(m.as_mut()),
        }
    }
}

/// A closed loop whose plant the caller integrates. See the module doc.
pub struct ExternalLoop<C: Controller + ?Sized = dyn Controller + Send> {
    sim: Simulation<C, ExternalPlant>,
    n: usize,
}

impl<C: Controller + ?Sized> std::fmt::Debug for ExternalLoop<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ExternalLoop")
            .field("sim", &self.sim)
            .field("link", &self.disturbance_link())
            .finish()
    }
}

impl ExternalLoop {
    /// The loop of scenario `s`: its controller, reference, noise seed,
    /// recorders and options, exactly as [`Simulation::new`] builds them,
    /// with the model-dependent analysis on (the scenario's
    /// [`RigidBodyPlant`] as its model, not integrated).
    ///
    /// # Errors
    /// As [`Simulation::new`].
    pub fn new(s: &Scenario) -> Result<Self, SimError> {
        Self::with_analysis(s, true)
    }

    /// As [`new`](Self::new), with the model-dependent analysis on
    /// (`analysis = true`: the scenario's [`RigidBodyPlant`] is kept as its
    /// model) or off (no model is kept; `V2(0)`, `λ(M)` and the
    /// approximation samples are absent, and the metrics say so). The loop
    /// is built once, on the external plant: no plant is integrated or
    /// built only to be dropped.
    ///
    /// # Errors
    /// As [`Simulation::new`]; [`SimError::Option`] naming
    /// `disturbance.pulse` for a scenario with torque pulses (the external
    /// plant would not feel them).
    pub fn with_analysis(s: &Scenario, analysis: bool) -> Result<Self, SimError> {
        // the caller integrates the plant and applies only f(t): joint
        // torque pulses would be silently lost
        if let Some(p) = s.pulses().first() {
            return Err(SimError::Option {
                what: "disturbance.pulse",
                value: format!("{} pulse(s), the first at {} s", s.pulses().len(), p.start),
                reason: "torque pulses act inside sim's own plants only; an external plant must add them itself",
            });
        }
        let (ctrl, mut opts) = Simulation::scenario_parts(s)?;
        opts.model_analysis = analysis;
        let link = s.disturbance_link().map(str::to_owned);
        let plant = if analysis {
            ExternalPlant::with_model(link, s.plant())
        } else {
            ExternalPlant::new(s.dof(), link, s.force(s.seed))
        };
        let sim =
            Simulation::from_parts(plant, ctrl, s.reference().clone(), s.x1_0(), s.x2_0(), opts)?
                .with_scenario_devices(s)?;
        Ok(Self::from_simulation(sim))
    }
}

impl<C: Controller + ?Sized> ExternalLoop<C> {
    /// Wraps a freshly built [`Simulation`] on an [`ExternalPlant`] (no
    /// step taken).
    pub fn from_simulation(sim: Simulation<C, ExternalPlant>) -> Self {
        let n = sim.plant().dof();
        Self { sim, n }
    }

    /// Number of joints `n`.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// `t_k` (s): the time of the state the next [`control`](Self::control)
    /// call expects.
    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// True once the run has ended (last sample taken, or stopped).
    pub fn is_done(&self) -> bool {
        self.sim.is_done()
    }

    /// The external plant (state, force, model).
    pub fn plant(&self) -> &ExternalPlant {
        self.sim.plant()
    }

    /// The URDF link the disturbance force acts on, if any.
    pub fn disturbance_link(&self) -> Option<&str> {
        self.sim.plant().disturbance_link()
    }

    /// `f(t)` (N, world axes): the deterministic part at `t` (s) plus the
    /// noise `d(t_k)` drawn at the last sample. It acts on the robot as
    /// `−f` at the origin of [`disturbance_link`](Self::disturbance_link)
    /// (the plant's `−Jᵀ(q) f`, eq. 1). Zeros without a link.
    pub fn force(&self, t: f64) -> [f64; 3] {
        self.sim.plant().force(t)
    }

    /// The controller sample at `t_k` from the external plant's state
    /// `x1 = q` (rad), `x2 = q̇` (rad/s), both length n: returns `τ` (N·m,
    /// length n) to hold over `[t_k, t_{k+1})`, or `None` when the run has
    /// ended (the last sample `k = periods` is recorded and returns `None`;
    /// a barrier refusal, or a non-finite state — [`Outcome::PlantDiverged`]
    /// at `t_{k−1}` — ends it too). Allocation-free.
    ///
    /// [`Outcome::PlantDiverged`]: crate::Outcome::PlantDiverged
    ///
    /// # Errors
    /// [`SimError::Dimension`] if `x1` or `x2` is not of length n.
    pub fn control(&mut self, x1: &[f64], x2: &[f64]) -> Result<Option<&[f64]>, SimError> {
        for (what, got) in [("x1", x1.len()), ("x2", x2.len())] {
            if got != self.n {
                return Err(SimError::Dimension {
                    what,
                    expected: self.n,
                    got,
                    n: self.n,
                });
            }
        }
        if !self.sim.set_external_state(x1, x2) || !self.sim.sample() {
            return Ok(None);
        }
        self.sim.advance_external();
        Ok(Some(self.sim.tau()))
    }

    /// Post-processes into a [`RunOutput`] (allocates; call once at the end).
    /// The metrics' wall time is 0 until the caller sets it
    /// ([`Metrics::set_wall_time`](crate::Metrics::set_wall_time)) to the
    /// time its loop took.
    pub fn finish(self) -> RunOutput {
        self.sim.finish()
    }
}
