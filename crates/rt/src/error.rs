//! [`RtError`], the typed errors of the rehearsal.

use std::path::PathBuf;

/// What can go wrong in a rehearsal. Every variant names the input (file,
/// setting) or the resource concerned.
#[derive(Debug, thiserror::Error)]
pub enum RtError {
    /// The scenario file could not be loaded or validated.
    #[error(transparent)]
    Scenario(#[from] sim::ScenarioError),
    /// The scenario's plant or the rehearsal's period was refused by sim
    /// (e.g. a period that is not a whole multiple of the plant's `dt`).
    #[error(transparent)]
    Sim(sim::SimError),
    /// The scenario's controller could not be built.
    #[error("cannot build the controller: {0}")]
    Control(String),
    /// A setting of the rehearsal is out of range.
    #[error("rt-loop: {what} = {value}: {reason}")]
    Option {
        /// The setting (`duration`, `period`, `phase`, `budget`, `spin`, `priority`, `load`).
        what: &'static str,
        /// Its value.
        value: String,
        /// What it must be.
        reason: &'static str,
    },
    /// The binary does not install `neurobarrier-alloc-count`'s counting
    /// allocator, so the loop's allocations cannot be checked.
    #[error(
        "the allocation check needs neurobarrier-alloc-count's CountingAllocator as the \
         binary's global allocator (cargo xtask rt-loop installs it)"
    )]
    NoCountingAllocator,
    /// A thread could not be spawned or panicked.
    #[error("rt-loop: {0}")]
    Thread(String),
    /// Writing the output folder failed.
    #[error(transparent)]
    Io(#[from] fileio::Error),
    /// Drawing the figure failed.
    #[error("cannot draw {path:?}: {reason}")]
    Figure {
        /// The folder the figure was drawn into.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// The rehearsal ran and its report was written, but a run failed a
    /// check: an allocation in a timed loop, a controller refusal or a
    /// diverged plant.
    #[error("rt-loop: the report in {out:?} records failures: {}", reasons.join("; "))]
    Failed {
        /// The output folder (written).
        out: PathBuf,
        /// One line per failed check.
        reasons: Vec<String>,
    },
}
