//! Overflow-checked node/weight counts and the max-bytes policy.
//!
//! Every count that grows with the number of joints (`m^{dn}` nodes of the
//! conventional RBF, its `n·m^{dn}` weights, the analysis matrices) is computed
//! here with checked arithmetic in `u128`, and compared with a [`SizeLimit`]
//! before anything is allocated. Allocation itself goes through
//! [`try_zeroed_vec`], which uses `try_reserve_exact`, so an allocation the
//! system refuses becomes [`NnError::TooLarge`] instead of an abort.
//!
//! **Policy.** The default limit is [`DEFAULT_MAX_BYTES`] = 1 GiB per object
//! (e.g. the weights plus regressor of one network). The conventional RBF with
//! `m = 2`, `d = 4` then fits up to `n = 6` (`6·2²⁴·8 B ≈ 0.8 GB` of weights
//! plus a 134 MB regressor) and `n = 7` (`7·2²⁸·8 B ≈ 15 GB`) is refused with the
//! byte figure in the message. Raise the limit with the `*_with_limit`
//! constructors when a machine has the memory.

use crate::NnError;
use alloc::{format, string::String, string::ToString, vec::Vec};

/// Default per-object limit: 1 GiB (`2³⁰` bytes).
pub const DEFAULT_MAX_BYTES: u128 = 1 << 30;

/// Bytes of one stored value (`f64`).
pub const F64_BYTES: u128 = 8;

/// Upper bound on the bytes one object may take; default [`DEFAULT_MAX_BYTES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SizeLimit {
    /// Maximum bytes (inclusive).
    pub max_bytes: u128,
}

impl Default for SizeLimit {
    fn default() -> Self {
        Self {
            max_bytes: DEFAULT_MAX_BYTES,
        }
    }
}

impl SizeLimit {
    /// A limit of `max_bytes` bytes.
    pub fn new(max_bytes: u128) -> Self {
        Self { max_bytes }
    }

    /// `Ok(bytes)` if `bytes` (from [`checked_bytes`]; `None` = overflow) fits,
    /// else [`NnError::TooLarge`] naming `what`.
    pub fn check(
        &self,
        what: impl FnOnce() -> String,
        bytes: Option<u128>,
    ) -> Result<u128, NnError> {
        match bytes {
            Some(b) if b <= self.max_bytes => Ok(b),
            b => Err(NnError::TooLarge {
                what: what(),
                bytes: b.unwrap_or(u128::MAX),
                limit: self.max_bytes,
            }),
        }
    }
}

/// `base^exp` in `u128`, `None` on overflow.
pub fn checked_pow(base: u128, exp: usize) -> Option<u128> {
    let exp = u32::try_from(exp).ok()?;
    base.checked_pow(exp)
}

/// Product of `factors` in `u128`, `None` on overflow (empty product = 1).
pub fn checked_product(factors: impl IntoIterator<Item = u128>) -> Option<u128> {
    factors
        .into_iter()
        .try_fold(1u128, |acc, f| acc.checked_mul(f))
}

/// Bytes of `count` `f64` values, `None` on overflow.
pub fn checked_bytes(count: u128) -> Option<u128> {
    count.checked_mul(F64_BYTES)
}

/// `count` as `usize`, `None` if it does not fit this platform.
pub fn to_usize(count: u128) -> Option<usize> {
    usize::try_from(count).ok()
}

/// Nodes per joint sub-network, `p = Π_i m_i` (`m^d` with equal level counts).
pub fn nodes_per_joint(level_counts: &[usize]) -> Option<u128> {
    checked_product(level_counts.iter().map(|&m| m as u128))
}

/// Conventional RBF nodes `p^n = m^{dn}` (eq. 23–29).
pub fn conventional_nodes(n_joints: usize, level_counts: &[usize]) -> Option<u128> {
    checked_pow(nodes_per_joint(level_counts)?, n_joints)
}

/// DCRBF nodes `n·p = n·m^d` (eq. 34–36).
pub fn dcrbf_nodes(n_joints: usize, level_counts: &[usize]) -> Option<u128> {
    nodes_per_joint(level_counts)?.checked_mul(n_joints as u128)
}

/// Bytes of a network in use: weights (`nodes × outputs`) plus one regressor
/// buffer (`nodes`), all `f64`.
pub fn network_bytes(nodes: u128, outputs: usize) -> Option<u128> {
    checked_bytes(nodes.checked_mul((outputs as u128).checked_add(1)?)?)
}

/// A zeroed `Vec<f64>` of `len` values that never aborts: an allocation the
/// system refuses (or a length over `limit`) is [`NnError::TooLarge`].
pub fn try_zeroed_vec(len: usize, limit: SizeLimit, what: &str) -> Result<Vec<f64>, NnError> {
    let bytes = limit.check(|| what.to_string(), checked_bytes(len as u128))?;
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| NnError::TooLarge {
        what: format!("{what} (allocation refused by the system)"),
        bytes,
        limit: limit.max_bytes,
    })?;
    v.resize(len, 0.0);
    Ok(v)
}

/// Checks a joint count `n` against `1..=MAX_JOINTS`: [`NnError::ZeroJoints`] for 0,
/// [`NnError::TooManyJoints`] above [`crate::MAX_JOINTS`]. Shared by every constructor.
pub fn check_joints(n: usize) -> Result<(), crate::NnError> {
    if n == 0 {
        return Err(crate::NnError::ZeroJoints);
    }
    if n > crate::MAX_JOINTS {
        return Err(crate::NnError::TooManyJoints {
            n,
            max: crate::MAX_JOINTS,
        });
    }
    Ok(())
}
