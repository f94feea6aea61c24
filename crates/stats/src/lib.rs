#![doc = include_str!("../README.md")]

pub mod ci;
pub mod dist;
mod error;
pub mod pareto;
pub mod tests;
pub mod tune;

pub use error::StatsError;
pub use tune::{
    Budget, EdgeContact, Evaluation, Param, SearchSpace, Side, TuneError, TuneReport, Widening,
    tune,
};
