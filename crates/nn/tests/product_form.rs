//! The DCRBF's fast path — every Gaussian as the product of per-dimension
//! factors, `n·Σm_i` exponentials instead of `n·p` (issue 15) — against the
//! direct per-node formula `exp(−‖ξ_j − δ_c‖²/Δ²)` of eq. (26), written out
//! here independently of the crate, including the normalised form computed
//! in shifted log space.
//!
//! Error model (docs/performance.md): the direct form rounds its argument
//! `r = ‖ξ − δ‖²/Δ²` with a relative error of about `(d + 2)·u`, which `exp`
//! turns into `r·(d + 2)·u`; each of the `d` factors of the product form is
//! within an ulp and the tensor products add `d − 1` roundings; the scale
//! `Π_{l≠j} σ_l` adds the same per-joint errors for every other joint. So the
//! relative difference is bounded by `ε·n·(2d + (d + 2)·r_max)` with `ε` the
//! machine epsilon; the tests assert that bound and that it is far below the
//! 1e-9 the paper's metrics are held to.

use neurobarrier_nn::grid::Grid;
use neurobarrier_nn::{Dcrbf, GridSpec, RbfNetwork, WidthConvention};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// `‖x − c‖²/den` summed in index order.
fn arg(x: &[f64], c: &[f64], den: f64) -> f64 {
    x.iter().zip(c).map(|(a, b)| (a - b) * (a - b)).sum::<f64>() / den
}

/// The printed `S'` (eq. 36), or `S'/P` when normalised, from `n·p` direct
/// exponentials, and the largest (unshifted) argument.
///
/// The centres come from [`Grid::centre`](neurobarrier_nn::grid::Grid::centre)
/// (their order is pinned by hand in `tests/networks.rs`); everything else is
/// the formula written out.
fn direct(spec: &GridSpec, z: &[f64], normalise: bool) -> (Vec<f64>, f64) {
    let grid = Grid::new(spec).unwrap();
    let (levels, den) = (&spec.levels, spec.denominator());
    let d = levels.len();
    let p: usize = levels.iter().map(Vec::len).product();
    let centres: Vec<Vec<f64>> = (0..p)
        .map(|c| {
            let mut v = vec![0.0; d];
            grid.centre(c, &mut v);
            v
        })
        .collect();
    let n = z.len() / d;
    let mut r_max: f64 = 0.0;
    let mut f = vec![0.0; n * p];
    let mut sums = vec![0.0; n];
    for j in 0..n {
        let xi = &z[d * j..d * (j + 1)];
        let r: Vec<f64> = centres.iter().map(|c| arg(xi, c, den)).collect();
        let r0 = if normalise {
            r.iter().copied().fold(f64::INFINITY, f64::min)
        } else {
            0.0
        };
        for c in 0..p {
            r_max = r_max.max(r[c]);
            f[j * p + c] = (-(r[c] - r0)).exp();
        }
        sums[j] = f[j * p..(j + 1) * p].iter().sum();
    }
    for j in 0..n {
        let scale = if normalise {
            1.0 / sums[j]
        } else {
            (0..n).filter(|&l| l != j).map(|l| sums[l]).product()
        };
        for v in &mut f[j * p..(j + 1) * p] {
            *v *= scale;
        }
    }
    (f, r_max)
}

/// Largest `|fast − direct| / |direct|` over the nodes with a normal value.
fn max_rel_err(fast: &[f64], slow: &[f64]) -> f64 {
    fast.iter()
        .zip(slow)
        .filter(|(_, b)| b.abs() >= f64::MIN_POSITIVE)
        .map(|(a, b)| (a - b).abs() / b.abs())
        .fold(0.0, f64::max)
}

fn random_spec(rng: &mut ChaCha8Rng) -> GridSpec {
    let d = rng.random_range(1..=4);
    let levels = (0..d)
        .map(|_| {
            let m = rng.random_range(1..=3);
            (0..m).map(|_| rng.random_range(-1.5..=1.5)).collect()
        })
        .collect();
    GridSpec {
        levels,
        width: rng.random_range(0.7..=2.0),
        width_convention: WidthConvention::Delta,
    }
}

fn check(spec: &GridSpec, n: usize, z: &[f64], normalise: bool) -> f64 {
    let net = Dcrbf::new(n, spec, normalise).unwrap();
    let mut s = vec![f64::NAN; net.num_nodes()];
    net.regressor(z, &mut s);
    let (slow, r_max) = direct(spec, z, normalise);
    let d = spec.levels.len() as f64;
    let bound = f64::EPSILON * n as f64 * (2.0 * d + (d + 2.0) * r_max.max(1.0));
    let err = max_rel_err(&s, &slow);
    assert!(
        err <= bound,
        "n = {n}, spec {spec:?}, normalise {normalise}: relative error {err:e} > bound {bound:e}"
    );
    assert!(
        bound < 1e-11,
        "the bound itself stays far below 1e-9: {bound:e}"
    );
    err
}

#[test]
fn product_of_factors_equals_direct_exp_on_the_paper_grid() {
    // The paper's grid (d = 4, levels {−1, 1}, Δ = √2) at n = 2 and n = 7,
    // inputs over the range the controllers see.
    let spec = GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt());
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    for n in [2, 7] {
        for _ in 0..200 {
            let z: Vec<f64> = (0..4 * n).map(|_| rng.random_range(-3.0..=3.0)).collect();
            for normalise in [false, true] {
                check(&spec, n, &z, normalise);
            }
        }
    }
}

#[test]
fn product_of_factors_equals_direct_exp_on_random_grids() {
    // Unequal level counts (including m = 1), off-grid levels, other widths.
    let mut rng = ChaCha8Rng::seed_from_u64(1515);
    for _ in 0..300 {
        let spec = random_spec(&mut rng);
        let n = rng.random_range(1..=7);
        let d = spec.levels.len();
        let z: Vec<f64> = (0..d * n).map(|_| rng.random_range(-2.5..=2.5)).collect();
        for normalise in [false, true] {
            check(&spec, n, &z, normalise);
        }
    }
}

#[test]
fn normalised_product_form_survives_where_every_direct_gaussian_underflows() {
    // 40 units from every centre with Δ = 1: exp(−1600·d) is 0 in f64, yet the
    // shifted form is exact: the node nearest the input gets the largest share
    // and each block sums to 1.
    let spec = GridSpec::uniform(4, &[-1.0, 1.0], 1.0);
    let net = Dcrbf::new(3, &spec, true).unwrap();
    let z = [40.0; 12];
    let mut s = vec![0.0; 48];
    net.regressor(&z, &mut s);
    let (slow, _) = direct(&spec, &z, true);
    for (block, sb) in s.chunks(16).zip(slow.chunks(16)) {
        assert!((block.iter().sum::<f64>() - 1.0).abs() <= 16.0 * f64::EPSILON);
        // Node 15 is (1, 1, 1, 1), the centre nearest to (40, 40, 40, 40).
        assert_eq!(block[15], 1.0);
        // The direct form rounds arguments near 6400 before shifting them, so
        // its tiny entries (≈ e^{−160}) carry relative errors near 1e-12; the
        // comparison is absolute on these values in [0, 1].
        let diff = block
            .iter()
            .zip(sb)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(diff <= 64.0 * f64::EPSILON, "{diff:e}");
    }
}
