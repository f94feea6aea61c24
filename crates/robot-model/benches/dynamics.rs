//! criterion benches of RNEA, CRBA, forward dynamics (ABA and the Cholesky variant) and
//! nonlinear effects on the 2-link arm, a 6-DOF and a 7-DOF chain. Uses the models/ URDFs
//! (xia2019-2link, ur5, panda) when they exist, else the in-crate test robots. Inputs are
//! seeded random states prepared outside the timed closure; each iteration cycles through them.

use criterion::{Criterion, criterion_group, criterion_main};
use neurobarrier_robot_model::{
    Data, LoadOptions, Model, crba, forward_dynamics, forward_dynamics_aba,
    forward_dynamics_cholesky, nonlinear_effects, rnea,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::path::Path;

fn load(models_path: &str, test_urdf: &str, opts: &LoadOptions) -> (String, Model) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let shipped = root.join("../..").join(models_path);
    let path = if shipped.exists() {
        shipped
    } else {
        root.join("tests/urdf").join(test_urdf)
    };
    let model = Model::from_urdf_file(&path, opts)
        .or_else(|_| {
            Model::from_urdf_file(
                root.join("tests/urdf").join(test_urdf),
                &LoadOptions::default(),
            )
        })
        .expect("bench model loads");
    (format!("{}dof", model.nv()), model)
}

fn bench(c: &mut Criterion) {
    let panda_opts = LoadOptions::default();
    let models = [
        load(
            "models/xia2019-2link/xia2019-2link.urdf",
            "two_link.urdf",
            &LoadOptions::default(),
        ),
        load(
            "models/ur5/ur5.urdf",
            "chain6.urdf",
            &LoadOptions::default(),
        ),
        load("models/panda/panda.urdf", "chain7.urdf", &panda_opts),
    ];
    for (label, model) in &models {
        let n = model.nv();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let states: Vec<[Vec<f64>; 3]> = (0..64)
            .map(|_| std::array::from_fn(|_| (0..n).map(|_| rng.random_range(-2.0..2.0)).collect()))
            .collect();
        let mut data = Data::new(model);
        let mut group = c.benchmark_group(label.as_str());
        let mut k = 0usize;
        let mut next = || {
            k = (k + 1) % states.len();
            k
        };
        group.bench_function("rnea", |b| {
            b.iter(|| {
                let s = &states[next()];
                black_box(rnea(model, &mut data, &s[0], &s[1], &s[2])[0])
            })
        });
        group.bench_function("crba", |b| {
            b.iter(|| black_box(crba(model, &mut data, &states[next()][0])[(0, 0)]))
        });
        group.bench_function("forward_dynamics", |b| {
            b.iter(|| {
                let s = &states[next()];
                black_box(forward_dynamics(model, &mut data, &s[0], &s[1], &s[2])[0])
            })
        });
        group.bench_function("forward_dynamics_aba", |b| {
            b.iter(|| {
                let s = &states[next()];
                black_box(forward_dynamics_aba(model, &mut data, &s[0], &s[1], &s[2])[0])
            })
        });
        group.bench_function("forward_dynamics_cholesky", |b| {
            b.iter(|| {
                let s = &states[next()];
                black_box(forward_dynamics_cholesky(model, &mut data, &s[0], &s[1], &s[2])[0])
            })
        });
        group.bench_function("nonlinear_effects", |b| {
            b.iter(|| {
                let s = &states[next()];
                black_box(nonlinear_effects(model, &mut data, &s[0], &s[1])[0])
            })
        });
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
