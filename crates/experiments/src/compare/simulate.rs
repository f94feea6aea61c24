//! One run of the study: a law with parameters on a sampled scenario
//! ([`crate::compare::scenarios::Variant`]) under a condition
//! ([`crate::compare::design::Condition`]), the controller built from the
//! variant's controller configuration and the plant from its plant
//! configuration ([`run_scenarios`], [`simulate`]); the runs of one
//! evaluation on the batched engine ([`simulate_batch`]); what a run
//! measured ([`RunMetrics`]); and the stability screen
//! ([`RunMetrics::unstable`]).
//!
//! The impulsive conditions' torque pulses are the plant scenario's
//! `[[disturbance.pulse]]` list (sim's `TorquePulse`, added to the applied
//! torque at every RK4 stage by the single-run plant and the lane plant
//! alike), so both engines run every condition.

use anyhow::{Context as _, Result};
use serde::{Deserialize, Serialize};
use sim::config::{PerJoint, PulseConfig, ScenarioConfig, SensingConfig};
use sim::plant::Integrated;
use sim::{RunOutput, Scenario, Signal, SimError, Simulation};

use crate::compare::design::{Condition, IMPULSE_TIMES, IMPULSE_WIDTH, Law, Robot};
use crate::compare::scenarios::Variant;

/// A run's timing and loop edits beyond the law and the condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSetup {
    /// Simulated time (s).
    pub duration: f64,
    /// Start of the steady-state window (s); the transient is `[0, start)`.
    pub window_start: f64,
    /// Controller period (s) replacing the scenario's (the frontier);
    /// `None` keeps it. The plant step becomes the largest divisor of it
    /// not above the scenario's step.
    pub period: Option<f64>,
    /// Measurement delay in controller samples (`[sensing] delay_samples`).
    pub delay: usize,
}

/// What one run measured (means over joints where a vector would be; rad,
/// N·m, s).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunMetrics {
    /// True when the run lasted the whole duration.
    pub completed: bool,
    /// `sim::Outcome` as text.
    pub outcome: String,
    /// Why the stability screen rejects the run (`None`: stable).
    pub unstable: Option<String>,
    /// Mean over joints of the steady-window RMS `e` (rad).
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub rms_e: f64,
    /// Mean over joints of the transient-window RMS `e` (rad).
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub rms_e_transient: f64,
    /// `∫‖τ − G(q)‖² dt` (N²·m²·s).
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub effort_g: f64,
    /// `∫‖τ̇‖² dt` (N²·m²/s).
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub effort_dot: f64,
    /// max over joints of max `|τ|` (N·m), commanded.
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub peak_tau: f64,
    /// min margin / `k_a` over joints and samples.
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub margin_ratio: f64,
    /// Time within 10 % of the barrier (s).
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub near_barrier_s: f64,
    /// Samples past the barrier.
    pub violations: u64,
    /// Fraction of samples with some joint saturated (0 without limits).
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub saturated: f64,
}

/// The objective of one run: the mean of the steady and the transient
/// RMS `e` (rad).
pub(crate) fn objective(m: &RunMetrics) -> f64 {
    0.5 * (m.rms_e + m.rms_e_transient)
}

/// The stability screen's growth test: the RMS of `e` over the last
/// quarter of the steady window is above [`GROWTH_RATIO`] times that over
/// its first quarter and above [`GROWTH_FLOOR`] rad (some joint), from the
/// trace's rows. The ratio is large because the references are periodic:
/// a stable run's error varies with the phase by a few times between two
/// quarters; a sampled instability grows exponentially.
/// See [`growing`].
pub const GROWTH_RATIO: f64 = 10.0;
/// See [`growing`] (rad).
pub const GROWTH_FLOOR: f64 = 1e-2;

fn growing(out: &sim::RunOutput, window: [f64; 2]) -> Option<String> {
    let tr = &out.trace;
    let n = tr.dof();
    let q = 0.25 * (window[1] - window[0]);
    let (a0, a1, b0) = (window[0], window[0] + q, window[1] - q);
    let mut sa = vec![0.0; n];
    let mut sb = vec![0.0; n];
    let (mut na, mut nb) = (0usize, 0usize);
    for (k, t) in tr.t.iter().enumerate() {
        let e = tr.row(Signal::E, k);
        if *t >= a0 && *t < a1 {
            na += 1;
            sa.iter_mut().zip(e).for_each(|(s, x)| *s += x * x);
        } else if *t >= b0 {
            nb += 1;
            sb.iter_mut().zip(e).for_each(|(s, x)| *s += x * x);
        }
    }
    if na == 0 || nb == 0 {
        return None;
    }
    (0..n).find_map(|j| {
        let (ra, rb) = ((sa[j] / na as f64).sqrt(), (sb[j] / nb as f64).sqrt());
        (rb > GROWTH_RATIO * ra && rb > GROWTH_FLOOR).then(|| {
            format!(
                "|e| grows at the end: joint {} RMS {rb:.3e} rad over the last quarter of the window against {ra:.3e} over its first",
                j + 1
            )
        })
    })
}

/// The controller's and the plant's configurations of a run.
fn configs(
    v: &Variant,
    cond: Condition,
    law: Law,
    p: &[f64],
    setup: &RunSetup,
    ka: &[f64],
    centre: &[f64],
) -> (ScenarioConfig, ScenarioConfig) {
    let mut control = law.config(&v.control, v.robot, p);
    let mut plant = v.plant.clone();
    cond.apply(v.robot, &mut control, &mut plant, ka, centre);
    for c in [&mut control, &mut plant] {
        c.duration = setup.duration;
        c.output.metrics_window = [setup.window_start.min(setup.duration), setup.duration];
        c.output.trace_decimation = 10;
        c.output.approximation_samples = false;
        if let Some(t) = setup.period {
            let dt0 = c.integrator.dt;
            let k = (t / dt0).ceil().max(1.0);
            c.integrator.dt = t / k;
            c.integrator.controller_period = Some(t);
        }
    }
    if setup.delay > 0 {
        control.sensing = Some(SensingConfig {
            delay_samples: setup.delay as i64,
            ..SensingConfig::default()
        });
    }
    (control, plant)
}

/// The study's label of a run (robot / condition / law / scenario), for
/// error contexts.
fn label(v: &Variant, cond: Condition, law: Law) -> String {
    format!(
        "{} / {} / {} / scenario {}",
        v.robot.name(),
        cond.key(),
        law.key(),
        v.index
    )
}

/// The torque pulses of an impulsive condition: at each of
/// [`IMPULSE_TIMES`], for [`IMPULSE_WIDTH`] s, `τ_i += s_i P_i`, `P` the
/// robot's pulse (N·m) and `s_i` the sign of the control scenario's
/// reference `x_d,i − c_i` at the pulse's start (toward the nearer barrier;
/// +1 at the centre).
fn pulses(cs: &Scenario, robot: Robot, centre: &[f64]) -> Vec<PulseConfig> {
    let n = cs.dof();
    let amp = robot.pulse(n);
    IMPULSE_TIMES
        .iter()
        .map(|&t0| {
            let mut xd = vec![0.0; n];
            let (mut d1, mut d2) = (vec![0.0; n], vec![0.0; n]);
            cs.reference().eval_into(t0, &mut xd, &mut d1, &mut d2);
            let torque = amp
                .iter()
                .zip(xd.iter().zip(centre))
                .map(|(a, (x, c))| if x - c < 0.0 { -a } else { *a })
                .collect();
            PulseConfig {
                start: t0,
                width: IMPULSE_WIDTH,
                torque: PerJoint::Each(torque),
            }
        })
        .collect()
}

/// The validated control and plant scenarios of `law` with parameters `p`
/// on variant `v` under `cond` (`ka`, `centre` the robot's barrier): the
/// controller's (law, gains, nominal model, sensing delay) and the true
/// robot's (sampled payload and inertias, disturbance, the condition's
/// torque pulses), both with the variant's seed.
///
/// # Errors
/// If a configuration does not validate (a bug of the study's design).
#[allow(clippy::too_many_arguments)]
pub fn run_scenarios(
    v: &Variant,
    cond: Condition,
    law: Law,
    p: &[f64],
    setup: &RunSetup,
    ka: &[f64],
    centre: &[f64],
) -> Result<(Scenario, Scenario)> {
    let (control, mut plant) = configs(v, cond, law, p, setup, ka, centre);
    let what = || label(v, cond, law);
    let mut cs = Scenario::from_config(control, &v.dir, "study").with_context(what)?;
    cs.seed = v.seed;
    if cond.impulsive() {
        plant.disturbance.pulse = pulses(&cs, v.robot, centre);
    }
    let mut ps = Scenario::from_config(plant, &v.dir, "study-plant").with_context(what)?;
    ps.seed = v.seed;
    Ok((cs, ps))
}

/// One run on the single-run engine: `control`'s loop on `plant`'s plant
/// (`Simulation::new(control)?.with_plant(…)`).
fn run_single(control: &Scenario, plant: &Scenario) -> Result<RunOutput, SimError> {
    let p = Integrated::new(plant.plant(), control.dt())?;
    let mut sim = Simulation::new(control)?.with_plant(p)?;
    sim.run_to_end();
    Ok(sim.finish())
}

/// Runs `law` with parameters `p` on variant `v` under `cond` on the
/// single-run engine; `ka` and `centre` are the robot's barrier.
///
/// # Errors
/// If a configuration does not validate or the loop cannot be built (a
/// bug of the study's design, not an unstable run: those are measured).
#[allow(clippy::too_many_arguments)]
pub fn simulate(
    v: &Variant,
    cond: Condition,
    law: Law,
    p: &[f64],
    setup: &RunSetup,
    ka: &[f64],
    centre: &[f64],
) -> Result<RunMetrics> {
    let (cs, ps) = run_scenarios(v, cond, law, p, setup, ka, centre)?;
    let out = run_single(&cs, &ps).with_context(|| label(v, cond, law))?;
    Ok(measure(
        &out,
        [setup.window_start, setup.duration],
        robot_scale(v.robot),
    ))
}

/// Runs `law` with parameters `p` on every variant of `vs` under `cond` on
/// the batched engine, one [`RunMetrics`] per variant in order, equal to
/// [`simulate`]'s per variant (crates/experiments/tests/compare.rs checks
/// it): one `sim::batch::BatchSimulation::with_plants` over the runs'
/// control and plant scenarios, the runs that share a structure (the same
/// law on the same robot at the same rates: every run of an evaluation)
/// stepped in lockstep groups of `LANES`, those with a feature the batch
/// does not cover (`sim::batch::fallback_reason`: the actuator limits of
/// the limit and stress conditions, the sensing delay of the frontier) on
/// the single-run engine inside it. Runs that do not share a structure
/// (not made by the study today) run one at a time.
///
/// # Errors
/// As [`simulate`], for the first run that fails.
#[allow(clippy::too_many_arguments)]
pub fn simulate_batch(
    vs: &[Variant],
    cond: Condition,
    law: Law,
    p: &[f64],
    setup: &RunSetup,
    ka: &[f64],
    centre: &[f64],
) -> Result<Vec<RunMetrics>> {
    if vs.is_empty() {
        return Ok(Vec::new());
    }
    let (control, plants): (Vec<Scenario>, Vec<Scenario>) = vs
        .iter()
        .map(|v| run_scenarios(v, cond, law, p, setup, ka, centre))
        .collect::<Result<Vec<_>>>()?
        .into_iter()
        .unzip();
    let outs = match sim::batch::run_batch_with_plants(&control, &plants) {
        Ok(outs) => outs,
        Err(sim::batch::BatchError::Structure { .. }) => control
            .iter()
            .zip(&plants)
            .zip(vs)
            .map(|((cs, ps), v)| run_single(cs, ps).with_context(|| label(v, cond, law)))
            .collect::<Result<_>>()?,
        Err(e) => {
            let index = match &e {
                sim::batch::BatchError::Sim { index, .. } => *index,
                _ => 0,
            };
            return Err(e).with_context(|| label(&vs[index], cond, law));
        }
    };
    Ok(outs
        .iter()
        .zip(vs)
        .map(|(out, v)| {
            measure(
                out,
                [setup.window_start, setup.duration],
                robot_scale(v.robot),
            )
        })
        .collect())
}

/// A run whose min margin / `k_a` falls below this counts as lost in the
/// stability screen even when it completed and settled: some joint went
/// past its barrier by more than the barrier's own half-width (for the
/// study's barriers, well outside the joint's range), so it was not under
/// control whatever its steady error (the study of 19a02d1c counted a 2-link
/// backstepping + DCRBF run with min margin/k_a = −1.09, 283 violating
/// samples and a 2.9e5 N·m peak as stable).
pub const LOST_MARGIN: f64 = -1.0;

/// Errors above this (rad, mean over joints) count as diverged in the
/// stability screen even when the run completed.
fn robot_scale(_r: Robot) -> f64 {
    0.5
}

fn measure(out: &sim::RunOutput, window: [f64; 2], diverged: f64) -> RunMetrics {
    let m = &out.metrics;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let max = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let completed = out.outcome.is_completed();
    let rms_e = mean(&m.rms_e_window);
    let margin_ratio = m.barrier_proximity.min_margin_ratio;
    let unstable = if !completed {
        Some(format!("stopped: {:?}", out.outcome))
    } else if !rms_e.is_finite() || rms_e > diverged {
        Some(format!("diverged: mean RMS e {rms_e:.3e} rad"))
    } else if margin_ratio < LOST_MARGIN {
        Some(format!(
            "lost: a joint left its barrier by more than its half-width k_a (min margin/k_a = {margin_ratio:.3})"
        ))
    } else {
        growing(out, window)
    };
    RunMetrics {
        completed,
        outcome: format!("{:?}", out.outcome),
        unstable,
        rms_e,
        rms_e_transient: mean(&m.transient.rms_e),
        effort_g: m.effort.int_tau_minus_gravity2.unwrap_or(f64::NAN),
        effort_dot: m.effort.int_tau_dot2,
        peak_tau: max(&m.max_abs_tau),
        margin_ratio,
        near_barrier_s: m.barrier_proximity.near_barrier_s,
        violations: m.violations,
        saturated: m.actuator.as_ref().map_or(0.0, |a| a.saturated_fraction),
    }
}
