//! Atomic file writes: every file appears complete or not at all.
//!
//! A file is written to a temporary name in the *same directory* as its
//! destination ([`temp_path_for`], so the final `rename` never crosses a file
//! system), flushed and synced, then renamed over the destination. If
//! anything fails before the rename the temporary file is removed, so an
//! interrupted or failing writer never leaves a half-written figure, report
//! or `metrics.json` behind.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

use crate::{Error, TEMP_COUNTER};

/// A fresh temporary path beside `dest`, `.<file name>.<pid>.<n>.tmp<.ext>`:
/// in the same directory, so the final `rename` never crosses a file system,
/// and unique across threads and processes. The destination's extension is
/// kept at the end because some encoders (plotters' bitmap backend) choose
/// the format from it.
pub fn temp_path_for(dest: &Path) -> PathBuf {
    let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
    let name = dest
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".to_owned());
    let ext = dest
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    dest.with_file_name(format!(".{name}.{}.{n}.tmp{ext}", std::process::id()))
}

/// Creates (or truncates) `path`, writes `bytes` and syncs the file to disk.
pub(crate) fn write_synced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = std::fs::File::create(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

/// Writes `bytes` to `dest` atomically: a temporary file beside it
/// ([`temp_path_for`]), written and synced, then renamed over `dest`. On
/// failure the temporary file is removed and `dest` is untouched.
///
/// # Errors
/// [`Error::Io`] naming the path that failed.
pub fn write_atomic(dest: &Path, bytes: &[u8]) -> Result<(), Error> {
    let tmp = temp_path_for(dest);
    let res = write_synced(&tmp, bytes)
        .map_err(|error| Error::Io {
            path: tmp.clone(),
            error,
        })
        .and_then(|()| {
            std::fs::rename(&tmp, dest).map_err(|error| Error::Io {
                path: dest.to_path_buf(),
                error,
            })
        });
    if res.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    res
}

/// Lets `produce` write the file at the temporary path it is given (for an
/// encoder that writes a path itself, e.g. a PNG backend), then renames it
/// to `dest`. On any error, `produce`'s or the rename's, the temporary file is
/// deleted and `dest` is left untouched.
///
/// # Errors
/// `produce`'s error, or [`Error::Io`] of the rename converted into `E`.
pub fn write_with<E: From<Error>>(
    dest: &Path,
    produce: impl FnOnce(&Path) -> Result<(), E>,
) -> Result<(), E> {
    let tmp = temp_path_for(dest);
    let result = produce(&tmp).and_then(|()| {
        std::fs::rename(&tmp, dest).map_err(|error| {
            E::from(Error::Io {
                path: dest.to_path_buf(),
                error,
            })
        })
    });
    if result.is_err() {
        // The temporary file may or may not exist; either way it must go.
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
