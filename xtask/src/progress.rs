//! Running a scenario with a progress bar (indicatif).
//!
//! [`run`] drives `sim::Simulation` one controller period at a time and
//! moves the bar every few hundred periods; the bar hides itself when stderr
//! is not a terminal (CI logs stay clean). The wall time of the stepping
//! loop is measured here and written into the run's metrics.

use std::time::{Duration, Instant};

use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use sim::{RunOutput, Scenario, Simulation};

/// Controller periods between two bar updates.
const UPDATE_EVERY: u64 = 250;

/// A bar for `name` with `len` controller periods, in `multi` if given.
pub fn bar(multi: Option<&MultiProgress>, name: &str, len: u64) -> ProgressBar {
    let bar = ProgressBar::new(len);
    let bar = match multi {
        Some(m) => m.add(bar),
        None => bar,
    };
    let style = ProgressStyle::with_template(
        "{prefix:>18.bold} [{bar:32.cyan/blue}] {percent:>3}% {pos}/{len} periods  {elapsed_precise} (eta {eta})  {msg}",
    )
    .unwrap_or_else(|_| ProgressStyle::default_bar())
    .progress_chars("=> ");
    bar.set_style(style);
    bar.set_prefix(name.to_owned());
    bar.enable_steady_tick(Duration::from_millis(200));
    bar
}

/// Sets `s` up, steps it to the end while moving `bar`, and post-processes.
///
/// # Errors
/// `sim::SimError` if the simulation cannot be set up; a run that stops at a
/// barrier is an outcome, not an error.
pub fn run(s: &Scenario, bar: &ProgressBar) -> anyhow::Result<RunOutput> {
    // sim's messages already include their sources' text: report them once.
    let mut sim = Simulation::new(s).map_err(|e| anyhow::anyhow!("{e}"))?;
    let total = s.periods() as u64 + 1;
    bar.set_length(total);
    let clock = Instant::now();
    let mut k = 0u64;
    while sim.step() {
        k += 1;
        if k.is_multiple_of(UPDATE_EVERY) {
            bar.set_position(k);
        }
    }
    let wall = clock.elapsed().as_secs_f64();
    let mut out = sim.finish();
    out.metrics.wall_time_s = wall;
    out.metrics.real_time_factor = if wall > 0.0 {
        out.metrics.t_end / wall
    } else {
        f64::NAN
    };
    bar.set_position(k + 1);
    let msg = if out.outcome.is_completed() {
        "done".to_owned()
    } else {
        crate::report::outcome_text(&out.metrics)
    };
    bar.finish_with_message(msg);
    Ok(out)
}
