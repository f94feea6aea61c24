//! The four-lane `exp`, `expm1` and `tanh` against the platform libm on
//! slices of the sizes the control step (28 `exp` at n = 7) and the plant
//! (7 `tanh` per RK4 stage) use.

use criterion::{Criterion, criterion_group, criterion_main};
use neurobarrier_lanes::{exp_in_place, tanh_in_place};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let xs: Vec<f64> = (0..28).map(|i| -0.37 * i as f64).collect();
    let mut g = c.benchmark_group("exp_28");
    g.bench_function("lanes", |b| {
        b.iter(|| {
            let mut v = xs.clone();
            exp_in_place(black_box(&mut v));
            v
        })
    });
    g.bench_function("libm", |b| {
        b.iter(|| {
            let mut v = xs.clone();
            black_box(&mut v).iter_mut().for_each(|x| *x = x.exp());
            v
        })
    });
    g.finish();
    let vs: Vec<f64> = (0..7).map(|i| 0.3 * i as f64 - 1.0).collect();
    let mut g = c.benchmark_group("tanh_7");
    g.bench_function("lanes", |b| {
        b.iter(|| {
            let mut v = vs.clone();
            tanh_in_place(black_box(&mut v));
            v
        })
    });
    g.bench_function("libm", |b| {
        b.iter(|| {
            let mut v = vs.clone();
            black_box(&mut v).iter_mut().for_each(|x| *x = x.tanh());
            v
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
