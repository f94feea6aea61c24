#![doc = include_str!("../README.md")]

pub mod compare;
pub mod harness;
pub mod paper;
pub mod scaling;
pub mod summary;
pub mod sweep;

pub use compare::{CompareOptions, CompareResult, compare};
pub use harness::{PROGRESS_EVERY, Progress, run_scenario};
pub use paper::{ReproduceOptions, Reproduction, reproduce_paper};
pub use scaling::bench::{BenchStepOptions, bench_dynamics, bench_step};
pub use scaling::{ScalingOptions, ScalingResult, scaling};
pub use sweep::{SweepOptions, SweepResult, sweep, sweep_with};
