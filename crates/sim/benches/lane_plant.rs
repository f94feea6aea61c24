//! criterion bench of plant steps per second per run: the single-run
//! `Integrated<RigidBodyPlant>::advance` against `LaneRigidBodyPlant::advance` (four runs
//! per call, throughput counted per run), one RK4 step of dt = 1 ms, on the paper's 2-link
//! arm (`paper-dcrbf.toml`: its force and noise) and the Panda (`panda-iblf-dcrbf.toml`:
//! 1 kg payload, friction, tool-force noise). Every lane runs its own plant (seeds 1–4). The
//! state is reset every 1000 steps (the torques, a held gravity-ish constant, would let the
//! arms wander off), the same for both.

use std::hint::black_box;
use std::path::Path;

use control::batch::LANES;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use neurobarrier_sim::batch::{LanePlant, LaneRigidBodyPlant};
use neurobarrier_sim::{Integrated, Plant, RigidBodyPlant, Scenario};

const DT: f64 = 1e-3;

fn scenarios(dir: &str, file: &str) -> Vec<Scenario> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../models")
        .join(dir);
    let text = std::fs::read_to_string(dir.join(file)).unwrap();
    (0..LANES)
        .map(|l| {
            let mut t: toml::Table = text.parse().unwrap();
            t.insert("seed".into(), (1 + l as i64).into());
            Scenario::from_toml_value(t.into(), &dir, "bench").unwrap()
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    for (label, dir, file) in [
        ("2link", "xia2019-2link", "paper-dcrbf.toml"),
        ("panda", "panda", "panda-iblf-dcrbf.toml"),
    ] {
        let sc = scenarios(dir, file);
        let n = sc[0].model().nv();
        let q0: Vec<f64> = (0..n).map(|i| 0.2 + 0.1 * i as f64).collect();
        let v0 = vec![0.1; n];
        let tau: Vec<f64> = (0..n).map(|i| 1.0 - 0.2 * i as f64).collect();
        let mut g = c.benchmark_group(format!("plant_step/{label}"));
        g.throughput(Throughput::Elements(1));
        let mut single: Integrated<RigidBodyPlant> = Integrated::new(sc[0].plant(), DT).unwrap();
        single.set_state(&q0, &v0);
        let mut k = 0usize;
        g.bench_function("single", |b| {
            b.iter(|| {
                k += 1;
                if k % 1000 == 0 {
                    single.set_state(&q0, &v0);
                }
                single.advance(black_box(k as f64 * DT), DT, black_box(&tau));
            })
        });
        g.throughput(Throughput::Elements(LANES as u64));
        let mut lanes =
            LaneRigidBodyPlant::from_plants(std::array::from_fn(|l| sc[l].plant()), DT).unwrap();
        for l in 0..LANES {
            lanes.set_state(l, &q0, &v0);
        }
        let tau_l: Vec<[f64; LANES]> = tau.iter().map(|&t| [t, 0.9 * t, 1.1 * t, -t]).collect();
        let mut k = 0usize;
        g.bench_function("lanes", |b| {
            b.iter(|| {
                k += 1;
                if k % 1000 == 0 {
                    for l in 0..LANES {
                        lanes.set_state(l, &q0, &v0);
                    }
                }
                lanes.advance(
                    [true; LANES],
                    black_box(k as f64 * DT),
                    DT,
                    black_box(&tau_l),
                );
            })
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
