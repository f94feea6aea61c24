#![doc = include_str!("../README.md")]

mod aba;
mod coriolis;
mod crba;
mod data;
mod energy;
mod error;
mod jacobian;
mod kinematics;
pub mod lanes;
mod loader;
mod mimic;
mod model;
mod nle;
pub mod regressor;
mod regular;
mod rnea;
pub mod spatial;
mod warning;

pub use aba::{
    forward_dynamics, forward_dynamics_aba, forward_dynamics_cholesky,
    forward_dynamics_with_forces, try_forward_dynamics,
};
pub use coriolis::coriolis_matrix;
pub use crba::crba;
pub use data::Data;
pub use energy::{kinetic_energy, potential_energy, root_potential_energy};
pub use error::ModelError;
/// Bounded reads of user files (URDF, scenario and states files) and checked buffer
/// sizes: the workspace's IO layer, [`neurobarrier_fileio::read`], re-exported under
/// its historical path.
pub use fileio::read as input;
pub use jacobian::{ReferenceFrame, frame_jacobian, frame_jacobian_in};
pub use kinematics::forward_kinematics;
pub use lanes::{
    Backend, LaneData, LaneModel, LaneModelError, aba_lanes, crba_lanes, gravity_lanes,
};
pub use model::{
    DEFAULT_MAX_DOF, DEFAULT_MAX_XML_DEPTH, JointInfo, JointKind, JointLimits, LinkId, LoadOptions,
    MAX_GRAVITY, MAX_INERTIA, MAX_LENGTH, MAX_MASS, MimicJoint, Model, Payload,
};
pub use nle::{generalized_gravity, nonlinear_effects};
pub use regressor::{
    PARAMETER_NAMES, PARAMS_PER_BODY, dynamic_parameters, dynamic_parameters_into,
    joint_torque_regressor, rnea_slotine_li, slotine_li_regressor,
};
pub use regular::check_regular;
pub use rnea::{rnea, rnea_with_forces};
pub use warning::LoadWarning;
