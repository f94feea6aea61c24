//! The closed loop with a plant integrated outside this crate (MuJoCo, a
//! robot, another simulator): [`ExternalLoop`].
//!
//! It is a [`Simulation`] whose plant step is done by the caller. At
//! controller sample `k` (`t_k = k·T_c`) the caller passes the plant's state
//! `(q, q̇)` at `t_k` to [`ExternalLoop::control`]; the loop runs steps 1–4
//! of [`crate::run`] (noise `d(t_k)`, reference, `compute`, recording,
//! weights to `t_{k+1}`) on exactly the code path [`Simulation::step`] uses,
//! and returns `τ`, which the caller holds over `[t_k, t_{k+1})` while it
//! advances its plant by `T_c`. After the last sample (`k = periods`) or a
//! refused one, `control` returns `None`; [`ExternalLoop::finish`] gives the
//! same [`RunOutput`] (trace, metrics, Fig. 6 samples, final weights) as
//! [`Simulation::finish`], for [`crate::write_outputs`] like any run.
//!
//! What stays on this side: the controller, the reference, the disturbance
//! force `f(t)` with its seeded noise ([`ExternalLoop::force`], for the
//! caller to apply at [`ExternalLoop::disturbance_link`]), the trace and the
//! metrics. The internal [`Plant`](crate::plant::Plant) is still used where
//! `Simulation` uses it outside the integration: `M(q)` for `V2(0)` and the
//! bounds report, and `F(Z)` of eq. (47) for the Fig. 6 samples; both are the
//! internal model's, evaluated on the external plant's states.
//!
//! Fed the internal plant's own RK4 states, the loop reproduces
//! [`Simulation`] bit for bit (`tests/external.rs`). No call allocates.

use control::Controller;

use crate::error::SimError;
use crate::run::{RunOutput, Simulation};
use crate::scenario::Scenario;

/// A closed loop whose plant the caller integrates. See the module doc.
pub struct ExternalLoop<C: Controller + ?Sized = dyn Controller + Send> {
    sim: Simulation<C>,
    n: usize,
    link: Option<String>,
}

impl<C: Controller + ?Sized> std::fmt::Debug for ExternalLoop<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ExternalLoop")
            .field("sim", &self.sim)
            .field("link", &self.link)
            .finish()
    }
}

impl ExternalLoop {
    /// The loop of scenario `s`: its controller, reference, noise seed,
    /// recorders and options, exactly as [`Simulation::new`] builds them.
    ///
    /// # Errors
    /// As [`Simulation::new`].
    pub fn new(s: &Scenario) -> Result<Self, SimError> {
        let link = s.disturbance_link().map(str::to_owned);
        Ok(Self::from_simulation(Simulation::new(s)?, link))
    }
}

impl<C: Controller + ?Sized> ExternalLoop<C> {
    /// Wraps a freshly built [`Simulation`] (no step taken); `link` names the
    /// URDF link the disturbance force acts on (`None`: no force).
    pub fn from_simulation(sim: Simulation<C>, link: Option<String>) -> Self {
        let n = sim.plant().dof();
        Self { sim, n, link }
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

    /// The URDF link the disturbance force acts on, if any.
    pub fn disturbance_link(&self) -> Option<&str> {
        self.link.as_deref()
    }

    /// `f(t)` (N, world axes): the deterministic part at `t` (s) plus the
    /// noise `d(t_k)` drawn at the last sample. It acts on the robot as
    /// `−f` at the origin of [`disturbance_link`](Self::disturbance_link)
    /// (the plant's `−Jᵀ(q) f`, eq. 1). Zeros without a link.
    pub fn force(&self, t: f64) -> [f64; 3] {
        if self.link.is_none() {
            return [0.0; 3];
        }
        self.sim.plant().force().at(t)
    }

    /// The controller sample at `t_k` from the external plant's state
    /// `q` (rad), `qd` (rad/s), both length n: returns `τ` (N·m, length n)
    /// to hold over `[t_k, t_{k+1})`, or `None` when the run has ended (the
    /// last sample `k = periods` is recorded and returns `None`; a barrier
    /// refusal, or a non-finite state — [`Outcome::PlantDiverged`] at
    /// `t_{k−1}` — ends it too). Allocation-free.
    ///
    /// [`Outcome::PlantDiverged`]: crate::Outcome::PlantDiverged
    ///
    /// # Errors
    /// [`SimError::Dimension`] if `q` or `qd` is not of length n.
    pub fn control(&mut self, q: &[f64], qd: &[f64]) -> Result<Option<&[f64]>, SimError> {
        for (what, got) in [("q", q.len()), ("qd", qd.len())] {
            if got != self.n {
                return Err(SimError::Dimension {
                    what,
                    expected: self.n,
                    got,
                    n: self.n,
                });
            }
        }
        if !self.sim.set_external_state(q, qd) || !self.sim.sample() {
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
