//! Bounded reading of input files (URDF, scenario and states files).
//!
//! [`read_to_string_limited`] is the one place where the workspace turns a user-given path
//! into text. It refuses anything but a regular file (a FIFO, a device, a socket, a
//! directory) *before* opening it, since opening a FIFO without a writer blocks forever and
//! a device such as `/dev/zero` never ends; it refuses a file larger than a byte limit before
//! reading it, and reads at most `limit + 1` bytes even from a file that reports a wrong
//! size (procfs) or grows while it is read. [`buffer_bytes`] sizes a
//! buffer a command is about to allocate (states, traces, samples) with overflow checks, so
//! an absurd count is refused with the bytes it would need instead of aborting on allocation.
//! The limits themselves are documented in `docs/limits.md`.

use std::io::Read;
use std::path::{Path, PathBuf};

/// Default maximum size of one input file: 64 MiB (67 108 864 bytes).
///
/// The largest manufacturer URDF we know of is well under 1 MiB, and a states or scenario
/// file of 64 MiB holds hundreds of thousands of states.
pub const DEFAULT_MAX_INPUT_BYTES: u64 = 64 * 1024 * 1024;

/// Default memory budget of one buffer sized by [`buffer_bytes`]: 1 GiB (1 073 741 824
/// bytes).
pub const DEFAULT_MAX_BUFFER_BYTES: u64 = 1 << 30;

/// Why [`read_to_string_limited`] refused a file, or [`buffer_bytes`] a buffer.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum InputError {
    /// The file could not be opened or read.
    #[error("cannot read {}: {error}", path.display())]
    Io {
        /// The path as given.
        path: PathBuf,
        /// The operating-system error (already part of the message, so it is not also
        /// returned by `source()`).
        error: std::io::Error,
    },
    /// The file is larger than the limit.
    #[error(
        "{}: the file is {} bytes, more than the limit of {limit} bytes",
        path.display(),
        match size { Some(s) => s.to_string(), None => format!("at least {}", limit.saturating_add(1)) }
    )]
    TooLarge {
        /// The path as given.
        path: PathBuf,
        /// The size in bytes from the file's metadata, before reading; `None` when the
        /// metadata said less (procfs reports 0, a file may grow) and the reader stopped
        /// after `limit + 1` bytes.
        size: Option<u64>,
        /// The limit in bytes.
        limit: u64,
    },
    /// A buffer would need more memory than the limit.
    #[error(
        "{what} would need {} bytes, more than the limit of {limit} bytes",
        match bytes { Some(b) => b.to_string(), None => "more than 2^64".to_owned() }
    )]
    TooMuchMemory {
        /// What the buffer is for, e.g. "4000000000 states × 7 joints × 4 vectors of f64".
        what: String,
        /// The bytes it would need; `None` if the product overflows `u64`.
        bytes: Option<u64>,
        /// The limit in bytes.
        limit: u64,
    },
    /// The path names something other than a regular file (after following
    /// symbolic links): a FIFO, a character or block device, a socket or a
    /// directory. It is refused before it is opened, so a FIFO without a
    /// writer cannot block the caller.
    #[error("{}: {kind}, not a regular file (refused without opening it)", path.display())]
    NotAFile {
        /// The path as given.
        path: PathBuf,
        /// What it is instead, e.g. "a FIFO (named pipe)".
        kind: &'static str,
    },
    /// The file is not valid UTF-8.
    #[error("{}: not valid UTF-8 text (first invalid byte at offset {offset})", path.display())]
    NotUtf8 {
        /// The path as given.
        path: PathBuf,
        /// Byte offset of the first invalid byte.
        offset: usize,
    },
}

/// Reads the UTF-8 text file at `path`, refusing it if it holds more than `limit` bytes.
///
/// Only a regular file is read (symbolic links are followed): a FIFO, a device, a socket
/// or a directory is refused from its metadata before it is opened
/// ([`InputError::NotAFile`]). The file's size is checked before any byte is read, and the
/// read goes through `take(limit + 1)`, so at most `limit + 1` bytes are ever read and held
/// even where the size was wrong. Errors name the path and, for [`InputError::TooLarge`],
/// the size and the limit.
///
/// ```
/// use neurobarrier_fileio::read::{InputError, read_to_string_limited};
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let e = read_to_string_limited("/dev/zero", 1024).unwrap_err();
/// assert!(matches!(e, InputError::NotAFile { kind: "a character device", .. }));
/// # Ok(()) }
/// ```
pub fn read_to_string_limited(path: impl AsRef<Path>, limit: u64) -> Result<String, InputError> {
    let path = path.as_ref();
    let io = |error| InputError::Io {
        path: path.to_path_buf(),
        error,
    };
    // stat first: opening a FIFO without a writer would block, a device never ends
    check_regular(path, &std::fs::metadata(path).map_err(io)?)?;
    let file = std::fs::File::open(path).map_err(io)?;
    // and again on what was opened, in case the path was replaced in between
    let meta = file.metadata().map_err(io)?;
    check_regular(path, &meta)?;
    if meta.len() > limit {
        return Err(InputError::TooLarge {
            path: path.to_path_buf(),
            size: Some(meta.len()),
            limit,
        });
    }
    // the size is known and within the limit: one allocation
    let mut bytes = Vec::with_capacity(usize::try_from(meta.len()).unwrap_or(0));
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(InputError::TooLarge {
            path: path.to_path_buf(),
            // a file that grew while being read (or reported 0, as procfs does)
            size: None,
            limit,
        });
    }
    String::from_utf8(bytes).map_err(|e| InputError::NotUtf8 {
        path: path.to_path_buf(),
        offset: e.utf8_error().valid_up_to(),
    })
}

/// Refuses `path` unless it is a regular file (symbolic links followed),
/// from its metadata and without opening it: for a reader other than
/// [`read_to_string_limited`] (a journal read line by line) that must not
/// block on a FIFO or read a device without end.
///
/// # Errors
/// [`InputError::NotAFile`], or [`InputError::Io`] when the metadata cannot
/// be read (e.g. the path does not exist).
pub fn check_regular_file(path: impl AsRef<Path>) -> Result<(), InputError> {
    let path = path.as_ref();
    let meta = std::fs::metadata(path).map_err(|error| InputError::Io {
        path: path.to_path_buf(),
        error,
    })?;
    check_regular(path, &meta)
}

/// `Err(NotAFile)` unless `meta` (of `path`) is a regular file.
fn check_regular(path: &Path, meta: &std::fs::Metadata) -> Result<(), InputError> {
    if meta.is_file() {
        return Ok(());
    }
    let ft = meta.file_type();
    let kind = if ft.is_dir() {
        "a directory"
    } else {
        unix_kind(&ft).unwrap_or("not a regular file")
    };
    Err(InputError::NotAFile {
        path: path.to_path_buf(),
        kind,
    })
}

/// The kind of a special file on Unix.
#[cfg(unix)]
fn unix_kind(ft: &std::fs::FileType) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    if ft.is_fifo() {
        Some("a FIFO (named pipe)")
    } else if ft.is_char_device() {
        Some("a character device")
    } else if ft.is_block_device() {
        Some("a block device")
    } else if ft.is_socket() {
        Some("a socket")
    } else {
        None
    }
}

/// The kind of a special file elsewhere: not known by name.
#[cfg(not(unix))]
fn unix_kind(_: &std::fs::FileType) -> Option<&'static str> {
    None
}

/// The size in bytes of a buffer of `factors.iter().product()` elements of `elem_bytes`
/// bytes each, refused with [`InputError::TooMuchMemory`] if it exceeds `limit` or
/// overflows `u64`. `what` names the buffer in the message. Call it before allocating.
///
/// ```
/// use neurobarrier_fileio::read::{InputError, buffer_bytes};
/// // 4e9 states of 7 joints, 4 vectors of f64 each: 896 GB
/// let e = buffer_bytes("states", &[4_000_000_000, 7, 4], 8, 1 << 30).unwrap_err();
/// assert!(matches!(e, InputError::TooMuchMemory { bytes: Some(896_000_000_000), .. }));
/// assert_eq!(buffer_bytes("states", &[1000, 7, 4], 8, 1 << 30).unwrap(), 224_000);
/// ```
pub fn buffer_bytes(
    what: &str,
    factors: &[u64],
    elem_bytes: u64,
    limit: u64,
) -> Result<u64, InputError> {
    let bytes = factors
        .iter()
        .try_fold(elem_bytes, |acc, f| acc.checked_mul(*f));
    match bytes {
        Some(b) if b <= limit => Ok(b),
        _ => Err(InputError::TooMuchMemory {
            what: what.to_owned(),
            bytes,
            limit,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `bytes` written to `name` in a fresh directory of the calling test's
    /// own, removed when the returned `TempDir` drops.
    fn temp(name: &str, bytes: &[u8]) -> (tempfile::TempDir, PathBuf) {
        let dir = tempfile::Builder::new()
            .prefix("nb-input-")
            .tempdir()
            .unwrap();
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        (dir, p)
    }

    #[test]
    fn reads_a_file_at_the_limit_and_refuses_one_byte_more() {
        let (_dir, p) = temp("exact.txt", b"abcd");
        assert_eq!(read_to_string_limited(&p, 4).unwrap(), "abcd");
        let e = read_to_string_limited(&p, 3).unwrap_err();
        assert!(matches!(
            e,
            InputError::TooLarge {
                size: Some(4),
                limit: 3,
                ..
            }
        ));
        let msg = e.to_string();
        assert!(
            msg.contains("4 bytes") && msg.contains("limit of 3 bytes"),
            "{msg}"
        );
    }

    #[test]
    fn a_device_a_directory_and_a_symlink_to_a_device_are_refused_unopened() {
        let dir = tempfile::tempdir().unwrap();
        let e = read_to_string_limited(dir.path(), 10).unwrap_err();
        assert!(
            matches!(
                e,
                InputError::NotAFile {
                    kind: "a directory",
                    ..
                }
            ),
            "{e}"
        );
        if !Path::new("/dev/zero").exists() {
            eprintln!("skipped the /dev/zero case: this system has no /dev/zero");
            return;
        }
        let e = read_to_string_limited("/dev/zero", 10).unwrap_err();
        assert!(
            matches!(
                e,
                InputError::NotAFile {
                    kind: "a character device",
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("/dev/zero"), "{e}");
        #[cfg(unix)]
        {
            let link = dir.path().join("journal.jsonl");
            std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
            let e = read_to_string_limited(&link, 10).unwrap_err();
            assert!(
                matches!(
                    e,
                    InputError::NotAFile {
                        kind: "a character device",
                        ..
                    }
                ),
                "{e}"
            );
            assert!(e.to_string().contains("journal.jsonl"), "{e}");
        }
    }

    /// A FIFO with no writer: `File::open` would block forever; the read is
    /// refused from the metadata instead (a hang here fails the suite).
    #[cfg(unix)]
    #[test]
    fn a_fifo_without_a_writer_is_refused_without_blocking() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("robot.urdf");
        match std::process::Command::new("mkfifo").arg(&fifo).status() {
            Ok(s) if s.success() => {}
            other => {
                eprintln!("skipped: mkfifo is not available here ({other:?})");
                return;
            }
        }
        let e = read_to_string_limited(&fifo, 10).unwrap_err();
        assert!(
            matches!(
                e,
                InputError::NotAFile {
                    kind: "a FIFO (named pipe)",
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("robot.urdf"), "{e}");
    }

    /// A procfs file reports size 0 and is read through the `limit + 1` bound.
    #[test]
    fn a_file_whose_size_is_wrong_is_still_bounded() {
        let p = Path::new("/proc/self/status");
        if !p.exists() {
            eprintln!("skipped: no procfs here");
            return;
        }
        let text = read_to_string_limited(p, 1 << 20).unwrap();
        assert!(text.contains("Name:"), "{text}");
        let e = read_to_string_limited(p, 10).unwrap_err();
        assert!(
            matches!(
                e,
                InputError::TooLarge {
                    size: None,
                    limit: 10,
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("at least 11"), "{e}");
    }

    #[test]
    fn buffer_sizes_overflow_into_an_error_not_a_wrap() {
        assert_eq!(buffer_bytes("b", &[], 8, 8).unwrap(), 8);
        assert_eq!(buffer_bytes("b", &[0, u64::MAX], 8, 0).unwrap(), 0);
        let e = buffer_bytes("trace", &[u64::MAX, 2], 8, u64::MAX).unwrap_err();
        assert!(matches!(e, InputError::TooMuchMemory { bytes: None, .. }));
        assert!(
            e.to_string().contains("trace") && e.to_string().contains("2^64"),
            "{e}"
        );
        let e = buffer_bytes("b", &[3], 8, 23).unwrap_err();
        assert!(
            e.to_string().contains("24 bytes") && e.to_string().contains("23 bytes"),
            "{e}"
        );
    }

    #[test]
    fn invalid_utf8_names_the_offset_and_missing_files_the_path() {
        let (_dir, p) = temp("bad.txt", b"ok\xffno");
        let e = read_to_string_limited(&p, 100).unwrap_err();
        assert!(matches!(e, InputError::NotUtf8 { offset: 2, .. }), "{e}");
        let missing = p.with_file_name("does-not-exist.txt");
        let e = read_to_string_limited(&missing, 100).unwrap_err();
        assert!(matches!(e, InputError::Io { .. }));
        assert!(e.to_string().contains("does-not-exist.txt"));
    }
}
