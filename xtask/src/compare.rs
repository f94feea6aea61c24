//! `cargo xtask compare [--out DIR]`: the controller comparison study
//! (`experiments::compare::compare`, design in docs/compare.md) with the
//! library's defaults; prints the report and where it was written.

use std::path::PathBuf;

use experiments::compare::{CompareOptions, compare};

/// Arguments of `cargo xtask compare`.
#[derive(clap::Args)]
pub struct Args {
    /// Output directory for report.md, metrics.json and the figures.
    #[arg(long, default_value = "out/compare")]
    pub out: PathBuf,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let models = crate::reproduce::workspace_root().join("models");
    let opts = CompareOptions::new(args.out, models);
    let last = std::sync::Mutex::new(String::new());
    let progress = |phase: &str, done: u64, total: u64| {
        let step = (total / 10).max(1);
        if done.is_multiple_of(step) || done == total {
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
        r.comparison.runs,
        r.comparison.wall_s,
        r.out.display()
    );
    Ok(())
}
