//! The controller comparison study (`cargo xtask compare`, issues 13 and
//! 24; design in `docs/compare.md`): every law of [`Law`] on the paper's
//! 2-link arm and the 7-DOF Panda, on scenarios drawn from a stated
//! distribution ([`scenarios`]), tuned by the stats crate's bracketing
//! Nelder–Mead on *training* scenarios, and measured on *held-out*
//! scenarios under every [`Condition`], with bootstrap intervals, paired
//! tests with Holm's correction and TOST ([`analysis`]), Pareto fronts,
//! a sampling-rate and delay frontier and a model-error sweep ([`run`]).
//!
//! Modules: [`design`] (robots, laws, conditions, sizes, options),
//! [`scenarios`] (the distribution and the sampler), [`simulate`] (one
//! run and the stability screen), [`run`] (the phases), [`analysis`] (the
//! statistics), [`report`] (`report.md`, `metrics.json`, figures) and
//! [`conclusions`] (the generated answers).

use std::path::PathBuf;

use anyhow::Result;

use crate::harness::{Progress, output};

pub mod analysis;
pub mod conclusions;
pub mod design;
pub mod nan;
pub mod report;
pub mod results;
pub mod run;
pub mod scenarios;
pub mod simulate;

pub use design::{CompareOptions, Condition, Law, Robot, Sizes};
pub use results::Study;
pub use run::run_study;
pub use scenarios::{Distribution, ScenarioSets, TrainingScenarios, Variant};

/// Re-renders `report.md`, `summary.json` and the figures of a study
/// already written to `dir` from its `metrics.json` (no simulation):
/// the same outputs a run writes, from the same results.
///
/// # Errors
/// If `metrics.json` cannot be read or parsed, or an output cannot be written.
pub fn render(dir: &std::path::Path, models_dir: &std::path::Path) -> Result<String> {
    use anyhow::Context as _;
    let path = dir.join("metrics.json");
    let text =
        std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let v: serde_json::Value =
        serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))?;
    let study: Study = serde_json::from_value(v["study"].clone())
        .with_context(|| format!("{}: `study` is not a study's results", path.display()))?;
    let markdown = report::markdown(&study);
    plot::atomic::write(&dir.join("report.md"), markdown.as_bytes())?;
    let summary = report::summary_json(&study, models_dir)?;
    plot::atomic::write(&dir.join("summary.json"), summary.as_bytes())?;
    report::figures(dir, &study)?;
    Ok(markdown)
}

/// What [`compare`] ran and wrote.
#[derive(Debug, Clone)]
pub struct CompareResult {
    /// The output directory.
    pub out: PathBuf,
    /// `report.md`'s text.
    pub markdown: String,
    /// The results.
    pub study: Study,
}

/// Runs the study ([`run_study`]) and writes `report.md`, `metrics.json`
/// (with provenance), `summary.json` (what the README's block is checked
/// against), the figures and the plants' URDFs (`urdf/`) into
/// `opts.out`, replaced as a whole ([`sim::output::StagedDir`]).
///
/// # Errors
/// As [`run_study`], or if an output cannot be written.
pub fn compare(opts: &CompareOptions, progress: Option<Progress<'_>>) -> Result<CompareResult> {
    let stage = output::begin(&opts.out, &[])?;
    let urdf = stage.path().join("urdf");
    let study = run_study(opts, &urdf, progress)?;
    let markdown = report::markdown(&study);
    output::write_file(&stage, "report.md", markdown.as_bytes())?;
    let json = report::metrics_json(&study, &opts.models_dir)?;
    output::write_file(&stage, "metrics.json", json.as_bytes())?;
    let summary = report::summary_json(&study, &opts.models_dir)?;
    output::write_file(&stage, "summary.json", summary.as_bytes())?;
    report::figures(stage.path(), &study)?;
    output::commit(stage)?;
    Ok(CompareResult {
        out: opts.out.clone(),
        markdown,
        study,
    })
}
