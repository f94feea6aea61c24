//! Recursive least squares, the online form of (5) (Lemma 2.5).
//!
//! The paper's (5), `W(i) = [φ(i)ᵀφ(i)]⁻¹ S(i) d(i) + W(i−1)`, is read in its
//! standard RLS form: `P(i) = [φ(i)ᵀφ(i) + δI]⁻¹` kept up to date by the
//! Sherman–Morrison formula, and `d(i) = g(i) − W(i−1)ᵀS(i)` the a-priori
//! error of sample `i`:
//!
//! ```text
//! π = P s,  k = π / (1 + sᵀπ),  e = g − Wᵀ s,
//! W ← W + k eᵀ,  P ← P − k πᵀ
//! ```
//!
//! initialised with `W = 0`, `P = δ⁻¹ I`. After samples `1..i` this is exactly
//! the ridge solution `W = (φᵀφ + δI)⁻¹ φᵀ g`, which tends to the batch `φ†g` as
//! `δ → 0` when `φ` has full column rank (checked in the tests).

use crate::size::{self, SizeLimit};
use crate::{NnError, Weights};

/// Recursive least-squares estimator of `W` (`nodes × outputs`).
///
/// Holds `P` (`nodes × nodes`) and one scratch vector, so [`Rls::update`] does
/// not allocate. Memory `nodes²·8` bytes, checked against the limit.
#[derive(Debug, Clone)]
pub struct Rls {
    nodes: usize,
    p: Vec<f64>,
    pi: Vec<f64>,
    w: Weights,
    samples: usize,
}

impl Rls {
    /// `W = 0`, `P = δ⁻¹I`; `delta > 0` and finite (small `δ` = weak prior;
    /// e.g. `1e-8` for a near-batch solution). Default [`SizeLimit`].
    pub fn new(nodes: usize, outputs: usize, delta: f64) -> Result<Self, NnError> {
        if !(delta.is_finite() && delta > 0.0) {
            return Err(NnError::InvalidParameter {
                what: "delta",
                value: delta,
                reason: "must be finite and > 0",
            });
        }
        let limit = SizeLimit::default();
        let len =
            size::to_usize((nodes as u128) * (nodes as u128)).ok_or_else(|| NnError::TooLarge {
                what: format!("RLS covariance {nodes} × {nodes}"),
                bytes: u128::MAX,
                limit: limit.max_bytes,
            })?;
        let mut p =
            size::try_zeroed_vec(len, limit, &format!("RLS covariance {nodes} × {nodes} f64"))?;
        for i in 0..nodes {
            p[i * nodes + i] = 1.0 / delta;
        }
        Ok(Self {
            nodes,
            p,
            pi: vec![0.0; nodes],
            w: Weights::try_zeros(nodes, outputs, limit)?,
            samples: 0,
        })
    }

    /// One sample: regressor `s` (length `nodes`), target `g` (length `outputs`).
    /// Panics on wrong lengths. No allocation.
    #[track_caller]
    pub fn update(&mut self, s: &[f64], g: &[f64]) {
        let n = self.nodes;
        assert_eq!(s.len(), n, "regressor length");
        assert_eq!(g.len(), self.w.cols(), "target length");
        // π = P s (P symmetric, column-major = row-major).
        for (i, pi) in self.pi.iter_mut().enumerate() {
            let row = &self.p[i * n..(i + 1) * n];
            *pi = row.iter().zip(s).map(|(a, b)| a * b).sum();
        }
        let denom = 1.0 + s.iter().zip(&self.pi).map(|(a, b)| a * b).sum::<f64>();
        for (gamma, &gg) in g.iter().enumerate() {
            let col = self.w.column_mut(gamma);
            let e = gg - col.iter().zip(s).map(|(a, b)| a * b).sum::<f64>();
            let f = e / denom;
            for (w, pi) in col.iter_mut().zip(&self.pi) {
                *w += pi * f;
            }
        }
        for i in 0..n {
            let ki = self.pi[i] / denom;
            let row = &mut self.p[i * n..(i + 1) * n];
            for (pij, pj) in row.iter_mut().zip(&self.pi) {
                *pij -= ki * pj;
            }
        }
        self.samples += 1;
    }

    /// Current estimate `W` (`nodes × outputs`).
    pub fn weights(&self) -> &Weights {
        &self.w
    }

    /// Current `P = (φᵀφ + δI)⁻¹`, `nodes × nodes`, column-major (symmetric).
    pub fn covariance(&self) -> &[f64] {
        &self.p
    }

    /// Samples absorbed so far.
    pub fn samples(&self) -> usize {
        self.samples
    }
}
