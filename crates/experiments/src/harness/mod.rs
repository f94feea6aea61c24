//! What every study shares: running a scenario with progress reports
//! ([`progress`]), the one calibrate-then-batch timing loop ([`timing`]),
//! whole-folder output ([`output`]) and the text formatting of reports
//! ([`format`](mod@format)).

pub mod format;
pub mod output;
pub mod progress;
pub mod timing;

pub use progress::{PROGRESS_EVERY, Progress, run_scenario};

/// The workspace's `models/` directory (tests and examples in this
/// repository; a dependent passes its own paths).
#[cfg(test)]
pub(crate) fn models_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models")
}
