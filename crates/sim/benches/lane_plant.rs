//! criterion bench of plant steps per second per run: the single-run
//! `Integrated<RigidBodyPlant>::advance` against `LaneRigidBodyPlant::advance` (four runs
//! per call, throughput counted per run), one RK4 step of dt = 1 ms, on the paper's 2-link
//! arm (`paper-dcrbf.toml`: its force and noise) and the Panda (`panda-iblf-dcrbf.toml`:
//! 1 kg payload, friction, tool-force noise), and both bare URDFs (`*_bare`: no payload, force
//! or friction, as `crates/sim/bench/mujoco_rollout.py` gives them to MuJoCo). Every lane
//! runs its own plant (seeds 1–4). The
//! state is reset every 1000 steps (the torques, a held gravity-ish constant, would let the
//! arms wander off), the same for both.

use std::hint::black_box;
use std::path::Path;
use std::sync::Arc;

use control::batch::LANES;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use neurobarrier_sim::batch::{LanePlant, LaneRigidBodyPlant};
use neurobarrier_sim::disturbance::Force;
use neurobarrier_sim::{Integrated, Plant, RigidBodyPlant, Scenario};
use robot_model::{LoadOptions, Model};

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

/// The bare URDF as MuJoCo's rollout sees it in `crates/sim/bench/mujoco_rollout.py`: no
/// payload, force or friction.
fn bare(rel: &str) -> impl Fn() -> RigidBodyPlant {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../models")
        .join(rel);
    let model = Arc::new(Model::from_urdf_file(path, &LoadOptions::default()).unwrap());
    move || RigidBodyPlant::new(model.clone(), None, Force::zero(), None)
}

/// Lane `l`'s plant of a case.
type MakePlant = Box<dyn Fn(usize) -> RigidBodyPlant>;

fn bench(c: &mut Criterion) {
    let mut cases: Vec<(&str, MakePlant)> = Vec::new();
    for (label, dir, file) in [
        ("2link", "xia2019-2link", "paper-dcrbf.toml"),
        ("panda", "panda", "panda-iblf-dcrbf.toml"),
    ] {
        let sc = scenarios(dir, file);
        cases.push((label, Box::new(move |l| sc[l].plant())));
    }
    for (label, rel) in [
        ("2link_bare", "xia2019-2link/xia2019-2link.urdf"),
        ("panda_bare", "panda/panda.urdf"),
    ] {
        let make = bare(rel);
        cases.push((label, Box::new(move |_| make())));
    }
    for (label, plant) in cases {
        let n = plant(0).dof();
        let q0: Vec<f64> = (0..n).map(|i| 0.2 + 0.1 * i as f64).collect();
        let v0 = vec![0.1; n];
        let tau: Vec<f64> = (0..n).map(|i| 1.0 - 0.2 * i as f64).collect();
        let mut g = c.benchmark_group(format!("plant_step/{label}"));
        g.throughput(Throughput::Elements(1));
        let mut single: Integrated<RigidBodyPlant> = Integrated::new(plant(0), DT).unwrap();
        single.set_state(&q0, &v0);
        let mut k = 0usize;
        g.bench_function("single", |b| {
            b.iter(|| {
                k += 1;
                if k.is_multiple_of(1000) {
                    single.set_state(&q0, &v0);
                }
                single.advance(black_box(k as f64 * DT), DT, black_box(&tau));
            })
        });
        g.throughput(Throughput::Elements(LANES as u64));
        let mut lanes = LaneRigidBodyPlant::from_plants(std::array::from_fn(&plant), DT).unwrap();
        for l in 0..LANES {
            lanes.set_state(l, &q0, &v0);
        }
        let tau_l: Vec<[f64; LANES]> = tau.iter().map(|&t| [t, 0.9 * t, 1.1 * t, -t]).collect();
        let mut k = 0usize;
        g.bench_function("lanes", |b| {
            b.iter(|| {
                k += 1;
                if k.is_multiple_of(1000) {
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
