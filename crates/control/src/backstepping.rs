//! Baseline: backstepping without a barrier.
//!
//! Per joint: `α_i = ẋ_di − k_1i e_i`, `α̇_i = ẍ_di − k_1i ė_i`,
//! `τ_i = −e_i − k_2i z_i − Ŵ_iᵀ S(Z)` (network optional), from
//! `V = ½ eᵀe + ½ zᵀMz`. Nothing stops `|x_1i|` from crossing `k_ai`: that is
//! the point of the comparison; [`Diagnostics::v1`](crate::Diagnostics::v1) holds `½ Σ e_i²`.

use crate::controller::{InputLayout, Reference};
use crate::error::ConfigError;
use crate::law::{Core, Law, plain_first_step};
use crate::network_part::NetworkPart;
use crate::validation::check_k1_k2;
use alloc::vec::Vec;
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
/// Implements [`Controller`](crate::Controller); the builder methods
/// (`with_adapt_scheme`, `with_input_scale`, …) are [`Law`](crate::law::Law)'s.
#[derive(Debug, Clone)]
pub struct BacksteppingController<N: RbfNetwork> {
    params: BacksteppingParams,
    core: Core<N>,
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
        let core = Core::new(n, network, layout)?;
        Ok(Self { params, core })
    }

    /// The gains.
    pub fn params(&self) -> &BacksteppingParams {
        &self.params
    }
}

/// No barrier (the default [`Law::check_barrier`]).
impl<N: RbfNetwork> Law for BacksteppingController<N> {
    type Net = N;
    const NAME: &'static str = "backstepping";
    const NAME_NO_NN: &'static str = "backstepping-no-nn";

    fn core(&self) -> &Core<N> {
        &self.core
    }

    fn core_mut(&mut self) -> &mut Core<N> {
        &mut self.core
    }

    /// `V1 = ½ Σ e_i²`, coupling `e_i`.
    fn first_step(&mut self, x1: &[f64], x2: &[f64], r: &Reference<'_>) {
        let p = &self.params;
        plain_first_step(&p.k1, &p.k2, x1, x2, r, &mut self.core.diag, |_, e| {
            (0.5 * e * e, e)
        });
    }
}
