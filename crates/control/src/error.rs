//! Typed errors: [`ConfigError`] at construction / validation time, [`StepError`]
//! as the typed outcome of one control step. Values are printed in Rust's
//! `Debug` form, which switches to exponent notation for large and small
//! magnitudes (`1e300`, not the 301 digits of `Display`).

/// A controller or check was given inconsistent or out-of-range settings.
///
/// Every variant names the quantity, the joint (0-based index) and the value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ConfigError {
    /// A per-joint vector (or a network dimension) has the wrong length.
    #[error("{what}: expected length {expected}, got {got}")]
    Length {
        /// Which quantity.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Actual length.
        got: usize,
    },
    /// A gain that must be strictly positive is not (`k1`, `k_a`, `k_b`, `Q_γ`, `k_c1 ≥ 0`).
    #[error("{what} of joint {joint} must be > 0, got {value:?}")]
    NotPositive {
        /// Which gain.
        what: &'static str,
        /// Joint (or network output γ) index.
        joint: usize,
        /// Offending value.
        value: f64,
    },
    /// Condition (57), `λ_min(2(k2 − I)) > 0`, i.e. `k2_i > 1` for diagonal `k2`.
    #[error("k2 of joint {joint} must be > 1 (condition 57), got {value:?}")]
    K2NotAboveOne {
        /// Joint index.
        joint: usize,
        /// Offending `k2_i`.
        value: f64,
    },
    /// Condition (58), `0 < θ_γ < √2`.
    #[error("theta of output {joint} must lie in (0, sqrt 2) (condition 58), got {value:?}")]
    ThetaOutOfRange {
        /// Output (joint) index γ.
        joint: usize,
        /// Offending `θ_γ`.
        value: f64,
    },
    /// A setting is NaN or infinite.
    #[error("{what} of joint {joint} is not finite: {value:?}")]
    NonFinite {
        /// Which quantity.
        what: &'static str,
        /// Joint (or flat index for weights).
        joint: usize,
        /// Offending value.
        value: f64,
    },
    /// Assumption 1 (6) violated: `k_c1i < k_ai` fails.
    #[error("assumption 1 (eq 6): joint {joint} needs k_c1 = {kc1:?} < k_a = {ka:?}")]
    Assumption1 {
        /// Joint index.
        joint: usize,
        /// Bound of `|x_di|` (rad).
        kc1: f64,
        /// Barrier `k_ai` (rad).
        ka: f64,
    },
    /// A reference sample exceeds its stated bound: `|x_di| > k_c1i` (Assumption 1, eq 6).
    #[error("assumption 1 (eq 6): reference of joint {joint} is {xd:?}, beyond k_c1 = {kc1:?}")]
    ReferenceBeyondBound {
        /// Joint index.
        joint: usize,
        /// Reference value `x_di` (rad).
        xd: f64,
        /// Stated bound `k_c1i` (rad).
        kc1: f64,
    },
    /// The initial position is at or beyond the barrier: `|x_1i(0)| ≥ k_ai`.
    #[error("initial state of joint {joint}: |x1(0)| = |{x1:?}| must be < k_a = {ka:?}")]
    InitialStateOutsideBarrier {
        /// Joint index.
        joint: usize,
        /// Initial position `x_1i(0)` (rad).
        x1: f64,
        /// Barrier `k_ai` (rad).
        ka: f64,
    },
}

/// Typed outcome of a failed control step ([`crate::Controller::compute`]).
///
/// The step never returns NaN torques: it returns one of these instead.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum StepError {
    /// The joint position is at or past its barrier, `|x_1i| ≥ k_ai`; the
    /// iBLF (7) is undefined there. For the log-type BLF the barrier is on
    /// the error and `ka` holds the position barrier `x_di ± k_bi` on the
    /// side that was crossed (see [`crate::LogBlfController`]).
    #[error("joint {joint} reached its barrier: x1 = {x1:?}, k_a = {ka:?}")]
    BarrierReached {
        /// Joint index.
        joint: usize,
        /// Position `x_1i` (rad).
        x1: f64,
        /// Barrier (rad).
        ka: f64,
    },
    /// An input (`what` = "x1", "x2", "xd", "xd_dot", "xd_ddot"), a signal
    /// of the first step that overflowed from finite inputs ("e", "z",
    /// "alpha", "alpha_dot": the network input must be finite) or a result
    /// ("tau", e.g. after non-finite weights) is NaN or infinite.
    #[error("non-finite {what} at joint {joint}")]
    NonFinite {
        /// Which quantity.
        what: &'static str,
        /// Joint index.
        joint: usize,
    },
    /// The reference itself is at or past the barrier, `|x_di| ≥ k_ai`
    /// (Assumption 1 violated at run time); ρ (9) is undefined there.
    #[error("reference of joint {joint} is at or past the barrier: xd = {xd:?}, k_a = {ka:?}")]
    ReferenceOutsideBarrier {
        /// Joint index.
        joint: usize,
        /// Reference `x_di` (rad).
        xd: f64,
        /// Barrier `k_ai` (rad).
        ka: f64,
    },
}
