//! The controllers behind the `Controller` trait: validation (typed errors),
//! step outcomes at the barrier, τ = τ1 + τ2 against an independent
//! evaluation, both τ2 forms, input layouts, the adaptive law (50) as a
//! derivative and its two discrete schemes, and the baselines' exact forms.

#![allow(clippy::needless_range_loop)]

mod common;

use common::TinyNet;
use neurobarrier_control::Law as _;
use neurobarrier_control::iblf::barrier_gain;
use neurobarrier_control::virtual_control::virtual_control;
use neurobarrier_control::{
    AdaptScheme, BacksteppingController, BacksteppingParams, ConfigError, Controller,
    IblfController, IblfParams, InputLayout, LogBlfController, LogBlfParams, NetworkPart,
    NoNetwork, Reference, StepError, Tau2Form, check_assumption1, check_initial_state,
    check_reference,
};
use nn::{ConventionalRbf, Dcrbf, GridSpec, LearningGain, RbfNetwork, SigmaModification, Weights};
use proptest::prelude::*;

fn params() -> IblfParams {
    IblfParams {
        k1: vec![35.0, 6.0],
        k2: vec![65.0, 15.0],
        ka: vec![1.1, 2.1],
    }
}

fn tiny(theta: f64, q: LearningGain) -> NetworkPart<TinyNet> {
    let data = (0..8).map(|i| (i as f64 * 0.77).sin()).collect();
    NetworkPart {
        network: TinyNet { n: 2 },
        weights: Weights::from_col_major(4, 2, data).unwrap(),
        law: SigmaModification {
            q: vec![q; 2],
            theta: vec![theta; 2],
        },
    }
}

const XD: [f64; 2] = [0.4, 1.5];
const XDD: [f64; 2] = [0.3, -0.8];
const XDDD: [f64; 2] = [-0.1, 0.4];

fn reference() -> Reference<'static> {
    Reference {
        xd: &XD,
        xd_dot: &XDD,
        xd_ddot: &XDDD,
    }
}

#[test]
fn config_errors_are_typed() {
    let mk = |p: IblfParams| {
        IblfController::<NoNetwork>::new(p, None, Tau2Form::Smooth, InputLayout::State)
    };
    let mut p = params();
    p.k2[1] = 1.0;
    assert_eq!(
        mk(p).unwrap_err(),
        ConfigError::K2NotAboveOne {
            joint: 1,
            value: 1.0
        }
    );
    let mut p = params();
    p.k1[0] = 0.0;
    assert!(matches!(
        mk(p).unwrap_err(),
        ConfigError::NotPositive {
            what: "k1",
            joint: 0,
            ..
        }
    ));
    let mut p = params();
    p.ka[1] = -2.0;
    assert!(matches!(
        mk(p).unwrap_err(),
        ConfigError::NotPositive {
            what: "k_a",
            joint: 1,
            ..
        }
    ));
    let mut p = params();
    p.k1.push(1.0);
    assert!(matches!(
        mk(p).unwrap_err(),
        ConfigError::Length {
            what: "k1",
            expected: 2,
            got: 3
        }
    ));
    let mut p = params();
    p.k2[0] = f64::NAN;
    assert!(matches!(
        mk(p).unwrap_err(),
        ConfigError::NonFinite {
            what: "k2",
            joint: 0,
            ..
        }
    ));
    let bad_thr = IblfController::<NoNetwork>::new(
        params(),
        None,
        Tau2Form::MoorePenrose { z_threshold: -1.0 },
        InputLayout::State,
    );
    assert!(matches!(
        bad_thr.unwrap_err(),
        ConfigError::NotPositive { .. }
    ));

    let mkn = |n: NetworkPart<TinyNet>| {
        IblfController::new(params(), Some(n), Tau2Form::Smooth, InputLayout::State)
    };
    for th in [0.0, std::f64::consts::SQRT_2, 2.0, -0.1] {
        assert_eq!(
            mkn(tiny(th, LearningGain::Scalar(1.0))).unwrap_err(),
            ConfigError::ThetaOutOfRange {
                joint: 0,
                value: th
            }
        );
    }
    assert!(mkn(tiny(1.41, LearningGain::Scalar(1.0))).is_ok());
    assert!(matches!(
        mkn(tiny(0.1, LearningGain::Scalar(0.0))).unwrap_err(),
        ConfigError::NotPositive { what: "Q", .. }
    ));
    assert!(matches!(
        mkn(tiny(0.1, LearningGain::Diagonal(vec![1.0; 3]))).unwrap_err(),
        ConfigError::Length {
            expected: 4,
            got: 3,
            ..
        }
    ));
    let mut wrong = tiny(0.1, LearningGain::Scalar(1.0));
    wrong.network = TinyNet { n: 3 };
    assert!(matches!(
        mkn(wrong).unwrap_err(),
        ConfigError::Length {
            expected: 8,
            got: 12,
            ..
        }
    ));
    let mut nanw = tiny(0.1, LearningGain::Scalar(1.0));
    nanw.weights.as_mut_slice()[5] = f64::INFINITY;
    assert!(matches!(
        mkn(nanw).unwrap_err(),
        ConfigError::NonFinite { joint: 5, .. }
    ));

    // Assumption 1, initial state, reference bound
    assert_eq!(check_assumption1(&[1.1, 2.1], &[1.0, 2.0]), Ok(()));
    assert_eq!(
        check_assumption1(&[1.1, 2.1], &[1.0, 2.1]),
        Err(ConfigError::Assumption1 {
            joint: 1,
            kc1: 2.1,
            ka: 2.1
        })
    );
    assert!(matches!(
        check_assumption1(&[1.1], &[1.0, 2.0]),
        Err(ConfigError::Length { .. })
    ));
    assert_eq!(check_initial_state(&[0.0, 2.0], &[1.1, 2.1]), Ok(()));
    assert_eq!(
        check_initial_state(&[-1.1, 2.0], &[1.1, 2.1]),
        Err(ConfigError::InitialStateOutsideBarrier {
            joint: 0,
            x1: -1.1,
            ka: 1.1
        })
    );
    assert_eq!(
        check_reference(&[0.5, -2.05], &[1.0, 2.0]),
        Err(ConfigError::ReferenceBeyondBound {
            joint: 1,
            xd: -2.05,
            kc1: 2.0
        })
    );
    // messages name joint and value
    let msg = ConfigError::K2NotAboveOne {
        joint: 1,
        value: 0.5,
    }
    .to_string();
    assert!(
        msg.contains("joint 1") && msg.contains("0.5") && msg.contains("57"),
        "{msg}"
    );
}

#[test]
fn step_outcomes_at_the_barrier_are_typed_never_nan() {
    let mut c = IblfController::new(
        params(),
        Some(tiny(0.1, LearningGain::Scalar(1.0))),
        Tau2Form::paper(),
        InputLayout::State,
    )
    .unwrap();
    let mut tau = [0.0; 2];
    let r = reference();
    assert_eq!(
        c.compute(&[1.1, 0.0], &[0.0, 0.0], &r, &mut tau),
        Err(StepError::BarrierReached {
            joint: 0,
            x1: 1.1,
            ka: 1.1
        })
    );
    assert_eq!(
        c.compute(&[0.0, -2.5], &[0.0, 0.0], &r, &mut tau),
        Err(StepError::BarrierReached {
            joint: 1,
            x1: -2.5,
            ka: 2.1
        })
    );
    assert_eq!(
        c.compute(&[0.0, f64::NAN], &[0.0, 0.0], &r, &mut tau),
        Err(StepError::NonFinite {
            what: "x1",
            joint: 1
        })
    );
    assert_eq!(
        c.compute(&[0.0, 0.0], &[f64::INFINITY, 0.0], &r, &mut tau),
        Err(StepError::NonFinite {
            what: "x2",
            joint: 0
        })
    );
    let bad = Reference {
        xd: &[0.4, 2.2],
        xd_dot: &XDD,
        xd_ddot: &XDDD,
    };
    assert_eq!(
        c.compute(&[0.0, 0.0], &[0.0, 0.0], &bad, &mut tau),
        Err(StepError::ReferenceOutsideBarrier {
            joint: 1,
            xd: 2.2,
            ka: 2.1
        })
    );
    // one ulp inside: finite
    let x = 1.1f64.next_down();
    assert!(c.compute(&[x, 0.0], &[0.0, 0.0], &r, &mut tau).is_ok());
    assert!(tau.iter().all(|t| t.is_finite()));
    // non-finite weights: typed error on tau, held excitation cleared
    c.adaptive_state_mut()[0] = f64::NAN;
    assert!(matches!(
        c.compute(&[0.1, 0.2], &[0.0, 0.0], &r, &mut tau),
        Err(StepError::NonFinite { what: "tau", .. })
    ));
}

/// The iBLF checks its inputs inside the first step's pass (four joints per
/// vector): for n = 1…9 (partial and whole vectors, two blocks), one bad
/// entry at a time — NaN, ±∞ in any of the five signals, `x1` or `x_d` at,
/// one ulp past or far past the barrier — the error is the one the rules
/// give (the first non-finite entry in the order `x1, x2, x_d, ẋ_d, ẍ_d`,
/// else the first joint at or past the barrier, `x1` before `x_d`), and the
/// diagnostics of the last good step are left as they were.
#[test]
fn fused_input_checks_give_the_first_error_and_write_nothing() {
    let names = ["x1", "x2", "xd", "xd_dot", "xd_ddot"];
    for n in 1..=9usize {
        let ka: Vec<f64> = (0..n).map(|i| 0.8 + 0.3 * i as f64).collect();
        let p = IblfParams {
            k1: vec![5.0; n],
            k2: vec![3.0; n],
            ka: ka.clone(),
        };
        let mut c = IblfController::dcrbf(p, &[-1.0, 1.0], 1.0, 2.0, 0.1).unwrap();
        let good: [Vec<f64>; 5] = std::array::from_fn(|s| {
            (0..n)
                .map(|i| match s {
                    0 => 0.3 * ka[i] * (i as f64 + 0.5).sin(),
                    2 => 0.2 * ka[i] * (i as f64 + 1.5).cos(),
                    _ => 0.4 * (s as f64 + i as f64).sin(),
                })
                .collect()
        });
        let mut tau = vec![0.0; n];
        let step = |c: &mut IblfController<Dcrbf>, v: &[Vec<f64>; 5], tau: &mut [f64]| {
            let r = Reference {
                xd: &v[2],
                xd_dot: &v[3],
                xd_ddot: &v[4],
            };
            c.compute(&v[0], &v[1], &r, tau)
        };
        step(&mut c, &good, &mut tau).unwrap();
        let before = c.diagnostics().clone();
        for joint in 0..n {
            for sig in 0..5 {
                let mut bad_values = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
                if sig == 0 || sig == 2 {
                    let k = ka[joint];
                    bad_values.extend([k, -k, k.next_up(), -3.0 * k]);
                }
                for &bad in &bad_values {
                    let mut v = good.clone();
                    v[sig][joint] = bad;
                    let want = if !bad.is_finite() {
                        StepError::NonFinite {
                            what: names[sig],
                            joint,
                        }
                    } else if sig == 0 {
                        StepError::BarrierReached {
                            joint,
                            x1: bad,
                            ka: ka[joint],
                        }
                    } else {
                        StepError::ReferenceOutsideBarrier {
                            joint,
                            xd: bad,
                            ka: ka[joint],
                        }
                    };
                    assert_eq!(
                        step(&mut c, &v, &mut tau),
                        Err(want),
                        "n {n}, joint {joint}, {} = {bad}",
                        names[sig]
                    );
                    assert_eq!(c.diagnostics(), &before, "n {n}: diagnostics written");
                }
            }
        }
        // two bad entries: the first in the rules' order wins
        if n > 1 {
            let mut v = good.clone();
            v[2][0] = 2.0 * ka[0];
            v[1][n - 1] = f64::NAN;
            assert_eq!(
                step(&mut c, &v, &mut tau),
                Err(StepError::NonFinite {
                    what: "x2",
                    joint: n - 1
                })
            );
            v[1][n - 1] = 0.0;
            v[0][n - 1] = ka[n - 1];
            assert_eq!(
                step(&mut c, &v, &mut tau),
                Err(StepError::ReferenceOutsideBarrier {
                    joint: 0,
                    xd: 2.0 * ka[0],
                    ka: ka[0]
                })
            );
        }
    }
}

/// τ = τ1 + τ2 with τ1 = −ŴᵀS(Z), Z built independently here, for both layouts and an input scale.
#[test]
fn tau_is_tau1_plus_tau2_for_both_layouts() {
    let (x1, x2) = ([0.3, 1.2], [0.5, -0.7]);
    let p = params();
    for layout in [InputLayout::State, InputLayout::Error] {
        let scale = [0.5, 2.0, 1.0, 0.1, 1.0, 1.0, 0.25, 0.01];
        let mut c = IblfController::new(
            p.clone(),
            Some(tiny(0.1, LearningGain::Scalar(1.0))),
            Tau2Form::Smooth,
            layout,
        )
        .unwrap()
        .with_input_scale(&scale)
        .unwrap();
        let mut tau = [0.0; 2];
        c.compute(&x1, &x2, &reference(), &mut tau).unwrap();
        let mut zin = [0.0; 8];
        let mut tau2 = [0.0; 2];
        for i in 0..2 {
            let vc = virtual_control(x1[i], x2[i], XD[i], XDD[i], XDDD[i], p.k1[i], p.ka[i]);
            let (e, z) = (x1[i] - XD[i], x2[i] - vc.alpha);
            let (a, b) = match layout {
                InputLayout::State => (x1[i], x2[i]),
                InputLayout::Error => (e, z),
            };
            let xi = [a, b, vc.alpha, vc.alpha_dot];
            for k in 0..4 {
                zin[4 * i + k] = scale[4 * i + k] * xi[k];
            }
            tau2[i] = -barrier_gain(x1[i], p.ka[i]) * e - p.k2[i] * z;
        }
        let net = TinyNet { n: 2 };
        let mut s = [0.0; 4];
        net.regressor(&zin, &mut s);
        let w = c.network_part().unwrap().weights.clone();
        for i in 0..2 {
            let tau1: f64 = -w.column(i).iter().zip(&s).map(|(a, b)| a * b).sum::<f64>();
            assert!((tau[i] - tau1 - tau2[i]).abs() < 1e-12 * (1.0 + tau[i].abs()));
            assert!((c.diagnostics().tau1[i] - tau1).abs() < 1e-14);
            assert!((c.diagnostics().weight_norms[i] - w.column_norm(i)).abs() < 1e-15);
        }
        assert_eq!(c.diagnostics().nn_input, zin.to_vec());
        assert_eq!(c.regressor(), &s[..]);
    }
}

#[test]
fn network_off_is_tau2_only() {
    let mut c =
        IblfController::<NoNetwork>::new(params(), None, Tau2Form::paper(), InputLayout::State)
            .unwrap();
    assert_eq!(c.name(), "iblf-no-nn");
    assert_eq!(c.adaptive_len(), 0);
    let mut tau = [0.0; 2];
    c.compute(&[0.3, 1.2], &[0.5, -0.7], &reference(), &mut tau)
        .unwrap();
    let d = c.diagnostics();
    assert_eq!(d.tau1, vec![0.0, 0.0]);
    assert_eq!(&d.tau2[..], &tau[..]);
    assert!(d.nn_input.is_empty() && d.weight_norms == vec![0.0, 0.0]);
    c.adapt(0.001);
    c.adaptive_derivative(&[], &mut []);
}

/// At z = 0 exactly the paper's form uses (zᵀ)† = 0, never NaN.
#[test]
fn moore_penrose_at_zero_z() {
    let mut out = [1.0; 2];
    neurobarrier_control::tau2::tau2(
        Tau2Form::paper(),
        &[2.0, 3.0],
        &[0.1, -0.2],
        &[0.0, 0.0],
        &[65.0, 15.0],
        &mut out,
    );
    assert_eq!(out, [0.0, 0.0]);
    neurobarrier_control::tau2::tau2(
        Tau2Form::paper(),
        &[2.0, 3.0],
        &[0.1, -0.2],
        &[1e-12, 0.0],
        &[65.0, 15.0],
        &mut out,
    );
    assert_eq!(out, [-65.0 * 1e-12, 0.0]);
}

/// Adaptive law (50): the derivative, explicit Euler, and the exact ZOH solution
/// (compared with a fine RK4 integration of the held linear ODE).
#[test]
fn adaptive_law_and_discrete_schemes() {
    let qd: Vec<f64> = vec![3.0, 10.0, 0.5, 7.0];
    for q in [
        LearningGain::Scalar(10.0),
        LearningGain::Diagonal(qd.clone()),
    ] {
        let mk = |s| {
            IblfController::new(
                params(),
                Some(tiny(0.3, q.clone())),
                Tau2Form::Smooth,
                InputLayout::State,
            )
            .unwrap()
            .with_adapt_scheme(s)
        };
        let mut zoh = mk(AdaptScheme::ExactZoh);
        let mut eul = mk(AdaptScheme::ExplicitEuler);
        let mut tau = [0.0; 2];
        zoh.compute(&[0.3, 1.2], &[0.5, -0.7], &reference(), &mut tau)
            .unwrap();
        eul.compute(&[0.3, 1.2], &[0.5, -0.7], &reference(), &mut tau)
            .unwrap();
        let s = zoh.regressor().to_vec();
        let z = zoh.diagnostics().z.clone();
        let w0 = zoh.adaptive_state().to_vec();
        // derivative against the formula
        let mut dw = vec![0.0; 8];
        zoh.adaptive_derivative(&w0, &mut dw);
        for g in 0..2 {
            for i in 0..4 {
                let expect = q.at(i) * (s[i] * z[g] - 0.3 * w0[g * 4 + i]);
                assert!((dw[g * 4 + i] - expect).abs() < 1e-14 * (1.0 + expect.abs()));
            }
        }
        let dt = 0.05;
        // explicit Euler = w + dt·derivative
        eul.adapt(dt);
        for k in 0..8 {
            assert!((eul.adaptive_state()[k] - (w0[k] + dt * dw[k])).abs() < 1e-14);
        }
        // exact ZOH vs RK4 with 2000 substeps of the held ODE
        zoh.adapt(dt);
        let mut w = w0.clone();
        let steps = 2000;
        let h = dt / steps as f64;
        let f = |w: &[f64]| {
            let mut out = vec![0.0; 8];
            zoh.adaptive_derivative(w, &mut out);
            out
        };
        for _ in 0..steps {
            let k1 = f(&w);
            let w2: Vec<f64> = w.iter().zip(&k1).map(|(a, b)| a + 0.5 * h * b).collect();
            let k2 = f(&w2);
            let w3: Vec<f64> = w.iter().zip(&k2).map(|(a, b)| a + 0.5 * h * b).collect();
            let k3 = f(&w3);
            let w4: Vec<f64> = w.iter().zip(&k3).map(|(a, b)| a + h * b).collect();
            let k4 = f(&w4);
            for k in 0..8 {
                w[k] += h / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]);
            }
        }
        for k in 0..8 {
            assert!(
                (zoh.adaptive_state()[k] - w[k]).abs() < 1e-12,
                "ZOH {} vs RK4 {}",
                zoh.adaptive_state()[k],
                w[k]
            );
        }
        // cached factors: a second step with the same dt, then a different dt
        zoh.adapt(dt);
        zoh.adapt(0.0);
        zoh.adapt(dt * 0.5);
        assert!(zoh.adaptive_state().iter().all(|v| v.is_finite()));
    }
}

/// The controller is generic over nn's real networks (DCRBF, levels {−1, 1}, d = 4).
#[test]
fn works_with_nn_dcrbf() {
    let spec = GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt());
    let net = Dcrbf::new(2, &spec, false).unwrap();
    let rows = net.num_nodes();
    assert_eq!(rows, 32);
    let part = NetworkPart {
        network: net,
        weights: Weights::zeros(rows, 2),
        law: SigmaModification {
            q: vec![LearningGain::Scalar(10.0); 2],
            theta: vec![0.1; 2],
        },
    };
    let mut c =
        IblfController::new(params(), Some(part), Tau2Form::paper(), InputLayout::State).unwrap();
    assert_eq!(c.name(), "iblf");
    assert_eq!(c.adaptive_len(), 64);
    let mut tau = [0.0; 2];
    c.compute(&[0.0, 2.0], &[0.0, 0.0], &reference(), &mut tau)
        .unwrap();
    c.adapt(1e-3);
    assert!(c.adaptive_state().iter().any(|w| *w != 0.0));
    assert!(c.diagnostics().weight_norms.iter().all(|n| *n == 0.0)); // norms at compute time
}

/// … and over the conventional RBF (256 nodes at n = 2, eq. 65 ordering).
#[test]
fn works_with_nn_conventional_rbf() {
    let spec = GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt());
    let net = ConventionalRbf::new(2, &spec).unwrap();
    let rows = net.num_nodes();
    assert_eq!(rows, 256);
    let part = NetworkPart {
        network: net,
        weights: Weights::filled(rows, 2, 0.01),
        law: SigmaModification {
            q: vec![LearningGain::Scalar(10.0); 2],
            theta: vec![0.1; 2],
        },
    };
    let mut c =
        IblfController::new(params(), Some(part), Tau2Form::paper(), InputLayout::Error).unwrap();
    let mut tau = [0.0; 2];
    c.compute(&[0.0, 2.0], &[0.0, 0.0], &reference(), &mut tau)
        .unwrap();
    let s = c.regressor().to_vec();
    let d = c.diagnostics();
    for g in 0..2 {
        let expect: f64 = -0.01 * s.iter().sum::<f64>();
        assert!((d.tau1[g] - expect).abs() < 1e-12 * expect.abs().max(1e-300));
        assert!((d.weight_norms[g] - 0.01 * 16.0).abs() < 1e-15);
    }
}

#[test]
fn log_blf_exact_form() {
    let p = LogBlfParams {
        k1: vec![35.0, 6.0],
        k2: vec![65.0, 15.0],
        kb: vec![0.1, 0.1],
    };
    let mut c = LogBlfController::<NoNetwork>::new(p.clone(), None, InputLayout::State).unwrap();
    assert_eq!(c.name(), "log-blf-no-nn");
    let (x1, x2) = ([0.45, 1.46], [0.5, -0.7]);
    let mut tau = [0.0; 2];
    c.compute(&x1, &x2, &reference(), &mut tau).unwrap();
    let mut v = 0.0;
    for i in 0..2 {
        let e = x1[i] - XD[i];
        let al = XDD[i] - p.k1[i] * e;
        let z = x2[i] - al;
        let kb2 = p.kb[i] * p.kb[i];
        let expect = -e / (kb2 - e * e) - p.k2[i] * z;
        assert!((tau[i] - expect).abs() < 1e-12 * expect.abs().max(1.0));
        let ad = XDDD[i] - p.k1[i] * (x2[i] - XDD[i]);
        assert!((c.diagnostics().alpha_dot[i] - ad).abs() < 1e-12);
        v += 0.5 * (kb2 / (kb2 - e * e)).ln();
    }
    assert!((c.diagnostics().v1 - v).abs() < 1e-14);
    // barrier on e: |x1 − x_d| ≥ k_b
    let err = c
        .compute(&[0.6, 1.5], &x2, &reference(), &mut tau)
        .unwrap_err();
    assert!(
        matches!(err, StepError::BarrierReached { joint: 0, .. }),
        "{err:?}"
    );
    let bad = LogBlfParams {
        kb: vec![0.1, 0.0],
        ..p
    };
    assert!(matches!(
        LogBlfController::<NoNetwork>::new(bad, None, InputLayout::State).unwrap_err(),
        ConfigError::NotPositive {
            what: "k_b",
            joint: 1,
            ..
        }
    ));
}

#[test]
fn backstepping_exact_form_and_no_barrier() {
    let p = BacksteppingParams {
        k1: vec![35.0, 6.0],
        k2: vec![65.0, 15.0],
    };
    let mut c = BacksteppingController::new(
        p.clone(),
        Some(tiny(0.1, LearningGain::Scalar(1.0))),
        InputLayout::State,
    )
    .unwrap();
    assert_eq!(c.name(), "backstepping");
    // far past any k_a: allowed
    let (x1, x2) = ([3.0, -4.0], [0.5, -0.7]);
    let mut tau = [0.0; 2];
    c.compute(&x1, &x2, &reference(), &mut tau).unwrap();
    let d = c.diagnostics();
    for i in 0..2 {
        let e = x1[i] - XD[i];
        let z = x2[i] - (XDD[i] - p.k1[i] * e);
        assert!((d.tau2[i] - (-e - p.k2[i] * z)).abs() < 1e-12);
        assert!((tau[i] - d.tau1[i] - d.tau2[i]).abs() < 1e-12);
    }
    assert!((d.v1 - 0.5 * ((x1[0] - XD[0]).powi(2) + (x1[1] - XD[1]).powi(2))).abs() < 1e-14);
}

proptest! {
    #![proptest_config(common::proptest_config(64))]

    /// zᵀτ2 is the same for the paper's (15) and the smooth form (erratum 5),
    /// and equals −Σ g e z − zᵀk2 z.
    #[test]
    fn z_tau2_same_for_both_forms(
        g in proptest::collection::vec(1.0f64..50.0, 7),
        e in proptest::collection::vec(-1.0f64..1.0, 7),
        z in proptest::collection::vec(-3.0f64..3.0, 7),
        k2 in proptest::collection::vec(1.01f64..100.0, 7),
    ) {
        let (mut a, mut b) = ([0.0; 7], [0.0; 7]);
        neurobarrier_control::tau2::tau2(Tau2Form::paper(), &g, &e, &z, &k2, &mut a);
        neurobarrier_control::tau2::tau2(Tau2Form::Smooth, &g, &e, &z, &k2, &mut b);
        let za: f64 = z.iter().zip(&a).map(|(x, y)| x * y).sum();
        let zb: f64 = z.iter().zip(&b).map(|(x, y)| x * y).sum();
        let expect: f64 = (0..7).map(|i| -g[i] * e[i] * z[i] - k2[i] * z[i] * z[i]).sum();
        let scale = (0..7).map(|i| (g[i] * e[i] * z[i]).abs() + k2[i] * z[i] * z[i]).sum::<f64>();
        prop_assert!((za - expect).abs() <= 1e-12 * scale);
        prop_assert!((zb - expect).abs() <= 1e-12 * scale);
    }
}

/// For n = 1…10 (the step lays the joints out four to a vector, eight to a
/// block: one or two joints sharing a series vector, partial and full
/// vectors, two blocks), with errors on both sides of the `ln(1 + x)`
/// series radius and `e = 0`, the controller's `e`, `z`, `α`, `α̇` and `V1`
/// are those of the per-joint functions `virtual_control` and
/// `JointTerms::new`, bit for bit.
#[test]
fn first_step_is_the_per_joint_terms_bit_for_bit() {
    use neurobarrier_control::iblf::JointTerms;
    // e = 0, small errors (series) and large ones (ln_1p branch: |e|/(k ∓ x_d) ≥ 0.25)
    let errors = [0.0, 1e-6, -0.01, 0.05, -0.4, 0.6, -0.2, 0.3, -1e-12, 0.02];
    for n in 1..=10 {
        let p = IblfParams {
            k1: (0..n).map(|i| 5.0 + i as f64).collect(),
            k2: vec![3.0; n],
            ka: (0..n).map(|i| 1.0 + 0.1 * i as f64).collect(),
        };
        let xd: Vec<f64> = (0..n).map(|i| 0.3 * (i as f64).sin()).collect();
        let x1: Vec<f64> = (0..n).map(|i| xd[i] + errors[(i + n) % 10]).collect();
        let x2: Vec<f64> = (0..n).map(|i| 0.2 * (i as f64).cos()).collect();
        let xdd: Vec<f64> = (0..n).map(|i| 0.4 - 0.1 * i as f64).collect();
        let xddd: Vec<f64> = (0..n).map(|i| -0.3 * xd[i]).collect();
        let r = Reference {
            xd: &xd,
            xd_dot: &xdd,
            xd_ddot: &xddd,
        };
        let mut c =
            IblfController::<NoNetwork>::new(p.clone(), None, Tau2Form::Smooth, InputLayout::State)
                .unwrap();
        let mut tau = vec![0.0; n];
        c.compute(&x1, &x2, &r, &mut tau).unwrap();
        let d = c.diagnostics();
        let mut v1 = 0.0;
        for i in 0..n {
            let vc = virtual_control(x1[i], x2[i], xd[i], xdd[i], xddd[i], p.k1[i], p.ka[i]);
            let want = [x1[i] - xd[i], x2[i] - vc.alpha, vc.alpha, vc.alpha_dot];
            let got = [d.e[i], d.z[i], d.alpha[i], d.alpha_dot[i]];
            assert_eq!(
                got.map(f64::to_bits),
                want.map(f64::to_bits),
                "n = {n}, joint {i}"
            );
            v1 += JointTerms::new(x1[i] - xd[i], xd[i], p.ka[i]).v1;
        }
        assert_eq!(d.v1.to_bits(), v1.to_bits(), "V1, n = {n}");
    }
}

/// Finite inputs whose first step overflows — `|x2| = 1e308` makes `α̇`
/// infinite — are refused with a typed error naming the signal, before the
/// network input `Z` (which nn's regressor asserts finite) is formed, and
/// leave nothing held: a later `adapt` leaves the weights (zero at the
/// start) where they were, where a held `S(Z)` with the overflowed `z`
/// would make them non-finite.
#[test]
fn a_first_step_that_overflows_is_refused_before_the_network() {
    let p = IblfParams {
        k1: vec![35.0, 6.0],
        k2: vec![65.0, 15.0],
        ka: vec![1.1, 2.1],
    };
    let mut c = IblfController::dcrbf(p, &[-1.0, 1.0], 2f64.sqrt(), 50.0, 0.01).unwrap();
    let zero = [0.0; 2];
    let r = Reference {
        xd: &zero,
        xd_dot: &zero,
        xd_ddot: &zero,
    };
    let mut tau = [0.0; 2];
    // a good step first, so that S(Z) and z are held
    c.compute(&[0.3, 0.2], &[0.1, -0.1], &r, &mut tau).unwrap();
    let w0 = c.adaptive_state().to_vec();
    match c.compute(&[0.3, 0.2], &[1e308, 1e308], &r, &mut tau) {
        Err(StepError::NonFinite { what, .. }) => {
            assert!(["e", "z", "alpha", "alpha_dot"].contains(&what), "{what}")
        }
        other => panic!("expected NonFinite on a first-step signal, got {other:?}"),
    }
    c.adapt(1e-3);
    assert_eq!(
        c.adaptive_state(),
        &w0[..],
        "adapt moved the weights after a refused step"
    );
}

/// Values in messages are in exponent form at large magnitudes: `1e300`,
/// not the 301 digits `Display` would print (issue 29).
#[test]
fn huge_values_print_in_exponent_form() {
    let p = IblfParams {
        k1: vec![-1e300, 6.0],
        k2: vec![65.0, 15.0],
        ka: vec![1.1, 2.1],
    };
    let Err(e) = IblfController::dcrbf(p, &[-1.0, 1.0], 2f64.sqrt(), 50.0, 0.01) else {
        panic!("k1 < 0 was accepted");
    };
    let msg = e.to_string();
    assert!(
        msg.contains("-1e300") && !msg.contains("0000000000"),
        "{msg}"
    );
}
