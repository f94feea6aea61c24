//! The controller comparison study (`cargo xtask compare`, issue 13;
//! design in `docs/compare.md`): controllers × conditions × noise seeds on
//! the paper's 2-link arm and the 7-DOF Panda, every learning parameter
//! tuned by a small stated grid on *training* seeds for one objective, the
//! results reported on *held-out* seeds.
//!
//! * Controllers ([`ControllerId`]): iBLF + DCRBF, iBLF + conventional RBF
//!   (2-link only: `2^{4n}` nodes do not fit for the Panda), both with and
//!   without input normalisation (`network.input_normalisation`), the
//!   regressor-scale-matched RBF (paper gains only; scale from
//!   [`crate::paper::approx_samples::regressor_stats`]), iBLF without a network,
//!   log-BLF + DCRBF, plain backstepping + DCRBF, and the model-based
//!   references computed torque and PD + gravity compensation
//!   ([`sim::model_based`]).
//! * Conditions ([`Condition`]): the paper's gains, low gains, a 30 %
//!   payload mismatch, the barrier stress, an incommensurate disturbance,
//!   measurement noise.
//! * Tuning ([`tune`]): the grid of [`grid`] on [`TrainingSeeds`] for
//!   `J = mean_i RMS e_i + λ ∫ Σ τ_i² dt` ([`CompareOptions::effort_penalty`]);
//!   [`TrainingSeeds`] can only be taken from a [`SeedSets`], whose two sets
//!   are disjoint by construction, so tuning cannot read a held-out seed.
//!
//! Every run goes through [`crate::harness::run_scenario`] (a scenario built with
//! [`sim::Scenario::from_config`]); the runs of one phase are spread over
//! rayon's pool. [`compare`] writes `report.md`, `metrics.json` and the
//! figures ([`crate::compare::report`]) into one [`sim::output::StagedDir`].
//!
//! Modules: [`study`] (the design and the result types), [`run`] (the
//! runs and the tuning), [`report`] (`report.md`, `metrics.json`, figures).

use std::path::PathBuf;

use anyhow::Result;

use crate::harness::{Progress, output};

pub mod report;
pub mod run;
pub mod study;

pub use run::{
    aggregate, condition_config, controller_config, input_ranges, measure, regressor_ratio,
    run_study, tune,
};
pub use study::{
    Aggregate, CT_OMEGAS, CompareOptions, Comparison, Condition, ControllerId, Entry, K2_FACTORS,
    PD_FACTORS, Q_FACTORS, RegressorScale, Robot, RunResult, SeedSets, THETA_FACTORS,
    TrainingSeeds, Tuning, grid, on_aggressive_edge, set_text,
};

/// What [`compare`] ran and wrote.
#[derive(Debug, Clone)]
pub struct CompareResult {
    /// The output directory.
    pub out: PathBuf,
    /// `report.md`'s text.
    pub markdown: String,
    /// The results.
    pub comparison: Comparison,
}

/// Runs the study ([`run_study`]) and writes `report.md`, `metrics.json`
/// (with provenance) and the figures `compare-<robot>.{png,svg}` into
/// `opts.out`, replaced as a whole ([`sim::output::StagedDir`]).
///
/// # Errors
/// As [`run_study`], or if an output cannot be written.
pub fn compare(opts: &CompareOptions, progress: Option<Progress<'_>>) -> Result<CompareResult> {
    let stage = output::begin(&opts.out, &[])?;
    let comparison = run_study(opts, progress)?;
    let markdown = report::markdown(&comparison);
    output::write_file(&stage, "report.md", markdown.as_bytes())?;
    let json = report::metrics_json(&comparison, &opts.models_dir)?;
    output::write_file(&stage, "metrics.json", json.as_bytes())?;
    report::figures(stage.path(), &comparison)?;
    output::commit(stage)?;
    Ok(CompareResult {
        out: opts.out.clone(),
        markdown,
        comparison,
    })
}
