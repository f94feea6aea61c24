//! The normal and Student-t distributions: CDF, survival function and
//! quantile. The normal CDF is `erfc(−x/√2)/2` with libm's `erfc` (to ~1
//! ulp; statrs' own is good to ~1e-11 relative only); the Student-t CDF and
//! both inverses come from statrs (the quantiles polished by Newton steps on the CDF
//! so that they invert it to ~1e-14 relative), with typed errors instead of panics.

use statrs::distribution::{ContinuousCDF, Normal, StudentsT};

use crate::error::{StatsError, check_probability};

fn standard_normal() -> Normal {
    Normal::standard()
}

fn student(df: f64) -> Result<StudentsT, StatsError> {
    if df.is_nan() || df <= 0.0 {
        return Err(StatsError::InvalidParameter {
            name: "df",
            value: df,
            reason: "must be > 0",
        });
    }
    StudentsT::new(0.0, 1.0, df).map_err(|_| StatsError::InvalidParameter {
        name: "df",
        value: df,
        reason: "must be > 0",
    })
}

/// The standard normal CDF `Φ(x) = P(Z ≤ x)`; `x = ±∞` gives 1 or 0, NaN
/// gives NaN.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x * std::f64::consts::FRAC_1_SQRT_2)
}

/// The standard normal survival function `1 − Φ(x)`, accurate in the upper
/// tail.
pub fn normal_sf(x: f64) -> f64 {
    0.5 * libm::erfc(x * std::f64::consts::FRAC_1_SQRT_2)
}

/// The standard normal quantile `Φ⁻¹(p)`, `p ∈ (0, 1)`.
///
/// statrs' inverse (through `erfc⁻¹`, good to ~1e-11 relative) is refined
/// by up to 4 Newton steps on [`normal_cdf`] / [`normal_sf`] in the tail that
/// holds `p`.
///
/// # Errors
/// [`StatsError::InvalidParameter`] for `p` outside (0, 1).
pub fn normal_quantile(p: f64) -> Result<f64, StatsError> {
    check_probability("p", p)?;
    let d = standard_normal();
    let mut x = d.inverse_cdf(p);
    for _ in 0..4 {
        let pdf = statrs::distribution::Continuous::pdf(&d, x);
        if pdf.is_nan() || pdf <= 0.0 || !x.is_finite() {
            break;
        }
        let step = if p < 0.5 {
            (normal_cdf(x) - p) / pdf
        } else {
            ((1.0 - p) - normal_sf(x)) / pdf
        };
        x -= step;
        if step.abs() <= 1e-15 * x.abs().max(1.0) {
            break;
        }
    }
    Ok(x)
}

/// The CDF of Student's t with `df > 0` degrees of freedom (real `df`
/// allowed), `P(T ≤ t)`.
///
/// # Errors
/// [`StatsError::InvalidParameter`] for `df ≤ 0` or NaN.
pub fn t_cdf(t: f64, df: f64) -> Result<f64, StatsError> {
    Ok(student(df)?.cdf(t))
}

/// The survival function of Student's t, `P(T > t)`, accurate in the upper
/// tail (a p-value's `P(T > |t|)`).
///
/// # Errors
/// [`StatsError::InvalidParameter`] for `df ≤ 0` or NaN.
pub fn t_sf(t: f64, df: f64) -> Result<f64, StatsError> {
    Ok(student(df)?.sf(t))
}

/// The quantile of Student's t, `t` with `P(T ≤ t) = p`, `p ∈ (0, 1)`.
///
/// statrs' inverse (through the inverse regularised incomplete beta
/// function) is refined by up to 8 Newton steps on the CDF.
///
/// # Errors
/// [`StatsError::InvalidParameter`] for `p` outside (0, 1) or `df ≤ 0`.
pub fn t_quantile(p: f64, df: f64) -> Result<f64, StatsError> {
    check_probability("p", p)?;
    let d = student(df)?;
    let mut t = d.inverse_cdf(p);
    // Newton on the tail that holds p (better conditioned far out).
    for _ in 0..8 {
        let pdf = statrs::distribution::Continuous::pdf(&d, t);
        if pdf.is_nan() || pdf <= 0.0 || !t.is_finite() {
            break;
        }
        let step = if p < 0.5 {
            (d.cdf(t) - p) / pdf
        } else {
            ((1.0 - p) - d.sf(t)) / pdf
        };
        t -= step;
        if step.abs() <= 1e-15 * t.abs().max(1.0) {
            break;
        }
    }
    Ok(t)
}
