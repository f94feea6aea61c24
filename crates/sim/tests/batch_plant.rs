//! `LaneRigidBodyPlant` (the lane-parallel RK4 rigid-body plant) against
//! `PerLanePlant<Integrated<RigidBodyPlant>>` (the single-run plants one lane at a time):
//! four lanes with different payloads, initial states, torques, disturbance forces (seeds,
//! amplitudes, noise) and friction (off in one lane), in a closed loop (PD plus each lane's
//! own gravity compensation) of 1000 periods of 2 ms at dt = 1 ms, on the 2-link arm and the
//! Panda; the scenario path (`Scenario::plant`); masking (an inactive lane bit for bit
//! unchanged while the others go on); sharing `gravity`'s placement with the first RK4
//! stage changing no bit; the typed construction errors; and no allocation in `sample`,
//! `advance` and `gravity`.

use std::path::PathBuf;
use std::sync::Arc;

use alloc_count::{CountingAllocator, count_allocations};
use control::batch::{LANES, Lanes, Mask};
use neurobarrier_sim::batch::{LanePlant, LanePlantError, LaneRigidBodyPlant, PerLanePlant};
use neurobarrier_sim::disturbance::{Force, Friction};
use neurobarrier_sim::reference::{Harmonic, SinusoidSum, Trig};
use neurobarrier_sim::{Integrated, Plant, RigidBodyPlant};
use robot_model::{LoadOptions, Model, Payload};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

const DT: f64 = 1e-3;
const PERIOD: f64 = 2e-3;

fn urdf(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../models")
        .join(rel)
}

/// Lane `l`'s model: lanes 1–3 carry a payload of `0.4 l` kg on the last link (and lane 3
/// also 0.7 kg on the second link), so masses, centres of mass and inertias differ.
fn model(path: &PathBuf, l: usize) -> Arc<Model> {
    let base = Model::from_urdf_file(path, &LoadOptions::default()).unwrap();
    let names: Vec<String> = base.link_names().map(str::to_owned).collect();
    let mut o = LoadOptions::default();
    if l > 0 {
        o = o.payload(Payload {
            link: names.last().unwrap().clone(),
            mass: 0.4 * l as f64,
            com: [0.02 * l as f64, -0.01, 0.05],
        });
    }
    if l == 3 {
        o = o.payload(Payload {
            link: names[2].clone(),
            mass: 0.7,
            com: [0.1, 0.0, -0.03],
        });
    }
    Arc::new(Model::from_urdf_file(path, &o).unwrap())
}

/// Lane `l`'s force: sinusoids of lane-dependent amplitude and phase on x and z, held
/// noise (σ = 0.5 N, seed 7 + l) on x and z.
fn force(l: usize) -> Force {
    let h = |kind, amplitude, omega, phase| Harmonic {
        kind,
        amplitude,
        omega,
        phase,
    };
    let lf = l as f64;
    Force::new(
        [
            SinusoidSum {
                offset: 0.5 + 0.1 * lf,
                terms: vec![h(Trig::Cos, 2.0 + lf, 1.0, 0.3 * lf)],
            },
            SinusoidSum::default(),
            SinusoidSum {
                offset: 1.0,
                terms: vec![h(Trig::Sin, 1.0, 2.0 + lf, 0.0)],
            },
        ],
        [true, false, true],
        0.5,
        l.is_multiple_of(2),
        7 + l as u64,
    )
}

fn friction(n: usize, l: usize) -> Option<Friction> {
    (l != 2).then(|| Friction {
        viscous: (0..n).map(|i| 0.1 + 0.02 * (i + l) as f64).collect(),
        coulomb: (0..n).map(|i| 0.3 + 0.05 * (i * l) as f64).collect(),
        smoothing_velocity: 0.01 * (l + 1) as f64,
    })
}

fn plants(path: &PathBuf) -> [RigidBodyPlant; LANES] {
    std::array::from_fn(|l| {
        let m = model(path, l);
        let link = m.link_id(m.link_names().last().unwrap());
        let n = m.nv();
        RigidBodyPlant::new(m, link, force(l), friction(n, l))
    })
}

/// The reference and the plant under test, from the same initial states.
fn pair(path: &PathBuf) -> (PerLanePlant<Integrated<RigidBodyPlant>>, LaneRigidBodyPlant) {
    let mut reference = PerLanePlant::new(plants(path).map(|p| Integrated::new(p, DT).unwrap()));
    let mut lanes = LaneRigidBodyPlant::from_plants(plants(path), DT).unwrap();
    let n = lanes.dof();
    for l in 0..LANES {
        let q: Vec<f64> = (0..n)
            .map(|i| 0.3 * ((i + 1) as f64 * 0.7 + l as f64).sin())
            .collect();
        let v: Vec<f64> = (0..n).map(|i| 0.2 * (i as f64 - l as f64)).collect();
        reference.set_state(l, &q, &v);
        lanes.set_state(l, &q, &v);
    }
    (reference, lanes)
}

/// PD about a lane-dependent sinusoidal reference plus the plant's own gravity torque.
fn control(p: &mut dyn LanePlant, active: Mask, t: f64, kp: f64, kd: f64, tau: &mut [Lanes]) {
    let n = p.dof();
    let q = p.x1().to_vec();
    let g = {
        let mut g = vec![[0.0; LANES]; n];
        assert!(p.gravity(active, &q, &mut g));
        g
    };
    for i in 0..n {
        for l in 0..LANES {
            let qd = 0.4 * (1.5 * t + (i + l) as f64).sin();
            tau[i][l] = kp * (qd - q[i][l]) - kd * p.x2()[i][l] + g[i][l];
        }
    }
}

fn max_state_diff(a: &dyn LanePlant, b: &dyn LanePlant, lanes: &[usize]) -> f64 {
    let mut d = 0.0f64;
    for (xa, xb) in [(a.x1(), b.x1()), (a.x2(), b.x2())] {
        for (ra, rb) in xa.iter().zip(xb) {
            for &l in lanes {
                d = d.max((ra[l] - rb[l]).abs());
            }
        }
    }
    d
}

/// Runs both plants in closed loop for `periods`, the lane `stop` switched off at period
/// `stop_at`; returns the largest state difference seen and the plant under test.
fn closed_loop(
    path: &PathBuf,
    kp: f64,
    kd: f64,
    periods: usize,
    stop: Option<(usize, usize)>,
) -> (f64, LaneRigidBodyPlant, Vec<Lanes>, Vec<Lanes>) {
    let (mut reference, mut lanes) = pair(path);
    lanes.check_period(PERIOD).unwrap();
    let n = lanes.dof();
    let mut tau_r = vec![[0.0; LANES]; n];
    let mut tau_l = vec![[0.0; LANES]; n];
    let mut worst = 0.0f64;
    let mut frozen = (Vec::new(), Vec::new());
    for k in 0..periods {
        let t = k as f64 * PERIOD;
        let mut active = [true; LANES];
        if let Some((lane, at)) = stop {
            if k == at {
                frozen = (lanes.x1().to_vec(), lanes.x2().to_vec());
            }
            active[lane] = k < at;
        }
        reference.sample(active, t);
        lanes.sample(active, t);
        control(&mut reference, active, t, kp, kd, &mut tau_r);
        control(&mut lanes, active, t, kp, kd, &mut tau_l);
        reference.advance(active, t, PERIOD, &tau_r);
        lanes.advance(active, t, PERIOD, &tau_l);
        let on: Vec<usize> = (0..LANES).filter(|&l| active[l]).collect();
        worst = worst.max(max_state_diff(&reference, &lanes, &on));
    }
    // the loop moved: the states are far from where they started
    assert!(lanes.x2().iter().flatten().any(|v| v.abs() > 0.05));
    (worst, lanes, frozen.0, frozen.1)
}

/// Tolerance on the states (rad, rad/s) over the 1000 periods: the lane ABA's q̈ differs
/// from the single-run one by ~1e-13 relative (robot-model's tests/lanes.rs), which the
/// contracting closed loop keeps from growing (measured: 1.5e-12 on the Panda, 6e-16 on the
/// 2-link arm).
const STATE_TOL: f64 = 1e-10;

#[test]
fn lanes_equal_the_single_run_plants_in_closed_loop_2link() {
    let (worst, ..) = closed_loop(
        &urdf("xia2019-2link/xia2019-2link.urdf"),
        60.0,
        8.0,
        1000,
        None,
    );
    eprintln!("2-link: largest state difference {worst:e}");
    assert!(worst < STATE_TOL, "2-link: {worst:e}");
}

#[test]
fn lanes_equal_the_single_run_plants_in_closed_loop_panda() {
    let (worst, ..) = closed_loop(&urdf("panda/panda.urdf"), 20.0, 1.5, 1000, None);
    eprintln!("panda: largest state difference {worst:e}");
    assert!(worst < STATE_TOL, "panda: {worst:e}");
}

#[test]
fn an_inactive_lane_is_left_bit_for_bit_and_the_others_go_on() {
    let path = urdf("panda/panda.urdf");
    let (worst, lanes, x1, x2) = closed_loop(&path, 20.0, 1.5, 400, Some((1, 150)));
    assert!(worst < STATE_TOL, "active lanes: {worst:e}");
    for (a, b) in lanes.x1().iter().zip(&x1).chain(lanes.x2().iter().zip(&x2)) {
        assert_eq!(a[1].to_bits(), b[1].to_bits(), "inactive lane written");
    }
    // the other lanes did move after the stop
    assert!(lanes.x1().iter().zip(&x1).any(|(a, b)| a[0] != b[0]));
}

fn state_bits(p: &dyn LanePlant) -> Vec<[u64; LANES]> {
    p.x1()
        .iter()
        .chain(p.x2())
        .map(|x| x.map(f64::to_bits))
        .collect()
}

/// `gravity` at the state before each `advance` (the batched loop's order) places the lane
/// data there and the first RK4 stage reuses the placement: the states are bit for bit
/// those of the same loop without `gravity` calls (every stage placing its bodies itself),
/// also when the `q` asked for differs from the state only in a lane that is switched off
/// (sharing), by one ulp in an active lane, or only in the sign of a zero (no sharing).
#[test]
fn sharing_the_gravity_placement_with_the_first_stage_changes_no_bit() {
    for path in [
        urdf("xia2019-2link/xia2019-2link.urdf"),
        urdf("panda/panda.urdf"),
    ] {
        let (_, mut shared) = pair(&path);
        let (_, mut plain) = pair(&path);
        // G for the control law, from a third plant (its state is never advanced)
        let (_, mut oracle) = pair(&path);
        let n = shared.dof();
        let (mut g, mut g_shared) = (vec![[0.0; LANES]; n], vec![[0.0; LANES]; n]);
        let mut tau = vec![[0.0; LANES]; n];
        for k in 0..300 {
            let t = k as f64 * PERIOD;
            let active = [true, true, k < 100, true];
            shared.sample(active, t);
            plain.sample(active, t);
            if k % 4 == 3 {
                // joint 1 exactly at 0 in every lane, then asked for at −0 in lane 3
                // (equal under ==, not in bits)
                for l in 0..LANES {
                    let x1 = lane_of(shared.x1(), l, 1, 0.0);
                    let x2 = lane_of(shared.x2(), l, n, 0.0);
                    shared.set_state(l, &x1, &x2);
                    plain.set_state(l, &x1, &x2);
                }
            }
            let q = shared.x1().to_vec();
            assert!(oracle.gravity(active, &q, &mut g));
            let mut qg = q.clone();
            match k % 4 {
                0 => {}
                // lane 2 is off from k = 100: shared there, refused before
                1 => qg[n - 1][2] += 0.25,
                2 => qg[0][1] = qg[0][1].next_up(),
                _ => qg[1][3] = -0.0,
            }
            assert!(shared.gravity(active, &qg, &mut g_shared));
            if k % 4 == 0 {
                let b = |x: &[Lanes]| -> Vec<[u64; LANES]> {
                    x.iter().map(|v| v.map(f64::to_bits)).collect()
                };
                assert_eq!(b(&g_shared), b(&g), "G at the state");
            }
            for i in 0..n {
                for l in 0..LANES {
                    let qd = 0.4 * (1.5 * t + (i + l) as f64).sin();
                    tau[i][l] = 20.0 * (qd - q[i][l]) - 1.5 * shared.x2()[i][l] + g[i][l];
                }
            }
            shared.advance(active, t, PERIOD, &tau);
            plain.advance(active, t, PERIOD, &tau);
            assert_eq!(
                state_bits(&shared),
                state_bits(&plain),
                "{}: period {k}",
                path.display()
            );
        }
        assert!(shared.x2().iter().flatten().any(|v| v.abs() > 0.05));
    }
}

/// Lane `l` of `x` (per joint and lane), its joint `set` replaced by `value` when `set` is
/// below `x.len()`.
fn lane_of(x: &[Lanes], l: usize, set: usize, value: f64) -> Vec<f64> {
    x.iter()
        .enumerate()
        .map(|(i, v)| if i == set { value } else { v[l] })
        .collect()
}

#[test]
fn the_scenario_plants_batch() {
    // bsim's path: four scenarios' plants (different seeds), Scenario::dt
    let dir = urdf("xia2019-2link");
    let text = std::fs::read_to_string(dir.join("paper-dcrbf.toml")).unwrap();
    let scenarios: Vec<neurobarrier_sim::Scenario> = (0..LANES)
        .map(|l| {
            let mut t: toml::Table = text.parse().unwrap();
            t.insert("seed".into(), (100 + l as i64).into());
            neurobarrier_sim::Scenario::from_toml_value(t.into(), &dir, "batch").unwrap()
        })
        .collect();
    let dt = scenarios[0].dt();
    let mut lanes =
        LaneRigidBodyPlant::from_plants(std::array::from_fn(|l| scenarios[l].plant()), dt).unwrap();
    let mut single: Vec<Integrated<RigidBodyPlant>> = scenarios
        .iter()
        .map(|s| Integrated::new(s.plant(), dt).unwrap())
        .collect();
    let n = lanes.dof();
    let tau = vec![[1.0, -2.0, 0.5, 3.0]; n];
    for k in 0..200 {
        let t = k as f64 * dt;
        lanes.sample([true; LANES], t);
        lanes.advance([true; LANES], t, dt, &tau);
        for (l, p) in single.iter_mut().enumerate() {
            p.sample(t);
            let u: Vec<f64> = tau.iter().map(|x| x[l]).collect();
            p.advance(t, dt, &u);
        }
    }
    for (l, p) in single.iter().enumerate() {
        for i in 0..n {
            let (a, b) = (lanes.x1()[i][l], p.x1()[i]);
            assert!((a - b).abs() < 1e-11, "lane {l} joint {i}: {a} vs {b}");
        }
    }
}

#[test]
fn plants_of_another_structure_or_link_are_refused() {
    let two = urdf("xia2019-2link/xia2019-2link.urdf");
    let panda = urdf("panda/panda.urdf");
    let mut p = plants(&two);
    p[2] = plants(&panda).into_iter().next().unwrap();
    let e = LaneRigidBodyPlant::from_plants(p, DT).unwrap_err();
    assert!(matches!(e, LanePlantError::Model(_)), "{e}");
    assert!(e.to_string().contains("lane 2"), "{e}");
    let mut p = plants(&two);
    let m = model(&two, 1);
    let first = m.link_id(m.link_names().nth(2).unwrap());
    p[1] = RigidBodyPlant::new(m, first, force(1), None);
    let e = LaneRigidBodyPlant::from_plants(p, DT).unwrap_err();
    assert!(matches!(e, LanePlantError::Link { lane: 1, .. }), "{e}");
    let e = LaneRigidBodyPlant::from_plants(plants(&two), 0.0).unwrap_err();
    assert_eq!(e, LanePlantError::Dt(0.0));
    let mut p = plants(&two);
    p[3] = RigidBodyPlant::new(
        model(&two, 3),
        None,
        Force::zero(),
        Some(Friction {
            viscous: vec![0.1],
            coulomb: vec![0.1, 0.2],
            smoothing_velocity: 0.1,
        }),
    );
    let e = LaneRigidBodyPlant::from_plants(p, DT).unwrap_err();
    assert!(
        matches!(
            e,
            LanePlantError::Friction {
                lane: 3,
                what: "viscous",
                got: 1,
                n: 2
            }
        ),
        "{e}"
    );
    let lanes = LaneRigidBodyPlant::from_plants(plants(&two), DT).unwrap();
    assert!(lanes.check_period(1.5e-3).is_err());
}

#[test]
fn sample_advance_and_gravity_allocate_nothing() {
    let (_, mut lanes) = pair(&urdf("panda/panda.urdf"));
    let n = lanes.dof();
    let tau = vec![[0.5; LANES]; n];
    let q = lanes.x1().to_vec();
    let mut qs = q.clone();
    let mut g = vec![[0.0; LANES]; n];
    let ((), allocations) = count_allocations(|| {
        for k in 0..20 {
            let t = k as f64 * PERIOD;
            let active = [true, k < 10, true, false];
            lanes.sample(active, t);
            // at the state (the placement shared with the first stage), then elsewhere
            qs.copy_from_slice(lanes.x1());
            assert!(lanes.gravity(active, &qs, &mut g));
            lanes.advance(active, t, PERIOD, &tau);
            assert!(lanes.gravity(active, &q, &mut g));
        }
    });
    assert_eq!(allocations, 0);
    assert!(lanes.x1().iter().flatten().all(|v| v.is_finite()));
}
