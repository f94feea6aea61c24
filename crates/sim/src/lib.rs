#![doc = include_str!("../README.md")]

pub mod actuator;
pub mod analysis;
pub mod barrier;
pub mod batch;
pub mod build;
pub mod computed_torque_integral;
pub mod config;
pub mod disturbance;
mod diverged;
pub mod env;
pub mod error;
pub mod external;
pub mod integrator;
pub mod limits;
pub mod measurement;
pub mod metrics;
pub mod model_based;
pub mod output;
pub mod plant;
pub mod reference;
pub mod rigid_body;
pub mod run;
pub mod scenario;
pub mod sensing;
pub mod slotine_li;
mod spectrum;
pub mod stability;
pub mod trace;

pub use actuator::{Actuator, ActuatorSpec};
pub use build::NetworkSize;
pub use config::ScenarioConfig;
pub use env::{ActionMode, Env, EnvOptions, Transition};
pub use error::{ScenarioError, SimError};
pub use external::ExternalLoop;
pub use metrics::{
    BoundsReport, EffortMetrics, Metrics, NEAR_BARRIER_FRACTION, Outcome, ProximityMetrics,
    TransientMetrics, ultimate_bounds,
};
pub use output::{Provenance, simulate_file, write_outputs};
pub use plant::{Dynamics, Integrated, Plant, PlantModel};
pub use reference::SinusoidReference;
pub use rigid_body::RigidBodyPlant;
pub use run::{RunOutput, Simulation, run};
pub use scenario::Scenario;
pub use sensing::{Sensing, SensingSpec};
pub use stability::{VelocityGain, VelocityGainReport, velocity_gain};
pub use trace::{ApproximationSamples, Signal, Trace};
