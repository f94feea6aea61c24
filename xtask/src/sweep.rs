//! `cargo xtask sweep SCENARIO.toml --seeds N [--vary key=v1,v2,…]… [--out DIR]`:
//! `experiments::sweep::sweep` with a progress bar; prints `summary.md`.

use std::path::PathBuf;

use experiments::sweep::{SweepOptions, sweep};
use indicatif::{ProgressBar, ProgressStyle};

/// Arguments of `cargo xtask sweep`.
#[derive(clap::Args)]
pub struct Args {
    /// The scenario file (TOML, docs/scenario-format.md).
    pub scenario: PathBuf,
    /// Number of noise seeds per value combination (≥ 1).
    #[arg(long)]
    pub seeds: u64,
    /// First seed; default: the scenario's `seed`.
    #[arg(long)]
    pub first_seed: Option<u64>,
    /// `key=v1,v2,…`: a dotted key path into the scenario TOML and its values
    /// (e.g. `disturbance.noise_sigma=0,0.1,0.5`,
    /// `robot.payloads.0.mass=0,1,2`). Repeat for a Cartesian product.
    #[arg(long = "vary", value_name = "KEY=V1,V2,…")]
    pub vary: Vec<String>,
    /// Override the scenario's `duration` (s) in every run.
    #[arg(long)]
    pub duration: Option<f64>,
    /// Output directory; default `out/sweep/<scenario name>`.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Largest number of runs (combinations × seeds) accepted.
    #[arg(long, default_value_t = sim::limits::DEFAULT_MAX_SWEEP_RUNS)]
    pub max_runs: u64,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let opts = SweepOptions {
        scenario: args.scenario,
        seeds: args.seeds,
        first_seed: args.first_seed,
        vary: args.vary,
        duration: args.duration,
        out: args.out,
        max_runs: args.max_runs,
    };
    let pb = ProgressBar::new(0);
    pb.set_style(ProgressStyle::with_template(
        "sweep {bar:40} {pos}/{len} runs, {elapsed} elapsed, eta {eta}",
    )?);
    let progress = |_: &str, k: u64, total: u64| {
        pb.set_length(total);
        pb.set_position(k);
    };
    let r = sweep(&opts, Some(&progress));
    pb.finish_and_clear();
    let r = r?;
    print!("{}", r.markdown);
    eprintln!(
        "sweep: {} runs in {:.1} s on {} threads; wrote {}/summary.{{md,json}}, runs.csv, sweep.{{png,svg}}",
        r.records.len(),
        r.wall_s,
        rayon::current_num_threads(),
        r.out.display()
    );
    Ok(())
}
