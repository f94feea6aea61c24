//! The lane-parallel vector environment (`batch::VecEnv`) against B single
//! environments (`sim::Env`) stepped with Gymnasium's `NEXT_STEP` autoreset:
//! every transition (observation, reward, cost, flags) over episodes that
//! end at the barrier and by truncation and restart, in torque and residual
//! mode, for 13 environments (no whole number of lane groups) with
//! different seeds and initial perturbations; the Panda; the fallback; an
//! in-place reset against a fresh environment; independence from the
//! number of threads; no allocation in the step and the reset.
//!
//! Tolerance: the batched plant's lane ABA orders its operations unlike
//! the single plant's nalgebra (≈ 1e-13 relative per step,
//! crates/sim/tests/batch.rs), the lane controller is bit for bit, so every
//! float of a transition must satisfy `|a − b| ≤ 1e-11·(1 + |b|)` over the
//! episodes here, and every flag must be equal.

mod common;

use alloc_count::{CountingAllocator, count_allocations};
use neurobarrier_sim::batch::{StepOut, VecEnv};
use neurobarrier_sim::{ActionMode, Env, EnvOptions, Scenario, Transition};

// Counts the allocations of the measuring thread only, not the harness's.
#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

const TOL: f64 = 1e-11;

use common::scenario;

fn two_link(duration: f64) -> Scenario {
    scenario("xia2019-2link", "paper-dcrbf.toml", duration, |_| {})
}

#[test]
fn the_shipped_two_link_scenario_runs_on_the_lanes() {
    // its approximation samples (fig6_samples) are not part of an
    // environment's loop, so they do not make it fall back
    let dir = common::model_dir("xia2019-2link");
    let s = Scenario::from_file(&dir.join("paper-dcrbf.toml")).unwrap();
    for mode in [ActionMode::Torque, ActionMode::Residual] {
        let v = VecEnv::new(&s, opts(mode, 0.0), 5).unwrap();
        assert_eq!(v.fallback_reason(), None, "{mode:?}");
    }
}

/// The outputs of one step of B environments with n joints.
struct Buf {
    obs: Vec<f64>,
    reward: Vec<f64>,
    cost: Vec<f64>,
    terminated: Vec<bool>,
    truncated: Vec<bool>,
    violation: Vec<bool>,
}

impl Buf {
    fn new(b: usize, n: usize) -> Self {
        Self {
            obs: vec![0.0; 5 * n * b],
            reward: vec![0.0; b],
            cost: vec![0.0; b],
            terminated: vec![false; b],
            truncated: vec![false; b],
            violation: vec![false; b],
        }
    }

    fn out(&mut self) -> StepOut<'_> {
        StepOut {
            obs: &mut self.obs,
            reward: &mut self.reward,
            cost: &mut self.cost,
            terminated: &mut self.terminated,
            truncated: &mut self.truncated,
            violation: &mut self.violation,
        }
    }
}

/// B single environments with the vector environment's semantics:
/// seeds `seed + i`, `NEXT_STEP` autoreset advancing a seed by B.
struct Singles {
    envs: Vec<Env>,
    seeds: Vec<u64>,
    ended: Vec<bool>,
}

impl Singles {
    fn new(s: &Scenario, o: EnvOptions, b: usize, seed: u64) -> Self {
        let mut envs: Vec<Env> = (0..b).map(|_| Env::new(s, o).unwrap()).collect();
        let seeds: Vec<u64> = (0..b as u64).map(|i| seed + i).collect();
        for (e, &sd) in envs.iter_mut().zip(&seeds) {
            e.reset(Some(sd)).unwrap();
        }
        Self {
            envs,
            seeds,
            ended: vec![false; b],
        }
    }

    fn step(&mut self, actions: &[f64], n: usize) -> Vec<(Vec<f64>, Transition)> {
        let b = self.envs.len() as u64;
        let mut rows = Vec::new();
        for (i, e) in self.envs.iter_mut().enumerate() {
            let tr = if self.ended[i] {
                self.seeds[i] += b;
                e.reset(Some(self.seeds[i])).unwrap();
                self.ended[i] = false;
                Transition::default()
            } else {
                let tr = e.step(&actions[i * n..(i + 1) * n]).unwrap();
                self.ended[i] = tr.terminated || tr.truncated;
                tr
            };
            rows.push((e.observation().to_vec(), tr));
        }
        rows
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= TOL * (1.0 + b.abs())
}

/// The deterministic action of environment `i` at step `k` (N·m): a
/// sinusoid whose amplitude grows with `i`, so some environments fall to
/// their barrier and some are held up long enough to be truncated.
fn action(i: usize, k: usize, j: usize, scale: f64) -> f64 {
    let amp = scale * (0.2 + 0.15 * i as f64);
    amp * (0.013 * k as f64 + 0.7 * j as f64 + 0.3 * i as f64).sin()
}

/// Steps the vector environment and the singles `steps` times; returns
/// (terminations, truncations, autoresets) seen.
fn compare(
    s: &Scenario,
    o: EnvOptions,
    b: usize,
    steps: usize,
    scale: f64,
) -> (usize, usize, usize) {
    let seed = 11;
    let mut v = VecEnv::new(s, o, b).unwrap();
    assert_eq!(v.fallback_reason(), None, "on the lanes");
    let n = v.dof();
    let mut buf = Buf::new(b, n);
    v.reset(seed, buf.out()).unwrap();
    let mut singles = Singles::new(s, o, b, seed);
    for (i, e) in singles.envs.iter().enumerate() {
        assert_eq!(
            &buf.obs[i * 5 * n..(i + 1) * 5 * n],
            e.observation(),
            "reset obs of env {i}"
        );
    }
    let (mut term, mut trunc, mut resets) = (0, 0, 0);
    let mut actions = vec![0.0; b * n];
    for k in 0..steps {
        for i in 0..b {
            for j in 0..n {
                actions[i * n + j] = action(i, k, j, scale);
            }
        }
        let ended_before = singles.ended.clone();
        v.step(&actions, buf.out()).unwrap();
        let rows = singles.step(&actions, n);
        for (i, (obs, tr)) in rows.iter().enumerate() {
            let got = &buf.obs[i * 5 * n..(i + 1) * 5 * n];
            for (x, (a, e)) in got.iter().zip(obs).enumerate() {
                assert!(close(*a, *e), "step {k} env {i} obs[{x}]: {a} vs {e}");
            }
            assert!(
                close(buf.reward[i], tr.reward),
                "step {k} env {i} reward: {} vs {}",
                buf.reward[i],
                tr.reward
            );
            assert!(
                close(buf.cost[i], tr.cost),
                "step {k} env {i} cost: {} vs {}",
                buf.cost[i],
                tr.cost
            );
            assert_eq!(
                buf.terminated[i], tr.terminated,
                "step {k} env {i} terminated"
            );
            assert_eq!(buf.truncated[i], tr.truncated, "step {k} env {i} truncated");
            assert_eq!(buf.violation[i], tr.violation, "step {k} env {i} violation");
            term += tr.terminated as usize;
            trunc += tr.truncated as usize;
            resets += ended_before[i] as usize;
        }
        assert_eq!(v.seeds(), &singles.seeds[..], "step {k}: seeds");
    }
    (term, trunc, resets)
}

fn opts(action: ActionMode, init_noise: f64) -> EnvOptions {
    EnvOptions {
        action,
        proximity: 0.1,
        init_noise,
    }
}

#[test]
fn torque_mode_equals_single_envs_over_terminations_and_resets() {
    let s = two_link(0.25);
    for noise in [0.0, 0.3] {
        let (term, trunc, resets) = compare(&s, opts(ActionMode::Torque, noise), 13, 700, 30.0);
        assert!(
            term >= 13,
            "noise {noise}: episodes reach the barrier ({term})"
        );
        assert!(
            trunc >= 1,
            "noise {noise}: some episodes are truncated ({trunc})"
        );
        assert!(resets >= 13, "noise {noise}: episodes restart ({resets})");
    }
}

#[test]
fn residual_mode_equals_single_envs_over_episodes() {
    // the paper's controller plus a perturbation: truncations, and with a
    // large residual, barrier hits
    let s = two_link(0.2);
    let (term, trunc, resets) = compare(&s, opts(ActionMode::Residual, 0.2), 13, 500, 400.0);
    assert!(trunc >= 1, "episodes are truncated ({trunc})");
    assert!(term >= 1, "some episodes reach the barrier ({term})");
    assert!(resets >= 13, "episodes restart ({resets})");
    // with measurement noise: NoisyLanes re-seeded in place
    let noisy = scenario("xia2019-2link", "paper-dcrbf.toml", 0.1, |t| {
        let d = t.get_mut("disturbance").unwrap().as_table_mut().unwrap();
        d.insert("measurement_noise_x1".into(), 1e-3.into());
        d.insert("measurement_noise_x2".into(), 1e-2.into());
    });
    let (_, trunc, resets) = compare(&noisy, opts(ActionMode::Residual, 0.1), 6, 250, 1.0);
    assert!(trunc >= 6 && resets >= 6, "episodes end and restart");
}

#[test]
fn panda_equals_single_envs() {
    let s = scenario("panda", "panda-iblf-dcrbf.toml", 0.03, |_| {});
    let (_, trunc, resets) = compare(&s, opts(ActionMode::Residual, 0.05), 5, 70, 1.0);
    assert!(trunc >= 5 && resets >= 5, "episodes end and restart");
    let (term, trunc, resets) = compare(&s, opts(ActionMode::Torque, 0.1), 5, 70, 1.0);
    assert!(term + trunc >= 5 && resets >= 5, "episodes end and restart");
}

#[test]
fn fallback_scenarios_run_as_single_envs_with_the_same_semantics() {
    let s = scenario("xia2019-2link", "paper-dcrbf.toml", 0.05, |t| {
        let i = t.get_mut("integrator").unwrap().as_table_mut().unwrap();
        i.insert("weights".into(), "rk4".into());
    });
    let o = opts(ActionMode::Residual, 0.1);
    let b = 6;
    let mut v = VecEnv::new(&s, o, b).unwrap();
    assert!(v.fallback_reason().unwrap().contains("RK4"));
    let n = v.dof();
    let mut buf = Buf::new(b, n);
    v.reset(5, buf.out()).unwrap();
    let mut singles = Singles::new(&s, o, b, 5);
    let actions: Vec<f64> = (0..b * n).map(|x| 0.5 * (x as f64).sin()).collect();
    let mut resets = 0;
    for k in 0..120 {
        resets += singles.ended.iter().filter(|&&e| e).count();
        v.step(&actions, buf.out()).unwrap();
        for (i, (obs, tr)) in singles.step(&actions, n).iter().enumerate() {
            // the same code: bit for bit
            assert_eq!(
                &buf.obs[i * 5 * n..(i + 1) * 5 * n],
                &obs[..],
                "step {k} env {i}"
            );
            assert_eq!(buf.reward[i].to_bits(), tr.reward.to_bits());
            assert_eq!(buf.cost[i].to_bits(), tr.cost.to_bits());
            assert_eq!(
                (buf.terminated[i], buf.truncated[i], buf.violation[i]),
                (tr.terminated, tr.truncated, tr.violation)
            );
        }
    }
    assert!(resets >= b, "episodes restart");
}

#[test]
fn a_law_without_a_lane_controller_falls_back_in_residual_mode_only() {
    let s = scenario("xia2019-2link", "slotine-li.toml", 0.05, |_| {});
    let v = VecEnv::new(&s, opts(ActionMode::Residual, 0.0), 5).unwrap();
    assert!(
        v.fallback_reason()
            .unwrap()
            .contains("lane-parallel controller")
    );
    // torque mode does not use the scenario's controller: on the lanes
    let v = VecEnv::new(&s, opts(ActionMode::Torque, 0.0), 5).unwrap();
    assert_eq!(v.fallback_reason(), None);
}

/// Runs `steps` steps of `v` from `reset(seed)`, returning every output.
fn record(v: &mut VecEnv, seed: u64, steps: usize) -> Vec<u64> {
    let (b, n) = (v.len(), v.dof());
    let mut buf = Buf::new(b, n);
    v.reset(seed, buf.out()).unwrap();
    let mut bits: Vec<u64> = buf.obs.iter().map(|x| x.to_bits()).collect();
    let actions: Vec<f64> = (0..b * n).map(|x| 20.0 * (0.37 * x as f64).cos()).collect();
    for _ in 0..steps {
        v.step(&actions, buf.out()).unwrap();
        bits.extend(
            buf.obs
                .iter()
                .chain(&buf.reward)
                .chain(&buf.cost)
                .map(|x| x.to_bits()),
        );
        bits.extend(
            buf.terminated
                .iter()
                .chain(&buf.truncated)
                .chain(&buf.violation)
                .map(|&f| f as u64),
        );
    }
    bits
}

#[test]
fn an_in_place_reset_gives_the_fresh_environments_episodes() {
    let s = two_link(0.1);
    for mode in [ActionMode::Torque, ActionMode::Residual] {
        let o = opts(mode, 0.25);
        let mut used = VecEnv::new(&s, o, 7).unwrap();
        // an episode's worth of steps (with terminations), then the reset
        record(&mut used, 3, 150);
        let again = record(&mut used, 40, 150);
        let fresh = record(&mut VecEnv::new(&s, o, 7).unwrap(), 40, 150);
        assert!(
            again == fresh,
            "{mode:?}: in-place reset differs from a fresh environment"
        );
    }
}

#[test]
fn results_do_not_depend_on_the_number_of_threads() {
    // enough groups to be split over threads
    let s = two_link(0.05);
    let b = 4 * neurobarrier_sim::batch::PARALLEL_GROUPS * 2 + 3;
    for mode in [ActionMode::Torque, ActionMode::Residual] {
        let o = opts(mode, 0.2);
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| record(&mut VecEnv::new(&s, o, b).unwrap(), 9, 80))
        };
        assert!(run(1) == run(3), "{mode:?}: 1 vs 3 threads");
    }
}

#[test]
fn step_and_reset_allocate_nothing() {
    let (probe, seen) = count_allocations(|| std::hint::black_box(vec![1u8; 16]));
    assert!(seen >= 1, "the counter counts");
    drop(probe);
    let s = two_link(0.05);
    for mode in [ActionMode::Torque, ActionMode::Residual] {
        // 13 environments: one group step per task, on this thread
        let b = 13;
        let mut v = VecEnv::new(&s, opts(mode, 0.2), b).unwrap();
        let n = v.dof();
        let mut buf = Buf::new(b, n);
        let actions: Vec<f64> = (0..b * n).map(|x| 15.0 * (x as f64).sin()).collect();
        let mut ended = 0;
        let ((), count) = count_allocations(|| {
            v.reset(1, buf.out()).unwrap();
            for _ in 0..200 {
                v.step(&actions, buf.out()).unwrap();
                ended += buf
                    .terminated
                    .iter()
                    .chain(&buf.truncated)
                    .filter(|&&f| f)
                    .count();
            }
            v.reset(2, buf.out()).unwrap();
        });
        assert!(
            ended >= b,
            "{mode:?}: episodes ended and were reset ({ended})"
        );
        assert_eq!(count, 0, "{mode:?}: {count} allocations in step/reset");
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    let s = two_link(0.05);
    assert!(VecEnv::new(&s, EnvOptions::default(), 0).is_err());
    let bad = EnvOptions {
        proximity: 0.0,
        ..EnvOptions::default()
    };
    assert!(VecEnv::new(&s, bad, 3).is_err());
    let mut v = VecEnv::new(&s, EnvOptions::default(), 3).unwrap();
    let mut buf = Buf::new(3, 2);
    let e = v.step(&[0.0; 5], buf.out()).unwrap_err().to_string();
    assert!(e.contains("actions") && e.contains('5'), "{e}");
    let mut a = [0.0; 6];
    a[3] = f64::NAN;
    let e = v.step(&a, buf.out()).unwrap_err().to_string();
    assert!(e.contains("environment 1, joint 1"), "{e}");
    let mut short = Buf::new(2, 2);
    let e = v.step(&[0.0; 6], short.out()).unwrap_err().to_string();
    assert!(e.contains("obs"), "{e}");
}
