//! Theorem 3.1's ultimate bounds (59)–(60) as far as they can be computed
//! ([`BoundsReport`], [`ultimate_bounds`]).

use serde::Serialize;

/// What Theorem 3.1's ultimate bounds (59)–(60) need and what of them this
/// run can compute.
///
/// `p` (55) is computable: `k1`, `k2`, `θ`, `Q` are the scenario's and
/// `λ_max(M)` is bounded by its maximum over the trajectory (eigenvalues of
/// the plant's `M(x1)` at every trace row and at `t = 0`). `C` (56) is **not**:
/// it needs `μ̄`, `η̄` and `‖W_k*‖`, which are unknown (estimates can be had
/// from the Fig. 6 analysis; feed them to [`ultimate_bounds`]). `V3(0)` needs
/// `W̃(0) = Ŵ(0) − W*`, also unknown; `V2(0)` is computed.
///
/// What is reported as `omega_*_lower` is the bound with `C = 0` and
/// `W̃(0) = 0`, i.e. `D = 2V2(0)`: the smallest set the theorem could
/// possibly assert, not the set it does assert. `omega_e_sup = k_a − k_c1` is
/// the supremum of (59) over all `D`, a bound that holds whatever `C` is.
/// (60) is evaluated as printed, with `λ_max(M)`; `½ zᵀMz ≤ V3` would give
/// `λ_min(M)` instead — both are reported via `lambda_m_min/max`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BoundsReport {
    /// `p` of (55) with `λ_max(M)` over the trajectory; `None` for laws other than iBLF.
    pub p: Option<f64>,
    /// The three candidates of (55): `min k1`, `λ_min(2(k2 − I))/λ_max(M)`,
    /// `min_γ 2(θ_γ − θ_γ²/2)/λ_max(Q_γ⁻¹)` (None without a network).
    pub p_terms: [Option<f64>; 3],
    /// min over the trajectory of `λ_min(M(x1))` (kg·m²).
    pub lambda_m_min: f64,
    /// max over the trajectory of `λ_max(M(x1))` (kg·m²).
    pub lambda_m_max: f64,
    /// `V1(0)` (7).
    pub v1_0: f64,
    /// `V2(0) = V1(0) + ½ z(0)ᵀ M(x1(0)) z(0)` (13).
    pub v2_0: f64,
    /// `C` (56): not computable (μ̄, η̄, W* unknown); always `None` here.
    pub c: Option<f64>,
    /// (59) with `D = 2V2(0)` (C = 0, W̃(0) = 0): a lower bound of the theorem's set, rad.
    pub omega_e_lower: Vec<f64>,
    /// (60) with `D = 2V2(0)`, as printed (λ_max): a lower bound of the theorem's set, rad/s.
    pub omega_z_lower: Option<f64>,
    /// `k_a − k_c1`: (59) for any `D` lies below this (rad).
    pub omega_e_sup: Vec<f64>,
    /// Plain-language note on what was and was not computed.
    pub note: &'static str,
}

/// The bound sets of (59)–(60) for given `p`, `V3(0)` and `C`:
/// `D = 2(V3(0) + C/p)`,
/// `|e_i| ≤ √((k_ai − k_c1i)²(1 − e^{−D}))`, `‖z‖ ≤ √(D/λ_max(M))` (as printed).
/// Returns `(Ω_e per joint, Ω_z)`.
pub fn ultimate_bounds(
    p: f64,
    v3_0: f64,
    c: f64,
    ka: &[f64],
    kc1: &[f64],
    lambda_max_m: f64,
) -> (Vec<f64>, f64) {
    let d = 2.0 * (v3_0 + c / p);
    (omega_e(d, ka, kc1), omega_z(d, lambda_max_m))
}

/// (59) for a given `D`: `|e_i| ≤ √((k_ai − k_c1i)²(1 − e^{−D}))`, per joint.
pub(crate) fn omega_e(d: f64, ka: &[f64], kc1: &[f64]) -> Vec<f64> {
    ka.iter()
        .zip(kc1)
        .map(|(a, c)| ((a - c) * (a - c) * (1.0 - (-d).exp())).sqrt())
        .collect()
}

/// (60) for a given `D`, as printed: `‖z‖ ≤ √(D/λ_max(M))`.
pub(crate) fn omega_z(d: f64, lambda_max_m: f64) -> f64 {
    (d / lambda_max_m).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ultimate_bounds_formula() {
        let (e, z) = ultimate_bounds(2.0, 0.5, 1.0, &[1.1], &[1.0], 4.0);
        let d: f64 = 2.0 * (0.5 + 0.5);
        assert!((e[0] - (0.01 * (1.0 - (-d).exp())).sqrt()).abs() < 1e-15);
        assert!((z - (d / 4.0).sqrt()).abs() < 1e-15);
    }
}
