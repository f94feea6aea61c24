//! `cargo xtask scaling`: `experiments::scaling::scaling` with the runner's
//! defaults; prints `scaling.md` (and, with `--json`, the entries as the last
//! stdout line).

use std::path::PathBuf;

use experiments::scaling::{ScalingOptions, json_line, scaling};

/// Arguments of `cargo xtask scaling`.
#[derive(clap::Args)]
pub struct Args {
    /// Largest number of joints N; rows are n = 1..=N.
    #[arg(long, default_value_t = 7)]
    pub max_dof: usize,
    /// Print the JSON array of the entries as the last line of stdout.
    #[arg(long)]
    pub json: bool,
    /// Output directory for scaling.md, scaling.json and the plot.
    #[arg(long, default_value = "out/scaling")]
    pub out: PathBuf,
    /// Memory budget of one network (weights + regressor), bytes; larger
    /// entries are reported as infeasible. Default 1 GiB (nn's default limit).
    #[arg(long, default_value_t = 1 << 30)]
    pub max_bytes: u64,
    /// Timed repetitions per entry (the median is reported); at least 3.
    #[arg(long, default_value_t = 7)]
    pub repetitions: usize,
    /// Wall-clock target of one timed repetition, ms (sets the batch size).
    #[arg(long, default_value_t = 100.0)]
    pub repetition_ms: f64,
    /// Simulated time of each closed-loop run, s.
    #[arg(long, default_value_t = 2.0)]
    pub rtf_seconds: f64,
    /// Skip a closed-loop run whose estimated wall time exceeds this, s.
    #[arg(long, default_value_t = 60.0)]
    pub rtf_budget: f64,
    /// URDF of the 7-DOF arm whose first n joints form the chain.
    #[arg(long)]
    pub urdf: Option<PathBuf>,
    /// Use a generated n-link chain instead of a prefix of the Panda.
    #[arg(long)]
    pub generated_chain: bool,
    /// Normalise the DCRBF regressor (nn's `normalise`; on by default because
    /// the printed regressor grows like (Σf)^{n−1}).
    #[arg(long, default_value_t = true, action = clap::ArgAction::Set)]
    pub normalise: bool,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let opts = ScalingOptions {
        max_dof: args.max_dof,
        out: args.out,
        max_bytes: args.max_bytes,
        repetitions: args.repetitions,
        repetition_ms: args.repetition_ms,
        rtf_seconds: args.rtf_seconds,
        rtf_budget: args.rtf_budget,
        urdf: args.urdf,
        generated_chain: args.generated_chain,
        normalise: args.normalise,
    };
    let progress = |what: &str, _: u64, _: u64| eprintln!("scaling: {what}");
    let r = scaling(&opts, Some(&progress))?;
    for note in &r.notes {
        eprintln!("scaling: {note}");
    }
    print!("{}", r.markdown);
    eprintln!(
        "scaling: wrote {}/scaling.{{md,json,png,svg}}",
        opts.out.display()
    );
    if args.json {
        println!("{}", json_line(&r.entries)?);
    }
    Ok(())
}
