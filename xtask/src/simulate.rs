//! `cargo xtask simulate SCENARIO.toml [--out DIR]`: one scenario, end to end.
//!
//! Loads and validates the scenario (a bad file is a typed
//! `sim::ScenarioError` whose message names the key and line, reported before
//! anything is written), runs it with a progress bar, writes
//! `sim::write_outputs` (`trace.csv`, `metrics.json`, `scenario.toml`, and
//! `approximation_samples.csv` when asked) plus one figure per joint
//! (`joint<i>.png`/`.svg`: `x_1` against `x_d` with `±k_a` — `c ± k_a` for a
//! centred barrier — `e`, `z`, `τ`,
//! `‖Ŵ‖`) into `DIR` (default `out/<scenario stem>`), and prints a short
//! metrics summary. The folder is checked before the run and replaced as a
//! whole at the end (`sim::output::StagedDir`): no stale file of an earlier
//! run survives, and a killed run leaves the old set or the new one.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow};
use sim::Scenario;

use experiments::harness::format::outcome_text;
use experiments::paper::figures::{RunLabel, joint_figure};
use experiments::summary::{describe, provenance_line, summary};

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
    // The URDF loaded, with what is physically suspect in it said once.
    crate::dynamics::print_load_warnings(s.urdf_path(), s.model());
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
    if out.approximation.is_some() {
        written.push(sim::output::APPROXIMATION_FILE.into());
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
            plot::render(&fig, stage.path(), &stem).with_context(|| format!("plotting {stem}"))?;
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
