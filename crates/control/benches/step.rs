//! One controller step (`compute` + `adapt`) of the iBLF controller with nn's
//! DCRBF (levels {−1, 1}, d = 4, Δ = √2) for n = 2 and n = 7, with the
//! conventional RBF at n = 2, and with the network off. Setup outside the timed closure.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use neurobarrier_control::{
    Controller, IblfController, IblfParams, InputLayout, NetworkPart, NoNetwork, Reference,
    Tau2Form,
};
use nn::{ConventionalRbf, Dcrbf, GridSpec, LearningGain, RbfNetwork, SigmaModification, Weights};
use std::hint::black_box;

fn params(n: usize) -> IblfParams {
    IblfParams {
        k1: vec![10.0; n],
        k2: vec![20.0; n],
        ka: vec![2.0; n],
    }
}

fn part<N: RbfNetwork>(net: N, n: usize) -> NetworkPart<N> {
    let rows = net.num_nodes();
    NetworkPart {
        network: net,
        weights: Weights::filled(rows, n, 0.01),
        law: SigmaModification {
            q: vec![LearningGain::Scalar(10.0); n],
            theta: vec![0.1; n],
        },
    }
}

struct Inputs {
    x1: Vec<f64>,
    x2: Vec<f64>,
    xd: Vec<f64>,
    xdd: Vec<f64>,
    xddd: Vec<f64>,
    tau: Vec<f64>,
}

fn inputs(n: usize) -> Inputs {
    let xd: Vec<f64> = (0..n).map(|i| 0.5 * (i as f64).sin()).collect();
    Inputs {
        x1: xd.iter().map(|x| x + 0.01).collect(),
        x2: (0..n).map(|i| 0.1 * (i as f64).cos()).collect(),
        xdd: (0..n).map(|i| 0.5 * (i as f64).cos()).collect(),
        xddd: xd.iter().map(|x| -x).collect(),
        xd,
        tau: vec![0.0; n],
    }
}

fn run<C: Controller>(c: &mut C, s: &mut Inputs) {
    let r = Reference {
        xd: &s.xd,
        xd_dot: &s.xdd,
        xd_ddot: &s.xddd,
    };
    c.compute(black_box(&s.x1), black_box(&s.x2), &r, &mut s.tau)
        .unwrap();
    c.adapt(1e-3);
    black_box(&s.tau);
}

fn bench(cr: &mut Criterion) {
    let spec = GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt());
    let mut g = cr.benchmark_group("control_step");
    for n in [2usize, 7] {
        let mut c = IblfController::new(
            params(n),
            Some(part(Dcrbf::new(n, &spec, false).unwrap(), n)),
            Tau2Form::paper(),
            InputLayout::State,
        )
        .unwrap();
        let mut s = inputs(n);
        g.bench_function(BenchmarkId::new("iblf_dcrbf", n), |b| {
            b.iter(|| run(&mut c, &mut s))
        });

        let mut off = IblfController::<NoNetwork>::new(
            params(n),
            None,
            Tau2Form::paper(),
            InputLayout::State,
        )
        .unwrap();
        let mut s = inputs(n);
        g.bench_function(BenchmarkId::new("iblf_no_nn", n), |b| {
            b.iter(|| run(&mut off, &mut s))
        });
    }
    let n = 2;
    let mut c = IblfController::new(
        params(n),
        Some(part(ConventionalRbf::new(n, &spec).unwrap(), n)),
        Tau2Form::paper(),
        InputLayout::State,
    )
    .unwrap();
    let mut s = inputs(n);
    g.bench_function(BenchmarkId::new("iblf_conventional_rbf", n), |b| {
        b.iter(|| run(&mut c, &mut s))
    });
    g.finish();

    // attribution: nn's DCRBF regressor alone at n = 7
    let n = 7;
    let net = Dcrbf::new(n, &spec, false).unwrap();
    let z: Vec<f64> = (0..4 * n).map(|i| 0.3 * (i as f64).sin()).collect();
    let mut sbuf = vec![0.0; net.num_nodes()];
    cr.bench_function("nn_dcrbf_regressor/7", |b| {
        b.iter(|| net.regressor(black_box(&z), &mut sbuf))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
