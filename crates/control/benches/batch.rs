//! One group step (`compute` + `adapt` of four runs) of the lane-parallel
//! iBLF controller (`control::batch::IblfLanes`) against four single-run
//! `IblfController` steps on the same inputs: the paper's 2-link controller
//! (n = 2, DCRBF of 32 nodes, τ2 of (15)) and the Panda's (n = 7, normalised
//! DCRBF of 112 nodes, smooth τ2), exact ZOH, dt = 1 ms. Setup outside the
//! timed closure; the four lanes differ in gains, barriers, Q, θ and states.

use criterion::{BenchmarkId, Criterion, criterion_group};
use neurobarrier_control::batch::{IblfLanes, LANES, LaneController, LaneReference, Lanes};
use neurobarrier_control::{
    AdaptScheme, BoxedController, ControllerSpec, InputLayout, LawSpec, NetworkSpec, Reference,
    Tau2Form,
};
use nn::{Dcrbf, GridSpec};
use std::hint::black_box;

fn spec(n: usize, l: usize, normalise: bool, tau2: Tau2Form) -> ControllerSpec {
    let lf = l as f64;
    let mut s = ControllerSpec::new(
        LawSpec::Iblf { tau2 },
        vec![10.0 + lf; n],
        vec![20.0 + lf; n],
        vec![2.0 + 0.1 * lf; n],
    );
    let net = Dcrbf::new(
        n,
        &GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt()),
        normalise,
    )
    .unwrap();
    s.network = Some(NetworkSpec {
        network: net.into(),
        q: vec![10.0 + lf; n],
        theta: vec![0.1; n],
        initial_weight: 0.01,
    });
    s.layout = InputLayout::State;
    s.adapt_scheme = AdaptScheme::ExactZoh;
    s
}

/// Per joint and lane: `x1, x2, x_d, ẋ_d, ẍ_d`.
fn inputs(n: usize) -> [Vec<Lanes>; 5] {
    let f = |g: &dyn Fn(usize, usize) -> f64| -> Vec<Lanes> {
        (0..n).map(|i| std::array::from_fn(|l| g(i, l))).collect()
    };
    let xd = |i: usize, l: usize| 0.5 * (i as f64 + 0.3 * l as f64).sin();
    [
        f(&|i, l| xd(i, l) + 0.01 * (1.0 + l as f64)),
        f(&|i, l| 0.1 * (i as f64 - l as f64).cos()),
        f(&xd),
        f(&|i, l| 0.5 * (i as f64 + 0.3 * l as f64).cos()),
        f(&|i, l| -xd(i, l)),
    ]
}

fn bench(cr: &mut Criterion) {
    let dt = 1e-3;
    let mut g = cr.benchmark_group("batch_step");
    for (n, normalise, tau2) in [(2, false, Tau2Form::paper()), (7, true, Tau2Form::Smooth)] {
        let specs: Vec<ControllerSpec> = (0..LANES).map(|l| spec(n, l, normalise, tau2)).collect();
        let [x1, x2, xd, xdd, xddd] = inputs(n);

        let mut lanes = IblfLanes::new([&specs[0], &specs[1], &specs[2], &specs[3]]).unwrap();
        let mut tau = vec![[0.0; LANES]; n];
        let mut st = [Ok(()); LANES];
        g.bench_function(BenchmarkId::new("lanes_group", n), |b| {
            b.iter(|| {
                let r = LaneReference {
                    xd: &xd,
                    xd_dot: &xdd,
                    xd_ddot: &xddd,
                };
                lanes.compute(
                    [true; LANES],
                    black_box(&x1),
                    black_box(&x2),
                    &r,
                    &mut tau,
                    &mut st,
                );
                lanes.adapt([true; LANES], dt);
                black_box(&tau);
            })
        });

        let mut single: Vec<BoxedController> = specs.iter().map(|s| s.build().unwrap()).collect();
        let col = |v: &[Lanes], l: usize| -> Vec<f64> { v.iter().map(|x| x[l]).collect() };
        let per: Vec<[Vec<f64>; 5]> = (0..LANES)
            .map(|l| {
                [
                    col(&x1, l),
                    col(&x2, l),
                    col(&xd, l),
                    col(&xdd, l),
                    col(&xddd, l),
                ]
            })
            .collect();
        let mut ts = vec![0.0; n];
        g.bench_function(BenchmarkId::new("single_x4", n), |b| {
            b.iter(|| {
                for (c, [a, v, p, pd, pdd]) in single.iter_mut().zip(&per) {
                    let r = Reference {
                        xd: p,
                        xd_dot: pd,
                        xd_ddot: pdd,
                    };
                    c.compute(black_box(a), black_box(v), &r, &mut ts).unwrap();
                    c.adapt(dt);
                    black_box(&ts);
                }
            })
        });
    }
    g.finish();
}

/// The ratio of four single-run steps to one group step measured
/// interleaved (rounds of 2000 steps of each, alternating, 60 rounds; the
/// fastest round of each), which a loaded machine perturbs far less than
/// criterion's separate runs; printed as `ratio n = …`.
fn interleaved() {
    use std::time::Instant;
    let dt = 1e-3;
    for (n, normalise, tau2) in [(2, false, Tau2Form::paper()), (7, true, Tau2Form::Smooth)] {
        let specs: Vec<ControllerSpec> = (0..LANES).map(|l| spec(n, l, normalise, tau2)).collect();
        let [x1, x2, xd, xdd, xddd] = inputs(n);
        let mut lanes = IblfLanes::new([&specs[0], &specs[1], &specs[2], &specs[3]]).unwrap();
        let mut single: Vec<BoxedController> = specs.iter().map(|s| s.build().unwrap()).collect();
        let col = |v: &[Lanes], l: usize| -> Vec<f64> { v.iter().map(|x| x[l]).collect() };
        let per: Vec<[Vec<f64>; 5]> = (0..LANES)
            .map(|l| {
                [
                    col(&x1, l),
                    col(&x2, l),
                    col(&xd, l),
                    col(&xdd, l),
                    col(&xddd, l),
                ]
            })
            .collect();
        let (mut tau, mut st, mut ts) = (vec![[0.0; LANES]; n], [Ok(()); LANES], vec![0.0; n]);
        let (mut best_l, mut best_s) = (f64::INFINITY, f64::INFINITY);
        let steps = 2000;
        for _ in 0..60 {
            let t0 = Instant::now();
            for _ in 0..steps {
                let r = LaneReference {
                    xd: &xd,
                    xd_dot: &xdd,
                    xd_ddot: &xddd,
                };
                lanes.compute(
                    [true; LANES],
                    black_box(&x1),
                    black_box(&x2),
                    &r,
                    &mut tau,
                    &mut st,
                );
                lanes.adapt([true; LANES], dt);
                black_box(&tau);
            }
            best_l = best_l.min(t0.elapsed().as_secs_f64() / steps as f64);
            let t0 = Instant::now();
            for _ in 0..steps {
                for (c, [a, v, p, pd, pdd]) in single.iter_mut().zip(&per) {
                    let r = Reference {
                        xd: p,
                        xd_dot: pd,
                        xd_ddot: pdd,
                    };
                    c.compute(black_box(a), black_box(v), &r, &mut ts).unwrap();
                    c.adapt(dt);
                    black_box(&ts);
                }
            }
            best_s = best_s.min(t0.elapsed().as_secs_f64() / steps as f64);
        }
        println!(
            "ratio n = {n}: group step {:.0} ns, 4 single-run steps {:.0} ns, ratio {:.2}",
            best_l * 1e9,
            best_s * 1e9,
            best_s / best_l
        );
    }
}

criterion_group!(benches, bench);

fn main() {
    interleaved();
    benches();
    Criterion::default().configure_from_args().final_summary();
}
