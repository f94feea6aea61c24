//! criterion bench of the lane-parallel ABA and CRBA against the single-run ones, per
//! state: one `forward_dynamics_with_forces` (throughput 1) against one `aba_lanes` of four
//! states (throughput 4), with a force on the last link; and four single-run `crba`
//! (throughput 4) against one `crba_lanes` of the same four states (throughput 4); on the
//! 2-link arm and the Panda of models/ (four lanes of the same model, four seeded random
//! states).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nalgebra::Vector6;
use neurobarrier_robot_model::lanes::{LANES, Lanes};
use neurobarrier_robot_model::{
    Data, LaneData, LaneModel, LoadOptions, Model, aba_lanes, crba, crba_lanes,
    forward_dynamics_with_forces,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
    for (label, file) in [
        ("2link", "xia2019-2link/xia2019-2link.urdf"),
        ("panda", "panda/panda.urdf"),
    ] {
        let model = Model::from_urdf_file(root.join(file), &LoadOptions::default()).unwrap();
        let n = model.nv();
        let mut r = ChaCha8Rng::seed_from_u64(5);
        let mut x = || -> Vec<Lanes> {
            (0..n)
                .map(|_| std::array::from_fn(|_| r.random_range(-1.0..1.0)))
                .collect()
        };
        let (q, v, tau) = (x(), x(), x());
        let link = model.link_at(model.num_links() - 1).unwrap();
        let f: [Lanes; 3] = [[1.0; LANES], [-2.0; LANES], [0.5; LANES]];
        let mut g = c.benchmark_group(format!("aba/{label}"));
        g.throughput(Throughput::Elements(1));
        let mut data = Data::new(&model);
        let lane0 = |x: &[Lanes]| -> Vec<f64> { x.iter().map(|v| v[0]).collect() };
        let (q0, v0, t0) = (lane0(&q), lane0(&v), lane0(&tau));
        let w = [(link, Vector6::new(1.0, -2.0, 0.5, 0.0, 0.0, 0.0))];
        g.bench_function("single", |b| {
            b.iter(|| {
                black_box(
                    forward_dynamics_with_forces(&model, &mut data, black_box(&q0), &v0, &t0, &w)
                        [0],
                )
            })
        });
        g.throughput(Throughput::Elements(LANES as u64));
        let lm = LaneModel::new([&model; LANES]).unwrap();
        let mut ld = LaneData::new(&lm);
        g.bench_function("lanes", |b| {
            b.iter(|| {
                black_box(aba_lanes(&lm, &mut ld, black_box(&q), &v, &tau, Some((link, &f)))[0])
            })
        });
        let mut lp = LaneData::with_backend(&lm, neurobarrier_robot_model::Backend::Portable);
        g.bench_function("lanes_portable", |b| {
            b.iter(|| {
                black_box(aba_lanes(&lm, &mut lp, black_box(&q), &v, &tau, Some((link, &f)))[0])
            })
        });
        g.finish();

        let mut g = c.benchmark_group(format!("crba/{label}"));
        g.throughput(Throughput::Elements(LANES as u64));
        let per_lane: [Vec<f64>; LANES] = std::array::from_fn(|l| q.iter().map(|v| v[l]).collect());
        g.bench_function("single_x4", |b| {
            b.iter(|| {
                let mut s = 0.0;
                for ql in &per_lane {
                    s += crba(&model, &mut data, black_box(ql))[(n - 1, 0)];
                }
                black_box(s)
            })
        });
        g.bench_function("lanes", |b| {
            b.iter(|| black_box(crba_lanes(&lm, &mut ld, black_box(&q))[n - 1]))
        });
        g.bench_function("lanes_portable", |b| {
            b.iter(|| black_box(crba_lanes(&lm, &mut lp, black_box(&q))[n - 1]))
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
