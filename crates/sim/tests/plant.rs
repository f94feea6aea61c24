//! The plant against independent sources: eq. (64)'s closed-form Jacobian,
//! CRBA + nonlinear effects versus forward dynamics, the identity
//! `F(Z) + τ = M(q̈ − α̇)` of eq. (47), and energy conservation of the RK4
//! free swing.

use std::path::Path;
use std::sync::Arc;

use neurobarrier_sim::RigidBodyPlant as Plant;
use neurobarrier_sim::disturbance::{Force, Friction};
use neurobarrier_sim::integrator::Rk4;
use neurobarrier_sim::reference::{Harmonic, SinusoidSum, Trig};
use rand::{Rng, SeedableRng};
use robot_model::{LoadOptions, Model};

const L1: f64 = 0.75;
const L2: f64 = 0.45;

fn model() -> Arc<Model> {
    let p =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link/xia2019-2link.urdf");
    Arc::new(Model::from_urdf_file(p, &LoadOptions::default()).unwrap())
}

fn constant_force(fx: f64, fz: f64) -> Force {
    let c = |o| SinusoidSum {
        offset: o,
        terms: vec![],
    };
    Force::new([c(fx), c(0.0), c(fz)], [false; 3], 0.0, true, 0)
}

#[test]
fn jt_f_is_eq_64_transposed() {
    let m = model();
    let tool = m.link_id("tool");
    let mut p = Plant::new(m, tool, Force::zero(), None);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    for _ in 0..50 {
        let q = [rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0)];
        let f = [
            rng.random_range(-5.0..5.0),
            0.0,
            rng.random_range(-5.0..5.0),
        ];
        let mut out = [0.0; 2];
        p.jt_f(&q, f, &mut out);
        let (s1, c1, s12, c12) = (
            q[0].sin(),
            q[0].cos(),
            (q[0] + q[1]).sin(),
            (q[0] + q[1]).cos(),
        );
        // eq (64): rows d(x, y_vertical)/dq; the paper's f_y is world z.
        let j = [
            [-L1 * s1 - L2 * s12, -L2 * s12],
            [L1 * c1 + L2 * c12, L2 * c12],
        ];
        let exp = [
            j[0][0] * f[0] + j[1][0] * f[2],
            j[0][1] * f[0] + j[1][1] * f[2],
        ];
        for i in 0..2 {
            assert!((out[i] - exp[i]).abs() < 1e-12, "{out:?} vs {exp:?}");
        }
    }
}

#[test]
fn derivative_solves_the_equation_of_motion() {
    // M q̈ + h = τ − Jᵀf − τ_f, with M from CRBA, h from nonlinear effects
    // (RNEA at zero acceleration), Jᵀf from the plant: checks the ABA-based
    // derivative against independent algorithms.
    let m = model();
    let tool = m.link_id("tool");
    let fr = Friction {
        viscous: vec![0.3, 0.1],
        coulomb: vec![0.5, 0.2],
        smoothing_velocity: 0.05,
    };
    let mut p = Plant::new(m.clone(), tool, constant_force(1.5, -2.0), Some(fr.clone()));
    let mut data = robot_model::Data::new(&m);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
    for _ in 0..30 {
        let y: Vec<f64> = (0..4).map(|_| rng.random_range(-2.0..2.0)).collect();
        let tau = [rng.random_range(-20.0..20.0), rng.random_range(-5.0..5.0)];
        let mut dy = [0.0; 4];
        p.derivative(0.0, &y, &tau, &mut dy);
        assert_eq!(&dy[..2], &y[2..]);
        let (q, v) = (&y[..2], &y[2..]);
        let mm = robot_model::crba(&m, &mut data, q).clone();
        let h = robot_model::nonlinear_effects(&m, &mut data, q, v).clone();
        let mut jtf = [0.0; 2];
        p.jt_f(q, [1.5, 0.0, -2.0], &mut jtf);
        let mut tf = [0.0; 2];
        fr.torque(v, &mut tf);
        for i in 0..2 {
            let lhs = mm[(i, 0)] * dy[2] + mm[(i, 1)] * dy[3] + h[i];
            let rhs = tau[i] - jtf[i] - tf[i];
            assert!(
                (lhs - rhs).abs() < 1e-9 * (1.0 + rhs.abs()),
                "{lhs} vs {rhs}"
            );
        }
    }
}

#[test]
fn unknown_term_satisfies_eq_47_identity() {
    // F = −(Jᵀf + Cẋ + G + Mα̇ + τ_f) and M q̈ = τ − Jᵀf − Cẋ − G − τ_f
    // give F + τ = M (q̈ − α̇) for any α̇.
    let m = model();
    let tool = m.link_id("tool");
    let h = Harmonic {
        kind: Trig::Cos,
        amplitude: 2.0,
        omega: 1.0,
        phase: 0.0,
    };
    let axes = [
        SinusoidSum {
            offset: 0.5,
            terms: vec![h],
        },
        SinusoidSum::default(),
        SinusoidSum {
            offset: 1.0,
            terms: vec![],
        },
    ];
    let fr = Friction {
        viscous: vec![0.2, 0.2],
        coulomb: vec![0.1, 0.3],
        smoothing_velocity: 0.01,
    };
    let mut p = Plant::new(
        m.clone(),
        tool,
        Force::new(axes, [true, false, true], 0.1, true, 9),
        Some(fr),
    );
    p.force_mut().sample_noise();
    let mut data = robot_model::Data::new(&m);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    for k in 0..30 {
        let t = 0.37 * k as f64;
        let y: Vec<f64> = (0..4).map(|_| rng.random_range(-2.0..2.0)).collect();
        let tau = [rng.random_range(-20.0..20.0), rng.random_range(-5.0..5.0)];
        let ad = [rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0)];
        let mut dy = [0.0; 4];
        p.derivative(t, &y, &tau, &mut dy);
        let mut f = [0.0; 2];
        p.unknown_term(t, &y[..2], &y[2..], &ad, &mut f);
        let mm = robot_model::crba(&m, &mut data, &y[..2]).clone();
        for i in 0..2 {
            let rhs = mm[(i, 0)] * (dy[2] - ad[0]) + mm[(i, 1)] * (dy[3] - ad[1]);
            assert!((f[i] + tau[i] - rhs).abs() < 1e-9 * (1.0 + rhs.abs()));
        }
    }
}

fn energy(m: &Model, d: &mut robot_model::Data, y: &[f64]) -> f64 {
    robot_model::kinetic_energy(m, d, &y[..2], &y[2..])
        + robot_model::potential_energy(m, d, &y[..2])
}

#[test]
fn free_swing_conserves_energy_and_friction_dissipates_it() {
    let m = model();
    let mut data = robot_model::Data::new(&m);
    for friction in [
        None,
        Some(Friction {
            viscous: vec![0.2, 0.1],
            coulomb: vec![0.3, 0.1],
            smoothing_velocity: 0.01,
        }),
    ] {
        let dissipative = friction.is_some();
        let mut p = Plant::new(m.clone(), None, Force::zero(), friction);
        let mut y = vec![0.3, -0.4, 0.0, 0.0];
        let mut rk = Rk4::new(4);
        let e0 = energy(&m, &mut data, &y);
        let mut prev = e0;
        let dt = 1e-3;
        for k in 0..2000 {
            rk.step(
                |t, y, dy| p.derivative(t, y, &[0.0, 0.0], dy),
                k as f64 * dt,
                dt,
                &mut y,
            );
            let e = energy(&m, &mut data, &y);
            if dissipative {
                assert!(e <= prev + 1e-9, "energy rose at step {k}: {prev} → {e}");
            } else {
                assert!(
                    (e - e0).abs() < 1e-6 * e0.abs().max(1.0),
                    "drift {} at step {k}",
                    e - e0
                );
            }
            prev = e;
        }
        if dissipative {
            assert!(
                prev < e0 - 0.1,
                "friction must remove energy: {e0} → {prev}"
            );
        }
    }
}

#[test]
fn integrated_is_the_hand_written_rk4_loop_bit_for_bit() {
    // `Integrated<RigidBodyPlant>` advanced one dt per held torque (what
    // Python's plant_rollout does) and over periods of 4 dt (the closed
    // loop's substeps) is the RK4 loop written out here on the same
    // derivative, with the disturbance and friction on.
    use neurobarrier_sim::{Integrated, Plant as _};
    let m = model();
    let tool = m.link_id("tool");
    let fr = Friction {
        viscous: vec![0.3, 0.1],
        coulomb: vec![0.5, 0.2],
        smoothing_velocity: 0.05,
    };
    let force = || {
        let h = |a: f64| SinusoidSum {
            offset: 0.5,
            terms: vec![Harmonic {
                amplitude: a,
                omega: 1.0,
                phase: 0.0,
                kind: Trig::Cos,
            }],
        };
        Force::new([h(2.0), h(0.0), h(1.0)], [false; 3], 0.0, true, 0)
    };
    let dt = 1e-3;
    let mut reference = Plant::new(m.clone(), tool, force(), Some(fr.clone()));
    let mut rk = Rk4::new(4);
    let mut y = vec![0.1, 1.9, 0.3, -0.2];
    let mut p = Integrated::new(Plant::new(m, tool, force(), Some(fr)), dt).unwrap();
    p.set_state(&y[..2], &y[2..]);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let mut t0 = 0.0;
    for k in 0..200 {
        let tau = [rng.random_range(-5.0..5.0), rng.random_range(-5.0..5.0)];
        let substeps = if k % 2 == 0 { 1 } else { 4 };
        for s in 0..substeps {
            rk.step(
                |t, y, dy| reference.derivative(t, y, &tau, dy),
                t0 + s as f64 * dt,
                dt,
                &mut y,
            );
        }
        p.advance(t0, substeps as f64 * dt, &tau);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(p.state()), bits(&y), "step {k}");
        t0 += substeps as f64 * dt;
    }
}
