//! The conventional tensor-grid RBF network, eqs (23)–(29).

use crate::grid::Grid;
use crate::size::{self, SizeLimit};
use crate::{GridSpec, MAX_JOINTS, NnError, RbfNetwork};
use alloc::{format, string::ToString, vec::Vec};

/// Conventional RBF network `F(Z) = Wᵀ S(Z)` (eq. 23) over `Z ∈ ℝ^{d·n}`.
///
/// **Input layout.** `Z` is joint-major, `[ξ_1, ξ_2, …, ξ_n]`, each `ξ_j` of
/// length `d` (the paper's Fig. 2 / (65); note (24) prints `Z` dimension-major,
/// `[e_1..e_n, z_1..z_n, …]`; only the order of the coordinates differs).
///
/// **Nodes.** `N = p^n = m^{dn}` nodes, every one a Gaussian of the whole input,
/// `S_k(Z) = exp(−‖Z − δ̄_k‖²/Δ²)` (eq. 24). Node `k = k_1 + p·(k_2 + p·(k_3 + …))`
/// has sub-indices `k_j ∈ 0..p` (joint 1 fastest, as (28), (29), (65)); inside
/// joint `j`, `k_j` is the [`Grid`] node index (first input dimension
/// fastest). Equivalently, the whole grid is the tensor product over the `d·n`
/// coordinates of `Z` in order, the first fastest. So `S_k = Π_j f^{(j)}_{k_j}`
/// (eq. 25).
///
/// [`RbfNetwork::regressor`] is the baseline of the paper's cost claim:
/// `O(N·d·n)` work and `N` exponentials. [`ConventionalRbf::regressor_factored`]
/// is a separate, named fast path using the product structure (25).
#[derive(Debug, Clone, PartialEq)]
pub struct ConventionalRbf {
    grid: Grid,
    n_joints: usize,
    num_nodes: usize,
}

impl ConventionalRbf {
    /// A conventional RBF for `n_joints` joints, `d = spec.levels.len()` inputs
    /// per joint, sized for `n_joints` outputs under the default
    /// [`SizeLimit`] (1 GiB for weights + one regressor).
    ///
    /// Errors: [`NnError::ZeroJoints`], [`NnError::TooManyJoints`], the
    /// [`GridSpec`] validation errors, and [`NnError::TooLarge`] (stating the
    /// bytes) when `N·(outputs + 1)·8` bytes exceed the limit — e.g. `n = 7`,
    /// `m = 2`, `d = 4`: `2²⁸·8·8 B ≈ 17.2 GB` (15 GB of weights).
    pub fn new(n_joints: usize, spec: &GridSpec) -> Result<Self, NnError> {
        Self::with_limit(n_joints, spec, n_joints, SizeLimit::default())
    }

    /// As [`new`](Self::new), sized for `outputs` weight columns under `limit`.
    pub fn with_limit(
        n_joints: usize,
        spec: &GridSpec,
        outputs: usize,
        limit: SizeLimit,
    ) -> Result<Self, NnError> {
        size::check_joints(n_joints)?;
        let grid = Grid::new(spec)?;
        let counts: Vec<usize> = (0..grid.dims()).map(|i| grid.count(i)).collect();
        let nodes = size::conventional_nodes(n_joints, &counts);
        let weight_bytes = nodes
            .and_then(|v| v.checked_mul(outputs as u128))
            .and_then(size::checked_bytes);
        let what = || {
            let show = |v: Option<u128>| {
                v.map_or_else(|| "more than 2^128".to_string(), |v| v.to_string())
            };
            format!(
                "conventional RBF, n = {n_joints} joints, level counts {counts:?}: {} nodes; weights {} × {outputs} f64 = {} bytes, plus a {}-node regressor",
                show(nodes),
                show(nodes),
                show(weight_bytes),
                show(nodes)
            )
        };
        limit.check(what, nodes.and_then(|v| size::network_bytes(v, outputs)))?;
        let num_nodes = nodes
            .and_then(size::to_usize)
            .ok_or_else(|| NnError::TooLarge {
                what: what(),
                bytes: u128::MAX,
                limit: limit.max_bytes,
            })?;
        Ok(Self {
            grid,
            n_joints,
            num_nodes,
        })
    }

    /// Number of joints `n`.
    pub fn n_joints(&self) -> usize {
        self.n_joints
    }

    /// The validated grid of one joint's block.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Nodes per joint block, `p = m^d`.
    pub fn nodes_per_joint(&self) -> usize {
        self.grid.nodes_per_joint()
    }

    /// Centre `δ̄_k` of node `k` (length `d·n`, joint-major), written into `out`.
    /// Panics if `k ≥ N` or `out.len() != d·n`.
    #[track_caller]
    pub fn centre(&self, k: usize, out: &mut [f64]) {
        assert!(k < self.num_nodes, "node {k} out of range");
        let (d, p) = (self.grid.dims(), self.grid.nodes_per_joint());
        assert_eq!(out.len(), d * self.n_joints, "centre length");
        let mut rest = k;
        for chunk in out.chunks_exact_mut(d) {
            self.grid.centre(rest % p, chunk);
            rest /= p;
        }
    }

    /// Product-structured fast path for the same `S(Z)` (eq. 25): the tensor
    /// product over the `d·n` coordinates of one-dimensional Gaussians, built in
    /// place in `s`: `Σ m_i·n` exponentials and `O(N)` multiplications. Agrees
    /// with [`RbfNetwork::regressor`] to rounding (relative ~`d·n·ε`).
    ///
    /// Panics like [`RbfNetwork::regressor`].
    #[track_caller]
    pub fn regressor_factored(&self, z: &[f64], s: &mut [f64]) {
        crate::network::assert_input(self, z, s);
        let inv = self.grid.inv_denominator();
        let d = self.grid.dims();
        s[0] = 1.0;
        let mut sz = 1;
        for (t, &x) in z.iter().enumerate() {
            let lv = self.grid.levels(t % d);
            for l in (0..lv.len()).rev() {
                let g = lanes::math::exp(-(x - lv[l]) * (x - lv[l]) * inv);
                if l == 0 {
                    for v in &mut s[..sz] {
                        *v *= g;
                    }
                } else {
                    let (src, dst) = s.split_at_mut(l * sz);
                    for (dv, sv) in dst[..sz].iter_mut().zip(&src[..sz]) {
                        *dv = sv * g;
                    }
                }
            }
            sz *= lv.len();
        }
    }
}

impl RbfNetwork for ConventionalRbf {
    fn input_dim(&self) -> usize {
        self.grid.dims() * self.n_joints
    }

    fn num_nodes(&self) -> usize {
        self.num_nodes
    }

    /// `S(Z)` by the definition (24): for every node `k`,
    /// `S_k = exp(−Σ_t (Z_t − δ̄_{k,t})²/Δ²)` over all `d·n` coordinates.
    ///
    /// # Panics
    /// If `z.len() != d·n`, `s.len() != N`, or `z` has a non-finite entry
    /// (use [`RbfNetwork::try_regressor`] for a typed error).
    #[track_caller]
    fn regressor(&self, z: &[f64], s: &mut [f64]) {
        crate::network::assert_input(self, z, s);
        let dn = z.len();
        let d = self.grid.dims();
        let inv = self.grid.inv_denominator();
        // Odometer over the d·n coordinates (coordinate 0 fastest): digits[t]
        // is node k's level index in coordinate t.
        let mut digits = [0usize; MAX_JOINTS * crate::MAX_DIMS_PER_JOINT];
        let mut counts = [0usize; MAX_JOINTS * crate::MAX_DIMS_PER_JOINT];
        let mut lv_ptr = [0usize; MAX_JOINTS * crate::MAX_DIMS_PER_JOINT];
        for t in 0..dn {
            counts[t] = self.grid.count(t % d);
            lv_ptr[t] = t % d;
        }
        for sk in s.iter_mut() {
            let mut r2 = 0.0;
            for t in 0..dn {
                let c = self.grid.levels(lv_ptr[t])[digits[t]];
                let diff = z[t] - c;
                r2 += diff * diff;
            }
            *sk = lanes::math::exp(-r2 * inv);
            for t in 0..dn {
                digits[t] += 1;
                if digits[t] < counts[t] {
                    break;
                }
                digits[t] = 0;
            }
        }
    }
}
