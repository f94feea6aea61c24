//! `cargo xtask`: the runner that glues the neurobarrier crates together.
//!
//! Every subcommand lives in its own module with an `Args` struct and a
//! `run` function that calls into the library crates (`experiments`,
//! `sim`, `plot`) and prints; this file only dispatches. Timing and simulation work runs
//! on optimised code because the `xtask` alias in `.cargo/config.toml` builds
//! with `--release`.

use alloc_count::CountingAllocator;
use clap::{Parser, Subcommand};

/// The counting allocator (it forwards to the system allocator): the
/// rehearsal (`rt-loop`) arms it on its timed threads to check that their
/// loops allocate nothing. Unarmed threads pay one thread-local read per
/// allocation.
#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

mod barriers;
mod bench_batch;
mod bench_dynamics;
mod bench_step;
mod compare;
mod dynamics;
mod progress;
mod reproduce;
mod rt_loop;
mod scaling;
mod simulate;
mod sweep;
mod test_cmd;

/// neurobarrier's task runner.
#[derive(Parser)]
#[command(name = "cargo xtask", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Regenerate the paper's Section 4 experiment (Figs 4–6, report, metrics).
    ReproducePaper(reproduce::Args),
    /// Run one scenario file and write its trace, metrics and plots.
    Simulate(simulate::Args),
    /// Evaluate M, nonlinear effects, gravity, RNEA and FD of a URDF at given states (JSON).
    Dynamics(dynamics::Args),
    /// Time RNEA, CRBA, FD and NLE of a URDF (median ns per call).
    BenchDynamics(bench_dynamics::Args),
    /// Time the DCRBF step and the closed loop against robot-model's ABA (same-run ratios).
    BenchStep(bench_step::Args),
    /// Runs/s of the batched engine against the single-run one, and the batched plant against MuJoCo (issue 27).
    BenchBatch(bench_batch::Args),
    /// Nodes, memory and step time of DCRBF vs conventional RBF for n = 1..=N joints.
    Scaling(scaling::Args),
    /// Monte Carlo over noise seeds and scenario values, in parallel.
    Sweep(sweep::Args),
    /// The controller comparison study: controllers × conditions × seeds (docs/compare.md).
    Compare(compare::Args),
    /// The real-time rehearsal: the controller at 1 kHz wall-clock against the plant in a thread (docs/rt-loop.md).
    RtLoop(rt_loop::Args),
    /// Issue 28: figures of the moving-barrier scenarios and the table of all barrier forms.
    Barriers(barriers::Args),
    /// Every test: cargo test --workspace, then the Python wheel and its pytest suite.
    Test(test_cmd::Args),
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::ReproducePaper(a) => reproduce::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Dynamics(a) => dynamics::run(a),
        Command::BenchDynamics(a) => bench_dynamics::run(a),
        Command::BenchStep(a) => bench_step::run(a),
        Command::BenchBatch(a) => bench_batch::run(a),
        Command::Scaling(a) => scaling::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Compare(a) => compare::run(a),
        Command::RtLoop(a) => rt_loop::run(a),
        Command::Test(a) => test_cmd::run_tests(a),
        Command::Barriers(a) => barriers::run(a),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
