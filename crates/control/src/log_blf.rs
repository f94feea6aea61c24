//! Baseline: log-type barrier Lyapunov function on the tracking error, in the
//! form of He, Chen & Yin (2016), *Adaptive neural network control of an
//! uncertain robot with full-state constraints*, IEEE T-Cyb 46(3), 620–629.
//!
//! Exact form implemented, per joint `i` (k_b per joint):
//!
//! * `V1 = ½ Σ log(k_bi²/(k_bi² − e_i²))`, defined for `|e_i| < k_bi`;
//! * `α_i = ẋ_di − k_1i e_i`, `α̇_i = ẍ_di − k_1i ė_i`, `ė_i = x_2i − ẋ_di`, so
//!   `V̇1 = −Σ k_1i e_i²/(k_bi² − e_i²) + Σ e_i z_i/(k_bi² − e_i²)`;
//! * `τ_i = −e_i/(k_bi² − e_i²) − k_2i z_i − Ŵ_iᵀ S(Z)`, which cancels the cross
//!   term in `V2 = V1 + ½ zᵀMz` (the network term, when present, is the same
//!   `τ1` as the iBLF controller's, with the same law (50)).
//!
//! Only the first-step (error) barrier of He et al. is used; the second step is
//! the quadratic `½ zᵀMz` of this paper, so the comparison isolates the barrier
//! function. A barrier on `|e_i|` keeps `|x_1i| < k_ai` when
//! `k_bi = k_ai − k_c1i` (with `|x_di| ≤ k_c1i`).

use crate::controller::{Controller, Diagnostics, InputLayout, Reference};
use crate::error::{ConfigError, StepError};
use crate::iblf_controller::{impl_adaptive_part, network_step};
use crate::network_part::{AdaptScheme, D_PER_JOINT, NetworkPart, NnState};
use crate::validation::{check_k1_k2, check_positive, check_step_inputs, check_tau};
use crate::virtual_control::virtual_control_plain;
use nn::RbfNetwork;

/// Gains of the log-BLF baseline, per joint (length n each), no defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct LogBlfParams {
    /// `k_1i > 0`, 1/s.
    pub k1: Vec<f64>,
    /// `k_2i > 1` (the same condition (57) as the iBLF law).
    pub k2: Vec<f64>,
    /// Error barrier `k_bi > 0` on `|e_i|` (rad); suggested `k_ai − k_c1i`.
    pub kb: Vec<f64>,
}

/// Log-type BLF controller (He, Chen & Yin 2016 form; module docs), optionally with a network.
#[derive(Debug, Clone)]
pub struct LogBlfController<N: RbfNetwork> {
    params: LogBlfParams,
    layout: InputLayout,
    nn: Option<NnState<N>>,
    diag: Diagnostics,
}

impl<N: RbfNetwork> LogBlfController<N> {
    /// Builds the controller; `n = params.kb.len()`.
    ///
    /// # Errors
    /// [`ConfigError`] for `k1 ≤ 0`, `k2 ≤ 1`, `k_b ≤ 0`, non-finite values,
    /// length mismatches, or an invalid network part (as for
    /// [`IblfController::new`](crate::IblfController::new)).
    pub fn new(
        params: LogBlfParams,
        network: Option<NetworkPart<N>>,
        layout: InputLayout,
    ) -> Result<Self, ConfigError> {
        let n = params.kb.len();
        check_k1_k2(&params.k1, &params.k2, n)?;
        for (i, &b) in params.kb.iter().enumerate() {
            check_positive("k_b", i, b)?;
        }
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
    pub fn params(&self) -> &LogBlfParams {
        &self.params
    }
}

impl<N: RbfNetwork> Controller for LogBlfController<N> {
    fn dof(&self) -> usize {
        self.params.kb.len()
    }

    fn name(&self) -> &'static str {
        if self.nn.is_some() {
            "log-blf"
        } else {
            "log-blf-no-nn"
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
        for i in 0..n {
            let e = x1[i] - r.xd[i];
            let kb = p.kb[i];
            if e.abs() >= kb {
                let ka = r.xd[i] + kb.copysign(e);
                return Err(StepError::BarrierReached {
                    joint: i,
                    x1: x1[i],
                    ka,
                });
            }
        }
        let d = &mut self.diag;
        let mut v1 = 0.0;
        for i in 0..n {
            let e = x1[i] - r.xd[i];
            let kb2 = p.kb[i] * p.kb[i];
            let vc =
                virtual_control_plain(x1[i], x2[i], r.xd[i], r.xd_dot[i], r.xd_ddot[i], p.k1[i]);
            let z = x2[i] - vc.alpha;
            v1 += -0.5 * (-(e * e) / kb2).ln_1p();
            d.e[i] = e;
            d.z[i] = z;
            d.alpha[i] = vc.alpha;
            d.alpha_dot[i] = vc.alpha_dot;
            d.tau1[i] = 0.0;
            d.tau2[i] = -e / ((p.kb[i] - e) * (p.kb[i] + e)) - p.k2[i] * z;
        }
        d.v1 = v1;
        tau.copy_from_slice(&d.tau2);
        network_step!(self, x1, x2, tau);
        Ok(())
    }

    impl_adaptive_part!();
}
