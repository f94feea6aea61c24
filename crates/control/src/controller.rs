//! The interface every controller of this crate implements ([`Controller`]),
//! its inputs ([`Reference`]) and its per-step record ([`Diagnostics`]).

use crate::error::StepError;
use alloc::{vec, vec::Vec};

/// Desired trajectory at one instant, per joint (length n each): `x_d` (rad),
/// `ẋ_d` (rad/s), `ẍ_d` (rad/s²).
#[derive(Debug, Clone, Copy)]
pub struct Reference<'a> {
    /// `x_d`, rad.
    pub xd: &'a [f64],
    /// `ẋ_d`, rad/s.
    pub xd_dot: &'a [f64],
    /// `ẍ_d`, rad/s² (needed by `α̇`).
    pub xd_ddot: &'a [f64],
}

/// Which four quantities of joint `i` form the network input `ξ_i`;
/// `Z = [ξ_1, …, ξ_n]` (joint-major, length `4n`).
///
/// Names (scenario TOML, Python, [`core::str::FromStr`]): `"state"`, `"error"`;
/// the older paper-numbered spellings `"state_fig2"`, `"error_eq24"` are accepted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
pub enum InputLayout {
    /// The state: `ξ_i = [x_1i, x_2i, α_i, α̇_i]` — the paper's Fig. 2 and
    /// §3.2.3. The default (scenario TOML `"state"`).
    #[default]
    #[cfg_attr(feature = "serde", serde(alias = "state_fig2"))]
    State,
    /// The errors: `ξ_i = [e_i, z_i, α_i, α̇_i]` — as written in the paper's
    /// eqs (24)–(26) (scenario TOML `"error"`).
    #[cfg_attr(feature = "serde", serde(alias = "error_eq24"))]
    Error,
}

/// Quantities of the last successful [`Controller::compute`], per joint (length n)
/// unless stated.
///
/// The common fields are those of every backstepping-type law (errors,
/// virtual control, the two torque terms, `V1`); a law that is not of that
/// form fills what applies (e.g. the model-based laws: `z = ė`, `α = ẋ_d`,
/// `τ2 = τ`) and reports its own named quantities in
/// [`extra`](Self::extra) / [`extra_names`](Self::extra_names).
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostics {
    /// `e = x1 − x_d`, rad.
    pub e: Vec<f64>,
    /// `z = x2 − α`, rad/s.
    pub z: Vec<f64>,
    /// Virtual control `α`, rad/s.
    pub alpha: Vec<f64>,
    /// `α̇`, rad/s².
    pub alpha_dot: Vec<f64>,
    /// Network term `τ1 = −Ŵᵀ S(Z)`, N·m (zeros without a network).
    pub tau1: Vec<f64>,
    /// Robust/feedback term `τ2`, N·m.
    pub tau2: Vec<f64>,
    /// First-step Lyapunov function: the iBLF `V1` (7) for the iBLF
    /// controller, `½ Σ log(k_b²/(k_b² − e²))` for the log-BLF,
    /// `½ Σ e²` for plain backstepping.
    pub v1: f64,
    /// `‖Ŵ_γ‖` per output γ (at the time of compute), length n; zeros without a network.
    pub weight_norms: Vec<f64>,
    /// The network input `Z` (after any input scaling), length `4n`; empty without a network.
    pub nn_input: Vec<f64>,
    /// Names of the law's own per-joint quantities in
    /// [`extra`](Self::extra) (e.g. an integral term `"w_hat"`); empty for
    /// the built-in laws.
    pub extra_names: &'static [&'static str],
    /// The law's own quantities of the last step, name-major: quantity `k`
    /// of [`extra_names`](Self::extra_names) for joint `i` at `k·n + i`
    /// (length `names·n`), in the units the law documents.
    pub extra: Vec<f64>,
}

impl Diagnostics {
    /// All-zero diagnostics for `n` joints and a network input of length `nn_dim`.
    pub fn zeros(n: usize, nn_dim: usize) -> Self {
        Self::with_extra(n, nn_dim, &[])
    }

    /// As [`Diagnostics::zeros`], with a law's own per-joint quantities
    /// `extra_names` (values 0).
    pub fn with_extra(n: usize, nn_dim: usize, extra_names: &'static [&'static str]) -> Self {
        Self {
            extra_names,
            extra: vec![0.0; extra_names.len() * n],
            e: vec![0.0; n],
            z: vec![0.0; n],
            alpha: vec![0.0; n],
            alpha_dot: vec![0.0; n],
            tau1: vec![0.0; n],
            tau2: vec![0.0; n],
            v1: 0.0,
            weight_norms: vec![0.0; n],
            nn_input: vec![0.0; nn_dim],
        }
    }

    /// The law's own per-joint quantity `name` of the last step (length
    /// n), if the law reports it.
    pub fn extra(&self, name: &str) -> Option<&[f64]> {
        let k = self.extra_names.iter().position(|n| *n == name)?;
        let n = self.e.len();
        self.extra.get(k * n..(k + 1) * n)
    }

    /// Mutable [`extra`](Self::extra) `name` (a law's first step writes it).
    pub fn extra_mut(&mut self, name: &str) -> Option<&mut [f64]> {
        let k = self.extra_names.iter().position(|n| *n == name)?;
        let n = self.e.len();
        self.extra.get_mut(k * n..(k + 1) * n)
    }
}

/// A joint-space torque controller sampled at discrete instants, with optional
/// adaptive weights.
///
/// Implemented by [`IblfController`](crate::IblfController),
/// [`LogBlfController`](crate::LogBlfController) and
/// [`BacksteppingController`](crate::BacksteppingController), all through one
/// generic implementation over the part of the law that differs.
///
/// `compute`, `adapt` and `adaptive_derivative` allocate nothing (proven by
/// `tests/alloc.rs`). Slice lengths that differ from [`dof`](Self::dof) (or
/// [`adaptive_len`](Self::adaptive_len)) are programmer errors and panic.
pub trait Controller {
    /// Number of joints n.
    fn dof(&self) -> usize;

    /// Short identifier, e.g. `"iblf"`, `"iblf-no-nn"`, `"log-blf"`, `"backstepping"`.
    fn name(&self) -> &'static str;

    /// Torque `τ` (N·m, length n) at one sample from position `x1` (rad),
    /// velocity `x2` (rad/s) and the reference. Stores `S(Z)` and `z` for
    /// [`adapt`](Self::adapt) / [`adaptive_derivative`](Self::adaptive_derivative)
    /// and updates [`diagnostics`](Self::diagnostics). Allocates nothing.
    ///
    /// # Errors
    /// [`StepError::NonFinite`] for NaN/∞ inputs or a non-finite result,
    /// [`StepError::BarrierReached`] at or past a barrier,
    /// [`StepError::ReferenceOutsideBarrier`] if `|x_d| ≥ k_a`. On an input
    /// error nothing is modified; on a non-finite result `τ` is left
    /// unspecified and the held `S`, `z` are zeroed (so adaptation only decays).
    fn compute(
        &mut self,
        x1: &[f64],
        x2: &[f64],
        r: &Reference<'_>,
        tau: &mut [f64],
    ) -> Result<(), StepError>;

    /// Discrete update of the weights over `dt ≥ 0` seconds with `S` and `z` of the
    /// last compute held (zero-order hold), by the selected
    /// [`AdaptScheme`](crate::AdaptScheme). No-op without a network. Panics if
    /// `dt` is negative or not finite (a programmer error).
    fn adapt(&mut self, dt: f64);

    /// Number of adaptive weights (`nodes × n`; 0 without a network).
    fn adaptive_len(&self) -> usize;

    /// Column-major `Ŵ` (column γ = `Ŵ_γ`), length [`adaptive_len`](Self::adaptive_len).
    fn adaptive_state(&self) -> &[f64];

    /// Mutable column-major `Ŵ` (e.g. for a simulator that integrates the weights).
    fn adaptive_state_mut(&mut self) -> &mut [f64];

    /// Eq. (50) at weights `w` with the last compute's `S` and `z` held:
    /// `out = Q_γ[S z_γ − θ_γ w_γ]` per column. Both slices have length
    /// [`adaptive_len`](Self::adaptive_len).
    fn adaptive_derivative(&self, w: &[f64], out: &mut [f64]);

    /// Quantities of the last successful compute.
    fn diagnostics(&self) -> &Diagnostics;

    /// The torque (N·m, length n) the actuator actually delivered for the
    /// last [`compute`](Self::compute), after saturation, rate limit and lag:
    /// a simulator with an actuator model calls it once per sample, after
    /// `compute` and before [`adapt`](Self::adapt). A law that compensates
    /// saturation (an anti-windup auxiliary system) reads the excess
    /// `applied − commanded` here. Default: ignored, so laws that do not
    /// model saturation are unchanged. Allocates nothing.
    fn observe_applied(&mut self, applied: &[f64]) {
        let _ = applied;
    }

    /// The time `t` (s, from the run's start) of the next
    /// [`compute`](Self::compute): a simulator calls it before every
    /// compute. Laws with time-varying bounds
    /// ([`BarrierController`](crate::barrier::BarrierController)) evaluate
    /// their bounds at it; the others ignore it (the default).
    /// Allocates nothing.
    fn set_time(&mut self, t: f64) {
        let _ = t;
    }
}
