//! The Fig. 6 analysis: the weights the conventional RBF would need (`W* =
//! φ†g`), their DCRBF image and the approximation error `ΔW` (eqs 37–46),
//! computed by `nn::analysis` from the `(Z, F(Z))` samples a run collected.

use anyhow::{Context, Result, anyhow};
use sim::{RunOutput, Scenario};

/// The Fig. 6 analysis and what it was computed from.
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
}

/// Relative singular-value cut-off of the Fig. 6 least-squares fits
/// (`nn::analysis::AnalysisOptions::rcond`). One trajectory's samples make
/// `φ` numerically rank-deficient; the plain pseudo-inverse then returns a
/// `W*` of order 1e8 that fits no better (residual 59.9 against 63.6 N·m on
/// the paper's run), so singular values below `1e-6·σ_max` are dropped.
pub const FIG6_RCOND: f64 = 1e-6;

/// The analysis of `out`'s samples with `s`'s grid (levels, width).
///
/// # Errors
/// If the run collected no samples, the scenario has no network, or the
/// least-squares fits fail.
pub fn weight_analysis(s: &Scenario, out: &RunOutput) -> Result<Analysis> {
    use nn::RbfNetwork;
    let f6 = out
        .fig6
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
        rcond: FIG6_RCOND,
        ..Default::default()
    };
    let analysis = nn::analysis::weight_analysis_with(&conv, &dc, &f6.z, &f6.f, &opts)
        .context("Fig. 6 weight analysis")?;
    Ok(Analysis {
        samples: f6.len(),
        stride: s.config().output.approximation_stride,
        nodes: conv.num_nodes(),
        dc_nodes: dc.num_nodes(),
        analysis,
    })
}
