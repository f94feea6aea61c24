//! Replacing an output folder as a whole ([`StagedDir`]).
//!
//! The new set is written into a fresh staging folder beside the target,
//! then swapped in (old folder renamed to a backup, staging folder renamed
//! to the target, backup removed). At every instant either the old set or
//! the new set is whole on disk, no file of the old set survives beside the
//! new one, and the folders a killed writer leaves (`.<name>.nb-stage.*`,
//! `.<name>.nb-backup.*`) are recognised and cleaned, or restored when the
//! target is missing, by the next writer into the same target. One writer
//! at a time per target: a `.<name>.nb-lock` file in the parent, held with an
//! OS file lock for the writer's lifetime (so a killed writer releases it).
//!
//! Also here: the checks that keep user-derived names inside the folder
//! ([`check_component`], [`sanitise_component`]).

use std::ffi::OsStr;
use std::fs::File;
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::Ordering;

use crate::atomic::write_synced;
use crate::{Error, TEMP_COUNTER, io_err};

/// Marker file every output folder written by [`StagedDir`] carries; a
/// non-empty existing target without it (and without a legacy layout, see
/// [`StagedDir::begin`]) is never replaced.
pub const OUTPUT_MARKER: &str = ".neurobarrier-output";

/// Infix of staging folders: `.<name>.nb-stage.<pid>.<n>`.
const STAGE_INFIX: &str = ".nb-stage.";
/// Infix of backup folders: `.<name>.nb-backup.<pid>.<n>`.
const BACKUP_INFIX: &str = ".nb-backup.";
/// Suffix of the per-target lock file `.<name>.nb-lock` (kept between runs).
const LOCK_SUFFIX: &str = ".nb-lock";
/// Attempts to take a held lock before a writer is refused (with
/// [`LOCK_RETRY_PAUSE`] between them: 0.5 s in all).
const LOCK_RETRIES: u32 = 25;
/// Pause between two attempts to take a held lock.
const LOCK_RETRY_PAUSE: std::time::Duration = std::time::Duration::from_millis(20);

/// Checks that `name` is one safe path component: non-empty, at most 255
/// bytes, not `.` or `..`, no `/`, `\\`, `:` or NUL, no control character,
/// and not starting with `.` (hidden names are reserved for this module's
/// temporaries) — usable as a file or folder name on every platform.
///
/// # Errors
/// The reason, as text (callers wrap it in their typed error with the field).
pub fn check_component(name: &str) -> Result<(), String> {
    if name.is_empty() {
        return Err("is empty".into());
    }
    if name.len() > 255 {
        return Err(format!("is {} bytes long, the limit is 255", name.len()));
    }
    if name == "." || name == ".." {
        return Err("is `.` or `..`, not a name".into());
    }
    if name.starts_with('.') {
        return Err("starts with `.` (reserved for hidden and temporary files)".into());
    }
    if let Some(c) = name
        .chars()
        .find(|c| matches!(c, '/' | '\\' | ':' | '\0') || c.is_control())
    {
        return Err(format!(
            "contains {c:?}: a name must be one path component (no separator, no drive, no control character)"
        ));
    }
    Ok(())
}

/// Turns any text into one safe path component (see [`check_component`]):
/// every character outside `[A-Za-z0-9_+=-]` and `.` becomes `_`, leading
/// dots become `_`, the result is cut to 100 bytes, and an empty result is
/// `run`. Used for output names derived from user text (sweep values).
pub fn sanitise_component(text: &str) -> String {
    let mut s: String = text
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '+' | '=' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    let dots = s.len() - s.trim_start_matches('.').len();
    s.replace_range(..dots, &"_".repeat(dots));
    s.truncate(100);
    if s.is_empty() { "run".into() } else { s }
}

/// Where a [`StagedDir::commit_observed`] is in the swap.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CommitPhase {
    /// The previous set was renamed to the backup folder; the target is
    /// momentarily absent (a writer killed now leaves the backup, which the
    /// next [`StagedDir::begin`] restores).
    TargetMovedToBackup,
    /// The new set is in place; the backup (if any) is not yet removed.
    StageInPlace,
}

/// A fresh staging folder for replacing `target` as a whole.
///
/// [`begin`](StagedDir::begin) takes the target's lock (a `.<name>.nb-lock`
/// file in the parent, held with an OS file lock for the writer's lifetime,
/// so a killed writer releases it), cleans or restores what earlier killed
/// writers left, checks the target can be replaced, and creates the staging
/// folder; files go into [`path`](StagedDir::path);
/// [`commit`](StagedDir::commit) swaps it in. Dropped uncommitted, the
/// staging folder is removed and the target is untouched.
#[derive(Debug)]
pub struct StagedDir {
    target: PathBuf,
    parent: PathBuf,
    name: String,
    stage: PathBuf,
    _lock: File,
    committed: bool,
}

fn output_err(path: &Path, reason: impl Into<String>) -> Error {
    Error::Output {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

/// The staging and backup folders of `name` in `parent` (any writer's).
fn orphans(parent: &Path, name: &str) -> Result<(Vec<PathBuf>, Vec<PathBuf>), Error> {
    let (stage, backup) = (
        format!(".{name}{STAGE_INFIX}"),
        format!(".{name}{BACKUP_INFIX}"),
    );
    let (mut stages, mut backups) = (Vec::new(), Vec::new());
    for e in std::fs::read_dir(parent).map_err(io_err(parent))? {
        let e = e.map_err(io_err(parent))?;
        let n = e.file_name();
        let Some(n) = n.to_str() else { continue };
        if n.starts_with(&stage) {
            stages.push(e.path());
        } else if n.starts_with(&backup) {
            backups.push(e.path());
        }
    }
    stages.sort();
    backups.sort();
    Ok((stages, backups))
}

/// True if `dir` may be replaced: empty, marked with [`OUTPUT_MARKER`], or a
/// legacy output folder (written before the marker existed: it holds a
/// `metrics.json` or `summary.json` and nothing but files).
fn replaceable(dir: &Path) -> Result<bool, Error> {
    let mut any = false;
    let mut legacy_key = false;
    let mut only_files = true;
    for e in std::fs::read_dir(dir).map_err(io_err(dir))? {
        let e = e.map_err(io_err(dir))?;
        any = true;
        let n = e.file_name();
        if n == OsStr::new(OUTPUT_MARKER) {
            return Ok(true);
        }
        legacy_key |= n == OsStr::new("metrics.json") || n == OsStr::new("summary.json");
        only_files &= e.file_type().map_err(io_err(dir))?.is_file();
    }
    Ok(!any || (legacy_key && only_files))
}

impl StagedDir {
    /// Prepares replacing `target` (a folder; created on commit).
    ///
    /// Checks, before any work: `target` names a folder (its last component
    /// is a normal name, not `.`/`..`/a root); its parent is created if
    /// needed and is writable (the staging folder is created in it); an
    /// existing `target` is a directory that is empty, carries
    /// [`OUTPUT_MARKER`], or is a legacy output folder (`metrics.json` or
    /// `summary.json` and only files) — anything else is refused rather than
    /// replaced. Orphans of killed writers are handled first: with `target`
    /// missing, its backup is restored; every other staging or backup
    /// folder of this target is removed.
    ///
    /// # Errors
    /// [`Error::Output`] naming the path and why; [`Error::Io`].
    pub fn begin(target: &Path) -> Result<Self, Error> {
        let name = folder_name(target)?;
        let (parent, lock) = lock_and_recover(target, &name)?;
        if target.exists() || target.is_symlink() {
            let meta = std::fs::symlink_metadata(target).map_err(io_err(target))?;
            if !meta.is_dir() {
                return Err(output_err(
                    target,
                    "exists and is not a directory (a file or a symbolic link); \
                     refusing to replace it",
                ));
            }
            if !replaceable(target)? {
                return Err(output_err(
                    target,
                    format!(
                        "exists, is not empty and is not a neurobarrier output folder \
                         (no {OUTPUT_MARKER}); refusing to replace it — choose another \
                         folder or remove it"
                    ),
                ));
            }
        }
        let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
        let stage = parent.join(format!(".{name}{STAGE_INFIX}{}.{n}", std::process::id()));
        std::fs::create_dir(&stage).map_err(|error| {
            output_err(
                &stage,
                format!("cannot create the staging folder (is the parent writable?): {error}"),
            )
        })?;
        let staged = Self {
            target: target.to_path_buf(),
            parent,
            name,
            stage,
            _lock: lock,
            committed: false,
        };
        staged.write_file(OUTPUT_MARKER, b"written by neurobarrier; this folder is replaced as a whole by the next run into it\n")?;
        Ok(staged)
    }

    /// The staging folder: write the new set here.
    pub fn path(&self) -> &Path {
        &self.stage
    }

    /// Writes `bytes` to `name` in the staging folder and syncs it. `name`
    /// must be one component ([`check_component`], hidden names allowed
    /// only for [`OUTPUT_MARKER`]).
    ///
    /// # Errors
    /// [`Error::Output`] for a bad name, [`Error::Io`].
    pub fn write_file(&self, name: &str, bytes: &[u8]) -> Result<(), Error> {
        if name != OUTPUT_MARKER {
            check_component(name).map_err(|r| output_err(&self.stage.join(name), r))?;
        }
        let p = self.stage.join(name);
        write_synced(&p, bytes).map_err(io_err(&p))
    }

    /// Swaps the staging folder in: see [`StagedDir::commit_observed`].
    ///
    /// # Errors
    /// As [`StagedDir::commit_observed`].
    pub fn commit(self) -> Result<(), Error> {
        self.commit_observed(|_| {})
    }

    /// Swaps the staging folder in, calling `observe` after each step: an
    /// existing target is renamed to `.<name>.nb-backup.<pid>.<n>`
    /// ([`CommitPhase::TargetMovedToBackup`]), the staging folder is renamed
    /// to the target ([`CommitPhase::StageInPlace`]), and the backup is
    /// removed. If the second rename fails, the backup is renamed back.
    ///
    /// # Errors
    /// [`Error::Io`] naming the path; the old set is then still whole
    /// (in place, or in the backup folder the next `begin` restores).
    pub fn commit_observed(mut self, mut observe: impl FnMut(CommitPhase)) -> Result<(), Error> {
        sync_dir(&self.stage);
        let backup = self.target.exists().then(|| {
            let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
            self.parent.join(format!(
                ".{}{BACKUP_INFIX}{}.{n}",
                self.name,
                std::process::id()
            ))
        });
        if let Some(b) = &backup {
            std::fs::rename(&self.target, b).map_err(io_err(&self.target))?;
            observe(CommitPhase::TargetMovedToBackup);
        }
        if let Err(error) = std::fs::rename(&self.stage, &self.target) {
            if let Some(b) = &backup {
                let _ = std::fs::rename(b, &self.target);
            }
            return Err(Error::Io {
                path: self.target.clone(),
                error,
            });
        }
        self.committed = true;
        sync_dir(&self.parent);
        observe(CommitPhase::StageInPlace);
        if let Some(b) = &backup {
            std::fs::remove_dir_all(b).map_err(io_err(b))?;
        }
        Ok(())
    }
}

impl Drop for StagedDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.stage);
        }
        // Unlock explicitly rather than by closing: an unlock frees the lock
        // for every descriptor of the open file, so a child process forked by
        // any thread meanwhile (e.g. `git` for the provenance) that has not
        // exec'd yet cannot keep the target locked after this writer is done.
        let _ = self._lock.unlock();
    }
}

/// Best-effort `fsync` of a directory (Unix), so renames inside it persist.
fn sync_dir(dir: &Path) {
    #[cfg(unix)]
    if let Ok(f) = File::open(dir) {
        let _ = f.sync_all();
    }
    #[cfg(not(unix))]
    let _ = dir;
}

/// The last component of `target` as a folder name.
fn folder_name(target: &Path) -> Result<String, Error> {
    match target.components().next_back() {
        Some(Component::Normal(n)) => n
            .to_str()
            .map(str::to_owned)
            .ok_or_else(|| output_err(target, "the folder name is not valid UTF-8")),
        _ => Err(output_err(
            target,
            "names no folder that can be replaced (`.`, `..` or a root); give a sub-folder",
        )),
    }
}

/// Creates the parent, takes the target's lock and handles orphans.
fn lock_and_recover(target: &Path, name: &str) -> Result<(PathBuf, File), Error> {
    let parent = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(io_err(&parent))?;
    if !parent.is_dir() {
        return Err(output_err(&parent, "is not a directory"));
    }
    let lock_path = parent.join(format!(".{name}{LOCK_SUFFIX}"));
    let lock = File::options()
        .create(true)
        .truncate(false)
        .write(true)
        .open(&lock_path)
        .map_err(io_err(&lock_path))?;
    // A lock can look held for a moment after its writer let go: a child
    // process forked meanwhile (e.g. `git describe` for the provenance)
    // shares the open file until it execs. `StagedDir`'s drop unlocks
    // explicitly, which frees the child's copy too; a writer that ended
    // without it (killed) can still leave one. Retry briefly before refusing.
    let mut tries = 0;
    let locked = loop {
        match lock.try_lock() {
            Err(std::fs::TryLockError::WouldBlock) if tries < LOCK_RETRIES => {
                tries += 1;
                std::thread::sleep(LOCK_RETRY_PAUSE);
            }
            other => break other,
        }
    };
    match locked {
        Ok(()) => {}
        Err(std::fs::TryLockError::WouldBlock) => {
            return Err(output_err(
                target,
                format!(
                    "another process is writing into it (lock {} is held)",
                    lock_path.display()
                ),
            ));
        }
        Err(std::fs::TryLockError::Error(error)) => {
            return Err(Error::Io {
                path: lock_path,
                error,
            });
        }
    }
    recover_locked(target, &parent, name)?;
    Ok((parent, lock))
}

/// Restores or cleans what killed writers left for `target`, under its lock:
/// with `target` missing, a backup (there is at most one unless several
/// writers were killed; the last by name is taken) becomes the target again; every
/// remaining staging and backup folder is removed. [`StagedDir::begin`]
/// calls this; call it directly to repair a folder without writing.
///
/// # Errors
/// [`Error::Output`] if another process holds the lock; [`Error::Io`].
pub fn recover(target: &Path) -> Result<(), Error> {
    lock_and_recover(target, &folder_name(target)?).map(drop)
}

fn recover_locked(target: &Path, parent: &Path, name: &str) -> Result<(), Error> {
    let (stages, mut backups) = orphans(parent, name)?;
    if !target.exists()
        && !target.is_symlink()
        && let Some(newest) = backups.pop()
    {
        std::fs::rename(&newest, target).map_err(io_err(&newest))?;
    }
    for d in stages.iter().chain(&backups) {
        std::fs::remove_dir_all(d).map_err(io_err(d))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh, empty directory of the calling test's own (a unique name, so
    /// no other test or process shares it), removed when it drops.
    fn tmp(tag: &str) -> tempfile::TempDir {
        tempfile::Builder::new()
            .prefix(&format!("nb-out-{tag}-"))
            .tempdir()
            .unwrap()
    }

    /// The entries of `dir`, sorted.
    fn names(dir: &Path) -> Vec<String> {
        let set: std::collections::BTreeSet<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        set.into_iter().collect()
    }

    #[test]
    fn components_refuse_paths() {
        for bad in [
            "", ".", "..", "../x", "/abs", "a/b", "a\\b", "c:", ".hidden", "x\0y", "a\nb",
        ] {
            assert!(check_component(bad).is_err(), "{bad:?}");
        }
        assert!(check_component(&"a".repeat(256)).is_err());
        for good in ["paper-dcrbf", "run 1", "σ=0.1", "a.b"] {
            assert!(check_component(good).is_ok(), "{good:?}");
        }
        for text in ["../../../x", "/etc/passwd", "..", "", "a/b\\c", "...x"] {
            let s = sanitise_component(text);
            assert!(check_component(&s).is_ok(), "{text:?} → {s:?}");
        }
        assert_eq!(sanitise_component("noise_sigma=0.1"), "noise_sigma=0.1");
    }

    #[test]
    fn swap_replaces_the_whole_set_and_leaves_no_temporaries() {
        let root_dir = tmp("swap");
        let root = root_dir.path().to_path_buf();
        let target = root.join("out");
        let a = StagedDir::begin(&target).unwrap();
        a.write_file("old.csv", b"1").unwrap();
        a.write_file("common", b"old").unwrap();
        a.commit().unwrap();
        assert_eq!(names(&target), [OUTPUT_MARKER, "common", "old.csv"]);
        let b = StagedDir::begin(&target).unwrap();
        b.write_file("common", b"new").unwrap();
        // Until the commit the old set is in place.
        assert_eq!(std::fs::read(target.join("common")).unwrap(), b"old");
        b.commit().unwrap();
        assert_eq!(names(&target), [OUTPUT_MARKER, "common"], "no stale file");
        assert_eq!(std::fs::read(target.join("common")).unwrap(), b"new");
        assert_eq!(names(&root), [".out.nb-lock", "out"]);
        // Dropped uncommitted: the target is untouched and the stage gone.
        let c = StagedDir::begin(&target).unwrap();
        c.write_file("common", b"newer").unwrap();
        drop(c);
        assert_eq!(std::fs::read(target.join("common")).unwrap(), b"new");
        assert_eq!(names(&root), [".out.nb-lock", "out"]);
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn refuses_what_it_must_not_replace() {
        let root_dir = tmp("refuse");
        let root = root_dir.path().to_path_buf();
        let file = root.join("file");
        std::fs::write(&file, b"x").unwrap();
        let e = StagedDir::begin(&file).unwrap_err();
        assert!(
            matches!(&e, Error::Output { path, .. } if path == &file),
            "{e}"
        );
        let foreign = root.join("home");
        std::fs::create_dir_all(foreign.join("docs")).unwrap();
        std::fs::write(foreign.join("notes.txt"), b"mine").unwrap();
        let e = StagedDir::begin(&foreign).unwrap_err();
        assert!(e.to_string().contains("refusing to replace"), "{e}");
        assert!(foreign.join("notes.txt").is_file());
        for dot in [root.join("."), root.join("..")] {
            assert!(matches!(StagedDir::begin(&dot), Err(Error::Output { .. })));
        }
        // A second writer while the first holds the lock.
        let t = root.join("busy");
        let first = StagedDir::begin(&t).unwrap();
        let e = StagedDir::begin(&t).unwrap_err();
        assert!(e.to_string().contains("another process"), "{e}");
        drop(first);
        // Bad names inside the stage.
        let s = StagedDir::begin(&t).unwrap();
        for bad in ["../x", "/x", "a/b"] {
            assert!(matches!(s.write_file(bad, b""), Err(Error::Output { .. })));
        }
        drop(s);
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn orphans_are_restored_or_cleaned() {
        let root_dir = tmp("orphans");
        let root = root_dir.path().to_path_buf();
        let target = root.join("out");
        // A killed writer between the two renames: target missing, backup
        // holds the old set, a complete-or-not stage lies beside it.
        let backup = root.join(".out.nb-backup.999999.0");
        std::fs::create_dir_all(&backup).unwrap();
        std::fs::write(backup.join("old"), b"1").unwrap();
        std::fs::create_dir_all(root.join(".out.nb-stage.999999.1")).unwrap();
        // Another target's temporaries are not touched.
        std::fs::create_dir_all(root.join(".other.nb-stage.1.0")).unwrap();
        recover(&target).unwrap();
        assert_eq!(names(&target), ["old"]);
        assert_eq!(names(&root), [".other.nb-stage.1.0", ".out.nb-lock", "out"]);
        // With the target present, a leftover backup and stage are removed.
        std::fs::create_dir_all(root.join(".out.nb-backup.999999.2")).unwrap();
        std::fs::create_dir_all(root.join(".out.nb-stage.999999.3")).unwrap();
        recover(&target).unwrap();
        assert_eq!(names(&target), ["old"]);
        assert_eq!(names(&root), [".other.nb-stage.1.0", ".out.nb-lock", "out"]);
        std::fs::remove_dir_all(&root).unwrap();
    }
}
