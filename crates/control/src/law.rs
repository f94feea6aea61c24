//! What the three controllers share, written once: the network half of a step,
//! the adaptive state and the diagnostics ([`Core`]), and the one
//! [`Controller`] implementation over the part that differs between the laws
//! ([`Law`]: barrier check, `α` and `α̇`, `τ2`, `V1`).

use crate::controller::{Controller, Diagnostics, InputLayout, Reference};
use crate::error::{ConfigError, StepError};
use crate::network_part::{AdaptScheme, D_PER_JOINT, InputSignals, NetworkPart, NnState};
use crate::validation::{assert_step_lengths, check_step_finite, check_tau};
use crate::virtual_control::virtual_control_plain;
use nn::RbfNetwork;

/// The law-independent state of a controller: input layout, optional network
/// (structure, weights, law (50), scratch) and the diagnostics of the last step.
#[derive(Debug, Clone)]
pub(crate) struct Core<N> {
    layout: InputLayout,
    pub(crate) nn: Option<NnState<N>>,
    pub(crate) diag: Diagnostics,
}

impl<N: RbfNetwork> Core<N> {
    /// Checks the network part against `n` joints (as [`NnState::new`]) and
    /// preallocates the diagnostics.
    pub(crate) fn new(
        n: usize,
        network: Option<NetworkPart<N>>,
        layout: InputLayout,
    ) -> Result<Self, ConfigError> {
        let nn = network.map(|p| NnState::new(p, n)).transpose()?;
        let nn_dim = if nn.is_some() { D_PER_JOINT * n } else { 0 };
        Ok(Self {
            layout,
            nn,
            diag: Diagnostics::zeros(n, nn_dim),
        })
    }

    /// Number of joints n.
    pub(crate) fn dof(&self) -> usize {
        self.diag.e.len()
    }

    pub(crate) fn layout(&self) -> InputLayout {
        self.layout
    }

    /// Sets the discrete scheme of [`Controller::adapt`] (no-op without a network).
    pub(crate) fn set_adapt_scheme(&mut self, scheme: AdaptScheme) {
        if let Some(nn) = &mut self.nn {
            nn.scheme = scheme;
        }
    }

    /// Sets the per-dimension input scale (length `4n`) of the network, or
    /// only checks its length without one (the `with_input_scale` of every
    /// controller).
    pub(crate) fn set_input_scale(&mut self, n: usize, scale: &[f64]) -> Result<(), ConfigError> {
        match &mut self.nn {
            Some(nn) => nn.set_scale(scale),
            None => crate::validation::check_len(
                "input scale (4n)",
                crate::network_part::D_PER_JOINT * n,
                scale.len(),
            ),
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
            let sig = InputSignals {
                layout: self.layout,
                x1,
                x2,
                e: &d.e,
                z: &d.z,
                alpha: &d.alpha,
                alpha_dot: &d.alpha_dot,
            };
            nn.eval(sig, &mut d.nn_input, &mut d.tau1, &mut d.weight_norms);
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
/// is a [`Controller`] through the one implementation below.
pub(crate) trait Law {
    /// The network type.
    type Net: RbfNetwork;
    /// [`Controller::name`] with a network.
    const NAME: &'static str;
    /// [`Controller::name`] without a network.
    const NAME_NO_NN: &'static str;

    /// The shared state.
    fn core(&self) -> &Core<Self::Net>;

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
}

/// [`Law::checked_first_step`]'s default: the per-joint checks (first
/// non-finite input, then the barrier), then the first step.
pub(crate) fn checks_then_first_step<L: Law + ?Sized>(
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
            nn.adapt(dt, &core.diag.z);
        }
    }

    fn adaptive_len(&self) -> usize {
        self.adaptive_state().len()
    }

    fn adaptive_state(&self) -> &[f64] {
        self.core()
            .nn
            .as_ref()
            .map_or(&[], |s| s.part.weights.as_slice())
    }

    fn adaptive_state_mut(&mut self) -> &mut [f64] {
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
            None => {
                assert!(
                    w.is_empty() && out.is_empty(),
                    "no network: adaptive length is 0"
                )
            }
        }
    }

    fn diagnostics(&self) -> &Diagnostics {
        &self.core().diag
    }
}

/// [`Law::first_step`] of the two baselines, with the plain virtual control
/// `α_i = ẋ_di − k_1i e_i`, `α̇_i = ẍ_di − k_1i ė_i`: per joint
/// `(v_i, c_i) = joint(i, e_i)`, `V1 = Σ v_i` and `τ2_i = −c_i − k_2i z_i`
/// (`c_i` the coupling term that cancels the cross term of `V̇1`).
#[inline]
pub(crate) fn plain_first_step(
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
