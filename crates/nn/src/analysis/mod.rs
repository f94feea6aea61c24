//! Least-squares analysis of the DCRBF against the conventional RBF
//! (§3.2.4, eqs 40–46, Fig. 6), with faer.
//!
//! * [`pinv`], [`lstsq_min_norm`], [`numerical_rank`]: SVD based, tolerance
//!   `σ_i > max(rows, cols)·ε·σ_max` ([`pinv_tolerance`]).
//! * [`anova_projection`]: closed-form `A†W`, never forming `A`.
//! * [`kappa`]: `κ = E − AA†` (41) for small sizes.
//! * [`weight_analysis`]: every quantity of §3.2.4 plus the direct DCRBF fit
//!   (erratum 3) in one [`WeightAnalysis`].
//! * [`Rls`]: recursive least squares (5).
//!
//! Conversions between this crate's column-major slices and faer are
//! zero-copy views (`MatRef::from_column_major_slice`); there is no nalgebra here.

mod anova;
mod pinv;
mod rls;

pub use anova::{anova_projection, anova_projection_weights};
pub use pinv::{
    lstsq_min_norm, lstsq_truncated, numerical_rank, pinv, pinv_tolerance, singular_values,
};
pub use rls::Rls;

use crate::size::{self, SizeLimit};
use crate::{CompressionMatrix, ConventionalRbf, Dcrbf, NnError, RbfNetwork, Weights};
use faer::{Mat, MatRef};

/// Zero-copy faer view of [`Weights`] (`rows × cols`, column-major).
pub fn weights_view(w: &Weights) -> MatRef<'_, f64> {
    MatRef::from_column_major_slice(w.as_slice(), w.rows(), w.cols())
}

/// Copies a faer matrix into [`Weights`] (column-major).
pub fn weights_from_mat(m: MatRef<'_, f64>) -> Weights {
    let data: Vec<f64> = (0..m.ncols())
        .flat_map(|j| (0..m.nrows()).map(move |i| m[(i, j)]))
        .collect();
    Weights::from_col_major(m.nrows(), m.ncols(), data).expect("shape by construction")
}

/// `κ = E − AA†` (41), `N × N` dense, for `N·N·8` bytes within `limit`.
pub fn kappa(a: &CompressionMatrix, limit: SizeLimit) -> Result<Mat<f64>, NnError> {
    let n = a.rows() as u128;
    limit.check(
        || format!("κ = E − AA†, {} × {} f64", a.rows(), a.rows()),
        size::checked_bytes(n * n),
    )?;
    let ad = a.to_dense(limit)?;
    let apinv = pinv(ad.as_ref())?;
    let mut k = -(&ad * &apinv);
    for i in 0..a.rows() {
        k[(i, i)] += 1.0;
    }
    Ok(k)
}

/// How `W_k* = A†W*` (43) was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Projection {
    /// SVD pseudo-inverse of the dense `A` (small sizes).
    SvdPseudoinverse,
    /// Closed-form ANOVA projection ([`anova_projection`]), `A` never formed.
    AnovaClosedForm,
}

/// Size thresholds of [`weight_analysis_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalysisOptions {
    /// Per-matrix byte limit (`φ`, `φA`, dense `A`, `κ`); default 1 GiB.
    pub limit: SizeLimit,
    /// Use the dense `A` and its SVD pseudo-inverse when `N ≤ svd_max_rows`,
    /// else the closed form; default 4096.
    pub svd_max_rows: usize,
    /// Form `κ` explicitly and take `ε = κW*` when `N ≤ kappa_max_rows`
    /// (so `ΔW` shows rounding, as Fig. 6), else `ε = W* − AW_k*`
    /// (`ΔW` exactly 0); default 1024.
    pub kappa_max_rows: usize,
    /// Relative singular-value cut-off of the two fits `W* = φ†g` and
    /// `(φA)†g`: singular values `σ ≤ rcond·σ_max` are discarded
    /// ([`lstsq_truncated`]). Default `0` (the plain pseudo-inverse, machine
    /// cut-off [`pinv_tolerance`]). Samples along one trajectory make `φ`
    /// badly conditioned, and the plain pseudo-inverse then returns weights
    /// of order 1e9 that fit no better; `1e-8` is a sensible choice there.
    pub rcond: f64,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        Self {
            limit: SizeLimit::default(),
            svd_max_rows: 4096,
            kappa_max_rows: 1024,
            rcond: 0.0,
        }
    }
}

/// Everything §3.2.4 defines, for one training set. Norms are Frobenius over
/// all outputs unless said otherwise; matrices are `nodes × outputs`.
#[derive(Debug, Clone)]
pub struct WeightAnalysis {
    /// `W* = φ†g` (40), conventional weights, `N × outputs`.
    pub w_star: Weights,
    /// `W_k* = A†W*` (43), projected DCRBF weights, `n·p × outputs`.
    pub w_k_star: Weights,
    /// `W_k,direct = (φA)†g`: the DCRBF fitted directly (erratum 3).
    pub w_k_direct: Weights,
    /// `ε = κW* = W* − AW_k*` (44), `N × outputs`.
    pub eps: Weights,
    /// `ΔW = W* − AW_k* − ε` (Fig. 6), zero by construction (erratum 4).
    pub delta_w: Weights,
    /// `max |ΔW|`: rounding only.
    pub max_abs_delta_w: f64,
    /// `‖ε‖/‖W*‖` (0 when `W* = 0`).
    pub eps_rel: f64,
    /// `‖ε_γ‖` per output.
    pub eps_norms: Vec<f64>,
    /// `max_i |μ_γ(Z_i)|` over samples and outputs, `μ(Z) = εᵀS(Z)` (45).
    pub max_abs_mu: f64,
    /// `max_i |εᵀS(Z_i) − (W*ᵀS(Z_i) − W_k*ᵀS'(Z_i))|`: the identity (45) checked.
    pub mu_identity_gap: f64,
    /// `s = max_i ‖S(Z_i)‖` over the samples (the `s` of Lemma 2.2 on this set).
    pub s_bound: f64,
    /// Bound (46) per output, `μ̄_γ = ‖ε_γ‖·s`.
    pub mu_bound: Vec<f64>,
    /// `‖φW* − g‖_F`, conventional fit.
    pub residual_conventional: f64,
    /// `‖φA W_k* − g‖_F`, the projected DCRBF weights.
    pub residual_projected: f64,
    /// `‖φA W_k,direct − g‖_F` (≤ `residual_projected`, erratum 3).
    pub residual_direct: f64,
    /// How `W_k*` was computed.
    pub projection: Projection,
    /// `max |A†W*(SVD) − A†W*(closed form)|` when both were computed.
    pub anova_vs_svd: Option<f64>,
    /// Numerical rank of `φ` (SVD tolerance as [`pinv_tolerance`]).
    pub rank_phi: usize,
}

impl WeightAnalysis {
    /// `μ(Z) = εᵀS(Z)` (45) for a conventional regressor `s` (length `N`),
    /// into `out` (length outputs). Panics on wrong lengths.
    #[track_caller]
    pub fn mu(&self, s: &[f64], out: &mut [f64]) {
        self.eps.output_into(s, out);
    }
}

/// [`weight_analysis_with`] under [`AnalysisOptions::default`].
///
/// `z_samples`: row-major `n_samples × input_dim`; `targets`: row-major
/// `n_samples × n_outputs`. `dc` must be unnormalised (the printed `S'`).
pub fn weight_analysis(
    conv: &ConventionalRbf,
    dc: &Dcrbf,
    z_samples: &[f64],
    targets: &[f64],
) -> Result<WeightAnalysis, NnError> {
    weight_analysis_with(conv, dc, z_samples, targets, &AnalysisOptions::default())
}

fn frob(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn residual(phi: MatRef<'_, f64>, w: MatRef<'_, f64>, g: MatRef<'_, f64>) -> f64 {
    let r = phi * w - g;
    let mut acc = 0.0;
    for j in 0..r.ncols() {
        for i in 0..r.nrows() {
            acc += r[(i, j)] * r[(i, j)];
        }
    }
    acc.sqrt()
}

/// The analysis of §3.2.4 on one training set; see [`WeightAnalysis`].
///
/// Steps: `φ` (`n_s × N`, rows `S(Z_i)ᵀ`) and `φ_k = φA` (rows `S'(Z_i)ᵀ` from
/// `dc`, eq. 42) → `W* = φ†g` → `W_k* = A†W*` (SVD when `N ≤ svd_max_rows`,
/// also cross-checked against the closed form; closed form otherwise) →
/// `ε`, `ΔW`, `μ`, bound (46) → `W_k,direct = φ_k†g` and the three residuals.
///
/// Errors: [`NnError::Incompatible`] (networks on different grids/joints, or
/// `dc` normalised), [`NnError::InputLength`] (sample/target shapes),
/// [`NnError::NonFiniteInput`], [`NnError::TooLarge`], [`NnError::SvdNoConvergence`].
pub fn weight_analysis_with(
    conv: &ConventionalRbf,
    dc: &Dcrbf,
    z_samples: &[f64],
    targets: &[f64],
    opts: &AnalysisOptions,
) -> Result<WeightAnalysis, NnError> {
    let a = CompressionMatrix::for_networks(conv, dc)?;
    if dc.normalised() {
        return Err(NnError::Incompatible {
            reason: "the analysis needs the printed (unnormalised) S' = AᵀS".into(),
        });
    }
    let dim = conv.input_dim();
    if z_samples.is_empty() || !z_samples.len().is_multiple_of(dim) {
        return Err(NnError::InputLength {
            what: "z_samples (a positive multiple of input_dim)",
            expected: dim * (z_samples.len() / dim).max(1),
            got: z_samples.len(),
        });
    }
    let ns = z_samples.len() / dim;
    if targets.is_empty() || !targets.len().is_multiple_of(ns) {
        return Err(NnError::InputLength {
            what: "targets (n_samples × n_outputs)",
            expected: ns * (targets.len() / ns).max(1),
            got: targets.len(),
        });
    }
    let nout = targets.len() / ns;
    if let Some((index, &value)) = z_samples.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(NnError::NonFiniteInput {
            what: "z_samples",
            index,
            value,
        });
    }
    if let Some((index, &value)) = targets.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(NnError::NonFiniteInput {
            what: "targets",
            index,
            value,
        });
    }
    let (nn, nk) = (a.rows(), a.cols());
    opts.limit.check(
        || format!("interpolating matrix φ, {ns} × {nn} f64"),
        size::checked_bytes(ns as u128 * nn as u128),
    )?;
    opts.limit.check(
        || format!("weights {nn} × {nout} f64"),
        size::checked_bytes(nn as u128 * nout as u128 * 3),
    )?;

    // φ and φ_k, filled row by row from the networks' regressors.
    let mut s = vec![0.0; nn];
    let mut sk = vec![0.0; nk];
    let mut phi = Mat::<f64>::zeros(ns, nn);
    let mut phik = Mat::<f64>::zeros(ns, nk);
    for (i, z) in z_samples.chunks_exact(dim).enumerate() {
        conv.regressor(z, &mut s);
        dc.regressor(z, &mut sk);
        for (c, &v) in s.iter().enumerate() {
            phi[(i, c)] = v;
        }
        for (c, &v) in sk.iter().enumerate() {
            phik[(i, c)] = v;
        }
    }
    let g = Mat::from_fn(ns, nout, |i, c| targets[i * nout + c]);

    let w_star_m = lstsq_truncated(phi.as_ref(), g.as_ref(), "φ", opts.rcond)?;
    let w_star = weights_from_mat(w_star_m.as_ref());
    let closed = anova_projection_weights(&a, &w_star)?;

    let (w_k_star, projection, anova_vs_svd, eps) = if nn <= opts.svd_max_rows {
        let ad = a.to_dense(opts.limit)?;
        let apinv = pinv(ad.as_ref())?;
        let wk = weights_from_mat((&apinv * &w_star_m).as_ref());
        let diff = wk
            .as_slice()
            .iter()
            .zip(closed.as_slice())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        let eps = if nn <= opts.kappa_max_rows {
            let mut kap = -(&ad * &apinv);
            for i in 0..nn {
                kap[(i, i)] += 1.0;
            }
            weights_from_mat((&kap * &w_star_m).as_ref())
        } else {
            eps_from(&a, &w_star, &wk)?
        };
        (wk, Projection::SvdPseudoinverse, Some(diff), eps)
    } else {
        let eps = eps_from(&a, &w_star, &closed)?;
        (closed, Projection::AnovaClosedForm, None, eps)
    };

    // ΔW = W* − A W_k* − ε.
    let mut delta = Weights::try_zeros(nn, nout, opts.limit)?;
    let mut awk = vec![0.0; nn];
    for gm in 0..nout {
        a.apply(w_k_star.column(gm), &mut awk);
        let (ws, e) = (w_star.column(gm), eps.column(gm));
        for (((d, w), aw), ee) in delta.column_mut(gm).iter_mut().zip(ws).zip(&awk).zip(e) {
            *d = w - aw - ee;
        }
    }
    let max_abs_delta_w = delta.as_slice().iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let wn = frob(w_star.as_slice());
    let eps_rel = if wn > 0.0 {
        frob(eps.as_slice()) / wn
    } else {
        0.0
    };
    let eps_norms: Vec<f64> = (0..nout).map(|gm| eps.column_norm(gm)).collect();

    // μ over the samples and the identity (45).
    let (mut max_abs_mu, mut gap, mut s_bound) = (0.0f64, 0.0f64, 0.0f64);
    let (mut mu, mut y1, mut y2) = (vec![0.0; nout], vec![0.0; nout], vec![0.0; nout]);
    for z in z_samples.chunks_exact(dim) {
        conv.regressor(z, &mut s);
        dc.regressor(z, &mut sk);
        eps.output_into(&s, &mut mu);
        w_star.output_into(&s, &mut y1);
        w_k_star.output_into(&sk, &mut y2);
        s_bound = s_bound.max(frob(&s));
        for c in 0..nout {
            max_abs_mu = max_abs_mu.max(mu[c].abs());
            gap = gap.max((mu[c] - (y1[c] - y2[c])).abs());
        }
    }
    let mu_bound = eps_norms.iter().map(|e| e * s_bound).collect();

    let w_k_direct_m = lstsq_truncated(phik.as_ref(), g.as_ref(), "φA", opts.rcond)?;
    let rank_phi = numerical_rank(phi.as_ref())?;
    let residual_conventional = residual(phi.as_ref(), w_star_m.as_ref(), g.as_ref());
    let residual_projected = residual(phik.as_ref(), weights_view(&w_k_star), g.as_ref());
    let residual_direct = residual(phik.as_ref(), w_k_direct_m.as_ref(), g.as_ref());

    Ok(WeightAnalysis {
        w_star,
        w_k_star,
        w_k_direct: weights_from_mat(w_k_direct_m.as_ref()),
        eps,
        delta_w: delta,
        max_abs_delta_w,
        eps_rel,
        eps_norms,
        max_abs_mu,
        mu_identity_gap: gap,
        s_bound,
        mu_bound,
        residual_conventional,
        residual_projected,
        residual_direct,
        projection,
        anova_vs_svd,
        rank_phi,
    })
}

/// `ε = W* − A W_k*` column by column, without `κ`.
fn eps_from(a: &CompressionMatrix, w_star: &Weights, wk: &Weights) -> Result<Weights, NnError> {
    let mut eps = Weights::try_zeros(w_star.rows(), w_star.cols(), SizeLimit::default())?;
    for g in 0..w_star.cols() {
        let col = eps.column_mut(g);
        a.apply(wk.column(g), col);
        for (e, w) in col.iter_mut().zip(w_star.column(g)) {
            *e = w - *e;
        }
    }
    Ok(eps)
}
