//! The crate's one error type, [`NnError`].

use alloc::string::String;

/// Everything that can go wrong when building a network, sizing its storage,
/// or running the least-squares analysis.
///
/// Construction-time validation returns these; the per-step hot path
/// ([`crate::RbfNetwork::regressor`]) asserts instead, and
/// [`crate::RbfNetwork::try_regressor`] returns [`NnError::InputLength`] /
/// [`NnError::NonFiniteInput`] for callers that want a typed outcome.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum NnError {
    /// `n_joints = 0`: a network needs at least one joint (sub-network).
    #[error("a network needs at least one joint, got n_joints = 0")]
    ZeroJoints,
    /// More joints than the stack-array bound [`crate::MAX_JOINTS`].
    #[error("n_joints = {n} exceeds the supported maximum {max}")]
    TooManyJoints {
        /// Requested number of joints.
        n: usize,
        /// [`crate::MAX_JOINTS`].
        max: usize,
    },
    /// The grid has no input dimension (`levels` is empty, d = 0).
    #[error("the grid needs at least one input dimension per joint (d = 0)")]
    NoInputDims,
    /// More input dimensions per joint than [`crate::MAX_DIMS_PER_JOINT`].
    #[error("d = {d} input dimensions per joint exceeds the supported maximum {max}")]
    TooManyInputDims {
        /// Requested dimensions per joint.
        d: usize,
        /// [`crate::MAX_DIMS_PER_JOINT`].
        max: usize,
    },
    /// The level list of input dimension `dim` is empty.
    #[error("the level list of input dimension {dim} is empty")]
    EmptyLevels {
        /// Index of the input dimension inside one joint's `ξ_j` (0-based).
        dim: usize,
    },
    /// A centre level is NaN or infinite.
    #[error("level {index} of input dimension {dim} is not finite ({value})")]
    NonFiniteLevel {
        /// Input dimension (0-based).
        dim: usize,
        /// Index in that dimension's level list (0-based).
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// The width `Δ` (or `b`) is zero, negative or not finite.
    #[error("the Gaussian width must be finite and > 0, got {width}")]
    InvalidWidth {
        /// The offending value.
        width: f64,
    },
    /// A size whose storage cannot (or may not) be allocated.
    #[error("{what}: needs {bytes} bytes ({gib:.3} GiB), over the limit of {limit} bytes", gib = *bytes as f64 / 1073741824.0)]
    TooLarge {
        /// What was being sized, with its dimensions.
        what: String,
        /// Bytes needed (`u128::MAX` when even that overflows).
        bytes: u128,
        /// The limit in force (bytes); see [`crate::size::SizeLimit`].
        limit: u128,
    },
    /// An input vector or matrix has the wrong length.
    #[error("{what}: expected length {expected}, got {got}")]
    InputLength {
        /// Which argument.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Actual length.
        got: usize,
    },
    /// An input value is NaN or infinite.
    #[error("{what}: entry {index} is not finite ({value})")]
    NonFiniteInput {
        /// Which argument.
        what: &'static str,
        /// Flat index of the entry.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// Two objects that must describe the same structure do not.
    #[error("incompatible arguments: {reason}")]
    Incompatible {
        /// What differs.
        reason: String,
    },
    /// A parameter outside its documented range (e.g. RLS `δ ≤ 0`).
    #[error("invalid parameter {what} = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        what: &'static str,
        /// The offending value.
        value: f64,
        /// The documented range.
        reason: &'static str,
    },
    /// faer's SVD did not converge.
    #[error("the SVD of {what} did not converge")]
    SvdNoConvergence {
        /// Which matrix.
        what: &'static str,
    },
}
