//! Paired comparisons: the paired t test, the Wilcoxon signed-rank test, the
//! Holm–Bonferroni adjustment of a family of p-values, and the TOST
//! equivalence test of a paired difference.
//!
//! Every test takes two samples `x`, `y` of the same length, paired by index
//! (the same scenario run under two laws), and works on `d_i = x_i − y_i`.
//! All p-values are two-sided unless the item says otherwise.
//!
//! # Reading TOST
//!
//! [`tost_paired`] asks whether the mean difference `μ_d` lies inside the
//! equivalence margin `(−δ, δ)`, stated beforehand in the data's units (say
//! δ = 5 % of the baseline's RMS error). It runs two one-sided t tests, of
//! `H₀: μ_d ≤ −δ` and of `H₀: μ_d ≥ δ`; the TOST p-value is the larger of the
//! two, and the laws are declared *equivalent* at level α iff `p < α`. The
//! same decision reads off the `(1 − 2α)` confidence interval of `μ_d`
//! ([`Tost::ci`]): equivalent iff the interval lies inside `(−δ, δ)`.
//! Failing TOST does not show a difference (that is the paired t test's
//! job); it says the data cannot rule out a difference as large as δ. A claim
//! "the two laws track alike" is made only where TOST passes, and it names δ.

use crate::dist::{normal_sf, t_quantile, t_sf};
use crate::error::{StatsError, check_probability, differences};

/// The result of a paired t test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TTest {
    /// The mean difference `d̄ = mean(x − y)` (data units).
    pub mean_difference: f64,
    /// Its standard error `s_d / √n` (sample standard deviation, divisor
    /// `n − 1`).
    pub standard_error: f64,
    /// The statistic `t = d̄ / se`.
    pub t: f64,
    /// The degrees of freedom `n − 1`.
    pub df: f64,
    /// The two-sided p-value `2 P(T_df > |t|)`.
    pub p: f64,
}

/// The paired t test of `H₀: mean(x − y) = 0` (as scipy.stats.ttest_rel).
///
/// # Errors
/// Unequal lengths, non-finite values, fewer than 2 pairs, zero variance of
/// the differences.
pub fn paired_t(x: &[f64], y: &[f64]) -> Result<TTest, StatsError> {
    let d = differences(x, y)?;
    let (mean_difference, standard_error, df) = mean_se(&d, "paired t test")?;
    let t = mean_difference / standard_error;
    let p = (2.0 * t_sf(t.abs(), df)?).min(1.0);
    Ok(TTest {
        mean_difference,
        standard_error,
        t,
        df,
        p,
    })
}

/// `(mean, s/√n, n − 1)` of `d`.
fn mean_se(d: &[f64], what: &'static str) -> Result<(f64, f64, f64), StatsError> {
    let n = d.len();
    if n < 2 {
        return Err(StatsError::TooFew {
            what,
            got: n,
            need: 2,
        });
    }
    let m = d.iter().sum::<f64>() / n as f64;
    let var = d.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1) as f64;
    if var <= 0.0 {
        return Err(StatsError::ZeroVariance { what });
    }
    Ok((m, (var / n as f64).sqrt(), (n - 1) as f64))
}

/// How the Wilcoxon p-value is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WilcoxonMethod {
    /// Exact when there are at most [`WILCOXON_EXACT_MAX`] non-zero
    /// differences, no ties among their magnitudes and no zero differences;
    /// otherwise the normal approximation.
    Auto,
    /// The exact null distribution of `W⁺` (only without ties and zeros; with
    /// them, `W⁺` is rounded conservatively as scipy does).
    Exact,
    /// The normal approximation with the tie correction of the variance.
    Normal,
}

/// The largest number of non-zero differences for which
/// [`WilcoxonMethod::Auto`] uses the exact distribution (scipy's choice).
pub const WILCOXON_EXACT_MAX: usize = 50;

/// The largest number of non-zero differences [`WilcoxonMethod::Exact`]
/// accepts (its null distribution has `n(n+1)/2 + 1` terms and costs
/// `O(n³)`; beyond this the normal approximation is exact to far better
/// than any p-value needs).
pub const WILCOXON_EXACT_LIMIT: usize = 1000;

/// The result of a Wilcoxon signed-rank test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wilcoxon {
    /// `min(W⁺, W⁻)`, scipy's two-sided statistic.
    pub statistic: f64,
    /// `W⁺`: the sum of the ranks of `|d_i|` over the positive differences
    /// (average ranks for ties).
    pub w_plus: f64,
    /// The number of non-zero differences ranked (zeros are dropped,
    /// Wilcoxon's method).
    pub n: usize,
    /// The two-sided p-value.
    pub p: f64,
    /// Whether the exact distribution was used (`false`: normal
    /// approximation).
    pub exact: bool,
    /// The normal approximation's z (continuity-corrected if asked); `None`
    /// for the exact test.
    pub z: Option<f64>,
}

/// The Wilcoxon signed-rank test of `H₀`: the differences `x − y` are
/// symmetric about 0 (as scipy.stats.wilcoxon with `zero_method="wilcox"`).
///
/// Zero differences are dropped; the magnitudes are ranked with average
/// ranks for ties. The exact p-value is
/// `min(1, 2 min(P(W ≥ W⁺), P(W ≤ W⁺)))` under the null distribution of the
/// sum of a random subset of `1..n`. The normal approximation uses mean
/// `n(n+1)/4` and variance `n(n+1)(2n+1)/24 − Σ(t³ − t)/48` over the tie
/// groups of size `t`; with `continuity`, `|W⁺ − mean|` shrinks by ½.
///
/// # Errors
/// Unequal lengths, non-finite values, every difference zero, more than
/// [`WILCOXON_EXACT_LIMIT`] non-zero differences with
/// [`WilcoxonMethod::Exact`].
pub fn wilcoxon(
    x: &[f64],
    y: &[f64],
    method: WilcoxonMethod,
    continuity: bool,
) -> Result<Wilcoxon, StatsError> {
    let d = differences(x, y)?;
    let zeros = d.iter().filter(|v| **v == 0.0).count();
    let mut nz: Vec<f64> = d.into_iter().filter(|v| *v != 0.0).collect();
    if nz.is_empty() {
        return Err(StatsError::AllZero);
    }
    nz.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
    let n = nz.len();
    // Average ranks over runs of equal magnitude, and the tie sizes.
    let mut w_plus = 0.0;
    let mut w_minus = 0.0;
    let mut tie_term = 0.0;
    let mut i = 0;
    while i < n {
        let mut j = i + 1;
        while j < n && nz[j].abs() == nz[i].abs() {
            j += 1;
        }
        let rank = (i + 1 + j) as f64 / 2.0;
        let t = (j - i) as f64;
        tie_term += t * t * t - t;
        for v in &nz[i..j] {
            if *v > 0.0 {
                w_plus += rank;
            } else {
                w_minus += rank;
            }
        }
        i = j;
    }
    let has_ties = tie_term > 0.0;
    let exact = match method {
        WilcoxonMethod::Exact => true,
        WilcoxonMethod::Normal => false,
        WilcoxonMethod::Auto => n <= WILCOXON_EXACT_MAX && !has_ties && zeros == 0,
    };
    let statistic = w_plus.min(w_minus);
    if exact && n > WILCOXON_EXACT_LIMIT {
        return Err(StatsError::InvalidParameter {
            name: "n (non-zero differences) for the exact Wilcoxon test",
            value: n as f64,
            reason: "must be at most WILCOXON_EXACT_LIMIT = 1000; use WilcoxonMethod::Normal",
        });
    }
    if exact {
        let counts = signed_rank_counts(n);
        let total: f64 = counts.iter().sum();
        let k_hi = w_plus.floor() as usize; // P(W ≥ floor W⁺)
        let k_lo = w_plus.ceil() as usize; // P(W ≤ ceil W⁺)
        let sf: f64 = counts[k_hi.min(counts.len())..].iter().sum::<f64>() / total;
        let cdf: f64 = counts[..=k_lo.min(counts.len() - 1)].iter().sum::<f64>() / total;
        let p = (2.0 * sf.min(cdf)).min(1.0);
        return Ok(Wilcoxon {
            statistic,
            w_plus,
            n,
            p,
            exact: true,
            z: None,
        });
    }
    let nf = n as f64;
    let mean = nf * (nf + 1.0) / 4.0;
    let var = nf * (nf + 1.0) * (2.0 * nf + 1.0) / 24.0 - tie_term / 48.0;
    let se = var.sqrt();
    let mut diff = w_plus - mean;
    if continuity && diff != 0.0 {
        diff -= 0.5 * diff.signum();
    }
    let z = diff / se;
    let p = (2.0 * normal_sf(z.abs())).min(1.0);
    Ok(Wilcoxon {
        statistic,
        w_plus,
        n,
        p,
        exact: false,
        z: Some(z),
    })
}

/// The number of subsets of `{1, …, n}` with each sum `0..=n(n+1)/2` (the
/// null distribution of `W⁺` times `2ⁿ`): exact in `f64` for `n ≤ 52`, to
/// rounding (relative 1e-16 per term) beyond.
fn signed_rank_counts(n: usize) -> Vec<f64> {
    let max = n * (n + 1) / 2;
    let mut c = vec![0.0; max + 1];
    c[0] = 1.0;
    for k in 1..=n {
        for s in (k..=k * (k + 1) / 2).rev() {
            c[s] += c[s - k];
        }
    }
    c
}

/// The Holm–Bonferroni adjusted p-values of a family, in the input order:
/// with the p-values sorted ascending `p₍₁₎ ≤ … ≤ p₍ₘ₎`,
/// `p̃₍ᵢ₎ = max_{j ≤ i} min(1, (m − j + 1) p₍ⱼ₎)`. Reject `H₍ᵢ₎` at family-wise
/// level α iff `p̃₍ᵢ₎ < α`. Monotone in the input's order of p-values; equal
/// p-values get equal adjusted values.
///
/// # Errors
/// A p-value that is NaN or outside [0, 1].
pub fn holm(p: &[f64]) -> Result<Vec<f64>, StatsError> {
    if let Some(&bad) = p.iter().find(|v| !(0.0..=1.0).contains(*v)) {
        return Err(StatsError::InvalidParameter {
            name: "p",
            value: bad,
            reason: "must lie in [0, 1]",
        });
    }
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]).then(a.cmp(&b)));
    let mut out = vec![0.0; m];
    let mut running: f64 = 0.0;
    for (j, &k) in order.iter().enumerate() {
        running = running.max(((m - j) as f64 * p[k]).min(1.0));
        out[k] = running;
    }
    Ok(out)
}

/// The result of a TOST equivalence test (see the [module docs](self) for
/// how to read it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tost {
    /// The mean difference `d̄ = mean(x − y)` (data units).
    pub mean_difference: f64,
    /// Its standard error `s_d / √n`.
    pub standard_error: f64,
    /// The degrees of freedom `n − 1`.
    pub df: f64,
    /// The margin δ (data units).
    pub margin: f64,
    /// `t` of `H₀: μ_d ≤ −δ`: `(d̄ + δ)/se`.
    pub t_lower: f64,
    /// Its one-sided p-value `P(T > t_lower)`.
    pub p_lower: f64,
    /// `t` of `H₀: μ_d ≥ δ`: `(d̄ − δ)/se`.
    pub t_upper: f64,
    /// Its one-sided p-value `P(T < t_upper)`.
    pub p_upper: f64,
    /// The TOST p-value `max(p_lower, p_upper)`.
    pub p: f64,
    /// The level α the decision was made at.
    pub alpha: f64,
    /// Whether `p < α`: the mean difference lies inside `(−δ, δ)` at level α.
    pub equivalent: bool,
    /// The `(1 − 2α)` confidence interval `d̄ ± t_{1−α, n−1} se`.
    pub ci: (f64, f64),
}

/// TOST: two one-sided paired t tests of `|mean(x − y)| ≥ margin` at level
/// `alpha` (see the [module docs](self)).
///
/// # Errors
/// Unequal lengths, non-finite values, fewer than 2 pairs, zero variance,
/// `margin ≤ 0` or non-finite, `alpha` outside (0, 0.5).
pub fn tost_paired(x: &[f64], y: &[f64], margin: f64, alpha: f64) -> Result<Tost, StatsError> {
    if !(margin.is_finite() && margin > 0.0) {
        return Err(StatsError::InvalidParameter {
            name: "margin",
            value: margin,
            reason: "must be finite and > 0",
        });
    }
    check_probability("alpha", alpha)?;
    if alpha >= 0.5 {
        return Err(StatsError::InvalidParameter {
            name: "alpha",
            value: alpha,
            reason: "must lie in (0, 0.5)",
        });
    }
    let d = differences(x, y)?;
    let (m, se, df) = mean_se(&d, "TOST")?;
    let t_lower = (m + margin) / se;
    let t_upper = (m - margin) / se;
    let p_lower = t_sf(t_lower, df)?;
    let p_upper = t_sf(-t_upper, df)?;
    let p = p_lower.max(p_upper);
    let q = t_quantile(1.0 - alpha, df)?;
    Ok(Tost {
        mean_difference: m,
        standard_error: se,
        df,
        margin,
        t_lower,
        p_lower,
        t_upper,
        p_upper,
        p,
        alpha,
        equivalent: p < alpha,
        ci: (m - q * se, m + q * se),
    })
}
