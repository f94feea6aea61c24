//! No per-step call allocates: regressor + output + gradient step (+ the
//! derivative, `try_regressor`, the fast path, RLS update, `A`/`Aᵀ` products and
//! the closed-form projection), for both networks, counted by the per-thread
//! counting global allocator of `neurobarrier-alloc-count`.

use alloc_count::{CountingAllocator, count_allocations};
use neurobarrier_nn::analysis::{Rls, anova_projection};
use neurobarrier_nn::{
    CompressionMatrix, ConventionalRbf, Dcrbf, GridSpec, LearningGain, RbfNetwork,
    SigmaModification, Weights,
};

// Only allocations of the thread under test count: the test harness's own
// threads allocate concurrently (output capture, timing).
#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn count<F: FnMut()>(f: F) -> usize {
    count_allocations(f).1
}

fn step<N: RbfNetwork>(
    net: &N,
    z: &[f64],
    s: &mut [f64],
    w: &mut Weights,
    dw: &mut Weights,
    law: &SigmaModification,
) {
    let err = [0.3, -0.2, 0.1];
    let mut y = [0.0; 3];
    net.regressor(z, s);
    net.output(w, s, &mut y);
    net.gradient_step(w, s, &err, law, 1e-3);
    net.weight_derivative(w, s, &err, law, dw);
    net.try_regressor(z, s).unwrap();
}

#[test]
fn hot_paths_do_not_allocate() {
    let spec = GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt());
    let n = 3;
    let dc = Dcrbf::new(n, &spec, false).unwrap();
    let dcn = Dcrbf::new(n, &spec, true).unwrap();
    let conv = ConventionalRbf::new(n, &spec).unwrap();
    let z: Vec<f64> = (0..12).map(|i| (i as f64 * 0.3).sin()).collect();
    let law = SigmaModification {
        q: vec![
            LearningGain::Scalar(10.0),
            LearningGain::Diagonal(vec![2.0; 48]),
            LearningGain::Scalar(1.0),
        ],
        theta: vec![0.1; 3],
    };
    let law_conv = SigmaModification {
        q: vec![
            LearningGain::Scalar(10.0),
            LearningGain::Diagonal(vec![2.0; 4096]),
            LearningGain::Scalar(1.0),
        ],
        theta: vec![0.1; 3],
    };
    let (mut s, mut w, mut dw) = (
        vec![0.0; 48],
        Weights::filled(48, 3, 0.1),
        Weights::zeros(48, 3),
    );
    let (mut sc, mut wc, mut dwc) = (
        vec![0.0; 4096],
        Weights::filled(4096, 3, 0.1),
        Weights::zeros(4096, 3),
    );
    let a = CompressionMatrix::for_networks(&conv, &dc).unwrap();
    let mut rls = Rls::new(48, 3, 1e-6).unwrap();
    let mut big = vec![0.0; 4096];
    let mut small = vec![0.0; 48];
    let mut sums = [0.0; 3];

    // Warm up once (lazy statics in std, if any), then count.
    step(&dc, &z, &mut s, &mut w, &mut dw, &law);
    let allocs = count(|| {
        for _ in 0..10 {
            step(&dc, &z, &mut s, &mut w, &mut dw, &law);
            step(&dcn, &z, &mut s, &mut w, &mut dw, &law);
            step(&conv, &z, &mut sc, &mut wc, &mut dwc, &law_conv);
            conv.regressor_factored(&z, &mut sc);
            let _ = dc.regressor_scale(&z);
            dc.block_sums(&z, &mut sums);
            rls.update(&s, &[1.0, 2.0, 3.0]);
            a.apply(&small, &mut big);
            a.apply_transpose(&sc, &mut small);
            anova_projection(&a, &sc, &mut small);
        }
    });
    assert_eq!(allocs, 0, "per-step calls allocated {allocs} times");
    // The counter does see allocations.
    assert!(count(|| drop(std::hint::black_box(vec![1.0f64; 16]))) >= 1);
    assert!(s.iter().chain(&sc).all(|v| v.is_finite()));
}
