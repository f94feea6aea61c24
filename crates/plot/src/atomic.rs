//! Atomic file output for figures: every file appears complete or not at all.
//!
//! A file is written to a temporary name in the *same directory* as its
//! destination (so the final `rename` never crosses a file system), flushed
//! and synced, then renamed over the destination. If anything fails before
//! the rename the temporary file is removed, so an interrupted or failing run
//! never leaves a half-written figure, report or `metrics.json` behind.

use std::fs;
use std::path::Path;

use anyhow::{Context, Result};

pub use sim::output::temp_path_for;

/// Writes `bytes` to `dest` atomically (temp file + fsync + rename), with
/// `sim`'s writer: one implementation (sim's `output::write_atomic`) serves every output of the workspace.
pub fn write(dest: &Path, bytes: &[u8]) -> Result<()> {
    sim::output::write_atomic(dest, bytes).with_context(|| format!("writing {}", dest.display()))
}

/// Lets `produce` write the temporary file at the path it is given, then
/// renames it to `dest`. On any error the temporary file is deleted and
/// `dest` is left untouched.
pub fn write_with(dest: &Path, produce: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let tmp = temp_path_for(dest);
    let result = produce(&tmp)
        .and_then(|()| {
            fs::rename(&tmp, dest)
                .with_context(|| format!("renaming {} to {}", tmp.display(), dest.display()))
        })
        .with_context(|| format!("writing {}", dest.display()));
    if result.is_err() {
        // The temporary file may or may not exist; either way it must go.
        let _ = fs::remove_file(&tmp);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn write_replaces_content_and_leaves_no_temp() {
        // A directory of this test's own: the entry counts below see only it.
        let tmp = tempfile::Builder::new()
            .prefix("plot-atomic-")
            .tempdir()
            .unwrap();
        let dir = tmp.path();
        let dest = dir.join("a.txt");
        write(&dest, b"first").unwrap();
        write(&dest, b"second").unwrap();
        assert_eq!(fs::read(&dest).unwrap(), b"second");
        let names: Vec<_> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "only the destination remains: {names:?}");
        tmp.close().unwrap();
    }

    #[test]
    fn failing_producer_leaves_nothing() {
        let tmp = tempfile::Builder::new()
            .prefix("plot-atomic-fail-")
            .tempdir()
            .unwrap();
        let dir = tmp.path();
        let dest = dir.join("b.png");
        let err = write_with(&dest, |tmp| {
            assert_eq!(tmp.extension().unwrap(), "png", "extension is kept");
            fs::write(tmp, b"half")?;
            anyhow::bail!("encoder failed")
        });
        assert!(err.is_err());
        assert_eq!(
            fs::read_dir(dir).unwrap().count(),
            0,
            "no temp, no destination"
        );
        tmp.close().unwrap();
    }
}
