//! `cargo xtask rt-loop SCENARIO`: the real-time rehearsal of
//! `neurobarrier-rt` (docs/rt-loop.md) — the controller at 1 kHz wall-clock
//! against the scenario's plant in a second thread, with and without a
//! parallel CPU load.
//!
//! ```text
//! cargo xtask rt-loop models/xia2019-2link/paper-dcrbf.toml [--duration 600] [--load 2] [--load-both]
//!     [--out out/rt-loop/NAME] [--period-us 1000] [--phase-us 200] [--budget-us 500]
//!     [--priority 80] [--spin-us 0] [--no-mlock] [--quick]
//! ```
//!
//! The `xtask` alias builds with `--release`, so the loop runs optimised
//! code; this binary installs the counting allocator that the rehearsal's
//! allocation check needs (main.rs). The command fails (after writing the
//! report) when a timed loop allocated, the controller refused a step or the
//! plant diverged.

use std::path::PathBuf;

use rt::{Rehearsal, RtOptions, load_label};

/// Arguments of `cargo xtask rt-loop`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The scenario TOML (e.g. models/xia2019-2link/paper-dcrbf.toml).
    pub scenario: PathBuf,
    /// Wall-clock length of each run, s (default 600 = 10 minutes).
    #[arg(long, default_value_t = 600.0)]
    pub duration: f64,
    /// A 2-second run of each load level (a smoke test; overrides --duration).
    #[arg(long)]
    pub quick: bool,
    /// Busy threads started (and stopped) by the command during the run.
    #[arg(long, default_value_t = 0)]
    pub load: usize,
    /// Two runs: without load, then with `--load N` busy threads (N = 2 if
    /// --load is 0).
    #[arg(long)]
    pub load_both: bool,
    /// Output folder (replaced as a whole); default out/rt-loop/<scenario name>.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Control period, µs.
    #[arg(long, default_value_t = 1000.0)]
    pub period_us: f64,
    /// Control phase after the plant's publication, µs.
    #[arg(long, default_value_t = 200.0)]
    pub phase_us: f64,
    /// Compute budget of a step, µs.
    #[arg(long, default_value_t = 500.0)]
    pub budget_us: f64,
    /// SCHED_FIFO priority of the control thread (plant: one less); 0 = normal priority.
    #[arg(long, default_value_t = 80)]
    pub priority: i32,
    /// Spin tail before each wake-up, µs (0: pure clock_nanosleep).
    #[arg(long, default_value_t = 0.0)]
    pub spin_us: f64,
    /// Do not call mlockall.
    #[arg(long)]
    pub no_mlock: bool,
}

/// Runs the command.
pub fn run(a: Args) -> anyhow::Result<()> {
    let loads = match (a.load_both, a.load) {
        (true, 0) => vec![0, 2],
        (true, n) => vec![0, n],
        (false, n) => vec![n],
    };
    let name = a
        .scenario
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scenario".into());
    let out = a.out.unwrap_or_else(|| {
        PathBuf::from("out/rt-loop").join(sim::output::sanitise_component(&name))
    });
    let r = Rehearsal {
        scenario: a.scenario,
        options: RtOptions {
            duration_s: if a.quick { 2.0 } else { a.duration },
            period_s: a.period_us * 1e-6,
            phase_s: a.phase_us * 1e-6,
            budget_s: a.budget_us * 1e-6,
            priority: a.priority,
            spin_s: a.spin_us * 1e-6,
            lock_memory: !a.no_mlock,
        },
        loads,
        out: out.clone(),
    };
    let progress = |m: &str| eprintln!("rt-loop: {m}");
    let result = rt::rehearse(&r, &progress);
    let report = match result {
        Ok(report) => report,
        Err(rt::RtError::Failed { out, reasons }) => {
            if let Ok(md) = std::fs::read_to_string(out.join("report.md")) {
                print!("{md}");
            }
            anyhow::bail!("rt-loop: failed checks: {}", reasons.join("; "));
        }
        Err(e) => return Err(e.into()),
    };
    print!("{}", rt::report::markdown(&report));
    for run in &report.runs {
        let p = &run.result.priority;
        if !p.is_fifo() {
            eprintln!(
                "rt-loop: {}: NOT REAL-TIME — SCHED_FIFO not obtained ({}); ran at normal priority",
                load_label(run.result.load_threads),
                p.refused.as_deref().unwrap_or("unknown reason")
            );
        }
    }
    eprintln!(
        "rt-loop: wrote {}/{{report.json,report.md,histogram.png,histogram.svg}}",
        out.display()
    );
    Ok(())
}
