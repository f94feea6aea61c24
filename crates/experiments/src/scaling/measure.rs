//! Measuring one (n, network) entry of the scaling study ([`measure`]): the
//! sizes, the median control-step, regressor and plant-step times (through
//! the harness's one timing loop, [`crate::harness::timing`]) and the
//! closed-loop real-time factor in sim's [`Simulation`].

use anyhow::Context as _;
use control::{BoxedController, Controller, InputLayout, Reference};
use nn::{ConventionalRbf, Dcrbf, RbfNetwork};
use robot_model::Data;
use sim::config::WeightScheme;
use sim::disturbance::Force;
use sim::run::LoopOptions;
use sim::{Integrated, RigidBodyPlant, Simulation};
use std::sync::Arc;
use std::time::Instant;

use crate::harness::timing::{median, median_ns};
use crate::scaling::chain::{Arm, Chain};
use crate::scaling::report::human_bytes;
use crate::scaling::types::{D, DT, Entry, LEVELS, Network, ScalingOptions, grid_spec, sizes};

/// Sizes, step time and RTF of one (n, network) pair.
pub fn measure(
    args: &ScalingOptions,
    arm: Option<&Arm>,
    n: usize,
    net: Network,
) -> anyhow::Result<Entry> {
    let s = sizes(net, n, LEVELS.len(), D).context("node count overflows u128")?;
    let mut entry = Entry {
        dof: n,
        network: net,
        nodes: s.nodes,
        weights: s.weights,
        bytes: s.bytes,
        step_ns: None,
        infeasible: None,
        rtf: None,
        rtf_note: None,
        regressor_ns: None,
        plant_step_ns: None,
    };
    if s.bytes > u128::from(args.max_bytes) {
        entry.infeasible = Some(format!(
            "needs {} ({} B) for weights + regressor, over the --max-bytes budget {}",
            human_bytes(s.bytes),
            s.bytes,
            human_bytes(u128::from(args.max_bytes))
        ));
        return Ok(entry);
    }
    let limit = nn::size::SizeLimit::new(u128::from(args.max_bytes));
    let plant = Chain::new(arm, n)?;
    let result = match net {
        Network::Dcrbf => Dcrbf::with_limit(n, &grid_spec(), args.normalise, n, limit)
            .map(|nw| time_and_run(args, &plant, nw, &mut entry)),
        Network::Rbf => ConventionalRbf::with_limit(n, &grid_spec(), n, limit)
            .map(|nw| time_and_run(args, &plant, nw, &mut entry)),
    };
    match result {
        // The weights themselves are allocated fallibly: a refusal is
        // infeasible, not an abort.
        Ok(Err(e)) if matches!(e.downcast_ref(), Some(nn::NnError::TooLarge { .. })) => {
            entry.infeasible = Some(e.to_string());
        }
        Ok(r) => r?,
        Err(e @ nn::NnError::TooLarge { .. }) => entry.infeasible = Some(e.to_string()),
        Err(e) => return Err(e).context("building the network"),
    }
    Ok(entry)
}

/// Times the control step, then runs the closed loop; fills `entry`.
fn time_and_run<N: RbfNetwork + Clone + Into<control::Network>>(
    args: &ScalingOptions,
    plant: &Chain,
    network: N,
    entry: &mut Entry,
) -> anyhow::Result<()> {
    let limit = nn::size::SizeLimit::new(u128::from(args.max_bytes));
    let (reps, target_ns) = (args.repetitions.max(3), args.repetition_ms * 1e6);
    let mut ctrl = plant.controller(network.clone().into(), limit)?;
    let step = median_step_ns(ctrl.as_mut(), plant, reps, target_ns)?;
    entry.step_ns = Some(step);
    entry.regressor_ns = Some(median_regressor_ns(&network, reps, target_ns)?);
    entry.plant_step_ns = Some(median_plant_ns(plant, reps, target_ns)?);
    // Closed loop: 4 plant evaluations + 1 control step per millisecond.
    let steps = (args.rtf_seconds / DT).round() as usize;
    let estimate_s = steps as f64 * step * 1e-9;
    if estimate_s > args.rtf_budget {
        entry.rtf_note = Some(format!(
            "not run: the control steps alone would take ≈{estimate_s:.0} s for {} s simulated (> --rtf-budget {} s)",
            args.rtf_seconds, args.rtf_budget
        ));
        return Ok(());
    }
    // Up to three runs (median), each with a fresh controller (zero
    // weights): the timing adapted the timed one on states that were not a
    // trajectory. Its weights go before the runs allocate theirs.
    drop(ctrl);
    let runs = if 3.0 * estimate_s > args.rtf_budget {
        1
    } else {
        3
    };
    let mut rtfs = Vec::with_capacity(runs);
    for _ in 0..runs {
        let ctrl = plant.controller(network.clone().into(), limit)?;
        match closed_loop(ctrl, plant, entry.network, steps) {
            Ok(wall) => rtfs.push(steps as f64 * DT / wall),
            Err(e) => {
                entry.rtf_note = Some(format!("closed loop stopped: {e:#}"));
                return Ok(());
            }
        }
    }
    entry.rtf = Some(median(&mut rtfs));
    Ok(())
}

/// Median ns of one `compute` + `adapt`, over `reps` batches of ~`target_ns`
/// ([`median_ns`]), cycling through 64 in-barrier states along the
/// reference with a small tracking error.
fn median_step_ns<C: Controller + ?Sized>(
    ctrl: &mut C,
    plant: &Chain,
    reps: usize,
    target_ns: f64,
) -> anyhow::Result<f64> {
    let n = plant.n();
    const K: usize = 64;
    let mut states = Vec::with_capacity(K);
    for k in 0..K {
        let t = 0.1 * k as f64;
        let (mut xd, mut xdd, mut xddd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        plant.reference(t, &mut xd, &mut xdd, &mut xddd);
        let x1: Vec<f64> = (0..n)
            .map(|i| xd[i] + 0.02 * plant.ka[i] * (1.3 * t + i as f64).sin())
            .collect();
        let x2: Vec<f64> = (0..n)
            .map(|i| xdd[i] + 0.05 * (0.7 * t + i as f64).cos())
            .collect();
        states.push((x1, x2, xd, xdd, xddd));
    }
    let mut tau = vec![0.0; n];
    let ns = median_ns(reps, target_ns, |k| {
        let (x1, x2, xd, xdd, xddd) = &states[k % K];
        let r = Reference {
            xd,
            xd_dot: xdd,
            xd_ddot: xddd,
        };
        ctrl.compute(x1, x2, &r, &mut tau)?;
        ctrl.adapt(DT);
        std::hint::black_box(&tau);
        Ok(())
    })?;
    // Weights must stay finite through the timing (a sanity check, not a result).
    anyhow::ensure!(
        ctrl.adaptive_state().iter().all(|w| w.is_finite()),
        "weights became non-finite while timing"
    );
    Ok(ns)
}

/// Median ns of `network.regressor` on 64 inputs spread over `[−1.5, 1.5]`.
fn median_regressor_ns<N: RbfNetwork>(
    network: &N,
    reps: usize,
    target_ns: f64,
) -> anyhow::Result<f64> {
    let dim = network.input_dim();
    let zs: Vec<Vec<f64>> = (0..64)
        .map(|k| {
            (0..dim)
                .map(|i| 1.5 * ((k * 7 + i * 3) as f64 * 0.37).sin())
                .collect()
        })
        .collect();
    let mut out = vec![0.0; network.num_nodes()];
    median_ns(reps, target_ns, |k| {
        network.regressor(&zs[k % zs.len()], &mut out);
        std::hint::black_box(&out);
        Ok(())
    })
}

/// Median ns of one RK4 plant step (four `forward_dynamics` calls) at
/// states along the reference, τ = 0.
fn median_plant_ns(plant: &Chain, reps: usize, target_ns: f64) -> anyhow::Result<f64> {
    let n = plant.n();
    let mut data = Data::new(&plant.model);
    let (mut xd, mut xdd, mut xddd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let states: Vec<(Vec<f64>, Vec<f64>)> = (0..64)
        .map(|k| {
            plant.reference(0.1 * k as f64, &mut xd, &mut xdd, &mut xddd);
            (
                (0..n).map(|i| plant.centre[i] + xd[i]).collect(),
                xdd.clone(),
            )
        })
        .collect();
    let tau = vec![0.0; n];
    median_ns(reps, target_ns, |k| {
        let (q, v) = &states[k % states.len()];
        for _ in 0..4 {
            std::hint::black_box(robot_model::forward_dynamics(
                &plant.model,
                &mut data,
                q,
                v,
                &tau,
            ));
        }
        Ok(())
    })
}

/// Runs `steps` ms of the closed loop of `ctrl` on `chain` in sim's
/// [`Simulation`] (RK4 plant at [`DT`], zero-order hold, the controller's
/// `adapt` once per period, no disturbance) from `x1(0) = x_d(0)`,
/// `x2(0) = ẋ_d(0)`; returns the wall time of the stepping, s.
///
/// # Errors
/// The loop cannot be set up, or it stops before the end (the outcome is
/// named).
fn closed_loop(
    ctrl: BoxedController,
    chain: &Chain,
    network: Network,
    steps: usize,
) -> anyhow::Result<f64> {
    let n = chain.n();
    let reference = chain.reference.clone();
    let (mut xd, mut xdd, mut xddd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    reference.eval_into(0.0, &mut xd, &mut xdd, &mut xddd);
    let opts = LoopOptions {
        name: format!("scaling n = {n}, {network:?}"),
        joint_names: chain
            .model
            .joints()
            .iter()
            .map(|j| j.name.clone())
            .collect(),
        network: format!("{network:?}").to_lowercase(),
        dt: DT,
        controller_period: DT,
        periods: steps,
        duration: steps as f64 * DT,
        weights: WeightScheme::ZohExact,
        ka: chain.ka.clone(),
        centre: chain.centre.clone(),
        kc1: reference.bound_about(&chain.centre),
        trace_decimation: 1,
        metrics_window: [0.0, steps as f64 * DT],
        approximation_stride: None,
        model_analysis: true,
        layout: InputLayout::State,
        bound_gains: None,
    };
    let plant = Integrated::new(
        RigidBodyPlant::new(Arc::clone(&chain.model), None, Force::zero(), None),
        DT,
    )?;
    let mut sim = Simulation::from_parts(plant, ctrl, reference, &xd, &xdd, opts)?;
    let t0 = Instant::now();
    sim.run_to_end();
    let wall = t0.elapsed().as_secs_f64();
    let outcome = sim.finish().metrics.outcome;
    anyhow::ensure!(outcome.is_completed(), "{outcome:?}");
    Ok(wall)
}
