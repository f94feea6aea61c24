//! The lane-parallel mass matrix (`crba_lanes`) against the single-run `crba` on each lane's
//! own model: four different configurations and per-lane inertias (a payload on every
//! link, different per lane) on the paper's 2-link arm, the Panda, the UR5 and the in-crate
//! branching tree (with a prismatic joint); exact symmetry and exact zeros between joints
//! on different branches; positive definiteness; the kinetic energy `½ q̇ᵀ M q̇` against the
//! body-by-body `kinetic_energy` per lane; the same bits from the portable and the AVX2
//! kernels; and lanes that never mix.

mod common;

use common::{bits, lane, lane_bits, lane_model, pack, random_vec, rng};
use nalgebra::DMatrix;
use neurobarrier_robot_model::lanes::{LANES, Lanes};
use neurobarrier_robot_model::{
    Backend, Data, LaneData, LaneModel, LoadOptions, Model, crba, crba_lanes, kinetic_energy,
};
use std::path::Path;

/// Relative tolerance of a lane's entry against the single-run CRBA, scaled by
/// `1 + max |M_ij|`: the two evaluate the same sums in different frames (world against body
/// frames) and operation orders, so they differ by rounding only.
const TOL: f64 = 1e-12;

/// Lane `l` of a column-major nv × nv lane matrix.
fn lane_matrix(m: &[Lanes], n: usize, l: usize) -> DMatrix<f64> {
    DMatrix::from_fn(n, n, |i, j| m[i + n * j][l])
}

/// `crba_lanes` of a case: nv and the lane matrices.
fn masses(c: &Case) -> (usize, Vec<Lanes>) {
    let lm = lane_model(&c.models);
    let mut ld = LaneData::new(&lm);
    let got = crba_lanes(&lm, &mut ld, &c.q).to_vec();
    // the result is also the data's mass matrix
    assert_eq!(ld.mass_matrix(), &got[..]);
    (lm.nv(), got)
}

struct Case {
    models: [Model; LANES],
    q: Vec<Lanes>,
    v: Vec<Lanes>,
}

fn case(path: &Path, opts: &LoadOptions, seed: u64) -> Case {
    let mut r = rng(seed);
    let models = common::lane_models(path, opts, &mut r);
    let n = models[0].nv();
    let q = pack(&std::array::from_fn(|_| random_vec(&mut r, n, 1.5)));
    let v = pack(&std::array::from_fn(|_| random_vec(&mut r, n, 2.0)));
    Case { models, q, v }
}

#[test]
fn each_lane_equals_the_single_run_crba_on_its_model() {
    for (name, path, opts) in common::lane_robots() {
        let mut worst = 0.0f64;
        for seed in 0..8 {
            let c = case(&path, &opts, seed);
            let (n, got) = masses(&c);
            assert_eq!(got.len(), n * n);
            for (l, m) in c.models.iter().enumerate() {
                let mut d = Data::new(m);
                let want = crba(m, &mut d, &lane(&c.q, l)).clone();
                let scale = 1.0 + want.amax();
                let ml = lane_matrix(&got, n, l);
                for i in 0..n {
                    for j in 0..n {
                        let e = (ml[(i, j)] - want[(i, j)]).abs() / scale;
                        assert!(
                            e <= TOL,
                            "{name} seed {seed} lane {l}: M[{i},{j}] = {} against {}, {e:e}",
                            ml[(i, j)],
                            want[(i, j)]
                        );
                        worst = worst.max(e);
                    }
                }
                // the payloads make the lanes differ: lane l is not lane 0's matrix
                if l > 0 {
                    let m0 = lane_matrix(&got, n, 0);
                    assert!((&ml - &m0).amax() > 1e-3 * scale, "{name}: lanes alike");
                }
            }
        }
        eprintln!("{name}: largest relative difference {worst:e}");
    }
}

#[test]
fn the_lane_mass_matrix_is_exactly_symmetric_with_exact_zeros_across_branches() {
    let mut branch_pairs = 0;
    for (name, path, opts) in common::lane_robots() {
        for seed in 50..54 {
            let c = case(&path, &opts, seed);
            let (n, got) = masses(&c);
            for i in 0..n {
                for j in 0..n {
                    let (a, b) = (got[i + n * j], got[j + n * i]);
                    assert_eq!(
                        a.map(f64::to_bits),
                        b.map(f64::to_bits),
                        "{name} seed {seed}: M[{i},{j}] ≠ M[{j},{i}] bitwise"
                    );
                    let m = &c.models[0];
                    if !m.is_ancestor(i, j) && !m.is_ancestor(j, i) {
                        branch_pairs += 1;
                        assert_eq!(a, [0.0; LANES], "{name}: joints {i}, {j} on two branches");
                    }
                }
            }
        }
    }
    // the branching tree has joints on different branches: the zeros were checked
    assert!(branch_pairs > 0);
}

#[test]
fn every_lane_mass_matrix_is_positive_definite() {
    for (name, path, opts) in common::lane_robots() {
        for seed in 60..64 {
            let c = case(&path, &opts, seed);
            let (n, got) = masses(&c);
            for l in 0..LANES {
                let m = lane_matrix(&got, n, l);
                let eig = m.clone().symmetric_eigen();
                let min = eig.eigenvalues.min();
                assert!(
                    min > 0.0 && m.cholesky().is_some(),
                    "{name} seed {seed} lane {l}: λ_min = {min:e}"
                );
            }
        }
    }
}

#[test]
fn half_qdot_m_qdot_is_the_kinetic_energy_of_each_lane() {
    for (name, path, opts) in common::lane_robots() {
        for seed in 70..76 {
            let c = case(&path, &opts, seed);
            let (n, got) = masses(&c);
            for (l, m) in c.models.iter().enumerate() {
                let mut d = Data::new(m);
                let (q, v) = (lane(&c.q, l), lane(&c.v, l));
                let want = kinetic_energy(m, &mut d, &q, &v);
                let ml = lane_matrix(&got, n, l);
                let mut t = 0.0;
                for i in 0..n {
                    for j in 0..n {
                        t += v[i] * ml[(i, j)] * v[j];
                    }
                }
                let t = 0.5 * t;
                assert!(want > 1e-3, "{name}: the energy is not trivial ({want})");
                let e = (t - want).abs() / want;
                assert!(
                    e <= 1e-12,
                    "{name} seed {seed} lane {l}: ½ q̇ᵀ M q̇ = {t}, T = {want}, {e:e}"
                );
            }
        }
    }
}

#[test]
fn portable_and_simd_kernels_give_the_same_mass_matrix_bits() {
    for (name, path, opts) in common::lane_robots() {
        for seed in [31, 32] {
            let c = case(&path, &opts, seed);
            let lm = lane_model(&c.models);
            let mut auto = LaneData::new(&lm);
            let mut port = LaneData::with_backend(&lm, Backend::Portable);
            let a = bits(crba_lanes(&lm, &mut auto, &c.q));
            let p = bits(crba_lanes(&lm, &mut port, &c.q));
            assert_eq!(a, p, "{name} seed {seed}");
        }
    }
}

#[test]
fn lanes_never_mix_and_repeated_calls_agree() {
    // a NaN configuration in lane 2 leaves the other lanes' bits unchanged, and a call after
    // it gives the clean result again (no state carried between calls)
    for (name, path, opts) in common::lane_robots() {
        let c = case(&path, &opts, 41);
        let lm = lane_model(&c.models);
        let mut ld = LaneData::new(&lm);
        let clean = crba_lanes(&lm, &mut ld, &c.q).to_vec();
        let mut q = c.q.clone();
        q[0][2] = f64::NAN;
        let dirty = crba_lanes(&lm, &mut ld, &q).to_vec();
        for l in [0, 1, 3] {
            assert_eq!(
                lane_bits(&clean, l),
                lane_bits(&dirty, l),
                "{name}: lane {l} changed"
            );
        }
        assert!(lane(&dirty, 2).iter().any(|x| x.is_nan()));
        let again = crba_lanes(&lm, &mut ld, &c.q).to_vec();
        assert_eq!(bits(&again), bits(&clean), "{name}: a second call differs");
    }
}

#[test]
fn a_configuration_of_the_wrong_length_panics_naming_it() {
    let m = Model::from_urdf_file(
        common::model_urdf("xia2019-2link/xia2019-2link.urdf"),
        &LoadOptions::default(),
    )
    .unwrap();
    let lm = LaneModel::new([&m; LANES]).unwrap();
    let mut ld = LaneData::new(&lm);
    let msg = common::panic_message("a q of length 1 on a 2-joint model is refused", || {
        let _ = crba_lanes(&lm, &mut ld, &[[0.0; LANES]]);
    });
    assert!(
        msg.contains("crba_lanes: q has length 1") && msg.contains("nv = 2"),
        "{msg}"
    );
}
