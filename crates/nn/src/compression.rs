//! The compression matrix `A` of eqs (30)–(33), sparse and dense.
//!
//! `A` is `N × n·p` (`N = p^n` conventional nodes, `p = m^d` nodes per joint).
//! Row `k` (conventional node, sub-indices `k_1, …, k_n`, joint 1 fastest as in
//! (29)) has exactly `n` ones, at columns `j·p + k_j`: block column 1 is the
//! identity `E` repeated, block column `j ≥ 2` is `ψ_{k_j}` of (30)–(32). Hence
//! `(A W_k)_k = Σ_j W_{k,(j,k_j)}` (eq. 37/38: an additive weight tensor) and
//! `(AᵀS)_{(j,c)} = Σ_{k: k_j = c} S_k = S'_{(j,c)}` (eq. 39).
//!
//! `rank(A) = n(p − 1) + 1` (erratum 6 in NOTES.md): `A` is not of full column
//! rank for `n ≥ 2` (adding `a_j·1` to block `j` with `Σ_j a_j = 0` changes
//! nothing), so `A†` must be a true pseudo-inverse, see [`crate::analysis`].

use crate::size::{self, SizeLimit};
use crate::{ConventionalRbf, Dcrbf, NnError};
use alloc::{format, vec, vec::Vec};
#[cfg(feature = "analysis")]
use faer::Mat;

/// The compression matrix `A` in implicit sparse form: one list of `n` column
/// indices per row, never stored — row `k`'s columns are computed from the
/// digits of `k` in base `p`. [`to_dense`](Self::to_dense) and
/// [`column_indices`](Self::column_indices) materialise it for small sizes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CompressionMatrix {
    n_joints: usize,
    nodes_per_joint: usize,
    rows: usize,
}

impl CompressionMatrix {
    /// `A` for `n_joints` joints of `nodes_per_joint = p` nodes each.
    /// [`NnError::TooLarge`] if `N = p^n` does not fit a `usize`; `ZeroJoints`
    /// for `n = 0`; `TooManyJoints` for `n > MAX_JOINTS`;
    /// [`NnError::InvalidParameter`] for `p = 0`.
    pub fn new(n_joints: usize, nodes_per_joint: usize) -> Result<Self, NnError> {
        crate::size::check_joints(n_joints)?;
        if nodes_per_joint == 0 {
            return Err(NnError::InvalidParameter {
                what: "nodes_per_joint",
                value: 0.0,
                reason: "must be ≥ 1",
            });
        }
        let rows = size::checked_pow(nodes_per_joint as u128, n_joints)
            .and_then(size::to_usize)
            .ok_or_else(|| NnError::TooLarge {
                what: format!("compression matrix rows {nodes_per_joint}^{n_joints}"),
                bytes: u128::MAX,
                limit: size::DEFAULT_MAX_BYTES,
            })?;
        Ok(Self {
            n_joints,
            nodes_per_joint,
            rows,
        })
    }

    /// The `A` linking a conventional RBF and a DCRBF on the same grid.
    /// [`NnError::Incompatible`] if their joints or grids differ.
    pub fn for_networks(conv: &ConventionalRbf, dc: &Dcrbf) -> Result<Self, NnError> {
        if conv.n_joints() != dc.n_joints() {
            return Err(NnError::Incompatible {
                reason: format!(
                    "joints: conventional {} vs DCRBF {}",
                    conv.n_joints(),
                    dc.n_joints()
                ),
            });
        }
        if conv.grid() != dc.grid() {
            return Err(NnError::Incompatible {
                reason: "the conventional RBF and the DCRBF use different grids".into(),
            });
        }
        Self::new(conv.n_joints(), conv.nodes_per_joint())
    }

    /// Rows `N = p^n`.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Columns `n·p`.
    pub fn cols(&self) -> usize {
        self.n_joints * self.nodes_per_joint
    }

    /// Joints `n`.
    pub fn n_joints(&self) -> usize {
        self.n_joints
    }

    /// Nodes per joint `p`.
    pub fn nodes_per_joint(&self) -> usize {
        self.nodes_per_joint
    }

    /// Expected rank `n(p − 1) + 1` (erratum 6).
    pub fn expected_rank(&self) -> usize {
        self.n_joints * (self.nodes_per_joint - 1) + 1
    }

    /// The `n` column indices of the ones in row `k`, `out[j] = j·p + k_j`.
    /// Panics if `k ≥ N` or `out.len() != n`.
    #[track_caller]
    pub fn row_columns(&self, k: usize, out: &mut [usize]) {
        assert!(k < self.rows, "row {k} out of range");
        assert_eq!(out.len(), self.n_joints, "one column per joint");
        let p = self.nodes_per_joint;
        let mut rest = k;
        for (j, o) in out.iter_mut().enumerate() {
            *o = j * p + rest % p;
            rest /= p;
        }
    }

    /// The sparse form materialised: row-major list of column indices,
    /// `N × n` (`list[k·n + j] = j·p + k_j`), checked against `limit`.
    pub fn column_indices(&self, limit: SizeLimit) -> Result<Vec<usize>, NnError> {
        let count = (self.rows as u128) * self.n_joints as u128;
        limit.check(
            || {
                format!(
                    "sparse compression matrix {} rows × {} indices",
                    self.rows, self.n_joints
                )
            },
            size::checked_bytes(count),
        )?;
        let mut v = Vec::new();
        v.try_reserve_exact(count as usize)
            .map_err(|_| NnError::TooLarge {
                what: "sparse compression matrix (allocation refused)".into(),
                bytes: count * 8,
                limit: limit.max_bytes,
            })?;
        let mut row = vec![0usize; self.n_joints];
        for k in 0..self.rows {
            self.row_columns(k, &mut row);
            v.extend_from_slice(&row);
        }
        Ok(v)
    }

    /// Dense `A` (faer `Mat`, `N × n·p`), checked against `limit` (`N·n·p·8` bytes).
    /// With the `analysis` feature (default).
    #[cfg(feature = "analysis")]
    pub fn to_dense(&self, limit: SizeLimit) -> Result<Mat<f64>, NnError> {
        let count = (self.rows as u128) * self.cols() as u128;
        limit.check(
            || {
                format!(
                    "dense compression matrix {} × {} f64",
                    self.rows,
                    self.cols()
                )
            },
            size::checked_bytes(count),
        )?;
        let mut a = Mat::<f64>::zeros(self.rows, self.cols());
        let mut row = vec![0usize; self.n_joints];
        for k in 0..self.rows {
            self.row_columns(k, &mut row);
            for &c in &row {
                a[(k, c)] = 1.0;
            }
        }
        Ok(a)
    }

    /// `out = A x` (`x` length `n·p`, `out` length `N`): `out_k = Σ_j x_{j·p+k_j}`.
    /// `O(N·n)`, no allocation. Panics on wrong lengths.
    #[track_caller]
    pub fn apply(&self, x: &[f64], out: &mut [f64]) {
        assert_eq!(x.len(), self.cols(), "x length");
        assert_eq!(out.len(), self.rows, "out length");
        let (n, p) = (self.n_joints, self.nodes_per_joint);
        let mut digits = [0usize; crate::MAX_JOINTS];
        for o in out.iter_mut() {
            *o = (0..n).map(|j| x[j * p + digits[j]]).sum();
            odometer(&mut digits[..n], p);
        }
    }

    /// `out = Aᵀ s` (`s` length `N`, `out` length `n·p`):
    /// `out_{(j,c)} = Σ_{k: k_j=c} s_k`. `O(N·n)`, no allocation.
    #[track_caller]
    pub fn apply_transpose(&self, s: &[f64], out: &mut [f64]) {
        assert_eq!(s.len(), self.rows, "s length");
        assert_eq!(out.len(), self.cols(), "out length");
        let (n, p) = (self.n_joints, self.nodes_per_joint);
        out.fill(0.0);
        let mut digits = [0usize; crate::MAX_JOINTS];
        for &sk in s {
            for j in 0..n {
                out[j * p + digits[j]] += sk;
            }
            odometer(&mut digits[..n], p);
        }
    }
}

/// Advances base-`p` digits (first fastest) by one.
#[inline]
pub(crate) fn odometer(digits: &mut [usize], p: usize) {
    for d in digits.iter_mut() {
        *d += 1;
        if *d < p {
            return;
        }
        *d = 0;
    }
}
