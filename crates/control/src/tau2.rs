//! The robust term `τ2` of (15)/(48), in two selectable forms.
//!
//! * [`Tau2Form::MoorePenrose`] — the paper's (15):
//!   `τ2 = −(zᵀ)† Σ_i g_i e_i z_i − k2 z`, `g_i = k_ai²/(k_ai² − x_1i²)`, with
//!   `(zᵀ)† = z/‖z‖²` when `‖z‖ > z_threshold` and `0` otherwise. Exactly at
//!   `z = 0` the Moore–Penrose inverse of the zero row is zero; the threshold
//!   widens that to a small ball so that `z/‖z‖²` is never formed from a
//!   denormal norm. Discontinuous at `z = 0` (erratum 5).
//! * [`Tau2Form::Smooth`] — per joint `τ2_i = −g_i e_i − k2_i z_i`: the same
//!   `zᵀτ2 = −Σ g_i e_i z_i − zᵀk2 z`, hence the same Lyapunov derivative
//!   (14)–(16), and smooth (erratum 5).

use lanes::math;

/// Default `z_threshold` of [`Tau2Form::MoorePenrose`] (rad/s): `1e−9`.
pub const DEFAULT_Z_THRESHOLD: f64 = 1e-9;

/// Which form of `τ2` (15) the controller uses.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
pub enum Tau2Form {
    /// The paper's (15) with `(zᵀ)† = z/‖z‖²` for `‖z‖ > z_threshold` (rad/s),
    /// `0` otherwise. Use [`DEFAULT_Z_THRESHOLD`] unless there is a reason not
    /// to; must be finite and `≥ 0`. The paper's form; the default for reproduction.
    MoorePenrose {
        /// Norm of `z` (rad/s) at or below which `(zᵀ)†` is taken as 0.
        z_threshold: f64,
    },
    /// `τ2_i = −k_ai² e_i/(k_ai² − x_1i²) − k2_i z_i` (erratum 5).
    Smooth,
}

impl Tau2Form {
    /// The paper's form with [`DEFAULT_Z_THRESHOLD`].
    pub const fn paper() -> Self {
        Tau2Form::MoorePenrose {
            z_threshold: DEFAULT_Z_THRESHOLD,
        }
    }

    /// The form of `kind`; `z_threshold` (rad/s) is used by
    /// [`Tau2Kind::MoorePenrose`] only.
    pub const fn of(kind: Tau2Kind, z_threshold: f64) -> Self {
        match kind {
            Tau2Kind::MoorePenrose => Tau2Form::MoorePenrose { z_threshold },
            Tau2Kind::Smooth => Tau2Form::Smooth,
        }
    }

    /// Which of the two forms.
    pub const fn kind(self) -> Tau2Kind {
        match self {
            Tau2Form::MoorePenrose { .. } => Tau2Kind::MoorePenrose,
            Tau2Form::Smooth => Tau2Kind::Smooth,
        }
    }
}

/// The name of a [`Tau2Form`] without its threshold: scenario TOML and
/// Python `tau2 = "moore_penrose" | "smooth"` ([`core::str::FromStr`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case")
)]
pub enum Tau2Kind {
    /// The paper's eq. (15): `−(zᵀ)† Σ k_ai² e_i z_i/(k_ai² − x_1i²) − k2 z`.
    MoorePenrose,
    /// Per joint `−k_ai² e_i/(k_ai² − x_1i²) − k2_i z_i`: same `zᵀτ2`, smooth.
    Smooth,
}

/// Writes `τ2` (N·m, length n) for barrier gains `g_i = k_ai²/(k_ai² − x_1i²)`,
/// errors `e`, `z` and gains `k2` (all length n).
///
/// Panics (assert) on length mismatch.
#[track_caller]
#[inline]
pub fn tau2(form: Tau2Form, g: &[f64], e: &[f64], z: &[f64], k2: &[f64], out: &mut [f64]) {
    let n = out.len();
    assert!(
        g.len() == n && e.len() == n && z.len() == n && k2.len() == n,
        "tau2 lengths"
    );
    match form {
        Tau2Form::Smooth => {
            for i in 0..n {
                out[i] = -g[i] * e[i] - k2[i] * z[i];
            }
        }
        Tau2Form::MoorePenrose { z_threshold } => {
            let mut zz = 0.0;
            let mut cross = 0.0;
            for i in 0..n {
                zz += z[i] * z[i];
                cross += g[i] * e[i] * z[i];
            }
            let c = if math::sqrt(zz) > z_threshold {
                cross / zz
            } else {
                0.0
            };
            for i in 0..n {
                out[i] = -c * z[i] - k2[i] * z[i];
            }
        }
    }
}
