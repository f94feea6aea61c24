//! Forward-mode dual numbers `v + d·ε` (`ε² = 0`) for the time derivative
//! `α̇` of a barrier form's virtual control: every input is seeded with its
//! own time derivative (`x1` with `x2`, `x_d` with `ẋ_d`, `ẋ_d` with `ẍ_d`,
//! a bound with its first derivative, a bound's first derivative with its
//! second), so the `d` part of `α` is `dα/dt` along the trajectory, exact to
//! rounding (no step size, no truncation error). The functions of the
//! forms (`ℓ`, `h/x²`, `tan`, `sinc`) carry their analytic derivatives in
//! stable forms near 0.

use core::ops::{Add, Div, Mul, Neg, Sub};

/// A value `v` and its time derivative `d` (units: those of the quantity, and per second).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual {
    /// The value.
    pub v: f64,
    /// Its time derivative.
    pub d: f64,
}

impl Dual {
    /// `v + d ε`.
    #[inline]
    pub const fn new(v: f64, d: f64) -> Self {
        Self { v, d }
    }

    /// A constant (`d = 0`).
    #[inline]
    pub const fn cst(v: f64) -> Self {
        Self { v, d: 0.0 }
    }

    /// `f(self)` for a scalar function with value `f` and derivative `df` at `self.v`.
    #[inline]
    pub fn chain(self, f: f64, df: f64) -> Self {
        Self {
            v: f,
            d: df * self.d,
        }
    }

    /// `1/self`.
    #[inline]
    pub fn recip(self) -> Self {
        let r = 1.0 / self.v;
        self.chain(r, -r * r)
    }

    /// `self · c` for a constant `c`.
    #[inline]
    pub fn scale(self, c: f64) -> Self {
        Self {
            v: self.v * c,
            d: self.d * c,
        }
    }

    /// `√self` (`self > 0`).
    #[inline]
    pub fn sqrt(self) -> Self {
        let s = libm::sqrt(self.v);
        self.chain(s, 0.5 / s)
    }
}

impl Add for Dual {
    type Output = Dual;
    #[inline]
    fn add(self, o: Dual) -> Dual {
        Dual::new(self.v + o.v, self.d + o.d)
    }
}

impl Sub for Dual {
    type Output = Dual;
    #[inline]
    fn sub(self, o: Dual) -> Dual {
        Dual::new(self.v - o.v, self.d - o.d)
    }
}

impl Neg for Dual {
    type Output = Dual;
    #[inline]
    fn neg(self) -> Dual {
        Dual::new(-self.v, -self.d)
    }
}

impl Mul for Dual {
    type Output = Dual;
    #[inline]
    fn mul(self, o: Dual) -> Dual {
        Dual::new(self.v * o.v, self.d * o.v + self.v * o.d)
    }
}

impl Div for Dual {
    type Output = Dual;
    #[inline]
    fn div(self, o: Dual) -> Dual {
        let q = self.v / o.v;
        Dual::new(q, (self.d - q * o.d) / o.v)
    }
}

impl Mul<f64> for Dual {
    type Output = Dual;
    #[inline]
    fn mul(self, c: f64) -> Dual {
        self.scale(c)
    }
}

/// `(ℓ(x), ℓ′(x))` with `ℓ = ln(1 + x)/x` (`ℓ(0) = 1`), `ℓ′ = −½ + x φ(x)`
/// from [`crate::iblf`]'s parts (no cancellation near 0). `x > −1`.
#[inline]
pub(crate) fn ell(x: f64) -> (f64, f64) {
    let (l, _, phi) = crate::iblf::log1p_parts(x);
    (l, -0.5 + x * phi)
}

/// `(η(x), η′(x))` with `η = (x − ln(1 + x))/x²` (`η(0) = ½`). Inside the
/// polynomials' radius the value is their `h/x²` and the derivative the
/// derivative of that degree-19 polynomial; outside,
/// `η′ = (1/(1 + x) − 2η)/x`. `x > −1`.
#[inline]
pub(crate) fn eta(x: f64) -> (f64, f64) {
    use crate::log1p_poly::LOG1P_POLY as C;
    if x.abs() < crate::iblf::SERIES_RADIUS {
        let mut v = C[19][1];
        let mut dv = 19.0 * C[19][1];
        for k in (0..19).rev() {
            v = v * x + C[k][1];
            if k >= 1 {
                dv = dv * x + k as f64 * C[k][1];
            }
        }
        (v, dv)
    } else {
        let l = lanes::math::ln_1p(x);
        let e = (x - l) / (x * x);
        (e, (1.0 / (1.0 + x) - 2.0 * e) / x)
    }
}

/// `(sinc x, sinc′ x)`, `sinc x = sin x / x` (1 at 0), with the Taylor
/// series for `|x| < 0.1` (truncation below 1e−17).
#[inline]
pub(crate) fn sinc(x: f64) -> (f64, f64) {
    if x.abs() < 0.1 {
        let x2 = x * x;
        let v = 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0)));
        // d/dx: −x/3 + x³/30 − x⁵/840 + x⁷/45360
        let d = -x / 3.0 * (1.0 - x2 / 10.0 * (1.0 - x2 / 28.0 * (1.0 - x2 / 54.0)));
        (v, d)
    } else {
        let (s, c) = (libm::sin(x), libm::cos(x));
        (s / x, (c - s / x) / x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fd(f: impl Fn(f64) -> f64, x: f64) -> f64 {
        let h = 1e-6 * (1.0 + x.abs());
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    /// The derivatives of ℓ, η and sinc against central differences of their
    /// values (step 1e−6: truncation ~1e−12, rounding ~1e−10 on O(1) values)
    /// on both sides of the series radii, and η against its definition away from 0.
    #[test]
    fn special_functions_and_their_derivatives() {
        for &x in &[
            -0.9, -0.5, -0.26, -0.2, -0.05, -1e-3, 1e-4, 0.03, 0.24, 0.3, 1.0, 4.0,
        ] {
            let (_, d) = ell(x);
            assert!((d - fd(|y| ell(y).0, x)).abs() < 1e-8, "ℓ′({x})");
            let (e, d) = eta(x);
            assert!((d - fd(|y| eta(y).0, x)).abs() < 1e-8, "η′({x}): {d}");
            if x.abs() > 1e-2 {
                let want = (x - x.ln_1p()) / (x * x);
                assert!((e - want).abs() < 1e-12 * want.abs(), "η({x})");
            }
            let (_, d) = sinc(x);
            assert!((d - fd(|y| sinc(y).0, x)).abs() < 1e-8, "sinc′({x})");
        }
        let (s, _) = sinc(0.05);
        assert!((s - 0.05f64.sin() / 0.05).abs() < 1e-16);
    }

    #[test]
    fn dual_arithmetic_is_the_product_and_quotient_rules() {
        let a = Dual::new(2.0, 3.0);
        let b = Dual::new(5.0, -1.0);
        assert_eq!(a * b, Dual::new(10.0, 3.0 * 5.0 - 2.0));
        let q = a / b;
        assert!((q.d - (3.0 * 5.0 + 2.0) / 25.0).abs() < 1e-15);
        assert_eq!(a.recip().d, -3.0 / 4.0);
    }
}
