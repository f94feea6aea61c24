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
//! Near `x = 0`, `h`, `ℓ` and `φ` are evaluated from their Taylor series
//! (radius [`SERIES_RADIUS`]); elsewhere from `ln_1p`.

/// `|x|` below which `h`, `ℓ`, `φ` use their Taylor series instead of `ln_1p`.
pub const SERIES_RADIUS: f64 = 0.25;

/// `|u|` below which `atanh(u)/u` uses its Taylor series `1 + u²/3 + u⁴/5 + u⁶/7 + u⁸/9`
/// (truncation error below `u¹⁰/11 < 1e−20`).
pub const ATANH_SERIES_RADIUS: f64 = 1e-2;

/// Number of tabulated Taylor coefficients (enough for `|x| < SERIES_RADIUS`:
/// `0.25^40 < 1e−24`).
const SERIES_LEN: usize = 40;

/// `[1/(n+1), 1/(n+2), (n+2)/(n+3)]` for `n = 0..SERIES_LEN`.
const SERIES_COEF: [[f64; 3]; SERIES_LEN] = {
    let mut c = [[0.0; 3]; SERIES_LEN];
    let mut n = 0;
    while n < SERIES_LEN {
        let m = n as f64;
        c[n] = [1.0 / (m + 1.0), 1.0 / (m + 2.0), (m + 2.0) / (m + 3.0)];
        n += 1;
    }
    c
};

/// `(ℓ(x), h(x), φ(x))` with `ℓ = ln(1+x)/x`, `h = x − ln(1+x)` and
/// `φ = (ℓ′(x) + ½)/x` (so `ℓ′ = −½ + x φ`), for `x > −1`.
///
/// `ℓ > 0`, `h ≥ 0` and `φ > 0` (ℓ is convex), which is what makes the
/// combinations below free of cancellation.
#[inline]
pub(crate) fn log1p_parts(x: f64) -> (f64, f64, f64) {
    if x.abs() < SERIES_RADIUS {
        // ℓ = Σ_{n≥0} (−x)^n/(n+1); h = x² Σ_{n≥0} (−x)^n/(n+2);
        // φ = Σ_{n≥0} (n+2)/(n+3) (−x)^n.
        // Summed until (−x)^n < 1e−17 (the coefficients are ≤ 1, the sums ≈ 1, ½, ⅔).
        let mut ell = 0.0;
        let mut hs = 0.0;
        let mut phi = 0.0;
        let mut t = 1.0; // (−x)^n
        for c in &SERIES_COEF {
            ell += t * c[0];
            hs += t * c[1];
            phi += t * c[2];
            t *= -x;
            if t.abs() < 1e-17 {
                break;
            }
        }
        (ell, x * x * hs, phi)
    } else {
        let l = x.ln_1p();
        let ell = l / x;
        let dl = (1.0 / (1.0 + x) - ell) / x;
        (ell, x - l, (dl + 0.5) / x)
    }
}

/// Largest number of four-lane vectors whose series [`log1p_parts_batch`]
/// and [`series_sums_simd`] sum side by side (16 arguments: the 2n of n ≤ 8
/// joints in one loop).
pub(crate) const SERIES_VECTORS: usize = 4;

/// The scalar loop's exit: it stops once `|(−x)ⁿ| < SERIES_TINY`.
const SERIES_TINY: f64 = 1e-17;

/// [`log1p_parts`] of every entry of `xs` into `out` (same length), bit for
/// bit the same values, with the series of up to `4·SERIES_VECTORS` entries
/// summed side by side in one loop.
///
/// The scalar loop adds term `n`, `(−x)ⁿ·c_n`, and stops once
/// `|(−x)ⁿ⁺¹| < 1e-17`. The batch adds every term of every lane,
/// unconditionally, until the lane with the largest `|x|` stops; a lane that
/// would have stopped earlier adds a few more terms, each of magnitude
/// `< 1e-17` (`|(−x)ⁿ|` rounded never increases with `n` as `|x| < 1`, and
/// `c_n ≤ 1`), and those leave its sums unchanged bit for bit: for
/// `|x| < 1/4` the sums are `ℓ ∈ (0.89, 1.16)`, `h/x² ∈ (0.42, 0.61)`,
/// `φ ∈ (0.51, 0.93)`, where adjacent doubles are at least `2⁻⁵⁴ ≈ 5.6e-17`
/// apart, so adding less than half of that (`2.8e-17`) rounds back to the
/// same sum. The largest `|x|` has the largest `|(−x)ⁿ|` at every `n`
/// (rounding is monotone), so its lane runs exactly the scalar loop's terms
/// and stops last. Each vector's data chain is then one multiplication per
/// term, with no compare or mask on it. Entries with `|x| ≥ SERIES_RADIUS`
/// (and unused lanes) start at `(−x)⁰ = 0`, sum zeros and take the `ln_1p`
/// branch of [`log1p_parts`].
#[inline(always)]
pub(crate) fn log1p_parts_batch(xs: &[f64], out: &mut [(f64, f64, f64)]) {
    debug_assert_eq!(xs.len(), out.len());
    let group = 4 * SERIES_VECTORS;
    for (xc, oc) in xs.chunks(group).zip(out.chunks_mut(group)) {
        match xc.len().div_ceil(4) {
            1 => series_group::<1>(xc, oc),
            2 => series_group::<2>(xc, oc),
            3 => series_group::<3>(xc, oc),
            _ => series_group::<SERIES_VECTORS>(xc, oc),
        }
    }
}

/// `(x, (−x)⁰)` per lane of `V` four-lane vectors for up to `4V` entries:
/// `(x, 1)` inside the series radius, `(0, 0)` outside it and in unused lanes.
#[inline(always)]
fn series_lanes<const V: usize>(xs: &[f64]) -> ([[f64; 4]; V], [[f64; 4]; V]) {
    let (mut x, mut t) = ([[0.0f64; 4]; V], [[0.0f64; 4]; V]);
    for (i, &v) in xs.iter().enumerate() {
        if v.abs() < SERIES_RADIUS {
            x[i / 4][i % 4] = v;
            t[i / 4][i % 4] = 1.0;
        }
    }
    (x, t)
}

/// Writes [`log1p_parts`] of `xs` (up to `4V` entries) from the series sums
/// `(ℓ, h/x², φ)` of their lanes, or `ln_1p` outside the series radius.
#[inline(always)]
fn series_finish<const V: usize>(
    xs: &[f64],
    sums: &[[[f64; 4]; V]; 3],
    out: &mut [(f64, f64, f64)],
) {
    for (i, (o, &v)) in out.iter_mut().zip(xs).enumerate() {
        let (j, k) = (i / 4, i % 4);
        *o = if v.abs() < SERIES_RADIUS {
            (sums[0][j][k], v * v * sums[1][j][k], sums[2][j][k])
        } else {
            log1p_parts(v)
        };
    }
}

/// One group of [`log1p_parts_batch`] (up to `4V` entries), portable.
#[inline(always)]
fn series_group<const V: usize>(xs: &[f64], out: &mut [(f64, f64, f64)]) {
    let (x, mut t) = series_lanes::<V>(xs);
    let mut sums = [[[0.0f64; 4]; V]; 3]; // ℓ, h/x², φ
    let x_max = x.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut t_max = 1.0; // |(−x_max)ⁿ|
    for c in &SERIES_COEF {
        for j in 0..V {
            for k in 0..4 {
                sums[0][j][k] += t[j][k] * c[0];
                sums[1][j][k] += t[j][k] * c[1];
                sums[2][j][k] += t[j][k] * c[2];
                t[j][k] *= -x[j][k];
            }
        }
        t_max *= x_max;
        if t_max < SERIES_TINY {
            break;
        }
    }
    series_finish::<V>(xs, &sums, out);
}

/// The series sums `(ℓ, h/x², φ)` of [`log1p_parts`] for `V` four-lane
/// vectors of arguments `x` (`S::F64_LANES == 4`, AVX2) with start terms
/// `t0` (`1` in a lane inside the series radius, `0` elsewhere, where `x`
/// must be 0 too): the loop of [`log1p_parts_batch`] (the rounding argument
/// is there), bit for bit. Per vector and term: one multiplication on the
/// `(−x)ⁿ` chain and three products added to the sums; the exit is a scalar
/// chain of its own, `|x_max|ⁿ`.
#[inline(always)]
pub(crate) fn series_sums_simd<S: pulp::Simd, const V: usize>(
    simd: S,
    x: [S::f64s; V],
    t0: [S::f64s; V],
) -> [[S::f64s; V]; 3] {
    debug_assert_eq!(S::F64_LANES, 4);
    let zero = simd.splat_f64s(0.0);
    // (no closures around the `simd` calls: a closure does not inherit the
    // AVX2 context of `pulp`'s dispatch, and its intrinsics would not inline)
    let mut neg_x = [zero; V];
    let mut x_max = 0.0f64;
    for j in 0..V {
        neg_x[j] = simd.neg_f64s(x[j]);
        x_max = x_max.max(simd.reduce_max_f64s(simd.abs_f64s(x[j])));
    }
    let mut t = t0;
    let mut t_max = 1.0; // |(−x_max)ⁿ|
    let mut sums = [[zero; V]; 3];
    for cs in &SERIES_COEF {
        let c = [
            simd.splat_f64s(cs[0]),
            simd.splat_f64s(cs[1]),
            simd.splat_f64s(cs[2]),
        ];
        for j in 0..V {
            for i in 0..3 {
                sums[i][j] = simd.add_f64s(sums[i][j], simd.mul_f64s(t[j], c[i]));
            }
            t[j] = simd.mul_f64s(t[j], neg_x[j]);
        }
        t_max *= x_max;
        if t_max < SERIES_TINY {
            break;
        }
    }
    sums
}

/// [`log1p_parts_batch`] with explicit four-lane vectors (`S::F64_LANES ==
/// 4`, AVX2; [`series_sums_simd`]): the same lanes and operations, bit for
/// bit.
#[cfg(test)]
#[inline(always)]
pub(crate) fn log1p_parts_batch_simd<S: pulp::Simd>(
    simd: S,
    xs: &[f64],
    out: &mut [(f64, f64, f64)],
) {
    debug_assert_eq!(xs.len(), out.len());
    let group = 4 * SERIES_VECTORS;
    for (xc, oc) in xs.chunks(group).zip(out.chunks_mut(group)) {
        match xc.len().div_ceil(4) {
            1 => series_group_simd::<S, 1>(simd, xc, oc),
            2 => series_group_simd::<S, 2>(simd, xc, oc),
            3 => series_group_simd::<S, 3>(simd, xc, oc),
            _ => series_group_simd::<S, SERIES_VECTORS>(simd, xc, oc),
        }
    }
}

/// One group of [`log1p_parts_batch_simd`] (up to `4V` entries).
#[cfg(test)]
#[inline(always)]
fn series_group_simd<S: pulp::Simd, const V: usize>(
    simd: S,
    xs: &[f64],
    out: &mut [(f64, f64, f64)],
) {
    use pulp::bytemuck::cast_slice;
    let (x, t) = series_lanes::<V>(xs);
    let load = |a: &[f64; 4]| cast_slice::<f64, S::f64s>(a)[0];
    let sums = series_sums_simd::<S, V>(simd, x.each_ref().map(load), t.each_ref().map(load));
    let lanes = sums.map(|s| {
        s.map(|v| {
            let a: &[f64] = cast_slice(std::slice::from_ref(&v));
            [a[0], a[1], a[2], a[3]]
        })
    });
    series_finish::<V>(xs, &lanes, out);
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
        u.atanh() / u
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
    ka / (2.0 * e) * (((ka + x1) * (ka - xd)) / ((ka - x1) * (ka + xd))).ln()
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

    /// The batched series (and its AVX2 form, where the CPU has it) is the
    /// scalar one bit for bit, for every batch length (full and partial lanes
    /// of four, one and two groups of `4·SERIES_VECTORS`), arguments on both
    /// sides of `SERIES_RADIUS` mixed in one batch (`ln_1p` lanes next to
    /// series lanes), `x = ±0`, denormals and tiny arguments (a lane whose
    /// series ends after one or two terms next to one that runs ≈ 28 terms,
    /// its `(−x)ⁿ` underflowing meanwhile), and the largest arguments below
    /// the radius.
    #[test]
    fn batch_is_the_scalar_parts_bit_for_bit() {
        let below = SERIES_RADIUS.next_down();
        let pool = [
            0.0, 1e-300, -1e-9, 3e-4, -0.02, 0.07, -0.1999, 0.2499, -0.2499, 0.25, -0.25, 0.6,
            -0.9, 3.0, 1e-17, -0.125, -0.0, 5e-324, -2.2e-308, below, -below, 1e-9, 3.2e-9, -1e-17,
            0.1, -0.05, 1.5e-3, -7e-6, 0.2, -0.24, 0.125, 0.0625,
        ];
        let bits = |v: &[(f64, f64, f64)]| -> Vec<[u64; 3]> {
            v.iter()
                .map(|p| [p.0.to_bits(), p.1.to_bits(), p.2.to_bits()])
                .collect()
        };
        for len in 1..=pool.len() + 3 {
            for shift in 0..pool.len() {
                let xs: Vec<f64> = (0..len)
                    .map(|i| pool[(i * 7 + shift) % pool.len()])
                    .collect();
                let mut out = vec![(0.0, 0.0, 0.0); len];
                log1p_parts_batch(&xs, &mut out);
                let scalar: Vec<_> = xs.iter().map(|&x| log1p_parts(x)).collect();
                assert_eq!(bits(&out), bits(&scalar), "portable, {xs:?}");
                #[cfg(target_arch = "x86_64")]
                if let Some(v3) = pulp::x86::V3::try_new() {
                    let mut wide = vec![(0.0, 0.0, 0.0); len];
                    log1p_parts_batch_simd(v3, &xs, &mut wide);
                    assert_eq!(bits(&wide), bits(&scalar), "AVX2 lanes, {xs:?}");
                }
            }
        }
    }

    /// The unmasked batch (every lane adds terms until the lane with the
    /// largest `|x|` stops) on 4000 random batches: arguments log-uniform in
    /// magnitude over `[1e-20, 1/4)` with random signs, one lane of each
    /// batch close to the radius so that the others add many terms below
    /// `1e-17` — bit for bit the scalar loop, portable and AVX2.
    #[test]
    fn extra_tiny_terms_leave_the_sums_unchanged() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let bits = |v: &[(f64, f64, f64)]| -> Vec<[u64; 3]> {
            v.iter()
                .map(|p| [p.0.to_bits(), p.1.to_bits(), p.2.to_bits()])
                .collect()
        };
        for _ in 0..4000 {
            let len = rng.random_range(1..=16);
            let mut xs: Vec<f64> = (0..len)
                .map(|_| {
                    let mag = 10f64.powf(rng.random_range(-20.0..SERIES_RADIUS.log10()));
                    if rng.random_bool(0.5) { mag } else { -mag }
                })
                .collect();
            let far = rng.random_range(0..len);
            xs[far] = rng.random_range(0.2..SERIES_RADIUS)
                * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            let scalar: Vec<_> = xs.iter().map(|&x| log1p_parts(x)).collect();
            let mut out = vec![(0.0, 0.0, 0.0); len];
            log1p_parts_batch(&xs, &mut out);
            assert_eq!(bits(&out), bits(&scalar), "portable, {xs:?}");
            #[cfg(target_arch = "x86_64")]
            if let Some(v3) = pulp::x86::V3::try_new() {
                log1p_parts_batch_simd(v3, &xs, &mut out);
                assert_eq!(bits(&out), bits(&scalar), "AVX2, {xs:?}");
            }
        }
    }
}
