//! Constraint forms beyond the paper (issue 28): per-joint moving bounds
//! `k_l(t) < x1 < k_u(t)` ([`profile`]), barrier forms behind one trait
//! ([`forms`]: the integral BLF generalised to asymmetric time-varying
//! bounds, the log BLF, the tan BLF, prescribed performance) and the law
//! that runs any of them ([`BarrierController`]). Equations, sources and
//! the conditions of each guarantee: docs/barriers.md.
//!
//! Time reaches the law through [`crate::Controller::set_time`] (the
//! simulator calls it before every `compute`); the bounds are evaluated
//! into a preallocated buffer, so the step stays allocation-free.

use alloc::string::String;

pub mod controller;
pub mod dual;
pub mod forms;
pub mod profile;
pub mod velocity;

pub use controller::{BarrierController, BarrierLaw, BarrierParams};
pub use forms::{
    BarrierForm, FormKind, IntegralBlf, JointInput, JointOutput, LogBlf, PrescribedPerformance,
    TanBlf,
};
pub use profile::{Barrier, BoundFn, BoundFnError, BoundSample, Curve, Jet, Profile, smoothstep5};
pub use velocity::velocity_feasibility;

/// Why a barrier is unusable, naming the joint (0-based) and the time (s).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BarrierError {
    /// The bounds cross: `k_l(t) ≥ k_u(t)`.
    #[error("barrier of joint {joint} crosses at t = {t:?} s: k_l = {lower:?} >= k_u = {upper:?}")]
    Crossed {
        /// Joint index.
        joint: usize,
        /// Time (s).
        t: f64,
        /// `k_l(t)` (rad).
        lower: f64,
        /// `k_u(t)` (rad).
        upper: f64,
    },
    /// A bound or one of its derivatives is NaN or infinite.
    #[error("barrier of joint {joint} at t = {t:?} s: {what} is not finite ({value:?})")]
    NonFinite {
        /// Joint index.
        joint: usize,
        /// Time (s).
        t: f64,
        /// `"k_l"`, `"dk_l/dt"`, … .
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A profile parameter is invalid, or a user bound function failed.
    #[error("barrier of joint {joint} at t = {t:?} s: {message}")]
    Profile {
        /// Joint index.
        joint: usize,
        /// Time (s) (0 for a parameter checked before the run).
        t: f64,
        /// What is wrong (a user function's message verbatim).
        message: String,
    },
    /// The initial state (or the reference) is not strictly inside the bounds.
    #[error(
        "joint {joint} at t = {t:?} s: {what} = {value:?} is outside the barrier ({lower:?}, {upper:?})"
    )]
    Outside {
        /// Joint index.
        joint: usize,
        /// Time (s).
        t: f64,
        /// `"x1"` (position) , `"xd"` (reference) or `"e"` (error bounds).
        what: &'static str,
        /// The value (rad).
        value: f64,
        /// Lower bound (rad).
        lower: f64,
        /// Upper bound (rad).
        upper: f64,
    },
    /// The velocity constraint `|x2| < k_c` cannot be met by the virtual
    /// control: `sup|α|` on the constraint set exceeds `k_c`.
    #[error(
        "velocity constraint of joint {joint} infeasible at t = {t:?} s: sup|alpha| = {alpha_sup:?} rad/s >= k_c = {kc:?} rad/s"
    )]
    VelocityInfeasible {
        /// Joint index.
        joint: usize,
        /// Time (s) where the supremum was found.
        t: f64,
        /// The supremum of `|α|` found (rad/s).
        alpha_sup: f64,
        /// The velocity bound (rad/s).
        kc: f64,
    },
    /// The number of profiles differs from the number of joints.
    #[error("barrier has {got} joint profiles, expected {expected}")]
    Length {
        /// `n`.
        expected: usize,
        /// Profiles given.
        got: usize,
    },
}
