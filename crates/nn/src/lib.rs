#![doc = include_str!("../README.md")]

pub mod network;

pub use network::{LearningGain, RbfNetwork, SigmaModification, Weights};
