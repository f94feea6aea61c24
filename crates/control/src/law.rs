//! What every backstepping-type law shares, written once and public so that a
//! crate outside control can add a law: the network half of a step, the
//! adaptive state and the diagnostics ([`Core`]); the part that differs
//! between the laws ([`Law`]: barrier check, `α` and `α̇`, `τ2`, `V1`); the
//! one [`Controller`] implementation over every [`Law`]; and the builder
//! methods every law gets from the trait ([`Law::with_adapt_scheme`],
//! [`Law::with_input_scale`], …).
//!
//! # Adding a law
//! A law is a type that holds a [`Core`] and implements [`Law`]:
//! [`first_step`](Law::first_step) writes `e`, `z`, `α`, `α̇`, `τ2` and `V1`
//! into [`Core::diagnostics_mut`] (and any law-specific quantities into
//! [`Diagnostics::extra`]); the network term `τ1 = −Ŵᵀ S(Z)` (eq. 48) with
//! the adaptive law (50), the input checks, the non-finite-torque handling and
//! the [`Controller`] methods come from here. The law's own adaptive state
//! (if any, beyond the network weights) is updated in
//! [`Law::adapt_law`]. To build it from a [`crate::spec::ControllerSpec`] and
//! by name from a scenario, implement [`crate::spec::MakeLaw`] and register a
//! factory in a [`crate::registry::LawRegistry`].

use crate::controller::{Controller, Diagnostics, InputLayout, Reference};
use crate::error::{ConfigError, StepError};
use crate::network_part::{AdaptScheme, D_PER_JOINT, InputSignals, NetworkPart, NnState};
use crate::validation::{assert_step_lengths, check_step_finite, check_tau};
use crate::virtual_control::virtual_control_plain;
use nn::RbfNetwork;

/// The law-independent state of a controller: input layout, optional network
/// (structure, weights, law (50), scratch) and the diagnostics of the last step.
///
/// Built once by [`Core::new`] (allocates every buffer); nothing in a step
/// allocates.
#[derive(Debug, Clone)]
pub struct Core<N> {
    layout: InputLayout,
    /// The discrete scheme of [`Controller::adapt`], for the network and a
    /// law's own adaptive state alike (the only copy: the network's update
    /// reads it from here).
    scheme: AdaptScheme,
    pub(crate) nn: Option<NnState<N>>,
    pub(crate) diag: Diagnostics,
}

impl<N: RbfNetwork> Core<N> {
    /// The core of a law on `n` joints: checks the network part against `n`
    /// (input dimension `4n`, weights `num_nodes × n`, one `Q_γ > 0` and
    /// `θ_γ ∈ (0, √2)` (58) per joint, finite initial weights) and
    /// preallocates the diagnostics. `network = None` switches `τ1` off.
    ///
    /// # Errors
    /// [`ConfigError`] naming the quantity and the joint (output γ).
    pub fn new(
        n: usize,
        network: Option<NetworkPart<N>>,
        layout: InputLayout,
    ) -> Result<Self, ConfigError> {
        Self::with_extra(n, network, layout, &[])
    }

    /// As [`Core::new`], with the names of the law's own diagnostics
    /// ([`Diagnostics::extra_names`]; their values start at 0).
    ///
    /// # Errors
    /// As [`Core::new`].
    pub fn with_extra(
        n: usize,
        network: Option<NetworkPart<N>>,
        layout: InputLayout,
        extra: &'static [&'static str],
    ) -> Result<Self, ConfigError> {
        let nn = network.map(|p| NnState::new(p, n)).transpose()?;
        let nn_dim = if nn.is_some() { D_PER_JOINT * n } else { 0 };
        Ok(Self {
            layout,
            scheme: AdaptScheme::default(),
            nn,
            diag: Diagnostics::with_extra(n, nn_dim, extra),
        })
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.diag.e.len()
    }

    /// The network input layout.
    pub fn layout(&self) -> InputLayout {
        self.layout
    }

    /// True when the law carries a network (`τ1 ≠ 0` in general).
    pub fn has_network(&self) -> bool {
        self.nn.is_some()
    }

    /// The diagnostics of the last step.
    pub fn diagnostics(&self) -> &Diagnostics {
        &self.diag
    }

    /// The diagnostics a law's [`Law::first_step`] writes (`e`, `z`, `α`,
    /// `α̇`, `τ2`, `V1`, its [`extra`](Diagnostics::extra) values); the other
    /// fields are the network half's.
    pub fn diagnostics_mut(&mut self) -> &mut Diagnostics {
        &mut self.diag
    }

    /// The network part (structure, current weights, law (50)), if any.
    pub fn network_part(&self) -> Option<&NetworkPart<N>> {
        self.nn.as_ref().map(|s| &s.part)
    }

    /// The held regressor `S(Z)` of the last compute (empty without a network).
    pub fn regressor(&self) -> &[f64] {
        self.nn.as_ref().map_or(&[], |s| &s.s)
    }

    /// Runs the network half of every later step on the no_std build's
    /// arithmetic: the portable kernels (one `f64` per operation,
    /// [`pulp::Arch::Scalar`]) for the input, `τ1 = −ŴᵀS`, `‖Ŵ_γ‖` and the
    /// fused ZOH update, instead of the AVX2 ones detected at construction
    /// (the same arithmetic in the same order: the same bits), and `libm`'s
    /// `exp`, `expm1` for the ZOH factors of (50) instead of std's (which
    /// round some arguments differently; see
    /// [`IblfController::use_portable_path`](crate::IblfController::use_portable_path)).
    /// nn's regressor keeps its own functions and dispatch (the two-level
    /// DCRBF's `exp` is lanes', the same bits everywhere). Allocation-free.
    pub fn use_portable_path(&mut self) {
        if let Some(nn) = &mut self.nn {
            nn.use_portable_path();
        }
    }

    /// The discrete scheme of [`Controller::adapt`], with or without a
    /// network (default [`AdaptScheme::ExactZoh`]).
    pub fn adapt_scheme(&self) -> AdaptScheme {
        self.scheme
    }

    /// Sets the discrete scheme of [`Controller::adapt`] (for the network
    /// and for a law's own state that reads [`Core::adapt_scheme`]).
    pub fn set_adapt_scheme(&mut self, scheme: AdaptScheme) {
        self.scheme = scheme;
    }

    /// Sets the per-dimension input scale (length `4n`, every entry finite
    /// and non-zero) of the network, or only checks its length without one.
    ///
    /// # Errors
    /// [`ConfigError::Length`], [`ConfigError::NonFinite`] or
    /// [`ConfigError::NotPositive`] (zero entry).
    pub fn set_input_scale(&mut self, scale: &[f64]) -> Result<(), ConfigError> {
        let n = self.dof();
        match &mut self.nn {
            Some(nn) => nn.set_scale(scale),
            None => crate::validation::check_len("input scale (4n)", D_PER_JOINT * n, scale.len()),
        }
    }

    /// The network half of a step, after [`Law::first_step`]: `τ = τ2`, then
    /// input `Z`, `τ1`, weight norms and `τ += τ1` with a network; a non-finite
    /// `τ` zeroes the held `S` and `z` (so adaptation only decays).
    fn network_step(&mut self, x1: &[f64], x2: &[f64], tau: &mut [f64]) -> Result<(), StepError> {
        let d = &mut self.diag;
        // τ = τ2 (+ τ1), element by element (a `copy_from_slice` of n values
        // is a `memcpy` call), and whether every τ_i is finite in the same pass
        let mut finite = true;
        if let Some(nn) = &mut self.nn {
            // finite inputs whose first step overflowed (|x2| near 1e308
            // makes α̇ infinite): refused before they reach the network's
            // input Z, which must be finite (nn's regressor asserts it);
            // as for a non-finite τ below, nothing is left for `adapt`
            // (e, z, α, α̇ form the network input, eq. (38))
            let sig = [
                ("e", &d.e[..]),
                ("z", &d.z[..]),
                ("alpha", &d.alpha[..]),
                ("alpha_dot", &d.alpha_dot[..]),
            ];
            if let Err(err) = crate::validation::check_signals_finite(sig) {
                nn.clear_held();
                d.z.iter_mut().for_each(|v| *v = 0.0);
                return Err(err);
            }
            let sig = InputSignals {
                layout: self.layout,
                x1,
                x2,
                e: &d.e,
                z: &d.z,
                alpha: &d.alpha,
                alpha_dot: &d.alpha_dot,
            };
            nn.eval(
                self.scheme,
                sig,
                &mut d.nn_input,
                &mut d.tau1,
                &mut d.weight_norms,
            );
            for ((t, t2), t1) in tau.iter_mut().zip(&d.tau2).zip(&d.tau1) {
                *t = t2 + t1;
                finite &= t.is_finite();
            }
        } else {
            for (t, t2) in tau.iter_mut().zip(&d.tau2) {
                *t = *t2;
                finite &= t.is_finite();
            }
        }
        if let Err(err) = if finite { Ok(()) } else { check_tau(tau) } {
            if let Some(nn) = &mut self.nn {
                nn.clear_held();
            }
            d.z.iter_mut().for_each(|v| *v = 0.0);
            return Err(err);
        }
        Ok(())
    }
}

/// The part of a controller that differs between the laws. Every implementor
/// is a [`Controller`] through the one implementation below, and gets the
/// builder methods (`with_adapt_scheme`, `with_input_scale`, …) from here.
///
/// Contract: [`first_step`](Self::first_step) and
/// [`adapt_law`](Self::adapt_law) allocate nothing; inputs reach
/// `first_step` finite, of length n and inside the barrier
/// ([`check_barrier`](Self::check_barrier) passed).
pub trait Law {
    /// The network type ([`NoNetwork`](crate::NoNetwork) for none).
    type Net: RbfNetwork;
    /// [`Controller::name`] with a network.
    const NAME: &'static str;
    /// [`Controller::name`] without a network.
    const NAME_NO_NN: &'static str;

    /// The shared state.
    fn core(&self) -> &Core<Self::Net>;

    /// The shared state, mutable.
    fn core_mut(&mut self) -> &mut Core<Self::Net>;

    /// [`StepError::BarrierReached`] / [`StepError::ReferenceOutsideBarrier`]
    /// for the first joint at or past the barrier; inputs are finite and of
    /// length n. Nothing is modified. No barrier by default.
    fn check_barrier(&self, _x1: &[f64], _r: &Reference<'_>) -> Result<(), StepError> {
        Ok(())
    }

    /// The first backstepping step and the feedback term: writes `e`, `z`, `α`,
    /// `α̇`, `τ2` and `V1` into `core().diag` (inside the barrier).
    fn first_step(&mut self, x1: &[f64], x2: &[f64], r: &Reference<'_>);

    /// The input checks, then [`first_step`](Self::first_step): the first
    /// non-finite input ([`StepError::NonFinite`]), then
    /// [`check_barrier`](Self::check_barrier), with nothing modified on an
    /// error. Lengths are checked by the caller. A law may override it to
    /// fuse the checks into its first step (same errors, same order).
    fn checked_first_step(
        &mut self,
        x1: &[f64],
        x2: &[f64],
        r: &Reference<'_>,
    ) -> Result<(), StepError> {
        checks_then_first_step(self, x1, x2, r)
    }

    /// Advances the law's own adaptive state ([`law_state`](Self::law_state))
    /// over one controller period `dt ≥ 0` s with the last step's signals
    /// held (zero-order hold); called by [`Controller::adapt`] after the
    /// network's update. Allocates nothing. Default: no own state.
    fn adapt_law(&mut self, _dt: f64) {}

    /// [`Controller::observe_applied`]: the torque (N·m, length n) the
    /// actuator delivered for the last step. Default: ignored.
    fn observe_applied(&mut self, applied: &[f64]) {
        let _ = applied;
    }

    /// [`Controller::set_time`]: the time (s) of the next compute.
    /// Default: ignored.
    fn set_time(&mut self, t: f64) {
        let _ = t;
    }

    /// The law's own adaptive state, for a law without a network (e.g. an
    /// integral term): [`Controller::adaptive_state`] is the network's
    /// weights when [`Core::has_network`], else this. A law with its own
    /// state must refuse a network at construction. Default: empty.
    fn law_state(&self) -> &[f64] {
        &[]
    }

    /// Mutable [`law_state`](Self::law_state) (a simulator integrating it).
    fn law_state_mut(&mut self) -> &mut [f64] {
        &mut []
    }

    /// The time derivative of [`law_state`](Self::law_state) at state `w`
    /// with the last step's signals held, into `out` (both of its length);
    /// [`Controller::adaptive_derivative`] without a network. Default: none
    /// (both slices empty).
    fn law_derivative(&self, w: &[f64], out: &mut [f64]) {
        assert!(
            w.is_empty() && out.is_empty(),
            "no network and no law state: adaptive length is 0"
        );
    }

    /// Selects the discrete scheme of [`Controller::adapt`] (default
    /// [`AdaptScheme::ExactZoh`]) for the network and the law's own state
    /// ([`Core::set_adapt_scheme`]).
    fn with_adapt_scheme(mut self, scheme: AdaptScheme) -> Self
    where
        Self: Sized,
    {
        self.core_mut().set_adapt_scheme(scheme);
        self
    }

    /// Per-dimension input scaling: the network sees `Z_j = c_j ξ_j`
    /// (`scale` of length 4n, joint-major like `Z`, every `c_j` finite and
    /// non-zero). Default: identity (all ones). Without a network only the
    /// length is checked.
    ///
    /// # Errors
    /// [`ConfigError::Length`], [`ConfigError::NonFinite`] or
    /// [`ConfigError::NotPositive`] (zero entry).
    fn with_input_scale(mut self, scale: &[f64]) -> Result<Self, ConfigError>
    where
        Self: Sized,
    {
        self.core_mut().set_input_scale(scale)?;
        Ok(self)
    }

    /// The network part (structure, current weights, law), if any.
    fn network_part(&self) -> Option<&NetworkPart<Self::Net>> {
        self.core().network_part()
    }

    /// The held regressor `S(Z)` of the last compute (empty without a network).
    fn regressor(&self) -> &[f64] {
        self.core().regressor()
    }
}

/// [`Law::checked_first_step`]'s default: the per-joint checks (first
/// non-finite input, then the barrier), then the first step. Public so that
/// a law overriding `checked_first_step` can fall back to it.
///
/// # Errors
/// [`StepError::NonFinite`] for the first non-finite input, then
/// [`Law::check_barrier`]'s error; nothing is modified on an error.
pub fn checks_then_first_step<L: Law + ?Sized>(
    law: &mut L,
    x1: &[f64],
    x2: &[f64],
    r: &Reference<'_>,
) -> Result<(), StepError> {
    check_step_finite(x1, x2, r)?;
    law.check_barrier(x1, r)?;
    law.first_step(x1, x2, r);
    Ok(())
}

impl<C: Law> Controller for C {
    fn dof(&self) -> usize {
        self.core().dof()
    }

    fn name(&self) -> &'static str {
        if self.core().nn.is_some() {
            C::NAME
        } else {
            C::NAME_NO_NN
        }
    }

    fn compute(
        &mut self,
        x1: &[f64],
        x2: &[f64],
        r: &Reference<'_>,
        tau: &mut [f64],
    ) -> Result<(), StepError> {
        assert_step_lengths(self.dof(), x1, x2, r, tau);
        self.checked_first_step(x1, x2, r)?;
        self.core_mut().network_step(x1, x2, tau)
    }

    fn adapt(&mut self, dt: f64) {
        let core = self.core_mut();
        if let Some(nn) = &mut core.nn {
            nn.adapt(core.scheme, dt, &core.diag.z);
        }
        self.adapt_law(dt);
    }

    fn adaptive_len(&self) -> usize {
        self.adaptive_state().len()
    }

    fn adaptive_state(&self) -> &[f64] {
        match &self.core().nn {
            Some(s) => s.part.weights.as_slice(),
            None => self.law_state(),
        }
    }

    fn adaptive_state_mut(&mut self) -> &mut [f64] {
        if self.core().nn.is_none() {
            return self.law_state_mut();
        }
        match &mut self.core_mut().nn {
            Some(s) => {
                // The caller may change Ŵ: the update `eval` prepared is stale.
                s.pending = false;
                s.part.weights.as_mut_slice()
            }
            None => &mut [],
        }
    }

    fn adaptive_derivative(&self, w: &[f64], out: &mut [f64]) {
        let core = self.core();
        match &core.nn {
            Some(s) => s.derivative(w, &core.diag.z, out),
            None => self.law_derivative(w, out),
        }
    }

    fn diagnostics(&self) -> &Diagnostics {
        &self.core().diag
    }

    fn observe_applied(&mut self, applied: &[f64]) {
        Law::observe_applied(self, applied);
    }

    fn set_time(&mut self, t: f64) {
        Law::set_time(self, t);
    }
}

/// [`Law::first_step`] of the two baselines, with the plain virtual control
/// `α_i = ẋ_di − k_1i e_i`, `α̇_i = ẍ_di − k_1i ė_i`: per joint
/// `(v_i, c_i) = joint(i, e_i)`, `V1 = Σ v_i` and `τ2_i = −c_i − k_2i z_i`
/// (`c_i` the coupling term that cancels the cross term of `V̇1`). All slices
/// have length n; writes `e`, `z`, `α`, `α̇`, `τ2` and `v1` of `d`.
#[inline]
pub fn plain_first_step(
    k1: &[f64],
    k2: &[f64],
    x1: &[f64],
    x2: &[f64],
    r: &Reference<'_>,
    d: &mut Diagnostics,
    joint: impl Fn(usize, f64) -> (f64, f64),
) {
    let mut v1 = 0.0;
    for i in 0..x1.len() {
        let e = x1[i] - r.xd[i];
        let vc = virtual_control_plain(x1[i], x2[i], r.xd[i], r.xd_dot[i], r.xd_ddot[i], k1[i]);
        let z = x2[i] - vc.alpha;
        let (v, c) = joint(i, e);
        v1 += v;
        d.e[i] = e;
        d.z[i] = z;
        d.alpha[i] = vc.alpha;
        d.alpha_dot[i] = vc.alpha_dot;
        d.tau2[i] = -c - k2[i] * z;
    }
    d.v1 = v1;
}
