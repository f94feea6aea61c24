//! Atomic file output for figures: every file appears complete or not at all,
//! through the workspace's IO layer (`neurobarrier-fileio`'s `atomic` module:
//! a temporary file beside the destination, synced, renamed over it).

use std::path::Path;

use anyhow::{Context, Result};

pub use fileio::atomic::temp_path_for;

/// Writes `bytes` to `dest` atomically (temp file + fsync + rename).
///
/// # Errors
/// The IO layer's error, with the destination as context.
pub fn write(dest: &Path, bytes: &[u8]) -> Result<()> {
    fileio::atomic::write_atomic(dest, bytes).with_context(|| format!("writing {}", dest.display()))
}

/// Lets `produce` write the temporary file at the path it is given (an
/// encoder that writes a path itself), then renames it to `dest`. On any
/// error the temporary file is deleted and `dest` is left untouched.
///
/// # Errors
/// `produce`'s error or the rename's, with the destination as context.
pub fn write_with(dest: &Path, produce: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    fileio::atomic::write_with(dest, |tmp| produce(tmp).map_err(IoOrOther::Other))
        .map_err(|e| match e {
            IoOrOther::Io(e) => anyhow::Error::new(e),
            IoOrOther::Other(e) => e,
        })
        .with_context(|| format!("writing {}", dest.display()))
}

/// The producer's error or the IO layer's (the rename), kept apart so the
/// producer's own context chain is not wrapped twice.
enum IoOrOther {
    Io(fileio::Error),
    Other(anyhow::Error),
}

impl From<fileio::Error> for IoOrOther {
    fn from(e: fileio::Error) -> Self {
        IoOrOther::Io(e)
    }
}
