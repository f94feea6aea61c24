//! The lane operations the kernels of [`crate::lanes`] are written in: [`Ops`] on plain
//! four-lane arrays ([`Portable`]) and on AVX2 registers (`pulp::x86::V3`), one IEEE
//! operation per lane (fused multiply-adds rounded once: `vfmadd` in AVX2, `f64::mul_add`
//! on the arrays) so both give the same bits; [`L`], a lane vector with operator
//! overloading; the small 3- and 6-vector helpers (sums of products as chains of fused
//! multiply-adds); and the lane-parallel `sin_cos`.

use super::layout::{LANES, Lanes, s6};

/// The operations the kernels are written in: once on plain arrays, once on AVX2 registers.
/// Each is one IEEE operation per lane (the fused ones rounded once), so both give the same
/// bits.
pub(super) trait Ops: Copy {
    type V: Copy;
    fn splat(self, x: f64) -> Self::V;
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    fn sub(self, a: Self::V, b: Self::V) -> Self::V;
    fn mul(self, a: Self::V, b: Self::V) -> Self::V;
    fn div(self, a: Self::V, b: Self::V) -> Self::V;
    /// `a·b + c`, rounded once.
    fn fma(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    /// `a·b − c`, rounded once.
    fn fms(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    /// `c − a·b`, rounded once.
    fn fnma(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    /// The quadrant step of [`sin_cos`]: with `kb` = `k + SHIFT` (the integer `k` in the low
    /// mantissa bits) and `(s, c) = (sin r, cos r)`, returns `(sin, cos)` of `k·π/2 + r`:
    /// `(s, c)`, `(c, −s)`, `(−s, −c)`, `(−c, s)` for `k mod 4 = 0, 1, 2, 3` (a swap and
    /// two sign flips, exact).
    fn quadrant(self, kb: Self::V, s: Self::V, c: Self::V) -> (Self::V, Self::V);
    fn load(self, x: Lanes) -> Self::V;
    fn store(self, v: Self::V) -> Lanes;
}

#[derive(Clone, Copy)]
pub(super) struct Portable;

impl Ops for Portable {
    type V = Lanes;
    #[inline(always)]
    fn splat(self, x: f64) -> Lanes {
        [x; LANES]
    }
    #[inline(always)]
    fn add(self, a: Lanes, b: Lanes) -> Lanes {
        [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
    }
    #[inline(always)]
    fn sub(self, a: Lanes, b: Lanes) -> Lanes {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
    }
    #[inline(always)]
    fn mul(self, a: Lanes, b: Lanes) -> Lanes {
        [a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]]
    }
    #[inline(always)]
    fn div(self, a: Lanes, b: Lanes) -> Lanes {
        [a[0] / b[0], a[1] / b[1], a[2] / b[2], a[3] / b[3]]
    }
    #[inline(always)]
    fn fma(self, a: Lanes, b: Lanes, c: Lanes) -> Lanes {
        [
            a[0].mul_add(b[0], c[0]),
            a[1].mul_add(b[1], c[1]),
            a[2].mul_add(b[2], c[2]),
            a[3].mul_add(b[3], c[3]),
        ]
    }
    #[inline(always)]
    fn fms(self, a: Lanes, b: Lanes, c: Lanes) -> Lanes {
        // −c is exact, so a·b + (−c) rounded once is a·b − c rounded once
        self.fma(a, b, c.map(|x| -x))
    }
    #[inline(always)]
    fn fnma(self, a: Lanes, b: Lanes, c: Lanes) -> Lanes {
        self.fma(a.map(|x| -x), b, c)
    }
    #[inline(always)]
    fn quadrant(self, kb: Lanes, s: Lanes, c: Lanes) -> (Lanes, Lanes) {
        let mut so = [0.0; LANES];
        let mut co = [0.0; LANES];
        for l in 0..LANES {
            (so[l], co[l]) = match kb[l].to_bits() & 3 {
                0 => (s[l], c[l]),
                1 => (c[l], -s[l]),
                2 => (-s[l], -c[l]),
                _ => (-c[l], s[l]),
            };
        }
        (so, co)
    }
    #[inline(always)]
    fn load(self, x: Lanes) -> Lanes {
        x
    }
    #[inline(always)]
    fn store(self, v: Lanes) -> Lanes {
        v
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use crate::lanes::Lanes;
    use pulp::x86::V3;
    use pulp::{f64x4, u64x4};

    impl super::Ops for V3 {
        type V = f64x4;
        #[inline(always)]
        fn splat(self, x: f64) -> f64x4 {
            self.splat_f64x4(x)
        }
        #[inline(always)]
        fn add(self, a: f64x4, b: f64x4) -> f64x4 {
            self.add_f64x4(a, b)
        }
        #[inline(always)]
        fn sub(self, a: f64x4, b: f64x4) -> f64x4 {
            self.sub_f64x4(a, b)
        }
        #[inline(always)]
        fn mul(self, a: f64x4, b: f64x4) -> f64x4 {
            self.mul_f64x4(a, b)
        }
        #[inline(always)]
        fn div(self, a: f64x4, b: f64x4) -> f64x4 {
            self.div_f64x4(a, b)
        }
        #[inline(always)]
        fn fma(self, a: f64x4, b: f64x4, c: f64x4) -> f64x4 {
            self.mul_add_f64x4(a, b, c)
        }
        #[inline(always)]
        fn fms(self, a: f64x4, b: f64x4, c: f64x4) -> f64x4 {
            self.mul_sub_f64x4(a, b, c)
        }
        #[inline(always)]
        fn fnma(self, a: f64x4, b: f64x4, c: f64x4) -> f64x4 {
            self.negate_mul_add_f64x4(a, b, c)
        }
        #[inline(always)]
        fn quadrant(self, kb: f64x4, s: f64x4, c: f64x4) -> (f64x4, f64x4) {
            let bits: u64x4 = pulp::cast(kb);
            let one = self.splat_u64x4(1);
            // odd k: swap sine and cosine
            let odd = self.cmp_eq_u64x4(self.and_u64x4(bits, one), one);
            let (sv, cv) = (self.select_f64x4(odd, c, s), self.select_f64x4(odd, s, c));
            // the sign of the sine flips for k mod 4 ∈ {2, 3} (bit 1), the cosine's for
            // k mod 4 ∈ {1, 2} (bit 0 xor bit 1)
            let b1 = self.shl_const_u64x4::<62>(bits);
            let b0 = self.shl_const_u64x4::<63>(bits);
            let sign = self.splat_u64x4(1 << 63);
            let ssign = self.and_u64x4(b1, sign);
            let csign = self.and_u64x4(self.xor_u64x4(b1, b0), sign);
            let so = self.xor_u64x4(pulp::cast(sv), ssign);
            let co = self.xor_u64x4(pulp::cast(cv), csign);
            (pulp::cast(so), pulp::cast(co))
        }
        #[inline(always)]
        fn load(self, x: Lanes) -> f64x4 {
            pulp::cast(x)
        }
        #[inline(always)]
        fn store(self, v: f64x4) -> Lanes {
            pulp::cast(v)
        }
    }
}

/// `[e(0), e(1), …, e(n − 1)]` of lane vectors by a loop, not `std::array::from_fn`: a
/// closure would be compiled outside the AVX2 target-feature context of the kernel (every
/// lane operation in it a call).
macro_rules! arr {
    ($o:expr, $n:expr, |$k:ident| $e:expr) => {{
        let mut out = [L($o, $o.splat(0.0)); $n];
        for $k in 0..$n {
            out[$k] = $e;
        }
        out
    }};
}

/// One lane vector with its operations, so the kernel reads as arithmetic.
#[derive(Clone, Copy)]
pub(super) struct L<O: Ops>(pub(super) O, pub(super) O::V);

impl<O: Ops> core::ops::Add for L<O> {
    type Output = Self;
    #[inline(always)]
    fn add(self, b: Self) -> Self {
        L(self.0, self.0.add(self.1, b.1))
    }
}
impl<O: Ops> core::ops::Sub for L<O> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, b: Self) -> Self {
        L(self.0, self.0.sub(self.1, b.1))
    }
}
impl<O: Ops> core::ops::Mul for L<O> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        L(self.0, self.0.mul(self.1, b.1))
    }
}
impl<O: Ops> core::ops::Div for L<O> {
    type Output = Self;
    #[inline(always)]
    fn div(self, b: Self) -> Self {
        L(self.0, self.0.div(self.1, b.1))
    }
}

impl<O: Ops> L<O> {
    /// `self·b + c`, rounded once.
    #[inline(always)]
    pub(super) fn mul_add(self, b: Self, c: Self) -> Self {
        L(self.0, self.0.fma(self.1, b.1, c.1))
    }
    /// `self·b − c`, rounded once.
    #[inline(always)]
    pub(super) fn mul_sub(self, b: Self, c: Self) -> Self {
        L(self.0, self.0.fms(self.1, b.1, c.1))
    }
    /// `c − self·b`, rounded once.
    #[inline(always)]
    pub(super) fn neg_mul_add(self, b: Self, c: Self) -> Self {
        L(self.0, self.0.fnma(self.1, b.1, c.1))
    }
}

#[inline(always)]
pub(super) fn ld<O: Ops, const K: usize>(o: O, x: &[Lanes; K]) -> [L<O>; K] {
    let mut out = [L(o, o.splat(0.0)); K];
    for k in 0..K {
        out[k] = L(o, o.load(x[k]));
    }
    out
}

#[inline(always)]
pub(super) fn st<O: Ops, const K: usize>(x: &[L<O>; K]) -> [Lanes; K] {
    let mut out = [[0.0; LANES]; K];
    for k in 0..K {
        out[k] = x[k].0.store(x[k].1);
    }
    out
}

#[inline(always)]
pub(super) fn cross<O: Ops>(a: &[L<O>; 3], b: &[L<O>; 3]) -> [L<O>; 3] {
    [
        a[1].mul_sub(b[2], a[2] * b[1]),
        a[2].mul_sub(b[0], a[0] * b[2]),
        a[0].mul_sub(b[1], a[1] * b[0]),
    ]
}

/// `c + a × b`.
#[inline(always)]
pub(super) fn cross_add<O: Ops>(a: &[L<O>; 3], b: &[L<O>; 3], c: &[L<O>; 3]) -> [L<O>; 3] {
    [
        a[1].mul_add(b[2], a[2].neg_mul_add(b[1], c[0])),
        a[2].mul_add(b[0], a[0].neg_mul_add(b[2], c[1])),
        a[0].mul_add(b[1], a[1].neg_mul_add(b[0], c[2])),
    ]
}

#[inline(always)]
pub(super) fn dot3<O: Ops>(a: &[L<O>; 3], b: &[L<O>; 3]) -> L<O> {
    a[2].mul_add(b[2], a[1].mul_add(b[1], a[0] * b[0]))
}

/// `a·b` as two chains of three (linear and angular halves), added.
#[inline(always)]
pub(super) fn dot6<O: Ops>(a: &[L<O>; 6], b: &[L<O>; 6]) -> L<O> {
    a[2].mul_add(b[2], a[1].mul_add(b[1], a[0] * b[0]))
        + a[5].mul_add(b[5], a[4].mul_add(b[4], a[3] * b[3]))
}

#[inline(always)]
pub(super) fn lin<O: Ops>(x: &[L<O>; 6]) -> [L<O>; 3] {
    [x[0], x[1], x[2]]
}

#[inline(always)]
pub(super) fn ang<O: Ops>(x: &[L<O>; 6]) -> [L<O>; 3] {
    [x[3], x[4], x[5]]
}

#[inline(always)]
pub(super) fn join<O: Ops>(a: [L<O>; 3], b: [L<O>; 3]) -> [L<O>; 6] {
    [a[0], a[1], a[2], b[0], b[1], b[2]]
}

/// `R x` for a row-major 3 × 3 `R`.
#[inline(always)]
pub(super) fn mat_vec<O: Ops>(r: &[L<O>; 9], x: &[L<O>; 3]) -> [L<O>; 3] {
    let o = r[0].0;
    arr!(o, 3, |a| r[3 * a + 2]
        .mul_add(x[2], r[3 * a + 1].mul_add(x[1], r[3 * a] * x[0])))
}

/// `R x + t` for a row-major 3 × 3 `R`.
#[inline(always)]
pub(super) fn mat_vec_add<O: Ops>(r: &[L<O>; 9], x: &[L<O>; 3], t: &[L<O>; 3]) -> [L<O>; 3] {
    let o = r[0].0;
    arr!(o, 3, |a| r[3 * a + 2].mul_add(
        x[2],
        r[3 * a + 1].mul_add(x[1], r[3 * a].mul_add(x[0], t[a]))
    ))
}

/// Symmetric packed 6 × 6 times a 6-vector.
#[inline(always)]
pub(super) fn sym_vec<O: Ops>(m: &[L<O>; 21], x: &[L<O>; 6]) -> [L<O>; 6] {
    let o = m[0].0;
    arr!(o, 6, |r| {
        m[s6(r, 2)].mul_add(x[2], m[s6(r, 1)].mul_add(x[1], m[s6(r, 0)] * x[0]))
            + m[s6(r, 5)].mul_add(x[5], m[s6(r, 4)].mul_add(x[4], m[s6(r, 3)] * x[3]))
    })
}

/// `1.5·2^52`: adding it rounds a double of magnitude `< 2^51` to an integer.
const SHIFT: f64 = 6_755_399_441_055_744.0;
/// `2/π`.
const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;
/// π/2 in three parts (fdlibm's `pio2_1`, `pio2_2`, `pio2_2t`): the first two have 33
/// significant bits, so `k·P1` and `k·P2` are exact for `|k| < 2^20`.
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_2T: f64 = 2.0222662487959506e-21;
/// Beyond this |q| (rad) a lane takes std's `sin_cos` (the three-part reduction stays
/// within an ulp far beyond it; joint angles are a few rad).
const SINCOS_MAX: f64 = 100000.0;
/// fdlibm's `__kernel_sin` coefficients on `|r| ≤ π/4`.
const S: [f64; 6] = [
    -0.16666666666666632,
    0.00833333333332249,
    -0.0001984126982985795,
    2.7557313707070068e-06,
    -2.5050760253406863e-08,
    1.58969099521155e-10,
];
/// fdlibm's `__kernel_cos` coefficients on `|r| ≤ π/4`.
const C: [f64; 6] = [
    0.0416666666666666,
    -0.001388888888887411,
    2.480158728947673e-05,
    -2.7557314351390663e-07,
    2.087572321298175e-09,
    -1.1359647557788195e-11,
];

/// The sines and cosines of four angles (rad): `q = k·π/2 + r` (three-part Cody–Waite
/// reduction), fdlibm's kernel polynomials for `sin r`, `cos r` on the lane vector, then the
/// quadrant `k mod 4` in the register ([`Ops::quadrant`]: a swap and sign flips). Within
/// 2⁻⁵² (absolute) of std's for `|q| ≤ 1e5` (tested against std); other lanes (larger, or
/// not finite) take std's `sin_cos`. Only additions, subtractions and multiplications, so
/// both kernels give the same bits.
#[inline(always)]
pub(super) fn sin_cos<O: Ops>(o: O, q: Lanes) -> (L<O>, L<O>) {
    let x = L(o, o.load(q));
    let shift = L(o, o.splat(SHIFT));
    let k = (x * L(o, o.splat(TWO_OVER_PI)) + shift) - shift;
    let r =
        ((x - k * L(o, o.splat(PIO2_1))) - k * L(o, o.splat(PIO2_2))) - k * L(o, o.splat(PIO2_2T));
    let z = r * r;
    let ps = L(o, o.splat(S[1]))
        + z * (L(o, o.splat(S[2]))
            + z * (L(o, o.splat(S[3])) + z * (L(o, o.splat(S[4])) + z * L(o, o.splat(S[5])))));
    let s = r + (z * r) * (L(o, o.splat(S[0])) + z * ps);
    let pc = z
        * (L(o, o.splat(C[0]))
            + z * (L(o, o.splat(C[1]))
                + z * (L(o, o.splat(C[2]))
                    + z * (L(o, o.splat(C[3]))
                        + z * (L(o, o.splat(C[4])) + z * L(o, o.splat(C[5])))))));
    let hz = L(o, o.splat(0.5)) * z;
    let w = L(o, o.splat(1.0)) - hz;
    let c = w + (((L(o, o.splat(1.0)) - w) - hz) + z * pc);
    // k is an integer-valued double of magnitude < 2^17 where |q| ≤ SINCOS_MAX: k + SHIFT
    // holds it in the low mantissa bits (two's complement for k < 0, mod 2^51)
    let (so, co) = o.quadrant((k + shift).1, s.1, c.1);
    if q.iter().all(|x| x.abs() <= SINCOS_MAX) {
        return (L(o, so), L(o, co));
    }
    let (mut so, mut co) = (o.store(so), o.store(co));
    for l in 0..LANES {
        // beyond SINCOS_MAX, or NaN / ±∞ (`is_some_and` is false for NaN)
        let small = q[l]
            .abs()
            .partial_cmp(&SINCOS_MAX)
            .is_some_and(|c| c.is_le());
        if !small {
            (so[l], co[l]) = q[l].sin_cos();
        }
    }
    (L(o, o.load(so)), L(o, o.load(co)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lane_sines_and_cosines_are_within_one_ulp_of_one_of_std() {
        let mut worst = 0.0f64;
        let mut x = -50.0f64;
        while x < 50.0 {
            let q = [x, x + 1e-3, -x * 1e-7, x * 1e3];
            let (s, c) = sin_cos(Portable, q);
            for (l, ql) in q.iter().enumerate() {
                let (es, ec) = ql.sin_cos();
                // in ulp of 1 (the functions' scale): absolute error / 2^-52
                worst = worst.max((s.1[l] - es).abs() / f64::EPSILON);
                worst = worst.max((c.1[l] - ec).abs() / f64::EPSILON);
            }
            x += 0.000_937;
        }
        assert!(worst <= 1.0, "{worst} ulp of 1");
        // tiny arguments keep relative accuracy, and the large-argument lanes are std's
        let (s, c) = sin_cos(Portable, [1e-300, -3e-9, 2e6, f64::NAN]);
        assert_eq!(s.1[0], 1e-300);
        assert!((s.1[1] + 3e-9).abs() <= 3e-9 * f64::EPSILON);
        assert_eq!((s.1[2], c.1[2]), 2e6f64.sin_cos());
        assert!(s.1[3].is_nan() && c.1[3].is_nan());
    }
}
