//! Virtual control `α` (11) of the iBLF design and its time derivative `α̇`,
//! computed analytically (the paper leaves `α̇` open; the network input needs it).
//!
//! Per joint, with `e = x1 − x_d`, `q(x1) = (k² − x1²)/k² = 1/g(x1)`:
//!
//! * `α = −k1 e + q(x1) ẋ_d ρ(e, x_d)` (11);
//! * `α̇ = −k1 ė + ẍ_d q ρ + ẋ_d (q̇ ρ + q ρ̇)`, with `ė = x2 − ẋ_d`,
//!   `q̇ = −2 x1 x2/k²` and `ρ̇ = ∂ρ/∂e · ė + ∂ρ/∂x_d · ẋ_d` (partials from
//!   [`crate::iblf`], `∂ρ/∂x_d` at fixed `e`).
//!
//! This is the exact derivative of `α(x1(t), x_d(t), ẋ_d(t))` along any
//! trajectory with `ẋ1 = x2`; it uses no acceleration measurement.

use crate::iblf::JointTerms;

/// `α_i` and `α̇_i` of one joint (rad/s, rad/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VirtualControl {
    /// `α_i` (11), rad/s.
    pub alpha: f64,
    /// `α̇_i`, rad/s².
    pub alpha_dot: f64,
}

/// `α` (11) of one joint from position `x1`, reference `x_d`, `ẋ_d`, gain
/// `k1 > 0` and barrier `k_a` (inside the barrier).
#[inline]
pub fn alpha(x1: f64, xd: f64, xd_dot: f64, k1: f64, ka: f64) -> f64 {
    let e = x1 - xd;
    let q = (ka - x1) * (ka + x1) / (ka * ka);
    -k1 * e + q * xd_dot * crate::iblf::rho(e, xd, ka)
}

/// `α` (11) and `α̇` of one joint from precomputed iBLF terms at `e = x1 − x_d`.
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn virtual_control_from_terms(
    t: &JointTerms,
    x1: f64,
    x2: f64,
    xd: f64,
    xd_dot: f64,
    xd_ddot: f64,
    k1: f64,
    ka: f64,
) -> VirtualControl {
    let e = x1 - xd;
    let e_dot = x2 - xd_dot;
    let k2 = ka * ka;
    let q = (ka - x1) * (ka + x1) / k2;
    let q_dot = -2.0 * x1 * x2 / k2;
    let rho_dot = t.drho_de * e_dot + t.drho_dxd * xd_dot;
    VirtualControl {
        alpha: -k1 * e + q * xd_dot * t.rho,
        alpha_dot: -k1 * e_dot + xd_ddot * q * t.rho + xd_dot * (q_dot * t.rho + q * rho_dot),
    }
}

/// `α` (11) and `α̇` of one joint from the state `(x1, x2)` and the reference
/// `(x_d, ẋ_d, ẍ_d)`; gain `k1`, barrier `k_a` (inside the barrier).
#[inline]
pub fn virtual_control(
    x1: f64,
    x2: f64,
    xd: f64,
    xd_dot: f64,
    xd_ddot: f64,
    k1: f64,
    ka: f64,
) -> VirtualControl {
    let t = JointTerms::new(x1 - xd, xd, ka);
    virtual_control_from_terms(&t, x1, x2, xd, xd_dot, xd_ddot, k1, ka)
}

/// Plain backstepping virtual control `α = ẋ_d − k1 e`, `α̇ = ẍ_d − k1 ė`
/// (used by the baselines [`crate::LogBlfController`] and
/// [`crate::BacksteppingController`]).
#[inline]
pub fn virtual_control_plain(
    x1: f64,
    x2: f64,
    xd: f64,
    xd_dot: f64,
    xd_ddot: f64,
    k1: f64,
) -> VirtualControl {
    VirtualControl {
        alpha: xd_dot - k1 * (x1 - xd),
        alpha_dot: xd_ddot - k1 * (x2 - xd_dot),
    }
}
