//! The dimension-compressed RBF network (DCRBF), eqs (34)–(36).

use crate::grid::Grid;
use crate::size::{self, SizeLimit};
use crate::{GridSpec, MAX_JOINTS, NnError, RbfNetwork};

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
        let mut sums = [0.0f64; MAX_JOINTS];
        for ((block, xi), sum) in s.chunks_exact_mut(p).zip(z.chunks_exact(d)).zip(&mut sums) {
            *sum = self.grid.product_gaussians(xi, block, self.normalise);
        }
        if self.normalise {
            return;
        }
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
}
