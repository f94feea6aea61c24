//! The typed error of the statistics functions ([`StatsError`]).

/// Why a statistics function rejected its input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StatsError {
    /// A sample is shorter than the method needs.
    #[error("{what}: {got} values, at least {need} needed")]
    TooFew {
        /// Which sample or computation.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The minimum length.
        need: usize,
    },
    /// Two paired samples differ in length.
    #[error("paired samples differ in length: x has {x}, y has {y}")]
    LengthMismatch {
        /// The length of `x`.
        x: usize,
        /// The length of `y`.
        y: usize,
    },
    /// A sample value is NaN or infinite.
    #[error("{what}[{index}] = {value} is not finite")]
    NonFinite {
        /// Which sample.
        what: &'static str,
        /// The index of the value.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A parameter is out of its range.
    #[error("{name} = {value} {reason}")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// The bad value.
        value: f64,
        /// What it must be.
        reason: &'static str,
    },
    /// The sample has zero variance, so the statistic is undefined.
    #[error("{what}: the sample has zero variance")]
    ZeroVariance {
        /// Which test or interval.
        what: &'static str,
    },
    /// Every bootstrap replicate lies on one side of the estimate (or equals
    /// it), so BCa's bias correction z0 = Φ⁻¹(0 or 1) is infinite.
    #[error(
        "BCa: {below} of {resamples} bootstrap means lie below the estimate, so z0 is infinite"
    )]
    DegenerateBootstrap {
        /// How many replicates lie below the estimate.
        below: usize,
        /// The number of replicates.
        resamples: usize,
    },
    /// Every paired difference is zero (Wilcoxon has nothing to rank).
    #[error("Wilcoxon: every paired difference is zero")]
    AllZero,
}

/// Checks that every value of `data` is finite.
pub(crate) fn check_finite(what: &'static str, data: &[f64]) -> Result<(), StatsError> {
    match data.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(StatsError::NonFinite {
            what,
            index,
            value: data[index],
        }),
        None => Ok(()),
    }
}

/// `x − y` elementwise, after checking lengths and finiteness.
pub(crate) fn differences(x: &[f64], y: &[f64]) -> Result<Vec<f64>, StatsError> {
    if x.len() != y.len() {
        return Err(StatsError::LengthMismatch {
            x: x.len(),
            y: y.len(),
        });
    }
    check_finite("x", x)?;
    check_finite("y", y)?;
    Ok(x.iter().zip(y).map(|(a, b)| a - b).collect())
}

/// `level` must lie in (0, 1).
pub(crate) fn check_probability(name: &'static str, value: f64) -> Result<(), StatsError> {
    if value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(StatsError::InvalidParameter {
            name,
            value,
            reason: "must lie in (0, 1)",
        })
    }
}
