//! Running one scenario with progress reports: the callback type the
//! studies take ([`Progress`]) and [`run_scenario`], which steps a
//! simulation and times its loop.

use std::time::Instant;

use sim::{RunOutput, Scenario, SimError, Simulation};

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
