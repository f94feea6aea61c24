#![doc = include_str!("../README.md")]

pub mod tune;

pub use tune::{
    Budget, EdgeContact, Evaluation, Param, SearchSpace, Side, TuneError, TuneReport, Widening,
    tune,
};
