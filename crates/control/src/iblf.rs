//! Integral barrier Lyapunov function (iBLF) of §3.1, per joint: `V1` (7),
//! `ρ` (9)/(10), their partial derivatives, the limit (22) and the bounds of
//! Properties 2–3.
//!
//! All functions take one joint's scalars: the tracking error `e = x1 − x_d`
//! (rad), the reference `x_d` (rad) and the barrier `k = k_a > 0` (rad), with
//! `x1 = e + x_d`. They are defined inside the barrier, `|x_d| < k` and
//! `|x1| < k`; outside it the results are meaningless (∞ or NaN) — the
//! controller checks the barrier before calling them.
//!
//! # Closed forms used (derived here, checked against quadrature in the tests)
//!
//! Write `g(s) = k²/(k² − s²)` and `a = k − x_d > 0`, `b = k + x_d > 0`, so
//! that `k² − (σ + x_d)² = (a − σ)(b + σ)`. Partial fractions give
//! `g(σ + x_d) = (k/2)[1/(a − σ) + 1/(b + σ)]` and
//! `σ g(σ + x_d) = (k/2)[a/(a − σ) − b/(b + σ)]`. With `p = −e/a`, `r = e/b`
//! (both `> −1` inside the barrier), `h(x) = x − ln(1 + x) ≥ 0` and
//! `ℓ(x) = ln(1 + x)/x`:
//!
//! * `V1 = (k/2)[a·h(p) + b·h(r)]` — a sum of two non-negative terms, so it
//!   has no cancellation at small `e` (the textbook form
//!   `(k²/2)ln((k² − x_d²)/(k² − x1²)) − k·x_d[atanh(x1/k) − atanh(x_d/k)]`
//!   cancels to O(e²) from O(e) terms);
//! * `ρ = (k/2)[ℓ(p)/a + ℓ(r)/b]`, equal to the stable form of NOTES.md,
//!   `ρ = k²/(k² − x1·x_d) · atanh(u)/u`, `u = e·k/(k² − x1·x_d)` ([`rho`]);
//! * `∂ρ/∂e = (g(x1) − ρ)/e = (k/2)[ℓ′(r)/b² − ℓ′(p)/a²]`
//!   `= (k/2)[2k x_d/(a²b²) + e(φ(r)/b³ + φ(p)/a³)]`, `φ(x) = (ℓ′(x) + ½)/x > 0`,
//!   limit `k² x_d/(k² − x_d²)²` at `e = 0`;
//! * `∂ρ/∂x_d` (at fixed `e`) `= (g(x1) − g(x_d))/e = k²(e + 2x_d)/((k² − x1²)(k² − x_d²))`.
//!
//! Near `x = 0` (`|x| <` [`SERIES_RADIUS`]), `h/x²`, `ℓ` and `φ` are
//! evaluated from fixed polynomials of degree 19 (near-minimax, within 2 ulp;
//! `scripts/log1p_parts_poly.py`); elsewhere from `ln_1p`.

use lanes::math;

/// `|x|` below which `h`, `ℓ`, `φ` use their polynomials instead of `ln_1p`.
pub const SERIES_RADIUS: f64 = 0.25;

/// `|u|` below which `atanh(u)/u` uses its Taylor series `1 + u²/3 + u⁴/5 + u⁶/7 + u⁸/9`
/// (truncation error below `u¹⁰/11 < 1e−20`).
pub const ATANH_SERIES_RADIUS: f64 = 1e-2;

/// `(ℓ(x), h(x), φ(x))` with `ℓ = ln(1+x)/x`, `h = x − ln(1+x)` and
/// `φ = (ℓ′(x) + ½)/x` (so `ℓ′ = −½ + x φ`), for `x > −1`.
///
/// `ℓ > 0`, `h ≥ 0` and `φ > 0` (ℓ is convex), which is what makes the
/// combinations below free of cancellation. Inside [`SERIES_RADIUS`]:
/// [`poly_parts`] (within 2 ulp); outside it: from `ln_1p`.
#[inline]
pub(crate) fn log1p_parts(x: f64) -> (f64, f64, f64) {
    log1p_parts_with(x, math::ln_1p)
}

/// [`log1p_parts`] with `ln_1p` for `ln(1 + x)` outside the polynomials.
#[inline(always)]
fn log1p_parts_with(x: f64, ln_1p: impl Fn(f64) -> f64) -> (f64, f64, f64) {
    if x.abs() < SERIES_RADIUS {
        let [ell, hs, phi] = poly_parts(x);
        (ell, x * x * hs, phi)
    } else {
        let l = ln_1p(x);
        let ell = l / x;
        let dl = (1.0 / (1.0 + x) - ell) / x;
        (ell, x - l, (dl + 0.5) / x)
    }
}

/// `[ℓ(x), h(x)/x², φ(x)]` for `|x| < SERIES_RADIUS` from their degree-19
/// polynomials ([`LOG1P_POLY`](crate::log1p_poly::LOG1P_POLY): the
/// interpolants at the Chebyshev nodes of `[−¼, ¼]`, generated and checked
/// by `scripts/log1p_parts_poly.py`). The three functions are analytic
/// there and near 1, ½, ⅔, so a fixed polynomial is accurate to a relative
/// 1e−17 before rounding: within 2 ulp of the 60-digit series in f64 (the
/// Taylor series summed term by term was within 4.9 ulp, with a term count
/// that depends on `x`, a loop exit that mispredicts when it changes).
///
/// Evaluated as four Horner chains in `x⁴` (`q_k = Σ_m c_{4m+k} x^{4m}`),
/// then `(q0 + x q1) + x²(q2 + x q3)`, every step a fused multiply-add; the
/// same steps on four lanes in [`poly_parts_simd`], bit for bit.
#[inline(always)]
pub(crate) fn poly_parts(x: f64) -> [f64; 3] {
    use crate::log1p_poly::LOG1P_POLY as C;
    let x2 = x * x;
    let x4 = x2 * x2;
    let mut out = [0.0; 3];
    for (i, o) in out.iter_mut().enumerate() {
        let mut q = [0.0f64; 4];
        for (k, qk) in q.iter_mut().enumerate() {
            let mut acc = C[16 + k][i];
            for m in (0..4).rev() {
                acc = math::mul_add(acc, x4, C[4 * m + k][i]);
            }
            *qk = acc;
        }
        let lo = math::mul_add(x, q[1], q[0]);
        let hi = math::mul_add(x, q[3], q[2]);
        *o = math::mul_add(x2, hi, lo);
    }
    out
}

/// [`poly_parts`] of four lanes `x` (`S::F64_LANES == 4`, AVX2): the same
/// steps in every lane, bit for bit. Twelve independent Horner chains of four
/// fused multiply-adds, no branch.
#[inline(always)]
pub(crate) fn poly_parts_simd<S: pulp::Simd>(simd: S, x: S::f64s) -> [S::f64s; 3] {
    use crate::log1p_poly::LOG1P_POLY as C;
    debug_assert_eq!(S::F64_LANES, 4);
    // (no closures around the `simd` calls: a closure does not inherit the
    // AVX2 context of `pulp`'s dispatch, and its intrinsics would not inline)
    let x2 = simd.mul_f64s(x, x);
    let x4 = simd.mul_f64s(x2, x2);
    let mut out = [x; 3];
    for (i, o) in out.iter_mut().enumerate() {
        let mut q = [x; 4];
        for (k, qk) in q.iter_mut().enumerate() {
            let mut acc = simd.splat_f64s(C[16 + k][i]);
            for m in (0..4).rev() {
                acc = simd.mul_add_f64s(acc, x4, simd.splat_f64s(C[4 * m + k][i]));
            }
            *qk = acc;
        }
        let lo = simd.mul_add_f64s(x, q[1], q[0]);
        let hi = simd.mul_add_f64s(x, q[3], q[2]);
        *o = simd.mul_add_f64s(x2, hi, lo);
    }
    out
}

/// [`log1p_parts`] of every entry of `xs` into `out` (same length).
#[inline(always)]
///
/// With `libm`, `ln(1 + x)` outside the polynomials is `libm::log1p` in the
/// std build too (the no_std build's function: [`crate::IblfController::use_portable_path`]).
pub(crate) fn log1p_parts_batch(xs: &[f64], out: &mut [(f64, f64, f64)], libm: bool) {
    debug_assert_eq!(xs.len(), out.len());
    if libm {
        for (o, &x) in out.iter_mut().zip(xs) {
            *o = log1p_parts_with(x, libm::log1p);
        }
    } else {
        for (o, &x) in out.iter_mut().zip(xs) {
            *o = log1p_parts(x);
        }
    }
}

/// `∂ρ/∂e` from the parts at `p = −e/a`, `r = e/b` (`ia = 1/a`, `ib = 1/b`):
/// `(k/2)[ℓ′(r)/b² − ℓ′(p)/a²] = (k/2)[2k x_d/(a²b²) + e(φ(r)/b³ + φ(p)/a³)]`,
/// a sum of terms with the signs of `x_d` and `e` (no cancellation at small e).
#[inline]
fn drho_de_from_parts(e: f64, xd: f64, ka: f64, ia: f64, ib: f64, phi_p: f64, phi_r: f64) -> f64 {
    let (ia2, ib2) = (ia * ia, ib * ib);
    0.5 * ka * (2.0 * ka * xd * ia2 * ib2 + e * (phi_r * ib2 * ib + phi_p * ia2 * ia))
}

/// `g(x1) = k²/(k² − x1²)`, the barrier gain multiplying `e_i` in (8), (12), (15).
#[inline]
pub fn barrier_gain(x1: f64, ka: f64) -> f64 {
    ka * ka / ((ka - x1) * (ka + x1))
}

/// Integrand of (7), `p(σ, x_d) = σ k²/(k² − (σ + x_d)²)` (proof of Property 2).
#[inline]
pub fn v1_integrand(sigma: f64, xd: f64, ka: f64) -> f64 {
    sigma * barrier_gain(sigma + xd, ka)
}

/// `∂p/∂σ = k²(k² + σ² − x_d²)/(k² − (σ + x_d)²)²` — the correct form of (18).
///
/// The printed (18) reads `(k² + σ² − x_d²)/(k² − (σ + x_d)²)`: it misses the
/// positive factor `k²/(k² − (σ + x_d)²)` (the sign argument of Property 2 is
/// unaffected). See [`dp_dsigma_printed`].
#[inline]
pub fn dp_dsigma(sigma: f64, xd: f64, ka: f64) -> f64 {
    let s = sigma + xd;
    let d = (ka - s) * (ka + s);
    ka * ka * (ka * ka + sigma * sigma - xd * xd) / (d * d)
}

/// The printed (18), `(k² + σ² − x_d²)/(k² − (σ + x_d)²)` — kept to document the
/// misprint; it is *not* `∂p/∂σ` (use [`dp_dsigma`]).
#[inline]
pub fn dp_dsigma_printed(sigma: f64, xd: f64, ka: f64) -> f64 {
    let s = sigma + xd;
    (ka * ka + sigma * sigma - xd * xd) / ((ka - s) * (ka + s))
}

/// `V1` of one joint, eq. (7): `∫_0^e σ k²/(k² − (σ + x_d)²) dσ` in closed form
/// (module docs), exact to rounding inside the barrier. Units: rad².
#[inline]
pub fn v1(e: f64, xd: f64, ka: f64) -> f64 {
    let a = ka - xd;
    let b = ka + xd;
    let (_, hp, _) = log1p_parts(-e / a);
    let (_, hr, _) = log1p_parts(e / b);
    0.5 * ka * (a * hp + b * hr)
}

/// Right-hand side of Property 2 (17) for one joint: `k² e²/(k² − x1²)`.
#[inline]
pub fn v1_upper_bound_17(e: f64, xd: f64, ka: f64) -> f64 {
    e * e * barrier_gain(e + xd, ka)
}

/// `atanh(u)/u`, with the series near `u = 0` (value 1 there). `|u| < 1`.
#[inline]
pub fn atanh_over_u(u: f64) -> f64 {
    if u.abs() < ATANH_SERIES_RADIUS {
        let u2 = u * u;
        1.0 + u2 * (1.0 / 3.0 + u2 * (1.0 / 5.0 + u2 * (1.0 / 7.0 + u2 / 9.0)))
    } else {
        math::atanh(u) / u
    }
}

/// `ρ` of eq. (9) in the stable form of NOTES.md:
/// `ρ = k²/(k² − x1·x_d) · atanh(u)/u`, `u = e·k/(k² − x1·x_d)`, `x1 = e + x_d`.
///
/// Equal to the integral (9) to rounding everywhere inside the barrier,
/// including `e = 0`, where it gives the limit (22).
#[inline]
pub fn rho(e: f64, xd: f64, ka: f64) -> f64 {
    let x1 = e + xd;
    // k² − x1·x_d = ½[(k² − x1²) + (k² − x_d²) + e²]: three non-negative terms
    let den = 0.5 * ((ka - x1) * (ka + x1) + (ka - xd) * (ka + xd) + e * e);
    ka * ka / den * atanh_over_u(e * ka / den)
}

/// `ρ` as printed in (10): `(k/(2e)) ln[(k + x1)(k − x_d)/((k − x1)(k + x_d))]`.
///
/// **Numerically unstable** as `e → 0` (the log of a ratio near 1 divided by
/// `e`; relative error ≈ 1e−4 at `e = 1e−12`) and undefined at `e = 0`
/// (returns NaN there). Kept for the agreement test; use [`rho`].
#[inline]
pub fn rho_printed(e: f64, xd: f64, ka: f64) -> f64 {
    let x1 = e + xd;
    ka / (2.0 * e) * math::ln(((ka + x1) * (ka - xd)) / ((ka - x1) * (ka + xd)))
}

/// The limit (22): `lim_{e→0} ρ = k²/(k² − x_d²)` (Property 4).
#[inline]
pub fn rho_limit(xd: f64, ka: f64) -> f64 {
    barrier_gain(xd, ka)
}

/// `∂ρ/∂e` at fixed `x_d`: `(g(x1) − ρ)/e`, with limit `k² x_d/(k² − x_d²)²` at
/// `e = 0`. Evaluated as `(k/2)[2k x_d/(a²b²) + e(φ(e/b)/b³ + φ(−e/a)/a³)]`
/// with `φ(x) = (ℓ′(x) + ½)/x > 0` (series near 0) — the same quantity as
/// `(k/2)[ℓ′(e/b)/b² − ℓ′(−e/a)/a²]`, without the cancellation of the quotient
/// form or of that difference.
#[inline]
pub fn drho_de(e: f64, xd: f64, ka: f64) -> f64 {
    let (ia, ib) = (1.0 / (ka - xd), 1.0 / (ka + xd));
    let (_, _, phi_p) = log1p_parts(-e * ia);
    let (_, _, phi_r) = log1p_parts(e * ib);
    drho_de_from_parts(e, xd, ka, ia, ib, phi_p, phi_r)
}

/// `∂ρ/∂x_d` at fixed `e` (so `x1 = e + x_d` moves with `x_d`):
/// `k²(e + 2x_d)/((k² − x1²)(k² − x_d²))` — NOTES.md's formula, verified
/// against finite differences of [`rho`] in the tests.
#[inline]
pub fn drho_dxd(e: f64, xd: f64, ka: f64) -> f64 {
    let x1 = e + xd;
    ka * ka * (e + 2.0 * xd) / ((ka - x1) * (ka + x1) * (ka - xd) * (ka + xd))
}

/// Everything the controller needs from the iBLF for one joint, computed with
/// two `ln_1p` evaluations (see the module docs for the formulas).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointTerms {
    /// `V1` contribution (7), rad².
    pub v1: f64,
    /// `ρ` (9).
    pub rho: f64,
    /// `∂ρ/∂e` (1/rad).
    pub drho_de: f64,
    /// `∂ρ/∂x_d` at fixed `e` (1/rad).
    pub drho_dxd: f64,
    /// `g(x1) = k²/(k² − x1²)`.
    pub g: f64,
}

impl JointTerms {
    /// Evaluates the terms at `(e, x_d)` for barrier `k_a`; requires
    /// `|x_d| < k_a`, `|e + x_d| < k_a`.
    #[inline]
    pub fn new(e: f64, xd: f64, ka: f64) -> Self {
        let (ia, ib) = Self::inverses(xd, ka);
        let (p, r) = Self::arguments(e, ia, ib);
        Self::from_parts(e, xd, ka, (ia, ib), log1p_parts(p), log1p_parts(r))
    }

    /// `(1/a, 1/b) = (1/(k_a − x_d), 1/(k_a + x_d))`.
    #[inline(always)]
    pub(crate) fn inverses(xd: f64, ka: f64) -> (f64, f64) {
        (1.0 / (ka - xd), 1.0 / (ka + xd))
    }

    /// The arguments `(p, r) = (−e/a, e/b)` of the two `ln(1 + x)` parts.
    #[inline(always)]
    pub(crate) fn arguments(e: f64, ia: f64, ib: f64) -> (f64, f64) {
        (-e * ia, e * ib)
    }

    /// [`new`](Self::new) from the inverses of [`inverses`](Self::inverses)
    /// and the [`log1p_parts`] at the [`arguments`](Self::arguments) (so a
    /// controller can evaluate the parts of all joints in one batch).
    #[inline(always)]
    pub(crate) fn from_parts(
        e: f64,
        xd: f64,
        ka: f64,
        (ia, ib): (f64, f64),
        (lp, hp, phi_p): (f64, f64, f64),
        (lr, hr, phi_r): (f64, f64, f64),
    ) -> Self {
        let (a, b) = (ka - xd, ka + xd);
        let hk = 0.5 * ka;
        let g = barrier_gain(e + xd, ka);
        Self {
            v1: hk * (a * hp + b * hr),
            rho: hk * (lp * ia + lr * ib),
            drho_de: drho_de_from_parts(e, xd, ka, ia, ib, phi_p, phi_r),
            // k²(e + 2x_d)/((k² − x1²)(k² − x_d²)) = (e + 2x_d)·g(x1)/((k − x_d)(k + x_d))
            drho_dxd: (e + 2.0 * xd) * g * ia * ib,
            g,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The polynomials and `log1p_parts` against the 60-digit series
    /// (mpmath, rounded to f64; `scripts/log1p_parts_poly.py` writes the
    /// table) at 240 arguments inside the polynomials' radius, `±0`,
    /// denormals, tiny and largest arguments included: `ℓ`, `h/x²`, `φ`
    /// within 3 ulp each (the script measures ≤ 1.93 ulp against the exact
    /// values; the Taylor sum of earlier versions reached 4.9 ulp, so the
    /// bound is not loose), and `h` itself within 4 ulp of `x²` times the
    /// table's `h/x²` wherever that product is a normal number.
    #[test]
    fn parts_match_the_60_digit_golden_values() {
        let table = include_str!("../tests/data/log1p_parts_golden.csv");
        let ulps = |got: f64, want: f64| (got - want).abs() / (want.next_up() - want).abs();
        let mut rows = 0;
        for line in table.lines().filter(|l| !l.starts_with('#')) {
            let v: Vec<f64> = line.split(',').map(|t| t.trim().parse().unwrap()).collect();
            let [x, ell, hs, phi] = v[..] else {
                panic!("row {line}")
            };
            let p = poly_parts(x);
            for (k, want) in [ell, hs, phi].into_iter().enumerate() {
                let err = ulps(p[k], want);
                assert!(
                    err <= 3.0,
                    "part {k} at x = {x:e}: {} vs {want} ({err} ulp)",
                    p[k]
                );
            }
            let (l, h, f) = log1p_parts(x);
            assert!(
                ulps(l, ell) <= 3.0 && ulps(f, phi) <= 3.0,
                "ℓ, φ at x = {x:e}"
            );
            let h_want = x * x * hs;
            if h_want >= f64::MIN_POSITIVE {
                let err = ulps(h, h_want);
                assert!(err <= 4.0, "h at x = {x:e}: {h} vs {h_want} ({err} ulp)");
            }
            rows += 1;
        }
        assert_eq!(rows, 240);
    }

    /// The four-lane polynomials (AVX2, where the CPU has it) are the scalar
    /// ones bit for bit, lane by lane, and `log1p_parts_batch` is
    /// `log1p_parts` entry by entry.
    #[test]
    fn lanes_and_batch_are_the_scalar_parts_bit_for_bit() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let below = SERIES_RADIUS.next_down();
        let pool = [
            0.0, -0.0, 1e-300, 5e-324, -2.2e-308, below, -below, 1e-9, -0.125,
        ];
        for case in 0..4000 {
            let xs: [f64; 4] = std::array::from_fn(|i| match (case + i) % 3 {
                0 => pool[rng.random_range(0..pool.len())],
                1 => rng.random_range(-below..below),
                _ => {
                    let mag = 10f64.powf(rng.random_range(-20.0..below.log10()));
                    if rng.random_bool(0.5) { mag } else { -mag }
                }
            });
            let scalar = xs.map(poly_parts);
            #[cfg(target_arch = "x86_64")]
            if let Some(v3) = pulp::x86::V3::try_new() {
                use pulp::bytemuck::cast;
                let lanes: [[f64; 4]; 3] = v3.vectorize(|| poly_parts_simd(v3, cast(xs))).map(cast);
                for i in 0..4 {
                    for k in 0..3 {
                        assert_eq!(lanes[k][i].to_bits(), scalar[i][k].to_bits(), "{xs:?}");
                    }
                }
            }
            let mut out = [(0.0, 0.0, 0.0); 4];
            log1p_parts_batch(&xs, &mut out, false);
            assert_eq!(out, xs.map(log1p_parts));
            // with libm: the same parts but for ln(1 + x), which is libm's
            log1p_parts_batch(&xs, &mut out, true);
            assert_eq!(out, xs.map(|x| log1p_parts_with(x, libm::log1p)));
        }
    }
}
