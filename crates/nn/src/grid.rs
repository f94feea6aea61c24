//! Gaussian basis functions on a tensor grid of centres: [`GridSpec`],
//! [`WidthConvention`] and the validated [`Grid`] both networks share.
//!
//! One joint's sub-network sees `ξ_j` with `d` input dimensions; dimension `i`
//! has a level list `levels[i]` of `m_i` centre coordinates (the paper:
//! `{−1, 1}`, `m = 2`, `d = 4`). Its `p = Π_i m_i` nodes are the tensor grid of
//! those levels, **first input dimension fastest**: node
//! `c = c_0 + m_0·(c_1 + m_1·(c_2 + …))` has centre
//! `(levels[0][c_0], levels[1][c_1], …)`.
//!
//! Basis (eq. 24/26), with the default [`WidthConvention::Delta`]:
//! `f_c(ξ) = exp(−‖ξ − δ_c‖² / Δ²)`.

use crate::{MAX_DIMS_PER_JOINT, NnError};
use alloc::{format, vec, vec::Vec};

/// How [`GridSpec::width`] enters the Gaussian.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WidthConvention {
    /// The paper's (24): `exp(−‖x − c‖² / Δ²)`, `width = Δ`. Default.
    #[default]
    Delta,
    /// The common statistics form `exp(−‖x − c‖² / (2b²))`, `width = b`
    /// (equivalent to `Δ = √2·b`).
    TwoBSquared,
}

/// Centres and width of one joint's sub-network (the conventional RBF uses
/// the same levels for every joint's block of `Z`).
#[derive(Debug, Clone, PartialEq)]
pub struct GridSpec {
    /// One level list per input dimension of ONE joint (length `d`); each list
    /// non-empty and finite. The paper: `vec![vec![-1.0, 1.0]; 4]`.
    pub levels: Vec<Vec<f64>>,
    /// Width `Δ` (or `b`, see `width_convention`), same unit as the inputs, `> 0`.
    pub width: f64,
    /// How `width` enters the Gaussian; default [`WidthConvention::Delta`].
    pub width_convention: WidthConvention,
}

impl GridSpec {
    /// `d` input dimensions that all use the same `levels`, width `Δ`
    /// ([`WidthConvention::Delta`]). The paper: `GridSpec::uniform(4, &[-1.0, 1.0], Δ)`.
    pub fn uniform(d: usize, levels: &[f64], width: f64) -> Self {
        Self {
            levels: vec![levels.to_vec(); d],
            width,
            width_convention: WidthConvention::Delta,
        }
    }

    /// The denominator of the exponent: `Δ²` or `2b²`.
    pub fn denominator(&self) -> f64 {
        match self.width_convention {
            WidthConvention::Delta => self.width * self.width,
            WidthConvention::TwoBSquared => 2.0 * self.width * self.width,
        }
    }
}

/// A validated [`GridSpec`], flattened for the hot loops.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// All levels, dimension after dimension.
    levels: Vec<f64>,
    /// `offsets[i]..offsets[i+1]` are the levels of dimension `i` (length `d+1`).
    offsets: Vec<usize>,
    /// `1 / (Δ²)` or `1 / (2b²)`.
    inv_denom: f64,
    /// Nodes per joint `p = Π m_i`.
    nodes_per_joint: usize,
    /// Every dimension has exactly two levels (the paper's grid): the
    /// regressor takes [`Grid::two_level_gaussians`].
    two_level: bool,
    spec: GridSpec,
}

impl Grid {
    /// Validates `spec`: `d ≥ 1`, `d ≤ MAX_DIMS_PER_JOINT`, non-empty finite level
    /// lists, finite positive width, and `Π m_i` representable.
    pub fn new(spec: &GridSpec) -> Result<Self, NnError> {
        let d = spec.levels.len();
        if d == 0 {
            return Err(NnError::NoInputDims);
        }
        if d > MAX_DIMS_PER_JOINT {
            return Err(NnError::TooManyInputDims {
                d,
                max: MAX_DIMS_PER_JOINT,
            });
        }
        if !(spec.width.is_finite() && spec.width > 0.0) {
            return Err(NnError::InvalidWidth { width: spec.width });
        }
        let denom = spec.denominator();
        if !(denom.is_finite() && denom > 0.0) {
            return Err(NnError::InvalidWidth { width: spec.width });
        }
        let mut levels = Vec::new();
        let mut offsets = vec![0];
        for (dim, l) in spec.levels.iter().enumerate() {
            if l.is_empty() {
                return Err(NnError::EmptyLevels { dim });
            }
            if let Some((index, &value)) = l.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(NnError::NonFiniteLevel { dim, index, value });
            }
            levels.extend_from_slice(l);
            offsets.push(levels.len());
        }
        let counts: Vec<usize> = spec.levels.iter().map(Vec::len).collect();
        let p = crate::size::nodes_per_joint(&counts)
            .and_then(crate::size::to_usize)
            .ok_or_else(|| NnError::TooLarge {
                what: format!("sub-network with level counts {counts:?}"),
                bytes: u128::MAX,
                limit: crate::size::DEFAULT_MAX_BYTES,
            })?;
        Ok(Self {
            two_level: spec.levels.iter().all(|l| l.len() == 2),
            levels,
            offsets,
            inv_denom: 1.0 / denom,
            nodes_per_joint: p,
            spec: spec.clone(),
        })
    }

    /// Input dimensions per joint, `d`.
    #[inline]
    pub fn dims(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Levels of input dimension `i` (`m_i` values).
    #[inline]
    pub fn levels(&self, i: usize) -> &[f64] {
        &self.levels[self.offsets[i]..self.offsets[i + 1]]
    }

    /// Level count `m_i` of dimension `i`.
    #[inline]
    pub fn count(&self, i: usize) -> usize {
        self.offsets[i + 1] - self.offsets[i]
    }

    /// Nodes per joint sub-network, `p = Π_i m_i` (`m^d`).
    #[inline]
    pub fn nodes_per_joint(&self) -> usize {
        self.nodes_per_joint
    }

    /// `1/Δ²` (or `1/(2b²)`).
    #[inline]
    pub fn inv_denominator(&self) -> f64 {
        self.inv_denom
    }

    /// The spec this grid was built from.
    pub fn spec(&self) -> &GridSpec {
        &self.spec
    }

    /// Centre `δ_c` of node `c` of one sub-network (length `d`), written into
    /// `out`. Panics if `c ≥ p` or `out.len() != d`.
    #[track_caller]
    pub fn centre(&self, c: usize, out: &mut [f64]) {
        assert!(c < self.nodes_per_joint, "node {c} out of range");
        assert_eq!(out.len(), self.dims(), "centre length");
        let mut rest = c;
        for (i, o) in out.iter_mut().enumerate() {
            let m = self.count(i);
            *o = self.levels(i)[rest % m];
            rest /= m;
        }
    }

    /// One sub-network's Gaussians `f_c(ξ)` (length `p`, node order) written
    /// into `out` as products of per-dimension factors,
    /// `f_c = Π_i e_{i,c_i}`, `e_{i,l} = exp(−(ξ_i − level_{i,l})²/Δ²)`
    /// (`exp` of a sum of squares is the product of the `exp`s): `Σ m_i`
    /// exponentials and about `2p` multiplications instead of `p` exponentials.
    /// Returns `σ = Σ_c f_c = Π_i Σ_l e_{i,l}` (the same products as
    /// [`gaussian_sum`](Self::gaussian_sum), bit for bit).
    ///
    /// With `normalise` each dimension's factors are shifted by their
    /// smallest squared distance and divided by their sum, so `out` holds
    /// `f_c/σ` (every factor in `(0, 1]`, the largest ≥ `1/m_i`, so nothing
    /// underflows to an all-zero block) and the return value is 1.
    ///
    /// Against the direct per-node form `exp(−‖ξ − δ_c‖²/Δ²)` the relative
    /// difference is a few ulp plus `ε·‖ξ − δ_c‖²/Δ²` (the rounding of the
    /// argument of the direct form); nn's tests bound it (docs/performance.md).
    /// In-place tensor expansion, `O(p)` work, no allocation.
    #[inline]
    pub(crate) fn product_gaussians(&self, xi: &[f64], out: &mut [f64], normalise: bool) -> f64 {
        debug_assert_eq!(xi.len(), self.dims());
        debug_assert_eq!(out.len(), self.nodes_per_joint);
        if self.two_level {
            self.two_level_gaussians(xi, out, normalise)
        } else {
            self.general_gaussians(xi, out, normalise)
        }
    }

    /// [`product_gaussians`](Self::product_gaussians) for any level counts.
    #[inline]
    fn general_gaussians(&self, xi: &[f64], out: &mut [f64], normalise: bool) -> f64 {
        out[0] = 1.0;
        let mut sz = 1;
        let mut sigma = 1.0;
        for (i, &x) in xi.iter().enumerate() {
            let m = self.count(i);
            if m == 2 {
                // Two levels (the paper's grid): one pass over the source
                // block fills both halves; the same values as the general
                // path below, bit for bit.
                let mut e = [0.0; 2];
                self.level_factors(i, x, normalise, |l, v| e[l] = v);
                let [e0, e1] = e;
                let sum = e0 + e1;
                let scale = if normalise { 1.0 / sum } else { 1.0 };
                let (e0, e1) = (e0 * scale, e1 * scale);
                let (lo, hi) = out[..2 * sz].split_at_mut(sz);
                for (l, h) in lo.iter_mut().zip(hi.iter_mut()) {
                    *h = *l * e1;
                    *l *= e0;
                }
                sigma *= sum;
                sz *= 2;
                continue;
            }
            // The factors of levels l ≥ 1 are parked at out[l·sz], the first
            // entry of the block they are about to fill (not yet written).
            let (mut e0, mut sum) = (0.0, 0.0);
            self.level_factors(i, x, normalise, |l, e| {
                if l == 0 {
                    (e0, sum) = (e, e);
                } else {
                    sum += e;
                    out[l * sz] = e;
                }
            });
            let scale = if normalise { 1.0 / sum } else { 1.0 };
            // Highest level first so that block 0 (the source) is scaled last.
            for l in (1..m).rev() {
                let e = out[l * sz] * scale;
                let (src, dst) = out.split_at_mut(l * sz);
                for (d, s) in dst[..sz].iter_mut().zip(&src[..sz]) {
                    *d = s * e;
                }
            }
            let e = e0 * scale;
            for v in &mut out[..sz] {
                *v *= e;
            }
            sigma *= sum;
            sz *= m;
        }
        if normalise { 1.0 } else { sigma }
    }

    /// The factors `e_{i,l} = exp(−(ξ_i − c_l)²/Δ²)` of dimension `i` at
    /// `x` (normalised: `exp(−((ξ_i − c_l)²/Δ² − min_l …))`), handed to
    /// `f(l, e)` in level order; the exponentials are taken up to sixteen at
    /// a time by [`lanes::exp_in_place`], so every path of the grid has the
    /// same bits as the batched two-level one.
    #[inline]
    fn level_factors(&self, i: usize, x: f64, normalise: bool, mut f: impl FnMut(usize, f64)) {
        let (lv, inv) = (self.levels(i), self.inv_denom);
        let r0 = if normalise {
            lv.iter()
                .map(|&c| (x - c) * (x - c) * inv)
                .fold(f64::INFINITY, f64::min)
        } else {
            0.0
        };
        let mut buf = [0.0; 16];
        for (k, chunk) in lv.chunks(16).enumerate() {
            for (b, &c) in buf.iter_mut().zip(chunk) {
                *b = if normalise {
                    -((x - c) * (x - c) * inv - r0)
                } else {
                    -(x - c) * (x - c) * inv
                };
            }
            let e = &mut buf[..chunk.len()];
            lanes::exp_in_place(e);
            for (j, &v) in e.iter().enumerate() {
                f(16 * k + j, v);
            }
        }
    }

    /// Every dimension has two levels (the paper's grid): the regressor
    /// takes the batched two-level path ([`two_level_exponents`](Self::two_level_exponents),
    /// one [`lanes::exp_in_place`] for all joints, [`two_level_expand`](Self::two_level_expand)).
    #[inline]
    pub(crate) fn is_two_level(&self) -> bool {
        self.two_level
    }

    /// The squared distances `r_l = (ξ_i − c_l)²/Δ²` of dimension `i` to its
    /// two levels.
    #[inline(always)]
    fn two_level_r(&self, i: usize, x: f64) -> (f64, f64) {
        let (c0, c1) = (self.levels[2 * i], self.levels[2 * i + 1]);
        let inv = self.inv_denom;
        ((x - c0) * (x - c0) * inv, (x - c1) * (x - c1) * inv)
    }

    /// Exponentials per dimension of the two-level path: 1 normalised, 2
    /// otherwise.
    #[inline]
    pub(crate) fn two_level_exps_per_dim(normalise: bool) -> usize {
        if normalise { 1 } else { 2 }
    }

    /// The arguments of the two-level factors' exponentials for one joint's
    /// `ξ` (length `d`) into `out` (length `d·k`, `k` of
    /// [`two_level_exps_per_dim`](Self::two_level_exps_per_dim)):
    /// `(−r_0, −r_1)` per dimension, or normalised `−(r_far − r_near)`
    /// (the nearer level's shifted factor is `exp(−0) = 1` exactly, so it
    /// needs none).
    #[inline]
    pub(crate) fn two_level_exponents(&self, xi: &[f64], normalise: bool, out: &mut [f64]) {
        if normalise {
            for (i, (o, &x)) in out.iter_mut().zip(xi).enumerate() {
                let (r0, r1) = self.two_level_r(i, x);
                *o = if r0 <= r1 { -(r1 - r0) } else { -(r0 - r1) };
            }
        } else {
            for (i, (o, &x)) in out.chunks_exact_mut(2).zip(xi).enumerate() {
                let (r0, r1) = self.two_level_r(i, x);
                o[0] = -r0;
                o[1] = -r1;
            }
        }
    }

    /// One joint's Gaussians (length `p`, node order) from the
    /// exponentials `exps` of its [`two_level_exponents`](Self::two_level_exponents):
    /// per dimension the factors `(e_0, e_1)` (normalised: the far one and
    /// `1`, both divided by their sum), then the tensor expansion
    /// `out[c] = ((e_{0,c_0}·e_{1,c_1})·…)`, unrolled at `d = 4` (the paper's
    /// `ξ_j`). Returns `σ = Π_i (e_{i,0} + e_{i,1})` (1 when normalised). The
    /// same values as [`general_gaussians`](Self::general_gaussians) bit for bit.
    #[inline]
    pub(crate) fn two_level_expand(
        &self,
        xi: &[f64],
        normalise: bool,
        exps: &[f64],
        out: &mut [f64],
    ) -> f64 {
        let factors = |i: usize, x: f64| -> (f64, f64, f64) {
            if normalise {
                let (r0, r1) = self.two_level_r(i, x);
                let (e0, e1) = if r0 <= r1 {
                    (1.0, exps[i])
                } else {
                    (exps[i], 1.0)
                };
                let sum = e0 + e1;
                let scale = 1.0 / sum;
                (e0 * scale, e1 * scale, sum)
            } else {
                let (e0, e1) = (exps[2 * i], exps[2 * i + 1]);
                (e0, e1, e0 + e1)
            }
        };
        let mut sigma = 1.0;
        if let (Ok(xi), Ok(out)) = (
            <&[f64; 4]>::try_from(xi),
            <&mut [f64; 16]>::try_from(&mut *out),
        ) {
            let mut e = [(0.0, 0.0); 4];
            for (i, (ei, &x)) in e.iter_mut().zip(xi).enumerate() {
                let (e0, e1, sum) = factors(i, x);
                *ei = (e0, e1);
                sigma *= sum;
            }
            // out[c0 + 2c1 + 4c2 + 8c3] = ((e0[c0]·e1[c1])·e2[c2])·e3[c3]
            let a = [e[0].0, e[0].1];
            let b: [f64; 4] = expand(&a, e[1]);
            let c: [f64; 8] = expand(&b, e[2]);
            *out = expand(&c, e[3]);
        } else {
            out[0] = 1.0;
            let mut sz = 1;
            for (i, &x) in xi.iter().enumerate() {
                let (e0, e1, sum) = factors(i, x);
                let (lo, hi) = out[..2 * sz].split_at_mut(sz);
                for (l, h) in lo.iter_mut().zip(hi.iter_mut()) {
                    *h = *l * e1;
                    *l *= e0;
                }
                sigma *= sum;
                sz *= 2;
            }
        }
        if normalise { 1.0 } else { sigma }
    }

    /// [`product_gaussians`](Self::product_gaussians) for a grid whose every
    /// dimension has two levels `(c_0, c_1)`, one joint at a time:
    /// [`two_level_exponents`](Self::two_level_exponents), their `exp`, and
    /// [`two_level_expand`](Self::two_level_expand). (The DCRBF batches the
    /// first two over all joints.)
    #[inline]
    fn two_level_gaussians(&self, xi: &[f64], out: &mut [f64], normalise: bool) -> f64 {
        let k = Self::two_level_exps_per_dim(normalise) * xi.len();
        let mut exps = [0.0; 2 * crate::MAX_DIMS_PER_JOINT];
        self.two_level_exponents(xi, normalise, &mut exps[..k]);
        lanes::exp_in_place(&mut exps[..k]);
        self.two_level_expand(xi, normalise, &exps[..k], out)
    }

    /// `Σ_c f_c(ξ) = Π_i Σ_l exp(−(ξ_i − level_{i,l})²/Δ²)`: the sum of one
    /// sub-network's Gaussians in `O(Σ m_i)` exponentials (product structure).
    #[inline]
    pub(crate) fn gaussian_sum(&self, xi: &[f64]) -> f64 {
        let mut prod = 1.0;
        for (i, &x) in xi.iter().enumerate() {
            let mut sum = 0.0;
            self.level_factors(i, x, false, |l, e| {
                sum = if l == 0 { e } else { sum + e };
            });
            prod *= sum;
        }
        prod
    }
}

/// One two-level step of the tensor expansion: `[src·e0, src·e1]` (the
/// block of level 0, then that of level 1).
#[inline(always)]
fn expand<const M: usize, const N: usize>(src: &[f64; M], (e0, e1): (f64, f64)) -> [f64; N] {
    debug_assert_eq!(N, 2 * M);
    let mut out = [0.0; N];
    let (lo, hi) = out.split_at_mut(M);
    for ((l, h), &v) in lo.iter_mut().zip(hi.iter_mut()).zip(src) {
        *l = v * e0;
        *h = v * e1;
    }
    out
}

/// Gaussian `exp(−‖x − c‖²/den)` by the direct formula (`den = Δ²` or `2b²`,
/// see [`GridSpec::denominator`]). Panics if `x.len() != c.len()`.
#[track_caller]
pub fn gaussian(x: &[f64], c: &[f64], den: f64) -> f64 {
    assert_eq!(x.len(), c.len(), "gaussian: x and c lengths");
    let r2: f64 = x.iter().zip(c).map(|(a, b)| (a - b) * (a - b)).sum();
    lanes::math::exp(-r2 / den)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The two-level path (unrolled at d = 4, looped otherwise) gives the
    /// general path's values bit for bit, normalised or not, including inputs
    /// far from the centres and ties between the two levels.
    #[test]
    fn two_level_path_is_the_general_path_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(15);
        for d in 1..=6 {
            for trial in 0..50 {
                let levels: Vec<Vec<f64>> = (0..d)
                    .map(|_| {
                        let a: f64 = rng.random_range(-2.0..1.0);
                        vec![a, a + rng.random_range(0.1..2.0)]
                    })
                    .collect();
                let spec = GridSpec {
                    levels,
                    width: rng.random_range(0.3..3.0),
                    width_convention: WidthConvention::Delta,
                };
                let grid = Grid::new(&spec).unwrap();
                assert!(grid.two_level);
                let xi: Vec<f64> = (0..d)
                    .map(|i| match trial % 3 {
                        // exactly between the two levels: a tie
                        0 => 0.5 * (spec.levels[i][0] + spec.levels[i][1]),
                        1 => rng.random_range(-30.0..30.0),
                        _ => rng.random_range(-3.0..3.0),
                    })
                    .collect();
                let p = grid.nodes_per_joint();
                for normalise in [false, true] {
                    let (mut fast, mut slow) = (vec![0.0; p], vec![0.0; p]);
                    let sf = grid.two_level_gaussians(&xi, &mut fast, normalise);
                    let ss = grid.general_gaussians(&xi, &mut slow, normalise);
                    assert_eq!(sf.to_bits(), ss.to_bits(), "d {d} sigma");
                    for (a, b) in fast.iter().zip(&slow) {
                        assert_eq!(a.to_bits(), b.to_bits(), "d {d}, {normalise}: {a} vs {b}");
                    }
                }
            }
        }
    }
}
