//! The approximation-samples analysis (the paper's Fig. 6): the weights the
//! conventional RBF would need (`W* = φ†g`), their DCRBF image and the
//! approximation error `ΔW` (eqs 37–46), computed by `nn::analysis` from the
//! `(Z, F(Z))` approximation samples a run collected
//! (`output.approximation_stride`). Formerly `experiments::fig6`.

use anyhow::{Context, Result, anyhow};
use sim::{RunOutput, Scenario};

/// The approximation-samples analysis (Fig. 6) and what it was computed from.
#[derive(Debug)]
pub struct Analysis {
    /// nn's result.
    pub analysis: nn::analysis::WeightAnalysis,
    /// Number of `(Z, F(Z))` samples.
    pub samples: usize,
    /// Every how many controller periods a sample was taken.
    pub stride: usize,
    /// Conventional nodes `N`.
    pub nodes: usize,
    /// DCRBF nodes `n·m⁴`.
    pub dc_nodes: usize,
    /// Lemma 2.2's bounds and the regressor scale, measured on the same samples.
    pub regressor: RegressorStats,
}

/// The DCRBF regressor `S′(Z)` (eq. 36, unnormalised as printed) against the
/// conventional `S(Z)` (eq. 29) on a set of inputs: Lemma 2.2's bounds and the
/// regressor scale `‖S′‖²/‖S‖²` (erratum 16; the comparison study uses the scale).
///
/// With `p` nodes per joint (`m^d`, the paper: `m⁴`), block `j` of `S′` is
/// `f^{(j)}·Π_{l≠j} σ_l` and `‖S‖ = Π_l ‖f^{(l)}‖`, with `σ_l = 1ᵀf^{(l)} ≤
/// √p·‖f^{(l)}‖` (Cauchy–Schwarz). Hence `|S′_i| ≤ p^{(n−1)/2}‖S‖` (the paper:
/// `m^{2(n−1)}`) and `‖S′‖ ≤ √n·p^{(n−1)/2}‖S‖`, both approached when one
/// joint's input sits on a node and the others' are equidistant from theirs.
/// Lemma 2.2 claims `|S′_i| ≤ √n·s` and `‖S′‖ ≤ n·m²·s` with `s ≥ ‖S‖`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RegressorStats {
    /// Inputs the statistics were taken over (those with `‖S‖ > 0`).
    pub samples: usize,
    /// max over the inputs of `max_i |S′_i(Z)|/‖S(Z)‖`.
    pub max_component_ratio: f64,
    /// Lemma 2.2's claimed bound on it, `√n`.
    pub lemma_component_bound: f64,
    /// The tight bound on it, `p^{(n−1)/2}` (`m^{2(n−1)}` for `d = 4`).
    pub tight_component_bound: f64,
    /// max over the inputs of `‖S′(Z)‖/‖S(Z)‖`.
    pub max_norm_ratio: f64,
    /// Lemma 2.2's claimed bound on it, `n·m²` (`n·√p`).
    pub lemma_norm_bound: f64,
    /// The tight bound on it, `√n·p^{(n−1)/2}`.
    pub tight_norm_bound: f64,
    /// Mean over the inputs of `‖S′(Z)‖²/‖S(Z)‖²`: how much larger the
    /// DCRBF's adaptive gain is than the conventional RBF's at equal `Q`, `θ`.
    pub mean_scale: f64,
}

/// [`RegressorStats`] of `conv` and `dc` (same grid, unnormalised `dc`) over the
/// inputs `z` (row-major, `input_dim` values per row).
///
/// # Errors
/// If the networks' input sizes differ, `z` is not a whole number of rows,
/// an input is not finite, or no input gives `‖S‖ > 0`.
pub fn regressor_stats(
    conv: &nn::ConventionalRbf,
    dc: &nn::Dcrbf,
    z: &[f64],
) -> Result<RegressorStats> {
    use nn::RbfNetwork;
    let d = conv.input_dim();
    if dc.input_dim() != d || d == 0 || !z.len().is_multiple_of(d) {
        return Err(anyhow!(
            "regressor_stats: {} input values for networks of input size {} and {}",
            z.len(),
            d,
            dc.input_dim()
        ));
    }
    let n = dc.n_joints() as f64;
    let p = dc.nodes_per_joint() as f64;
    let tight_component_bound = p.powf((n - 1.0) / 2.0);
    let (mut s, mut sp) = (vec![0.0; conv.num_nodes()], vec![0.0; dc.num_nodes()]);
    let (mut samples, mut max_c, mut max_n, mut sum_scale) = (0usize, 0.0f64, 0.0f64, 0.0f64);
    for row in z.chunks_exact(d) {
        conv.try_regressor(row, &mut s)?;
        dc.try_regressor(row, &mut sp)?;
        let ns = s.iter().map(|x| x * x).sum::<f64>().sqrt();
        if ns <= 0.0 {
            continue;
        }
        let nsp = sp.iter().map(|x| x * x).sum::<f64>().sqrt();
        let mc = sp.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        max_c = max_c.max(mc / ns);
        max_n = max_n.max(nsp / ns);
        sum_scale += (nsp / ns).powi(2);
        samples += 1;
    }
    if samples == 0 {
        return Err(anyhow!("regressor_stats: every input gives S(Z) = 0"));
    }
    Ok(RegressorStats {
        samples,
        max_component_ratio: max_c,
        lemma_component_bound: n.sqrt(),
        tight_component_bound,
        max_norm_ratio: max_n,
        lemma_norm_bound: n * p.sqrt(),
        tight_norm_bound: n.sqrt() * tight_component_bound,
        mean_scale: sum_scale / samples as f64,
    })
}

/// Relative singular-value cut-off of the approximation-samples
/// least-squares fits (Fig. 6; formerly `FIG6_RCOND`)
/// (`nn::analysis::AnalysisOptions::rcond`). One trajectory's samples make
/// `φ` numerically rank-deficient; the plain pseudo-inverse then returns a
/// `W*` of order 1e8 that fits no better (residual 59.9 against 63.6 N·m on
/// the paper's run), so singular values below `1e-6·σ_max` are dropped.
pub const APPROXIMATION_RCOND: f64 = 1e-6;

/// The analysis of `out`'s samples with `s`'s grid (levels, width).
///
/// # Errors
/// If the run collected no samples, the scenario has no network, or the
/// least-squares fits fail.
pub fn weight_analysis(s: &Scenario, out: &RunOutput) -> Result<Analysis> {
    use nn::RbfNetwork;
    let f6 = out
        .approximation
        .as_ref()
        .ok_or_else(|| anyhow!("the rbf run collected no Fig. 6 samples"))?;
    let nw = &s.config().network;
    let levels = nw
        .levels
        .as_deref()
        .ok_or_else(|| anyhow!("rbf scenario has no network.levels"))?;
    let width = nw
        .width
        .ok_or_else(|| anyhow!("rbf scenario has no network.width"))?;
    let spec = nn::GridSpec::uniform(control::INPUTS_PER_JOINT, levels, width);
    let n = s.dof();
    let conv = nn::ConventionalRbf::new(n, &spec)?;
    let dc = nn::Dcrbf::new(n, &spec, false)?;
    let opts = nn::analysis::AnalysisOptions {
        rcond: APPROXIMATION_RCOND,
        ..Default::default()
    };
    let analysis = nn::analysis::weight_analysis_with(&conv, &dc, &f6.z, &f6.f, &opts)
        .context("Fig. 6 weight analysis")?;
    let regressor = regressor_stats(&conv, &dc, &f6.z).context("Lemma 2.2 statistics")?;
    Ok(Analysis {
        samples: f6.len(),
        stride: s.config().output.approximation_stride,
        nodes: conv.num_nodes(),
        dc_nodes: dc.num_nodes(),
        analysis,
        regressor,
    })
}

#[cfg(test)]
mod tests {
    use super::regressor_stats;

    fn nets(n: usize, width: f64) -> (nn::ConventionalRbf, nn::Dcrbf) {
        let spec = nn::GridSpec::uniform(4, &[-1.0, 1.0], width);
        (
            nn::ConventionalRbf::new(n, &spec).unwrap(),
            nn::Dcrbf::new(n, &spec, false).unwrap(),
        )
    }

    /// Closed form of Lemma 2.2's counter-example: joint 1's input on the node
    /// (1, 1, 1, 1), joint 2's at the origin (at distance 1 from its 16 nodes in
    /// every dimension). Per dimension joint 1's two Gaussians are (1, a),
    /// a = e^{−4/Δ²}, so σ_1 = (1 + a)⁴, ‖f^{(1)}‖ = (1 + a²)², max f^{(1)} = 1;
    /// joint 2's are all c⁴: σ_2/‖f^{(2)}‖ = 16/4. Hence
    /// `max_i |S′_i|/‖S‖ = 4/(1 + a²)²` and `‖S′‖²/‖S‖² = 16 + (1 + a)⁸/(1 + a²)⁴`.
    #[test]
    fn lemma_2_2_counter_example_matches_its_closed_form() {
        let width = 2f64.sqrt();
        let (conv, dc) = nets(2, width);
        let z = [1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        let st = regressor_stats(&conv, &dc, &z).unwrap();
        let a = (-4.0 / (width * width)).exp();
        let comp = 4.0 / (1.0 + a * a).powi(2);
        let scale = 16.0 + (1.0 + a).powi(8) / (1.0 + a * a).powi(4);
        assert!(
            (st.max_component_ratio - comp).abs() < 1e-12 * comp,
            "{st:?} vs {comp}"
        );
        assert!(
            (st.mean_scale - scale).abs() < 1e-12 * scale,
            "{st:?} vs {scale}"
        );
        assert!((st.max_norm_ratio - scale.sqrt()).abs() < 1e-12 * scale);
        assert_eq!(st.samples, 1);
        assert!(
            st.max_component_ratio > st.lemma_component_bound,
            "a counter-example"
        );
        assert!(st.max_component_ratio <= st.tight_component_bound);
        assert_eq!(st.tight_component_bound, 4.0);
        assert_eq!(st.lemma_norm_bound, 8.0);
    }

    /// The tight bounds hold everywhere (Cauchy–Schwarz), on a scatter of inputs
    /// inside and well outside the centres' box, for n = 2 and 3.
    #[test]
    fn tight_bounds_hold_and_the_scale_sits_between_the_eigenvalues() {
        for n in [2usize, 3] {
            let (conv, dc) = nets(n, 2f64.sqrt());
            let d = 4 * n;
            let mut z = Vec::new();
            let mut x = 0.123_456_f64;
            for _ in 0..200 {
                for _ in 0..d {
                    x = (x * 9301.0 + 0.4927).fract();
                    z.push(6.0 * x - 3.0);
                }
            }
            let st = regressor_stats(&conv, &dc, &z).unwrap();
            assert!(st.max_component_ratio <= st.tight_component_bound * (1.0 + 1e-12));
            assert!(st.max_norm_ratio <= st.tight_norm_bound * (1.0 + 1e-12));
            // S′ = AᵀS, so ‖S′‖²/‖S‖² ≤ λ_max(AAᵀ) = n·p^{n−1} (= 32 at n = 2,
            // the eigenvalue the issue and NOTES quote), which is the tight bound².
            let lambda_max = n as f64 * 16f64.powi(n as i32 - 1);
            assert!(st.max_norm_ratio.powi(2) <= lambda_max * (1.0 + 1e-12));
            assert!(st.mean_scale > 0.0 && st.mean_scale <= lambda_max * (1.0 + 1e-12));
        }
    }

    #[test]
    fn bad_sizes_are_errors() {
        let (conv, dc) = nets(2, 1.0);
        assert!(regressor_stats(&conv, &dc, &[0.0; 7]).is_err());
        assert!(regressor_stats(&conv, &dc, &[f64::NAN; 8]).is_err());
    }
}
