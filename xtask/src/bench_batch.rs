//! `cargo xtask bench-batch`: the batched engine against the single-run
//! engine, and the batched plant against MuJoCo's `rollout`, measured in one
//! process on one core (issue 27's targets).
//!
//! ```text
//! cargo xtask bench-batch [--json] [--quick] [--runs B] [--rounds R] [--out FILE]
//! ```
//!
//! **Closed loop, runs/s per core.** For the 2-link arm
//! (`models/xia2019-2link/paper-dcrbf.toml`, 30 s; `--quick` 2 s) and the
//! Panda (`models/panda/panda-iblf-dcrbf.toml`, 20 s; `--quick` 1 s), B
//! scenarios (default 16) that differ in seed and payload: each round times
//! `sim::run` on every scenario one after the other, then
//! `sim::batch::run_batch` on all B (the order alternates between rounds);
//! the medians over the rounds give the runs/s of each engine and their
//! ratio. Everything runs on this thread (no rayon), so the figures are per
//! core. The first round also checks that the batched records agree with
//! the single runs' (the same outcomes and samples; RMS error and final
//! weights within `RECORD_TOL`), reported as `records_agree` with the
//! largest difference `records_max_diff`. The approximation samples are switched off (as in
//! sweeps: they would send every run to the single-run fallback).
//!
//! **Open loop, plant steps/s per core.** The batched plant the engine uses
//! (`sim::batch::group_plant`, whatever `LanePlant` it returns) on B lanes
//! (⌈B/4⌉ groups) of the Panda scenario, advanced from the scenario's
//! initial state over `--plant-steps` RK4 steps of its `dt` under the
//! torque `τ_i(t) = 2 sin(2t + i)` N·m (joint `i`), all lanes active; one
//! step is one RK4 step of one run. MuJoCo's `rollout` is measured by
//! `crates/sim/bench/mujoco_rollout.py --urdf PATH --dt DT --steps N --runs
//! B --seed S` (JSON on stdout) with `target/python-venv/bin/python` (made by
//! `cargo xtask test`); without the script, the interpreter or `mujoco`,
//! MuJoCo is reported as skipped with the reason (never an error).
//!
//! **Vector environment, environment steps/s from Python.**
//! `crates/sim/bench/vecenv_rate.py --num-envs N --seconds S --mode M`
//! (JSON on stdout: the median of its 3 repeats) with
//! `target/python-venv/bin/python` and its installed `neurobarrier` wheel,
//! for the 2-link arm (`neurobarrier.gym`'s `NeuroBarrierVectorEnv` on
//! `xia2019-2link/paper-dcrbf.toml`, zero actions) in torque and residual
//! mode at `num_envs` 256, 1024 and 4096, on every core (rayon's threads:
//! the target is "from Python on 2 cores"); the torque mode's best figure
//! is compared with the target of 10⁶ steps/s. Without the script, the
//! interpreter or the package, it is reported as skipped with the reason
//! (never an error). The wheel must be built from this tree
//! (`cargo xtask test` installs it) for the figure to be this code's.
//!
//! The report (JSON, with provenance: git commit, version, UTC date, the
//! load average before and after) is written atomically to `--out`
//! (default `out/bench-batch.json`); with `--json` it is also the last line
//! of stdout.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::Context as _;
use control::batch::{LANES, Mask};
use experiments::harness::timing::median_of;
use serde::Serialize;
use serde_json::Value;
use sim::Scenario;

#[cfg(test)]
mod readme;

/// Arguments of `cargo xtask bench-batch`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Print the report as JSON on the last line of stdout.
    #[arg(long)]
    pub json: bool,
    /// Short runs (2-link 2 s, Panda 1 s), 3 rounds, 5 000 plant steps.
    #[arg(long)]
    pub quick: bool,
    /// Runs per engine and arm (B ≥ 1).
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub runs: u32,
    /// Timing rounds (the median is reported); default 5, 3 with `--quick`.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub rounds: Option<u32>,
    /// RK4 steps per lane of the open-loop plant measurement; default
    /// 20 000 (10 s of the Panda at its 0.5 ms), 5 000 with `--quick`.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=100_000_000))]
    pub plant_steps: Option<u64>,
    /// Seconds per repeat of each vector-environment measurement; default
    /// 2, 0.5 with `--quick`.
    #[arg(long)]
    pub vecenv_seconds: Option<f64>,
    /// Where the JSON report is written (atomically).
    #[arg(long, default_value = "out/bench-batch.json")]
    pub out: PathBuf,
}

/// One arm's closed-loop figures.
#[derive(Debug, Serialize)]
struct Loop {
    scenario: String,
    duration_s: f64,
    runs: usize,
    rounds: u32,
    single_runs_per_s: f64,
    batched_runs_per_s: f64,
    /// Batched / single runs/s (medians).
    ratio: f64,
    single_runs_per_s_rounds: Vec<f64>,
    batched_runs_per_s_rounds: Vec<f64>,
    /// The batched records agree with the single runs' (first round): the
    /// same outcomes and sample counts, and every steady RMS e and final
    /// weight within [`RECORD_TOL`]`·(1 + |single|)`.
    records_agree: bool,
    /// The largest `|batched − single| / (1 + |single|)` over those numbers
    /// (0 when bit for bit).
    records_max_diff: f64,
}

/// The agreement the first round checks: the lane-parallel plant sums in
/// another order than the single run's ABA (sim's tests/batch.rs).
const RECORD_TOL: f64 = 1e-9;

/// The open-loop plant figures.
#[derive(Debug, Serialize)]
struct PlantBench {
    scenario: String,
    urdf: String,
    dt: f64,
    lanes: usize,
    steps_per_lane: u64,
    batched_steps_per_s: f64,
    batched_steps_per_s_rounds: Vec<f64>,
    mujoco: Value,
    /// Batched / MuJoCo steps/s, when MuJoCo was measured.
    ratio_vs_mujoco: Option<f64>,
}

#[derive(Debug, Serialize)]
struct Provenance {
    git_commit: Option<String>,
    git_dirty: Option<bool>,
    neurobarrier_version: &'static str,
    written_utc: Option<String>,
    /// `/proc/loadavg`'s 1, 5 and 15 min load averages, before and after.
    load_average_before: Option<[f64; 3]>,
    load_average_after: Option<[f64; 3]>,
    threads: usize,
    lanes: usize,
}

#[derive(Debug, Serialize)]
struct Report {
    provenance: Provenance,
    two_link: Loop,
    panda: Loop,
    plant_panda: PlantBench,
    /// The vector environment from Python ([`vec_env`]).
    vec_env: Value,
    /// Issue 27's targets.
    targets: Value,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let root = crate::reproduce::workspace_root();
    let load_before = load_average();
    let rounds = args.rounds.unwrap_or(if args.quick { 3 } else { 5 });
    let b = args.runs as usize;
    let (d2, d7) = if args.quick { (2.0, 1.0) } else { (30.0, 20.0) };
    let steps = args
        .plant_steps
        .unwrap_or(if args.quick { 5_000 } else { 20_000 });
    let two = scenarios(&root, "xia2019-2link", "paper-dcrbf.toml", d2, b)?;
    let panda = scenarios(&root, "panda", "panda-iblf-dcrbf.toml", d7, b)?;
    println!("bench-batch: {b} runs per engine, {rounds} rounds, one thread");
    let two_link = closed_loop(&two, rounds)?;
    print_loop("2-link", &two_link);
    let panda_loop = closed_loop(&panda, rounds)?;
    print_loop("panda", &panda_loop);
    let plant = open_loop(&root, &panda[0], b, steps, rounds)?;
    println!(
        "plant (panda, open loop): batched {:.0} RK4 steps/s per core over {} lanes; MuJoCo: {}",
        plant.batched_steps_per_s,
        plant.lanes,
        match plant.ratio_vs_mujoco {
            Some(r) => format!("ratio {r:.2} (target ≥ 1)"),
            None => plant.mujoco["reason"]
                .as_str()
                .unwrap_or("not measured")
                .to_owned(),
        }
    );
    let vs = args
        .vecenv_seconds
        .filter(|s| s.is_finite() && *s > 0.0)
        .unwrap_or(if args.quick { 0.5 } else { 2.0 });
    let vec_env = vec_env(&root, vs);
    print_vec_env(&vec_env);
    let vec_best = vec_env
        .get("best_torque_steps_per_s")
        .and_then(Value::as_f64);
    let report = Report {
        provenance: Provenance {
            git_commit: sim::output::git_commit(&root),
            git_dirty: sim::output::git_dirty(&root),
            neurobarrier_version: env!("CARGO_PKG_VERSION"),
            written_utc: sim::output::utc_now(),
            load_average_before: load_before,
            load_average_after: load_average(),
            threads: 1,
            lanes: LANES,
        },
        targets: serde_json::json!({
            "batched_over_single_2link": {"target": 3.0, "measured": two_link.ratio},
            "batched_over_single_panda": {"target": 2.5, "measured": panda_loop.ratio},
            "plant_over_mujoco_panda": {"target": 1.0, "measured": plant.ratio_vs_mujoco},
            "vecenv_2link_steps_per_s": {
                "target": VEC_ENV_TARGET,
                "measured": vec_best,
                "met": vec_best.map(|m| m >= VEC_ENV_TARGET),
            },
        }),
        vec_env,
        two_link,
        panda: panda_loop,
        plant_panda: plant,
    };
    let text = serde_json::to_string(&report)?;
    let out = if args.out.is_absolute() {
        args.out.clone()
    } else {
        std::env::current_dir()?.join(&args.out)
    };
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    sim::output::write_atomic(&out, format!("{text}\n").as_bytes())
        .with_context(|| format!("writing {}", out.display()))?;
    println!("report: {}", out.display());
    if args.json {
        println!("{text}");
    }
    Ok(())
}

/// `b` scenarios of `models/<model>/<file>` for `duration` s, without the
/// approximation samples, differing in seed and payload (run `i`: seed
/// `base + i`; a point mass of `0.1·(i mod 5)` kg on the last link, or the
/// scenario's first payload's mass plus that).
fn scenarios(
    root: &Path,
    model: &str,
    file: &str,
    duration: f64,
    b: usize,
) -> anyhow::Result<Vec<Scenario>> {
    let dir = root.join("models").join(model);
    let path = dir.join(file);
    let text = std::fs::read_to_string(&path).with_context(|| format!("{}", path.display()))?;
    let base: toml::Table = text.parse()?;
    (0..b)
        .map(|i| {
            let mut t = base.clone();
            t.insert("duration".into(), duration.into());
            let seed = t.get("seed").and_then(toml::Value::as_integer).unwrap_or(0);
            t.insert("seed".into(), (seed + i as i64).into());
            if let Some(o) = t.get_mut("output").and_then(toml::Value::as_table_mut) {
                o.remove("fig6_samples");
                o.insert("approximation_samples".into(), false.into());
            }
            let extra = 0.1 * (i % 5) as f64;
            let robot = t
                .get_mut("robot")
                .and_then(toml::Value::as_table_mut)
                .context("the scenario has no [robot]")?;
            match robot
                .get_mut("payloads")
                .and_then(toml::Value::as_array_mut)
            {
                Some(p) if !p.is_empty() => {
                    if let Some(p0) = p[0].as_table_mut() {
                        let m = p0
                            .get("mass")
                            .and_then(toml::Value::as_float)
                            .unwrap_or(0.0);
                        p0.insert("mass".into(), (m + extra).into());
                    }
                }
                _ => {
                    let mut p = toml::Table::new();
                    p.insert("link".into(), "link2".into());
                    p.insert("mass".into(), extra.into());
                    robot.insert("payloads".into(), toml::Value::Array(vec![p.into()]));
                }
            }
            Scenario::from_toml_value(t.into(), &dir, &path.display().to_string())
                .map_err(|e| anyhow::anyhow!("{e}"))
        })
        .collect()
}

fn closed_loop(scenarios: &[Scenario], rounds: u32) -> anyhow::Result<Loop> {
    let b = scenarios.len();
    let (mut single, mut batched) = (Vec::new(), Vec::new());
    let mut equal = true;
    let mut max_diff = 0.0;
    for r in 0..rounds {
        let time_single = || -> anyhow::Result<(f64, Vec<sim::RunOutput>)> {
            let t0 = Instant::now();
            let outs = scenarios
                .iter()
                .map(sim::run)
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| anyhow::anyhow!("{e}"))?;
            Ok((t0.elapsed().as_secs_f64(), outs))
        };
        let time_batched = || -> anyhow::Result<(f64, Vec<sim::RunOutput>)> {
            let t0 = Instant::now();
            let outs = sim::batch::run_batch(scenarios)?;
            Ok((t0.elapsed().as_secs_f64(), outs))
        };
        let ((ts, so), (tb, bo)) = if r % 2 == 0 {
            let s = time_single()?;
            (s, time_batched()?)
        } else {
            let bt = time_batched()?;
            (time_single()?, bt)
        };
        if r == 0 {
            let mut diff = 0.0f64;
            let mut same = true;
            for (s, b) in so.iter().zip(&bo) {
                same &= s.outcome == b.outcome && s.metrics.samples == b.metrics.samples;
                let pairs = (s.metrics.rms_e.iter().zip(&b.metrics.rms_e))
                    .chain(s.final_weights.iter().zip(&b.final_weights));
                for (x, y) in pairs {
                    let d = if x == y {
                        0.0
                    } else {
                        (y - x).abs() / (1.0 + x.abs())
                    };
                    diff = diff.max(if d.is_nan() { f64::INFINITY } else { d });
                }
                same &= s.metrics.rms_e.len() == b.metrics.rms_e.len()
                    && s.final_weights.len() == b.final_weights.len();
            }
            max_diff = diff;
            equal = same && diff <= RECORD_TOL;
        }
        single.push(b as f64 / ts);
        batched.push(b as f64 / tb);
    }
    let (s, bt) = (median_of(&single), median_of(&batched));
    Ok(Loop {
        scenario: scenarios[0].name().to_owned(),
        duration_s: scenarios[0].config().duration,
        runs: b,
        rounds,
        single_runs_per_s: s,
        batched_runs_per_s: bt,
        ratio: bt / s,
        single_runs_per_s_rounds: single,
        batched_runs_per_s_rounds: batched,
        records_agree: equal,
        records_max_diff: max_diff,
    })
}

fn print_loop(arm: &str, l: &Loop) {
    println!(
        "{arm:<7} {:>5.1} s × {}: single {:8.2} runs/s, batched {:8.2} runs/s, ratio {:.2}{}",
        l.duration_s,
        l.runs,
        l.single_runs_per_s,
        l.batched_runs_per_s,
        l.ratio,
        if l.records_agree {
            format!(", records agree within {:.1e}", l.records_max_diff)
        } else {
            format!(" (RECORDS DIFFER: {:.1e})", l.records_max_diff)
        }
    );
}

/// The open-loop plant steps/s of [`sim::batch::group_plant`] on `b` lanes
/// of `s`, and MuJoCo's on the same URDF and `dt`.
fn open_loop(
    root: &Path,
    s: &Scenario,
    b: usize,
    steps: u64,
    rounds: u32,
) -> anyhow::Result<PlantBench> {
    let dt = s.dt();
    let n = s.dof();
    let groups = b.div_ceil(LANES);
    let mut per_round = Vec::new();
    for _ in 0..rounds {
        let mut plants = (0..groups)
            .map(|_| {
                let mut p = sim::batch::group_plant([s; LANES])?;
                for l in 0..LANES {
                    p.set_state(l, s.x1_0(), s.x2_0());
                }
                Ok(p)
            })
            .collect::<Result<Vec<_>, sim::SimError>>()?;
        let mut tau = vec![[0.0; LANES]; n];
        let active: Mask = [true; LANES];
        let t0 = Instant::now();
        for k in 0..steps {
            let t = k as f64 * dt;
            for (i, x) in tau.iter_mut().enumerate() {
                *x = [2.0 * (2.0 * t + i as f64).sin(); LANES];
            }
            for p in &mut plants {
                p.advance(active, t, dt, &tau);
            }
        }
        let secs = t0.elapsed().as_secs_f64();
        let finite = plants
            .iter()
            .all(|p| p.x1().iter().chain(p.x2()).flatten().all(|x| x.is_finite()));
        anyhow::ensure!(finite, "the open-loop plant diverged");
        per_round.push((groups * LANES) as f64 * steps as f64 / secs);
    }
    let batched = median_of(&per_round);
    let mujoco = mujoco_rollout(root, s.urdf_path(), dt, steps, b);
    let ratio = mujoco
        .get("steps_per_s")
        .and_then(Value::as_f64)
        .filter(|m| *m > 0.0)
        .map(|m| batched / m);
    Ok(PlantBench {
        scenario: s.name().to_owned(),
        urdf: s.urdf_path().display().to_string(),
        dt,
        lanes: groups * LANES,
        steps_per_lane: steps,
        batched_steps_per_s: batched,
        batched_steps_per_s_rounds: per_round,
        mujoco,
        ratio_vs_mujoco: ratio,
    })
}

/// Issue 27's target for the vector environment: environment steps/s of
/// the 2-link arm from Python on 2 cores.
const VEC_ENV_TARGET: f64 = 1e6;

/// The vector environments measured: `(mode, num_envs)`.
const VEC_ENV_CASES: [(&str, usize); 6] = [
    ("torque", 256),
    ("torque", 1024),
    ("torque", 4096),
    ("residual", 256),
    ("residual", 1024),
    ("residual", 4096),
];

/// The vector environment's steps/s through `crates/sim/bench/vecenv_rate.py`
/// (`seconds` per repeat): `{"status": "measured", "target", "cases": [the
/// script's JSON per case], "best_torque_steps_per_s", "met"}`, or
/// `{"status": "skipped", "reason": …}`.
fn vec_env(root: &Path, seconds: f64) -> Value {
    let skipped = |reason: String| serde_json::json!({"status": "skipped", "reason": reason});
    let mut cases = Vec::new();
    for (mode, b) in VEC_ENV_CASES {
        let args = [
            "--num-envs".to_owned(),
            b.to_string(),
            "--seconds".to_owned(),
            format!("{seconds:?}"),
            "--mode".to_owned(),
            mode.to_owned(),
        ];
        match python_script(root, "vecenv_rate.py", "neurobarrier.gym", &args) {
            Ok(v) => cases.push(v),
            Err(reason) => return skipped(reason),
        }
    }
    let best = cases
        .iter()
        .filter(|c| c["mode"] == "torque")
        .filter_map(|c| c.get("steps_per_s").and_then(Value::as_f64))
        .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))));
    serde_json::json!({
        "status": "measured",
        "scenario": "xia2019-2link/paper-dcrbf.toml",
        "target": VEC_ENV_TARGET,
        "cases": cases,
        "best_torque_steps_per_s": best,
        "met": best.map(|b| b >= VEC_ENV_TARGET),
    })
}

fn print_vec_env(v: &Value) {
    let Some(cases) = v.get("cases").and_then(Value::as_array) else {
        println!(
            "vector env (2-link, Python): skipped: {}",
            v["reason"].as_str().unwrap_or("not measured")
        );
        return;
    };
    for c in cases {
        println!(
            "vector env (2-link, Python, {} threads): {:<8} num_envs {:>5}: {:>10.0} steps/s{}",
            c["threads"],
            c["mode"].as_str().unwrap_or("?"),
            c["num_envs"],
            c["steps_per_s"].as_f64().unwrap_or(f64::NAN),
            match c["fallback_reason"].as_str() {
                Some(r) => format!(" (fallback: {r})"),
                None => String::new(),
            }
        );
    }
    let met = v["met"].as_bool().unwrap_or(false);
    println!(
        "vector env: best torque-mode {:.0} steps/s, target ≥ {VEC_ENV_TARGET:.0}: {}",
        v["best_torque_steps_per_s"].as_f64().unwrap_or(f64::NAN),
        if met { "met" } else { "NOT met" }
    );
}

/// Runs `crates/sim/bench/<script> args…` with `target/python-venv/bin/python`
/// once `import <module>` works there; the last JSON line of its stdout, or
/// why it could not (the script, the interpreter or the module is missing,
/// or the script failed).
fn python_script(
    root: &Path,
    script: &str,
    module: &str,
    args: &[impl AsRef<std::ffi::OsStr>],
) -> Result<Value, String> {
    let script = root.join("crates/sim/bench").join(script);
    if !script.is_file() {
        return Err(format!("script not found: {}", script.display()));
    }
    let python = root.join("target/python-venv/bin/python");
    if !python.is_file() {
        return Err(format!(
            "no interpreter at {} (made by `cargo xtask test`)",
            python.display()
        ));
    }
    let import = format!("import {module}");
    match Command::new(&python).args(["-c", &import]).output() {
        Ok(o) if o.status.success() => {}
        Ok(o) => {
            let err = String::from_utf8_lossy(&o.stderr);
            let last = err.lines().last().unwrap_or("import failed").to_owned();
            return Err(format!(
                "{} cannot import {module}: {last}",
                python.display()
            ));
        }
        Err(e) => return Err(format!("{} cannot be started: {e}", python.display())),
    }
    let out = match Command::new(&python).arg(&script).args(args).output() {
        Ok(o) if o.status.success() => o,
        Ok(o) => {
            let err = String::from_utf8_lossy(&o.stderr);
            return Err(format!(
                "{} failed ({}): {}",
                script.display(),
                o.status,
                err.lines().last().unwrap_or("")
            ));
        }
        Err(e) => return Err(format!("{} cannot be started: {e}", script.display())),
    };
    let stdout = String::from_utf8_lossy(&out.stdout);
    stdout
        .lines()
        .rev()
        .find_map(|l| serde_json::from_str::<Value>(l.trim()).ok())
        .ok_or_else(|| format!("{} printed no JSON line", script.display()))
}

/// MuJoCo's rollout through `crates/sim/bench/mujoco_rollout.py`: its JSON
/// with `"status": "measured"` and `steps_per_s` (RK4 steps of one run per
/// second, from the script's own figure), or `{"status": "skipped",
/// "reason": …}`.
fn mujoco_rollout(root: &Path, urdf: &Path, dt: f64, steps: u64, runs: usize) -> Value {
    let skipped = |reason: String| serde_json::json!({"status": "skipped", "reason": reason});
    let args = [
        "--urdf".into(),
        urdf.as_os_str().to_owned(),
        "--dt".into(),
        format!("{dt:?}").into(),
        "--steps".into(),
        steps.to_string().into(),
        "--runs".into(),
        runs.to_string().into(),
        "--seed".into(),
        "1".into(),
    ];
    let v: Value = match python_script(root, "mujoco_rollout.py", "mujoco", &args) {
        Ok(v) => v,
        Err(reason) => return skipped(reason),
    };
    // the script's figure of RK4 steps of one run per second, by any of
    // the names it may use
    let rate = ["steps_per_s", "plant_steps_per_s", "steps_per_second"]
        .iter()
        .find_map(|k| v.get(*k).and_then(Value::as_f64));
    let mut m = serde_json::json!({"status": "measured", "output": v});
    match rate {
        Some(r) => m["steps_per_s"] = r.into(),
        None => {
            m["status"] = "skipped".into();
            m["reason"] = "the script's JSON has no steps_per_s".into();
        }
    }
    m
}

/// `/proc/loadavg`'s three load averages, where there is one.
fn load_average() -> Option<[f64; 3]> {
    let text = std::fs::read_to_string("/proc/loadavg").ok()?;
    let mut it = text.split_whitespace().map(str::parse::<f64>);
    Some([it.next()?.ok()?, it.next()?.ok()?, it.next()?.ok()?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_script_is_a_skip_not_an_error() {
        let root = no_script_root();
        let v = mujoco_rollout(&root, Path::new("x.urdf"), 0.001, 10, 4);
        assert_eq!(v["status"], "skipped");
        assert!(
            v["reason"]
                .as_str()
                .unwrap()
                .starts_with("script not found"),
            "{v}"
        );
    }

    #[test]
    fn a_missing_vecenv_script_is_a_skip_not_an_error() {
        let v = vec_env(&no_script_root(), 0.1);
        assert_eq!(v["status"], "skipped");
        let reason = v["reason"].as_str().unwrap();
        assert!(
            reason.starts_with("script not found") && reason.contains("vecenv_rate.py"),
            "{v}"
        );
    }

    fn no_script_root() -> PathBuf {
        // a directory that holds no crates/sim/bench
        crate::reproduce::workspace_root().join("models")
    }

    #[test]
    fn the_scenarios_differ_in_seed_and_payload() {
        let root = crate::reproduce::workspace_root();
        let s = scenarios(&root, "xia2019-2link", "paper-dcrbf.toml", 0.1, 6).unwrap();
        assert_eq!(s.len(), 6);
        assert_eq!(s[1].seed, s[0].seed + 1);
        assert!(s.iter().all(|x| !x.config().output.approximation_samples));
        assert_ne!(s[1].config().robot.payloads, s[0].config().robot.payloads);
    }
}
