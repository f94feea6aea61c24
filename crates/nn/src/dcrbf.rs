//! The dimension-compressed RBF network (DCRBF), eqs (34)–(36).

use crate::grid::Grid;
use crate::size::{self, SizeLimit};
use crate::{GridSpec, MAX_DIMS_PER_JOINT, MAX_JOINTS, NnError, RbfNetwork};
use alloc::{format, string::ToString, vec::Vec};

/// Dimension-compressed RBF network, output `W_kᵀ S'(Z)` (eq. 34).
///
/// **Structure.** One sub-network per joint `j` on `ξ_j` (`d` inputs,
/// `p = m^d` Gaussian nodes `f^{(j)}_c = exp(−‖ξ_j − δ_c‖²/Δ²)`, eq. 26, centres of
/// [`Grid`], first input dimension fastest). `Z = [ξ_1, …, ξ_n]` (joint-major).
///
/// **Regressor** (eq. 36), `n·p` entries, block `j` at `j·p..(j+1)·p`:
///
/// `S'_{(j,c)}(Z) = f^{(j)}_c · Π_{l≠j} σ_l`,  `σ_l = Σ_k f^{(l)}_k`,
///
/// computed in `O(n·p)` with `n·Σ_i m_i` exponentials (`f^{(j)}_c` as the
/// product of per-dimension factors `exp(−(ξ_{j,i} − δ_{c,i})²/Δ²)`, see
/// docs/performance.md for the error against the direct per-node `exp`), never
/// forming the compression matrix `A` (yet equal to `AᵀS(Z)`, eq. 39). The products
/// `Π_{l≠j} σ_l` use prefix/suffix products, not a division of `Π σ` by `σ_j`,
/// so they stay exact when some `σ_l` underflows to 0.
///
/// **Scale.** `S'` carries the factor `Π_{l≠j} σ_l`, which grows or shrinks
/// like `σ^{n−1}`: with the paper's grid (`d = 4`, levels `{−1, 1}`) and
/// `Δ² = 2`, `σ` runs from 1.66 (`ξ` at a corner) to 2.17 (`ξ = 0`), so
/// `Π_{l≠j} σ_l` is between 21 and 103 at `n = 7`; with a smaller `Δ` and inputs
/// away from the centres it shrinks geometrically instead. [`Dcrbf::regressor_scale`] returns
/// `P(Z) = Π_l σ_l` and [`Dcrbf::block_sums`] the `σ_l`.
///
/// **Normalisation** (optional, off by default as printed). With
/// `normalise = true` the regressor is `S'(Z)/P(Z)`, i.e.
/// `S'_{(j,c)} = f^{(j)}_c / σ_j` — each block is a normalised RBF that sums to 1,
/// and `S'/P = Aᵀ(S/1ᵀS)` is the compression of the normalised conventional
/// RBF (`1ᵀS(Z) = P(Z)`). It is evaluated per input dimension: each
/// dimension's factors are shifted by their smallest squared distance
/// (log-sum-exp style) and divided by their sum, and `f^{(j)}_c/σ_j` is the
/// product of those normalised factors, so it is finite and sums to 1 (up to
/// rounding) for every finite input, even where every `f` underflows. It changes the function class and
/// the meaning of the weights, so it is not the paper's network.
#[derive(Debug, Clone, PartialEq)]
pub struct Dcrbf {
    grid: Grid,
    n_joints: usize,
    normalise: bool,
}

impl Dcrbf {
    /// A DCRBF for `n_joints` joints (`n·m^d` nodes), `normalise` as described
    /// on the type (the paper: `false`). Sized for `n_joints` outputs under the
    /// default [`SizeLimit`].
    ///
    /// Errors: [`NnError::ZeroJoints`], [`NnError::TooManyJoints`]
    /// (`n > MAX_JOINTS`), the [`GridSpec`] validation errors, [`NnError::TooLarge`].
    pub fn new(n_joints: usize, spec: &GridSpec, normalise: bool) -> Result<Self, NnError> {
        Self::with_limit(n_joints, spec, normalise, n_joints, SizeLimit::default())
    }

    /// As [`new`](Self::new), sized for `outputs` weight columns under `limit`.
    pub fn with_limit(
        n_joints: usize,
        spec: &GridSpec,
        normalise: bool,
        outputs: usize,
        limit: SizeLimit,
    ) -> Result<Self, NnError> {
        size::check_joints(n_joints)?;
        let grid = Grid::new(spec)?;
        let counts: Vec<usize> = (0..grid.dims()).map(|i| grid.count(i)).collect();
        let nodes = size::dcrbf_nodes(n_joints, &counts);
        let what = || {
            format!(
                "DCRBF, n = {n_joints} joints, level counts {counts:?}: {} nodes × ({outputs} outputs + 1 regressor) f64",
                nodes.map_or_else(|| "more than 2^128".to_string(), |v| v.to_string())
            )
        };
        limit.check(what, nodes.and_then(|v| size::network_bytes(v, outputs)))?;
        if nodes.and_then(size::to_usize).is_none() {
            return Err(NnError::TooLarge {
                what: what(),
                bytes: u128::MAX,
                limit: limit.max_bytes,
            });
        }
        Ok(Self {
            grid,
            n_joints,
            normalise,
        })
    }

    /// Number of joints `n` (sub-networks).
    pub fn n_joints(&self) -> usize {
        self.n_joints
    }

    /// Nodes per sub-network, `p = m^d`.
    pub fn nodes_per_joint(&self) -> usize {
        self.grid.nodes_per_joint()
    }

    /// Whether the regressor is normalised (see the type's docs).
    pub fn normalised(&self) -> bool {
        self.normalise
    }

    /// The validated grid of one sub-network.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// `σ_j = Σ_c f^{(j)}_c(ξ_j)` for every joint, into `out` (length `n`),
    /// in `O(n·Σm_i)` exponentials via the product structure of the grid.
    /// Panics on wrong lengths.
    #[track_caller]
    pub fn block_sums(&self, z: &[f64], out: &mut [f64]) {
        assert_eq!(z.len(), self.input_dim(), "input length");
        assert_eq!(out.len(), self.n_joints, "one sum per joint");
        for (o, xi) in out.iter_mut().zip(z.chunks_exact(self.grid.dims())) {
            *o = self.grid.gaussian_sum(xi);
        }
    }

    /// The scale `P(Z) = Π_l σ_l = 1ᵀS(Z)` of the printed regressor: block `j`
    /// of `S'` is `f^{(j)} · P/σ_j` (computed without the division). Underflows to
    /// 0 only when some `σ_l` does. Panics on wrong length.
    #[track_caller]
    pub fn regressor_scale(&self, z: &[f64]) -> f64 {
        assert_eq!(z.len(), self.input_dim(), "input length");
        z.chunks_exact(self.grid.dims())
            .map(|xi| self.grid.gaussian_sum(xi))
            .product()
    }
}

impl RbfNetwork for Dcrbf {
    fn input_dim(&self) -> usize {
        self.grid.dims() * self.n_joints
    }

    fn num_nodes(&self) -> usize {
        self.grid.nodes_per_joint() * self.n_joints
    }

    /// `S'(Z)` (eq. 36), or `S'(Z)/P(Z)` when normalised; `n·Σ_i m_i` exponentials.
    ///
    /// # Panics
    /// If `z.len() != d·n`, `s.len() != n·p`, or `z` has a non-finite entry
    /// (use [`RbfNetwork::try_regressor`] for a typed error).
    #[track_caller]
    fn regressor(&self, z: &[f64], s: &mut [f64]) {
        crate::network::assert_input(self, z, s);
        let (d, p, n) = (self.grid.dims(), self.grid.nodes_per_joint(), self.n_joints);
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        if d == 4
            && self.grid.is_two_level()
            && let Some(simd) = pulp::x86::V3::try_new()
        {
            return simd.vectorize(avx2::TwoLevelD4 {
                simd,
                grid: &self.grid,
                normalise: self.normalise,
                z,
                s,
            });
        }
        let mut sums = [0.0f64; MAX_JOINTS];
        if self.grid.is_two_level() {
            // The exponents of every joint go to the tail of `s` (`n·k ≤ n·p`
            // values, `k = d` or `2d` per joint and `p = 2^d ≥ 2d`), all
            // through one four-lane `exp`; then each joint's block is
            // expanded in order. Block j ends at `(j+1)·p ≤ e0 + (j+1)·k`,
            // so it never reaches the exponentials of a later joint, and its
            // own are copied out before it is written.
            let k = Grid::two_level_exps_per_dim(self.normalise) * d;
            let e0 = n * p - n * k;
            for (j, xi) in z.chunks_exact(d).enumerate() {
                let r = e0 + j * k..e0 + (j + 1) * k;
                self.grid.two_level_exponents(xi, self.normalise, &mut s[r]);
            }
            lanes::exp_in_place(&mut s[e0..]);
            let mut exps = [0.0f64; 2 * MAX_DIMS_PER_JOINT];
            for (j, (xi, sum)) in z.chunks_exact(d).zip(&mut sums).enumerate() {
                exps[..k].copy_from_slice(&s[e0 + j * k..e0 + (j + 1) * k]);
                let block = &mut s[j * p..(j + 1) * p];
                *sum = self
                    .grid
                    .two_level_expand(xi, self.normalise, &exps[..k], block);
            }
        } else {
            for ((block, xi), sum) in s.chunks_exact_mut(p).zip(z.chunks_exact(d)).zip(&mut sums) {
                *sum = self.grid.product_gaussians(xi, block, self.normalise);
            }
        }
        if !self.normalise {
            scale_blocks(s, &sums[..n], p);
        }
    }
}

/// Block `j` (length `p`) of `s` times `Π_{l≠j} σ_l` (`sums` = the `σ_l`),
/// from prefix and suffix products (no division, so a `σ_l` that underflows
/// to 0 zeroes the other blocks exactly instead of making NaN): the scale of
/// the printed regressor (36). One implementation for every path;
/// `#[inline(always)]`, so inside the AVX2 regressor it is compiled with
/// AVX2 too.
#[inline(always)]
fn scale_blocks(s: &mut [f64], sums: &[f64], p: usize) {
    let n = sums.len();
    // suffix[j] = Π_{l>j} σ_l; the prefix product runs alongside.
    let mut suffix = [1.0f64; MAX_JOINTS];
    for j in (0..n.saturating_sub(1)).rev() {
        suffix[j] = suffix[j + 1] * sums[j + 1];
    }
    let mut prefix = 1.0;
    for (j, block) in s.chunks_exact_mut(p).enumerate() {
        let scale = prefix * suffix[j];
        for v in block.iter_mut() {
            *v *= scale;
        }
        prefix *= sums[j];
    }
}

/// The regressor of the paper's grid (`d = 4`, two levels per dimension) in
/// AVX2 registers: one register holds a joint's four input dimensions, so
/// the squared distances, the `exp` ([`lanes::x86::exp_v3`]), the
/// normalisation and the tensor expansion (`2 → 4 → 8 → 16`, by lane
/// permutations and seven multiplications) are a few dozen vector
/// instructions per joint. Every lane performs the operations of the
/// portable path ([`Grid::two_level_exponents`], `exp`,
/// [`Grid::two_level_expand`], the prefix/suffix scale) in the same order,
/// so the result is the same bit for bit (tested in this module).
#[cfg(all(feature = "std", target_arch = "x86_64"))]
mod avx2 {
    use crate::MAX_JOINTS;
    use crate::grid::Grid;
    use core::arch::x86_64::__m256d;
    use pulp::f64x4;
    use pulp::x86::V3;

    pub(super) struct TwoLevelD4<'a> {
        pub(super) simd: V3,
        pub(super) grid: &'a Grid,
        pub(super) normalise: bool,
        pub(super) z: &'a [f64],
        pub(super) s: &'a mut [f64],
    }

    /// Lane permutation of `a` (`_mm256_permute4x64_pd`).
    #[inline(always)]
    fn perm<const IMM: i32>(simd: V3, a: f64x4) -> f64x4 {
        let a: __m256d = pulp::cast(a);
        pulp::cast(simd.avx2._mm256_permute4x64_pd::<IMM>(a))
    }

    impl pulp::NullaryFnOnce for TwoLevelD4<'_> {
        type Output = ();

        #[inline(always)]
        fn call(self) {
            let Self {
                simd,
                grid,
                normalise,
                z,
                s,
            } = self;
            let (l0, l1, l2, l3) = (
                grid.levels(0),
                grid.levels(1),
                grid.levels(2),
                grid.levels(3),
            );
            let c0 = f64x4(l0[0], l1[0], l2[0], l3[0]);
            let c1 = f64x4(l0[1], l1[1], l2[1], l3[1]);
            let inv = simd.splat_f64x4(grid.inv_denominator());
            let one = simd.splat_f64x4(1.0);
            let sign = simd.splat_f64x4(-0.0);
            let mut sums = [0.0f64; MAX_JOINTS];
            for ((xi, block), sum) in z.chunks_exact(4).zip(s.chunks_exact_mut(16)).zip(&mut sums) {
                let x: f64x4 = pulp::cast(<[f64; 4]>::try_from(xi).unwrap_or_default());
                let (d0, d1) = (simd.sub_f64x4(x, c0), simd.sub_f64x4(x, c1));
                let r0 = simd.mul_f64x4(simd.mul_f64x4(d0, d0), inv);
                let r1 = simd.mul_f64x4(simd.mul_f64x4(d1, d1), inv);
                let (e0, e1) = if normalise {
                    // −(r1 − r0) if r0 ≤ r1, else −(r0 − r1): both are −|r1 − r0|
                    let f = lanes::x86::exp_v3(
                        simd,
                        simd.xor_f64x4(simd.abs_f64x4(simd.sub_f64x4(r1, r0)), sign),
                    );
                    let near0 = simd.cmp_le_f64x4(r0, r1);
                    let e0 = simd.select_f64x4(near0, one, f);
                    let e1 = simd.select_f64x4(near0, f, one);
                    let scale = simd.div_f64x4(one, simd.add_f64x4(e0, e1));
                    (simd.mul_f64x4(e0, scale), simd.mul_f64x4(e1, scale))
                } else {
                    let e0 = lanes::x86::exp_v3(simd, simd.xor_f64x4(r0, sign));
                    let e1 = lanes::x86::exp_v3(simd, simd.xor_f64x4(r1, sign));
                    let t: [f64; 4] = pulp::cast(simd.add_f64x4(e0, e1));
                    *sum = ((t[0] * t[1]) * t[2]) * t[3];
                    (e0, e1)
                };
                // lo = [a0, a1, c0, c1], hi = [b0, b1, d0, d1] for dims a, b, c, d
                let lo: f64x4 =
                    pulp::cast(simd.avx._mm256_unpacklo_pd(pulp::cast(e0), pulp::cast(e1)));
                let hi: f64x4 =
                    pulp::cast(simd.avx._mm256_unpackhi_pd(pulp::cast(e0), pulp::cast(e1)));
                // [a0 b0, a1 b0, a0 b1, a1 b1]
                let l1 = simd.mul_f64x4(perm::<0x44>(simd, lo), perm::<0x50>(simd, hi));
                let (l2a, l2b) = (
                    simd.mul_f64x4(l1, perm::<0xAA>(simd, lo)),
                    simd.mul_f64x4(l1, perm::<0xFF>(simd, lo)),
                );
                let (d0, d1) = (perm::<0xAA>(simd, hi), perm::<0xFF>(simd, hi));
                let out: [f64x4; 4] = [
                    simd.mul_f64x4(l2a, d0),
                    simd.mul_f64x4(l2b, d0),
                    simd.mul_f64x4(l2a, d1),
                    simd.mul_f64x4(l2b, d1),
                ];
                let out: [f64; 16] = pulp::cast(out);
                block.copy_from_slice(&out);
            }
            if !normalise {
                super::scale_blocks(s, &sums[..z.len() / 4], 16);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The batched two-level regressor (exponents of all joints in the tail
    /// of `S′`, one four-lane `exp`, expansion in order) gives the per-joint
    /// path's values bit for bit, for every joint count and both
    /// normalisations, with inputs near and far from the centres.
    #[test]
    fn batched_two_level_regressor_is_the_per_joint_path_bit_for_bit() {
        for d in [1usize, 2, 4, 5] {
            let spec = GridSpec::uniform(d, &[-1.0, 1.0], 1.3);
            for n in 1..=9 {
                for normalise in [false, true] {
                    let net = Dcrbf::new(n, &spec, normalise).unwrap();
                    let p = net.nodes_per_joint();
                    let z: Vec<f64> = (0..n * d)
                        .map(|t| 2.5 * ((t as f64) * 0.77 + d as f64).sin() * (1 + t % 3) as f64)
                        .collect();
                    let mut s = vec![0.0; n * p];
                    net.regressor(&z, &mut s);
                    // per joint, then the prefix/suffix scale written out
                    let mut blocks = vec![0.0; n * p];
                    let mut sums = vec![0.0; n];
                    for j in 0..n {
                        sums[j] = net.grid.product_gaussians(
                            &z[j * d..(j + 1) * d],
                            &mut blocks[j * p..(j + 1) * p],
                            normalise,
                        );
                    }
                    for j in 0..n {
                        let (mut pre, mut suf) = (1.0, 1.0);
                        for &sl in &sums[..j] {
                            pre *= sl;
                        }
                        for &sl in sums[j + 1..].iter().rev() {
                            suf *= sl;
                        }
                        let scale = pre * suf;
                        for c in 0..p {
                            let want = if normalise {
                                blocks[j * p + c]
                            } else {
                                blocks[j * p + c] * scale
                            };
                            assert_eq!(
                                s[j * p + c].to_bits(),
                                want.to_bits(),
                                "d {d}, n {n}, normalise {normalise}, joint {j}, node {c}"
                            );
                        }
                    }
                }
            }
        }
    }
}
