//! `compute`, `adapt` and `adaptive_derivative` allocate nothing after
//! construction: the counting `#[global_allocator]` of `neurobarrier-alloc-count`
//! (counting on this thread only)
//! around many steps of every controller, with nn's DCRBF (n = 2 and n = 7)
//! and its constant-regressor stand-in (issue 23's mechanism control), both
//! adaptation schemes, changing `dt`, and the error paths.

use alloc_count::{CountingAllocator, count_allocations as counted};
use neurobarrier_control::Law as _;
use neurobarrier_control::{
    AdaptScheme, BacksteppingController, BacksteppingParams, Controller, IblfController,
    IblfParams, InputLayout, LogBlfController, LogBlfParams, NetworkPart, NoNetwork, Reference,
    Tau2Form,
};
use nn::{
    ConstantRegressor, Dcrbf, GridSpec, LearningGain, RbfNetwork, SigmaModification, Weights,
};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn dcrbf(n: usize, diag_q: bool) -> NetworkPart<Dcrbf> {
    let net = Dcrbf::new(n, &GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt()), false).unwrap();
    let rows = net.num_nodes();
    let q = if diag_q {
        LearningGain::Diagonal(vec![5.0; rows])
    } else {
        LearningGain::Scalar(10.0)
    };
    NetworkPart {
        network: net,
        weights: Weights::filled(rows, n, 0.01),
        law: SigmaModification {
            q: vec![q; n],
            theta: vec![0.1; n],
        },
    }
}

fn exercise<C: Controller>(c: &mut C, n: usize) -> usize {
    let ka = 2.0;
    let mut x1 = vec![0.0; n];
    let mut x2 = vec![0.0; n];
    let mut xd = vec![0.0; n];
    let mut xdd = vec![0.0; n];
    let mut xddd = vec![0.0; n];
    let mut tau = vec![0.0; n];
    let mut w = vec![0.0; c.adaptive_len()];
    let mut dw = vec![0.0; c.adaptive_len()];
    let bad_x1 = vec![ka; n];
    let nan_x2 = vec![f64::NAN; n];
    let (_, count) = counted(|| {
        for step in 0..500 {
            let t = step as f64 * 1e-3;
            for i in 0..n {
                xd[i] = 0.5 * (t + i as f64).sin();
                xdd[i] = 0.5 * (t + i as f64).cos();
                xddd[i] = -xd[i];
                x1[i] = xd[i] + 0.01 * (3.0 * t).cos();
                x2[i] = xdd[i] + 0.1;
            }
            let r = Reference {
                xd: &xd,
                xd_dot: &xdd,
                xd_ddot: &xddd,
            };
            c.set_time(t);
            c.compute(&x1, &x2, &r, &mut tau).unwrap();
            c.adapt(if step % 100 == 0 { 2e-3 } else { 1e-3 });
            w.copy_from_slice(c.adaptive_state());
            c.adaptive_derivative(&w, &mut dw);
            let _ = c.compute(&bad_x1, &x2, &r, &mut tau);
            let _ = c.compute(&x1, &nan_x2, &r, &mut tau);
            let _ = c.diagnostics().v1;
        }
    });
    count
}

/// The constant regressor of the DCRBF of `n` joints (its node count and
/// `‖S′(0)‖²`), with the DCRBF's weights and law.
fn constant(n: usize) -> NetworkPart<ConstantRegressor> {
    let d = dcrbf(n, false);
    NetworkPart {
        network: ConstantRegressor::like_dcrbf(&d.network, None).unwrap(),
        weights: d.weights,
        law: d.law,
    }
}

/// Issue 28's barrier law, every form, moving bounds (sinusoid, funnel,
/// piecewise blend and a user closure), with a DCRBF and without.
fn barrier_forms(n: usize) {
    use neurobarrier_control::barrier::{
        Barrier, BarrierController, BarrierParams, BoundSample, Curve, FormKind, Profile,
    };
    let profile = |i: usize, on_error: bool| -> Profile {
        if on_error {
            return Profile::Curves {
                lower: Curve::Funnel {
                    start: -0.5,
                    end: -0.05,
                    rate: 1.0,
                },
                upper: Curve::Funnel {
                    start: 0.6,
                    end: 0.05,
                    rate: 2.0,
                },
            };
        }
        match i % 3 {
            0 => Profile::Curves {
                lower: Curve::Sinusoid {
                    offset: -1.5,
                    amplitude: 0.2,
                    omega: 1.0,
                    phase: 0.0,
                },
                upper: Curve::Funnel {
                    start: 1.9,
                    end: 1.2,
                    rate: 0.5,
                },
            },
            1 => Profile::Curves {
                lower: Curve::Piecewise {
                    times: vec![0.1, 0.3],
                    values: vec![-1.9, -1.2, -1.5],
                    blend: 0.1,
                },
                upper: Curve::Constant { value: 1.5 },
            },
            _ => Profile::custom(|t: f64| BoundSample {
                lower: (-1.6 + 0.1 * t, 0.1, 0.0),
                upper: (1.7 - 0.1 * t * t, -0.2 * t, -0.2),
            }),
        }
    };
    for form in [FormKind::Iblf, FormKind::Log, FormKind::Tan, FormKind::Ppc] {
        let on_error = form == FormKind::Ppc;
        let params = BarrierParams {
            k1: vec![5.0; n],
            k2: vec![10.0; n],
            barrier: Barrier::new((0..n).map(|i| profile(i, on_error)).collect()).unwrap(),
            form,
            on_error,
            tau2: Tau2Form::paper(),
            weight: 1.0,
        };
        let mut c =
            BarrierController::new(params.clone(), Some(dcrbf(n, false)), InputLayout::State)
                .unwrap();
        assert_eq!(exercise(&mut c, n), 0, "barrier {form:?} n = {n}");
        let mut off =
            BarrierController::<NoNetwork>::new(params, None, InputLayout::Error).unwrap();
        assert_eq!(
            exercise(&mut off, n),
            0,
            "barrier {form:?} no network n = {n}"
        );
    }
}

#[test]
fn per_step_paths_do_not_allocate() {
    barrier_forms(2);
    barrier_forms(7);
    for n in [2usize, 7] {
        let ka = vec![2.0; n];
        let p = IblfParams {
            k1: vec![5.0; n],
            k2: vec![10.0; n],
            ka: ka.clone(),
        };
        for (form, scheme, diag) in [
            (Tau2Form::paper(), AdaptScheme::ExactZoh, false),
            (Tau2Form::Smooth, AdaptScheme::ExplicitEuler, true),
            (Tau2Form::paper(), AdaptScheme::ExactZoh, true),
        ] {
            let mut c =
                IblfController::new(p.clone(), Some(dcrbf(n, diag)), form, InputLayout::State)
                    .unwrap()
                    .with_adapt_scheme(scheme);
            assert_eq!(exercise(&mut c, n), 0, "iblf n = {n} {form:?} {scheme:?}");
        }
        let mut off = IblfController::<NoNetwork>::new(
            p.clone(),
            None,
            Tau2Form::paper(),
            InputLayout::Error,
        )
        .unwrap();
        assert_eq!(exercise(&mut off, n), 0, "iblf-no-nn n = {n}");
        let lp = LogBlfParams {
            k1: vec![5.0; n],
            k2: vec![10.0; n],
            kb: vec![1.0; n],
        };
        let mut lb =
            LogBlfController::new(lp.clone(), Some(dcrbf(n, false)), InputLayout::State).unwrap();
        assert_eq!(exercise(&mut lb, n), 0, "log-blf n = {n}");
        let bp = BacksteppingParams {
            k1: vec![5.0; n],
            k2: vec![10.0; n],
        };
        let mut bs =
            BacksteppingController::new(bp.clone(), Some(dcrbf(n, false)), InputLayout::Error)
                .unwrap();
        assert_eq!(exercise(&mut bs, n), 0, "backstepping n = {n}");
        // the constant regressor under each of the three laws
        for scheme in [AdaptScheme::ExactZoh, AdaptScheme::ExplicitEuler] {
            let mut c = IblfController::new(
                p.clone(),
                Some(constant(n)),
                Tau2Form::paper(),
                InputLayout::State,
            )
            .unwrap()
            .with_adapt_scheme(scheme);
            assert_eq!(exercise(&mut c, n), 0, "iblf + constant n = {n} {scheme:?}");
        }
        let mut lb = LogBlfController::new(lp, Some(constant(n)), InputLayout::State).unwrap();
        assert_eq!(exercise(&mut lb, n), 0, "log-blf + constant n = {n}");
        let mut bs =
            BacksteppingController::new(bp, Some(constant(n)), InputLayout::Error).unwrap();
        assert_eq!(exercise(&mut bs, n), 0, "backstepping + constant n = {n}");
    }
    // the counter works
    let (_, c) = counted(|| vec![1u8; 16]);
    assert!(c >= 1);
}
