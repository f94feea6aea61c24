//! The agent-driven environment (`sim::env`): a zero residual is the
//! scenario's own closed loop, bit for bit; a torque action equal to the
//! scenario's controller's torque is that loop too; the cost and margins
//! follow their closed forms; bad actions are refused; a step allocates
//! nothing (counted on this thread only).

use std::path::Path;

use alloc_count::{CountingAllocator, count_allocations};
use control::Reference;
use neurobarrier_sim::{ActionMode, Env, EnvOptions, Scenario, SimError, Simulation};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn scenario(duration: f64, edit: impl Fn(&mut toml::Table)) -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link");
    let text = std::fs::read_to_string(dir.join("paper-dcrbf.toml")).unwrap();
    let mut t: toml::Table = text.parse().unwrap();
    t.insert("duration".into(), duration.into());
    edit(&mut t);
    Scenario::from_toml_value(t.into(), &dir, "env-test").unwrap()
}

fn opts(action: ActionMode) -> EnvOptions {
    EnvOptions {
        action,
        ..EnvOptions::default()
    }
}

#[test]
fn a_zero_residual_is_the_scenarios_closed_loop_bit_for_bit() {
    let s = scenario(0.3, |_| {});
    let mut env = Env::new(&s, opts(ActionMode::Residual)).unwrap();
    let mut sim = Simulation::new(&s).unwrap();
    let n = env.dof();
    let zero = vec![0.0; n];
    let mut steps = 0;
    loop {
        let tr = env.step(&zero).unwrap();
        assert!(sim.step());
        steps += 1;
        let (q, v) = sim.state();
        let o = env.observation();
        for i in 0..n {
            assert_eq!(o[i].to_bits(), q[i].to_bits(), "q[{i}] at step {steps}");
            assert_eq!(o[n + i].to_bits(), v[i].to_bits(), "q̇[{i}] at step {steps}");
        }
        assert!(!tr.terminated);
        if tr.truncated {
            break;
        }
    }
    assert_eq!(steps, env.episode_steps());
    assert_eq!(steps, s.periods());
    assert!(env.is_done());
}

#[test]
fn a_torque_action_from_the_scenarios_controller_is_its_loop() {
    // without noise or sensing the controller sees the observation's state:
    // driving the torque env with a separately built copy of the scenario's
    // controller reproduces the residual env with a zero action
    let s = scenario(0.2, |_| {});
    let mut torque = Env::new(&s, opts(ActionMode::Torque)).unwrap();
    let mut residual = Env::new(&s, opts(ActionMode::Residual)).unwrap();
    let mut ctrl = s.controller_spec().build().unwrap();
    let n = torque.dof();
    let (mut tau, zero) = (vec![0.0; n], vec![0.0; n]);
    let (mut xdd, mut xd, mut xd_dot) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for _ in 0..100 {
        let o = torque.observation().to_vec();
        let t = torque.time();
        s.reference().eval_into(t, &mut xd, &mut xd_dot, &mut xdd);
        let r = Reference {
            xd: &xd,
            xd_dot: &xd_dot,
            xd_ddot: &xdd,
        };
        ctrl.compute(&o[..n], &o[n..2 * n], &r, &mut tau).unwrap();
        ctrl.adapt(s.controller_period());
        torque.step(&tau).unwrap();
        residual.step(&zero).unwrap();
        for (a, b) in torque.observation().iter().zip(residual.observation()) {
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }
}

#[test]
fn margins_and_cost_follow_their_closed_forms() {
    // start 0.02 rad from the barrier on joint 0: m = 0.02, the cost ramp
    // 1 − m/(0.1 k_a)
    let s0 = scenario(0.1, |_| {});
    let ka = s0.ka().to_vec();
    let x0 = ka[0] - 0.02;
    let s = scenario(0.1, |t| {
        let init = t.get_mut("initial").and_then(|v| v.as_table_mut()).unwrap();
        init.insert("x1".into(), toml::Value::try_from([x0, 0.0]).unwrap());
        init.insert("x2".into(), toml::Value::try_from([0.0, 0.0]).unwrap());
    });
    let env = Env::new(&s, opts(ActionMode::Residual)).unwrap();
    let n = env.dof();
    let o = env.observation();
    let m = &o[4 * n..];
    assert!((m[0] - 0.02).abs() < 1e-15, "margin {}", m[0]);
    assert!((m[1] - ka[1]).abs() < 1e-15);
    // the cost of the first step, from the new state's margins
    let mut env = env;
    let tr = env.step(&[0.0, 0.0]).unwrap();
    let o = env.observation();
    let expected: f64 = (0..n)
        .map(|i| (1.0 - o[4 * n + i] / (0.1 * ka[i])).clamp(0.0, 1.0))
        .sum();
    assert!((tr.cost - expected).abs() < 1e-12);
    assert!(
        tr.cost > 0.5,
        "joint 0 is within 10 % of its barrier: cost {}",
        tr.cost
    );
    let e2: f64 = (0..n).map(|i| (o[i] - o[2 * n + i]).powi(2)).sum();
    assert_eq!(tr.reward, -e2);
}

#[test]
fn pushing_into_the_barrier_terminates_with_a_violation() {
    let s = scenario(2.0, |_| {});
    let mut env = Env::new(&s, opts(ActionMode::Torque)).unwrap();
    let push = [2000.0, 0.0];
    let mut last = None;
    for _ in 0..env.episode_steps() {
        let tr = env.step(&push).unwrap();
        if tr.terminated {
            last = Some(tr);
            break;
        }
    }
    let tr = last.expect("a 2000 N·m push reaches the barrier within 2 s");
    assert!(tr.violation);
    assert!(tr.cost >= 1.0);
    assert!(env.observation()[4 * env.dof()] <= 0.0);
    match env.step(&push) {
        Err(SimError::Option { what: "step", .. }) => {}
        other => panic!("a step after the end: {other:?}"),
    }
    // reset starts afresh, from the initial state
    let o = env.reset(Some(7)).unwrap().to_vec();
    assert_eq!(o[..2], s.x1_0()[..]);
    assert!(!env.is_done());
    env.step(&[0.0, 0.0]).unwrap();
}

#[test]
fn bad_actions_and_options_are_refused_by_name() {
    let s = scenario(0.1, |_| {});
    let mut env = Env::new(&s, opts(ActionMode::Torque)).unwrap();
    match env.step(&[0.0]) {
        Err(SimError::Dimension {
            what: "action",
            expected: 2,
            got: 1,
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
    match env.step(&[0.0, f64::NAN]) {
        Err(SimError::Option {
            what: "action",
            value,
            ..
        }) => assert!(value.contains("joint 1"), "{value}"),
        other => panic!("{other:?}"),
    }
    for p in [0.0, -0.1, 1.5, f64::NAN] {
        let o = EnvOptions {
            proximity: p,
            ..EnvOptions::default()
        };
        assert!(matches!(
            Env::new(&s, o),
            Err(SimError::Option {
                what: "proximity",
                ..
            })
        ));
    }
}

#[test]
fn a_step_allocates_nothing() {
    for mode in [ActionMode::Torque, ActionMode::Residual] {
        let s = scenario(0.5, |_| {});
        let mut env = Env::new(&s, opts(mode)).unwrap();
        // a stiff PD on the observation keeps the torque-mode arm inside
        // its barrier; in residual mode it is a correction on top of the iBLF
        let gain = if mode == ActionMode::Torque {
            1.0
        } else {
            0.01
        };
        let mut a = [0.0; 2];
        let ((), count) = count_allocations(|| {
            for _ in 0..200 {
                let o = env.observation();
                for i in 0..2 {
                    a[i] = gain * (2000.0 * (o[4 + i] - o[i]) - 100.0 * o[2 + i]);
                }
                let tr = env.step(&a).unwrap();
                assert!(!tr.terminated && !tr.truncated, "{mode:?}: {tr:?}");
            }
        });
        assert_eq!(count, 0, "{mode:?}: {count} allocations in 200 steps");
    }
}

#[test]
fn reset_to_a_state_and_its_refusals() {
    let s = scenario(0.1, |_| {});
    let mut env = Env::new(&s, opts(ActionMode::Residual)).unwrap();
    let ka = s.ka().to_vec();
    let o = env
        .reset_to(Some(1), Some((&[0.1, -0.2], &[0.3, 0.4])))
        .unwrap();
    assert_eq!(&o[..4], &[0.1, -0.2, 0.3, 0.4]);
    assert_eq!(o[8], ka[0] - 0.1);
    for (x1, what) in [
        (vec![ka[0], 0.0], "x1_0"),
        (vec![0.0, f64::INFINITY], "x1_0"),
    ] {
        match env.reset_to(None, Some((&x1, &[0.0, 0.0]))) {
            Err(SimError::Option { what: w, value, .. }) => {
                assert_eq!(w, what);
                assert!(value.contains("joint"), "{value}");
            }
            other => panic!("{x1:?}: {other:?}"),
        }
    }
    assert!(matches!(
        env.reset_to(None, Some((&[0.0], &[0.0, 0.0]))),
        Err(SimError::Dimension { what: "x1_0", .. })
    ));
    // a refused reset leaves the episode as it was
    assert_eq!(env.observation()[0], 0.1);
}

#[test]
fn initial_noise_is_seeded_bounded_and_inside_the_barrier() {
    let s = scenario(0.1, |_| {});
    let o = EnvOptions {
        init_noise: 0.5,
        ..opts(ActionMode::Residual)
    };
    let mut env = Env::new(&s, o).unwrap();
    let (x0, ka) = (s.x1_0().to_vec(), s.ka().to_vec());
    let mut seen = Vec::new();
    for seed in 0..50 {
        let q = env.reset(Some(seed)).unwrap()[..2].to_vec();
        for j in 0..2 {
            assert!((q[j] - x0[j]).abs() <= 0.5 + 1e-15);
            assert!(q[j].abs() <= 0.9 * ka[j] + 1e-15);
        }
        seen.push(q);
    }
    let again: Vec<Vec<f64>> = (0..50)
        .map(|seed| env.reset(Some(seed)).unwrap()[..2].to_vec())
        .collect();
    assert_eq!(seen, again);
    // the draws spread over the band: both signs of the perturbation occur
    assert!(seen.iter().any(|q| q[0] > x0[0] + 0.1) && seen.iter().any(|q| q[0] < x0[0] - 0.1));
    assert!(matches!(
        Env::new(
            &s,
            EnvOptions {
                init_noise: f64::NAN,
                ..EnvOptions::default()
            }
        ),
        Err(SimError::Option {
            what: "init_noise",
            ..
        })
    ));
}

#[test]
fn margins_follow_a_moving_barrier_as_the_run_measures_it() {
    // models/xia2019-2link/asymmetric-narrowing.toml: asymmetric bounds that
    // narrow in time. The observation's margins are min(q − k_l(t), k_u(t) − q);
    // their minimum over the episode (with the initial observation) is the
    // run's own `min_barrier_margin`, bit for bit (the same samples, the same
    // formula in sim::barrier)
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link");
    let text = std::fs::read_to_string(dir.join("asymmetric-narrowing.toml")).unwrap();
    let mut t: toml::Table = text.parse().unwrap();
    t.insert("duration".into(), 2.0.into());
    let s = Scenario::from_toml_value(t.into(), &dir, "env-moving").unwrap();
    assert!(s.moving_barrier().is_some());
    let mut env = Env::new(&s, opts(ActionMode::Residual)).unwrap();
    let n = env.dof();
    let mut min = env.observation()[4 * n..].to_vec();
    let zero = vec![0.0; n];
    loop {
        let tr = env.step(&zero).unwrap();
        assert!(!tr.violation);
        for (m, o) in min.iter_mut().zip(&env.observation()[4 * n..]) {
            *m = m.min(*o);
        }
        if tr.truncated || tr.terminated {
            assert!(tr.truncated);
            break;
        }
    }
    let mut sim = Simulation::new(&s).unwrap();
    sim.run_to_end();
    let out = sim.finish();
    let run_min: Vec<f64> = out.metrics.min_barrier_margin.clone();
    for i in 0..n {
        assert_eq!(
            min[i].to_bits(),
            run_min[i].to_bits(),
            "joint {i}: {} vs {}",
            min[i],
            run_min[i]
        );
    }
}
