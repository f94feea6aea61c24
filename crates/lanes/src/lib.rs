#![doc = include_str!("../README.md")]
#![cfg_attr(not(feature = "std"), no_std)]

pub mod math;

/// Lanes per call of the `*_lanes` functions.
pub const LANES: usize = 4;

/// `log2(e)`.
const LOG2E: f64 = core::f64::consts::LOG2_E;
/// `ln 2` split as in fdlibm: the high part has 21 trailing zero bits, so
/// `k·LN2_HI` is exact for `|k| < 2^21`.
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
/// `ln 2 − LN2_HI`.
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// `1.5·2^52`: adding it rounds a double of magnitude `< 2^51` to the nearest
/// integer (ties to even), which then sits in the low bits of the mantissa.
const SHIFT: f64 = 6_755_399_441_055_744.0;
/// Arguments are clamped to `[CLAMP_LO, CLAMP_HI]` (NaN passes through):
/// `exp` is already 0 below `−745.14` and `+∞` above `709.79`, and the split
/// scale `2^{k1}·2^{k2}` stays normal for `|k| ≤ 1077`.
const CLAMP_LO: f64 = -746.0;
const CLAMP_HI: f64 = 710.0;
/// `1/i!` for `i = 2..=13`: `exp(r) = 1 + r + r²·Σ_{i≥2} r^{i−2}/i!`; on
/// `|r| ≤ ln2/2` the first omitted term, `r^14/14!`, is below `4.2e−18`.
const C: [f64; 12] = {
    let mut c = [0.0; 12];
    let mut f = 1.0;
    let mut i = 1;
    while i <= 13 {
        f *= i as f64;
        if i >= 2 {
            c[i - 2] = 1.0 / f;
        }
        i += 1;
    }
    c
};

/// The operations the kernels are written in, once for plain arrays (any
/// CPU) and once for AVX2 registers. Each is one IEEE operation (or an
/// exact bit manipulation) per lane, so both give the same bits.
trait Ops: Copy {
    type V: Copy;
    type M: Copy;
    fn splat(self, x: f64) -> Self::V;
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    fn sub(self, a: Self::V, b: Self::V) -> Self::V;
    fn mul(self, a: Self::V, b: Self::V) -> Self::V;
    /// `a·b + c` rounded once (fused multiply-add).
    fn fma(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    fn div(self, a: Self::V, b: Self::V) -> Self::V;
    fn lt(self, a: Self::V, b: Self::V) -> Self::M;
    fn gt(self, a: Self::V, b: Self::V) -> Self::M;
    fn le(self, a: Self::V, b: Self::V) -> Self::M;
    fn eq(self, a: Self::V, b: Self::V) -> Self::M;
    /// `−a` (the sign bit flipped).
    fn neg(self, a: Self::V) -> Self::V;
    /// `m ? a : b` per lane.
    fn select(self, m: Self::M, a: Self::V, b: Self::V) -> Self::V;
    fn abs(self, a: Self::V) -> Self::V;
    /// `|mag|` with the sign bit of `sign`.
    fn copysign(self, mag: Self::V, sign: Self::V) -> Self::V;
    /// `2^k` for integer-valued `k` in `[−1022, 1023]`: `SHIFT + k` holds
    /// `k` in the low mantissa bits; plus the bias, shifted into the
    /// exponent field (the high bits fall off).
    fn pow2(self, k: Self::V) -> Self::V;
    fn load(self, x: [f64; 4]) -> Self::V;
    fn store(self, v: Self::V) -> [f64; 4];
    /// The first `x.len() < 4` lanes from `x`, the others 0.
    fn load_partial(self, x: &[f64]) -> Self::V;
    /// The first `out.len() < 4` lanes into `out`.
    fn store_partial(self, out: &mut [f64], v: Self::V);
}

/// Plain four-lane arrays (whatever the compiler makes of them).
#[derive(Clone, Copy)]
struct Portable;

macro_rules! lanewise {
    ($a:expr, $b:expr, |$x:ident, $y:ident| $e:expr) => {{
        let (a, b) = ($a, $b);
        core::array::from_fn(|l| {
            let ($x, $y) = (a[l], b[l]);
            $e
        })
    }};
}

impl Ops for Portable {
    type V = [f64; 4];
    type M = [bool; 4];
    #[inline(always)]
    fn splat(self, x: f64) -> [f64; 4] {
        [x; 4]
    }
    #[inline(always)]
    fn add(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        lanewise!(a, b, |x, y| x + y)
    }
    #[inline(always)]
    fn sub(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        lanewise!(a, b, |x, y| x - y)
    }
    #[inline(always)]
    fn mul(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        lanewise!(a, b, |x, y| x * y)
    }
    #[inline(always)]
    fn fma(self, a: [f64; 4], b: [f64; 4], c: [f64; 4]) -> [f64; 4] {
        core::array::from_fn(|l| math::mul_add(a[l], b[l], c[l]))
    }
    #[inline(always)]
    fn div(self, a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        lanewise!(a, b, |x, y| x / y)
    }
    #[inline(always)]
    fn lt(self, a: [f64; 4], b: [f64; 4]) -> [bool; 4] {
        lanewise!(a, b, |x, y| x < y)
    }
    #[inline(always)]
    fn gt(self, a: [f64; 4], b: [f64; 4]) -> [bool; 4] {
        lanewise!(a, b, |x, y| x > y)
    }
    #[inline(always)]
    fn le(self, a: [f64; 4], b: [f64; 4]) -> [bool; 4] {
        lanewise!(a, b, |x, y| x <= y)
    }
    #[inline(always)]
    fn eq(self, a: [f64; 4], b: [f64; 4]) -> [bool; 4] {
        lanewise!(a, b, |x, y| x == y)
    }
    #[inline(always)]
    fn neg(self, a: [f64; 4]) -> [f64; 4] {
        a.map(|x| -x)
    }
    #[inline(always)]
    fn select(self, m: [bool; 4], a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
        core::array::from_fn(|l| if m[l] { a[l] } else { b[l] })
    }
    #[inline(always)]
    fn abs(self, a: [f64; 4]) -> [f64; 4] {
        a.map(f64::abs)
    }
    #[inline(always)]
    fn copysign(self, mag: [f64; 4], sign: [f64; 4]) -> [f64; 4] {
        lanewise!(mag, sign, |x, y| x.copysign(y))
    }
    #[inline(always)]
    fn pow2(self, k: [f64; 4]) -> [f64; 4] {
        k.map(|k| f64::from_bits((k + SHIFT).to_bits().wrapping_add(1023) << 52))
    }
    #[inline(always)]
    fn load(self, x: [f64; 4]) -> [f64; 4] {
        x
    }
    #[inline(always)]
    fn store(self, v: [f64; 4]) -> [f64; 4] {
        v
    }
    #[inline(always)]
    fn load_partial(self, x: &[f64]) -> [f64; 4] {
        core::array::from_fn(|l| x.get(l).copied().unwrap_or(0.0))
    }
    #[inline(always)]
    fn store_partial(self, out: &mut [f64], v: [f64; 4]) {
        for (o, x) in out.iter_mut().zip(v) {
            *o = x;
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    use pulp::x86::V3;
    use pulp::{f64x4, m64x4, u64x4};

    impl super::Ops for V3 {
        type V = f64x4;
        type M = m64x4;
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
        fn fma(self, a: f64x4, b: f64x4, c: f64x4) -> f64x4 {
            self.mul_add_f64x4(a, b, c)
        }
        #[inline(always)]
        fn div(self, a: f64x4, b: f64x4) -> f64x4 {
            self.div_f64x4(a, b)
        }
        #[inline(always)]
        fn lt(self, a: f64x4, b: f64x4) -> m64x4 {
            self.cmp_lt_f64x4(a, b)
        }
        #[inline(always)]
        fn gt(self, a: f64x4, b: f64x4) -> m64x4 {
            self.cmp_gt_f64x4(a, b)
        }
        #[inline(always)]
        fn le(self, a: f64x4, b: f64x4) -> m64x4 {
            self.cmp_le_f64x4(a, b)
        }
        #[inline(always)]
        fn eq(self, a: f64x4, b: f64x4) -> m64x4 {
            self.cmp_eq_f64x4(a, b)
        }
        #[inline(always)]
        fn neg(self, a: f64x4) -> f64x4 {
            self.xor_f64x4(a, self.splat_f64x4(-0.0))
        }
        #[inline(always)]
        fn select(self, m: m64x4, a: f64x4, b: f64x4) -> f64x4 {
            self.select_f64x4(m, a, b)
        }
        #[inline(always)]
        fn abs(self, a: f64x4) -> f64x4 {
            self.abs_f64x4(a)
        }
        #[inline(always)]
        fn copysign(self, mag: f64x4, sign: f64x4) -> f64x4 {
            let m: u64x4 = pulp::cast(self.splat_f64x4(-0.0));
            let s = self.and_u64x4(pulp::cast(sign), m);
            let a = self.and_u64x4(pulp::cast(mag), self.not_u64x4(m));
            pulp::cast(self.or_u64x4(a, s))
        }
        #[inline(always)]
        fn pow2(self, k: f64x4) -> f64x4 {
            let bits: u64x4 = pulp::cast(self.add_f64x4(k, self.splat_f64x4(super::SHIFT)));
            let e = self.wrapping_add_u64x4(bits, self.splat_u64x4(1023));
            pulp::cast(self.shl_const_u64x4::<52>(e))
        }
        #[inline(always)]
        fn load(self, x: [f64; 4]) -> f64x4 {
            pulp::cast(x)
        }
        #[inline(always)]
        fn store(self, v: f64x4) -> [f64; 4] {
            pulp::cast(v)
        }
        #[inline(always)]
        fn load_partial(self, x: &[f64]) -> f64x4 {
            pulp::Simd::partial_load_f64s(self, x)
        }
        #[inline(always)]
        fn store_partial(self, out: &mut [f64], v: f64x4) {
            pulp::Simd::partial_store_f64s(self, out, v)
        }
    }
}

/// The shared reduction of `exp` and `expm1`, per lane:
/// `x = k·ln2 + r`, `|r| ≤ ln2/2 (+ rounding)`, `k` an integer, and
/// `s = e^r − 1 = r + r²·q(r)` with `q` evaluated by Estrin's scheme (three
/// levels instead of eleven Horner steps, so independent lanes finish in
/// about a third of the latency). Returns `(s, k1, k2)` with
/// `2^k = 2^{k1}·2^{k2}`, both factors normal (`k1 = round(k/2)`), as
/// integer-valued doubles.
#[inline(always)]
fn reduce<O: Ops>(o: O, x: O::V) -> (O::V, O::V, O::V) {
    // NaN fails both comparisons and passes through.
    let lo = o.splat(CLAMP_LO);
    let hi = o.splat(CLAMP_HI);
    let x = o.select(o.lt(x, lo), lo, x);
    let x = o.select(o.gt(x, hi), hi, x);
    let shift = o.splat(SHIFT);
    let kf = o.sub(o.fma(x, o.splat(LOG2E), shift), shift);
    let nk = o.neg(kf);
    let r = o.fma(nk, o.splat(LN2_LO), o.fma(nk, o.splat(LN2_HI), x));
    let r2 = o.mul(r, r);
    let r4 = o.mul(r2, r2);
    let r8 = o.mul(r4, r4);
    let p01 = o.fma(o.splat(C[1]), r, o.splat(C[0]));
    let p23 = o.fma(o.splat(C[3]), r, o.splat(C[2]));
    let p45 = o.fma(o.splat(C[5]), r, o.splat(C[4]));
    let p67 = o.fma(o.splat(C[7]), r, o.splat(C[6]));
    let p89 = o.fma(o.splat(C[9]), r, o.splat(C[8]));
    let pab = o.fma(o.splat(C[11]), r, o.splat(C[10]));
    let q03 = o.fma(p23, r2, p01);
    let q47 = o.fma(p67, r2, p45);
    let q8b = o.fma(pab, r2, p89);
    let q = o.fma(q8b, r8, o.fma(q47, r4, q03));
    let s = o.fma(r2, q, r);
    let k1 = o.sub(o.fma(kf, o.splat(0.5), shift), shift);
    (s, k1, o.sub(kf, k1))
}

#[inline(always)]
fn exp_v<O: Ops>(o: O, x: O::V) -> O::V {
    let (s, k1, k2) = reduce(o, x);
    o.mul(o.mul(o.add(o.splat(1.0), s), o.pow2(k1)), o.pow2(k2))
}

#[inline(always)]
fn expm1_v<O: Ops>(o: O, x: O::V) -> O::V {
    let (s, k1, k2) = reduce(o, x);
    let one = o.splat(1.0);
    let (p1, p2) = (o.pow2(k1), o.pow2(k2));
    let k = o.add(k1, k2);
    // k ≤ 52: 2^k − 1 is exact for k ≥ −53 (and rounds to −1 below), and
    // 2^k·s adds the small part without cancellation.
    let scale = o.mul(p1, p2);
    let mid = o.fma(scale, s, o.sub(scale, one));
    // k > 52: e^x − 1 = 2^k(1 + s) − 1, no cancellation left.
    let big = o.sub(o.mul(o.mul(o.add(one, s), p1), p2), one);
    let zero = o.splat(0.0);
    let y = o.select(o.le(k, o.splat(52.0)), mid, big);
    // k = 0: s itself (r = x exactly); x = ±0: x (the sign of zero).
    let y = o.select(o.eq(k, zero), s, y);
    o.select(o.eq(x, zero), x, y)
}

#[inline(always)]
fn tanh_v<O: Ops>(o: O, x: O::V) -> O::V {
    let u = expm1_v(o, o.mul(o.splat(-2.0), o.abs(x)));
    let t = o.div(o.sub(o.splat(0.0), u), o.add(o.splat(2.0), u));
    o.copysign(t, x)
}

/// `e^x` of four lanes. Within 1 ulp of the exact value (tested against
/// glibc over 10⁶ arguments per range, crates/lanes/tests/accuracy.rs);
/// `exp(0) = 1`; `+∞` above 709.78, subnormal results rounded once, `0`
/// below −745.13 and at `−∞`; NaN in, NaN out.
///
/// The same bits on every CPU: every lane is one fixed sequence of IEEE
/// additions, multiplications and fused multiply-adds (`a·b + c` rounded
/// once: `vfmadd` in the AVX2 kernels of [`exp_in_place`], [`math::mul_add`]
/// here, which is the hardware instruction where the target has it and a
/// correctly rounded software `fma` otherwise — slow, but only CPUs without
/// AVX2, and the no_std build, run this path in a loop).
#[inline]
pub fn exp_lanes(x: [f64; 4]) -> [f64; 4] {
    exp_v(Portable, x)
}

/// `e^x − 1` of four lanes, with relative accuracy down to the smallest
/// arguments (for `|x| ≤ ln2/2` it is the reduction's own `r + r²q(r)` with
/// `r = x` exactly): within 2 ulp of the exact value (tested against glibc);
/// `−1` below about −37.4, `+∞` above 709.78, `expm1(±0) = ±0`, NaN in, NaN
/// out. The same bits on every CPU, as [`exp_lanes`].
#[inline]
pub fn expm1_lanes(x: [f64; 4]) -> [f64; 4] {
    expm1_v(Portable, x)
}

/// `tanh(x)` of four lanes as `sign(x)·(−u/(2 + u))`, `u = e^{−2|x|} − 1`
/// ([`expm1_lanes`]): no cancellation at small `|x|`, `±1` beyond
/// `|x| ≈ 19.1`, `tanh(±0) = ±0`, `tanh(±∞) = ±1`, NaN in, NaN out. Within
/// 3 ulp of the exact value (tested against glibc). The same bits on every
/// CPU, as [`exp_lanes`].
#[inline]
pub fn tanh_lanes(x: [f64; 4]) -> [f64; 4] {
    tanh_v(Portable, x)
}

/// The AVX2 kernels for callers already running in a
/// [`pulp::x86::V3`] context (inside `V3::vectorize` or a
/// `#[inline(always)]` [`pulp::WithSimd`] body), where one call is a few
/// dozen instructions on one register with no dispatch. The same bits as
/// the portable [`exp_lanes`], [`expm1_lanes`], [`tanh_lanes`].
#[cfg(target_arch = "x86_64")]
pub mod x86 {
    use pulp::f64x4;
    use pulp::x86::V3;

    /// [`exp_lanes`](crate::exp_lanes) of one AVX2 register.
    #[inline(always)]
    pub fn exp_v3(simd: V3, x: f64x4) -> f64x4 {
        super::exp_v(simd, x)
    }

    /// [`expm1_lanes`](crate::expm1_lanes) of one AVX2 register.
    #[inline(always)]
    pub fn expm1_v3(simd: V3, x: f64x4) -> f64x4 {
        super::expm1_v(simd, x)
    }

    /// [`tanh_lanes`](crate::tanh_lanes) of one AVX2 register.
    #[inline(always)]
    pub fn tanh_v3(simd: V3, x: f64x4) -> f64x4 {
        super::tanh_v(simd, x)
    }
}

/// Which function [`InPlace`] applies.
#[derive(Clone, Copy)]
enum Kind {
    Exp,
    Expm1,
    Tanh,
}

/// Applies `kind` to `xs` in place with the operations `o`: whole chunks
/// of four, then the tail padded with zeros (the padding lanes are
/// discarded).
#[inline(always)]
fn apply<O: Ops>(o: O, kind: Kind, v: O::V) -> O::V {
    match kind {
        Kind::Exp => exp_v(o, v),
        Kind::Expm1 => expm1_v(o, v),
        Kind::Tanh => tanh_v(o, v),
    }
}

/// Applies `kind` to `xs` in place with the operations `o`: whole chunks
/// of four, then the tail as a partial vector (masked load and store in
/// AVX2; the unused lanes hold 0 and are discarded). No closures:
/// everything is `#[inline(always)]`, so the AVX2 instantiation is
/// compiled in one target-feature context.
#[inline(always)]
fn in_place<O: Ops>(o: O, xs: &mut [f64], kind: Kind) {
    let (chunks, tail) = xs.as_chunks_mut::<4>();
    for c in chunks {
        *c = o.store(apply(o, kind, o.load(*c)));
    }
    if !tail.is_empty() {
        let v = apply(o, kind, o.load_partial(tail));
        o.store_partial(tail, v);
    }
}

/// A slice and a function as one AVX2 call: `call` is `#[inline(always)]`,
/// so the kernel is compiled inside [`V3::vectorize`](pulp::x86::V3)'s
/// target-feature context (a closure handed to it would be compiled, and
/// called, as baseline code).
#[cfg(all(feature = "std", target_arch = "x86_64"))]
struct InPlace<'a>(pulp::x86::V3, &'a mut [f64], Kind);

#[cfg(all(feature = "std", target_arch = "x86_64"))]
impl pulp::NullaryFnOnce for InPlace<'_> {
    type Output = ();

    #[inline(always)]
    fn call(self) {
        let InPlace(v3, xs, kind) = self;
        in_place(v3, xs, kind);
    }
}

/// The AVX2 kernels where the CPU has them (std only: the run-time
/// detection is std's), else the portable ones; the same bits either way.
fn dispatch(xs: &mut [f64], kind: Kind) {
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    if let Some(v3) = pulp::x86::V3::try_new() {
        return v3.vectorize(InPlace(v3, xs, kind));
    }
    in_place(Portable, xs, kind);
}

/// `x ← e^x` for every entry of `xs` ([`exp_lanes`], four at a time), in
/// AVX2 registers where the CPU has them (detected at run time with the
/// `std` feature; without it always the portable kernels; the same bits
/// either way). Allocation-free.
pub fn exp_in_place(xs: &mut [f64]) {
    dispatch(xs, Kind::Exp);
}

/// `x ← e^x − 1` for every entry ([`expm1_lanes`]); as [`exp_in_place`].
pub fn expm1_in_place(xs: &mut [f64]) {
    dispatch(xs, Kind::Expm1);
}

/// `x ← tanh(x)` for every entry ([`tanh_lanes`]); as [`exp_in_place`].
pub fn tanh_in_place(xs: &mut [f64]) {
    dispatch(xs, Kind::Tanh);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_are_inverse_factorials() {
        // 1/2!, 1/3!, …, 1/13! against an independent product
        let mut f = 1.0f64;
        for (i, c) in C.iter().enumerate() {
            f *= (i + 2) as f64;
            assert!((c * f - 1.0).abs() < 4.0 * f64::EPSILON, "1/{}!", i + 2);
        }
    }

    #[test]
    fn pow2_builds_exact_powers() {
        for k in [-1022, -600, -1, 0, 1, 52, 600, 1023] {
            assert_eq!(Portable.pow2([k as f64; 4])[0], 2f64.powi(k), "2^{k}");
        }
    }

    #[test]
    fn split_constant_is_ln2() {
        // LN2_HI has 21 trailing zero bits, and the sum is ln 2 to < 1 ulp
        assert_eq!(LN2_HI.to_bits() & ((1 << 21) - 1), 0);
        assert!((LN2_HI + LN2_LO - core::f64::consts::LN_2).abs() <= f64::EPSILON * 0.5);
    }
}
