//! Seeded random dynamics states and the two timing studies behind `cargo xtask
//! bench-dynamics` and `cargo xtask bench-step`, as library functions with
//! typed options and results (the runner only parses flags and prints).
//!
//! * [`random_states`] and [`bench_dynamics`]: RNEA, CRBA, forward dynamics
//!   and NLE of a model over seeded random states.
//! * [`bench_step`]: the control step and the closed loop against
//!   robot-model's ABA, measured in the same run (issue 15).
//!
//! Every timed call's inputs and results pass through
//! [`std::hint::black_box`] so the optimiser cannot drop or hoist the calls.
//! The times are those of whatever profile the caller was built with
//! (`cargo xtask` builds with `--release`).

use std::collections::BTreeMap;
use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use anyhow::{Context as _, ensure};
use control::Reference;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use robot_model::{Data, JointKind, Model};
use serde::Serialize;
use sim::{Scenario, Simulation};

pub use crate::harness::timing::Timing;
use crate::harness::timing::{Workload, run_rounds};

/// Random joint states, stored flat (`len × nv`, state-major) so one state is
/// a contiguous slice of each vector.
#[derive(Debug, Clone, PartialEq)]
pub struct States {
    /// Degrees of freedom `nv` of the model the states were drawn for.
    pub nv: usize,
    /// Positions `q` (rad or m).
    pub q: Vec<f64>,
    /// Velocities `q̇` (rad/s or m/s).
    pub v: Vec<f64>,
    /// Accelerations `q̈` for RNEA (rad/s² or m/s²).
    pub a: Vec<f64>,
    /// Joint torques/forces `τ` for forward dynamics (N·m or N).
    pub tau: Vec<f64>,
}

impl States {
    /// Number of states.
    pub fn len(&self) -> usize {
        self.q.len() / self.nv.max(1)
    }

    /// Whether there are no states.
    pub fn is_empty(&self) -> bool {
        self.q.is_empty()
    }

    /// State `i` as `(q, q̇, q̈, τ)` slices, each through
    /// [`std::hint::black_box`] so a timed call cannot be hoisted.
    fn state(&self, i: usize) -> (&[f64], &[f64], &[f64], &[f64]) {
        let r = i * self.nv..(i + 1) * self.nv;
        black_box((
            &self.q[r.clone()],
            &self.v[r.clone()],
            &self.a[r.clone()],
            &self.tau[r],
        ))
    }
}

/// Draws `n` states for `model` from a ChaCha8 generator seeded with `seed`:
/// `q` uniform within each joint's position limits (±π for continuous joints
/// or joints without limits), `q̇` uniform within ±velocity limit (±2 rad/s if
/// none), `q̈` uniform in ±3 rad/s², `τ` uniform within ±¼ of the effort
/// limit (±10 N·m if none).
pub fn random_states(model: &Model, n: usize, seed: u64) -> States {
    let nv = model.nv();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut s = States {
        nv,
        q: Vec::with_capacity(n * nv),
        v: Vec::with_capacity(n * nv),
        a: Vec::with_capacity(n * nv),
        tau: Vec::with_capacity(n * nv),
    };
    for _ in 0..n {
        for j in model.joints() {
            let (lo, hi) = match (j.kind, j.limits.position) {
                (JointKind::Continuous, _) | (_, None) => {
                    (-std::f64::consts::PI, std::f64::consts::PI)
                }
                (_, Some((lo, hi))) => (lo, hi),
            };
            let vel = j.limits.velocity.filter(|v| *v > 0.0).unwrap_or(2.0);
            let eff = j
                .limits
                .effort
                .filter(|e| *e > 0.0)
                .map_or(10.0, |e| e / 4.0);
            s.q.push(if hi > lo {
                rng.random_range(lo..=hi)
            } else {
                lo
            });
            s.v.push(rng.random_range(-vel..=vel));
            s.a.push(rng.random_range(-3.0..=3.0));
            s.tau.push(rng.random_range(-eff..=eff));
        }
    }
    s
}

/// Times `f(i)` over every state index `i < n`: one untimed warm-up
/// repetition, then `reps` timed ones.
fn time_each_state(name: &str, n: usize, reps: u32, mut f: impl FnMut(usize)) -> Timing {
    for i in 0..n {
        f(i);
    }
    let per_call_ns = (0..reps)
        .map(|_| {
            let t0 = Instant::now();
            for i in 0..n {
                f(black_box(i));
            }
            t0.elapsed().as_secs_f64() * 1e9 / n as f64
        })
        .collect();
    Timing {
        name: name.to_owned(),
        per_call_ns,
    }
}

/// Times RNEA, CRBA, forward dynamics and NLE of `model` on `states`
/// (drawn for `model`, see [`random_states`]), in that order, named `rnea`,
/// `crba`, `aba` (`robot_model::forward_dynamics`, whatever method it uses)
/// and `nle`. One repetition calls an algorithm once on every state; after one
/// untimed warm-up repetition, `reps` timed repetitions give `reps` values of
/// the mean ns per call.
pub fn bench_dynamics(model: &Model, states: &States, reps: u32) -> Vec<Timing> {
    let mut data = Data::new(model);
    let n = states.len();
    let s = states;
    vec![
        time_each_state("rnea", n, reps, |i| {
            let (q, v, a, _) = s.state(i);
            black_box(robot_model::rnea(model, &mut data, q, v, a));
        }),
        time_each_state("crba", n, reps, |i| {
            let (q, ..) = s.state(i);
            black_box(robot_model::crba(model, &mut data, q));
        }),
        time_each_state("aba", n, reps, |i| {
            let (q, v, _, tau) = s.state(i);
            black_box(robot_model::forward_dynamics(model, &mut data, q, v, tau));
        }),
        time_each_state("nle", n, reps, |i| {
            let (q, v, ..) = s.state(i);
            black_box(robot_model::nonlinear_effects(model, &mut data, q, v));
        }),
    ]
}

/// The scenario files of [`bench_step`], relative to the workspace root,
/// with their joint count `n`: the paper's unnormalised DCRBF (32 nodes) and
/// the Panda's normalised DCRBF (112 nodes, payload, friction, tool-force
/// noise).
pub const BENCH_STEP_SCENARIOS: [(usize, &str); 2] = [
    (2, "models/xia2019-2link/paper-dcrbf.toml"),
    (7, "models/panda/panda-iblf-dcrbf.toml"),
];

/// In-barrier controller states per scenario in the `step` workload.
const STEP_STATES: usize = 64;
/// Random dynamics states per model in the `aba` workload.
const ABA_STATES: usize = 1000;

/// Options of [`bench_step`].
#[derive(Debug, Clone, PartialEq)]
pub struct BenchStepOptions {
    /// Interleaved timing rounds; the median over rounds is reported.
    /// Default 201 (the runner's; at least 3).
    pub rounds: u32,
    /// Wall-clock target of one batch of one workload, ms. Default 0.5 (the
    /// runner's). Short batches mostly fit between two preemptions on a
    /// loaded machine, so the median over many rounds is the unpreempted time.
    pub round_ms: f64,
    /// Time only these workloads (`step_n2`, `aba_n7`, …); empty = all six.
    /// Default empty.
    pub only: Vec<String>,
}

impl Default for BenchStepOptions {
    fn default() -> Self {
        Self {
            rounds: 201,
            round_ms: 0.5,
            only: Vec::new(),
        }
    }
}

/// The medians and same-run ratios of [`bench_step`]; serialises as
/// `{"step_aba_n2":…,"step_aba_n7":…,"loop_aba_n2":…,"loop_aba_n7":…,"ns":{…}}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BenchStepSummary {
    /// `step_n2 / aba_n2` (NaN, serialised null, if either was not timed).
    pub step_aba_n2: f64,
    /// `step_n7 / aba_n7`.
    pub step_aba_n7: f64,
    /// `loop_n2 / aba_n2`.
    pub loop_aba_n2: f64,
    /// `loop_n7 / aba_n7`.
    pub loop_aba_n7: f64,
    /// Median ns per call of each timed workload, keyed by its name.
    pub ns: BTreeMap<String, f64>,
}

/// The result of [`bench_step`].
#[derive(Debug, Clone, PartialEq)]
pub struct BenchStep {
    /// Per-round ns per call of each timed workload, in timing order
    /// (`step_n2`, `aba_n2`, `loop_n2`, `step_n7`, …, less those filtered out).
    pub workloads: Vec<Timing>,
    /// Medians and ratios.
    pub summary: BenchStepSummary,
}

/// One controller input: `x1`, `x2`, `x_d`, `ẋ_d`, `ẍ_d` in controller coordinates.
type StepState = [Vec<f64>; 5];

/// `STEP_STATES` controller inputs along `s`'s reference, in the
/// barrier-centred coordinates the simulator feeds the controller:
/// `x1 = x_d − c + 0.02 k_a sin(1.3 t + i)`, `x2 = ẋ_d + 0.05 cos(0.7 t + i)`.
fn step_states(s: &Scenario) -> Vec<StepState> {
    let n = s.dof();
    let (ka, c) = (s.ka(), s.barrier_centre());
    let horizon = s.periods() as f64 * s.controller_period();
    (0..STEP_STATES)
        .map(|k| {
            let t = horizon * k as f64 / STEP_STATES as f64;
            let (mut xd, mut xdd, mut xddd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            s.reference().eval_into(t, &mut xd, &mut xdd, &mut xddd);
            let x1 = (0..n)
                .map(|i| xd[i] - c[i] + 0.02 * ka[i] * (1.3 * t + i as f64).sin())
                .collect();
            let x2 = (0..n)
                .map(|i| xdd[i] + 0.05 * (0.7 * t + i as f64).cos())
                .collect();
            let xdc = (0..n).map(|i| xd[i] - c[i]).collect();
            [x1, x2, xdc, xdd, xddd]
        })
        .collect()
}

/// Times the control step and the closed loop against robot-model's ABA on
/// the [`BENCH_STEP_SCENARIOS`] (read from under `root`, the workspace root).
/// For each `n` three workloads are timed:
///
/// * **`step_n*`** — one `compute` + one `adapt(T_c)` of the scenario's own
///   controller (`Scenario::controller_spec().build()`), cycling through 64
///   in-barrier states along the scenario's reference;
/// * **`aba_n*`** — one `robot_model::forward_dynamics` on the scenario's
///   model (URDF plus payload), cycling through 1000 [`random_states`]
///   (seed 1);
/// * **`loop_n*`** — one [`Simulation::step`]: noise draw, reference,
///   compute, adapt, metrics, trace row at the trace interval, and the RK4
///   plant over one controller period. One simulation runs on from batch to
///   batch; a fresh one (untimed) replaces it before it ends.
///
/// Each workload's batch size is calibrated once to about `round_ms`; then
/// `rounds` rounds time one batch of every workload in turn (interleaved, so
/// a load change on a shared machine hits all alike), and each workload's
/// figure is the median over rounds of the mean ns per call. The ratios use
/// the medians of the same run.
///
/// # Errors
/// A scenario that does not load or has the wrong joint count; a controller
/// that cannot be built or whose weights turn non-finite; `only` naming no
/// workload; a batch longer than a scenario's run.
pub fn bench_step(root: &Path, opts: &BenchStepOptions) -> anyhow::Result<BenchStep> {
    let scenarios: Vec<(usize, Scenario)> = BENCH_STEP_SCENARIOS
        .iter()
        .map(|&(n, rel)| {
            let s = Scenario::from_file(&root.join(rel)).with_context(|| rel.to_owned())?;
            ensure!(s.dof() == n, "{rel}: {} joints, expected {n}", s.dof());
            Ok((n, s))
        })
        .collect::<anyhow::Result<_>>()?;
    let mut workloads = Vec::new();
    for (n, s) in &scenarios {
        workloads.push(step_workload(*n, s)?);
        workloads.push(aba_workload(*n, s));
        workloads.push(loop_workload(*n, s)?);
    }
    if !opts.only.is_empty() {
        workloads.retain(|w| opts.only.iter().any(|o| o == w.name()));
        ensure!(
            !workloads.is_empty(),
            "only {:?}: no such workload",
            opts.only
        );
    }
    run_rounds(&mut workloads, opts.round_ms * 1e6, opts.rounds as usize)?;
    let workloads: Vec<Timing> = workloads.into_iter().map(Workload::into_timing).collect();
    let ns: BTreeMap<String, f64> = workloads
        .iter()
        .map(|w| (w.name.clone(), w.median()))
        .collect();
    let ratio = |a: &str, b: &str| match (ns.get(a), ns.get(b)) {
        (Some(x), Some(y)) => x / y,
        _ => f64::NAN,
    };
    let summary = BenchStepSummary {
        step_aba_n2: ratio("step_n2", "aba_n2"),
        step_aba_n7: ratio("step_n7", "aba_n7"),
        loop_aba_n2: ratio("loop_n2", "aba_n2"),
        loop_aba_n7: ratio("loop_n7", "aba_n7"),
        ns,
    };
    Ok(BenchStep { workloads, summary })
}

/// `compute` + `adapt(T_c)` of the scenario's controller.
fn step_workload(n: usize, s: &Scenario) -> anyhow::Result<Workload<'static>> {
    let mut ctrl = s.controller_spec().build()?;
    let states = step_states(s);
    let period = s.controller_period();
    let mut tau = vec![0.0; n];
    let mut k = 0usize;
    Ok(Workload::new(format!("step_n{n}"), move |batch| {
        let t0 = Instant::now();
        for _ in 0..batch {
            let [x1, x2, xd, xd_dot, xd_ddot] = &states[k % STEP_STATES];
            k += 1;
            let r = Reference {
                xd,
                xd_dot,
                xd_ddot,
            };
            ctrl.compute(black_box(x1), black_box(x2), &r, &mut tau)?;
            ctrl.adapt(period);
            black_box(&tau);
        }
        let ns = t0.elapsed().as_nanos() as f64;
        ensure!(
            ctrl.adaptive_state().iter().all(|w| w.is_finite()),
            "step_n{n}: weights became non-finite while timing"
        );
        Ok(ns)
    }))
}

/// `forward_dynamics` on the scenario's model.
fn aba_workload(n: usize, s: &Scenario) -> Workload<'_> {
    let model = s.model();
    let states = random_states(model, ABA_STATES, 1);
    let mut data = Data::new(model);
    let mut i = 0usize;
    Workload::new(format!("aba_n{n}"), move |batch| {
        let t0 = Instant::now();
        for _ in 0..batch {
            let (q, v, _, tau) = states.state(i % ABA_STATES);
            i += 1;
            black_box(robot_model::forward_dynamics(model, &mut data, q, v, tau));
        }
        Ok(t0.elapsed().as_nanos() as f64)
    })
}

/// One `Simulation::step` (a controller period). One simulation runs on
/// across batches; a fresh one (untimed) replaces it before it would end.
fn loop_workload(n: usize, s: &Scenario) -> anyhow::Result<Workload<'_>> {
    let periods = s.periods();
    let mut sim = Simulation::new(s)?;
    let mut done = 0usize;
    Ok(Workload::new(format!("loop_n{n}"), move |batch| {
        ensure!(
            batch < periods,
            "loop_n{n}: batch of {batch} periods exceeds the scenario's {periods}; lower round_ms"
        );
        if done + batch >= periods {
            sim = Simulation::new(s)?;
            done = 0;
        }
        let t0 = Instant::now();
        for _ in 0..batch {
            black_box(sim.step());
        }
        let ns = t0.elapsed().as_nanos() as f64;
        done += batch;
        ensure!(!sim.is_done(), "loop_n{n}: the run ended early");
        Ok(ns)
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use robot_model::LoadOptions;

    #[test]
    fn states_respect_limits_and_are_deterministic() {
        let m = Model::from_urdf_file(
            crate::harness::models_dir().join("panda/panda.urdf"),
            &LoadOptions::default(),
        )
        .expect("model loads");
        let s = random_states(&m, 1000, 9);
        assert_eq!(s.len(), 1000);
        assert_eq!(s, random_states(&m, 1000, 9));
        assert_ne!(s.q, random_states(&m, 1000, 10).q);
        for i in 0..s.len() {
            for (k, j) in m.joints().iter().enumerate() {
                let (lo, hi) = j.limits.position.unwrap();
                let vel = j.limits.velocity.unwrap();
                let eff = j.limits.effort.unwrap() / 4.0;
                let idx = i * s.nv + k;
                assert!((lo..=hi).contains(&s.q[idx]), "q out of limits");
                assert!(s.v[idx].abs() <= vel && s.a[idx].abs() <= 3.0 && s.tau[idx].abs() <= eff);
            }
        }
    }

    #[test]
    fn continuous_joint_samples_one_turn() {
        // A continuous joint without <limit>: positions in ±π, velocities in ±2 rad/s and
        // torques in ±10 N·m.
        let urdf = r#"<robot name="t">
          <link name="base"/>
          <joint name="spin" type="continuous">
            <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
          </joint>
          <link name="a"><inertial><mass value="1"/>
            <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
        </robot>"#;
        let m = Model::from_urdf_str(urdf, &LoadOptions::default()).expect("loads");
        let s = random_states(&m, 1000, 3);
        let pi = std::f64::consts::PI;
        assert!(s.q.iter().all(|q| q.abs() <= pi));
        assert!(
            s.q.iter().any(|q| q.abs() > 3.0),
            "the whole turn is sampled"
        );
        assert!(s.v.iter().all(|v| v.abs() <= 2.0) && s.tau.iter().all(|t| t.abs() <= 10.0));
    }

    #[test]
    fn bench_step_filters_and_names_its_workloads() {
        let root = crate::harness::models_dir().join("..");
        let opts = BenchStepOptions {
            rounds: 3,
            round_ms: 0.05,
            only: vec!["step_n2".into(), "aba_n2".into()],
        };
        let r = bench_step(&root, &opts).expect("bench runs");
        let names: Vec<&str> = r.workloads.iter().map(|w| w.name.as_str()).collect();
        assert_eq!(names, ["step_n2", "aba_n2"]);
        assert!(r.workloads.iter().all(|w| w.per_call_ns.len() == 3));
        let s = &r.summary;
        assert_eq!(s.step_aba_n2, s.ns["step_n2"] / s.ns["aba_n2"]);
        assert!(s.step_aba_n2 > 0.0 && s.loop_aba_n2.is_nan() && s.step_aba_n7.is_nan());
        let none = BenchStepOptions {
            only: vec!["nope".into()],
            ..opts
        };
        let e = bench_step(&root, &none).unwrap_err().to_string();
        assert!(e.contains("nope"), "{e}");
    }
}
