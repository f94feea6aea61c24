//! Closed loop on the paper's §4 2-DOF arm (closed-form dynamics built in the
//! test, disturbance through Jᵀ without noise), controller at 1 kHz with
//! zero-order hold, plant by RK4 — for every controller of the crate.
//! Checks the barrier holds for the iBLF law and that tracking converges.

#![allow(clippy::needless_range_loop)]

mod common;

use common::Arm2;
use neurobarrier_control::Law as _;
use neurobarrier_control::{
    BacksteppingController, BacksteppingParams, Controller, IblfController, IblfParams,
    InputLayout, LogBlfController, LogBlfParams, NetworkPart, NoNetwork, Reference, Tau2Form,
};
use nn::{Dcrbf, GridSpec, LearningGain, RbfNetwork, SigmaModification, Weights};

const KA: [f64; 2] = [1.1, 2.1];

fn reference(t: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let (s, c) = ((0.5 * t).sin(), (0.5 * t).cos());
    ([s, 2.0 * c], [0.5 * c, -s], [-0.25 * s, -0.5 * c])
}

fn dcrbf() -> NetworkPart<Dcrbf> {
    let net = Dcrbf::new(2, &GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt()), false).unwrap();
    let rows = net.num_nodes();
    NetworkPart {
        network: net,
        weights: Weights::zeros(rows, 2),
        law: SigmaModification {
            q: vec![LearningGain::Scalar(10.0); 2],
            theta: vec![0.1; 2],
        },
    }
}

/// Runs T seconds; returns (max |x1_i|/k_ai over the run, RMS e over the last half).
fn run<C: Controller>(ctl: &mut C, t_end: f64) -> ([f64; 2], [f64; 2]) {
    let arm = Arm2::paper();
    let dt = 1e-3;
    let (mut q, mut v) = ([0.0, 2.0], [0.0, 0.0]);
    let mut tau = [0.0; 2];
    let mut peak = [0.0f64; 2];
    let mut sq = [0.0; 2];
    let mut cnt = 0.0;
    let steps = (t_end / dt).round() as usize;
    let f = |t: f64| [2.0 * t.cos() + 0.5, t.sin() + 1.0];
    for k in 0..steps {
        let t = k as f64 * dt;
        let (xd, xdd, xddd) = reference(t);
        ctl.compute(
            &q,
            &v,
            &Reference {
                xd: &xd,
                xd_dot: &xdd,
                xd_ddot: &xddd,
            },
            &mut tau,
        )
        .unwrap_or_else(|e| panic!("{} at t = {t}: {e}", ctl.name()));
        ctl.adapt(dt);
        // RK4 of the plant with τ held
        let deriv = |q: [f64; 2], v: [f64; 2], s: f64| (v, arm.accel(q, v, tau, f(t + s)));
        let (k1q, k1v) = deriv(q, v, 0.0);
        let add = |x: [f64; 2], d: [f64; 2], h: f64| [x[0] + h * d[0], x[1] + h * d[1]];
        let (k2q, k2v) = deriv(add(q, k1q, dt / 2.0), add(v, k1v, dt / 2.0), dt / 2.0);
        let (k3q, k3v) = deriv(add(q, k2q, dt / 2.0), add(v, k2v, dt / 2.0), dt / 2.0);
        let (k4q, k4v) = deriv(add(q, k3q, dt), add(v, k3v, dt), dt);
        for i in 0..2 {
            q[i] += dt / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
            v[i] += dt / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
            peak[i] = peak[i].max(q[i].abs() / KA[i]);
        }
        if t >= t_end / 2.0 {
            let (xd, ..) = reference(t + dt);
            for i in 0..2 {
                sq[i] += (q[i] - xd[i]).powi(2);
            }
            cnt += 1.0;
        }
    }
    (peak, [(sq[0] / cnt).sqrt(), (sq[1] / cnt).sqrt()])
}

fn iblf_params() -> IblfParams {
    IblfParams {
        k1: vec![35.0, 6.0],
        k2: vec![65.0, 15.0],
        ka: KA.to_vec(),
    }
}

#[test]
fn paper_experiment_stays_inside_the_barrier() {
    let t_end = 10.0;
    let mut with_nn = IblfController::new(
        iblf_params(),
        Some(dcrbf()),
        Tau2Form::paper(),
        InputLayout::State,
    )
    .unwrap();
    let (peak, rms) = run(&mut with_nn, t_end);
    eprintln!("iblf+dcrbf peak {peak:?} rms {rms:?}");
    assert!(
        peak[0] < 1.0 && peak[1] < 1.0,
        "iBLF + DCRBF peak |x1|/k_a = {peak:?}"
    );
    assert!(
        rms[0] < 0.02 && rms[1] < 0.05,
        "iBLF + DCRBF RMS e = {rms:?}"
    );
    assert!(
        with_nn
            .diagnostics()
            .weight_norms
            .iter()
            .all(|w| w.is_finite() && *w > 0.0)
    );

    let mut smooth = IblfController::new(
        iblf_params(),
        Some(dcrbf()),
        Tau2Form::Smooth,
        InputLayout::Error,
    )
    .unwrap();
    let (peak, rms) = run(&mut smooth, t_end);
    assert!(
        peak[0] < 1.0 && peak[1] < 1.0 && rms[0] < 0.02 && rms[1] < 0.05,
        "smooth: {peak:?} {rms:?}"
    );

    let mut off = IblfController::<NoNetwork>::new(
        iblf_params(),
        None,
        Tau2Form::paper(),
        InputLayout::State,
    )
    .unwrap();
    let (peak, rms) = run(&mut off, t_end);
    eprintln!("iblf no-nn peak {peak:?} rms {rms:?}");
    assert!(
        peak[0] < 1.0 && peak[1] < 1.0 && rms[0] < 0.05 && rms[1] < 0.1,
        "network off: {peak:?} {rms:?}"
    );
}

#[test]
fn baselines_track() {
    let t_end = 10.0;
    // k_b = k_a − k_c1 with k_c1 = [1, 2]
    let lp = LogBlfParams {
        k1: vec![35.0, 6.0],
        k2: vec![65.0, 15.0],
        kb: vec![0.1, 0.1],
    };
    let mut lb = LogBlfController::new(lp, Some(dcrbf()), InputLayout::State).unwrap();
    let (peak, rms) = run(&mut lb, t_end);
    eprintln!("log-blf peak {peak:?} rms {rms:?}");
    assert!(
        peak[0] < 1.0 && peak[1] < 1.0 && rms[0] < 0.05 && rms[1] < 0.1,
        "log-BLF: {peak:?} {rms:?}"
    );
    let bp = BacksteppingParams {
        k1: vec![35.0, 6.0],
        k2: vec![65.0, 15.0],
    };
    let mut bs = BacksteppingController::new(bp, Some(dcrbf()), InputLayout::State).unwrap();
    let (peak, rms) = run(&mut bs, t_end);
    eprintln!("backstepping peak {peak:?} rms {rms:?}");
    assert!(rms[0] < 0.05 && rms[1] < 0.1, "backstepping: {rms:?}");
}

#[test]
fn network_input_dimension_is_four_per_joint() {
    let c = IblfController::new(
        iblf_params(),
        Some(dcrbf()),
        Tau2Form::paper(),
        InputLayout::State,
    )
    .unwrap();
    assert_eq!(c.network_part().unwrap().network.input_dim(), 8);
}
