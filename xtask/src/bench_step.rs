//! `cargo xtask bench-step`: the control step and the closed loop against
//! robot-model's ABA, measured in the same run (issue 15).
//!
//! ```text
//! cargo xtask bench-step [--json] [--rounds R] [--round-ms MS]
//! ```
//!
//! Two shipped scenarios fix every workload: `models/xia2019-2link/paper-dcrbf.toml`
//! (n = 2, the paper's unnormalised DCRBF, 32 nodes) and
//! `models/panda/panda-iblf-dcrbf.toml` (n = 7, normalised DCRBF, 112 nodes,
//! payload, friction, tool-force noise). For each `n` three workloads are timed:
//!
//! * **step** — one `compute` + one `adapt(T_c)` of the scenario's own
//!   controller (built by `sim::Scenario::controller_spec().build()`), cycling through 64
//!   in-barrier states along the scenario's reference (`x1 = x_d + 0.02 k_a
//!   sin(…)`, `x2 = ẋ_d + 0.05 cos(…)`, in the barrier-centred coordinates the
//!   simulator feeds the controller);
//! * **aba** — one `robot_model::forward_dynamics` on the scenario's model
//!   (URDF plus payload), cycling through 1000 seeded random states drawn as
//!   `cargo xtask bench-dynamics` draws them;
//! * **loop** — one [`sim::Simulation::step`]: noise draw, reference, compute,
//!   adapt, metrics, trace row at the trace interval, and the RK4 plant
//!   (`substeps` steps of four forward dynamics each, with the disturbance
//!   Jacobian and friction) over one controller period. One simulation runs
//!   on from batch to batch; a fresh one (untimed) replaces it before it ends.
//!
//! Each workload's batch size is calibrated once to about `--round-ms`; then
//! `--rounds` rounds time one batch of every workload in turn (interleaved,
//! so a load change on the shared machine hits all six alike), and each
//! workload's figure is the median over rounds of the mean ns per call. The
//! ratios `step/aba` and `loop/aba` use the medians of the same run.
//!
//! With `--json` the last line of stdout is
//! `{"step_aba_n2":…,"step_aba_n7":…,"loop_aba_n2":…,"loop_aba_n7":…,"ns":{…}}`
//! with `ns` holding the six medians (ns per call) keyed `step_n2`, `aba_n2`, …

use std::hint::black_box;
use std::time::Instant;

use anyhow::{Context as _, ensure};
use control::Reference;
use robot_model::Data;
use serde::Serialize;
use sim::{Scenario, Simulation};

use crate::bench_dynamics::{median, random_states};

/// Arguments of `cargo xtask bench-step`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Print the four ratios (and the six medians) as JSON on the last line.
    #[arg(long)]
    pub json: bool,
    /// Interleaved timing rounds (the median over rounds is reported); at least 3.
    #[arg(long, default_value_t = 201, value_parser = clap::value_parser!(u32).range(3..))]
    pub rounds: u32,
    /// Wall-clock target of one batch of one workload, ms. Short batches
    /// mostly fit between two preemptions on a loaded machine, so the median
    /// over many rounds is the unpreempted time.
    #[arg(long, default_value_t = 0.5)]
    pub round_ms: f64,
    /// Time only these workloads (`step_n2`, `aba_n7`, …; e.g. to profile one
    /// under callgrind); a ratio without both of its workloads is null.
    #[arg(long)]
    pub only: Vec<String>,
}

/// The scenario files, relative to the workspace root, with their `n`.
const SCENARIOS: [(usize, &str); 2] = [
    (2, "models/xia2019-2link/paper-dcrbf.toml"),
    (7, "models/panda/panda-iblf-dcrbf.toml"),
];

/// In-barrier controller states per scenario.
const STATES: usize = 64;
/// Random dynamics states per model.
const ABA_STATES: usize = 1000;

/// One controller input: `x1`, `x2`, `x_d`, `ẋ_d`, `ẍ_d` in controller coordinates.
type StepState = [Vec<f64>; 5];

/// `STATES` controller inputs along `s`'s reference, barrier-centred.
fn step_states(s: &Scenario) -> Vec<StepState> {
    let n = s.dof();
    let (ka, c) = (s.ka(), s.barrier_centre());
    let horizon = s.periods() as f64 * s.controller_period();
    (0..STATES)
        .map(|k| {
            let t = horizon * k as f64 / STATES as f64;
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

/// A timed workload: `run(batch)` performs `batch` calls and returns the
/// elapsed ns.
struct Workload<'a> {
    name: String,
    batch: usize,
    run: Box<dyn FnMut(usize) -> anyhow::Result<f64> + 'a>,
    per_call_ns: Vec<f64>,
}

impl<'a> Workload<'a> {
    fn new(name: String, run: impl FnMut(usize) -> anyhow::Result<f64> + 'a) -> Self {
        Self {
            name,
            batch: 1,
            run: Box::new(run),
            per_call_ns: Vec::new(),
        }
    }

    /// Warms up and sizes the batch to about `target_ns`.
    fn calibrate(&mut self, target_ns: f64) -> anyhow::Result<()> {
        let mut calls = 1usize;
        let mut ns = (self.run)(calls)?;
        while ns < 1e6 && calls < 1 << 16 {
            calls *= 2;
            ns = (self.run)(calls)?;
        }
        let per = ns / calls as f64;
        self.batch = ((target_ns / per.max(1.0)).round() as usize).max(1);
        Ok(())
    }

    fn round(&mut self) -> anyhow::Result<()> {
        let ns = (self.run)(self.batch)?;
        self.per_call_ns.push(ns / self.batch as f64);
        Ok(())
    }
}

/// The six medians and four ratios of one run.
#[derive(Debug, Serialize)]
struct Summary {
    step_aba_n2: f64,
    step_aba_n7: f64,
    loop_aba_n2: f64,
    loop_aba_n7: f64,
    ns: std::collections::BTreeMap<String, f64>,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let root = crate::reproduce::workspace_root();
    let scenarios: Vec<(usize, Scenario)> = SCENARIOS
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
    if !args.only.is_empty() {
        workloads.retain(|w| args.only.contains(&w.name));
        ensure!(
            !workloads.is_empty(),
            "--only {:?}: no such workload",
            args.only
        );
    }
    let target_ns = args.round_ms * 1e6;
    for w in &mut workloads {
        w.calibrate(target_ns)?;
    }
    for _ in 0..args.rounds {
        for w in &mut workloads {
            w.round()?;
        }
    }
    let ns: std::collections::BTreeMap<String, f64> = workloads
        .iter()
        .map(|w| (w.name.clone(), median(&w.per_call_ns)))
        .collect();
    let ratio = |a: &str, b: &str| match (ns.get(a), ns.get(b)) {
        (Some(x), Some(y)) => x / y,
        _ => f64::NAN,
    };
    let summary = Summary {
        step_aba_n2: ratio("step_n2", "aba_n2"),
        step_aba_n7: ratio("step_n7", "aba_n7"),
        loop_aba_n2: ratio("loop_n2", "aba_n2"),
        loop_aba_n7: ratio("loop_n7", "aba_n7"),
        ns,
    };
    print_table(&workloads, &summary, args.rounds);
    if args.json {
        println!("{}", serde_json::to_string(&summary)?);
    }
    Ok(())
}

fn print_table(workloads: &[Workload<'_>], s: &Summary, rounds: u32) {
    println!("bench-step: medians over {rounds} interleaved rounds, ns per call");
    println!(
        "{:<10} {:>10} {:>10} {:>10}",
        "workload", "median", "min", "max"
    );
    for w in workloads {
        let min = w.per_call_ns.iter().copied().fold(f64::INFINITY, f64::min);
        let max = w.per_call_ns.iter().copied().fold(0.0, f64::max);
        println!(
            "{:<10} {:>10.1} {min:>10.1} {max:>10.1}",
            w.name,
            median(&w.per_call_ns)
        );
    }
    println!(
        "step/aba: n = 2 {:.3} (target ≤ 1.0), n = 7 {:.3} (target ≤ 0.8)",
        s.step_aba_n2, s.step_aba_n7
    );
    println!(
        "loop/aba: n = 2 {:.3}, n = 7 {:.3} (target ≤ 5.5)",
        s.loop_aba_n2, s.loop_aba_n7
    );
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
            let [x1, x2, xd, xd_dot, xd_ddot] = &states[k % STATES];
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
            let r = (i % ABA_STATES) * n..(i % ABA_STATES + 1) * n;
            i += 1;
            black_box(robot_model::forward_dynamics(
                model,
                &mut data,
                black_box(&states.q[r.clone()]),
                black_box(&states.v[r.clone()]),
                black_box(&states.tau[r]),
            ));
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
            "loop_n{n}: batch of {batch} periods exceeds the scenario's {periods}; lower --round-ms"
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
