//! Writing a run to disk: `trace.csv`, `metrics.json`, `scenario.toml` (a
//! copy of the scenario with a provenance header) and, when collected,
//! `approximation_samples.csv`.
//!
//! An output folder is replaced as a whole ([`StagedDir`], from the IO layer
//! `neurobarrier-fileio`): the new set is written into a fresh staging folder
//! beside the target, then swapped in under the target's lock, so at every
//! instant either the old set or the new set is whole on disk.

use std::path::Path;

use serde::Serialize;

use crate::error::SimError;
use crate::metrics::Metrics;
use crate::run::{RunOutput, run};
use crate::scenario::Scenario;

// The generic IO this module builds on lives in the IO layer, `neurobarrier-fileio`;
// re-exported here so that `sim::output::…` keeps naming the whole output story
// (each name is used through this path: by experiments, xtask, the tests or sim).
pub use fileio::atomic::write_atomic;
pub use fileio::provenance::{git_commit, git_dirty, utc_now};
pub use fileio::staged::{
    CommitPhase, OUTPUT_MARKER, StagedDir, check_component, recover, sanitise_component,
};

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

/// The file of the approximation samples `(Z, F(Z))` (the paper's Fig. 6)
/// in a run's output folder (`fig6_samples.csv` before the rename).
pub const APPROXIMATION_FILE: &str = "approximation_samples.csv";

/// The files of a run's output set, serialised: `trace.csv`, `metrics.json`
/// (metrics + provenance), `scenario.toml` (copy with provenance header)
/// and, if collected, `approximation_samples.csv`.
///
/// # Errors
/// [`SimError::Serialize`].
pub fn output_files(
    s: &Scenario,
    out: &RunOutput,
) -> Result<Vec<(&'static str, Vec<u8>)>, SimError> {
    let prov = Provenance::of(s);
    let ser = |what: &'static str| {
        move |e: std::io::Error| SimError::Serialize {
            what,
            message: e.to_string(),
        }
    };
    let mut csv = Vec::new();
    out.trace.write_csv(&mut csv).map_err(ser("trace.csv"))?;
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
    if let Some(f6) = &out.approximation {
        let mut b = Vec::new();
        f6.write_csv(&mut b).map_err(ser(APPROXIMATION_FILE))?;
        files.push((APPROXIMATION_FILE, b));
    }
    Ok(files)
}

/// Writes the run's [`output_files`] into a staging folder (no commit), so
/// that a caller can add files (figures) before [`StagedDir::commit`].
///
/// # Errors
/// [`SimError::Io`] / [`SimError::Serialize`].
pub fn write_outputs_into(
    stage: &StagedDir,
    s: &Scenario,
    out: &RunOutput,
) -> Result<(), SimError> {
    for (name, bytes) in output_files(s, out)? {
        stage.write_file(name, &bytes)?;
    }
    Ok(())
}

/// Replaces the folder `dir` with the run's [`output_files`] as a whole
/// ([`StagedDir`]): afterwards `dir` holds exactly the new set (and the
/// [`OUTPUT_MARKER`]); on failure, or if the process is killed, the old set
/// stays whole.
///
/// # Errors
/// [`SimError::Output`] / [`SimError::Io`] / [`SimError::Serialize`].
pub fn write_outputs(dir: &Path, s: &Scenario, out: &RunOutput) -> Result<(), SimError> {
    let stage = StagedDir::begin(dir)?;
    write_outputs_into(&stage, s, out)?;
    Ok(stage.commit()?)
}

/// Load → validate → check the output folder → run → write, in that order:
/// an invalid scenario returns its [`crate::ScenarioError`] before anything
/// touches `out_dir`, and an unusable `out_dir` is reported before the run.
///
/// # Errors
/// [`SimError::Scenario`] for an invalid scenario, others from [`write_outputs`].
pub fn simulate_file(scenario: &Path, out_dir: &Path) -> Result<RunOutput, SimError> {
    let s = Scenario::from_file(scenario)?;
    let stage = StagedDir::begin(out_dir)?;
    let out = run(&s)?;
    write_outputs_into(&stage, &s, &out)?;
    stage.commit()?;
    Ok(out)
}
