//! Writing a run to disk: `trace.csv`, `metrics.json`, `scenario.toml` (a
//! copy of the scenario with a provenance header) and, when collected,
//! `fig6_samples.csv`. Every file is written to a temporary file in the
//! target directory and renamed into place only after all of them were
//! written completely, so a failure never leaves a half-written file.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use serde::Serialize;

use crate::error::SimError;
use crate::metrics::Metrics;
use crate::run::{RunOutput, run};
use crate::scenario::Scenario;

/// Where a result came from; in `metrics.json` and atop the scenario copy.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Provenance {
    /// Scenario name.
    pub scenario: String,
    /// Scenario path (or the name given to `from_toml_value`).
    pub scenario_source: String,
    /// Resolved URDF path.
    pub urdf: String,
    /// Effective noise seed (`Scenario::seed`).
    pub seed: u64,
    /// `sim` crate version (the workspace's version).
    pub neurobarrier_version: String,
    /// `git rev-parse HEAD` in the scenario's directory, if obtainable.
    pub git_commit: Option<String>,
    /// UTC time of writing, ISO 8601.
    pub written_utc: Option<String>,
}

impl Provenance {
    /// Provenance of `s`, now.
    pub fn of(s: &Scenario) -> Self {
        Self {
            scenario: s.name().to_owned(),
            scenario_source: s.source_name().to_owned(),
            urdf: s.urdf_path().display().to_string(),
            seed: s.seed,
            neurobarrier_version: env!("CARGO_PKG_VERSION").to_owned(),
            git_commit: git_commit(s.base_dir()),
            written_utc: utc_now(),
        }
    }
}

fn git_commit(dir: &Path) -> Option<String> {
    let out = std::process::Command::new("git")
        .arg("-C")
        .arg(if dir.as_os_str().is_empty() {
            Path::new(".")
        } else {
            dir
        })
        .args(["rev-parse", "HEAD"])
        .stderr(std::process::Stdio::null())
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    let s = String::from_utf8(out.stdout).ok()?.trim().to_owned();
    (s.len() >= 7 && s.bytes().all(|b| b.is_ascii_hexdigit())).then_some(s)
}

/// `YYYY-MM-DDTHH:MM:SSZ` from the system clock (days-to-civil conversion
/// of H. Hinnant's algorithm).
fn utc_now() -> Option<String> {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .ok()?
        .as_secs() as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    Some(format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    ))
}

#[derive(Serialize)]
struct MetricsFile<'a> {
    provenance: &'a Provenance,
    #[serde(flatten)]
    metrics: &'a Metrics,
}

/// The scenario copy: a provenance header (TOML comments) and the scenario
/// text. If `s.seed` differs from the file's `seed`, the text is the parsed
/// scenario re-serialised with the effective seed (comments are lost), so that
/// the copy reproduces the run.
pub fn scenario_copy(s: &Scenario, p: &Provenance) -> Result<String, SimError> {
    let mut out = String::new();
    out.push_str("# Copy of the scenario this run used, written by neurobarrier's sim crate.\n");
    out.push_str(&format!("# source: {}\n", p.scenario_source));
    out.push_str(&format!("# urdf (resolved): {}\n", p.urdf));
    out.push_str(&format!("# seed (effective): {}\n", p.seed));
    out.push_str(&format!(
        "# neurobarrier version: {}\n",
        p.neurobarrier_version
    ));
    out.push_str(&format!(
        "# git commit: {}\n",
        p.git_commit.as_deref().unwrap_or("unknown")
    ));
    out.push_str(&format!(
        "# written (UTC): {}\n",
        p.written_utc.as_deref().unwrap_or("unknown")
    ));
    if s.is_centred() {
        // Only for a centred barrier, so an uncentred copy is unchanged.
        out.push_str(&format!(
            "# barrier centre c (rad, |x1 − c| < k_a): {:?}\n# k_a (resolved, rad): {:?}\n",
            s.barrier_centre(),
            s.ka()
        ));
    }
    out.push_str("# Relative paths are relative to the source's directory, not to this copy.\n\n");
    if s.seed == s.config().seed {
        out.push_str(s.source_text());
    } else {
        let mut c = s.config().clone();
        c.seed = s.seed;
        out.push_str(
            "# (re-serialised with the effective seed; the source's comments are not kept)\n",
        );
        out.push_str(
            &toml::to_string_pretty(&c).map_err(|e| SimError::Serialize {
                what: "scenario copy",
                message: e.to_string(),
            })?,
        );
    }
    if !out.ends_with('\n') {
        out.push('\n');
    }
    Ok(out)
}

/// Distinguishes temporary names made by concurrent writers in one process.
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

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

/// Writes `bytes` to `dest` atomically: a temporary file beside it
/// ([`temp_path_for`]), written and synced, then renamed over `dest`. On
/// failure the temporary file is removed and `dest` is untouched.
///
/// # Errors
/// [`SimError::Io`] naming the path that failed.
pub fn write_atomic(dest: &Path, bytes: &[u8]) -> Result<(), SimError> {
    let tmp = temp_path_for(dest);
    let res = std::fs::File::create(&tmp)
        .and_then(|mut f| {
            f.write_all(bytes)?;
            f.sync_all()
        })
        .map_err(|error| SimError::Io {
            path: tmp.clone(),
            error,
        })
        .and_then(|()| {
            std::fs::rename(&tmp, dest).map_err(|error| SimError::Io {
                path: dest.to_path_buf(),
                error,
            })
        });
    if res.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    res
}

/// Writes `files` (name, bytes) into `dir` atomically as a set: all temp
/// files first (same directory), then the renames. On failure the temp files
/// are removed, and so are the files this call already renamed into place,
/// so either every file is written completely or none of them is.
pub fn write_files_atomically(dir: &Path, files: &[(&str, Vec<u8>)]) -> Result<(), SimError> {
    std::fs::create_dir_all(dir).map_err(|error| SimError::Io {
        path: dir.to_path_buf(),
        error,
    })?;
    let mut temps: Vec<(PathBuf, PathBuf)> = Vec::new();
    let cleanup = |temps: &[(PathBuf, PathBuf)]| {
        for (t, _) in temps {
            let _ = std::fs::remove_file(t);
        }
    };
    for (name, bytes) in files {
        let target = dir.join(name);
        let tmp = temp_path_for(&target);
        let res = std::fs::File::create(&tmp).and_then(|mut f| {
            f.write_all(bytes)?;
            f.sync_all()
        });
        temps.push((tmp.clone(), target));
        if let Err(error) = res {
            cleanup(&temps);
            return Err(SimError::Io { path: tmp, error });
        }
    }
    for (i, (tmp, target)) in temps.iter().enumerate() {
        if let Err(error) = std::fs::rename(tmp, target) {
            // All or nothing: drop the files this call already put in place
            // and the remaining temporaries.
            for (_, done) in &temps[..i] {
                let _ = std::fs::remove_file(done);
            }
            cleanup(&temps[i..]);
            return Err(SimError::Io {
                path: target.clone(),
                error,
            });
        }
    }
    Ok(())
}

/// Writes `trace.csv`, `metrics.json` (metrics + provenance), `scenario.toml`
/// (copy with provenance header) and, if collected, `fig6_samples.csv` into
/// `dir` (created if needed), atomically.
///
/// # Errors
/// [`SimError::Io`] / [`SimError::Serialize`]; no partial file remains.
pub fn write_outputs(dir: &Path, s: &Scenario, out: &RunOutput) -> Result<(), SimError> {
    let prov = Provenance::of(s);
    let mut csv = Vec::new();
    out.trace
        .write_csv(&mut csv)
        .map_err(|error| SimError::Io {
            path: dir.join("trace.csv"),
            error,
        })?;
    let json = serde_json::to_vec_pretty(&MetricsFile {
        provenance: &prov,
        metrics: &out.metrics,
    })
    .map_err(|e| SimError::Serialize {
        what: "metrics.json",
        message: e.to_string(),
    })?;
    let copy = scenario_copy(s, &prov)?;
    let mut files = vec![
        ("trace.csv", csv),
        ("metrics.json", json),
        ("scenario.toml", copy.into_bytes()),
    ];
    if let Some(f6) = &out.fig6 {
        let mut b = Vec::new();
        f6.write_csv(&mut b).map_err(|error| SimError::Io {
            path: dir.join("fig6_samples.csv"),
            error,
        })?;
        files.push(("fig6_samples.csv", b));
    }
    write_files_atomically(dir, &files)
}

/// Load → validate → run → write, in that order: an invalid scenario
/// returns its [`crate::ScenarioError`] before anything touches `out_dir`.
///
/// # Errors
/// [`SimError::Scenario`] for an invalid scenario, others from [`write_outputs`].
pub fn simulate_file(scenario: &Path, out_dir: &Path) -> Result<RunOutput, SimError> {
    let s = Scenario::from_file(scenario)?;
    let out = run(&s)?;
    write_outputs(out_dir, &s, &out)?;
    Ok(out)
}
