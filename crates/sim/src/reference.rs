//! Reference trajectories `x_d(t)`: per joint an offset plus a sum of
//! sinusoids, with analytic `ẋ_d`, `ẍ_d` and the bound `k_c1` of Assumption 1
//! (eq. 6).
//!
//! The paper's §4 reference is `x_d = [sin 0.5t, 2 cos 0.5t]` (rad):
//! joint 1 is one `sin` term of amplitude 1 and ω = 0.5 rad/s, joint 2 one
//! `cos` term of amplitude 2.

use serde::{Deserialize, Serialize};

/// Which trigonometric function a [`Harmonic`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Trig {
    /// `a·sin(ωt + φ)`.
    Sin,
    /// `a·cos(ωt + φ)`.
    Cos,
}

/// One term `a·sin(ωt + φ)` or `a·cos(ωt + φ)`.
///
/// Units follow the signal it belongs to (rad for a joint reference, N for a
/// force component); `omega` in rad/s, `phase` in rad.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Harmonic {
    /// `sin` or `cos`.
    pub kind: Trig,
    /// Amplitude `a` (signal units).
    pub amplitude: f64,
    /// Angular frequency `ω` (rad/s).
    pub omega: f64,
    /// Phase `φ` (rad), default 0.
    #[serde(default)]
    pub phase: f64,
}

/// A scalar signal `s(t) = offset + Σ_k a_k·trig_k(ω_k t + φ_k)`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SinusoidSum {
    /// Constant term (signal units), default 0.
    #[serde(default)]
    pub offset: f64,
    /// The harmonic terms, default none.
    #[serde(default)]
    pub terms: Vec<Harmonic>,
}

impl SinusoidSum {
    /// `(s(t), ṡ(t), s̈(t))`, all analytic.
    #[inline]
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let (mut s, mut ds, mut dds) = (self.offset, 0.0, 0.0);
        for h in &self.terms {
            let (sn, cs) = (h.omega * t + h.phase).sin_cos();
            let (a, w) = (h.amplitude, h.omega);
            match h.kind {
                Trig::Sin => {
                    s += a * sn;
                    ds += a * w * cs;
                    dds -= a * w * w * sn;
                }
                Trig::Cos => {
                    s += a * cs;
                    ds -= a * w * sn;
                    dds -= a * w * w * cs;
                }
            }
        }
        (s, ds, dds)
    }

    /// `s(t)` only.
    #[inline]
    pub fn value(&self, t: f64) -> f64 {
        self.eval(t).0
    }

    /// The analytic bound `|offset| + Σ|a_k| ≥ sup_t |s(t)|` (attained when
    /// the terms can align, e.g. for a single term).
    pub fn bound(&self) -> f64 {
        self.offset.abs() + self.terms.iter().map(|h| h.amplitude.abs()).sum::<f64>()
    }

    /// The bound `|offset − c| + Σ|a_k| ≥ sup_t |s(t) − c|` about a centre
    /// `c`; `bound_about(0.0) == bound()` bit for bit.
    pub fn bound_about(&self, c: f64) -> f64 {
        (self.offset - c).abs() + self.terms.iter().map(|h| h.amplitude.abs()).sum::<f64>()
    }

    /// True when every number in the signal is finite.
    pub fn is_finite(&self) -> bool {
        self.offset.is_finite()
            && self
                .terms
                .iter()
                .all(|h| h.amplitude.is_finite() && h.omega.is_finite() && h.phase.is_finite())
    }
}

/// A joint-space reference `x_d(t) ∈ ℝⁿ` (rad), one [`SinusoidSum`] per joint.
#[derive(Debug, Clone, PartialEq)]
pub struct SinusoidReference {
    joints: Vec<SinusoidSum>,
}

impl SinusoidReference {
    /// A reference with one signal per joint.
    pub fn new(joints: Vec<SinusoidSum>) -> Self {
        Self { joints }
    }

    /// The paper's §4 reference, `x_d = [sin 0.5t, 2 cos 0.5t]` (rad).
    pub fn paper() -> Self {
        let h = |kind, amplitude| Harmonic {
            kind,
            amplitude,
            omega: 0.5,
            phase: 0.0,
        };
        Self::new(vec![
            SinusoidSum {
                offset: 0.0,
                terms: vec![h(Trig::Sin, 1.0)],
            },
            SinusoidSum {
                offset: 0.0,
                terms: vec![h(Trig::Cos, 2.0)],
            },
        ])
    }

    /// Number of joints `n`.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The per-joint signals.
    pub fn joints(&self) -> &[SinusoidSum] {
        &self.joints
    }

    /// Writes `x_d(t)`, `ẋ_d(t)`, `ẍ_d(t)` (rad, rad/s, rad/s², each length
    /// `n`). Allocation-free. Panics if a buffer has the wrong length.
    #[track_caller]
    pub fn eval_into(&self, t: f64, xd: &mut [f64], xd_dot: &mut [f64], xd_ddot: &mut [f64]) {
        let n = self.joints.len();
        assert!(
            xd.len() == n && xd_dot.len() == n && xd_ddot.len() == n,
            "reference buffers"
        );
        for (i, j) in self.joints.iter().enumerate() {
            let (a, b, c) = j.eval(t);
            xd[i] = a;
            xd_dot[i] = b;
            xd_ddot[i] = c;
        }
    }

    /// `k_c1`: per joint the analytic bound `|offset| + Σ|a|` on `|x_d|`
    /// (rad), the quantity Assumption 1 (eq. 6) compares with `k_a`.
    pub fn bound(&self) -> Vec<f64> {
        self.joints.iter().map(SinusoidSum::bound).collect()
    }

    /// `k_c1` about per-joint centres `c` (rad): `|offset_i − c_i| + Σ|a|`,
    /// the bound on `|x_d,i − c_i|`. Panics if `c` has the wrong length.
    #[track_caller]
    pub fn bound_about(&self, c: &[f64]) -> Vec<f64> {
        assert_eq!(c.len(), self.joints.len(), "one centre per joint");
        self.joints
            .iter()
            .zip(c)
            .map(|(j, &c)| j.bound_about(c))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_reference_matches_closed_form() {
        let r = SinusoidReference::paper();
        let (mut a, mut b, mut c) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        for k in 0..300 {
            let t = k as f64 * 0.1;
            r.eval_into(t, &mut a, &mut b, &mut c);
            let exp = [(0.5 * t).sin(), 2.0 * (0.5 * t).cos()];
            let dexp = [0.5 * (0.5 * t).cos(), -(0.5 * t).sin()];
            let ddexp = [-0.25 * (0.5 * t).sin(), -0.5 * (0.5 * t).cos()];
            for i in 0..2 {
                assert!((a[i] - exp[i]).abs() < 1e-15);
                assert!((b[i] - dexp[i]).abs() < 1e-15);
                assert!((c[i] - ddexp[i]).abs() < 1e-15);
            }
        }
        assert_eq!(r.bound(), vec![1.0, 2.0]);
    }

    #[test]
    fn derivatives_match_central_differences() {
        let s = SinusoidSum {
            offset: 0.3,
            terms: vec![
                Harmonic {
                    kind: Trig::Sin,
                    amplitude: 0.7,
                    omega: 1.3,
                    phase: 0.4,
                },
                Harmonic {
                    kind: Trig::Cos,
                    amplitude: -0.2,
                    omega: 3.1,
                    phase: -1.0,
                },
            ],
        };
        let h = 1e-5;
        for k in 0..50 {
            let t = -2.0 + 0.17 * k as f64;
            let (_, d, dd) = s.eval(t);
            let fd = (s.value(t + h) - s.value(t - h)) / (2.0 * h);
            let (_, dp, _) = s.eval(t + h);
            let (_, dm, _) = s.eval(t - h);
            let fdd = (dp - dm) / (2.0 * h);
            assert!((d - fd).abs() < 1e-8, "t={t}: {d} vs {fd}");
            assert!((dd - fdd).abs() < 1e-8, "t={t}: {dd} vs {fdd}");
        }
    }

    #[test]
    fn bound_dominates_dense_samples() {
        let s = SinusoidSum {
            offset: -0.1,
            terms: vec![
                Harmonic {
                    kind: Trig::Sin,
                    amplitude: 0.5,
                    omega: 1.0,
                    phase: 0.0,
                },
                Harmonic {
                    kind: Trig::Cos,
                    amplitude: 0.25,
                    omega: 2.0,
                    phase: 0.3,
                },
            ],
        };
        let b = s.bound();
        let max = (0..100_000)
            .map(|k| s.value(k as f64 * 1e-3).abs())
            .fold(0.0, f64::max);
        assert!(max <= b);
        assert!(max > 0.7 * b, "bound should not be absurdly loose here");
    }
}
