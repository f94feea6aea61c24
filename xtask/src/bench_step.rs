//! `cargo xtask bench-step`: the control step and the closed loop against
//! robot-model's ABA, measured in the same run (issue 15).
//!
//! ```text
//! cargo xtask bench-step [--json] [--rounds R] [--round-ms MS] [--only NAME]...
//! ```
//!
//! The workloads (`step`, `aba`, `loop` on `models/xia2019-2link/paper-dcrbf.toml`,
//! n = 2, and `models/panda/panda-iblf-dcrbf.toml`, n = 7), the interleaved
//! rounds and the medians are [`experiments::scaling::bench::bench_step`]'s; this
//! module parses the flags and prints.
//!
//! With `--json` the last line of stdout is
//! `{"step_aba_n2":…,"step_aba_n7":…,"loop_aba_n2":…,"loop_aba_n7":…,"ns":{…}}`
//! with `ns` holding the six medians (ns per call) keyed `step_n2`, `aba_n2`, …

use experiments::scaling::bench::{BenchStep, BenchStepOptions, bench_step};

/// Arguments of `cargo xtask bench-step`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Print the four ratios (and the six medians) as JSON on the last line.
    #[arg(long)]
    pub json: bool,
    /// Interleaved timing rounds (the median over rounds is reported); at least 3.
    #[arg(long, default_value_t = 201, value_parser = clap::value_parser!(u32).range(3..))]
    pub rounds: u32,
    /// Wall-clock target of one batch of one workload, ms. Short batches
    /// mostly fit between two preemptions on a loaded machine, so the median
    /// over many rounds is the unpreempted time.
    #[arg(long, default_value_t = 0.5)]
    pub round_ms: f64,
    /// Time only these workloads (`step_n2`, `aba_n7`, …; e.g. to profile one
    /// under callgrind); a ratio without both of its workloads is null.
    #[arg(long)]
    pub only: Vec<String>,
}

/// Runs the command.
pub fn run(args: Args) -> anyhow::Result<()> {
    let opts = BenchStepOptions {
        rounds: args.rounds,
        round_ms: args.round_ms,
        only: args.only,
    };
    let r = bench_step(&crate::reproduce::workspace_root(), &opts)?;
    print_table(&r, args.rounds);
    if args.json {
        println!("{}", serde_json::to_string(&r.summary)?);
    }
    Ok(())
}

fn print_table(r: &BenchStep, rounds: u32) {
    println!("bench-step: medians over {rounds} interleaved rounds, ns per call");
    println!(
        "{:<10} {:>10} {:>10} {:>10}",
        "workload", "median", "min", "max"
    );
    for w in &r.workloads {
        println!(
            "{:<10} {:>10.1} {:>10.1} {:>10.1}",
            w.name,
            w.median(),
            w.min(),
            w.max()
        );
    }
    let s = &r.summary;
    println!(
        "step/aba: n = 2 {:.3} (target ≤ 1.0), n = 7 {:.3} (target ≤ 0.8)",
        s.step_aba_n2, s.step_aba_n7
    );
    println!(
        "loop/aba: n = 2 {:.3}, n = 7 {:.3} (target ≤ 5.5)",
        s.loop_aba_n2, s.loop_aba_n7
    );
}
