//! Running the study ([`run_study`]): per robot, the scenario sets
//! ([`crate::compare::scenarios::sample`]); every law tuned with the stats
//! crate's tuner on the training scenarios only ([`tune_law`]); every law ×
//! condition on the held-out scenarios; the Pareto sweep of each law's main
//! gain, the sampling-rate and delay frontier ([`frontier`]) and the
//! model-error sweep ([`model_error`]). Runs of one phase are spread over
//! rayon's pool; the tuner is sequential per law, and the laws are tuned in
//! parallel. The runs of one evaluation (one law at one point on a set of
//! scenarios) go to the engine of [`CompareOptions::engine`]: batched (the
//! default) in groups of [`LANES`], one rayon task per group
//! ([`simulate_batch`]), or one task per run on the single-run engine
//! ([`simulate`]); the metrics are the same.

use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use anyhow::{Context as _, Result};
use rayon::prelude::*;
use sim::config::PayloadConfig;
use stats::{Budget, Evaluation, Param, SearchSpace};

use crate::compare::design::{
    CompareOptions, Condition, KAPPA_HARD_MAX, KAPPA_HARD_MIN, Law, OMEGA_HARD_MAX, Robot, Sizes,
};
use crate::compare::results::{
    Cell, Frontier, ModelErrorCell, ParetoLaw, ParetoPoint, Study, Tuned,
};
use crate::compare::scenarios::{
    ScenarioSets, TrainingScenarios, Variant, sample, scale_inertials,
};
use crate::compare::simulate::{RunMetrics, RunSetup, objective, simulate, simulate_batch};
use crate::harness::Progress;
use crate::sweep::Engine;
use control::batch::LANES;

/// A robot's scenario sets and barrier.
pub(crate) struct RobotSetup {
    pub(crate) robot: Robot,
    pub(crate) sets: ScenarioSets,
    pub(crate) ka: Vec<f64>,
    pub(crate) centre: Vec<f64>,
    pub(crate) arm_mass: f64,
    /// The engine of every run ([`CompareOptions::engine`]).
    pub(crate) engine: Engine,
}

/// Loads `robot`'s base scenario and samples its sets.
pub(crate) fn robot_setup(
    opts: &CompareOptions,
    robot: Robot,
    urdf_dir: &Path,
) -> Result<RobotSetup> {
    let path = opts.models_dir.join(robot.base_file());
    let s =
        sim::Scenario::from_file(&path).with_context(|| format!("loading {}", path.display()))?;
    let sz = &opts.sizes;
    let sets = sample(
        robot,
        s.config(),
        s.base_dir(),
        opts.seed,
        sz.training,
        sz.held_out,
        urdf_dir,
    )?;
    Ok(RobotSetup {
        robot,
        sets,
        ka: s.ka().to_vec(),
        centre: s.barrier_centre().to_vec(),
        arm_mass: s.model().total_mass(),
        engine: opts.engine,
    })
}

struct Counter<'a> {
    n: AtomicU64,
    total: u64,
    phase: &'static str,
    progress: Option<Progress<'a>>,
}

impl Counter<'_> {
    /// `runs` more runs done (one progress call per run).
    fn tick(&self, runs: usize) {
        for _ in 0..runs {
            let k = self.n.fetch_add(1, Ordering::Relaxed) + 1;
            if let Some(p) = self.progress {
                p(self.phase, k, self.total);
            }
        }
    }
}

/// Runs `law` at `p` on `variants` under `cond` in parallel, on the
/// engine of `rs`: batched, one rayon task per group of [`LANES`]
/// consecutive variants; single, one task per variant. The counter ticks
/// once per run (a group's runs when the group ends), failed runs
/// included.
fn run_all(
    rs: &RobotSetup,
    variants: &[Variant],
    cond: Condition,
    law: Law,
    p: &[f64],
    setup: &RunSetup,
    counter: Option<&Counter<'_>>,
) -> Result<Vec<RunMetrics>> {
    let tick = |runs| {
        if let Some(c) = counter {
            c.tick(runs);
        }
    };
    match rs.engine {
        Engine::Single => variants
            .par_iter()
            .map(|v| {
                let r = simulate(v, cond, law, p, setup, &rs.ka, &rs.centre);
                tick(1);
                r
            })
            .collect(),
        Engine::Batched => {
            let groups: Vec<Vec<RunMetrics>> = variants
                .par_chunks(LANES)
                .map(|g| {
                    let r = simulate_batch(g, cond, law, p, setup, &rs.ka, &rs.centre);
                    tick(g.len());
                    r
                })
                .collect::<Result<_>>()?;
            Ok(groups.into_iter().flatten().collect())
        }
    }
}

/// The tuner's evaluation of one point: unstable if any training run is,
/// else the mean objective.
fn evaluate(runs: Result<Vec<RunMetrics>>) -> Evaluation {
    match runs {
        Err(e) => Evaluation::Unstable(format!("the scenario failed: {e:#}")),
        Ok(runs) => match runs.iter().find_map(|r| r.unstable.clone()) {
            Some(why) => Evaluation::Unstable(why),
            None => {
                let j = runs.iter().map(objective).sum::<f64>() / runs.len().max(1) as f64;
                if j.is_finite() {
                    Evaluation::Finite(j)
                } else {
                    Evaluation::Unstable("non-finite objective".into())
                }
            }
        },
    }
}

/// The tuner's settings for every law: `evaluations` distinct points,
/// up to 8 widenings, convergence when the simplex's spread of `J` is below
/// 0.1 % of the best (the objective's scenario-to-scenario noise is far
/// larger), a compass polish down to 2 % of the box's log width.
pub fn study_budget(evaluations: usize) -> Budget {
    Budget {
        max_widenings: 8,
        j_rel_tolerance: 1e-3,
        polish_step: 0.02,
        ..Budget::new(evaluations)
    }
}

/// The condition whose runs of the training scenarios must also pass the
/// stability screen for a point to be admissible in the tuning (its `J`
/// stays the nominal one). Without it the error-only objective drives every
/// law's gains onto the nominal sampled-stability wall: the study of
/// 19a02d1c with that tuning lost 30 of 30 held-out Panda runs near the
/// barrier for every iBLF, backstepping and adaptive law (joint 7 reached
/// its barrier within 40 ms, `T·λ_max(M⁻¹K)` past 2), while in a one-off
/// probe iBLF + DCRBF at `k2` × 2, `Q` × 30 and PD + gravity at gain × 4
/// passed near the barrier on every training scenario. The screen runs for every point whose
/// nominal `J` is below the best admissible `J` so far (only such a point
/// can be chosen; a worse one keeps its nominal evaluation), so the chosen
/// point has always passed it and its cost is a fraction of a second
/// evaluation per point.
pub const ROBUST_SCREEN: Condition = Condition::NearBarrier;

/// Tunes `law` on the training scenarios (the only scenarios this function
/// can be given), nominal condition, `budget` evaluations; `space`
/// overrides [`Law::space`] (the model-error sweep's `ω`).
///
/// # Errors
/// If the tuner fails (every point unstable, bad space).
#[allow(clippy::too_many_arguments)]
fn tune_law(
    rs: &RobotSetup,
    training: &TrainingScenarios,
    law: Law,
    budget: usize,
    setup: &RunSetup,
    fixed: &[f64],
    counter: Option<&Counter<'_>>,
    edit: &(dyn Fn(&Variant) -> Variant + Sync),
) -> Result<Tuned> {
    let spec = law.space();
    let tuned_dims = spec.len() - fixed.len();
    let params: Vec<Param> = spec[..tuned_dims]
        .iter()
        .map(|(name, lo, hi, _)| {
            let p = Param::new(*name, *lo, *hi);
            match *name {
                "kappa" => p.with_hard_lo(KAPPA_HARD_MIN).with_hard_hi(KAPPA_HARD_MAX),
                // sim bounds K_p = ω² by MAX_PD_GAIN (1e8)
                "omega" => p.with_hard_lo(lo * 1e-3).with_hard_hi(OMEGA_HARD_MAX),
                _ => p.with_hard_lo(lo * 1e-3),
            }
        })
        .collect();
    let start: Vec<f64> = spec[..tuned_dims].iter().map(|s| s.3).collect();
    let space = SearchSpace::new(params);
    let variants: Vec<Variant> = training.variants().iter().map(edit).collect();
    // the best admissible J so far: only a point that would improve on it
    // can be chosen, so only such a point needs the robust screen
    let mut best_admissible = f64::INFINITY;
    let report = stats::tune(&space, study_budget(budget), Some(&start), |p| {
        let mut full = p.to_vec();
        full.extend_from_slice(fixed);
        let run = |cond| evaluate(run_all(rs, &variants, cond, law, &full, setup, counter));
        match run(Condition::Nominal) {
            // admissible only if the same gains also pass the screen with
            // the references moved within 5 % of k_a (`ROBUST_SCREEN`)
            Evaluation::Finite(j) if j < best_admissible => match run(ROBUST_SCREEN) {
                Evaluation::Finite(_) => {
                    best_admissible = j;
                    Evaluation::Finite(j)
                }
                Evaluation::Unstable(why) => {
                    Evaluation::Unstable(format!("{}: {why}", ROBUST_SCREEN.name()))
                }
            },
            other => other,
        }
    })
    .with_context(|| format!("{}: tuning {}", rs.robot.name(), law.name()))?;
    let mut best = report.best.clone();
    best.extend_from_slice(fixed);
    Ok(Tuned {
        robot: rs.robot,
        law,
        names: spec.iter().map(|s| s.0.to_owned()).collect(),
        best,
        j: report.best_j,
        evaluations: report.evaluations,
        unstable: report.unstable,
        widenings: report
            .widenings
            .iter()
            .map(|w| format!("{} {:?}: {:.4} → {:.4}", w.param, w.side, w.from, w.to))
            .collect(),
        on_edge: report
            .on_edge
            .iter()
            .map(|e| {
                let why = if e.hard {
                    format!(
                        " (hard limit: {})",
                        law.hard_limit_reason(&e.param, e.side == stats::Side::Lower)
                    )
                } else {
                    " (soft edge: not bracketed within the budget)".to_owned()
                };
                format!("{} {:?} at {:.4}{why}", e.param, e.side, e.edge)
            })
            .collect(),
        soft_edges: report.on_edge.iter().filter(|e| !e.hard).count(),
        final_box: report.final_box,
    })
}

fn setup(opts: &CompareOptions, r: Robot) -> RunSetup {
    RunSetup {
        duration: opts.sizes.duration(r),
        window_start: opts.window_start,
        period: None,
        delay: 0,
    }
}

/// Whether every run passes: completed, stable, inside the barrier.
fn passes(runs: &Result<Vec<RunMetrics>>) -> bool {
    runs.as_ref()
        .is_ok_and(|v| v.iter().all(|r| r.unstable.is_none() && r.violations == 0))
}

/// The largest `k` in `[lo, hi]` with `ok(k)`, by bisection assuming `ok`
/// is monotone (true up to a threshold); `None` if `ok(lo)` is false;
/// `steps` bounds the evaluations after the two ends.
fn bisect(lo: usize, hi: usize, steps: usize, ok: impl Fn(usize) -> bool) -> Option<usize> {
    if !ok(lo) {
        return None;
    }
    if ok(hi) {
        return Some(hi);
    }
    let (mut a, mut b) = (lo, hi);
    for _ in 0..steps {
        if b - a <= 1 {
            break;
        }
        let m = (a + b) / 2;
        if ok(m) {
            a = m;
        } else {
            b = m;
        }
    }
    Some(a)
}

/// Scenarios of the frontier per law: the first ones that pass at the
/// base period without delay.
pub const FRONTIER_SCENARIOS: usize = 2;

/// The frontier of `law` at its base (shipped) gains [`Law::base_point`]
/// (module docs of [`Frontier`]): of `candidates`, the first
/// [`FRONTIER_SCENARIOS`] that pass at the base period and no delay are
/// the frontier's scenarios; the largest period in 0.5–10 ms and the
/// largest delay (samples) at which every one of them still passes.
fn frontier(
    rs: &RobotSetup,
    candidates: &[Variant],
    law: Law,
    base: &RunSetup,
    steps: usize,
    counter: &Counter<'_>,
) -> Frontier {
    let p = law.base_point();
    let mut chosen: Vec<Variant> = Vec::new();
    let mut failed_at_base = Vec::new();
    for v in candidates {
        if chosen.len() >= FRONTIER_SCENARIOS {
            break;
        }
        let one = std::slice::from_ref(v);
        if passes(&run_all(
            rs,
            one,
            Condition::Nominal,
            law,
            &p,
            base,
            Some(counter),
        )) {
            chosen.push(v.clone());
        } else {
            failed_at_base.push(v.index);
        }
    }
    let scenarios: Vec<usize> = chosen.iter().map(|v| v.index).collect();
    let (period, delay) = if chosen.is_empty() {
        (None, None)
    } else {
        let period = bisect(1, 20, steps, |k| {
            let s = RunSetup {
                period: Some(0.5e-3 * k as f64),
                ..*base
            };
            passes(&run_all(
                rs,
                &chosen,
                Condition::Nominal,
                law,
                &p,
                &s,
                Some(counter),
            ))
        });
        let delay = bisect(0, 64, steps, |d| {
            let s = RunSetup { delay: d, ..*base };
            passes(&run_all(
                rs,
                &chosen,
                Condition::Nominal,
                law,
                &p,
                &s,
                Some(counter),
            ))
        });
        (period, delay)
    };
    Frontier {
        robot: rs.robot,
        law,
        params: p,
        scenarios,
        failed_at_base,
        max_period_ms: period.map(|k| 0.5 * k as f64),
        max_delay: delay,
    }
}

/// A variant whose plant has an extra payload `frac ×` the arm's mass
/// `arm_mass` (kg) at the tool and every link's mass and inertia times
/// `inertia` (the scaled URDF written into `urdf_dir`); the controller's
/// configuration is unchanged.
///
/// # Errors
/// If the variant's URDF cannot be read or scaled, or the scaled one
/// cannot be written.
pub fn model_error_variant(
    v: &Variant,
    frac: f64,
    inertia: f64,
    arm_mass: f64,
    urdf_dir: &Path,
) -> Result<Variant> {
    let mut v = v.clone();
    if frac > 0.0 {
        v.plant.robot.payloads.push(PayloadConfig {
            link: v.robot.tool_link().into(),
            mass: frac * arm_mass,
            com: [0.0; 3],
        });
    }
    if inertia != 1.0 {
        let src = v.dir.join(&v.plant.robot.urdf);
        let text =
            std::fs::read_to_string(&src).with_context(|| format!("reading {}", src.display()))?;
        let k = text.matches("<inertial").count();
        let (scaled, _) = scale_inertials(&text, &vec![inertia; k], &vec![inertia; k])
            .map_err(|m| anyhow::anyhow!("{}: {m}", src.display()))?;
        let path = urdf_dir.join(format!(
            "{}-held-out-{}-inertia-{inertia}.urdf",
            v.robot.name(),
            v.index
        ));
        std::fs::write(&path, scaled).with_context(|| format!("writing {}", path.display()))?;
        v.plant.robot.urdf = path.display().to_string();
    }
    Ok(v)
}

/// Training scenarios computed torque's `ω` is retuned on at each
/// model-error point (the first ones).
pub const CT_RETUNE_SCENARIOS: usize = 5;

/// The model-error sweep of one robot: every law at its tuned point,
/// computed torque (and computed torque + integral) with `ω` retuned on
/// the training scenarios with the same plant error.
#[allow(clippy::too_many_arguments)]
fn model_error(
    rs: &RobotSetup,
    tuned: &[Tuned],
    laws: &[Law],
    sizes: &Sizes,
    base: &RunSetup,
    urdf_dir: &Path,
    counter: &Counter<'_>,
) -> Result<Vec<ModelErrorCell>> {
    let held: Vec<Variant> =
        rs.sets.held_out()[..sizes.sweep_scenarios.min(rs.sets.held_out().len())].to_vec();
    let mut out = Vec::new();
    for &(frac, inertia) in &sizes.model_error_points {
        let dir = urdf_dir.join(format!("model-error-{frac}-{inertia}"));
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let vs: Vec<Variant> = held
            .iter()
            .map(|v| model_error_variant(v, frac, inertia, rs.arm_mass, &dir))
            .collect::<Result<_>>()?;
        let training = rs.sets.training().first(CT_RETUNE_SCENARIOS);
        let train_dir = dir.join("training");
        std::fs::create_dir_all(&train_dir)
            .with_context(|| format!("creating {}", train_dir.display()))?;
        let edit = |v: &Variant| {
            model_error_variant(v, frac, inertia, rs.arm_mass, &train_dir)
                .unwrap_or_else(|_| v.clone())
        };
        for &law in laws.iter().filter(|l| l.runs_on(rs.robot)) {
            let Some(t) = tuned.iter().find(|t| t.robot == rs.robot && t.law == law) else {
                continue;
            };
            let params = if law == Law::ComputedTorque {
                match tune_law(
                    rs,
                    &training,
                    law,
                    sizes.ct_budget,
                    base,
                    &[],
                    Some(counter),
                    &edit,
                ) {
                    Ok(t) => t.best,
                    Err(_) => t.best.clone(),
                }
            } else {
                t.best.clone()
            };
            let runs = run_all(
                rs,
                &vs,
                Condition::Nominal,
                law,
                &params,
                base,
                Some(counter),
            )?;
            out.push(ModelErrorCell {
                robot: rs.robot,
                payload: frac,
                inertia,
                law,
                params,
                runs,
            });
        }
    }
    Ok(out)
}

/// The Pareto sweep of `law` around its tuned point in `cond`.
fn pareto(
    rs: &RobotSetup,
    variants: &[Variant],
    cond: Condition,
    t: &Tuned,
    factors: &[f64],
    base: &RunSetup,
    counter: &Counter<'_>,
) -> ParetoLaw {
    let mut points = Vec::new();
    for &f in factors {
        let mut p = t.best.clone();
        p[0] *= f;
        // a gain the simulator refuses (computed torque's K_p = ω² ≤ 1e6)
        // is a point that cannot be run: drawn as unstable
        let runs = run_all(rs, variants, cond, t.law, &p, base, Some(counter)).unwrap_or_default();
        let unstable = runs.is_empty() || runs.iter().any(|r| r.unstable.is_some());
        let k = runs.len().max(1) as f64;
        let (e, w) = if unstable {
            (f64::NAN, f64::NAN)
        } else {
            (
                runs.iter().map(objective).sum::<f64>() / k,
                runs.iter().map(|r| r.effort_g).sum::<f64>() / k,
            )
        };
        points.push(ParetoPoint {
            factor: f,
            error: e,
            effort: w,
            unstable,
        });
    }
    ParetoLaw {
        robot: rs.robot,
        condition: cond,
        law: t.law,
        points,
        front: Vec::new(),
        hypervolume: f64::NAN,
    }
}

/// Runs the study (no files but the plants' URDFs in `urdf_dir`).
/// `progress` is called as `(phase, runs done, runs in the phase)`.
///
/// # Errors
/// If a base scenario cannot be read, a scenario set cannot be sampled, a
/// study scenario does not validate, or a tuning fails.
pub fn run_study(
    opts: &CompareOptions,
    urdf_dir: &Path,
    progress: Option<Progress<'_>>,
) -> Result<Study> {
    let t0 = Instant::now();
    let sz = &opts.sizes;
    let mut study = Study {
        sizes: sz.clone(),
        window_start: opts.window_start,
        tost_margin: opts.tost_margin,
        seed: opts.seed,
        distributions: Vec::new(),
        tuned: Vec::new(),
        cells: Vec::new(),
        pareto: Vec::new(),
        frontier: Vec::new(),
        model_error: Vec::new(),
        runs: 0,
        wall_s: 0.0,
        threads: rayon::current_num_threads(),
    };
    let mut total_runs = 0u64;
    for &robot in &opts.robots {
        let rs = robot_setup(opts, robot, urdf_dir)?;
        study
            .distributions
            .push((robot, rs.sets.distribution.clone()));
        let base = setup(opts, robot);
        let laws: Vec<Law> = opts
            .laws
            .iter()
            .copied()
            .filter(|l| l.runs_on(robot))
            .collect();
        // 1. tuning (training scenarios only)
        let training = rs.sets.training();
        let c = Counter {
            n: AtomicU64::new(0),
            total: (2 * laws.len() * sz.budget * sz.training) as u64,
            phase: "tuning (at most)",
            progress,
        };
        let same = |v: &Variant| v.clone();
        let tuned: Vec<Tuned> = laws
            .par_iter()
            .map(|&l| tune_law(&rs, &training, l, sz.budget, &base, &[], Some(&c), &same))
            .collect::<Result<_>>()?;
        total_runs += c.n.load(Ordering::Relaxed);
        // 2. held-out cells
        let held = rs.sets.held_out();
        let c = Counter {
            n: AtomicU64::new(0),
            total: (laws.len() * opts.conditions.len() * held.len()) as u64,
            phase: "held-out",
            progress,
        };
        for &cond in &opts.conditions {
            for t in &tuned {
                let runs = run_all(&rs, held, cond, t.law, &t.best, &base, Some(&c))?;
                study.cells.push(Cell {
                    robot,
                    condition: cond,
                    law: t.law,
                    runs,
                });
            }
        }
        total_runs += c.n.load(Ordering::Relaxed);
        if opts.sweeps {
            let sweep = &held[..sz.sweep_scenarios.min(held.len())];
            // 3. Pareto fronts (Sizes::pareto_conditions)
            let pc: Vec<Condition> = opts
                .conditions
                .iter()
                .copied()
                .filter(|c| sz.pareto_conditions.contains(c))
                .collect();
            let c = Counter {
                n: AtomicU64::new(0),
                total: (pc.len() * tuned.len() * sz.pareto_factors.len() * sweep.len()) as u64,
                phase: "pareto",
                progress,
            };
            for &cond in &pc {
                for t in &tuned {
                    study
                        .pareto
                        .push(pareto(&rs, sweep, cond, t, &sz.pareto_factors, &base, &c));
                }
            }
            total_runs += c.n.load(Ordering::Relaxed);
            // 4. frontier (base gains, scenarios passing at the base period)
            let c = Counter {
                n: AtomicU64::new(0),
                total: (tuned.len()
                    * (sweep.len() + FRONTIER_SCENARIOS * 2 * (sz.frontier_steps + 2)))
                    as u64,
                phase: "frontier (at most)",
                progress,
            };
            let fronts: Vec<Frontier> = tuned
                .par_iter()
                .map(|t| frontier(&rs, sweep, t.law, &base, sz.frontier_steps, &c))
                .collect();
            total_runs += c.n.load(Ordering::Relaxed);
            study.frontier.extend(fronts);
            // 5. model error
            let points = sz.model_error_points.len();
            let c = Counter {
                n: AtomicU64::new(0),
                total: (points
                    * (laws.len() * sz.sweep_scenarios.min(held.len())
                        + sz.ct_budget * CT_RETUNE_SCENARIOS.min(sz.training)))
                    as u64,
                phase: "model error (at most)",
                progress,
            };
            let me_laws: Vec<Law> = laws.clone();
            study
                .model_error
                .extend(model_error(&rs, &tuned, &me_laws, sz, &base, urdf_dir, &c)?);
            total_runs += c.n.load(Ordering::Relaxed);
        }
        study.tuned.extend(tuned);
    }
    crate::compare::analysis::fill_pareto(&mut study.pareto);
    study.runs = total_runs;
    study.wall_s = t0.elapsed().as_secs_f64();
    Ok(study)
}
