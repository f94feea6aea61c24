//! [`RigidBodyPlant`], the URDF plant of eqs (1)–(2): robot-model rigid-body dynamics plus the
//! external disturbance `−Jᵀ(q) f(t)` and an optional friction-like torque,
//!
//! `M(q) q̈ + C(q, q̇) q̇ + G(q) = τ + τ_p(t) − Jᵀ(q) f(t) − τ_f(q̇)`,
//!
//! with `J` the world-aligned linear rows (3 × n) of the frame Jacobian of the
//! disturbance link (robot-model's `frame_jacobian`, Pinocchio
//! LOCAL_WORLD_ALIGNED) and `f` a world-frame force (N) applied at the link
//! origin, and `τ_p(t)` the sum of the force's joint-torque pulses active at
//! `t` ([`TorquePulse`](crate::disturbance::TorquePulse), zero without
//! `[[disturbance.pulse]]`). The integrator's derivative passes it to the ABA as an external
//! wrench instead of forming `Jᵀ f` (same equation, different rounding). For the 2-link arm
//! (links along +x, joint axes −y, gravity −z), the paper's planar
//! `f = [f_x, f_y]` with `y` vertical is world `[f_x, 0, f_z]`, and these rows
//! are exactly eq. (64).
//!
//! The plant also computes the term the controller must learn, eq. (47):
//! `F(Z) = −(Jᵀf + C(x1, x2) x2 + G(x1) + M(x1) α̇)` (plus `−τ_f` when friction
//! is on, `+τ_p` inside a pulse) — used for the approximation samples (the paper's Fig. 6) and
//! `M(q)` for `V2(0)` and the bounds report; the controller never sees them.
//!
//! It is a [`Dynamics`] (sim's RK4 integrates it through
//! [`Integrated`](crate::plant::Integrated); `Simulation::new` builds
//! `Integrated<RigidBodyPlant>`) and a [`PlantModel`] (the model the
//! analysis observer evaluates).

use std::sync::Arc;

use nalgebra::Vector6;
use robot_model::{Data, LinkId, Model};

use crate::disturbance::{Force, Friction};
use crate::plant::{Dynamics, PlantModel};

/// The URDF rigid-body plant with its disturbance force and friction,
/// preallocated (no allocation per step).
#[derive(Debug)]
pub struct RigidBodyPlant {
    model: Arc<Model>,
    data: Data,
    n: usize,
    link: Option<LinkId>,
    force: Force,
    friction: Option<Friction>,
    tau_eff: Vec<f64>,
    scratch: Vec<f64>,
    /// `τ + τ_p(t)` (N·m) when the force has pulses.
    tau_pulsed: Vec<f64>,
    /// `(t, f(t))` of the last force evaluation: RK4's two middle stages
    /// share `t + h/2`, so the second reuses the first's sines. Cleared by
    /// [`force_mut`](Self::force_mut) (the held noise may change).
    last_force: Option<(f64, [f64; 3])>,
}

impl RigidBodyPlant {
    /// A plant on `model` with force `force` applied at `link` (None: no
    /// external force) and optional friction.
    pub fn new(
        model: Arc<Model>,
        link: Option<LinkId>,
        force: Force,
        friction: Option<Friction>,
    ) -> Self {
        let n = model.nv();
        let data = Data::new(&model);
        Self {
            model,
            data,
            n,
            link,
            force,
            friction,
            tau_eff: vec![0.0; n],
            scratch: vec![0.0; n],
            tau_pulsed: vec![0.0; n],
            last_force: None,
        }
    }

    /// Number of joints `n`; the state `[q; q̇]` has length `2n`.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The disturbance force (mutable: the run draws its noise each sample).
    pub fn force_mut(&mut self) -> &mut Force {
        self.last_force = None;
        &mut self.force
    }

    /// The disturbance force.
    pub fn force(&self) -> &Force {
        &self.force
    }

    /// The link the disturbance force acts on (`None`: no external force).
    pub fn link(&self) -> Option<LinkId> {
        self.link
    }

    /// The friction-like torque, if on.
    pub fn friction(&self) -> Option<&Friction> {
        self.friction.as_ref()
    }

    /// The pieces [`new`](Self::new) took: the model, the disturbance link, the force (with
    /// its generator and held noise as they are now) and the friction; e.g. for
    /// [`LaneRigidBodyPlant::from_plants`](crate::batch::LaneRigidBodyPlant::from_plants).
    pub fn into_parts(self) -> (Arc<Model>, Option<LinkId>, Force, Option<Friction>) {
        (self.model, self.link, self.force, self.friction)
    }

    /// `out = Jᵀ(q) f` (N·m), `J` the world-aligned linear rows at the
    /// disturbance link; zeros without a link.
    pub fn jt_f(&mut self, q: &[f64], f: [f64; 3], out: &mut [f64]) {
        match self.link {
            None => out.fill(0.0),
            Some(link) => {
                let j = robot_model::frame_jacobian(&self.model, &mut self.data, q, link);
                for (c, o) in out.iter_mut().enumerate() {
                    *o = j[(0, c)] * f[0] + j[(1, c)] * f[1] + j[(2, c)] * f[2];
                }
            }
        }
    }

    /// `ẏ` for state `y = [q; q̇]` (length 2n) under held torque `tau` at time
    /// `t` (s): `q̇`, and `q̈` from forward dynamics with
    /// `τ + τ_p(t) − Jᵀ f(t) − τ_f(q̇)` (the pulses added to `τ` first, in
    /// their order). The disturbance enters the ABA as the external
    /// wrench `[−f; 0]` at the link origin (robot-model's
    /// `forward_dynamics_with_forces`), one ABA per call with no Jacobian pass.
    /// Allocation-free.
    #[track_caller]
    pub fn derivative(&mut self, t: f64, y: &[f64], tau: &[f64], dy: &mut [f64]) {
        let n = self.n;
        assert!(
            y.len() == 2 * n && dy.len() == 2 * n && tau.len() == n,
            "plant state sizes"
        );
        let (q, v) = y.split_at(n);
        let (dq, dv) = dy.split_at_mut(n);
        // the torque pulses active at t (none: τ as given, not a copy)
        let tau = if self.force.pulses().is_empty() {
            tau
        } else {
            self.tau_pulsed.copy_from_slice(tau);
            self.force.add_pulses(t, &mut self.tau_pulsed);
            &self.tau_pulsed[..]
        };
        match &self.friction {
            Some(fr) => {
                fr.torque(v, &mut self.scratch);
                // one loop (not two copies): the effective torque and q̇
                for i in 0..n {
                    self.tau_eff[i] = tau[i] - self.scratch[i];
                    dq[i] = v[i];
                }
            }
            None => {
                self.tau_eff.copy_from_slice(tau);
                dq.copy_from_slice(v);
            }
        }
        let qdd = match self.link {
            None => robot_model::forward_dynamics(&self.model, &mut self.data, q, v, &self.tau_eff),
            Some(link) => {
                // −Jᵀ f is the wrench w = [−f; 0] on the robot at the link origin
                let f = match self.last_force {
                    Some((tl, f)) if tl == t => f,
                    _ => {
                        let f = self.force.at(t);
                        self.last_force = Some((t, f));
                        f
                    }
                };
                let w = Vector6::new(-f[0], -f[1], -f[2], 0.0, 0.0, 0.0);
                robot_model::forward_dynamics_with_forces(
                    &self.model,
                    &mut self.data,
                    q,
                    v,
                    &self.tau_eff,
                    &[(link, w)],
                )
            }
        };
        dv.copy_from_slice(qdd.as_slice());
    }

    /// The unknown term of eq. (47) at time `t`:
    /// `F = −(Jᵀ f(t) + C(q, q̇) q̇ + G(q) + M(q) α̇ + τ_f(q̇) − τ_p(t))` (N·m,
    /// length n).
    /// Allocation-free.
    #[track_caller]
    pub fn unknown_term(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        alpha_dot: &[f64],
        out: &mut [f64],
    ) {
        let n = self.n;
        assert!(
            q.len() == n && v.len() == n && alpha_dot.len() == n && out.len() == n,
            "sizes"
        );
        let f = self.force.at(t);
        self.jt_f(q, f, out);
        let h = robot_model::nonlinear_effects(&self.model, &mut self.data, q, v);
        for i in 0..n {
            out[i] += h[i];
        }
        let m = robot_model::crba(&self.model, &mut self.data, q);
        for i in 0..n {
            let mut s = 0.0;
            for j in 0..n {
                s += m[(i, j)] * alpha_dot[j];
            }
            out[i] += s;
        }
        if let Some(fr) = &self.friction {
            fr.torque(v, &mut self.scratch);
            for (o, s) in out.iter_mut().zip(&self.scratch) {
                *o += s;
            }
        }
        if !self.force.pulses().is_empty() {
            self.scratch.fill(0.0);
            self.force.add_pulses(t, &mut self.scratch);
            for (o, s) in out.iter_mut().zip(&self.scratch) {
                *o -= s;
            }
        }
        for o in out.iter_mut() {
            *o = -*o;
        }
    }

    /// `M(q)` (kg·m²), for post-run bounds; returns a reference into the
    /// preallocated data.
    pub fn mass_matrix(&mut self, q: &[f64]) -> &nalgebra::DMatrix<f64> {
        robot_model::crba(&self.model, &mut self.data, q)
    }
}

impl Dynamics for RigidBodyPlant {
    fn dof(&self) -> usize {
        self.n
    }

    /// Draws the disturbance noise `d(t_k)`, held until the next sample.
    fn sample(&mut self, _t: f64) {
        self.force_mut().sample_noise();
    }

    fn derivative(&mut self, t: f64, y: &[f64], tau: &[f64], dy: &mut [f64]) {
        RigidBodyPlant::derivative(self, t, y, tau, dy);
    }

    fn model(&mut self) -> Option<&mut dyn PlantModel> {
        Some(self)
    }
}

impl PlantModel for RigidBodyPlant {
    fn mass_matrix(&mut self, q: &[f64]) -> &nalgebra::DMatrix<f64> {
        RigidBodyPlant::mass_matrix(self, q)
    }

    fn unknown_term(&mut self, t: f64, x1: &[f64], x2: &[f64], alpha_dot: &[f64], out: &mut [f64]) {
        RigidBodyPlant::unknown_term(self, t, x1, x2, alpha_dot, out);
    }

    /// robot-model's `generalized_gravity` on the plant's model (payload
    /// included, no friction or disturbance).
    fn gravity(&mut self, q: &[f64], out: &mut [f64]) -> bool {
        let g = robot_model::generalized_gravity(&self.model, &mut self.data, q);
        out.copy_from_slice(g.as_slice());
        true
    }
}
