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
/// `produce`'s error (its own context chain kept) or the rename's
/// [`fileio::Error`], with the destination as context.
pub fn write_with(dest: &Path, produce: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    fileio::atomic::write_with(dest, produce).with_context(|| format!("writing {}", dest.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failing_producer_keeps_its_error_and_leaves_nothing() {
        let tmp = tempfile::Builder::new()
            .prefix("nb-plot-atomic-")
            .tempdir()
            .unwrap();
        let dest = tmp.path().join("b.png");
        let err = write_with(&dest, |t| {
            std::fs::write(t, b"half")?;
            Err(anyhow::anyhow!("encoder failed")).context("drawing panel 1")
        })
        .unwrap_err();
        let chain: Vec<String> = err.chain().map(ToString::to_string).collect();
        assert_eq!(
            chain,
            [
                format!("writing {}", dest.display()),
                "drawing panel 1".to_owned(),
                "encoder failed".to_owned()
            ]
        );
        assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), 0);
        // A rename onto a non-empty folder fails: the IO layer's error, the
        // destination as context, the temporary gone.
        std::fs::create_dir(&dest).unwrap();
        std::fs::write(dest.join("keep"), b"k").unwrap();
        let err = write_with(&dest, |t| Ok(std::fs::write(t, b"png")?)).unwrap_err();
        assert!(err.downcast_ref::<fileio::Error>().is_some(), "{err:#}");
        assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), 1);
    }
}
