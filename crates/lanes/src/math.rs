//! The scalar elementary functions of lanes, nn and control, one name for
//! both builds: with the `std` feature each is std's `f64` method (the
//! platform's libm: glibc on Linux, so the std build's bits and speed are
//! those of plain `x.exp()`); without it, the pure-Rust [`libm`] crate's
//! function of the same name, which is what a `#![no_std]` target has.
//!
//! `mul_add` and `sqrt` are correctly rounded in both builds (IEEE 754
//! `fusedMultiplyAdd` and `squareRoot`), so they give the same bits.
//! `exp`, `exp_m1`, `ln`, `ln_1p`, `atanh` are within 1 ulp in both but need not
//! round every argument the same way; the no_std consumer's test
//! (`tests/tests/nostd.rs`) checks that the paper's controller gives the same
//! torques bit for bit in both builds.

/// `a·b + c` rounded once (fused multiply-add); correctly rounded in both
/// builds.
#[inline(always)]
pub fn mul_add(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(feature = "std"))]
    {
        libm::fma(a, b, c)
    }
}

/// `√x` (NaN for `x < 0`); correctly rounded in both builds.
#[inline(always)]
pub fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// `e^x`.
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.exp()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::exp(x)
    }
}

/// `e^x − 1`, accurate for small `|x|`.
#[inline(always)]
pub fn exp_m1(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.exp_m1()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::expm1(x)
    }
}

/// `ln x` (natural logarithm; NaN for `x < 0`, `−∞` at 0).
#[inline(always)]
pub fn ln(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.ln()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::log(x)
    }
}

/// `ln(1 + x)`, accurate for small `|x|`.
#[inline(always)]
pub fn ln_1p(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.ln_1p()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::log1p(x)
    }
}

/// `atanh x = ½ ln((1 + x)/(1 − x))` for `|x| < 1`. std's is
/// `½ ln_1p(2x/(1 − x))`, which loses accuracy for `x < 0`, badly as
/// `x → −1` (measured: 534 ulp off at `x = −0.99986` against 50-digit
/// mpmath, where libm's is correct); std's is kept in the std build so its
/// bits do not change. control uses it only in the reference form
/// `iblf::rho`, not in the step.
#[inline(always)]
pub fn atanh(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.atanh()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::atanh(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn match_libm_where_both_are_correctly_rounded() {
        // fma and sqrt are correctly rounded in std and in libm: the same bits.
        let xs = [0.0, 1e-300, 0.1, 0.5, 2.0, 3.7, 1e10, 1e300];
        for &a in &xs {
            for &b in &xs {
                let c = -a * 0.3;
                assert_eq!(mul_add(a, b, c).to_bits(), libm::fma(a, b, c).to_bits());
            }
            assert_eq!(sqrt(a).to_bits(), libm::sqrt(a).to_bits());
        }
        // fma rounds once: 2^-60 survives, (1 + 2^-30)^2 - 1 would lose it
        let e = 2f64.powi(-30);
        assert_eq!(mul_add(1.0 + e, 1.0 + e, -1.0), 2.0 * e + e * e);
    }

    #[test]
    fn elementary_functions_are_close_to_libm() {
        // both are faithful (< 1 ulp): they differ by at most one ulp
        for i in 1..2000 {
            let x = (i as f64 - 1000.0) * 0.0137;
            let ulp = |a: f64, b: f64| (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs();
            assert!(ulp(exp(x), libm::exp(x)) <= 1, "exp({x})");
            assert!(ulp(exp_m1(x), libm::expm1(x)) <= 1, "expm1({x})");
            if x > -1.0 {
                assert!(ulp(ln_1p(x), libm::log1p(x)) <= 1, "ln_1p({x})");
            }
            if x > 0.0 {
                assert!(ulp(ln(x), libm::log(x)) <= 1, "ln({x})");
            }
            // std's atanh loses a few ulp for x < 0 and more towards −1 (see
            // `atanh`): within 1e-15 relative inside ±0.5
            let u = x / 28.0;
            if u.abs() <= 0.5 {
                let (a, b) = (atanh(u), libm::atanh(u));
                assert!((a - b).abs() <= 1e-15 * a.abs(), "atanh({u}): {a} vs {b}");
            }
        }
    }
}
