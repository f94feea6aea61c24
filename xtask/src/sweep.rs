//! `cargo xtask sweep SCENARIO.toml --seeds N [--vary key=v1,v2,…]… [--out DIR] [--resume] [--engine batched|single]`:
//! `experiments::sweep::sweep_with` (the local, rayon backend) with a progress
//! bar; prints `summary.md`. Every finished run is in the output folder's
//! journal as soon as it ends, so after Ctrl-C (or a kill) `--resume` runs
//! only the rest.
//! `python -m neurobarrier sweep` takes the same arguments plus
//! `--backend ray`.

use std::path::PathBuf;

use experiments::sweep::{SweepControl, SweepOptions, sweep_with};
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
    /// Skip the runs already in the output folder's `journal.jsonl` (of the
    /// same sweep; a journal of another sweep is refused).
    #[arg(long)]
    pub resume: bool,
    /// Worker threads; default one per core.
    #[arg(long)]
    pub jobs: Option<usize>,
    /// `batched` (default): the runs that share a structure step in
    /// lockstep groups of 4 (`sim::batch::BatchSimulation`); `single`: one
    /// run at a time (`sim::run`). The records are the same.
    #[arg(long, default_value = "batched", value_name = "batched|single")]
    pub engine: experiments::sweep::Engine,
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
        engine: args.engine,
    };
    let resume = args.resume;
    let jobs = args.jobs;
    let pb = ProgressBar::new(0);
    pb.set_style(ProgressStyle::with_template(
        "sweep {bar:40} {pos}/{len} runs, {elapsed} elapsed, eta {eta}",
    )?);
    let progress = |_: &str, k: u64, total: u64| {
        pb.set_length(total);
        pb.set_position(k);
    };
    let r = sweep_with(
        &opts,
        &SweepControl {
            resume,
            progress: Some(&progress),
            jobs,
            ..SweepControl::default()
        },
    );
    pb.finish_and_clear();
    let r = r?;
    print!("{}", r.markdown);
    eprintln!(
        "sweep: {} runs in {:.1} s on {} threads; wrote {}/summary.{{md,json}}, runs.csv, sweep.{{png,svg}}, journal.jsonl",
        r.records.len(),
        r.wall_s,
        jobs.unwrap_or_else(rayon::current_num_threads),
        r.out.display()
    );
    Ok(())
}
