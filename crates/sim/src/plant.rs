//! The plant interface of the closed loop: what [`Simulation`](crate::Simulation)
//! needs from a plant, in two layers.
//!
//! * [`Plant`] is what the loop calls: the dimension `n`, the state
//!   `x1 = q` (rad) and `x2 = q̇` (rad/s) — the controller's and the paper's
//!   naming —, a hook at each controller sample ([`Plant::sample`]: a plant
//!   with a sampled disturbance draws it there), and
//!   [`Plant::advance`]`(t, period, τ)`, which moves the state from `t` to
//!   `t + period` with `τ` held. A plant that is not an ODE of ours — a
//!   simulator with its own integrator, a robot, the caller of
//!   [`ExternalLoop`](crate::ExternalLoop) ([`ExternalPlant`](crate::external::ExternalPlant)) —
//!   implements this trait directly.
//! * [`Dynamics`] is an ODE `ẏ = f(t, y, τ)` on `y = [x1; x2]`; wrapped in
//!   [`Integrated`] it is a [`Plant`] integrated by sim's classical RK4
//!   ([`Rk4`]) at a fixed step `dt`, `period/dt` steps per period. A user
//!   who writes a derivative gets sim's integrator, its stage times and its
//!   bits for free: [`RigidBodyPlant`](crate::RigidBodyPlant) is one, and
//!   `Simulation::new` runs `Integrated<RigidBodyPlant>`.
//!
//! Why two traits and an adapter rather than one trait with both a step and
//! a derivative, or a blanket `impl<D: Dynamics> Plant for D`: the loop
//! must not know how a plant is advanced (an external plant has no
//! derivative to offer), while an ODE plant must not re-implement RK4 (its
//! results would drift from the built-in plant's by rounding). A blanket
//! impl cannot hold the state and the RK4 stages an ODE needs; the adapter
//! owns them (allocated once in [`Integrated::new`]), so [`Plant::advance`]
//! allocates nothing.
//!
//! The model-dependent analysis (eq. 47's `F(Z)` for the approximation
//! samples, `V2(0)`, `λ(M)` of the bounds report) is not part of advancing a
//! plant: it asks the plant for a [`PlantModel`] through [`Plant::model`]
//! only when it is switched on
//! ([`LoopOptions::model_analysis`](crate::run::LoopOptions::model_analysis)).
//! A plant without a model (the default `None`) still runs; its metrics
//! name what the analysis could not compute.

use crate::error::SimError;
use crate::integrator::{Rk4, steps_per_period, substeps};

/// What the closed loop needs from a plant. States are joint coordinates:
/// `x1 = q` (rad) and `x2 = q̇` (rad/s), each of length [`dof`](Plant::dof).
/// Every method the loop calls per period must be allocation-free.
pub trait Plant {
    /// Number of joints `n`.
    fn dof(&self) -> usize;

    /// `x1 = q` (rad, length n), the state at the time the plant was last
    /// advanced to (or set at).
    fn x1(&self) -> &[f64];

    /// `x2 = q̇` (rad/s, length n), at the same time as [`x1`](Plant::x1).
    fn x2(&self) -> &[f64];

    /// Sets the state (the initial state before a run; an external plant's
    /// measured state at each sample). Both of length n; the caller checks
    /// the lengths (the loop does before it calls).
    fn set_state(&mut self, x1: &[f64], x2: &[f64]);

    /// Called at each controller sample `t_k` (s) before the controller
    /// sees the state: a plant with a sampled disturbance draws its noise
    /// `d(t_k)` here, held until the next sample. Default: nothing.
    fn sample(&mut self, t: f64) {
        let _ = t;
    }

    /// Checks, once before a run, that the plant can advance by `period`
    /// (s). Default: any period. [`Integrated`] requires an integer
    /// multiple (≥ 1) of its `dt`.
    ///
    /// # Errors
    /// [`SimError::Option`] naming `controller_period`.
    fn check_period(&self, period: f64) -> Result<(), SimError> {
        let _ = period;
        Ok(())
    }

    /// Advances the state from `t` to `t + period` (s) with the torque `tau`
    /// (N·m, length n) held. Allocation-free. A state that becomes
    /// non-finite is the loop's to detect (it ends the run as
    /// [`Outcome::PlantDiverged`](crate::Outcome::PlantDiverged)).
    fn advance(&mut self, t: f64, period: f64, tau: &[f64]);

    /// The model the analysis observer evaluates (eq. 47's `F(Z)`, `M(q)`),
    /// when the plant has one. Called only when the analysis is switched
    /// on. Default: `None` (no model; the analysis is reported absent).
    fn model(&mut self) -> Option<&mut dyn PlantModel> {
        None
    }
}

/// A plant given as an ODE on `y = [x1; x2]` (length 2n): sim's RK4
/// integrates it when wrapped in [`Integrated`].
pub trait Dynamics {
    /// Number of joints `n`.
    fn dof(&self) -> usize;

    /// Writes `ẏ = [x2; q̈]` into `dy` (length 2n) for the state `y` (length
    /// 2n) at time `t` (s) under the held torque `tau` (N·m, length n).
    /// Called at the four RK4 stage times of every step; allocation-free.
    fn derivative(&mut self, t: f64, y: &[f64], tau: &[f64], dy: &mut [f64]);

    /// As [`Plant::sample`]: at each controller sample `t_k` (s), e.g. to
    /// draw a held noise. Default: nothing.
    fn sample(&mut self, t: f64) {
        let _ = t;
    }

    /// As [`Plant::model`]. Default: `None`.
    fn model(&mut self) -> Option<&mut dyn PlantModel> {
        None
    }
}

/// The model-dependent quantities of the analysis observer. Both
/// allocation-free; vectors of length n.
pub trait PlantModel {
    /// `M(q)` (kg·m², n × n, symmetric positive definite) at `q` (rad): for
    /// `V2(0) = V1(0) + ½ z(0)ᵀ M(x1(0)) z(0)` (13) and `λ(M)` of the bounds
    /// report (55), (60).
    fn mass_matrix(&mut self, q: &[f64]) -> &nalgebra::DMatrix<f64>;

    /// The unknown term of eq. (47) at time `t` (s), state `x1` (rad), `x2`
    /// (rad/s) and the virtual control's derivative `alpha_dot` (rad/s²):
    /// `F = −(Jᵀ f(t) + C(x1, x2) x2 + G(x1) + M(x1) α̇)` (N·m), plus the
    /// model's other unmodelled torques (e.g. `−τ_f`), written to `out`.
    fn unknown_term(&mut self, t: f64, x1: &[f64], x2: &[f64], alpha_dot: &[f64], out: &mut [f64]);

    /// The gravity torque `G(q)` (N·m) at `q` (rad), written to `out`, for
    /// the effort metric `∫‖τ − G(q)‖² dt`
    /// ([`crate::metrics::EffortMetrics`]); returns false (and leaves `out`)
    /// when the model does not provide it (the default).
    fn gravity(&mut self, q: &[f64], out: &mut [f64]) -> bool {
        let _ = (q, out);
        false
    }
}

/// A [`Dynamics`] integrated by classical RK4 at the fixed step `dt`: a
/// [`Plant`]. Over a period, `period/dt` steps at `t + s·dt`
/// (`s = 0, 1, …`), `τ` held; this is the loop of every built-in run.
#[derive(Debug, Clone)]
pub struct Integrated<D> {
    dynamics: D,
    n: usize,
    dt: f64,
    /// `[x1; x2]`.
    y: Vec<f64>,
    rk: Rk4,
}

impl<D: Dynamics> Integrated<D> {
    /// `dynamics` integrated at `dt` (s), from the state 0 (set it with
    /// [`Plant::set_state`]; `Simulation` sets its initial state).
    ///
    /// # Errors
    /// [`SimError::Option`] naming `dt` when it is not finite and > 0.
    pub fn new(dynamics: D, dt: f64) -> Result<Self, SimError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(SimError::Option {
                what: "dt",
                value: dt.to_string(),
                reason: "must be finite and > 0 s",
            });
        }
        let n = dynamics.dof();
        Ok(Self {
            dynamics,
            n,
            dt,
            y: vec![0.0; 2 * n],
            rk: Rk4::new(2 * n),
        })
    }

    /// The integration step `dt` (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The state `y = [x1; x2]` (length 2n).
    pub fn state(&self) -> &[f64] {
        &self.y
    }

    /// The dynamics.
    pub fn dynamics(&self) -> &D {
        &self.dynamics
    }

    /// The dynamics, mutable.
    pub fn dynamics_mut(&mut self) -> &mut D {
        &mut self.dynamics
    }

    /// The dynamics, unwrapped.
    pub fn into_dynamics(self) -> D {
        self.dynamics
    }

    /// RK4 steps per `period` ([`steps_per_period`]).
    fn steps(&self, period: f64) -> usize {
        steps_per_period(period, self.dt)
    }
}

impl<D: Dynamics> Plant for Integrated<D> {
    fn dof(&self) -> usize {
        self.n
    }

    fn x1(&self) -> &[f64] {
        &self.y[..self.n]
    }

    fn x2(&self) -> &[f64] {
        &self.y[self.n..]
    }

    #[track_caller]
    fn set_state(&mut self, x1: &[f64], x2: &[f64]) {
        self.y[..self.n].copy_from_slice(x1);
        self.y[self.n..].copy_from_slice(x2);
    }

    fn sample(&mut self, t: f64) {
        self.dynamics.sample(t);
    }

    fn check_period(&self, period: f64) -> Result<(), SimError> {
        match substeps(period, self.dt) {
            Some(_) => Ok(()),
            None => Err(SimError::Option {
                what: "controller_period",
                value: period.to_string(),
                reason: "must be an integer multiple (≥ 1) of the plant's dt",
            }),
        }
    }

    fn advance(&mut self, t: f64, period: f64, tau: &[f64]) {
        let steps = self.steps(period);
        let dynamics = &mut self.dynamics;
        for s in 0..steps {
            let ts = t + s as f64 * self.dt;
            self.rk.step(
                |tt, y, dy| dynamics.derivative(tt, y, tau, dy),
                ts,
                self.dt,
                &mut self.y,
            );
        }
    }

    fn model(&mut self) -> Option<&mut dyn PlantModel> {
        self.dynamics.model()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `q̈ = −ω² q + τ` per joint, no model.
    struct Oscillator {
        w: f64,
    }

    impl Dynamics for Oscillator {
        fn dof(&self) -> usize {
            1
        }
        fn derivative(&mut self, _t: f64, y: &[f64], tau: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = -self.w * self.w * y[0] + tau[0];
        }
    }

    #[test]
    fn integrated_oscillator_matches_closed_form() {
        // q(0) = 1, q̇(0) = 0, τ = 0: q = cos ωt, q̇ = −ω sin ωt.
        let w = 2.0;
        let mut p = Integrated::new(Oscillator { w }, 1e-3).unwrap();
        p.set_state(&[1.0], &[0.0]);
        for k in 0..1000 {
            // periods of 5 steps
            p.advance(k as f64 * 5e-3, 5e-3, &[0.0]);
        }
        let t: f64 = 5.0;
        assert!((p.x1()[0] - (w * t).cos()).abs() < 1e-10);
        assert!((p.x2()[0] + w * (w * t).sin()).abs() < 1e-10);
        assert!(p.model().is_none());
    }

    #[test]
    fn held_torque_gives_the_static_offset() {
        // τ = ω² q* held: the oscillation is about q* = τ/ω²; from rest at q*
        // the state stays there.
        let mut p = Integrated::new(Oscillator { w: 3.0 }, 1e-3).unwrap();
        p.set_state(&[0.5], &[0.0]);
        p.advance(0.0, 1.0, &[4.5]);
        assert!((p.x1()[0] - 0.5).abs() < 1e-12 && p.x2()[0].abs() < 1e-12);
    }

    #[test]
    fn period_and_step_are_checked() {
        assert!(Integrated::new(Oscillator { w: 1.0 }, 0.0).is_err());
        assert!(Integrated::new(Oscillator { w: 1.0 }, f64::NAN).is_err());
        let p = Integrated::new(Oscillator { w: 1.0 }, 1e-3).unwrap();
        assert!(p.check_period(4e-3).is_ok());
        let e = p.check_period(1.5e-3).unwrap_err();
        assert!(e.to_string().contains("controller_period"), "{e}");
    }
}
