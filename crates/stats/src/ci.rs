//! Bootstrap confidence intervals of a mean and of a paired mean difference:
//! percentile and BCa (bias-corrected and accelerated, Efron 1987; Efron &
//! Tibshirani 1993, ch. 14), deterministic for a given seed.
//!
//! # The procedure
//!
//! With data `x_1..x_n` and estimate `θ̂ = x̄`, `B = resamples` bootstrap
//! samples are drawn with replacement (indices uniform on `0..n` from a
//! `ChaCha8Rng` seeded with `seed`), giving the means `θ*_1..θ*_B`. For a
//! two-sided interval at `level = 1 − α`:
//!
//! * **percentile**: the `α/2` and `1 − α/2` quantiles of `θ*` (linear
//!   interpolation between order statistics, numpy's default "linear" /
//!   Hyndman–Fan type 7);
//! * **BCa**: the same quantiles at the adjusted levels
//!   `α_j = Φ(z0 + (z0 + z_j)/(1 − a (z0 + z_j)))`, `z_j = Φ⁻¹(α/2)` and
//!   `Φ⁻¹(1 − α/2)`, with the bias correction `z0 = Φ⁻¹(#{θ*_b < θ̂}/B)` and
//!   the jackknife acceleration
//!   `a = Σ (θ̄₍.₎ − θ₍ᵢ₎)³ / (6 (Σ (θ̄₍.₎ − θ₍ᵢ₎)²)^{3/2})` (the same
//!   definitions as scipy.stats.bootstrap). For the mean,
//!   `θ̄₍.₎ − θ₍ᵢ₎ = (x_i − x̄)/(n − 1)`, so `a = m₃ / (6 √n m₂^{3/2})` with
//!   the central sample moments `m_k = Σ (x_i − x̄)^k / n`: a sixth of the
//!   sample skewness over `√n`.
//!
//! A paired mean difference is the mean of `d_i = x_i − y_i`: the pairs are
//! resampled together.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::dist::{normal_cdf, normal_quantile};
use crate::error::{StatsError, check_finite, check_probability, differences};

/// The interval method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// Quantiles of the bootstrap distribution.
    Percentile,
    /// Bias-corrected and accelerated quantiles.
    Bca,
}

/// The bootstrap's settings, all explicit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bootstrap {
    /// The number of bootstrap resamples `B` (≥ 100; 10 000 is a common
    /// choice for 95 % intervals).
    pub resamples: usize,
    /// The confidence level `1 − α`, in (0, 1), e.g. 0.95.
    pub level: f64,
    /// The seed of the resampling generator (`ChaCha8Rng::seed_from_u64`).
    pub seed: u64,
    /// Percentile or BCa.
    pub method: Method,
}

/// A bootstrap confidence interval.
#[derive(Debug, Clone, PartialEq)]
pub struct Interval {
    /// The point estimate (the sample mean, or mean difference), units of the
    /// data.
    pub estimate: f64,
    /// The lower end.
    pub lo: f64,
    /// The upper end.
    pub hi: f64,
    /// The confidence level it was computed at.
    pub level: f64,
    /// The method.
    pub method: Method,
    /// The number of resamples.
    pub resamples: usize,
    /// The bootstrap standard error: the standard deviation of the bootstrap
    /// means (divisor `B − 1`).
    pub standard_error: f64,
    /// BCa's bias correction `z0` (`None` for a percentile interval).
    pub z0: Option<f64>,
    /// BCa's acceleration `a` (`None` for a percentile interval).
    pub acceleration: Option<f64>,
}

/// The bootstrap confidence interval of the mean of `data`.
///
/// # Errors
/// Fewer than 2 values, a non-finite value, `resamples < 100`, `level`
/// outside (0, 1); for BCa, a sample with zero variance or a bootstrap
/// distribution entirely on one side of the mean.
pub fn bootstrap_mean(data: &[f64], settings: &Bootstrap) -> Result<Interval, StatsError> {
    check_finite("data", data)?;
    if data.len() < 2 {
        return Err(StatsError::TooFew {
            what: "bootstrap data",
            got: data.len(),
            need: 2,
        });
    }
    if settings.resamples < 100 {
        return Err(StatsError::InvalidParameter {
            name: "resamples",
            value: settings.resamples as f64,
            reason: "must be at least 100",
        });
    }
    check_probability("level", settings.level)?;
    let n = data.len();
    let estimate = mean(data);
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    let mut means: Vec<f64> = (0..settings.resamples)
        .map(|_| {
            let mut s = 0.0;
            for _ in 0..n {
                s += data[rng.random_range(0..n)];
            }
            s / n as f64
        })
        .collect();
    let m = mean(&means);
    let standard_error =
        (means.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (means.len() - 1) as f64).sqrt();
    let alpha = 1.0 - settings.level;
    let (mut p_lo, mut p_hi) = (alpha / 2.0, 1.0 - alpha / 2.0);
    let (mut z0, mut acceleration) = (None, None);
    if settings.method == Method::Bca {
        let below = means.iter().filter(|&&v| v < estimate).count();
        if below == 0 || below == means.len() {
            return Err(StatsError::DegenerateBootstrap {
                below,
                resamples: means.len(),
            });
        }
        let z = normal_quantile(below as f64 / means.len() as f64)?;
        let a = jackknife_acceleration(data)?;
        let adjust = |p: f64| -> Result<f64, StatsError> {
            let zp = normal_quantile(p)?;
            Ok(normal_cdf(z + (z + zp) / (1.0 - a * (z + zp))))
        };
        p_lo = adjust(p_lo)?;
        p_hi = adjust(p_hi)?;
        z0 = Some(z);
        acceleration = Some(a);
    }
    means.sort_by(f64::total_cmp);
    Ok(Interval {
        estimate,
        lo: quantile_sorted(&means, p_lo),
        hi: quantile_sorted(&means, p_hi),
        level: settings.level,
        method: settings.method,
        resamples: settings.resamples,
        standard_error,
        z0,
        acceleration,
    })
}

/// The bootstrap confidence interval of the paired mean difference
/// `mean(x − y)`, resampling the pairs together.
///
/// # Errors
/// As [`bootstrap_mean`], and [`StatsError::LengthMismatch`].
pub fn bootstrap_paired_difference(
    x: &[f64],
    y: &[f64],
    settings: &Bootstrap,
) -> Result<Interval, StatsError> {
    bootstrap_mean(&differences(x, y)?, settings)
}

/// The jackknife acceleration of the mean,
/// `a = Σ (θ̄₍.₎ − θ₍ᵢ₎)³ / (6 (Σ (θ̄₍.₎ − θ₍ᵢ₎)²)^{3/2})`, computed from the
/// leave-one-out means `θ₍ᵢ₎` (dimensionless).
///
/// # Errors
/// Fewer than 2 values, a non-finite value, zero variance.
pub fn jackknife_acceleration(data: &[f64]) -> Result<f64, StatsError> {
    check_finite("data", data)?;
    let n = data.len();
    if n < 2 {
        return Err(StatsError::TooFew {
            what: "jackknife data",
            got: n,
            need: 2,
        });
    }
    let total: f64 = data.iter().sum();
    let loo: Vec<f64> = data.iter().map(|x| (total - x) / (n - 1) as f64).collect();
    let bar = mean(&loo);
    let (s2, s3) = loo.iter().fold((0.0, 0.0), |(s2, s3), t| {
        let d = bar - t;
        (s2 + d * d, s3 + d * d * d)
    });
    if s2 <= 0.0 {
        return Err(StatsError::ZeroVariance { what: "jackknife" });
    }
    Ok(s3 / (6.0 * s2.powf(1.5)))
}

/// The arithmetic mean (data assumed non-empty).
pub(crate) fn mean(data: &[f64]) -> f64 {
    data.iter().sum::<f64>() / data.len() as f64
}

/// The `p`-quantile of ascending `sorted` by linear interpolation between
/// order statistics (numpy's "linear", Hyndman–Fan type 7): position
/// `p (m − 1)`.
pub fn quantile_sorted(sorted: &[f64], p: f64) -> f64 {
    let m = sorted.len();
    if m == 0 {
        return f64::NAN;
    }
    let h = p.clamp(0.0, 1.0) * (m - 1) as f64;
    let k = h.floor() as usize;
    if k + 1 >= m {
        return sorted[m - 1];
    }
    let f = h - k as f64;
    sorted[k] + f * (sorted[k + 1] - sorted[k])
}
