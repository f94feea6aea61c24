//! SVD pseudo-inverse and minimum-norm least squares (rank-revealing).
//!
//! faer 0.24's `solve_lstsq` solvers are not rank-revealing (on a
//! rank-deficient matrix the SVD solve returns NaN, column-pivoted QR a
//! non-minimum-norm solution), so everything here goes through the thin SVD
//! `A = U Σ Vᵀ` and keeps the singular values above
//! [`pinv_tolerance`]`= max(rows, cols)·ε·σ_max` (the same rule as faer's
//! `Svd::pseudoinverse` and NumPy's `pinv`/`matrix_rank`).

use crate::NnError;
use faer::{Mat, MatRef};

/// Singular-value cut-off `max(rows, cols)·ε·σ_max` (`ε = f64::EPSILON`).
pub fn pinv_tolerance(rows: usize, cols: usize, sigma_max: f64) -> f64 {
    rows.max(cols) as f64 * f64::EPSILON * sigma_max
}

/// Thin SVD factors truncated to the numerical rank: `(U_r, σ_r, V_r)`.
struct TruncatedSvd {
    u: Mat<f64>,
    s: Vec<f64>,
    v: Mat<f64>,
}

fn truncated_svd(
    a: MatRef<'_, f64>,
    what: &'static str,
    rcond: f64,
) -> Result<TruncatedSvd, NnError> {
    let (m, n) = a.shape();
    if m == 0 || n == 0 {
        return Ok(TruncatedSvd {
            u: Mat::zeros(m, 0),
            s: Vec::new(),
            v: Mat::zeros(n, 0),
        });
    }
    if let Some(index) = (0..n)
        .flat_map(|j| (0..m).map(move |i| (i, j)))
        .position(|(i, j)| !a[(i, j)].is_finite())
    {
        return Err(NnError::NonFiniteInput {
            what,
            index,
            value: a[(index % m, index / m)],
        });
    }
    let svd = a
        .thin_svd()
        .map_err(|_| NnError::SvdNoConvergence { what })?;
    let sv = svd.S().column_vector();
    let smax = (0..sv.nrows()).map(|i| sv[i]).fold(0.0, f64::max);
    let tol = pinv_tolerance(m, n, smax).max(rcond * smax);
    let keep: Vec<usize> = (0..sv.nrows()).filter(|&i| sv[i] > tol).collect();
    let r = keep.len();
    let (u, v) = (svd.U(), svd.V());
    let u_r = Mat::from_fn(m, r, |i, k| u[(i, keep[k])]);
    let v_r = Mat::from_fn(n, r, |i, k| v[(i, keep[k])]);
    Ok(TruncatedSvd {
        u: u_r,
        s: keep.iter().map(|&i| sv[i]).collect(),
        v: v_r,
    })
}

/// Singular values of `a`, non-increasing.
pub fn singular_values(a: MatRef<'_, f64>) -> Result<Vec<f64>, NnError> {
    if a.nrows() == 0 || a.ncols() == 0 {
        return Ok(Vec::new());
    }
    a.singular_values()
        .map_err(|_| NnError::SvdNoConvergence { what: "matrix" })
}

/// Numerical rank: the number of singular values above [`pinv_tolerance`].
pub fn numerical_rank(a: MatRef<'_, f64>) -> Result<usize, NnError> {
    Ok(truncated_svd(a, "matrix", 0.0)?.s.len())
}

/// Moore–Penrose pseudo-inverse `a† = V_r Σ_r⁻¹ U_rᵀ` (`cols × rows`).
pub fn pinv(a: MatRef<'_, f64>) -> Result<Mat<f64>, NnError> {
    let t = truncated_svd(a, "matrix", 0.0)?;
    let vs = Mat::from_fn(t.v.nrows(), t.v.ncols(), |i, k| t.v[(i, k)] / t.s[k]);
    Ok(&vs * t.u.transpose())
}

/// Minimum-norm least-squares solution `x = a† b` (`a`: `m × n`, `b`: `m × k`,
/// `x`: `n × k`), without forming `a†`: `x = V_r Σ_r⁻¹ (U_rᵀ b)`, with the
/// machine cut-off [`pinv_tolerance`].
pub fn lstsq_min_norm(
    a: MatRef<'_, f64>,
    b: MatRef<'_, f64>,
    what: &'static str,
) -> Result<Mat<f64>, NnError> {
    lstsq_truncated(a, b, what, 0.0)
}

/// Truncated-SVD least squares: as [`lstsq_min_norm`], but singular values
/// `σ_i ≤ max(pinv_tolerance, rcond·σ_max)` are discarded. `rcond = 0` is the
/// plain pseudo-inverse; a larger `rcond` (e.g. `1e-8`) regularises a badly
/// conditioned interpolating matrix, as one trajectory's samples give.
pub fn lstsq_truncated(
    a: MatRef<'_, f64>,
    b: MatRef<'_, f64>,
    what: &'static str,
    rcond: f64,
) -> Result<Mat<f64>, NnError> {
    if a.nrows() != b.nrows() {
        return Err(NnError::InputLength {
            what,
            expected: a.nrows(),
            got: b.nrows(),
        });
    }
    let t = truncated_svd(a, what, rcond)?;
    let mut utb = t.u.transpose() * b;
    for k in 0..utb.nrows() {
        for c in 0..utb.ncols() {
            utb[(k, c)] /= t.s[k];
        }
    }
    Ok(&t.v * &utb)
}
