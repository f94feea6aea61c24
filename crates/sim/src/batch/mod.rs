//! The batched engine (issue 27): runs of one scenario structure stepped in
//! lockstep, [`LANES`](control::batch::LANES) runs per group laid out as
//! structure of arrays over the runs. [`plant`] holds the plant side
//! ([`LanePlant`]); the controller side is `control::batch`.

pub mod plant;
pub mod rigid_lanes;

pub use plant::{LanePlant, PerLanePlant};
pub use rigid_lanes::{LanePlantError, LaneRigidBodyPlant};
