//! Truncated-SVD least squares (`lstsq_truncated`, the `rcond` of
//! `AnalysisOptions`) against a matrix whose SVD is known by construction.

use faer::Mat;
use neurobarrier_nn::analysis::{lstsq_min_norm, lstsq_truncated};

/// `a = U diag(σ) Vᵀ` with `U`, `V` permutation-and-sign matrices, so the
/// singular values and vectors are exact.
fn known_svd() -> (Mat<f64>, [f64; 3]) {
    let sigma = [10.0, 1.0, 1e-9];
    // U: rows 0..4, columns map to rows 2, 0, 3 (with signs); V: columns map to 1, 2, 0.
    let u = [(2usize, 1.0), (0, -1.0), (3, 1.0)];
    let v = [(1usize, 1.0), (2, 1.0), (0, -1.0)];
    let mut a = Mat::<f64>::zeros(4, 3);
    for k in 0..3 {
        a[(u[k].0, v[k].0)] += sigma[k] * u[k].1 * v[k].1;
    }
    (a, sigma)
}

#[test]
fn rcond_zero_is_the_pseudo_inverse() {
    let (a, _) = known_svd();
    let b = Mat::from_fn(4, 2, |i, j| (i + 2 * j) as f64 - 1.5);
    let x0 = lstsq_min_norm(a.as_ref(), b.as_ref(), "a").unwrap();
    let x1 = lstsq_truncated(a.as_ref(), b.as_ref(), "a", 0.0).unwrap();
    for i in 0..3 {
        for j in 0..2 {
            assert_eq!(x0[(i, j)], x1[(i, j)]);
        }
    }
}

#[test]
fn rcond_drops_exactly_the_small_singular_directions() {
    let (a, sigma) = known_svd();
    // b = U e_3 (the direction of σ = 1e-9) + U e_1.
    let mut b = Mat::<f64>::zeros(4, 1);
    b[(3, 0)] = 1.0; // u_3
    b[(2, 0)] = 1.0; // u_1
    let plain = lstsq_min_norm(a.as_ref(), b.as_ref(), "a").unwrap();
    let cut = lstsq_truncated(a.as_ref(), b.as_ref(), "a", 1e-6).unwrap();
    // Plain: x = v_1/σ_1 + v_3/σ_3 → x[1] = 0.1, x[0] = −1e9.
    assert!((plain[(1, 0)] - 1.0 / sigma[0]).abs() < 1e-15);
    assert!((plain[(0, 0)] + 1.0 / sigma[2]).abs() < 1e-6 / sigma[2]);
    // Truncated at 1e-6·σ_max = 1e-5 > 1e-9: only v_1/σ_1 survives (the
    // other entries are rounding, against 1e9 without the cut).
    assert!((cut[(1, 0)] - 1.0 / sigma[0]).abs() < 1e-15);
    assert!(cut[(0, 0)].abs() < 1e-14);
    assert!(cut[(2, 0)].abs() < 1e-14);
}
