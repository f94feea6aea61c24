//! The one interface both networks share, and the adaptive state it acts on.
//!
//! A network here is *structure only* (centres, width, layout): it maps an
//! input `Z` to a regressor vector `S(Z)` (conventional RBF, eq. 29) or
//! `S'(Z)` (DCRBF, eq. 36). The weights are a separate value, [`Weights`],
//! owned by whoever adapts them (the controller), and the regressor lands in a
//! caller's buffer. Nothing in this module allocates after construction.

use crate::NnError;
use crate::size::SizeLimit;
use alloc::{format, vec, vec::Vec};

/// Weight matrix `Ŵ` of a network, `num_nodes × num_outputs`, stored
/// column-major: column `γ` is `Ŵ_γ` (eq. 28 for the conventional RBF,
/// `Ŵ_{k,γ}` of eq. 35 for the DCRBF). The network output is `Ŵᵀ S`.
#[derive(Debug, Clone, PartialEq)]
pub struct Weights {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl Weights {
    /// All-zero weights, `rows × cols` (nodes × outputs).
    ///
    /// Allocates `rows·cols` values and aborts if the system refuses; when the
    /// size comes from user input use [`Weights::try_zeros`] instead.
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Self {
            rows,
            cols,
            data: vec![0.0; rows * cols],
        }
    }

    /// All-zero weights that never abort: [`NnError::TooLarge`] (with the
    /// bytes) when `rows·cols` overflows, exceeds `limit`, or the system
    /// refuses the allocation (`try_reserve_exact`).
    pub fn try_zeros(rows: usize, cols: usize, limit: SizeLimit) -> Result<Self, NnError> {
        let what = || format!("weights {rows} × {cols} f64");
        let count = (rows as u128).checked_mul(cols as u128);
        limit.check(what, count.and_then(crate::size::checked_bytes))?;
        let len = rows.checked_mul(cols).ok_or_else(|| NnError::TooLarge {
            what: what(),
            bytes: u128::MAX,
            limit: limit.max_bytes,
        })?;
        let data = crate::size::try_zeroed_vec(len, limit, &what())?;
        Ok(Self { rows, cols, data })
    }

    /// Weights filled with one value `v` (e.g. a scenario's initial weight).
    pub fn filled(rows: usize, cols: usize, v: f64) -> Self {
        Self {
            rows,
            cols,
            data: vec![v; rows * cols],
        }
    }

    /// Wraps column-major data. Returns `None` when `data.len() != rows·cols`.
    pub fn from_col_major(rows: usize, cols: usize, data: Vec<f64>) -> Option<Self> {
        (data.len() == rows * cols).then_some(Self { rows, cols, data })
    }

    /// Number of rows: the regressor length (nodes).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns: the outputs (one per joint in the controller).
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Column-major storage, length `rows·cols`.
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }

    /// Mutable column-major storage, length `rows·cols`.
    pub fn as_mut_slice(&mut self) -> &mut [f64] {
        &mut self.data
    }

    /// Column `γ`, i.e. `Ŵ_γ` (length `rows`). Panics if `γ ≥ cols`.
    #[track_caller]
    pub fn column(&self, gamma: usize) -> &[f64] {
        assert!(
            gamma < self.cols,
            "column {gamma} out of range ({} columns)",
            self.cols
        );
        &self.data[gamma * self.rows..(gamma + 1) * self.rows]
    }

    /// Mutable column `γ`. Panics if `γ ≥ cols`.
    #[track_caller]
    pub fn column_mut(&mut self, gamma: usize) -> &mut [f64] {
        assert!(
            gamma < self.cols,
            "column {gamma} out of range ({} columns)",
            self.cols
        );
        &mut self.data[gamma * self.rows..(gamma + 1) * self.rows]
    }

    /// Euclidean norm of column `γ`, `‖Ŵ_γ‖` (the quantity of Figs 4f/5f).
    pub fn column_norm(&self, gamma: usize) -> f64 {
        lanes::math::sqrt(self.column(gamma).iter().map(|w| w * w).sum::<f64>())
    }

    /// `y = Ŵᵀ s` (eqs 23, 34): `y_γ = Σ_i Ŵ_{iγ} s_i`.
    ///
    /// Panics (documented assert) if `s.len() != rows` or `y.len() != cols`.
    #[track_caller]
    pub fn output_into(&self, s: &[f64], y: &mut [f64]) {
        assert_eq!(s.len(), self.rows, "regressor length");
        assert_eq!(y.len(), self.cols, "output length");
        for (g, yg) in y.iter_mut().enumerate() {
            let col = &self.data[g * self.rows..(g + 1) * self.rows];
            *yg = col.iter().zip(s).map(|(w, s)| w * s).sum();
        }
    }
}

/// Learning rate `Q_γ` of the adaptive law (50) for one output `γ`.
#[derive(Debug, Clone, PartialEq)]
pub enum LearningGain {
    /// `Q_γ = q·I`, `q > 0`.
    Scalar(f64),
    /// `Q_γ = diag(q_1, …, q_N)`, one positive entry per node (length `N = rows`).
    Diagonal(Vec<f64>),
}

impl LearningGain {
    /// Entry `i` of the diagonal of `Q_γ`.
    #[inline]
    pub fn at(&self, i: usize) -> f64 {
        match self {
            LearningGain::Scalar(q) => *q,
            LearningGain::Diagonal(d) => d[i],
        }
    }
}

/// Gains of the σ-modified gradient law (50),
/// `Ŵ̇_{k,γ} = Q_γ [S'(Z) z_γ − θ_γ Ŵ_{k,γ}]`, one `Q_γ` and one `θ_γ` per output.
///
/// Stability (58) needs `0 < θ_γ < √2`; the controller validates that, this
/// type only carries the numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct SigmaModification {
    /// `Q_γ`, one per output (length `cols`).
    pub q: Vec<LearningGain>,
    /// `θ_γ`, one per output (length `cols`), dimensionless.
    pub theta: Vec<f64>,
}

/// What both the conventional RBF and the DCRBF offer the controller.
///
/// Every method writes into caller-provided storage and allocates nothing.
/// Length mismatches are programmer errors and panic with a message
/// (`#[track_caller]` asserts); user-facing validation happens at construction.
pub trait RbfNetwork {
    /// Input dimension `d·n` of `Z` (the paper: `4n`, ordered as eq. 65 /
    /// Fig. 2, joint-major: `[ξ_1, ξ_2, …, ξ_n]`, `ξ_j` of length `d`).
    fn input_dim(&self) -> usize;

    /// Regressor length: `m^{dn}` for the conventional RBF, `n·m^d` for the DCRBF.
    fn num_nodes(&self) -> usize;

    /// Writes the regressor (`S(Z)`, eq. 29, or `S'(Z)`, eq. 36) into `s`
    /// (length [`num_nodes`](Self::num_nodes)). `z` has length
    /// [`input_dim`](Self::input_dim) and must be finite.
    ///
    /// # Panics
    /// (documented asserts) on `z.len() != input_dim()`, `s.len() != num_nodes()`
    /// or a non-finite entry of `z`.
    fn regressor(&self, z: &[f64], s: &mut [f64]);

    /// [`regressor`](Self::regressor) with typed errors instead of the asserts:
    /// [`NnError::InputLength`] for a wrong `z` or `s` length,
    /// [`NnError::NonFiniteInput`] for a NaN/∞ in `z` (then `s` is untouched).
    /// Allocation-free like `regressor`.
    fn try_regressor(&self, z: &[f64], s: &mut [f64]) -> Result<(), NnError> {
        check_input(self.input_dim(), self.num_nodes(), z, s)?;
        self.regressor(z, s);
        Ok(())
    }

    /// Network output `y = Ŵᵀ s` (eq. 23 / 34) for a regressor computed by
    /// [`regressor`](Self::regressor).
    #[track_caller]
    fn output(&self, w: &Weights, s: &[f64], y: &mut [f64]) {
        assert_eq!(w.rows(), self.num_nodes(), "weight rows vs nodes");
        w.output_into(s, y);
    }

    /// Writes `Ŵ̇ = Q_γ[s·err_γ − θ_γ Ŵ_γ]` (eq. 50) into `dw` (same shape as `w`).
    /// `err` is the per-output error signal (`z` in the paper), length `cols`.
    #[track_caller]
    fn weight_derivative(
        &self,
        w: &Weights,
        s: &[f64],
        err: &[f64],
        law: &SigmaModification,
        dw: &mut Weights,
    ) {
        let (rows, cols) = (w.rows(), w.cols());
        assert_eq!(rows, self.num_nodes(), "weight rows vs nodes");
        assert_eq!(s.len(), rows, "regressor length");
        assert_eq!(err.len(), cols, "error length");
        assert_eq!((dw.rows(), dw.cols()), (rows, cols), "derivative shape");
        assert_eq!(law.q.len(), cols, "one Q per output");
        assert_eq!(law.theta.len(), cols, "one θ per output");
        for (g, &e) in err.iter().enumerate() {
            let (q, th) = (&law.q[g], law.theta[g]);
            let wg = w.column(g);
            let dg = &mut dw.as_mut_slice()[g * rows..(g + 1) * rows];
            match q {
                LearningGain::Scalar(q) => {
                    for ((d, &si), &wi) in dg.iter_mut().zip(s).zip(wg) {
                        *d = q * (si * e - th * wi);
                    }
                }
                LearningGain::Diagonal(qd) => {
                    assert_eq!(qd.len(), rows, "diagonal Q length");
                    for (((d, &si), &wi), &qi) in dg.iter_mut().zip(s).zip(wg).zip(qd) {
                        *d = qi * (si * e - th * wi);
                    }
                }
            }
        }
    }

    /// One explicit-Euler step of (50) over `dt` seconds, in place:
    /// `Ŵ_γ ← Ŵ_γ + dt·Q_γ[s·err_γ − θ_γ Ŵ_γ]`.
    #[track_caller]
    fn gradient_step(
        &self,
        w: &mut Weights,
        s: &[f64],
        err: &[f64],
        law: &SigmaModification,
        dt: f64,
    ) {
        let (rows, cols) = (w.rows(), w.cols());
        assert_eq!(rows, self.num_nodes(), "weight rows vs nodes");
        assert_eq!(s.len(), rows, "regressor length");
        assert_eq!(err.len(), cols, "error length");
        assert_eq!(law.q.len(), cols, "one Q per output");
        assert_eq!(law.theta.len(), cols, "one θ per output");
        for (g, &e) in err.iter().enumerate() {
            let (q, th) = (&law.q[g], law.theta[g]);
            let wg = w.column_mut(g);
            match q {
                LearningGain::Scalar(q) => {
                    let k = dt * q;
                    for (wi, &si) in wg.iter_mut().zip(s) {
                        *wi += k * (si * e - th * *wi);
                    }
                }
                LearningGain::Diagonal(qd) => {
                    assert_eq!(qd.len(), rows, "diagonal Q length");
                    for ((wi, &si), &qi) in wg.iter_mut().zip(s).zip(qd) {
                        *wi += dt * qi * (si * e - th * *wi);
                    }
                }
            }
        }
    }
}

/// The checks behind [`RbfNetwork::try_regressor`].
pub(crate) fn check_input(
    input_dim: usize,
    nodes: usize,
    z: &[f64],
    s: &[f64],
) -> Result<(), NnError> {
    if z.len() != input_dim {
        return Err(NnError::InputLength {
            what: "input Z",
            expected: input_dim,
            got: z.len(),
        });
    }
    if s.len() != nodes {
        return Err(NnError::InputLength {
            what: "regressor buffer",
            expected: nodes,
            got: s.len(),
        });
    }
    if let Some((index, &value)) = z.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(NnError::NonFiniteInput {
            what: "input Z",
            index,
            value,
        });
    }
    Ok(())
}

/// The documented asserts of [`RbfNetwork::regressor`].
#[track_caller]
#[inline]
pub(crate) fn assert_input<N: RbfNetwork + ?Sized>(net: &N, z: &[f64], s: &[f64]) {
    assert_eq!(z.len(), net.input_dim(), "input Z length");
    assert_eq!(s.len(), net.num_nodes(), "regressor buffer length");
    assert!(
        z.iter().all(|v| v.is_finite()),
        "input Z has a non-finite entry: {z:?}"
    );
}
