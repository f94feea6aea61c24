//! `cargo xtask simulate SCENARIO.toml [--out DIR]`: one scenario, end to end.
//!
//! Loads and validates the scenario (a bad file is a typed
//! `sim::ScenarioError` whose message names the key and line, reported before
//! anything is written), runs it with a progress bar, writes
//! `sim::write_outputs` (`trace.csv`, `metrics.json`, `scenario.toml`, and
//! `fig6_samples.csv` when asked) plus one figure per joint
//! (`joint<i>.png`/`.svg`: `x_1` against `x_d` with `±k_a` — `c ± k_a` for a
//! centred barrier — `e`, `z`, `τ`,
//! `‖Ŵ‖`) into `DIR` (default `out/<scenario stem>`), and prints a short
//! metrics summary. The folder is checked before the run and replaced as a
//! whole at the end (`sim::output::StagedDir`): no stale file of an earlier
//! run survives, and a killed run leaves the old set or the new one.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow};
use sim::{Metrics, Scenario};

use crate::figures::{RunLabel, joint_figure};
use crate::report::{num, outcome_text, per_joint};

/// Arguments of `simulate`.
#[derive(clap::Args)]
pub struct Args {
    /// Scenario file (TOML; format in docs/scenario-format.md).
    pub scenario: PathBuf,
    /// Output directory; default `out/<scenario stem>` in the current directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Skip the figures (trace, metrics and scenario copy only).
    #[arg(long)]
    pub no_plots: bool,
}

/// Runs `simulate`.
pub fn run(args: Args) -> Result<()> {
    // sim's messages already carry their sources' text: report them once.
    let s = Scenario::from_file(&args.scenario).map_err(|e| anyhow!("{e}"))?;
    let out_dir = args
        .out
        .clone()
        .unwrap_or_else(|| default_out(&args.scenario));
    // The output folder is checked (and its orphans handled) before the run;
    // the new set replaces the old one as a whole at the end.
    let stage = sim::output::StagedDir::begin(&out_dir).map_err(|e| anyhow!("{e}"))?;
    let bar = crate::progress::bar(None, s.name(), s.periods() as u64 + 1);
    let out = crate::progress::run(&s, &bar)?;
    sim::output::write_outputs_into(&stage, &s, &out).map_err(|e| anyhow!("{e}"))?;
    let mut written = vec!["trace.csv", "metrics.json", "scenario.toml"]
        .into_iter()
        .map(String::from)
        .collect::<Vec<_>>();
    if out.fig6.is_some() {
        written.push("fig6_samples.csv".into());
    }
    if !args.no_plots {
        let label = RunLabel {
            description: describe(&out.metrics),
            provenance: provenance_line(&s),
        };
        let with_network = out.metrics.weights > 0;
        for (j, name) in out.metrics.joints.iter().enumerate() {
            let mut fig = joint_figure(&out.trace, j, name, s.ka(), with_network, &label);
            let c = s.barrier_centre()[j];
            if c != 0.0 {
                // A centred barrier: |x1 − c| < k_a, so the lines are c ± k_a.
                let i = j + 1;
                let ka = s.ka()[j];
                if let Some(h) = fig.panels.first_mut().and_then(|p| p.hlines.first_mut()) {
                    h.ys = vec![c + ka, c - ka];
                    h.label = Some(format!("c_{{{i}}} ± k_{{a{i}}}"));
                }
            }
            let stem = format!("joint{}", j + 1);
            crate::plot::render(&fig, stage.path(), &stem)
                .with_context(|| format!("plotting {stem}"))?;
            written.push(format!("{stem}.png/.svg"));
        }
    }
    stage.commit().map_err(|e| anyhow!("{e}"))?;
    print!("{}", summary(&out.metrics));
    println!("wrote {} ({})", out_dir.display(), written.join(", "));
    if !out.outcome.is_completed() {
        // The run's files are written (they show what happened); the exit
        // status still says the run did not complete.
        anyhow::bail!("run did not complete: {}", outcome_text(&out.metrics));
    }
    Ok(())
}

/// `out/<stem>` for a scenario path.
fn default_out(scenario: &Path) -> PathBuf {
    let stem = scenario
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".into());
    Path::new("out").join(stem)
}

/// `DCRBF (32 nodes) + iBLF` style description of a run.
pub fn describe(m: &Metrics) -> String {
    // control's names: `iblf`, `log-blf`, `backstepping`, with `-no-nn`
    // appended when the network is off.
    let base = m.controller.trim_end_matches("-no-nn").replace('-', "_");
    let law = match base.as_str() {
        "iblf" => "iBLF",
        "log_blf" => "log-BLF",
        "backstepping" => "backstepping",
        _ => m.controller.as_str(),
    };
    match m.network.as_str() {
        "none" => format!("{law}, no network"),
        "dcrbf" => format!("DCRBF ({} nodes) + {law}", m.nodes),
        "rbf" => format!("conventional RBF ({} nodes) + {law}", m.nodes),
        other => format!("{other} ({} nodes) + {law}", m.nodes),
    }
}

/// Footer line: scenario, seed, version, commit.
pub fn provenance_line(s: &Scenario) -> String {
    let p = sim::Provenance::of(s);
    let file = Path::new(&p.scenario_source)
        .file_name()
        .map(|f| f.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.scenario_source.clone());
    let commit = p
        .git_commit
        .as_deref()
        .map(|c| &c[..c.len().min(10)])
        .unwrap_or("unknown");
    format!(
        "neurobarrier {} · commit {commit} · scenario {file} · seed {}",
        p.neurobarrier_version, p.seed
    )
}

/// A few lines of metrics for the terminal.
pub fn summary(m: &Metrics) -> String {
    let w = format!("{}–{} s", m.window[0], m.window[1]);
    let rows = [
        ("joints".to_owned(), m.joints.join(" / ")),
        (format!("RMS e, {w} (rad)"), per_joint(&m.rms_e_window)),
        (
            format!("max |e|, {w} (rad)"),
            per_joint(&m.max_abs_e_window),
        ),
        (format!("RMS z, {w} (rad/s)"), per_joint(&m.rms_z_window)),
        (
            if m.barrier_centre.iter().any(|&c| c != 0.0) {
                "min k_a − |x1 − c| (rad)".to_owned()
            } else {
                "min k_a − |x1| (rad)".to_owned()
            },
            per_joint(&m.min_barrier_margin),
        ),
        ("violations (samples)".to_owned(), m.violations.to_string()),
        ("max |τ| (N·m)".to_owned(), per_joint(&m.max_abs_tau)),
        (
            "step time median/p90 (µs)".to_owned(),
            format!(
                "{} / {}",
                num(m.step_time_ns_median / 1e3),
                num(m.step_time_ns_p90 / 1e3)
            ),
        ),
        (
            "wall time (s)".to_owned(),
            format!(
                "{} (× {} real time)",
                num(m.wall_time_s),
                num(m.real_time_factor)
            ),
        ),
    ];
    let width = rows
        .iter()
        .map(|(k, _)| k.chars().count())
        .max()
        .unwrap_or(0);
    let mut s = format!("{} — {}: {}\n", m.scenario, describe(m), outcome_text(m));
    for (k, v) in rows {
        let pad = width - k.chars().count();
        s.push_str(&format!("  {k}{}  {v}\n", " ".repeat(pad)));
    }
    s
}
