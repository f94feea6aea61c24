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

use crate::controller::{InputLayout, Reference};
use crate::error::{ConfigError, StepError};
use crate::law::{Core, Law, plain_first_step};
use crate::network_part::NetworkPart;
use crate::validation::{check_k1_k2, check_positive};
use alloc::vec::Vec;
use lanes::math;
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
/// Implements [`Controller`](crate::Controller); the builder methods
/// (`with_adapt_scheme`, `with_input_scale`, …) are [`Law`](crate::law::Law)'s.
#[derive(Debug, Clone)]
pub struct LogBlfController<N: RbfNetwork> {
    params: LogBlfParams,
    core: Core<N>,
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
        let core = Core::new(n, network, layout)?;
        Ok(Self { params, core })
    }

    /// The gains.
    pub fn params(&self) -> &LogBlfParams {
        &self.params
    }
}

impl<N: RbfNetwork> Law for LogBlfController<N> {
    type Net = N;
    const NAME: &'static str = "log-blf";
    const NAME_NO_NN: &'static str = "log-blf-no-nn";

    fn core(&self) -> &Core<N> {
        &self.core
    }

    fn core_mut(&mut self) -> &mut Core<N> {
        &mut self.core
    }

    /// `|e_i| ≥ k_bi` is reported with `ka = x_di ± k_bi`.
    fn check_barrier(&self, x1: &[f64], r: &Reference<'_>) -> Result<(), StepError> {
        for (i, &kb) in self.params.kb.iter().enumerate() {
            let e = x1[i] - r.xd[i];
            if e.abs() >= kb {
                let ka = r.xd[i] + kb.copysign(e);
                return Err(StepError::BarrierReached {
                    joint: i,
                    x1: x1[i],
                    ka,
                });
            }
        }
        Ok(())
    }

    /// `V1 = ½ Σ log(k_bi²/(k_bi² − e_i²))`, coupling `e_i/(k_bi² − e_i²)`.
    fn first_step(&mut self, x1: &[f64], x2: &[f64], r: &Reference<'_>) {
        let p = &self.params;
        plain_first_step(&p.k1, &p.k2, x1, x2, r, &mut self.core.diag, |i, e| {
            let kb = p.kb[i];
            let v = -0.5 * math::ln_1p(-(e * e) / (kb * kb));
            (v, e / ((kb - e) * (kb + e)))
        });
    }
}
