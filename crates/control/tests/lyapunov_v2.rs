//! `V̇2` (14)/(16) of the closed loop against the finite-difference derivative of
//! `V2 = V1 + ½ zᵀM(x1)z` (13), on a closed-form 2-DOF arm built here
//! (plant `ẋ2 = M⁻¹(τ − C x2 − G − Jᵀf)`), with `τ` from the controller.
//!
//! Finding: (14) as printed, `V̇2 = V̇1 + zᵀMż`, drops `½ zᵀṀz` (M depends on
//! x1). The exact derivative is `V̇1 + zᵀ[τ − Jᵀf − C x2 − G − Mα̇] + ½ zᵀṀz`
//! `= V̇1 + zᵀ[τ − Jᵀf − Cα − G − Mα̇]` (skew-symmetry of Ṁ − 2C). The tests
//! check the exact form and that the printed one is off by exactly ½ zᵀṀz.
//!
//! 64 proptest cases per property.

#![allow(clippy::needless_range_loop)]

mod common;

use common::{Arm2, SineRef, TinyNet, mat_vec};
use neurobarrier_control::iblf::v1;
use neurobarrier_control::virtual_control::alpha;
use neurobarrier_control::{
    Controller, IblfController, IblfParams, InputLayout, NetworkPart, NoNetwork, Reference,
    Tau2Form,
};
use nn::{LearningGain, SigmaModification, Weights};
use proptest::prelude::*;

const KA: [f64; 2] = [1.1, 2.1];
const K1: [f64; 2] = [35.0, 6.0];
const K2: [f64; 2] = [65.0, 15.0];

fn params() -> IblfParams {
    IblfParams {
        k1: K1.to_vec(),
        k2: K2.to_vec(),
        ka: KA.to_vec(),
    }
}

fn reference(ph: f64) -> SineRef {
    // |x_d| ≤ 0.9 k_a: x_d = 0.5 + 0.5 sin, 1.0 + 0.8 cos-like
    SineRef {
        c: vec![0.3, 0.9],
        a: vec![0.6, 0.9],
        w: vec![0.5, 0.7],
        ph: vec![ph, 1.3 * ph + 0.4],
    }
}

fn disturbance(t: f64) -> [f64; 2] {
    [2.0 * t.cos() + 0.5, t.sin() + 1.0]
}

/// `V2(x1, x2, t)` (13).
fn v2(arm: &Arm2, r: &SineRef, x1: [f64; 2], x2: [f64; 2], t: f64) -> f64 {
    let (xd, xdd, _) = r.at(t);
    let mut z = [0.0; 2];
    let mut v = 0.0;
    for i in 0..2 {
        v += v1(x1[i] - xd[i], xd[i], KA[i]);
        z[i] = x2[i] - alpha(x1[i], xd[i], xdd[i], K1[i], KA[i]);
    }
    let mz = mat_vec(arm.mass(x1), z);
    v + 0.5 * (z[0] * mz[0] + z[1] * mz[1])
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

#[derive(Debug, Clone)]
struct Case {
    x1: [f64; 2],
    x2: [f64; 2],
    t: f64,
}

fn case() -> impl Strategy<Value = Case> {
    (
        -0.9f64..0.9,
        -0.9f64..0.9,
        -3.0f64..3.0,
        -3.0f64..3.0,
        0.0f64..30.0,
    )
        .prop_map(|(a, b, v0, v1, t)| Case {
            x1: [a * KA[0], b * KA[1]],
            x2: [v0, v1],
            t,
        })
}

/// Directional five-point derivative of V2 along (ẋ1, ẋ2, 1).
fn fd_v2(arm: &Arm2, r: &SineRef, c: &Case, acc: [f64; 2], h: f64) -> f64 {
    let f = |s: f64| {
        let x1 = [c.x1[0] + s * c.x2[0], c.x1[1] + s * c.x2[1]];
        let x2 = [c.x2[0] + s * acc[0], c.x2[1] + s * acc[1]];
        v2(arm, r, x1, x2, c.t + s)
    };
    (-f(2.0 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2.0 * h)) / (12.0 * h)
}

fn tiny_network(seed: f64) -> NetworkPart<TinyNet> {
    let n = 2;
    let data = (0..2 * n * n)
        .map(|i| ((i as f64 + 1.0) * (1.7 + seed)).sin() * 3.0)
        .collect();
    NetworkPart {
        network: TinyNet { n },
        weights: Weights::from_col_major(2 * n, n, data).unwrap(),
        law: SigmaModification {
            q: vec![LearningGain::Scalar(10.0); n],
            theta: vec![0.1; n],
        },
    }
}

/// Runs one step; returns (τ, diagnostics-derived quantities).
fn step<C: Controller>(ctl: &mut C, c: &Case, r: &SineRef) -> [f64; 2] {
    let (xd, xdd, xddd) = r.at(c.t);
    let mut tau = [0.0; 2];
    ctl.compute(
        &c.x1,
        &c.x2,
        &Reference {
            xd: &xd,
            xd_dot: &xdd,
            xd_ddot: &xddd,
        },
        &mut tau,
    )
    .expect("inside the barrier");
    tau
}

proptest! {
    #![proptest_config(common::proptest_config(64))]

    /// With τ = τ1 + τ2 (network with fixed weights, both τ2 forms): V̇2 of (16)
    /// plus ½zᵀṀz equals the FD derivative; the printed (14) misses exactly ½zᵀṀz.
    #[test]
    fn v2_dot_16_matches_fd(c in case(), ph in 0.0f64..6.0, smooth in any::<bool>()) {
        let arm = Arm2::paper();
        let r = reference(ph);
        let form = if smooth { Tau2Form::Smooth } else { Tau2Form::paper() };
        let mut ctl = IblfController::new(params(), Some(tiny_network(ph)), form, InputLayout::State).unwrap();
        let tau = step(&mut ctl, &c, &r);
        let d = ctl.diagnostics().clone();
        let f = disturbance(c.t);
        let acc = arm.accel(c.x1, c.x2, tau, f);
        let num = fd_v2(&arm, &r, &c, acc, 1e-4);

        let z = [d.z[0], d.z[1]];
        let e = [d.e[0], d.e[1]];
        let g = [KA[0].powi(2) / (KA[0].powi(2) - c.x1[0].powi(2)), KA[1].powi(2) / (KA[1].powi(2) - c.x1[1].powi(2))];
        let cm = arm.coriolis(c.x1, c.x2);
        let gr = arm.gravity(c.x1);
        let j = arm.jacobian(c.x1);
        let jtf = [j[0][0] * f[0] + j[1][0] * f[1], j[0][1] * f[0] + j[1][1] * f[1]];
        let cx2 = mat_vec(cm, c.x2);
        let mad = mat_vec(arm.mass(c.x1), [d.alpha_dot[0], d.alpha_dot[1]]);
        let half_zmdz = 0.5 * dot(z, mat_vec(arm.mass_dot(c.x1, c.x2), z));
        let model = |a: usize| -jtf[a] - cx2[a] - gr[a] - mad[a];
        // (16): −Σ g k1 e² − zᵀk2 z + zᵀ[τ1 − Jᵀf − C x2 − G − Mα̇]
        let eq16 = -(0..2).map(|i| g[i] * K1[i] * e[i] * e[i]).sum::<f64>()
            - (0..2).map(|i| K2[i] * z[i] * z[i]).sum::<f64>()
            + (0..2).map(|i| z[i] * (d.tau1[i] + model(i))).sum::<f64>();
        // (14) with the τ actually applied
        let eq14 = -(0..2).map(|i| g[i] * K1[i] * e[i] * e[i]).sum::<f64>()
            + (0..2).map(|i| g[i] * e[i] * z[i]).sum::<f64>()
            + (0..2).map(|i| z[i] * (tau[i] + model(i))).sum::<f64>();
        let scale = 1.0 + eq16.abs() + num.abs();
        prop_assert!((eq16 - eq14).abs() <= 1e-9 * scale, "(16) {eq16} vs (14) {eq14}");
        prop_assert!((eq16 + half_zmdz - num).abs() <= 1e-6 * scale, "(16)+½zᵀṀz {} vs FD {num}", eq16 + half_zmdz);
        if half_zmdz.abs() > 1e-3 * scale {
            prop_assert!((eq16 - num).abs() > 1e-4 * scale, "printed (14) unexpectedly exact");
        }
    }

    /// Exact model term substituted: τ1 = Jᵀf + Cα + G + Mα̇ (the corrected target of
    /// (47)) with τ2 from the controller gives V̇2 = −Σ g k1 e² − zᵀk2 z.
    #[test]
    fn v2_dot_with_exact_model_term(c in case(), ph in 0.0f64..6.0, smooth in any::<bool>()) {
        let arm = Arm2::paper();
        let r = reference(ph);
        let form = if smooth { Tau2Form::Smooth } else { Tau2Form::paper() };
        let mut ctl = IblfController::<NoNetwork>::new(params(), None, form, InputLayout::State).unwrap();
        let tau2 = step(&mut ctl, &c, &r);
        let d = ctl.diagnostics().clone();
        prop_assert_eq!(&d.tau2[..], &tau2[..]);
        let f = disturbance(c.t);
        let al = [d.alpha[0], d.alpha[1]];
        let cal = mat_vec(arm.coriolis(c.x1, c.x2), al);
        let gr = arm.gravity(c.x1);
        let j = arm.jacobian(c.x1);
        let mad = mat_vec(arm.mass(c.x1), [d.alpha_dot[0], d.alpha_dot[1]]);
        let tau1 = [
            j[0][0] * f[0] + j[1][0] * f[1] + cal[0] + gr[0] + mad[0],
            j[0][1] * f[0] + j[1][1] * f[1] + cal[1] + gr[1] + mad[1],
        ];
        let tau = [tau1[0] + tau2[0], tau1[1] + tau2[1]];
        let acc = arm.accel(c.x1, c.x2, tau, f);
        let num = fd_v2(&arm, &r, &c, acc, 1e-4);
        let g = |i: usize| KA[i].powi(2) / (KA[i].powi(2) - c.x1[i].powi(2));
        let expect = -(0..2).map(|i| g(i) * K1[i] * d.e[i] * d.e[i] + K2[i] * d.z[i] * d.z[i]).sum::<f64>();
        prop_assert!(expect <= 0.0);
        prop_assert!((expect - num).abs() <= 1e-6 * (1.0 + expect.abs()), "−Σgk1e² − zᵀk2z = {expect} vs FD {num}");
    }
}
