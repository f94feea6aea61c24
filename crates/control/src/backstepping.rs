//! Baseline: backstepping without a barrier.
//!
//! Per joint: `α_i = ẋ_di − k_1i e_i`, `α̇_i = ẍ_di − k_1i ė_i`,
//! `τ_i = −e_i − k_2i z_i − Ŵ_iᵀ S(Z)` (network optional), from
//! `V = ½ eᵀe + ½ zᵀMz`. Nothing stops `|x_1i|` from crossing `k_ai`: that is
//! the point of the comparison; [`Diagnostics::v1`] holds `½ Σ e_i²`.

use crate::controller::{Controller, Diagnostics, InputLayout, Reference};
use crate::error::{ConfigError, StepError};
use crate::iblf_controller::{impl_adaptive_part, network_step};
use crate::network_part::{AdaptScheme, D_PER_JOINT, NetworkPart, NnState};
use crate::validation::{check_k1_k2, check_step_inputs, check_tau};
use crate::virtual_control::virtual_control_plain;
use nn::RbfNetwork;

/// Gains of plain backstepping, per joint (length n each), no defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct BacksteppingParams {
    /// `k_1i > 0`, 1/s.
    pub k1: Vec<f64>,
    /// `k_2i > 1` (the same condition (57) as the iBLF law).
    pub k2: Vec<f64>,
}

/// Backstepping controller without a barrier (module docs), optionally with a network.
#[derive(Debug, Clone)]
pub struct BacksteppingController<N: RbfNetwork> {
    params: BacksteppingParams,
    layout: InputLayout,
    nn: Option<NnState<N>>,
    diag: Diagnostics,
}

impl<N: RbfNetwork> BacksteppingController<N> {
    /// Builds the controller; `n = params.k1.len()`.
    ///
    /// # Errors
    /// [`ConfigError`] for `k1 ≤ 0`, `k2 ≤ 1`, non-finite values, length
    /// mismatches or an invalid network part.
    pub fn new(
        params: BacksteppingParams,
        network: Option<NetworkPart<N>>,
        layout: InputLayout,
    ) -> Result<Self, ConfigError> {
        let n = params.k1.len();
        check_k1_k2(&params.k1, &params.k2, n)?;
        let nn = network.map(|p| NnState::new(p, n)).transpose()?;
        let nn_dim = if nn.is_some() { D_PER_JOINT * n } else { 0 };
        Ok(Self {
            params,
            layout,
            nn,
            diag: Diagnostics::zeros(n, nn_dim),
        })
    }

    /// Selects the discrete scheme of [`Controller::adapt`] (default [`AdaptScheme::ExactZoh`]).
    pub fn with_adapt_scheme(mut self, scheme: AdaptScheme) -> Self {
        if let Some(nn) = &mut self.nn {
            nn.scheme = scheme;
        }
        self
    }

    /// The gains.
    pub fn params(&self) -> &BacksteppingParams {
        &self.params
    }
}

impl<N: RbfNetwork> Controller for BacksteppingController<N> {
    fn dof(&self) -> usize {
        self.params.k1.len()
    }

    fn name(&self) -> &'static str {
        if self.nn.is_some() {
            "backstepping"
        } else {
            "backstepping-no-nn"
        }
    }

    fn compute(
        &mut self,
        x1: &[f64],
        x2: &[f64],
        r: &Reference<'_>,
        tau: &mut [f64],
    ) -> Result<(), StepError> {
        let n = self.dof();
        check_step_inputs(n, x1, x2, r, tau)?;
        let p = &self.params;
        let d = &mut self.diag;
        let mut v1 = 0.0;
        for i in 0..n {
            let e = x1[i] - r.xd[i];
            let vc =
                virtual_control_plain(x1[i], x2[i], r.xd[i], r.xd_dot[i], r.xd_ddot[i], p.k1[i]);
            let z = x2[i] - vc.alpha;
            v1 += 0.5 * e * e;
            d.e[i] = e;
            d.z[i] = z;
            d.alpha[i] = vc.alpha;
            d.alpha_dot[i] = vc.alpha_dot;
            d.tau1[i] = 0.0;
            d.tau2[i] = -e - p.k2[i] * z;
        }
        d.v1 = v1;
        tau.copy_from_slice(&d.tau2);
        network_step!(self, x1, x2, tau);
        Ok(())
    }

    impl_adaptive_part!();
}
