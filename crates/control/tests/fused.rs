//! The fused network pass of issue 15: `compute` reads `Ŵ` once for
//! `τ1 = −ŴᵀS′`, the norms `‖Ŵ_γ‖` and (once `adapt` has fixed `dt`) the ZOH
//! update of (50), which `adapt` at the same `dt` only swaps in.
//!
//! Checked against the formulas written out here from the held `S` and `z`
//! and the weights *before* `adapt`: the exact ZOH solution
//! `Ŵ⁺ = e^{−qθdt} Ŵ + (1 − e^{−qθdt})/θ · S z` (bit for bit: the same
//! expression), `τ1` as a plain sequential sum (to rounding), and the
//! interleavings that must not use a stale prepared update (weights changed
//! through `adaptive_state_mut`, another `dt`, a refused step in between).

#![allow(clippy::needless_range_loop)]

use neurobarrier_control::Law as _;
use neurobarrier_control::{
    Controller, IblfController, IblfParams, InputLayout, NetworkPart, Reference, StepError,
    Tau2Form,
};
use nn::{Dcrbf, GridSpec, LearningGain, RbfNetwork, SigmaModification, Weights};

const THETA: f64 = 0.2;

/// An iBLF controller with a DCRBF of `levels` per input (d = 4) for `n` joints.
fn controller(
    n: usize,
    levels: &[f64],
    q: impl Fn(usize) -> LearningGain,
) -> IblfController<Dcrbf> {
    let spec = GridSpec::uniform(4, levels, 1.3);
    let net = Dcrbf::new(n, &spec, false).unwrap();
    let rows = net.num_nodes();
    let w = (0..rows * n)
        .map(|i| 0.05 * (i as f64 * 0.61).sin())
        .collect();
    let part = NetworkPart {
        network: net,
        weights: Weights::from_col_major(rows, n, w).unwrap(),
        law: SigmaModification {
            q: (0..n).map(q).collect(),
            theta: vec![THETA; n],
        },
    };
    let params = IblfParams {
        k1: vec![5.0; n],
        k2: vec![8.0; n],
        ka: vec![1.5; n],
    };
    IblfController::new(params, Some(part), Tau2Form::Smooth, InputLayout::State).unwrap()
}

/// Step `k`'s state and reference (inside `|x| < 1.5`).
fn state(n: usize, k: usize) -> [Vec<f64>; 5] {
    let t = 0.37 * k as f64;
    let xd: Vec<f64> = (0..n).map(|i| 0.6 * (t + i as f64).sin()).collect();
    let x1 = (0..n)
        .map(|i| xd[i] + 0.05 * (1.7 * t + i as f64).cos())
        .collect();
    let x2 = (0..n).map(|i| 0.4 * (0.9 * t - i as f64).sin()).collect();
    let xdd = (0..n).map(|i| 0.6 * (t + i as f64).cos()).collect();
    let xddd = (0..n).map(|i| -0.6 * (t + i as f64).sin()).collect();
    [x1, x2, xd, xdd, xddd]
}

fn compute(c: &mut IblfController<Dcrbf>, k: usize) -> Result<Vec<f64>, StepError> {
    let n = c.dof();
    let [x1, x2, xd, xdd, xddd] = state(n, k);
    let r = Reference {
        xd: &xd,
        xd_dot: &xdd,
        xd_ddot: &xddd,
    };
    let mut tau = vec![0.0; n];
    c.compute(&x1, &x2, &r, &mut tau).map(|()| tau)
}

/// The exact ZOH update of (50) from the weights `w` before `adapt`.
fn zoh(c: &IblfController<Dcrbf>, w: &[f64], dt: f64) -> Vec<f64> {
    let s = c.regressor();
    let z = &c.diagnostics().z;
    let law = &c.network_part().unwrap().law;
    let rows = s.len();
    let mut out = w.to_vec();
    for g in 0..z.len() {
        for i in 0..rows {
            let x = law.q[g].at(i) * law.theta[g] * dt;
            let (d, k) = ((-x).exp(), -(-x).exp_m1() / law.theta[g]);
            // e^{−x}·w + ((1 − e^{−x})/θ·z)·s, the first product fused with the sum
            out[g * rows + i] = d.mul_add(w[g * rows + i], k * z[g] * s[i]);
        }
    }
    out
}

/// `τ1` and the norms of the last compute against sequential sums over `w`.
fn check_tau1_and_norms(c: &IblfController<Dcrbf>, w: &[f64]) {
    let s = c.regressor();
    let rows = s.len();
    let d = c.diagnostics();
    for g in 0..c.dof() {
        let col = &w[g * rows..(g + 1) * rows];
        let dot: f64 = col.iter().zip(s).map(|(a, b)| a * b).sum();
        let mag: f64 = col.iter().zip(s).map(|(a, b)| (a * b).abs()).sum();
        assert!(
            (d.tau1[g] + dot).abs() <= 4.0 * rows as f64 * f64::EPSILON * mag,
            "τ1[{g}] = {} vs {}",
            d.tau1[g],
            -dot
        );
        let nrm = col.iter().map(|a| a * a).sum::<f64>().sqrt();
        assert!((d.weight_norms[g] - nrm).abs() <= 4.0 * rows as f64 * f64::EPSILON * nrm);
    }
}

#[test]
fn fused_pass_equals_the_separate_formulas_over_many_steps() {
    // n = 7 with 16 nodes per joint (rows a multiple of 4) and n = 2 with
    // 81 nodes per joint (162 rows: the 4-wide pass has a tail); scalar and
    // diagonal Q.
    let diag =
        |rows: usize| LearningGain::Diagonal((0..rows).map(|i| 1.0 + (i % 7) as f64).collect());
    let cases: Vec<IblfController<Dcrbf>> = vec![
        controller(7, &[-1.0, 1.0], |_| LearningGain::Scalar(10.0)),
        controller(2, &[-1.0, 0.0, 1.0], |g| {
            LearningGain::Scalar(3.0 + g as f64)
        }),
        controller(2, &[-1.0, 0.0, 1.0], |_| diag(162)),
        controller(7, &[-1.0, 1.0], |_| diag(112)),
    ];
    let dt = 1e-3;
    for mut c in cases {
        for k in 0..30 {
            compute(&mut c, k).unwrap();
            let w = c.adaptive_state().to_vec();
            check_tau1_and_norms(&c, &w);
            let expect = zoh(&c, &w, dt);
            c.adapt(dt);
            assert_eq!(c.adaptive_state(), &expect[..], "step {k}: ZOH update");
        }
    }
}

#[test]
fn prepared_update_is_never_stale() {
    let dt = 2e-3;
    let mut c = controller(3, &[-1.0, 1.0], |_| LearningGain::Scalar(10.0));
    compute(&mut c, 0).unwrap();
    c.adapt(dt); // fixes dt: the next computes prepare the update
    // 1. Weights changed between compute and adapt.
    compute(&mut c, 1).unwrap();
    c.adaptive_state_mut().iter_mut().for_each(|w| *w *= -0.5);
    let w = c.adaptive_state().to_vec();
    let expect = zoh(&c, &w, dt);
    c.adapt(dt);
    assert_eq!(c.adaptive_state(), &expect[..], "after adaptive_state_mut");
    // 2. Another dt than the prepared one.
    compute(&mut c, 2).unwrap();
    let w = c.adaptive_state().to_vec();
    let expect = zoh(&c, &w, 0.5 * dt);
    c.adapt(0.5 * dt);
    assert_eq!(c.adaptive_state(), &expect[..], "another dt");
    // 3. Two adapts after one compute: the second integrates again from the
    //    updated weights (the held S, z), not the prepared value twice.
    compute(&mut c, 3).unwrap();
    c.adapt(0.5 * dt);
    let w = c.adaptive_state().to_vec();
    let expect = zoh(&c, &w, 0.5 * dt);
    c.adapt(0.5 * dt);
    assert_eq!(c.adaptive_state(), &expect[..], "second adapt");
    // 4. A refused compute (barrier) between compute and adapt keeps the held
    //    S and z of the last successful step and modifies nothing.
    compute(&mut c, 4).unwrap();
    let w = c.adaptive_state().to_vec();
    let expect = zoh(&c, &w, 0.5 * dt);
    let n = c.dof();
    let r = Reference {
        xd: &vec![0.0; n],
        xd_dot: &vec![0.0; n],
        xd_ddot: &vec![0.0; n],
    };
    let err = c.compute(&vec![1.6; n], &vec![0.0; n], &r, &mut vec![0.0; n]);
    assert!(matches!(err, Err(StepError::BarrierReached { .. })));
    c.adapt(0.5 * dt);
    assert_eq!(c.adaptive_state(), &expect[..], "after a refused step");
}
