#![doc = include_str!("../README.md")]

pub mod atomic;
pub mod provenance;
pub mod read;
pub mod staged;

use std::path::PathBuf;

/// Failure while writing an output file or folder. Both variants name the
/// path; no partially written file is left behind.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An operating-system call on `path` failed.
    #[error("cannot write {path:?}: {error}")]
    Io {
        /// File or directory concerned.
        path: PathBuf,
        /// Underlying error.
        error: std::io::Error,
    },
    /// The output folder cannot be used (names no folder, is a file, is a
    /// foreign non-empty folder, is locked by another writer, …), or a file
    /// name inside it is not one safe path component.
    #[error("output folder {path:?}: {reason}")]
    Output {
        /// The folder (or file) concerned.
        path: PathBuf,
        /// Why it cannot be used.
        reason: String,
    },
}

/// `Error::Io` for `path`, as a `map_err` argument.
pub(crate) fn io_err(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> Error + '_ {
    move |error| Error::Io {
        path: path.to_path_buf(),
        error,
    }
}

/// Distinguishes temporary names made by concurrent writers in one process
/// (files of [`atomic`], stage and backup folders of [`staged`]).
pub(crate) static TEMP_COUNTER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
