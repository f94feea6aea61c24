//! The batched engine (issue 27): runs of one scenario structure stepped in
//! lockstep, [`LANES`](control::batch::LANES) runs per group laid out as
//! structure of arrays over the runs. [`plant`] holds the plant side
//! ([`LanePlant`]); the controller side is `control::batch`; [`run`] the
//! loop ([`BatchSimulation`]) that steps them and records every run as the
//! single-run engine does; [`env`] the lane-parallel vector environment
//! ([`VecEnv`], [`crate::Env`]'s semantics per environment).

pub mod env;
mod factory;
pub mod plant;
pub mod rigid_lanes;
pub mod run;

pub use env::{PARALLEL_GROUPS, StepOut, VecEnv};
pub use plant::{LanePlant, PerLanePlant};
pub use rigid_lanes::{ForceTape, LanePlantError, LaneRigidBodyPlant};
pub use run::{
    BatchError, BatchSimulation, Structure, fallback_reason, group_controller, group_plant,
    group_plant_at, run_batch, run_batch_with_plants,
};
