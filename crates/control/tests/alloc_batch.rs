//! The lane-parallel iBLF controller (`control::batch::IblfLanes`)
//! allocates nothing after construction: the counting `#[global_allocator]`
//! of `neurobarrier-alloc-count` (counting on this thread only) around many
//! group steps (`compute` + `adapt`, `adaptive_state`, `diagnostics`) with
//! the two-level DCRBF (n = 2 and 7, printed and normalised), a three-level
//! grid and the conventional RBF (nn's regressor lane by lane), no network,
//! the iBLF and the log-BLF laws, both adaptation schemes, a changing
//! `dt`, masks and the error paths
//! (a lane at its barrier, a NaN input).

use alloc_count::{CountingAllocator, count_allocations as counted};
use neurobarrier_control::batch::{IblfLanes, LANES, LaneController, LaneReference, Lanes};
use neurobarrier_control::{AdaptScheme, ControllerSpec, LawSpec, Network, NetworkSpec, Tau2Form};
use nn::{ConventionalRbf, Dcrbf, GridSpec};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn spec(
    n: usize,
    l: usize,
    net: Option<Network>,
    tau2: Tau2Form,
    scheme: AdaptScheme,
) -> ControllerSpec {
    let lf = l as f64;
    let mut s = ControllerSpec::new(
        LawSpec::Iblf { tau2 },
        vec![5.0 + lf; n],
        vec![10.0 + lf; n],
        vec![2.0 + 0.1 * lf; n],
    );
    s.adapt_scheme = scheme;
    s.network = net.map(|network| NetworkSpec {
        network,
        q: vec![10.0 + lf; n],
        theta: vec![0.1; n],
        initial_weight: 0.01 * lf,
    });
    s
}

/// Allocations during 300 group steps of `c` (plus error and mask steps).
fn exercise(c: &mut IblfLanes, n: usize) -> usize {
    let mut x1 = vec![[0.0; LANES]; n];
    let mut x2 = x1.clone();
    let mut xd = x1.clone();
    let mut xdd = x1.clone();
    let mut xddd = x1.clone();
    let mut tau = x1.clone();
    let mut st = [Ok(()); LANES];
    let mut w = vec![0.0; c.adaptive_len()];
    let bad: Vec<Lanes> = (0..n).map(|_| [0.0, 2.5, f64::NAN, 0.0]).collect();
    let (_, count) = counted(|| {
        for step in 0..300 {
            let t = step as f64 * 1e-3;
            for i in 0..n {
                for l in 0..LANES {
                    let a = t + i as f64 + 0.1 * l as f64;
                    xd[i][l] = 0.5 * a.sin();
                    xdd[i][l] = 0.5 * a.cos();
                    xddd[i][l] = -xd[i][l];
                    x1[i][l] = xd[i][l] + 0.01 * (3.0 * t).cos();
                    x2[i][l] = xdd[i][l] + 0.1;
                }
            }
            let r = LaneReference {
                xd: &xd,
                xd_dot: &xdd,
                xd_ddot: &xddd,
            };
            let mask = if step % 7 == 0 {
                [true, false, true, true]
            } else {
                [true; LANES]
            };
            c.compute(mask, &x1, &x2, &r, &mut tau, &mut st);
            assert!(st.iter().all(Result::is_ok), "{st:?}");
            c.adapt(mask, if step % 100 == 0 { 2e-3 } else { 1e-3 });
            c.adaptive_state(step % LANES, &mut w);
            let _ = c.diagnostics().v1;
            // lane 1 at its barrier, lane 2 NaN
            c.compute([true; LANES], &bad, &x2, &r, &mut tau, &mut st);
            assert!(st[1].is_err() && st[2].is_err());
        }
    });
    count
}

#[test]
fn group_steps_do_not_allocate() {
    let levels = |m: &[f64]| GridSpec::uniform(4, m, 2f64.sqrt());
    for n in [2usize, 7] {
        let mut nets: Vec<Option<Network>> = vec![
            None,
            Some(Dcrbf::new(n, &levels(&[-1.0, 1.0]), false).unwrap().into()),
            Some(Dcrbf::new(n, &levels(&[-1.0, 1.0]), true).unwrap().into()),
            Some(
                Dcrbf::new(n, &levels(&[-1.0, 0.0, 1.0]), true)
                    .unwrap()
                    .into(),
            ),
        ];
        if n == 2 {
            nets.push(Some(
                ConventionalRbf::new(n, &levels(&[-1.0, 1.0]))
                    .unwrap()
                    .into(),
            ));
        }
        for net in nets {
            for (tau2, scheme) in [
                (Tau2Form::paper(), AdaptScheme::ExactZoh),
                (Tau2Form::Smooth, AdaptScheme::ExplicitEuler),
            ] {
                let specs: Vec<ControllerSpec> = (0..LANES)
                    .map(|l| spec(n, l, net.clone(), tau2, scheme))
                    .collect();
                let mut c = IblfLanes::new([&specs[0], &specs[1], &specs[2], &specs[3]]).unwrap();
                let kind = net.as_ref().map(Network::kind);
                let what = format!("n = {n} {kind:?} {tau2:?} {scheme:?}");
                assert_eq!(exercise(&mut c, n), 0, "iBLF {what}");
                // the log-BLF baseline on the same network
                let mut specs = specs;
                for s in &mut specs {
                    s.law = LawSpec::LogBlf { kb: vec![1.0; n] };
                }
                let mut c = IblfLanes::new([&specs[0], &specs[1], &specs[2], &specs[3]]).unwrap();
                assert_eq!(exercise(&mut c, n), 0, "log-BLF {what}");
            }
        }
    }
    // the counter works
    let (_, c) = counted(|| vec![1u8; 16]);
    assert!(c >= 1);
}
