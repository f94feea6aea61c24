//! Best-batch timing of the dynamics algorithms: for each model, the smallest mean time per
//! call over 200 batches of 200 calls (seeded states). Under load from other processes this
//! is steadier than a median, because it keeps the batches that ran undisturbed.
//!
//! `cargo run --release -p robot-model --example best_batch [URDF…]` (run from the workspace
//! root; default: the models/ 2-link, UR5 and Panda).

use neurobarrier_robot_model::{
    Data, LoadOptions, Model, coriolis_matrix, crba, forward_dynamics_aba,
    forward_dynamics_cholesky, nonlinear_effects, rnea,
};
use std::hint::black_box;

fn best_batch_ns<F: FnMut(usize)>(mut f: F) -> f64 {
    let mut best = f64::MAX;
    for _ in 0..200 {
        let t = std::time::Instant::now();
        for k in 0..200 {
            f(k);
        }
        best = best.min(t.elapsed().as_nanos() as f64 / 200.0);
    }
    best
}

fn main() -> Result<(), neurobarrier_robot_model::ModelError> {
    let mut files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() {
        files = [
            "models/xia2019-2link/xia2019-2link.urdf",
            "models/ur5/ur5.urdf",
            "models/panda/panda.urdf",
        ]
        .map(String::from)
        .to_vec();
    }
    for file in &files {
        let m = Model::from_urdf_file(file, &LoadOptions::default())?;
        let n = m.nv();
        // deterministic states in [-2, 2]
        let st: Vec<Vec<f64>> = (0..64)
            .map(|k| {
                (0..n)
                    .map(|i| ((k * 7 + i * 3) as f64 * 0.37).sin() * 2.0)
                    .collect()
            })
            .collect();
        let s = |k: usize, o: usize| &st[(k + o) % 64];
        let mut d = Data::new(&m);
        let t_rnea = best_batch_ns(|k| {
            black_box(rnea(&m, &mut d, s(k, 0), s(k, 1), s(k, 2))[0]);
        });
        let t_crba = best_batch_ns(|k| {
            black_box(crba(&m, &mut d, s(k, 0))[(0, 0)]);
        });
        let t_aba = best_batch_ns(|k| {
            black_box(forward_dynamics_aba(&m, &mut d, s(k, 0), s(k, 1), s(k, 2))[0]);
        });
        let t_chol = best_batch_ns(|k| {
            black_box(forward_dynamics_cholesky(&m, &mut d, s(k, 0), s(k, 1), s(k, 2))[0]);
        });
        let t_nle = best_batch_ns(|k| {
            black_box(nonlinear_effects(&m, &mut d, s(k, 0), s(k, 1))[0]);
        });
        let t_c = best_batch_ns(|k| {
            black_box(coriolis_matrix(&m, &mut d, s(k, 0), s(k, 1))[(0, 0)]);
        });
        println!(
            "{file} ({n} DOF): rnea {t_rnea:.0} ns, crba {t_crba:.0} ns, aba {t_aba:.0} ns, \
             cholesky {t_chol:.0} ns, nle {t_nle:.0} ns, coriolis {t_c:.0} ns"
        );
    }
    Ok(())
}
