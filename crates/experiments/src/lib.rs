#![doc = include_str!("../README.md")]

pub mod compare;
pub mod compare_report;
pub mod fig6;
pub mod figures;
pub mod report;
pub mod report_md;
pub mod reproduce;
pub mod scaling;
pub mod summary;
pub mod sweep;
pub mod sweep_journal;
pub mod sweep_plan;
pub mod sweep_vary;
pub mod timing;

use std::time::Instant;

use sim::{RunOutput, Scenario, SimError, Simulation};

pub use reproduce::{ReproduceOptions, Reproduction, reproduce_paper};

/// Progress callback: `(run name, controller periods done, total periods)`,
/// called from worker threads (hence `Sync`) every [`PROGRESS_EVERY`]
/// periods and once at the end of each run.
pub type Progress<'a> = &'a (dyn Fn(&str, u64, u64) + Sync);

/// Controller periods between two progress calls.
pub const PROGRESS_EVERY: u64 = 250;

/// Sets `s` up, steps it to the end (reporting to `progress` as `name`),
/// and post-processes; the wall time of the stepping loop is written into
/// the metrics (`wall_time_s`, `real_time_factor`).
///
/// # Errors
/// [`SimError`] if the simulation cannot be set up; a run that stops at a
/// barrier is an outcome, not an error.
pub fn run_scenario(
    s: &Scenario,
    name: &str,
    progress: Option<Progress<'_>>,
) -> Result<RunOutput, SimError> {
    let mut sim = Simulation::new(s)?;
    let total = s.periods() as u64 + 1;
    let clock = Instant::now();
    let mut k = 0u64;
    while sim.step() {
        k += 1;
        if let Some(p) = progress
            && k.is_multiple_of(PROGRESS_EVERY)
        {
            p(name, k, total);
        }
    }
    let wall = clock.elapsed().as_secs_f64();
    let mut out = sim.finish();
    out.metrics.set_wall_time(wall);
    if let Some(p) = progress {
        p(name, k + 1, total);
    }
    Ok(out)
}

/// The workspace's `models/` directory (tests and examples in this
/// repository; a dependent passes its own paths).
#[cfg(test)]
pub(crate) fn models_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models")
}
