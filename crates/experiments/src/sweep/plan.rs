//! A sweep as a plan and its runs: [`SweepPlan`] turns a scenario, its
//! varied keys and a seed range into the canonical run list, and
//! [`SweepPlan::run`] / [`SweepPlan::run_batch`] execute any part of it. One
//! plan serves every backend: the rayon loop of [`crate::sweep::sweep`], a
//! Ray task (the Python package ships the plan's [`PlanSpec`] as JSON and a
//! list of run indices to a worker) and a resumed sweep (its journal,
//! [`crate::sweep::journal`], names runs by index).
//!
//! **Run list.** Run `i` of a plan with `S` seeds per combination is
//! combination `i / S` with seed `first_seed + i % S`; combination `c`
//! indexes the varied values in mixed radix, first `vary` slowest (the order
//! of [`crate::sweep::vary::combinations`]). This order is canonical: every
//! output lists runs in it, whatever order they finished in. The count
//! `combinations × seeds` is computed with overflow checks and compared with
//! the limit ([`sim::limits::sweep_runs`]) before any scenario is built; the
//! list itself is never materialised.
//!
//! **Determinism.** A run's record depends only on (scenario text, varied
//! values, seed, duration): the plan builds the combination's scenario from
//! the same TOML document on every machine, and nothing of the backend, the
//! batch or the worker enters the simulation. The one field that is not a
//! result is [`crate::sweep::types::RunMetrics::real_time_factor`], a timing.
//!
//! **Memory.** A run keeps its metrics only; its trace is freed when the
//! metrics are taken. A plan holds one lazily built scenario per
//! combination (a pointer each until built).

use anyhow::{Context as _, bail};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use crate::sweep::types::{Engine, RunMetrics, RunRecord, Status, SweepOptions};
use crate::sweep::vary::{Segment, Vary, label, parse_vary, set};

/// Everything a plan is made of, self-contained (the scenario's text, not
/// its path), so that it can be sent to another process or machine as JSON.
/// Relative paths inside the scenario (the URDF) resolve against `base_dir`,
/// which must hold the same files wherever the plan runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanSpec {
    /// The scenario file's text (TOML, docs/scenario-format.md).
    pub scenario_text: String,
    /// The scenario's name in messages and provenance (its path as given).
    pub source: String,
    /// Directory relative paths in the scenario resolve against.
    pub base_dir: PathBuf,
    /// Seeds per value combination (≥ 1).
    pub seeds: u64,
    /// First seed; default the scenario's `seed` (of combination 0).
    pub first_seed: Option<u64>,
    /// `key=v1,v2,…` options (see [`SweepOptions::vary`]).
    pub vary: Vec<String>,
    /// The scenario's `duration` (s) replaced in every run.
    pub duration: Option<f64>,
    /// Largest number of runs accepted (see [`SweepOptions::max_runs`]).
    pub max_runs: u64,
    /// The engine of [`SweepPlan::run_batch`] (see [`SweepOptions::engine`];
    /// absent in JSON: batched). Not part of the hash: the records do not
    /// depend on it.
    #[serde(default)]
    pub engine: Engine,
}

impl PlanSpec {
    /// The spec of a sweep's options: reads the scenario file (bounded by
    /// [`sim::limits::MAX_SCENARIO_BYTES`]); its directory is the base.
    ///
    /// # Errors
    /// An unreadable or oversized scenario file.
    ///
    /// The base directory is made absolute (against the current directory).
    pub fn from_options(args: &SweepOptions) -> anyhow::Result<Self> {
        let text = sim::limits::read_scenario_text(&args.scenario, sim::limits::MAX_SCENARIO_BYTES)
            .map_err(|e| anyhow::anyhow!("{e}"))?;
        let base_dir = args
            .scenario
            .parent()
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        // Absolute, so that a worker in another directory (a Ray worker)
        // resolves the URDF to the same file.
        let base_dir = std::path::absolute(&base_dir).unwrap_or(base_dir);
        Ok(Self {
            scenario_text: text,
            source: args.scenario.display().to_string(),
            base_dir,
            seeds: args.seeds,
            first_seed: args.first_seed,
            vary: args.vary.clone(),
            duration: args.duration,
            max_runs: args.max_runs,
            engine: args.engine,
        })
    }
}

/// A validated, counted sweep: its varied keys, its run list (implicit,
/// see the module docs) and one lazily built scenario per combination.
#[derive(Debug)]
pub struct SweepPlan {
    spec: PlanSpec,
    doc: toml::Value,
    varies: Vec<Vary>,
    combinations: usize,
    total: u64,
    first_seed: u64,
    name: String,
    joints: Vec<String>,
    hash: String,
    scenarios: Vec<OnceLock<Box<sim::Scenario>>>,
}

impl SweepPlan {
    /// Parses the spec, counts the runs (refusing more than
    /// `spec.max_runs`, and a seed range past `u64::MAX`) and validates
    /// combination 0 (for the name, the joints and the default first
    /// seed). Nothing runs.
    ///
    /// # Errors
    /// `seeds = 0`, a TOML syntax error, a bad `vary`, too many runs, a seed
    /// overflow, an invalid combination 0.
    pub fn new(spec: PlanSpec) -> anyhow::Result<Self> {
        if spec.seeds == 0 {
            bail!("--seeds must be at least 1");
        }
        let mut doc: toml::Value = toml::from_str(&spec.scenario_text)
            .with_context(|| format!("{}: TOML syntax error", spec.source))?;
        if let Some(d) = spec.duration {
            set(
                &mut doc,
                "duration",
                &[Segment::Key("duration".into())],
                toml::Value::Float(d),
            )?;
        }
        // Output only: the sweep writes no Fig. 6 analysis.
        if let Some(t) = doc.get_mut("output").and_then(toml::Value::as_table_mut) {
            // Either spelling (the old key is an alias) would clash with the other.
            t.remove("fig6_samples");
            t.insert("approximation_samples".into(), toml::Value::Boolean(false));
        }
        let varies: Vec<Vary> = spec
            .vary
            .iter()
            .map(|v| parse_vary(v, &doc))
            .collect::<anyhow::Result<_>>()?;
        // Refuse a sweep too large to run before building any scenario.
        let n_combos = varies
            .iter()
            .try_fold(1u64, |a, v| a.checked_mul(v.values.len() as u64))
            .unwrap_or(u64::MAX);
        let total = sim::limits::sweep_runs(n_combos, spec.seeds, spec.max_runs)?;
        let combinations = usize::try_from(n_combos)
            .with_context(|| format!("{n_combos} value combinations do not fit this machine"))?;
        let mut plan = Self {
            doc,
            varies,
            combinations,
            total,
            first_seed: 0,
            name: String::new(),
            joints: Vec::new(),
            hash: String::new(),
            scenarios: (0..combinations).map(|_| OnceLock::new()).collect(),
            spec,
        };
        let s0 = plan.scenario(0)?;
        let (first, name, joints) = (
            plan.spec.first_seed.unwrap_or(s0.seed),
            s0.name().to_string(),
            s0.joint_names(),
        );
        sim::limits::seed_range(first, plan.spec.seeds)?;
        plan.first_seed = first;
        plan.name = name;
        plan.joints = joints;
        plan.hash = plan.compute_hash();
        Ok(plan)
    }

    /// Builds (and keeps) every combination's scenario, so that an invalid
    /// one stops the sweep before anything runs, with the scenario
    /// parser's message.
    ///
    /// # Errors
    /// The first invalid combination, named by its values.
    pub fn validate_all(&self) -> anyhow::Result<()> {
        (0..self.combinations).try_for_each(|c| self.scenario(c).map(drop))
    }

    /// The spec this plan was made from.
    pub fn spec(&self) -> &PlanSpec {
        &self.spec
    }

    /// The parsed `vary` options.
    pub fn varies(&self) -> &[Vary] {
        &self.varies
    }

    /// Number of value combinations (1 when nothing is varied).
    pub fn combinations(&self) -> usize {
        self.combinations
    }

    /// Number of runs, `combinations × seeds`.
    pub fn total(&self) -> u64 {
        self.total
    }

    /// Seeds per combination.
    pub fn seeds(&self) -> u64 {
        self.spec.seeds
    }

    /// The first seed of every combination.
    pub fn first_seed(&self) -> u64 {
        self.first_seed
    }

    /// The scenario's name (of combination 0).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Joint names, model order (of combination 0).
    pub fn joints(&self) -> &[String] {
        &self.joints
    }

    /// `fnv1a64:<16 hex digits>` of what determines the runs' results: the
    /// scenario text, the varied keys and their typed values, seeds, first
    /// seed, duration and the neurobarrier version (not the URDF's
    /// contents, not `max_runs`, not the source path). A journal written
    /// under another hash is refused on resume.
    pub fn hash(&self) -> &str {
        &self.hash
    }

    fn compute_hash(&self) -> String {
        let canonical = serde_json::json!({
            "format": 1,
            "version": env!("CARGO_PKG_VERSION"),
            "scenario_text": self.spec.scenario_text,
            "vary": self.varies.iter().map(|v| serde_json::json!({
                "key": v.key,
                "values": v.values.iter().map(ToString::to_string).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "seeds": self.spec.seeds,
            "first_seed": self.first_seed,
            "duration": self.spec.duration.map(|d| format!("{d:?}")),
        })
        .to_string();
        // FNV-1a, 64 bit: stable across platforms and Rust versions.
        let h = canonical.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
        });
        format!("fnv1a64:{h:016x}")
    }

    /// The default output folder, `out/sweep/<scenario name>`.
    pub fn default_out(&self) -> PathBuf {
        PathBuf::from("out/sweep").join(&self.name)
    }

    /// The value indices of combination `c` (entry `k` indexes
    /// `varies()[k].values`), first `vary` slowest.
    pub fn combo_values(&self, c: usize) -> Vec<usize> {
        let mut rest = c;
        let mut idx = vec![0; self.varies.len()];
        for (k, v) in self.varies.iter().enumerate().rev() {
            idx[k] = rest % v.values.len();
            rest /= v.values.len();
        }
        idx
    }

    /// `key = value, …` of combination `c` (or `no varied key`).
    pub fn describe_combo(&self, c: usize) -> String {
        if self.varies.is_empty() {
            return "no varied key".into();
        }
        self.varies
            .iter()
            .zip(self.combo_values(c))
            .map(|(v, i)| format!("{} = {}", v.key, label(&v.values[i])))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// `(combination, seed)` of run `index`, or `None` past the end.
    pub fn run_at(&self, index: u64) -> Option<(usize, u64)> {
        (index < self.total).then(|| {
            (
                (index / self.spec.seeds) as usize,
                self.first_seed + index % self.spec.seeds,
            )
        })
    }

    /// The run index of `(combination, seed)`, or `None` if it is not in
    /// this plan.
    pub fn index_of(&self, combo: usize, seed: u64) -> Option<u64> {
        let off = seed.checked_sub(self.first_seed)?;
        (combo < self.combinations && off < self.spec.seeds)
            .then(|| combo as u64 * self.spec.seeds + off)
    }

    /// Combination `c`'s validated scenario (built on first use, then kept).
    ///
    /// # Errors
    /// The scenario parser's message, with the combination's values.
    pub fn scenario(&self, c: usize) -> anyhow::Result<&sim::Scenario> {
        let cell = self
            .scenarios
            .get(c)
            .with_context(|| format!("combination {c} is not in this sweep"))?;
        if let Some(s) = cell.get() {
            return Ok(s);
        }
        let mut d = self.doc.clone();
        for (v, i) in self.varies.iter().zip(self.combo_values(c)) {
            set(&mut d, &v.key, &v.path, v.values[i].clone())?;
        }
        let s = sim::Scenario::from_toml_value(d, &self.spec.base_dir, &self.spec.source)
            .with_context(|| format!("the scenario with {} is invalid", self.describe_combo(c)))?;
        // Another thread may have built it meanwhile: the values are equal.
        Ok(cell.get_or_init(|| Box::new(s)))
    }

    /// Runs run `index` (never panics out: a failed or panicking run is a
    /// record with its outcome).
    ///
    /// # Errors
    /// An index past the end, or a combination whose scenario is invalid
    /// (impossible after [`SweepPlan::validate_all`]).
    pub fn run(&self, index: u64) -> anyhow::Result<RunRecord> {
        let (c, seed) = self
            .run_at(index)
            .with_context(|| format!("run {index} is not in this sweep of {} runs", self.total))?;
        Ok(run_one(self.scenario(c)?, c, seed))
    }

    /// Runs the given runs and returns their records in the given order:
    /// with [`Engine::Single`] one after the other ([`SweepPlan::run`]);
    /// with [`Engine::Batched`] (the default) the runs that share a
    /// [`sim::batch::Structure`] go through [`sim::batch::BatchSimulation`]
    /// together (lockstep groups of [`control::batch::LANES`]), the others
    /// one at a time. The records are the same either way (`real_time_factor`
    /// is the run's share of its group's time); a batch that cannot be set
    /// up or that panics is rerun one run at a time, so that each run gets
    /// its own record.
    ///
    /// # Errors
    /// As [`SweepPlan::run`], for the first index that fails.
    pub fn run_batch(&self, indices: &[u64]) -> anyhow::Result<Vec<RunRecord>> {
        match self.spec.engine {
            Engine::Single => indices.iter().map(|&i| self.run(i)).collect(),
            Engine::Batched => self.run_batched(indices),
        }
    }

    fn run_batched(&self, indices: &[u64]) -> anyhow::Result<Vec<RunRecord>> {
        let mut runs = Vec::with_capacity(indices.len());
        for &index in indices {
            let (c, seed) = self.run_at(index).with_context(|| {
                format!("run {index} is not in this sweep of {} runs", self.total)
            })?;
            let mut s = self.scenario(c)?.clone();
            s.seed = seed;
            runs.push((c, seed, s));
        }
        // the runs by structure, in order of first appearance; `None`: alone
        let mut groups: Vec<(Option<sim::batch::Structure>, Vec<usize>)> = Vec::new();
        for (pos, (_, _, s)) in runs.iter().enumerate() {
            let key = sim::batch::Structure::of(s).ok().flatten();
            match groups.iter_mut().find(|(k, _)| key.is_some() && *k == key) {
                Some((_, members)) => members.push(pos),
                None => groups.push((key, vec![pos])),
            }
        }
        let mut records: Vec<Option<RunRecord>> = vec![None; runs.len()];
        for (key, members) in groups {
            let batch: Vec<sim::Scenario> = members.iter().map(|&p| runs[p].2.clone()).collect();
            let outs = key.and_then(|_| {
                std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    sim::batch::run_batch(&batch)
                }))
                .ok()
                .and_then(Result::ok)
            });
            for (k, &p) in members.iter().enumerate() {
                let (c, seed, s) = &runs[p];
                records[p] = Some(match &outs {
                    Some(outs) => record(*c, *seed, Ok(Ok(&outs[k]))),
                    None => run_one(s, *c, *seed),
                });
            }
        }
        Ok(records.into_iter().flatten().collect())
    }
}

/// One simulation on the single-run engine; never panics out, never
/// returns an error.
fn run_one(s: &sim::Scenario, combo: usize, seed: u64) -> RunRecord {
    let mut s = s.clone();
    s.seed = seed;
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        sim::run(&s).map_err(|e| e.to_string())
    }));
    match result {
        Ok(Ok(out)) => record(combo, seed, Ok(Ok(&out))),
        Ok(Err(e)) => record(combo, seed, Ok(Err(e))),
        Err(p) => record(combo, seed, Err(p)),
    }
}

/// The record of a run's output, setup error or panic.
fn record(
    combo: usize,
    seed: u64,
    result: Result<Result<&sim::RunOutput, String>, Box<dyn std::any::Any + Send>>,
) -> RunRecord {
    let (status, message, metrics) = match result {
        Ok(Ok(out)) => {
            let m = &out.metrics;
            // An empty window (a run shorter than its start) has no error figures.
            let window = |v: &[f64]| {
                if m.samples_window == 0 {
                    vec![f64::NAN; v.len()]
                } else {
                    v.to_vec()
                }
            };
            let metrics = RunMetrics {
                rms_e_window: window(&m.rms_e_window),
                max_abs_e_window: window(&m.max_abs_e_window),
                violations: m.violations,
                min_barrier_margin: m.min_barrier_margin.clone(),
                real_time_factor: m.real_time_factor,
            };
            if out.outcome.is_completed() {
                // Absent statistics are empty cells; the reason goes here.
                (Status::Completed, m.absent.join("; "), Some(metrics))
            } else {
                (Status::Stopped, format!("{:?}", out.outcome), Some(metrics))
            }
        }
        Ok(Err(e)) => (Status::Failed, e, None),
        Err(p) => {
            let msg = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "panic".into());
            (Status::Failed, format!("panicked: {msg}"), None)
        }
    };
    RunRecord {
        combo,
        seed,
        status,
        message,
        metrics,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(vary: &[&str], seeds: u64) -> PlanSpec {
        let path = crate::harness::models_dir().join("xia2019-2link/paper-dcrbf.toml");
        PlanSpec::from_options(&SweepOptions {
            scenario: path,
            seeds,
            first_seed: Some(100),
            vary: vary.iter().map(|s| s.to_string()).collect(),
            duration: Some(0.2),
            out: None,
            max_runs: 1000,
            engine: Engine::Batched,
        })
        .unwrap()
    }

    #[test]
    fn run_list_is_combination_major_then_seed() {
        let p =
            SweepPlan::new(spec(&["disturbance.noise_sigma=0,0.1,0.2", "seed=1,2"], 4)).unwrap();
        assert_eq!((p.combinations(), p.total()), (6, 24));
        // Same order as sweep_vary::combinations (first key slowest).
        let all = crate::sweep::vary::combinations(p.varies());
        for (c, v) in all.iter().enumerate() {
            assert_eq!(&p.combo_values(c), v);
        }
        assert_eq!(p.run_at(0), Some((0, 100)));
        assert_eq!(p.run_at(5), Some((1, 101)));
        assert_eq!(p.run_at(23), Some((5, 103)));
        assert_eq!(p.run_at(24), None);
        for i in 0..24 {
            let (c, s) = p.run_at(i).unwrap();
            assert_eq!(p.index_of(c, s), Some(i));
        }
        assert_eq!(p.index_of(0, 99), None);
        assert_eq!(p.index_of(0, 104), None);
        assert_eq!(p.index_of(6, 100), None);
        assert!(p.run(24).is_err());
    }

    #[test]
    fn hash_follows_the_results_inputs_only() {
        let a = SweepPlan::new(spec(&["disturbance.noise_sigma=0,0.1"], 2)).unwrap();
        // The same values written differently: the same plan.
        let b = SweepPlan::new(spec(&["disturbance.noise_sigma = 0.0, 0.1"], 2)).unwrap();
        assert_eq!(a.hash(), b.hash());
        let mut more = spec(&["disturbance.noise_sigma=0,0.1"], 2);
        more.max_runs = 5;
        assert_eq!(SweepPlan::new(more).unwrap().hash(), a.hash());
        for other in [
            spec(&["disturbance.noise_sigma=0,0.2"], 2),
            spec(&["disturbance.noise_sigma=0,0.1"], 3),
            PlanSpec {
                duration: Some(0.3),
                ..spec(&["disturbance.noise_sigma=0,0.1"], 2)
            },
        ] {
            assert_ne!(SweepPlan::new(other).unwrap().hash(), a.hash());
        }
        assert!(a.hash().starts_with("fnv1a64:") && a.hash().len() == 8 + 16);
    }

    #[test]
    fn a_run_depends_on_its_index_only_not_on_its_batch() {
        // A window over the whole 0.2 s, so that the error statistics exist.
        let vary = [
            "disturbance.noise_sigma=0.1,0.5",
            "output.metrics_window=[0.0, 0.2]",
        ];
        let p = SweepPlan::new(spec(&vary, 2)).unwrap();
        let batch = p.run_batch(&[3, 0]).unwrap();
        // A fresh plan (another "worker") running them in batches of one:
        // the lanes of a group are independent, so bit for bit.
        let q = SweepPlan::new(spec(&vary, 2)).unwrap();
        let alone = |i| q.run_batch(&[i]).unwrap().remove(0);
        let (r3, r0) = (alone(3), alone(0));
        for (a, b) in [(&batch[0], &r3), (&batch[1], &r0)] {
            assert_eq!((a.combo, a.seed, a.status), (b.combo, b.seed, b.status));
            let (ma, mb) = (a.metrics.as_ref().unwrap(), b.metrics.as_ref().unwrap());
            assert_eq!(ma.rms_e_window, mb.rms_e_window);
            assert_eq!(ma.max_abs_e_window, mb.max_abs_e_window);
            assert_eq!(ma.min_barrier_margin, mb.min_barrier_margin);
            assert_eq!(ma.violations, mb.violations);
        }
        // and the single-run engine within sim's stated tolerance (the lane
        // plant sums in another order than nalgebra's ABA)
        for (a, i) in [(&batch[0], 3), (&batch[1], 0)] {
            let b = q.run(i).unwrap();
            let (ma, mb) = (a.metrics.as_ref().unwrap(), b.metrics.as_ref().unwrap());
            for (x, y) in ma.rms_e_window.iter().zip(&mb.rms_e_window) {
                assert!(
                    (x - y).abs() <= 1e-12 * (1.0 + y.abs()),
                    "run {i}: {x} vs {y}"
                );
            }
            assert_eq!(ma.violations, mb.violations);
        }
        assert_eq!((batch[0].combo, batch[0].seed), (1, 101));
        // Different seeds give different noise, hence different errors.
        let r1 = q.run(1).unwrap();
        assert_ne!(
            r0.metrics.unwrap().rms_e_window,
            r1.metrics.unwrap().rms_e_window
        );
    }
}
