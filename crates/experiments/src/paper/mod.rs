//! The paper reproduction (`cargo xtask reproduce-paper`): the five
//! Section 4 runs ([`reproduce`]), the approximation-samples analysis of
//! the `rbf` run ([`approx_samples`]), the paper's figures ([`figures`]),
//! `metrics.json` and the report's tables ([`metrics`]) and the Markdown
//! report ([`report`]).

pub mod approx_samples;
pub mod figures;
pub mod metrics;
pub mod report;
pub mod reproduce;

pub use reproduce::{ReproduceOptions, Reproduction, reproduce_paper};
