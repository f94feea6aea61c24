//! One adaptive step — regressor + output + σ-modified gradient update (50) —
//! with the paper's grid (m = 2 levels, d = 4 inputs per joint) and `n` outputs:
//! DCRBF for n = 1..=7, conventional RBF (direct, the paper's baseline) for
//! n = 1..=4, and the conventional product-structured fast path for reference.
//! Setup is outside the timed closure.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use neurobarrier_nn::{
    ConventionalRbf, Dcrbf, GridSpec, LearningGain, RbfNetwork, SigmaModification, Weights,
};
use std::hint::black_box;

fn spec() -> GridSpec {
    GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt())
}

fn input(n: usize) -> Vec<f64> {
    (0..4 * n).map(|i| 0.8 * (0.7 * i as f64).sin()).collect()
}

fn law(n: usize) -> SigmaModification {
    SigmaModification {
        q: vec![LearningGain::Scalar(10.0); n],
        theta: vec![0.1; n],
    }
}

struct Step {
    z: Vec<f64>,
    s: Vec<f64>,
    w: Weights,
    y: Vec<f64>,
    err: Vec<f64>,
    law: SigmaModification,
}

impl Step {
    fn new<N: RbfNetwork>(net: &N, n: usize) -> Self {
        Self {
            z: input(n),
            s: vec![0.0; net.num_nodes()],
            w: Weights::filled(net.num_nodes(), n, 0.01),
            y: vec![0.0; n],
            err: (0..n).map(|i| 0.1 * (i as f64 + 1.0)).collect(),
            law: law(n),
        }
    }

    #[inline]
    fn run<N: RbfNetwork>(&mut self, net: &N) {
        net.regressor(black_box(&self.z), &mut self.s);
        net.output(&self.w, &self.s, &mut self.y);
        net.gradient_step(&mut self.w, &self.s, &self.err, &self.law, 1e-3);
        black_box(&self.y);
    }
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("dcrbf_step");
    for n in 1..=7 {
        let net = Dcrbf::new(n, &spec(), false).unwrap();
        let mut st = Step::new(&net, n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| st.run(&net))
        });
    }
    g.finish();

    let mut g = c.benchmark_group("conventional_step");
    for n in 1..=4 {
        let net = ConventionalRbf::new(n, &spec()).unwrap();
        let mut st = Step::new(&net, n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| st.run(&net))
        });
    }
    g.finish();

    let mut g = c.benchmark_group("conventional_factored_step");
    for n in 1..=4 {
        let net = ConventionalRbf::new(n, &spec()).unwrap();
        let mut st = Step::new(&net, n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                net.regressor_factored(black_box(&st.z), &mut st.s);
                net.output(&st.w, &st.s, &mut st.y);
                net.gradient_step(&mut st.w, &st.s, &st.err, &st.law, 1e-3);
                black_box(&st.y);
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
