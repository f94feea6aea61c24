//! Running a scenario with a progress bar (indicatif).
//!
//! [`run`] drives a scenario through `experiments::run_scenario`, whose
//! progress callback moves the bar; the bar hides itself when stderr is not
//! a terminal (CI logs stay clean).

use std::time::Duration;

use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use sim::{RunOutput, Scenario};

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

/// Runs `s` with `experiments::run_scenario`, moving `bar`, and finishes
/// the bar with the outcome.
///
/// # Errors
/// `sim::SimError` if the simulation cannot be set up; a run that stops at a
/// barrier is an outcome, not an error.
pub fn run(s: &Scenario, bar: &ProgressBar) -> anyhow::Result<RunOutput> {
    let progress = |_: &str, k: u64, total: u64| {
        bar.set_length(total);
        bar.set_position(k);
    };
    // sim's messages already include their sources' text: report them once.
    let out = experiments::run_scenario(s, s.name(), Some(&progress))
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let msg = if out.outcome.is_completed() {
        "done".to_owned()
    } else {
        experiments::harness::format::outcome_text(&out.metrics)
    };
    bar.finish_with_message(msg);
    Ok(out)
}
