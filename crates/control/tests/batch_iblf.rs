//! `IblfLanes` (four runs of the iBLF controller in lockstep, one per lane)
//! against four single-run controllers built from the same specs: a closed
//! loop of a few thousand samples on a damped-pendulum plant per joint (the
//! controller is model-free), four lanes with different gains, barriers,
//! `Q`/`θ`, initial weights, input scales and states; every torque,
//! diagnostic, weight and error compared bit for bit. Also: a lane pushed
//! across its barrier mid-run errors alone; input errors, non-finite
//! torques and masks; the construction errors; the log-BLF baseline the
//! same way.

// Per-joint, per-lane index loops state the layout more plainly than zipped iterators.
#![allow(clippy::needless_range_loop)]

use neurobarrier_control::batch::{
    IblfLanes, LANES, LaneBuildError, LaneController, LaneReference, Lanes, Mask,
};
use neurobarrier_control::{
    AdaptScheme, BoxedController, ControllerSpec, InputLayout, LawSpec, Network, NetworkSpec,
    Reference, StepError, Tau2Form,
};
use nn::{ConstantRegressor, ConventionalRbf, Dcrbf, GridSpec};

/// How the four lanes' networks are built.
#[derive(Clone, Copy, Debug)]
enum Net {
    None,
    /// DCRBF on `levels` (two: the lane kernel; three: nn's regressor per lane).
    Dcrbf {
        levels: &'static [f64],
        normalise: bool,
    },
    Rbf,
    /// Constant regressor with 3 nodes (a column length that is no multiple of 4).
    Constant,
}

fn network(n: usize, net: Net) -> Option<Network> {
    let spec = |levels: &[f64]| GridSpec::uniform(4, levels, 2f64.sqrt());
    match net {
        Net::None => None,
        Net::Dcrbf { levels, normalise } => {
            Some(Dcrbf::new(n, &spec(levels), normalise).unwrap().into())
        }
        Net::Rbf => Some(ConventionalRbf::new(n, &spec(&[-1.0, 1.0])).unwrap().into()),
        Net::Constant => Some(ConstantRegressor::new(n, 4, 3, 0.7).unwrap().into()),
    }
}

/// Lane `l`'s spec: every per-lane setting differs between lanes.
fn spec(
    n: usize,
    l: usize,
    tau2: Tau2Form,
    net: Net,
    scheme: AdaptScheme,
    layout: InputLayout,
) -> ControllerSpec {
    let lf = l as f64;
    let mut s = ControllerSpec::new(
        LawSpec::Iblf { tau2 },
        (0..n).map(|i| 8.0 + 3.0 * lf + i as f64).collect(),
        (0..n).map(|i| 12.0 + 4.0 * lf + 2.0 * i as f64).collect(),
        (0..n).map(|i| 0.9 + 0.15 * lf + 0.05 * i as f64).collect(),
    );
    s.layout = layout;
    s.adapt_scheme = scheme;
    s.input_scale = (0..4 * n)
        .map(|j| 0.8 + 0.1 * lf + 0.01 * j as f64)
        .collect();
    s.network = network(n, net).map(|network| NetworkSpec {
        network,
        q: (0..n).map(|i| 5.0 + 10.0 * lf + i as f64).collect(),
        theta: (0..n).map(|i| 0.05 + 0.1 * lf + 0.01 * i as f64).collect(),
        initial_weight: 0.02 * lf - 0.01,
    });
    s
}

fn bits(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

/// The four single-run controllers and the group, with the plant state.
struct Rig {
    n: usize,
    batch: IblfLanes,
    single: Vec<BoxedController>,
    /// Plant state per joint and lane.
    q: Vec<Lanes>,
    qd: Vec<Lanes>,
    active: Mask,
    /// The first error of each lane (and the step it came at).
    ended: [Option<(usize, StepError)>; LANES],
}

impl Rig {
    fn new(specs: &[ControllerSpec]) -> Self {
        let n = specs[0].dof();
        let batch = IblfLanes::new([&specs[0], &specs[1], &specs[2], &specs[3]]).unwrap();
        let single = specs.iter().map(|s| s.build().unwrap()).collect();
        // initial states inside each lane's barrier, different per lane
        let q = (0..n)
            .map(|i| core::array::from_fn(|l| specs[l].ka[i] * (0.3 - 0.12 * l as f64)))
            .collect();
        let qd = (0..n)
            .map(|i| core::array::from_fn(|l| 0.2 * (i as f64 - l as f64)))
            .collect();
        Self {
            n,
            batch,
            single,
            q,
            qd,
            active: [true; LANES],
            ended: [None; LANES],
        }
    }

    /// The reference of lane `l`, joint `i` at `t`: `(x_d, ẋ_d, ẍ_d)`.
    fn reference(ka: f64, i: usize, l: usize, t: f64) -> (f64, f64, f64) {
        let (amp, w, ph) = (
            0.5 * ka,
            1.0 + 0.3 * i as f64 + 0.2 * l as f64,
            0.4 * l as f64,
        );
        let a = w * t + ph;
        (amp * a.sin(), amp * w * a.cos(), -amp * w * w * a.sin())
    }

    /// One closed-loop sample of `dt`: both controllers, compared bit for
    /// bit, then the plant (damped pendulum per joint, `J q̈ = τ − b q̇ −
    /// m g l sin q + d`) stepped with the group's torque. `dist` adds a
    /// disturbance torque per lane at this sample.
    fn step(&mut self, k: usize, dt: f64, specs: &[ControllerSpec], dist: Lanes) {
        let n = self.n;
        let t = k as f64 * dt;
        let mut xd = vec![[0.0; LANES]; n];
        let mut xdd = xd.clone();
        let mut xddd = xd.clone();
        for i in 0..n {
            for l in 0..LANES {
                (xd[i][l], xdd[i][l], xddd[i][l]) = Self::reference(specs[l].ka[i], i, l, t);
            }
        }
        let r = LaneReference {
            xd: &xd,
            xd_dot: &xdd,
            xd_ddot: &xddd,
        };
        let mut tau = vec![[0.0; LANES]; n];
        let mut status = [Ok(()); LANES];
        self.batch
            .compute(self.active, &self.q, &self.qd, &r, &mut tau, &mut status);
        let mut w_b = vec![0.0; self.batch.adaptive_len()];
        for l in 0..LANES {
            if !self.active[l] {
                assert_eq!(status[l], Ok(()), "inactive lane {l} reports Ok");
                continue;
            }
            let col = |v: &[Lanes]| -> Vec<f64> { v.iter().map(|x| x[l]).collect() };
            let (x1, x2) = (col(&self.q), col(&self.qd));
            let (a, b, c) = (col(&xd), col(&xdd), col(&xddd));
            let rf = Reference {
                xd: &a,
                xd_dot: &b,
                xd_ddot: &c,
            };
            let mut ts = vec![0.0; n];
            let want = self.single[l].compute(&x1, &x2, &rf, &mut ts);
            assert_eq!(status[l], want, "lane {l}, sample {k}: status");
            if let Err(e) = want {
                self.active[l] = false;
                self.ended[l] = Some((k, e));
                continue;
            }
            let d = self.single[l].diagnostics();
            let bd = self.batch.diagnostics();
            let fields: [(&str, &[f64], &[Lanes]); 8] = [
                ("tau", &ts, &tau),
                ("e", &d.e, &bd.e),
                ("z", &d.z, &bd.z),
                ("alpha", &d.alpha, &bd.alpha),
                ("alpha_dot", &d.alpha_dot, &bd.alpha_dot),
                ("tau1", &d.tau1, &bd.tau1),
                ("tau2", &d.tau2, &bd.tau2),
                ("weight_norms", &d.weight_norms, &bd.weight_norms),
            ];
            for (what, s, b) in fields {
                for i in 0..n {
                    assert!(
                        bits(s[i], b[i][l]),
                        "lane {l}, sample {k}, {what}[{i}]: single {} vs lanes {}",
                        s[i],
                        b[i][l]
                    );
                }
            }
            assert!(bits(d.v1, bd.v1[l]), "lane {l}, sample {k}: V1");
        }
        self.batch.adapt(self.active, dt);
        for l in 0..LANES {
            if !self.active[l] {
                continue;
            }
            self.single[l].adapt(dt);
            self.batch.adaptive_state(l, &mut w_b);
            let w_s = self.single[l].adaptive_state();
            assert_eq!(w_s.len(), w_b.len());
            for (j, (a, b)) in w_s.iter().zip(&w_b).enumerate() {
                assert!(bits(*a, *b), "lane {l}, sample {k}: weight {j}: {a} vs {b}");
            }
        }
        // the plant, per lane with its own inertia and damping
        for i in 0..n {
            for l in 0..LANES {
                let (jm, b, mgl) = (
                    0.5 + 0.2 * l as f64 + 0.1 * i as f64,
                    0.3 + 0.1 * l as f64,
                    2.0 + i as f64,
                );
                let acc = (tau[i][l] - b * self.qd[i][l] - mgl * self.q[i][l].sin() + dist[l]) / jm;
                self.qd[i][l] += dt * acc;
                self.q[i][l] += dt * self.qd[i][l];
            }
        }
    }
}

/// Runs `samples` closed-loop samples of four lanes; lane 2 gets a
/// disturbance of 1e4 N·m from sample `kick` on (if any), which drives it
/// across its barrier.
fn closed_loop(specs: &[ControllerSpec], samples: usize, kick: Option<usize>) -> Rig {
    closed_loop_on(specs, samples, kick, false)
}

/// [`closed_loop`], on the portable kernels if `portable`.
fn closed_loop_on(
    specs: &[ControllerSpec],
    samples: usize,
    kick: Option<usize>,
    portable: bool,
) -> Rig {
    let mut rig = Rig::new(specs);
    if portable {
        rig.batch.use_portable_kernels();
    }
    let dt = 1e-3;
    for k in 0..samples {
        let mut dist = [0.0; LANES];
        if kick.is_some_and(|s| k >= s) {
            dist[2] = 1e4;
        }
        // a changed dt once (the ZOH factors are recomputed)
        let dt = if k == 700 { 2e-3 } else { dt };
        rig.step(k, dt, specs, dist);
    }
    rig
}

fn specs(
    n: usize,
    tau2: Tau2Form,
    net: Net,
    scheme: AdaptScheme,
    layout: InputLayout,
) -> Vec<ControllerSpec> {
    (0..LANES)
        .map(|l| spec(n, l, tau2, net, scheme, layout))
        .collect()
}

const TWO: &[f64] = &[-1.0, 1.0];

/// The four lanes of the paper's controller: printed DCRBF, τ2 of (15), exact ZOH.
fn paper_specs(n: usize) -> Vec<ControllerSpec> {
    specs(
        n,
        Tau2Form::paper(),
        DCRBF2,
        AdaptScheme::ExactZoh,
        InputLayout::State,
    )
}

/// The paper's printed DCRBF (levels {−1, 1}).
const DCRBF2: Net = Net::Dcrbf {
    levels: TWO,
    normalise: false,
};

/// The paper's 2-link controller (32 DCRBF nodes, τ2 of (15), exact ZOH)
/// and the Panda's (7 joints, 112 nodes, normalised, smooth τ2): 3000
/// samples, all four lanes bit for bit, none ending.
#[test]
fn dcrbf_lanes_equal_single_runs_bit_for_bit() {
    for (n, normalise, tau2) in [
        (2, false, Tau2Form::paper()),
        (7, true, Tau2Form::Smooth),
        (7, false, Tau2Form::paper()),
    ] {
        let s = specs(
            n,
            tau2,
            Net::Dcrbf {
                levels: TWO,
                normalise,
            },
            AdaptScheme::ExactZoh,
            InputLayout::State,
        );
        let rig = closed_loop(&s, 3000, None);
        assert_eq!(rig.ended, [None; LANES], "n = {n}: no lane ends");
        // the loop did something: the weights moved away from Ŵ(0)
        let mut w = vec![0.0; rig.batch.adaptive_len()];
        rig.batch.adaptive_state(1, &mut w);
        assert!(
            w.iter().any(|&x| (x - 0.01).abs() > 1e-6),
            "weights adapted"
        );
    }
}

/// The portable kernels (plain arrays, the path of a CPU without AVX2)
/// give the same bits as the single runs too (which take AVX2 where the CPU
/// has it): n = 2 printed DCRBF with τ2 of (15), n = 7 normalised, smooth.
#[test]
fn portable_kernels_equal_single_runs_bit_for_bit() {
    for (n, normalise, tau2) in [(2, false, Tau2Form::paper()), (7, true, Tau2Form::Smooth)] {
        let s = specs(
            n,
            tau2,
            Net::Dcrbf {
                levels: TWO,
                normalise,
            },
            AdaptScheme::ExactZoh,
            InputLayout::State,
        );
        let rig = closed_loop_on(&s, 1000, None, true);
        assert_eq!(rig.ended, [None; LANES], "n = {n}: no lane ends");
    }
}

/// The other supported structures: no network, the error input layout,
/// explicit Euler, a three-level DCRBF grid, the conventional RBF and the
/// constant regressor (nn's regressor per lane).
#[test]
fn other_structures_equal_single_runs_bit_for_bit() {
    let cases = [
        (
            Net::None,
            Tau2Form::Smooth,
            AdaptScheme::ExactZoh,
            InputLayout::State,
        ),
        (
            Net::None,
            Tau2Form::paper(),
            AdaptScheme::ExactZoh,
            InputLayout::State,
        ),
        (
            DCRBF2,
            Tau2Form::Smooth,
            AdaptScheme::ExplicitEuler,
            InputLayout::Error,
        ),
        (
            Net::Dcrbf {
                levels: &[-1.0, 0.0, 1.0],
                normalise: true,
            },
            Tau2Form::paper(),
            AdaptScheme::ExactZoh,
            InputLayout::State,
        ),
        (
            Net::Rbf,
            Tau2Form::paper(),
            AdaptScheme::ExactZoh,
            InputLayout::Error,
        ),
        (
            Net::Constant,
            Tau2Form::Smooth,
            AdaptScheme::ExactZoh,
            InputLayout::State,
        ),
    ];
    for (net, tau2, scheme, layout) in cases {
        let rig = closed_loop(&specs(2, tau2, net, scheme, layout), 1500, None);
        assert_eq!(rig.ended, [None; LANES], "{net:?}: no lane ends");
    }
}

/// The four lanes as the log-BLF baseline (error barrier `k_b` per joint
/// and lane, wide enough for the initial errors).
fn log_blf(mut specs: Vec<ControllerSpec>) -> Vec<ControllerSpec> {
    for (l, s) in specs.iter_mut().enumerate() {
        s.law = LawSpec::LogBlf {
            kb: (0..s.dof())
                .map(|i| 0.9 + 0.1 * l as f64 + 0.05 * i as f64)
                .collect(),
        };
    }
    specs
}

/// The log-BLF baseline across lanes, with the DCRBF (n = 2 and 7), the
/// conventional RBF and no network; and a lane pushed across its error
/// barrier ending alone with the single run's `BarrierReached` (its `ka`
/// the crossed side `x_d ± k_b`).
#[test]
fn log_blf_lanes_equal_single_runs_bit_for_bit() {
    for (n, net) in [(2, DCRBF2), (7, DCRBF2), (2, Net::Rbf), (2, Net::None)] {
        let s = log_blf(specs(
            n,
            Tau2Form::paper(),
            net,
            AdaptScheme::ExactZoh,
            InputLayout::State,
        ));
        let rig = closed_loop(&s, 1500, None);
        assert_eq!(rig.ended, [None; LANES], "n = {n} {net:?}: no lane ends");
        assert_eq!(rig.batch.name(), rig.single[0].name());
    }
    let s = log_blf(specs(
        2,
        Tau2Form::paper(),
        DCRBF2,
        AdaptScheme::ExactZoh,
        InputLayout::State,
    ));
    let rig = closed_loop(&s, 1500, Some(1000));
    assert_eq!([rig.ended[0], rig.ended[1], rig.ended[3]], [None; 3]);
    assert!(
        matches!(rig.ended[2], Some((_, StepError::BarrierReached { .. }))),
        "{:?}",
        rig.ended[2]
    );
}

/// A lane driven across its barrier mid-run ends alone with the single
/// run's `BarrierReached` (same joint, same values); the other three go on
/// to the end, still bit for bit.
#[test]
fn a_lane_crossing_its_barrier_ends_alone() {
    let s = paper_specs(2);
    let rig = closed_loop(&s, 2500, Some(1200));
    for l in [0, 1, 3] {
        assert_eq!(rig.ended[l], None, "lane {l} goes on");
    }
    match rig.ended[2] {
        Some((k, StepError::BarrierReached { .. })) => assert!(k > 1200 && k < 1300, "at {k}"),
        other => panic!("lane 2 should reach its barrier, got {other:?}"),
    }
}

/// One group step on hand-made inputs: lane 1 NaN velocity, lane 3 a
/// reference outside its barrier, lane 0 a position on its barrier, lane 2
/// fine: the single runs' errors per lane, nothing of the failed lanes
/// modified, lane 2's results bit for bit.
#[test]
fn input_errors_per_lane_modify_nothing() {
    let n = 2;
    let s = paper_specs(n);
    let mut rig = Rig::new(&s);
    rig.step(0, 1e-3, &s, [0.0; LANES]);
    let before = rig.batch.diagnostics().clone();
    let mut w_before = vec![vec![0.0; rig.batch.adaptive_len()]; LANES];
    for (l, w) in w_before.iter_mut().enumerate() {
        rig.batch.adaptive_state(l, w);
    }
    let mut x1: Vec<Lanes> = vec![[0.1; LANES]; n];
    let mut x2: Vec<Lanes> = vec![[0.2; LANES]; n];
    let mut xd: Vec<Lanes> = vec![[0.05; LANES]; n];
    x2[1][1] = f64::NAN;
    xd[0][3] = -s[3].ka[0];
    x1[1][0] = s[0].ka[1];
    let z: Vec<Lanes> = vec![[0.0; LANES]; n];
    let r = LaneReference {
        xd: &xd,
        xd_dot: &z,
        xd_ddot: &z,
    };
    let mut tau = vec![[0.0; LANES]; n];
    let mut st = [Ok(()); LANES];
    rig.batch
        .compute([true; LANES], &x1, &x2, &r, &mut tau, &mut st);
    assert_eq!(
        st[0],
        Err(StepError::BarrierReached {
            joint: 1,
            x1: s[0].ka[1],
            ka: s[0].ka[1]
        })
    );
    assert_eq!(
        st[1],
        Err(StepError::NonFinite {
            what: "x2",
            joint: 1
        })
    );
    assert_eq!(
        st[3],
        Err(StepError::ReferenceOutsideBarrier {
            joint: 0,
            xd: -s[3].ka[0],
            ka: s[3].ka[0]
        })
    );
    assert_eq!(st[2], Ok(()));
    let after = rig.batch.diagnostics();
    for l in [0, 1, 3] {
        for (a, b) in [
            (&before.e, &after.e),
            (&before.z, &after.z),
            (&before.alpha, &after.alpha),
            (&before.tau1, &after.tau1),
            (&before.tau2, &after.tau2),
            (&before.weight_norms, &after.weight_norms),
        ] {
            for i in 0..n {
                assert!(bits(a[i][l], b[i][l]), "lane {l} untouched");
            }
        }
        assert!(bits(before.v1[l], after.v1[l]));
    }
    // the single runs agree on lane 2 and on every error
    for l in 0..LANES {
        let col = |v: &[Lanes]| -> Vec<f64> { v.iter().map(|x| x[l]).collect() };
        let (a, b, c, zz) = (col(&x1), col(&x2), col(&xd), col(&z));
        let rf = Reference {
            xd: &c,
            xd_dot: &zz,
            xd_ddot: &zz,
        };
        let mut ts = vec![0.0; n];
        assert_eq!(
            rig.single[l].compute(&a, &b, &rf, &mut ts),
            st[l],
            "lane {l}"
        );
        if l == 2 {
            for i in 0..n {
                assert!(bits(ts[i], tau[i][2]));
                assert!(bits(rig.single[2].diagnostics().z[i], after.z[i][2]));
            }
        }
    }
    // adapt with the held S, z: the failed lanes adapt on their previous
    // step's (as the single runs), so compare all four after it
    rig.batch.adapt([true; LANES], 1e-3);
    let mut w = vec![0.0; rig.batch.adaptive_len()];
    for l in 0..LANES {
        rig.single[l].adapt(1e-3);
        rig.batch.adaptive_state(l, &mut w);
        assert!(
            w.iter()
                .zip(rig.single[l].adaptive_state())
                .all(|(a, b)| bits(*a, *b)),
            "lane {l} weights"
        );
    }
}

/// Huge weights in lane 0 (constant regressor `S ≡ 0.7`, 3 nodes, so
/// `Σ Ŵ S` is `2.1·f64::MAX`) make its τ1 overflow: the single run's
/// `NonFinite { what: "tau" }`, its held `S′` and `z` zeroed (the next
/// `adapt` only decays its weights, as the single run's), the other
/// lanes unaffected.
#[test]
fn a_non_finite_torque_zeroes_the_held_signals_of_its_lane_only() {
    let n = 2;
    let s = specs(
        n,
        Tau2Form::Smooth,
        Net::Constant,
        AdaptScheme::ExactZoh,
        InputLayout::State,
    );
    let mut rig = Rig::new(&s);
    rig.step(0, 1e-3, &s, [0.0; LANES]);
    let big = vec![f64::MAX; rig.batch.adaptive_len()];
    rig.batch.set_adaptive_state(0, &big).unwrap();
    rig.single[0].adaptive_state_mut().copy_from_slice(&big);
    for k in 1..4 {
        rig.step(k, 1e-3, &s, [0.0; LANES]);
    }
    assert_eq!(
        rig.ended[0],
        Some((
            1,
            StepError::NonFinite {
                what: "tau",
                joint: 0
            }
        ))
    );
    assert_eq!(rig.ended[1..], [None; 3]);
    let mut w = vec![0.0; rig.batch.adaptive_len()];
    rig.batch.adapt([true, false, false, false], 1e-3);
    rig.single[0].adapt(1e-3);
    rig.batch.adaptive_state(0, &mut w);
    let ws = rig.single[0].adaptive_state();
    assert!(w.iter().zip(ws).all(|(a, b)| bits(*a, *b)));
    // S′ and z zeroed: pure decay, every weight just below f64::MAX
    assert!(w.iter().all(|&x| x < f64::MAX && x > 0.99 * f64::MAX));
    let mut reg = vec![1.0; 3];
    rig.batch.regressor(0, &mut reg);
    assert!(reg.iter().all(|&x| x == 0.0));
    assert!(rig.batch.diagnostics().z.iter().all(|z| z[0] == 0.0));
}

/// An inactive lane is never modified, whatever its inputs (NaN here),
/// and reports Ok; the active lanes step as usual.
#[test]
fn inactive_lanes_are_untouched() {
    let n = 7;
    let s = specs(
        n,
        Tau2Form::paper(),
        Net::Dcrbf {
            levels: TWO,
            normalise: true,
        },
        AdaptScheme::ExactZoh,
        InputLayout::State,
    );
    let mut rig = Rig::new(&s);
    for k in 0..5 {
        rig.step(k, 1e-3, &s, [0.0; LANES]);
    }
    let before = rig.batch.diagnostics().clone();
    let mut w0 = vec![0.0; rig.batch.adaptive_len()];
    rig.batch.adaptive_state(2, &mut w0);
    let mut reg0 = vec![0.0; 112];
    rig.batch.regressor(2, &mut reg0);
    let mut x1: Vec<Lanes> = vec![[0.1; LANES]; n];
    for x in &mut x1 {
        x[2] = f64::NAN;
    }
    let z: Vec<Lanes> = vec![[0.0; LANES]; n];
    let r = LaneReference {
        xd: &z,
        xd_dot: &z,
        xd_ddot: &z,
    };
    let mut tau = vec![[0.0; LANES]; n];
    let mut st = [Err(StepError::NonFinite {
        what: "x",
        joint: 9,
    }); LANES];
    let mask = [true, true, false, true];
    for _ in 0..3 {
        rig.batch.compute(mask, &x1, &z, &r, &mut tau, &mut st);
        assert_eq!(st, [Ok(()); LANES]);
        rig.batch.adapt(mask, 1e-3);
    }
    let after = rig.batch.diagnostics();
    let mut w1 = vec![0.0; rig.batch.adaptive_len()];
    rig.batch.adaptive_state(2, &mut w1);
    let mut reg1 = vec![0.0; 112];
    rig.batch.regressor(2, &mut reg1);
    assert!(w0.iter().zip(&w1).all(|(a, b)| bits(*a, *b)));
    assert!(reg0.iter().zip(&reg1).all(|(a, b)| bits(*a, *b)));
    for i in 0..n {
        assert!(bits(before.e[i][2], after.e[i][2]));
        assert!(bits(before.z[i][2], after.z[i][2]));
        assert!(bits(before.tau1[i][2], after.tau1[i][2]));
    }
    // the active lanes did step (their e is now x1 − 0 = 0.1)
    assert!(after.e.iter().all(|e| e[0] == 0.1 && e[3] == 0.1));
}

/// Groups the type cannot step are refused with the lane and the reason.
#[test]
fn construction_errors_name_the_lane_and_the_setting() {
    let net = DCRBF2;
    let base = specs(
        2,
        Tau2Form::paper(),
        net,
        AdaptScheme::ExactZoh,
        InputLayout::State,
    );
    let build = |s: &[ControllerSpec]| IblfLanes::new([&s[0], &s[1], &s[2], &s[3]]).map(drop);
    assert_eq!(build(&base), Ok(()));
    let mut s = base.clone();
    s[2].law = LawSpec::Backstepping;
    assert_eq!(
        build(&s),
        Err(LaneBuildError::UnsupportedLaw {
            lane: 2,
            kind: "backstepping".into()
        })
    );
    let mut s = base.clone();
    s[1].law = LawSpec::Iblf {
        tau2: Tau2Form::Smooth,
    };
    assert_eq!(
        build(&s),
        Err(LaneBuildError::Mismatch {
            lane: 1,
            what: "tau2 form"
        })
    );
    let mut s = base.clone();
    s[3] = spec(
        3,
        3,
        Tau2Form::paper(),
        net,
        AdaptScheme::ExactZoh,
        InputLayout::State,
    );
    assert_eq!(
        build(&s),
        Err(LaneBuildError::Mismatch {
            lane: 3,
            what: "number of joints"
        })
    );
    let mut s = base.clone();
    s[1].network = None;
    assert!(matches!(
        build(&s),
        Err(LaneBuildError::Mismatch {
            lane: 1,
            what: "network"
        })
    ));
    let mut s = base.clone();
    s[2].adapt_scheme = AdaptScheme::ExplicitEuler;
    assert!(matches!(
        build(&s),
        Err(LaneBuildError::Mismatch {
            lane: 2,
            what: "adapt scheme"
        })
    ));
    let mut s = base.clone();
    s[3].law = LawSpec::LogBlf { kb: vec![1.0; 2] };
    assert_eq!(
        build(&s),
        Err(LaneBuildError::Mismatch {
            lane: 3,
            what: "law"
        })
    );
    let mut s = base.clone();
    s[0].k2[1] = 0.5;
    assert!(matches!(
        build(&s),
        Err(LaneBuildError::Config { lane: 0, .. })
    ));
}

/// A finite velocity so large that the first step overflows (`α̇` from
/// `|x2| = 1e308`): the single run's `NonFinite` naming the signal, the
/// lane's held `S′`, `z` zeroed (its next `adapt` equal to the single
/// run's), the other lanes on, bit for bit.
#[test]
fn an_overflowing_first_step_errors_alone() {
    let n = 2;
    let s = paper_specs(n);
    let mut rig = Rig::new(&s);
    for k in 0..3 {
        rig.step(k, 1e-3, &s, [0.0; LANES]);
    }
    rig.qd[0][1] = 1e308;
    for k in 3..6 {
        rig.step(k, 1e-3, &s, [0.0; LANES]);
    }
    match rig.ended[1] {
        Some((3, StepError::NonFinite { what, .. })) => {
            assert!(["e", "z", "alpha", "alpha_dot"].contains(&what), "{what}")
        }
        other => panic!("lane 1: {other:?}"),
    }
    assert_eq!([rig.ended[0], rig.ended[2], rig.ended[3]], [None; 3]);
    assert!(rig.batch.diagnostics().z.iter().all(|z| z[1] == 0.0));
    let mut reg = vec![1.0; 32];
    rig.batch.regressor(1, &mut reg);
    assert!(reg.iter().all(|&x| x == 0.0));
    rig.batch.adapt([false, true, false, false], 1e-3);
    rig.single[1].adapt(1e-3);
    let mut w = vec![0.0; rig.batch.adaptive_len()];
    rig.batch.adaptive_state(1, &mut w);
    assert!(
        w.iter()
            .zip(rig.single[1].adaptive_state())
            .all(|(a, b)| bits(*a, *b))
    );
}
