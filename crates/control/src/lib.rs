#![doc = include_str!("../README.md")]
#![cfg_attr(not(feature = "std"), no_std)]
// Per-joint laws index several parallel slices (x1, x2, x_d, gains) by joint;
// index loops state that more plainly than zipped iterators.
#![allow(clippy::needless_range_loop)]

extern crate alloc;

pub mod backstepping;
pub mod barrier;
pub mod batch;
pub mod controller;
pub mod error;
pub mod iblf;
pub mod iblf_controller;
mod iblf_lanes;
pub mod law;
mod log1p_poly;
pub mod log_blf;
mod network_input;
pub mod network_part;
pub mod registry;
pub mod spec;
pub mod tau2;
pub mod validation;
pub mod virtual_control;

pub use backstepping::{BacksteppingController, BacksteppingParams};
pub use barrier::{Barrier, BarrierController, BarrierError, BarrierLaw, FormKind, Profile};
pub use controller::{Controller, Diagnostics, InputLayout, Reference};
pub use error::{ConfigError, StepError};
pub use iblf_controller::{DcrbfError, IblfController, IblfParams};
pub use law::{Core, Law};
pub use log_blf::{LogBlfController, LogBlfParams};
pub use network_part::{AdaptScheme, NetworkPart, NoNetwork};
pub use registry::{LawArgs, LawError, LawInfo, LawParams, LawRegistry, ParamValue};
pub use spec::{
    BoxedController, ControllerSpec, CustomLaw, LawSpec, MakeLaw, Network, NetworkKind,
    NetworkSize, NetworkSpec, ParseNameError,
};
pub use tau2::{DEFAULT_Z_THRESHOLD, Tau2Form, Tau2Kind};
pub use validation::{check_assumption1, check_initial_state, check_reference};

/// The instruction set of the step's kernels, chosen once per controller at
/// construction: with the `std` feature AVX2 where the CPU has it (std's
/// run-time detection), else the portable baseline; without `std` always the
/// portable baseline ([`pulp::Arch::Scalar`]), whose results are the same bit
/// for bit (see [`IblfController::use_portable_path`]).
pub(crate) fn detected_arch() -> pulp::Arch {
    #[cfg(feature = "std")]
    {
        pulp::Arch::new()
    }
    #[cfg(not(feature = "std"))]
    {
        pulp::Arch::Scalar
    }
}

/// Inputs per joint of each sub-network, `ξ_i = [·, ·, α_i, α̇_i]` (Fig. 2,
/// eqs 24–26): the network input `Z` has length `INPUTS_PER_JOINT · n`.
pub const INPUTS_PER_JOINT: usize = 4;
