//! The paper's 2-link arm (Table 1) loaded from URDF against the closed forms (61)–(64),
//! corrected as in NOTES.md errata 1–2 — and, for G, with the m2·l_k2·g·cos(q1+q2) term of
//! the first entry that the printed (61) omits altogether (checked independently below as
//! the gradient of the potential energy).

mod common;

use common::{random_vec, rng};
use neurobarrier_robot_model::{
    Data, coriolis_matrix, crba, frame_jacobian, generalized_gravity, nonlinear_effects,
    potential_energy,
};

const M1: f64 = 2.5;
const M2: f64 = 1.2;
const L1: f64 = 0.75;
const L2: f64 = 0.45;
const LK1: f64 = L1 / 2.0;
const LK2: f64 = L2 / 2.0;
const I1: f64 = 0.35156;
const I2: f64 = 0.06075;
const G: f64 = 9.81;

fn closed_m(q: &[f64]) -> [[f64; 2]; 2] {
    let c2 = q[1].cos();
    let m11 = M1 * LK1 * LK1 + I1 + I2 + M2 * (L1 * L1 + LK2 * LK2 + 2.0 * L1 * LK2 * c2);
    let m12 = M2 * (LK2 * LK2 + L1 * LK2 * c2) + I2;
    let m22 = M2 * LK2 * LK2 + I2;
    [[m11, m12], [m12, m22]]
}

/// (63) with erratum 2: entry (2,2) is 0.
fn closed_c(q: &[f64], qd: &[f64]) -> [[f64; 2]; 2] {
    let h = M2 * L1 * LK2 * q[1].sin();
    [[-h * qd[1], -h * (qd[0] + qd[1])], [h * qd[0], 0.0]]
}

/// (61) with erratum 1 (l_k1 in the first entry) plus the missing m2 l_k2 g cos(q1+q2).
fn closed_g(q: &[f64]) -> [f64; 2] {
    let c12 = (q[0] + q[1]).cos();
    [
        (M1 * LK1 + M2 * L1) * G * q[0].cos() + M2 * LK2 * G * c12,
        M2 * LK2 * G * c12,
    ]
}

/// (64): the x and z rows of the tip's linear Jacobian.
fn closed_j(q: &[f64]) -> [[f64; 2]; 2] {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    [
        [-L1 * s1 - L2 * s12, -L2 * s12],
        [L1 * c1 + L2 * c12, L2 * c12],
    ]
}

fn states() -> Vec<(Vec<f64>, Vec<f64>)> {
    let mut r = rng(61);
    let mut out = vec![
        (vec![0.0, 0.0], vec![0.0, 0.0]),
        (vec![0.0, 2.0], vec![0.5, -1.0]),
    ];
    for _ in 0..200 {
        out.push((
            random_vec(&mut r, 2, std::f64::consts::PI),
            random_vec(&mut r, 2, 3.0),
        ));
    }
    out
}

#[test]
fn model_structure() {
    let model = common::two_link();
    assert_eq!(model.nq(), 2);
    assert_eq!(model.nv(), 2);
    assert_eq!(
        model.joint_names().collect::<Vec<_>>(),
        ["joint1", "joint2"]
    );
    assert!((model.total_mass() - (M1 + M2)).abs() < 1e-15);
}

#[test]
fn mass_matrix_matches_eq62() {
    let model = common::two_link();
    let mut data = Data::new(&model);
    for (q, _) in states() {
        let m = crba(&model, &mut data, &q);
        let e = closed_m(&q);
        for i in 0..2 {
            for j in 0..2 {
                assert!(
                    (m[(i, j)] - e[i][j]).abs() < 1e-12,
                    "M[{i},{j}] at {q:?}: {} vs {}",
                    m[(i, j)],
                    e[i][j]
                );
            }
        }
    }
}

#[test]
fn coriolis_matches_corrected_eq63() {
    let model = common::two_link();
    let mut data = Data::new(&model);
    for (q, qd) in states() {
        let c = coriolis_matrix(&model, &mut data, &q, &qd);
        let e = closed_c(&q, &qd);
        for i in 0..2 {
            for j in 0..2 {
                assert!(
                    (c[(i, j)] - e[i][j]).abs() < 1e-12,
                    "C[{i},{j}] at {q:?} {qd:?}: {} vs {}",
                    c[(i, j)],
                    e[i][j]
                );
            }
        }
    }
}

#[test]
fn gravity_matches_corrected_eq61() {
    let model = common::two_link();
    let mut data = Data::new(&model);
    for (q, _) in states() {
        let g = generalized_gravity(&model, &mut data, &q);
        let e = closed_g(&q);
        for i in 0..2 {
            assert!(
                (g[i] - e[i]).abs() < 1e-12,
                "G[{i}] at {q:?}: {} vs {}",
                g[i],
                e[i]
            );
        }
    }
}

/// The printed (61) first entry, even with erratum 1, is not the gradient of the potential
/// energy: the closed form above (with the m2 l_k2 g cos(q1+q2) term) is. Central differences
/// of V(q) = g [m1 l_k1 sin q1 + m2 (l1 sin q1 + l_k2 sin(q1+q2))] written out by hand.
#[test]
fn closed_gravity_is_gradient_of_potential() {
    let v = |q: &[f64]| {
        G * (M1 * LK1 * q[0].sin() + M2 * (L1 * q[0].sin() + LK2 * (q[0] + q[1]).sin()))
    };
    let model = common::two_link();
    let mut data = Data::new(&model);
    let h = 1e-6;
    for (q, _) in states().into_iter().take(20) {
        let e = closed_g(&q);
        for i in 0..2 {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[i] += h;
            qm[i] -= h;
            let d = (v(&qp) - v(&qm)) / (2.0 * h);
            assert!((d - e[i]).abs() < 1e-8, "dV/dq{i}: {d} vs {}", e[i]);
            // and the model's potential energy agrees with the hand-written V up to a constant
            let dm = (potential_energy(&model, &mut data, &qp)
                - potential_energy(&model, &mut data, &qm))
                / (2.0 * h);
            assert!((dm - e[i]).abs() < 1e-8);
        }
    }
    // printed (61) with erratum 1 misses a term: it differs wherever cos(q1+q2) != 0
    let q = [0.3_f64, 0.4];
    let printed = (M1 * LK1 + M2 * L1) * G * q[0].cos();
    assert!((printed - closed_g(&q)[0]).abs() > 1.0);
}

#[test]
fn nle_is_c_qdot_plus_g() {
    let model = common::two_link();
    let mut data = Data::new(&model);
    for (q, qd) in states() {
        let c = closed_c(&q, &qd);
        let g = closed_g(&q);
        let h = nonlinear_effects(&model, &mut data, &q, &qd);
        for i in 0..2 {
            let e = c[i][0] * qd[0] + c[i][1] * qd[1] + g[i];
            assert!((h[i] - e).abs() < 1e-12, "nle[{i}]: {} vs {e}", h[i]);
        }
    }
}

#[test]
fn tip_jacobian_matches_eq64() {
    let model = common::two_link();
    let mut data = Data::new(&model);
    let tip = model.link_id("tip").unwrap();
    for (q, _) in states() {
        let j = frame_jacobian(&model, &mut data, &q, tip);
        let e = closed_j(&q);
        for (row, jrow) in [(0usize, 0usize), (2, 1)] {
            for col in 0..2 {
                assert!(
                    (j[(row, col)] - e[jrow][col]).abs() < 1e-12,
                    "J[{row},{col}] at {q:?}"
                );
            }
        }
        // planar arm: no y motion, rotation about -y only
        for col in 0..2 {
            assert!(j[(1, col)].abs() < 1e-15);
            assert!((j[(4, col)] + 1.0).abs() < 1e-15);
        }
    }
}
