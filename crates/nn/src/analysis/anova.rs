//! Closed form of `A†W`: the first-order (ANOVA) projection, never forming `A`.
//!
//! View a weight column `W` (length `N = p^n`) as an `n`-way tensor of side `p`,
//! `W_{k_1…k_n}`. `A x` is the additive tensor `Σ_j x^{(j)}_{k_j}`, so the
//! least-squares fit of `A x ≈ W` is the orthogonal projection of `W` onto
//! additive tensors — its grand mean plus its main effects:
//! `μ + Σ_j (m_j(k_j) − μ)`, with `m_j(c) = mean{W_k : k_j = c}` and `μ` the mean
//! of all entries. Among the `x` that represent it (they differ by `a_j·1` per
//! block with `Σ a_j = 0`), the minimum-norm one has equal block sums, which
//! gives
//!
//! `x^{(j)}_c = m_j(c) − (n − 1)μ/n`  (= `(A†W)_{(j,c)}`).
//!
//! Cost `O(n·N)` time and `O(n·p)` memory, against `O(N·(np)²)` for an SVD of `A`.

use crate::compression::CompressionMatrix;
use crate::{NnError, Weights};

/// `out = A† w` for one column (`w` length `N`, `out` length `n·p`) by the
/// closed form above. Panics on wrong lengths. No allocation.
#[track_caller]
pub fn anova_projection(a: &CompressionMatrix, w: &[f64], out: &mut [f64]) {
    let (n, p) = (a.n_joints(), a.nodes_per_joint());
    assert_eq!(w.len(), a.rows(), "w length");
    assert_eq!(out.len(), a.cols(), "out length");
    // Block sums Σ_{k: k_j = c} W_k = (Aᵀw)_{(j,c)}.
    a.apply_transpose(w, out);
    let total: f64 = out[..p].iter().sum();
    let big_n = a.rows() as f64;
    let mu = total / big_n;
    let per_level = big_n / p as f64; // entries with k_j = c
    let shift = (n as f64 - 1.0) * mu / n as f64;
    for v in out.iter_mut() {
        *v = *v / per_level - shift;
    }
}

/// [`anova_projection`] applied to every column: `W_k = A†W` (`N × k` → `n·p × k`).
pub fn anova_projection_weights(a: &CompressionMatrix, w: &Weights) -> Result<Weights, NnError> {
    if w.rows() != a.rows() {
        return Err(NnError::InputLength {
            what: "W rows",
            expected: a.rows(),
            got: w.rows(),
        });
    }
    let mut out = Weights::try_zeros(a.cols(), w.cols(), crate::size::SizeLimit::default())?;
    for g in 0..w.cols() {
        anova_projection(a, w.column(g), out.column_mut(g));
    }
    Ok(out)
}
