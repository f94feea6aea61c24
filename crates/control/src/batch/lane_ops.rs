//! The four-lane arithmetic of [`IblfLanes`](super::IblfLanes)' kernels,
//! written once for plain arrays (any CPU, the portable path) and once for
//! four-lane registers (`pulp`'s AVX2 `Simd`): every operation is one IEEE
//! operation per lane (or an exact bit manipulation), so both give the same
//! bits; and the `ln(1 + x)` parts of the iBLF terms (§3.1) of four lanes.

use lanes::math;
use pulp::bytemuck::cast;

use super::{LANES, Lanes, Mask};
use crate::iblf::{SERIES_RADIUS, log1p_parts};

/// The operations the lane kernels are written in.
pub(super) trait Ops: Copy {
    /// Four `f64`.
    type V: Copy;
    /// Four lane flags.
    type M: Copy;
    fn load(self, x: Lanes) -> Self::V;
    fn store(self, v: Self::V) -> Lanes;
    fn splat(self, x: f64) -> Self::V;
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    fn sub(self, a: Self::V, b: Self::V) -> Self::V;
    fn mul(self, a: Self::V, b: Self::V) -> Self::V;
    fn div(self, a: Self::V, b: Self::V) -> Self::V;
    fn neg(self, a: Self::V) -> Self::V;
    /// `a·b + c` rounded once.
    fn fma(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
    fn sqrt(self, a: Self::V) -> Self::V;
    /// `m ? a : b` per lane.
    fn select(self, m: Self::M, a: Self::V, b: Self::V) -> Self::V;
    /// `|a| < b` per lane (false for NaN).
    fn abs_lt(self, a: Self::V, b: Self::V) -> Self::M;
    fn lt(self, a: Self::V, b: Self::V) -> Self::M;
    fn le(self, a: Self::V, b: Self::V) -> Self::M;
    fn and(self, a: Self::M, b: Self::M) -> Self::M;
    fn mask(self, m: Mask) -> Self::M;
    fn unmask(self, m: Self::M) -> Mask;
}

/// Plain arrays, lane by lane (the portable path).
#[derive(Clone, Copy)]
pub(super) struct Portable;

impl Ops for Portable {
    type V = Lanes;
    type M = Mask;
    #[inline(always)]
    fn load(self, x: Lanes) -> Lanes {
        x
    }
    #[inline(always)]
    fn store(self, v: Lanes) -> Lanes {
        v
    }
    #[inline(always)]
    fn splat(self, x: f64) -> Lanes {
        [x; LANES]
    }
    #[inline(always)]
    fn add(self, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| a[l] + b[l])
    }
    #[inline(always)]
    fn sub(self, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| a[l] - b[l])
    }
    #[inline(always)]
    fn mul(self, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| a[l] * b[l])
    }
    #[inline(always)]
    fn div(self, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| a[l] / b[l])
    }
    #[inline(always)]
    fn neg(self, a: Lanes) -> Lanes {
        core::array::from_fn(|l| -a[l])
    }
    #[inline(always)]
    fn fma(self, a: Lanes, b: Lanes, c: Lanes) -> Lanes {
        core::array::from_fn(|l| math::mul_add(a[l], b[l], c[l]))
    }
    #[inline(always)]
    fn sqrt(self, a: Lanes) -> Lanes {
        core::array::from_fn(|l| math::sqrt(a[l]))
    }
    #[inline(always)]
    fn select(self, m: Mask, a: Lanes, b: Lanes) -> Lanes {
        core::array::from_fn(|l| if m[l] { a[l] } else { b[l] })
    }
    #[inline(always)]
    fn abs_lt(self, a: Lanes, b: Lanes) -> Mask {
        core::array::from_fn(|l| a[l].abs() < b[l])
    }
    #[inline(always)]
    fn lt(self, a: Lanes, b: Lanes) -> Mask {
        core::array::from_fn(|l| a[l] < b[l])
    }
    #[inline(always)]
    fn le(self, a: Lanes, b: Lanes) -> Mask {
        core::array::from_fn(|l| a[l] <= b[l])
    }
    #[inline(always)]
    fn and(self, a: Mask, b: Mask) -> Mask {
        core::array::from_fn(|l| a[l] & b[l])
    }
    #[inline(always)]
    fn mask(self, m: Mask) -> Mask {
        m
    }
    #[inline(always)]
    fn unmask(self, m: Mask) -> Mask {
        m
    }
}

/// Four-lane registers of a `pulp` SIMD context with `F64_LANES == 4`
/// (AVX2): one instruction per operation.
#[derive(Clone, Copy)]
pub(super) struct Wide<S>(pub(super) S);

impl<S: pulp::Simd> Ops for Wide<S> {
    type V = S::f64s;
    type M = S::m64s;
    #[inline(always)]
    fn load(self, x: Lanes) -> S::f64s {
        cast(x)
    }
    #[inline(always)]
    fn store(self, v: S::f64s) -> Lanes {
        cast(v)
    }
    #[inline(always)]
    fn splat(self, x: f64) -> S::f64s {
        self.0.splat_f64s(x)
    }
    #[inline(always)]
    fn add(self, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.add_f64s(a, b)
    }
    #[inline(always)]
    fn sub(self, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.sub_f64s(a, b)
    }
    #[inline(always)]
    fn mul(self, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.mul_f64s(a, b)
    }
    #[inline(always)]
    fn div(self, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.div_f64s(a, b)
    }
    #[inline(always)]
    fn neg(self, a: S::f64s) -> S::f64s {
        self.0.neg_f64s(a)
    }
    #[inline(always)]
    fn fma(self, a: S::f64s, b: S::f64s, c: S::f64s) -> S::f64s {
        self.0.mul_add_f64s(a, b, c)
    }
    #[inline(always)]
    fn sqrt(self, a: S::f64s) -> S::f64s {
        self.0.sqrt_f64s(a)
    }
    #[inline(always)]
    fn select(self, m: S::m64s, a: S::f64s, b: S::f64s) -> S::f64s {
        self.0.select_f64s(m, a, b)
    }
    #[inline(always)]
    fn abs_lt(self, a: S::f64s, b: S::f64s) -> S::m64s {
        self.0.less_than_f64s(self.0.abs_f64s(a), b)
    }
    #[inline(always)]
    fn lt(self, a: S::f64s, b: S::f64s) -> S::m64s {
        self.0.less_than_f64s(a, b)
    }
    #[inline(always)]
    fn le(self, a: S::f64s, b: S::f64s) -> S::m64s {
        self.0.less_than_or_equal_f64s(a, b)
    }
    #[inline(always)]
    fn and(self, a: S::m64s, b: S::m64s) -> S::m64s {
        self.0.and_m64s(a, b)
    }
    #[inline(always)]
    fn mask(self, m: Mask) -> S::m64s {
        let v: Lanes = m.map(|b| if b { 1.0 } else { 0.0 });
        self.0.less_than_f64s(self.0.splat_f64s(0.5), cast(v))
    }
    #[inline(always)]
    fn unmask(self, m: S::m64s) -> Mask {
        let v: [u64; 4] = cast(m);
        v.map(|x| x != 0)
    }
}

/// `m ? a : b` per lane of plain arrays.
#[inline(always)]
pub(super) fn select(m: Mask, a: Lanes, b: Lanes) -> Lanes {
    Portable.select(m, a, b)
}

#[inline(always)]
pub(super) fn all(m: Mask) -> bool {
    m[0] & m[1] & m[2] & m[3]
}

/// `[ℓ(x), h(x)/x², φ(x)]` of four lanes from the degree-19 polynomials:
/// `crate::iblf`'s `poly_parts` per lane, the same fused steps in the same order.
#[inline(always)]
pub(super) fn poly_parts4<O: Ops>(o: O, x: O::V) -> [O::V; 3] {
    use crate::log1p_poly::LOG1P_POLY as C;
    let x2 = o.mul(x, x);
    let x4 = o.mul(x2, x2);
    let mut out = [x; 3];
    for (i, out_i) in out.iter_mut().enumerate() {
        let mut q = [x; 4];
        for (k, qk) in q.iter_mut().enumerate() {
            let mut acc = o.splat(C[16 + k][i]);
            for m in (0..4).rev() {
                acc = o.fma(acc, x4, o.splat(C[4 * m + k][i]));
            }
            *qk = acc;
        }
        let lo = o.fma(x, q[1], q[0]);
        let hi = o.fma(x, q[3], q[2]);
        *out_i = o.fma(x2, hi, lo);
    }
    out
}

/// `(ℓ, h, φ)` of [`log1p_parts`] for four lanes: the polynomials where
/// `|x| <` [`SERIES_RADIUS`], `ln_1p` lane by lane elsewhere.
#[inline(always)]
pub(super) fn log1p_parts4<O: Ops>(o: O, x: O::V) -> [O::V; 3] {
    let inside = o.abs_lt(x, o.splat(SERIES_RADIUS));
    let xs = o.select(inside, x, o.splat(0.0));
    let [ell, hs, phi] = poly_parts4(o, xs);
    let h = o.mul(o.mul(x, x), hs);
    let m = o.unmask(inside);
    if all(m) {
        return [ell, h, phi];
    }
    let (xl, mut el, mut hl, mut fl) = (o.store(x), o.store(ell), o.store(h), o.store(phi));
    for l in 0..LANES {
        if !m[l] {
            (el[l], hl[l], fl[l]) = log1p_parts(xl[l]);
        }
    }
    [o.load(el), o.load(hl), o.load(fl)]
}
