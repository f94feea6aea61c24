//! `cargo xtask compare [--out DIR] [--quick] [--engine batched|single]`:
//! the controller comparison study (`experiments::compare::compare`, design
//! in docs/compare.md): the full study by default, `--quick` the CI
//! configuration (`experiments::compare::Sizes::quick`), on the batched
//! engine by default (`--engine single`: one run at a time, the same
//! metrics); prints the report and where it was written.

use std::path::PathBuf;

use experiments::compare::{CompareOptions, compare};

/// Arguments of `cargo xtask compare`.
#[derive(clap::Args)]
pub struct Args {
    /// Output directory for report.md, metrics.json and the figures.
    #[arg(long, default_value = "out/compare")]
    pub out: PathBuf,
    /// The quick configuration (few scenarios, short runs; CI).
    #[arg(long)]
    pub quick: bool,
    /// Re-render report.md, summary.json and the figures of the study in
    /// --out from its metrics.json, without running anything.
    #[arg(long)]
    pub render_only: bool,
    /// The simulation engine: `batched` steps the runs of one evaluation in
    /// lockstep groups of 4 (the runs with an actuator or a sensing delay
    /// on the single-run engine inside their batch); `single` runs one run
    /// per task. The metrics are the same.
    #[arg(long, default_value = "batched", value_name = "batched|single")]
    pub engine: experiments::sweep::Engine,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let models = crate::reproduce::workspace_root().join("models");
    // the study writes the sampled plants' URDFs under `--out` and their
    // scenarios name them by path, resolved against `models/`: a relative
    // `--out` (the default `out/compare`) must be made absolute first
    let out = std::path::absolute(&args.out)?;
    let args = Args { out, ..args };
    if args.render_only {
        print!("{}", experiments::compare::render(&args.out, &models)?);
        return Ok(());
    }
    let mut opts = if args.quick {
        CompareOptions::quick(args.out, models)
    } else {
        CompareOptions::new(args.out, models)
    };
    opts.engine = args.engine;
    let last = std::sync::Mutex::new(String::new());
    let progress = |phase: &str, done: u64, total: u64| {
        let step = (total / 10).max(1);
        if total == 0 || done.is_multiple_of(step) || done == total {
            let line = format!("compare: {phase} {done}/{total}");
            if let Ok(mut l) = last.lock()
                && *l != line
            {
                eprintln!("{line}");
                *l = line;
            }
        }
    };
    let r = compare(&opts, Some(&progress))?;
    print!("{}", r.markdown);
    eprintln!(
        "compare: {} runs in {:.0} s; wrote {}/{{report.md,metrics.json,compare-*.png,svg}}",
        r.study.runs,
        r.study.wall_s,
        r.out.display()
    );
    Ok(())
}
