//! Output folders of the studies: every study replaces its folder as a
//! whole through [`sim::output::StagedDir`] (taken with [`begin`] before
//! any work, so an unusable folder is reported before the runs; files go
//! into the staging folder; [`sim::output::StagedDir::commit`] swaps it in).
//! [`write_run`] adds one run's output set as a subfolder of a stage.

use std::path::Path;

use anyhow::{Result, anyhow};
use sim::output::{OUTPUT_MARKER, StagedDir};
use sim::{RunOutput, Scenario};

/// The text of the [`OUTPUT_MARKER`] files the studies write (the same as
/// [`StagedDir::begin`]'s).
pub(crate) const MARKER_TEXT: &[u8] =
    b"written by neurobarrier; this folder is replaced as a whole by the next run into it\n";

/// Begins replacing the folder `out` ([`StagedDir::begin`]), the error as
/// [`anyhow::Error`]. `legacy` names the files a folder written by an
/// earlier version of the same study holds (before studies replaced their
/// folders as a whole, they did not mark them): an unmarked `out` that holds
/// every one of them and otherwise only files and marked subfolders is
/// marked first ([`adopt_legacy`]), so rerunning a study into its old
/// folder replaces it rather than being refused.
///
/// # Errors
/// As [`StagedDir::begin`]: `out` is not a replaceable output folder, or
/// its parent is not writable.
pub fn begin(out: &Path, legacy: &[&str]) -> Result<StagedDir> {
    adopt_legacy(out, legacy)?;
    StagedDir::begin(out).map_err(|e| anyhow!("{e}"))
}

/// Marks `out` with [`OUTPUT_MARKER`] if it is an unmarked folder of an
/// earlier version of a study: it holds every file of `legacy` (non-empty)
/// and nothing but regular files and subfolders that carry the marker
/// themselves (the per-run folders). Returns whether it marked `out`;
/// anything else (missing, marked already, foreign content) is left alone
/// for [`StagedDir::begin`] to judge.
///
/// # Errors
/// `out` cannot be read, or the marker cannot be written.
pub fn adopt_legacy(out: &Path, legacy: &[&str]) -> Result<bool> {
    if legacy.is_empty() || !out.is_dir() || out.is_symlink() || out.join(OUTPUT_MARKER).exists() {
        return Ok(false);
    }
    let entries = std::fs::read_dir(out).map_err(|e| anyhow!("reading {}: {e}", out.display()))?;
    for e in entries {
        let e = e.map_err(|e| anyhow!("reading {}: {e}", out.display()))?;
        let kind = e
            .file_type()
            .map_err(|err| anyhow!("reading {}: {err}", e.path().display()))?;
        let marked_dir = kind.is_dir() && e.path().join(OUTPUT_MARKER).is_file();
        if !(kind.is_file() || marked_dir) {
            return Ok(false);
        }
    }
    if !legacy.iter().all(|f| out.join(f).is_file()) {
        return Ok(false);
    }
    sim::output::write_atomic(&out.join(OUTPUT_MARKER), MARKER_TEXT).map_err(|e| anyhow!("{e}"))?;
    Ok(true)
}

/// Writes `bytes` to `name` in the stage, the error as [`anyhow::Error`].
///
/// # Errors
/// As [`StagedDir::write_file`].
pub fn write_file(stage: &StagedDir, name: &str, bytes: &[u8]) -> Result<()> {
    stage.write_file(name, bytes).map_err(|e| anyhow!("{e}"))
}

/// Commits the stage ([`StagedDir::commit`]), the error as [`anyhow::Error`].
///
/// # Errors
/// As [`StagedDir::commit`]; the old folder is then still whole.
pub fn commit(stage: StagedDir) -> Result<()> {
    stage.commit().map_err(|e| anyhow!("{e}"))
}

/// Writes run `out` of scenario `s` ([`sim::output::output_files`]: trace,
/// metrics, scenario copy, samples) into the new subfolder `name` of the
/// stage, marked with [`OUTPUT_MARKER`] like a folder of `cargo xtask
/// simulate`, so a later `simulate` into it may replace it.
///
/// # Errors
/// A bad `name` (not one normal path component), a serialisation or a
/// write error, each naming the path.
pub fn write_run(stage: &StagedDir, name: &str, s: &Scenario, out: &RunOutput) -> Result<()> {
    sim::output::check_component(name).map_err(|r| anyhow!("run folder `{name}`: {r}"))?;
    let dir = stage.path().join(name);
    std::fs::create_dir(&dir).map_err(|e| anyhow!("creating {}: {e}", dir.display()))?;
    let files = sim::output::output_files(s, out).map_err(|e| anyhow!("{e}"))?;
    for (file, bytes) in std::iter::once((OUTPUT_MARKER, MARKER_TEXT.to_vec())).chain(files) {
        sim::output::write_atomic(&dir.join(file), &bytes).map_err(|e| anyhow!("{e}"))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh folder of this test's own (unique name), removed when the
    /// returned guard drops.
    fn scratch(name: &str) -> tempfile::TempDir {
        tempfile::Builder::new()
            .prefix(&format!("nb-output-{name}-"))
            .tempdir()
            .unwrap()
    }

    #[test]
    fn an_old_study_folder_is_adopted_and_then_replaced_as_a_whole() {
        let root_dir = scratch("adopt");
        let root = root_dir.path();
        let out = root.join("paper");
        std::fs::create_dir_all(out.join("dcrbf")).unwrap();
        std::fs::write(out.join("dcrbf").join(OUTPUT_MARKER), b"x").unwrap();
        for f in ["metrics.json", "report.md", "fig4a.png"] {
            std::fs::write(out.join(f), b"old").unwrap();
        }
        // Not every signature file: left alone, and StagedDir refuses it
        // (a subfolder means it is no legacy single-folder output).
        assert!(!adopt_legacy(&out, &["metrics.json", "provenance.json"]).unwrap());
        assert!(begin(&out, &[]).is_err());
        // With them all it is marked, so the next run replaces it.
        std::fs::write(out.join("provenance.json"), b"old").unwrap();
        let stage = begin(&out, &["metrics.json", "provenance.json"]).unwrap();
        write_file(&stage, "metrics.json", b"new").unwrap();
        commit(stage).unwrap();
        let mut names: Vec<String> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(
            names,
            [OUTPUT_MARKER, "metrics.json"],
            "the old set is gone"
        );
        assert_eq!(std::fs::read(out.join("metrics.json")).unwrap(), b"new");
    }

    #[test]
    fn a_folder_with_foreign_content_is_never_adopted() {
        let root_dir = scratch("foreign");
        let root = root_dir.path();
        let out = root.join("scaling");
        std::fs::create_dir_all(out.join("notes")).unwrap();
        std::fs::write(out.join("scaling.md"), b"x").unwrap();
        std::fs::write(out.join("scaling.json"), b"x").unwrap();
        // `notes/` carries no marker: someone else's folder.
        assert!(!adopt_legacy(&out, &["scaling.md", "scaling.json"]).unwrap());
        assert!(!out.join(OUTPUT_MARKER).exists());
        assert!(begin(&out, &["scaling.md", "scaling.json"]).is_err());
        assert!(out.join("notes").is_dir(), "nothing was removed");
        // A missing folder is simply created on commit.
        assert!(!adopt_legacy(&root.join("absent"), &["scaling.md"]).unwrap());
    }
}
