//! Property tests of the compression identities (37)–(39), rank(A) (erratum 6),
//! the closed-form `A†W` against faer's SVD pseudo-inverse, the conventional
//! fast path, and the least-squares facts of errata 3 and 4.
//!
//! Sizes: n ∈ 1..=3, m ∈ {2, 3} levels, d ∈ 1..=4, with m^{d·n} ≤ 4096 so the
//! dense `A` fits. 48 cases per property.

use faer::{Mat, MatRef};
use neurobarrier_nn::analysis::{self, numerical_rank, pinv};
use neurobarrier_nn::size::SizeLimit;
use neurobarrier_nn::{
    CompressionMatrix, ConventionalRbf, Dcrbf, GridSpec, RbfNetwork, WidthConvention,
};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A random small case: (n, spec, seed).
fn case() -> impl Strategy<Value = (usize, GridSpec, u64)> {
    (
        1usize..=3,
        2usize..=3,
        1usize..=4,
        any::<u64>(),
        0.5f64..2.0,
    )
        .prop_filter("m^{dn} ≤ 4096", |(n, m, d, _, _)| {
            (*m as u64).pow((d * n) as u32) <= 4096
        })
        .prop_map(|(n, m, d, seed, width)| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            // Random distinct, sorted levels in [−1.5, 1.5] per dimension.
            let levels = (0..d)
                .map(|_| {
                    let mut l: Vec<f64> = (0..m)
                        .map(|i| -1.5 + (i as f64 + rng.random::<f64>()) * 3.0 / m as f64)
                        .collect();
                    l.sort_by(f64::total_cmp);
                    l
                })
                .collect();
            (
                n,
                GridSpec {
                    levels,
                    width,
                    width_convention: WidthConvention::Delta,
                },
                seed,
            )
        })
}

fn nets(n: usize, spec: &GridSpec) -> (ConventionalRbf, Dcrbf, CompressionMatrix) {
    let c = ConventionalRbf::new(n, spec).unwrap();
    let d = Dcrbf::new(n, spec, false).unwrap();
    let a = CompressionMatrix::for_networks(&c, &d).unwrap();
    (c, d, a)
}

fn rand_vec(rng: &mut ChaCha8Rng, len: usize, lo: f64, hi: f64) -> Vec<f64> {
    (0..len).map(|_| rng.random_range(lo..hi)).collect()
}

fn col(v: &[f64]) -> MatRef<'_, f64> {
    MatRef::from_column_major_slice(v, v.len(), 1)
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn max_abs(a: &[f64]) -> f64 {
    a.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// (39) AᵀS(Z) = S'(Z) with the dense faer A, and the sparse AᵀS agrees.
    #[test]
    fn a_transpose_s_is_s_prime((n, spec, seed) in case()) {
        let (conv, dc, a) = nets(n, &spec);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 1);
        let ad = a.to_dense(SizeLimit::default()).unwrap();
        for _ in 0..3 {
            let z = rand_vec(&mut rng, conv.input_dim(), -2.0, 2.0);
            let mut s = vec![0.0; conv.num_nodes()];
            let mut sp = vec![0.0; dc.num_nodes()];
            conv.regressor(&z, &mut s);
            dc.regressor(&z, &mut sp);
            let ats = ad.transpose() * col(&s);
            let ats: Vec<f64> = (0..ats.nrows()).map(|i| ats[(i, 0)]).collect();
            let scale = max_abs(&sp).max(1e-300);
            prop_assert!(max_abs_diff(&ats, &sp) <= 1e-12 * scale);
            let mut sparse = vec![0.0; a.cols()];
            a.apply_transpose(&s, &mut sparse);
            prop_assert!(max_abs_diff(&sparse, &sp) <= 1e-12 * scale);
        }
    }

    /// (37)/(38): W = A W_k, dense and sparse products agree, every row of A has
    /// exactly n ones, and the two networks then give the same output (27) = (34).
    #[test]
    fn a_wk_is_w_and_outputs_agree((n, spec, seed) in case()) {
        let (conv, dc, a) = nets(n, &spec);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 2);
        let ad = a.to_dense(SizeLimit::default()).unwrap();
        for k in 0..a.rows() {
            let ones = (0..a.cols()).filter(|&c| ad[(k, c)] == 1.0).count();
            let zeros = (0..a.cols()).filter(|&c| ad[(k, c)] == 0.0).count();
            prop_assert_eq!((ones, zeros), (n, a.cols() - n));
        }
        let idx = a.column_indices(SizeLimit::default()).unwrap();
        for k in 0..a.rows() {
            for &c in &idx[k * n..(k + 1) * n] {
                prop_assert_eq!(ad[(k, c)], 1.0);
            }
        }
        let wk = rand_vec(&mut rng, a.cols(), -1.0, 1.0);
        let w_dense = &ad * col(&wk);
        let mut w = vec![0.0; a.rows()];
        a.apply(&wk, &mut w);
        for k in 0..a.rows() {
            prop_assert!((w[k] - w_dense[(k, 0)]).abs() <= 1e-14 * n as f64);
        }
        let z = rand_vec(&mut rng, conv.input_dim(), -2.0, 2.0);
        let mut s = vec![0.0; conv.num_nodes()];
        let mut sp = vec![0.0; dc.num_nodes()];
        conv.regressor(&z, &mut s);
        dc.regressor(&z, &mut sp);
        let y_conv: f64 = w.iter().zip(&s).map(|(a, b)| a * b).sum();
        let y_dc: f64 = wk.iter().zip(&sp).map(|(a, b)| a * b).sum();
        let scale: f64 = s.iter().sum::<f64>() * max_abs(&wk) * n as f64;
        prop_assert!((y_conv - y_dc).abs() <= 1e-12 * scale.max(1e-300));
    }

    /// Erratum 6: rank(A) = n(m^d − 1) + 1, numerically via SVD.
    #[test]
    fn rank_of_a((n, spec, _seed) in case()) {
        let (_, _, a) = nets(n, &spec);
        let ad = a.to_dense(SizeLimit::default()).unwrap();
        let p: usize = spec.levels.iter().map(Vec::len).product();
        prop_assert_eq!(numerical_rank(ad.as_ref()).unwrap(), n * (p - 1) + 1);
        prop_assert_eq!(a.expected_rank(), n * (p - 1) + 1);
    }

    /// The ANOVA closed form of A†W equals faer's SVD pseudo-inverse to 1e−12,
    /// and it reproduces W exactly when W is additive (W = A W_k).
    #[test]
    fn anova_closed_form_is_the_pseudoinverse((n, spec, seed) in case()) {
        let (_, _, a) = nets(n, &spec);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 3);
        let ad = a.to_dense(SizeLimit::default()).unwrap();
        let ap = pinv(ad.as_ref()).unwrap();
        let w = rand_vec(&mut rng, a.rows(), -3.0, 3.0);
        let svd = &ap * col(&w);
        let svd: Vec<f64> = (0..a.cols()).map(|i| svd[(i, 0)]).collect();
        let mut closed = vec![0.0; a.cols()];
        analysis::anova_projection(&a, &w, &mut closed);
        prop_assert!(max_abs_diff(&svd, &closed) <= 1e-12, "{}", max_abs_diff(&svd, &closed));
        // Additive W is represented exactly: A (A†W) = W.
        let wk = rand_vec(&mut rng, a.cols(), -1.0, 1.0);
        let mut wadd = vec![0.0; a.rows()];
        a.apply(&wk, &mut wadd);
        analysis::anova_projection(&a, &wadd, &mut closed);
        let mut back = vec![0.0; a.rows()];
        a.apply(&closed, &mut back);
        prop_assert!(max_abs_diff(&back, &wadd) <= 1e-12);
    }

    /// The named product-structured fast path equals the direct conventional regressor.
    #[test]
    fn conventional_fast_path_equals_direct((n, spec, seed) in case()) {
        let (conv, _, _) = nets(n, &spec);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 4);
        let z = rand_vec(&mut rng, conv.input_dim(), -2.0, 2.0);
        let mut s = vec![0.0; conv.num_nodes()];
        let mut f = vec![0.0; conv.num_nodes()];
        conv.regressor(&z, &mut s);
        conv.regressor_factored(&z, &mut f);
        for (a, b) in s.iter().zip(&f) {
            prop_assert!((a - b).abs() <= 1e-13 * a.abs().max(b.abs()) + 1e-300);
        }
    }

    /// The scale of S' is 1ᵀS(Z), and the normalised DCRBF is Aᵀ(S/1ᵀS).
    #[test]
    fn scale_and_normalisation((n, spec, seed) in case()) {
        let (conv, dc, a) = nets(n, &spec);
        let dn = Dcrbf::new(n, &spec, true).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 6);
        let z = rand_vec(&mut rng, conv.input_dim(), -2.0, 2.0);
        let mut s = vec![0.0; conv.num_nodes()];
        conv.regressor(&z, &mut s);
        let total: f64 = s.iter().sum();
        let p = dc.regressor_scale(&z);
        prop_assert!((p - total).abs() <= 1e-12 * total);
        let mut sn = vec![0.0; dn.num_nodes()];
        dn.regressor(&z, &mut sn);
        let normed: Vec<f64> = s.iter().map(|v| v / total).collect();
        let mut ats = vec![0.0; a.cols()];
        a.apply_transpose(&normed, &mut ats);
        prop_assert!(max_abs_diff(&ats, &sn) <= 1e-12);
    }

    /// Errata 3 and 4 and the identity (45) on random least-squares problems:
    /// residual_direct ≤ residual_projected, ΔW ≈ 0, μ = W*ᵀS − W_k*ᵀS'.
    #[test]
    fn weight_analysis_facts((n, spec, seed) in case()) {
        let (conv, dc, a) = nets(n, &spec);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 5);
        let ns = 40;
        let dim = conv.input_dim();
        let z = rand_vec(&mut rng, ns * dim, -1.5, 1.5);
        // Targets: a smooth non-additive function of Z, two outputs.
        let targets: Vec<f64> = z
            .chunks(dim)
            .flat_map(|zi| {
                let s: f64 = zi.iter().sum();
                let p: f64 = zi.iter().map(|v| v.cos()).product();
                [s.sin() + 0.5 * p, zi[0] * zi[dim - 1]]
            })
            .collect();
        let r = analysis::weight_analysis(&conv, &dc, &z, &targets).unwrap();
        let tol = 1e-9 * (1.0 + r.residual_projected);
        prop_assert!(r.residual_direct <= r.residual_projected + tol,
            "direct {} projected {}", r.residual_direct, r.residual_projected);
        let wscale = max_abs(r.w_star.as_slice()).max(1.0);
        prop_assert!(r.max_abs_delta_w <= 1e-9 * wscale, "ΔW {}", r.max_abs_delta_w);
        prop_assert!(r.mu_identity_gap <= 1e-9 * wscale * r.s_bound.max(1.0), "gap {}", r.mu_identity_gap);
        if let Some(d) = r.anova_vs_svd {
            prop_assert!(d <= 1e-10 * wscale, "anova vs svd {d}");
        }
        // Bound (46) holds on the samples.
        let bound = r.mu_bound.iter().cloned().fold(0.0, f64::max);
        prop_assert!(r.max_abs_mu <= bound * (1.0 + 1e-12) + 1e-300);
        // (45) at a fresh input, computed here: εᵀS = W*ᵀS − W_k*ᵀS'.
        let zf = rand_vec(&mut rng, dim, -1.0, 1.0);
        let mut s = vec![0.0; conv.num_nodes()];
        let mut sp = vec![0.0; dc.num_nodes()];
        conv.regressor(&zf, &mut s);
        dc.regressor(&zf, &mut sp);
        let mut mu = [0.0; 2];
        r.mu(&s, &mut mu);
        for (g, mu_g) in mu.iter().enumerate() {
            let lhs: f64 = r.w_star.column(g).iter().zip(&s).map(|(a, b)| a * b).sum();
            let rhs: f64 = r.w_k_star.column(g).iter().zip(&sp).map(|(a, b)| a * b).sum();
            prop_assert!((mu_g - (lhs - rhs)).abs() <= 1e-9 * wscale * (1.0 + s.iter().sum::<f64>()));
        }
        // W_k* really is A†W*: the closed form on W* reproduces it.
        let wk_closed = analysis::anova_projection_weights(&a, &r.w_star).unwrap();
        prop_assert!(max_abs_diff(wk_closed.as_slice(), r.w_k_star.as_slice()) <= 1e-10 * wscale);
    }
}

/// κ = E − AA† is the orthogonal projector onto the complement of range(A):
/// symmetric, idempotent, κA = 0, trace = N − rank(A).
#[test]
fn kappa_is_the_complementary_projector() {
    for (n, p) in [(2usize, 4usize), (3, 3), (2, 16)] {
        let a = CompressionMatrix::new(n, p).unwrap();
        let k = analysis::kappa(&a, SizeLimit::default()).unwrap();
        let ad = a.to_dense(SizeLimit::default()).unwrap();
        let ka = &k * &ad;
        let kk = &k * &k;
        let mut tr = 0.0;
        for i in 0..a.rows() {
            tr += k[(i, i)];
            for j in 0..a.rows() {
                assert!((k[(i, j)] - k[(j, i)]).abs() < 1e-12);
                assert!((kk[(i, j)] - k[(i, j)]).abs() < 1e-12);
            }
            for j in 0..a.cols() {
                assert!(ka[(i, j)].abs() < 1e-12);
            }
        }
        assert!((tr - (a.rows() - a.expected_rank()) as f64).abs() < 1e-9);
    }
}

/// The closed form works where A cannot be formed: n = 6, p = 16 (N = 2²⁴;
/// dense A would be 2²⁴ × 96 × 8 B = 12.9 GB). Checked against the defining
/// property of the minimum-norm LS solution, on an additive W plus a
/// component orthogonal to range(A).
#[test]
fn anova_closed_form_at_a_size_where_a_cannot_be_formed() {
    let (n, p) = (6usize, 16usize);
    let a = CompressionMatrix::new(n, p).unwrap();
    assert!(a.to_dense(SizeLimit::default()).is_err());
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    // x0 with equal block sums (the minimum-norm representative).
    let mut x0 = rand_vec(&mut rng, n * p, -1.0, 1.0);
    for j in 0..n {
        let m: f64 = x0[j * p..(j + 1) * p].iter().sum::<f64>() / p as f64;
        for v in &mut x0[j * p..(j + 1) * p] {
            *v -= m - 0.1; // every block sums to 0.1·p
        }
    }
    let mut w = vec![0.0; a.rows()];
    a.apply(&x0, &mut w);
    // Add an interaction between joints 1 and 2 (orthogonal to additive tensors):
    // h(k_1, k_2) = u_{k_1} v_{k_2} with Σu = Σv = 0.
    let mut u = rand_vec(&mut rng, p, -1.0, 1.0);
    let mut v = rand_vec(&mut rng, p, -1.0, 1.0);
    let (mu, mv) = (
        u.iter().sum::<f64>() / p as f64,
        v.iter().sum::<f64>() / p as f64,
    );
    u.iter_mut().for_each(|x| *x -= mu);
    v.iter_mut().for_each(|x| *x -= mv);
    for (k, wk) in w.iter_mut().enumerate() {
        *wk += u[k % p] * v[(k / p) % p];
    }
    let mut x = vec![0.0; n * p];
    analysis::anova_projection(&a, &w, &mut x);
    assert!(max_abs_diff(&x, &x0) < 1e-11, "{}", max_abs_diff(&x, &x0));
}

/// faer views are zero-copy over this crate's column-major storage.
#[test]
fn weights_view_is_zero_copy() {
    let w =
        neurobarrier_nn::Weights::from_col_major(2, 3, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]).unwrap();
    let v = analysis::weights_view(&w);
    assert_eq!(v[(1, 2)], 6.0);
    assert_eq!(v.as_ptr(), w.as_slice().as_ptr());
    let back = analysis::weights_from_mat(Mat::from_fn(2, 3, |i, j| v[(i, j)]).as_ref());
    assert_eq!(back, w);
}
