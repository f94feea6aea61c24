//! Recursive least squares (5) against the batch solutions, computed here
//! with faer: the ridge normal equations exactly, and `φ†g` as `δ → 0`.

use faer::Mat;
use neurobarrier_nn::analysis::{Rls, lstsq_min_norm};
use neurobarrier_nn::{Dcrbf, GridSpec, NnError, RbfNetwork};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn data(ns: usize) -> (Dcrbf, Mat<f64>, Mat<f64>) {
    let net = Dcrbf::new(2, &GridSpec::uniform(2, &[-1.0, 0.0, 1.0], 1.0), false).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut phi = Mat::<f64>::zeros(ns, net.num_nodes());
    let mut g = Mat::<f64>::zeros(ns, 2);
    let mut s = vec![0.0; net.num_nodes()];
    for i in 0..ns {
        let z: Vec<f64> = (0..4).map(|_| rng.random_range(-1.5..1.5)).collect();
        net.regressor(&z, &mut s);
        for (c, v) in s.iter().enumerate() {
            phi[(i, c)] = *v;
        }
        g[(i, 0)] = (z[0] + z[2]).sin();
        g[(i, 1)] = z[1] * z[3] + 0.5;
    }
    (net, phi, g)
}

fn run(phi: &Mat<f64>, g: &Mat<f64>, delta: f64) -> Rls {
    let mut rls = Rls::new(phi.ncols(), 2, delta).unwrap();
    for i in 0..phi.nrows() {
        let s: Vec<f64> = (0..phi.ncols()).map(|c| phi[(i, c)]).collect();
        rls.update(&s, &[g[(i, 0)], g[(i, 1)]]);
    }
    rls
}

#[test]
fn rls_equals_the_ridge_batch_solution() {
    let (_net, phi, g) = data(120);
    let delta = 0.5;
    let rls = run(&phi, &g, delta);
    // (φᵀφ + δI) W = φᵀg, solved by SVD least squares (square, full rank).
    let mut normal = phi.transpose() * &phi;
    for i in 0..normal.nrows() {
        normal[(i, i)] += delta;
    }
    let rhs = phi.transpose() * &g;
    let w = lstsq_min_norm(normal.as_ref(), rhs.as_ref(), "normal").unwrap();
    let est = rls.weights();
    for c in 0..2 {
        for i in 0..phi.ncols() {
            let (a, b) = (est.column(c)[i], w[(i, c)]);
            assert!(
                (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                "({i},{c}) rls {a} batch {b}"
            );
        }
    }
    assert_eq!(rls.samples(), 120);
}

#[test]
fn rls_tends_to_the_pseudoinverse_fit_when_delta_is_small() {
    // The DCRBF φ is rank deficient (rank n(p−1)+1 < n·p), so compare fitted
    // values φW, which are unique, not the weights.
    let (_net, phi, g) = data(200);
    let rls = run(&phi, &g, 1e-9);
    let w_batch = lstsq_min_norm(phi.as_ref(), g.as_ref(), "φ").unwrap();
    let fit_batch = &phi * &w_batch;
    let est = rls.weights();
    let w_rls = Mat::from_fn(phi.ncols(), 2, |i, c| est.column(c)[i]);
    let fit_rls = &phi * &w_rls;
    let mut worst = 0.0f64;
    for i in 0..phi.nrows() {
        for c in 0..2 {
            worst = worst.max((fit_rls[(i, c)] - fit_batch[(i, c)]).abs());
        }
    }
    assert!(worst < 1e-5, "max fitted-value difference {worst}");
}

#[test]
fn rls_rejects_bad_delta() {
    for d in [0.0, -1.0, f64::NAN] {
        assert!(matches!(
            Rls::new(4, 1, d),
            Err(NnError::InvalidParameter { what: "delta", .. })
        ));
    }
}
