//! Issue 28's barrier forms: each form's `α̇` against central differences of
//! its `α` along a trajectory with moving bounds; the Lyapunov identity
//! `V̇1 = −k1·P + c z` (the bound motion cancelled exactly) against central
//! differences of `V1`; `V1` positive, finite inside and growing without
//! bound at the bounds; the symmetric constant case against today's laws
//! (bit for bit through the controllers, and the generalised iBLF formula
//! numerically against the paper's); a short closed loop of every form on
//! an independent 2-link arm under an asymmetric narrowing barrier; and the
//! typed errors at run time.

#![allow(clippy::needless_range_loop)]

mod common;

use common::Arm2;
use neurobarrier_control::barrier::{
    Barrier, BarrierController, BarrierLaw, BarrierParams, BoundSample, Curve, FormKind,
    JointInput, Profile,
};
use neurobarrier_control::iblf::JointTerms;
use neurobarrier_control::virtual_control::virtual_control;
use neurobarrier_control::{
    Controller, ControllerSpec, InputLayout, LawSpec, LogBlfController, LogBlfParams, NoNetwork,
    Reference, StepError, Tau2Form,
};
use proptest::prelude::*;
use std::sync::Arc;

const FORMS: [FormKind; 4] = [FormKind::Iblf, FormKind::Log, FormKind::Tan, FormKind::Ppc];

/// A joint at time `t` on a polynomial trajectory (constant accelerations
/// `a` of x1 and `j` of x_d, so the seeded derivatives are consistent)
/// with sinusoidal bounds around the reference (error bounds) or fixed in
/// position.
#[derive(Debug, Clone, Copy)]
struct Traj {
    x1: f64,
    x2: f64,
    a: f64,
    xd: f64,
    xd_dot: f64,
    xd_ddot: f64,
    lower: [f64; 4],
    upper: [f64; 4],
    k1: f64,
    on_error: bool,
}

fn curve(c: [f64; 4]) -> Curve {
    Curve::Sinusoid {
        offset: c[0],
        amplitude: c[1],
        omega: c[2],
        phase: c[3],
    }
}

impl Traj {
    fn at(&self, t: f64) -> JointInput {
        let x1 = self.x1 + self.x2 * t + 0.5 * self.a * t * t;
        let x2 = self.x2 + self.a * t;
        let xd = self.xd + self.xd_dot * t + 0.5 * self.xd_ddot * t * t;
        let xd_dot = self.xd_dot + self.xd_ddot * t;
        let s = BoundSample {
            lower: curve(self.lower).eval(t),
            upper: curve(self.upper).eval(t),
        };
        let sh = |(v, d, dd): (f64, f64, f64), sg: f64| {
            (v + sg * xd, d + sg * xd_dot, dd + sg * self.xd_ddot)
        };
        let (pos, err) = if self.on_error {
            let pos = BoundSample {
                lower: sh(s.lower, 1.0),
                upper: sh(s.upper, 1.0),
            };
            (pos, s)
        } else {
            let err = BoundSample {
                lower: sh(s.lower, -1.0),
                upper: sh(s.upper, -1.0),
            };
            (s, err)
        };
        JointInput {
            x1,
            x2,
            xd,
            xd_dot,
            xd_ddot: self.xd_ddot,
            k1: self.k1,
            pos,
            err,
        }
    }
}

/// Trajectories strictly inside: the bounds are sinusoids whose amplitude is
/// below their offset's distance from the reference; x1 a fraction of the way.
fn traj(form: FormKind) -> impl Strategy<Value = Traj> {
    (
        0.2f64..1.5,
        0.2f64..1.5,
        0.0f64..0.3,
        0.0f64..0.3,
        0.1f64..3.0,
        -0.85f64..0.85,
        -2.0f64..2.0,
        -3.0f64..3.0,
        -0.5f64..0.5,
        (-1.0f64..1.0, -1.0f64..1.0),
        0.5f64..20.0,
        any::<bool>(),
    )
        .prop_map(
            move |(bl, bu, al, au, w, frac, x2, a, xd, (xdd, xddd), k1, on_error)| {
                // the iBLF's bounds are on the position: the reference must be
                // inside; the others: error bounds (or position bounds
                // around the reference)
                let on_error = on_error && form != FormKind::Iblf;
                let (lo, hi) = if on_error { (0.0, 0.0) } else { (xd, xd) };
                let room = if frac > 0.0 { bu - au } else { bl - al };
                Traj {
                    x1: xd + frac * room,
                    x2,
                    a,
                    xd,
                    xd_dot: xdd,
                    xd_ddot: xddd,
                    lower: [lo - bl, al, w, 0.3],
                    upper: [hi + bu, au, 1.3 * w, 1.1],
                    k1,
                    on_error,
                }
            },
        )
}

/// `P` of `V̇1 = −k1 P + c z` per form.
fn p_term(form: FormKind, j: &JointInput, c: f64, v1: f64) -> f64 {
    match form {
        FormKind::Ppc => 2.0 * v1,
        _ => c * (j.x1 - j.xd),
    }
}

proptest! {
    #![proptest_config(common::proptest_config(64))]

    /// `α̇` is the time derivative of `α`, and `V̇1 = −k1 P + c z`, both
    /// against central differences with step h = 1e−6 s (truncation
    /// O(h²·f‴) ≈ 1e−10, rounding ≈ 1e−16·|f|/h ≈ 1e−10·|f|): tolerance
    /// 1e−5 relative to the magnitudes involved (inside 0.85 of the room
    /// the barrier terms are O(1e2) at most).
    #[test]
    fn alpha_dot_and_the_lyapunov_identity_match_finite_differences(
        (fi, tr) in (0usize..4).prop_flat_map(|i| (Just(i), traj(FORMS[i])))
    ) {
        let form = FORMS[fi];
        let f = form.form();
        let h = 1e-6;
        let j0 = tr.at(0.0);
        prop_assume!(f.inside(&j0) && f.inside(&tr.at(-h)) && f.inside(&tr.at(h)));
        let o = f.joint(&j0);
        let (om, op) = (f.joint(&tr.at(-h)), f.joint(&tr.at(h)));
        let fd_alpha = (op.alpha - om.alpha) / (2.0 * h);
        let scale = 1.0 + o.alpha.abs() + o.alpha_dot.abs();
        prop_assert!((fd_alpha - o.alpha_dot).abs() < 1e-5 * scale,
            "{form:?}: α̇ = {} vs FD {fd_alpha}", o.alpha_dot);
        let fd_v = (op.v1 - om.v1) / (2.0 * h);
        let z = j0.x2 - o.alpha;
        let want = -j0.k1 * p_term(form, &j0, o.coupling, o.v1) + o.coupling * z;
        let scale = 1.0 + want.abs() + (o.coupling * z).abs();
        prop_assert!((fd_v - want).abs() < 1e-5 * scale,
            "{form:?}: V̇1 FD {fd_v} vs −k1 P + c z = {want}");
        prop_assert!(o.v1 >= 0.0 && o.v1.is_finite());
    }

    /// `V1 ≥ 0`, finite inside, and growing without bound at either bound:
    /// along `e → bound·(1 − δ)`, δ = 1e−1 … 1e−12, V1 increases and ends
    /// more than 4 times its value at δ = 0.1 (the slowest forms, log and
    /// iBLF, grow like ln(1/δ): a factor above 10 here).
    #[test]
    fn v1_is_positive_finite_and_unbounded_at_the_bounds(
        (fi, tr) in (0usize..4).prop_flat_map(|i| (Just(i), traj(FORMS[i])))
    ) {
        let form = FORMS[fi];
        let f = form.form();
        let mut j = tr.at(0.0);
        prop_assume!(f.inside(&j));
        prop_assert!(f.joint(&j).v1 >= 0.0);
        for upper in [true, false] {
            let mut last = 0.0;
            let mut first = 0.0;
            for k in 1..=12 {
                let d = 10f64.powi(-k);
                let bound = if form == FormKind::Iblf {
                    if upper { j.pos.upper.0 } else { j.pos.lower.0 }
                } else if upper {
                    j.xd + j.err.upper.0
                } else {
                    j.xd + j.err.lower.0
                };
                j.x1 = bound - (bound - j.xd) * d;
                prop_assert!(f.inside(&j));
                let v = f.joint(&j).v1;
                prop_assert!(v.is_finite() && v > last, "{form:?} δ = {d}: {v} after {last}");
                if k == 1 { first = v; }
                last = v;
            }
            prop_assert!(last > 4.0 * first, "{form:?}: {last} vs {first}");
        }
    }

    /// The generalised iBLF at constant symmetric bounds `(−k, k)` is the
    /// paper's (11) and (7): α, α̇ and V1 within 1e−12 relative of
    /// [`virtual_control`] and [`JointTerms`] (the operations differ; bit
    /// equality of the law is by construction, see the controller test).
    #[test]
    fn generalised_iblf_reduces_to_the_papers_formulas(
        ka in 0.3f64..3.0, fx in -0.9f64..0.9, fe in -0.95f64..0.95,
        x2 in -2.0f64..2.0, xdd in -2.0f64..2.0, xddd in -2.0f64..2.0, k1 in 0.5f64..40.0,
    ) {
        let xd = fx * ka;
        let x1 = xd + fe * if fe > 0.0 { ka - xd } else { ka + xd };
        let pos = BoundSample { lower: (-ka, 0.0, 0.0), upper: (ka, 0.0, 0.0) };
        let err = BoundSample { lower: (-ka - xd, -xdd, -xddd), upper: (ka - xd, -xdd, -xddd) };
        let j = JointInput { x1, x2, xd, xd_dot: xdd, xd_ddot: xddd, k1, pos, err };
        let o = FormKind::Iblf.form().joint(&j);
        let vc = virtual_control(x1, x2, xd, xdd, xddd, k1, ka);
        let t = JointTerms::new(x1 - xd, xd, ka);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()));
        prop_assert!(close(o.alpha, vc.alpha), "{} vs {}", o.alpha, vc.alpha);
        prop_assert!(close(o.alpha_dot, vc.alpha_dot), "{} vs {}", o.alpha_dot, vc.alpha_dot);
        prop_assert!(close(o.v1, t.v1), "{} vs {}", o.v1, t.v1);
        prop_assert!(close(o.coupling, t.g * (x1 - xd)));
    }
}

fn arm_run(
    c: &mut dyn Controller,
    t_end: f64,
    dt: f64,
    xd_of: &dyn Fn(f64) -> [[f64; 2]; 3],
) -> Vec<[u64; 2]> {
    let arm = Arm2::paper();
    let mut q = [0.0, 2.0];
    let mut v = [0.0, 0.0];
    let mut tau = [0.0; 2];
    let mut bits = Vec::new();
    let steps = (t_end / dt).round() as usize;
    for k in 0..steps {
        let t = k as f64 * dt;
        let [xd, xdd, xddd] = xd_of(t);
        let r = Reference {
            xd: &xd,
            xd_dot: &xdd,
            xd_ddot: &xddd,
        };
        c.set_time(t);
        c.compute(&q, &v, &r, &mut tau)
            .unwrap_or_else(|e| panic!("{} at t = {t}: {e}", c.name()));
        bits.push([tau[0].to_bits(), tau[1].to_bits()]);
        c.adapt(dt);
        let f = [2.0 * t.cos() + 0.5, t.sin() + 1.0];
        // semi-implicit Euler
        let acc = arm.accel(q, v, tau, f);
        for i in 0..2 {
            v[i] += dt * acc[i];
            q[i] += dt * v[i];
        }
    }
    bits
}

fn paper_ref(t: f64) -> [[f64; 2]; 3] {
    [
        [(0.5 * t).sin(), 2.0 * (0.5 * t).cos()],
        [0.5 * (0.5 * t).cos(), -(0.5 * t).sin()],
        [-0.25 * (0.5 * t).sin(), -0.5 * (0.5 * t).cos()],
    ]
}

fn spec(law: LawSpec, ka: Vec<f64>) -> ControllerSpec {
    let mut s = ControllerSpec::new(law, vec![35.0, 6.0], vec![65.0, 15.0], ka);
    s.network = Some(neurobarrier_control::NetworkSpec {
        network: nn::Dcrbf::new(
            2,
            &nn::GridSpec::uniform(4, &[-1.0, 1.0], 2f64.sqrt()),
            false,
        )
        .unwrap()
        .into(),
        q: vec![10.0; 2],
        theta: vec![0.1; 2],
        initial_weight: 0.0,
    });
    s
}

/// The symmetric constant case of both existing forms reproduces today's
/// law bit for bit: 500 steps of the paper's arm, every torque's bits.
#[test]
fn symmetric_constant_case_reproduces_todays_laws_bit_for_bit() {
    let ka = vec![1.1, 2.1];
    // iBLF through the barrier law (position bounds (−k_a, k_a))
    for tau2 in [Tau2Form::paper(), Tau2Form::Smooth] {
        let today = spec(LawSpec::Iblf { tau2 }, ka.clone()).build().unwrap();
        let law = BarrierLaw {
            barrier: Barrier::symmetric(&ka).unwrap(),
            form: FormKind::Iblf,
            on_error: false,
            tau2,
            weight: 1.0,
        };
        let new = spec(LawSpec::Custom(Arc::new(law)), ka.clone())
            .build()
            .unwrap();
        let (mut a, mut b) = (today, new);
        assert_eq!(
            arm_run(&mut *a, 0.5, 1e-3, &paper_ref),
            arm_run(&mut *b, 0.5, 1e-3, &paper_ref)
        );
    }
    // log BLF: constant symmetric error bounds ±k_b, general code path
    let kb = vec![0.4, 0.3];
    let mut today = LogBlfController::<NoNetwork>::new(
        LogBlfParams {
            k1: vec![35.0, 6.0],
            k2: vec![65.0, 15.0],
            kb: kb.clone(),
        },
        None,
        InputLayout::State,
    )
    .unwrap();
    let mut new = BarrierController::<NoNetwork>::new(
        BarrierParams {
            k1: vec![35.0, 6.0],
            k2: vec![65.0, 15.0],
            barrier: Barrier::new(kb.iter().map(|&k| Profile::symmetric(k)).collect()).unwrap(),
            form: FormKind::Log,
            on_error: true,
            tau2: Tau2Form::Smooth,
            weight: 1.0,
        },
        None,
        InputLayout::State,
    )
    .unwrap();
    let a = arm_run(&mut today, 0.5, 1e-3, &paper_ref);
    let b = arm_run(&mut new, 0.5, 1e-3, &paper_ref);
    assert_eq!(a.len(), 500);
    assert_eq!(a, b);
}

/// The asymmetric barrier narrowing in time of the shipped 2-link scenario.
pub fn narrowing() -> Vec<Profile> {
    let f = |start: f64, end: f64| Curve::Funnel {
        start,
        end,
        rate: 0.3,
    };
    vec![
        Profile::Curves {
            lower: f(-1.6, -1.08),
            upper: f(1.3, 1.08),
        },
        Profile::Curves {
            lower: f(-2.5, -2.08),
            upper: f(2.6, 2.08),
        },
    ]
}

/// Every form keeps the paper's arm inside the asymmetric narrowing barrier
/// (iBLF on the position; log, tan on the position bounds seen as error
/// bounds around the reference; PPC on a funnel 0.2 → 0.01 rad on the
/// error) for 4 s at the paper's gains without a network.
#[test]
fn every_form_keeps_the_arm_inside_moving_bounds() {
    for form in FORMS {
        let (profiles, on_error) = if form == FormKind::Ppc {
            let f = Curve::Funnel {
                start: 0.2,
                end: 0.01,
                rate: 1.0,
            };
            let neg = Curve::Funnel {
                start: -0.2,
                end: -0.01,
                rate: 1.0,
            };
            (
                vec![
                    Profile::Curves {
                        lower: neg.clone(),
                        upper: f.clone()
                    };
                    2
                ],
                true,
            )
        } else {
            (narrowing(), false)
        };
        let mut c = BarrierController::<NoNetwork>::new(
            BarrierParams {
                k1: vec![35.0, 6.0],
                k2: vec![65.0, 15.0],
                barrier: Barrier::new(profiles).unwrap(),
                form,
                on_error,
                tau2: Tau2Form::Smooth,
                weight: 1.0,
            },
            None,
            InputLayout::State,
        )
        .unwrap();
        // compute returns an error (and the run panics) on any sample at or
        // past a bound: reaching the end is 0 violations
        let bits = arm_run(&mut c, 4.0, 1e-3, &paper_ref);
        assert_eq!(bits.len(), 4000, "{form:?}");
        let b = c.bounds();
        assert!(b[0].upper.0 < 1.3 && b[0].lower.0 > -1.6 || on_error);
    }
}

/// Run-time failures of the bounds are typed: crossing bounds and a
/// non-finite value name the joint and time (in
/// [`BarrierController::barrier_error`]); a state past a moving bound is
/// `BarrierReached` with that bound.
#[test]
fn run_time_barrier_failures_are_typed() {
    let profiles = vec![
        Profile::symmetric(1.0),
        Profile::Curves {
            lower: Curve::Constant { value: -1.0 },
            upper: Curve::Funnel {
                start: 1.0,
                end: -2.0,
                rate: 1.0,
            },
        },
    ];
    let mut c = BarrierController::<NoNetwork>::new(
        BarrierParams {
            k1: vec![1.0; 2],
            k2: vec![2.0; 2],
            barrier: Barrier::new(profiles).unwrap(),
            form: FormKind::Log,
            on_error: false,
            tau2: Tau2Form::Smooth,
            weight: 1.0,
        },
        None,
        InputLayout::State,
    )
    .unwrap();
    let z = [0.0; 2];
    let r = Reference {
        xd: &z,
        xd_dot: &z,
        xd_ddot: &z,
    };
    let mut tau = [0.0; 2];
    c.set_time(0.0);
    c.compute(&z, &z, &r, &mut tau).unwrap();
    c.set_time(1.0);
    // upper = −2 + 3e^{−1} = −0.896 < x1 = 0 (joint 1 past its upper bound)
    assert!(matches!(
        c.compute(&z, &z, &r, &mut tau),
        Err(StepError::BarrierReached { joint: 1, .. })
    ));
    c.set_time(5.0);
    assert!(matches!(
        c.compute(&z, &z, &r, &mut tau),
        Err(StepError::BarrierReached { joint: 1, .. })
    ));
    match c.barrier_error() {
        Some(neurobarrier_control::BarrierError::Crossed { joint: 1, t, .. }) => {
            assert_eq!(*t, 5.0)
        }
        other => panic!("{other:?}"),
    }
    // a user function returning NaN
    let nan = Profile::custom(|t: f64| BoundSample {
        lower: (-1.0, 0.0, 0.0),
        upper: (if t > 1.0 { f64::NAN } else { 1.0 }, 0.0, 0.0),
    });
    let mut c = BarrierController::<NoNetwork>::new(
        BarrierParams {
            k1: vec![1.0],
            k2: vec![2.0],
            barrier: Barrier::new(vec![nan]).unwrap(),
            form: FormKind::Tan,
            on_error: false,
            tau2: Tau2Form::Smooth,
            weight: 1.0,
        },
        None,
        InputLayout::State,
    )
    .unwrap();
    let z = [0.0];
    let r = Reference {
        xd: &z,
        xd_dot: &z,
        xd_ddot: &z,
    };
    let mut tau = [0.0];
    c.set_time(2.0);
    assert_eq!(
        c.compute(&z, &z, &r, &mut tau),
        Err(StepError::NonFinite {
            what: "barrier",
            joint: 0
        })
    );
    assert!(matches!(
        c.barrier_error(),
        Some(neurobarrier_control::BarrierError::NonFinite {
            joint: 0,
            what: "k_u",
            ..
        })
    ));
}
