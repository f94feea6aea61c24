//! Per-joint bound profiles `k_l(t) < k_u(t)` (rad) with analytic first and
//! second time derivatives, and the [`Barrier`] of all joints that
//! evaluates them into a preallocated buffer (allocation-free).
//!
//! Each bound is a [`Curve`]: constant, sinusoidal `c + A sin(ωt + φ)`,
//! exponential funnel `v∞ + (v0 − v∞) e^{−λt}`, piecewise constant with C²
//! quintic-smoothstep blends `s(τ) = 10τ³ − 15τ⁴ + 6τ⁵` between the pieces,
//! or a user function ([`BoundFn`]) returning both bounds with derivatives.

use alloc::{string::String, sync::Arc, vec, vec::Vec};
use core::fmt;

use super::BarrierError;

/// A bound's value (rad), first (rad/s) and second (rad/s²) time derivative.
pub type Jet = (f64, f64, f64);

/// Both bounds of one joint at one time: `lower < upper` (rad) with their
/// first and second time derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BoundSample {
    /// `k_l(t)`, `k̇_l`, `k̈_l`.
    pub lower: Jet,
    /// `k_u(t)`, `k̇_u`, `k̈_u`.
    pub upper: Jet,
}

/// One bound as a function of time `t` (s, from the run's start).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(tag = "kind", rename_all = "snake_case")
)]
pub enum Curve {
    /// `v` (rad).
    Constant {
        /// The value (rad).
        value: f64,
    },
    /// `offset + amplitude · sin(omega t + phase)`.
    Sinusoid {
        /// Mean value (rad).
        offset: f64,
        /// Amplitude (rad).
        amplitude: f64,
        /// Angular frequency (rad/s).
        omega: f64,
        /// Phase (rad).
        phase: f64,
    },
    /// Exponential funnel `end + (start − end) e^{−rate t}` (Bechlioulis &
    /// Rovithakis 2008's `ρ(t)` shape).
    Funnel {
        /// Value at `t = 0` (rad).
        start: f64,
        /// Limit as `t → ∞` (rad).
        end: f64,
        /// Decay rate `λ > 0` (1/s).
        rate: f64,
    },
    /// Piecewise constant: `values[0]` until `times[0]`, then a C² quintic
    /// smoothstep to `values[1]` over `[times[0], times[0] + blend]`, …;
    /// `values.len() = times.len() + 1`, `times` increasing with gaps `≥ blend`.
    Piecewise {
        /// Start times of the blends (s), increasing.
        times: Vec<f64>,
        /// The constant pieces (rad), one more than `times`.
        values: Vec<f64>,
        /// Duration of each blend (s), `> 0`.
        blend: f64,
    },
}

impl Curve {
    /// Value, first and second derivative at `t` (s).
    #[inline]
    pub fn eval(&self, t: f64) -> Jet {
        match self {
            Curve::Constant { value } => (*value, 0.0, 0.0),
            Curve::Sinusoid {
                offset,
                amplitude,
                omega,
                phase,
            } => {
                let a = omega * t + phase;
                let (s, c) = (libm::sin(a), libm::cos(a));
                (
                    offset + amplitude * s,
                    amplitude * omega * c,
                    -amplitude * omega * omega * s,
                )
            }
            Curve::Funnel { start, end, rate } => {
                let x = (start - end) * libm::exp(-rate * t);
                (end + x, -rate * x, rate * rate * x)
            }
            Curve::Piecewise {
                times,
                values,
                blend,
            } => {
                // the last blend that has started
                let k = times.partition_point(|&tk| tk <= t);
                if k == 0 {
                    return (values[0], 0.0, 0.0);
                }
                let (v0, v1) = (values[k - 1], values[k]);
                let tau = (t - times[k - 1]) / blend;
                if tau >= 1.0 {
                    return (v1, 0.0, 0.0);
                }
                let (s, ds, dds) = smoothstep5(tau);
                let dv = v1 - v0;
                (v0 + dv * s, dv * ds / blend, dv * dds / (blend * blend))
            }
        }
    }

    /// Checks the curve's parameters (finite; funnel rate `> 0`; piecewise
    /// lengths, order and gaps).
    ///
    /// # Errors
    /// [`BarrierError::Profile`] naming `joint` and what is wrong.
    pub fn validate(&self, joint: usize) -> Result<(), BarrierError> {
        let bad = |message: &str| {
            Err(BarrierError::Profile {
                joint,
                t: 0.0,
                message: message.into(),
            })
        };
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match self {
            Curve::Constant { value } if !value.is_finite() => bad("constant value is not finite"),
            Curve::Sinusoid {
                offset,
                amplitude,
                omega,
                phase,
            } if !finite(&[*offset, *amplitude, *omega, *phase]) => {
                bad("sinusoid parameter is not finite")
            }
            Curve::Funnel { start, end, rate } => {
                if !finite(&[*start, *end, *rate]) {
                    bad("funnel parameter is not finite")
                } else if *rate <= 0.0 {
                    bad("funnel rate must be > 0 1/s")
                } else {
                    Ok(())
                }
            }
            Curve::Piecewise {
                times,
                values,
                blend,
            } => {
                if values.len() != times.len() + 1 {
                    bad("piecewise needs one more value than times")
                } else if !finite(times) || !finite(values) || !blend.is_finite() {
                    bad("piecewise parameter is not finite")
                } else if *blend <= 0.0 {
                    bad("piecewise blend must be > 0 s")
                } else if times.windows(2).any(|w| w[1] < w[0] + blend) {
                    bad("piecewise times must increase by at least the blend")
                } else {
                    Ok(())
                }
            }
            _ => Ok(()),
        }
    }
}

/// A user function shifted by `−c` ([`Profile::shifted`]).
struct Shifted {
    inner: Arc<dyn BoundFn>,
    c: f64,
}

impl BoundFn for Shifted {
    fn bounds(&self, t: f64) -> Result<BoundSample, BoundFnError> {
        let mut s = self.inner.bounds(t)?;
        s.lower.0 -= self.c;
        s.upper.0 -= self.c;
        Ok(s)
    }
}

impl Curve {
    /// The curve minus the constant `c` (rad).
    pub fn shifted(&self, c: f64) -> Self {
        match self.clone() {
            Curve::Constant { value } => Curve::Constant { value: value - c },
            Curve::Sinusoid {
                offset,
                amplitude,
                omega,
                phase,
            } => Curve::Sinusoid {
                offset: offset - c,
                amplitude,
                omega,
                phase,
            },
            Curve::Funnel { start, end, rate } => Curve::Funnel {
                start: start - c,
                end: end - c,
                rate,
            },
            Curve::Piecewise {
                times,
                values,
                blend,
            } => Curve::Piecewise {
                times,
                values: values.into_iter().map(|v| v - c).collect(),
                blend,
            },
        }
    }
}

/// Quintic smoothstep `s(τ) = τ³(10 − 15τ + 6τ²)` on `[0, 1]` and its two
/// derivatives: `s(0) = 0`, `s(1) = 1`, `s′ = s″ = 0` at both ends (C²).
#[inline]
pub fn smoothstep5(tau: f64) -> Jet {
    let t2 = tau * tau;
    let s = t2 * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
    let ds = 30.0 * t2 * (1.0 - tau) * (1.0 - tau);
    let dds = 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau);
    (s, ds, dds)
}

/// A failure reported by a user bound function (e.g. the Python exception's text).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BoundFnError(pub String);

impl fmt::Display for BoundFnError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// A user bound function: `(k_l, k_u)` of one joint at time `t` (s), each
/// as (value, first, second derivative). Called once per joint per control
/// step; an implementation must not allocate on success (the step is
/// allocation-free).
pub trait BoundFn: Send + Sync {
    /// Both bounds of the joint at `t`.
    ///
    /// # Errors
    /// [`BoundFnError`] with a message (surfaced as [`BarrierError::Profile`]).
    fn bounds(&self, t: f64) -> Result<BoundSample, BoundFnError>;
}

impl<F> BoundFn for F
where
    F: Fn(f64) -> BoundSample + Send + Sync,
{
    fn bounds(&self, t: f64) -> Result<BoundSample, BoundFnError> {
        Ok(self(t))
    }
}

/// The bounds of one joint.
#[derive(Clone)]
pub enum Profile {
    /// Each bound its own [`Curve`].
    Curves {
        /// `k_l(t)`.
        lower: Curve,
        /// `k_u(t)`.
        upper: Curve,
    },
    /// A user function of `t` (Rust closure or Python callable).
    Custom(Arc<dyn BoundFn>),
}

impl fmt::Debug for Profile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Profile::Curves { lower, upper } => f
                .debug_struct("Curves")
                .field("lower", lower)
                .field("upper", upper)
                .finish(),
            Profile::Custom(_) => f.write_str("Custom(..)"),
        }
    }
}

impl PartialEq for Profile {
    fn eq(&self, o: &Self) -> bool {
        match (self, o) {
            (
                Profile::Curves { lower, upper },
                Profile::Curves {
                    lower: l2,
                    upper: u2,
                },
            ) => lower == l2 && upper == u2,
            (Profile::Custom(a), Profile::Custom(b)) => Arc::ptr_eq(a, b),
            _ => false,
        }
    }
}

impl Profile {
    /// Constant bounds `lower < upper` (rad).
    pub fn constant(lower: f64, upper: f64) -> Self {
        Profile::Curves {
            lower: Curve::Constant { value: lower },
            upper: Curve::Constant { value: upper },
        }
    }

    /// The symmetric constant barrier `|x| < k_a` of the paper.
    pub fn symmetric(ka: f64) -> Self {
        Self::constant(-ka, ka)
    }

    /// A user function of `t`.
    pub fn custom(f: impl BoundFn + 'static) -> Self {
        Profile::Custom(Arc::new(f))
    }

    /// The same bounds shifted by `−c` (rad): `(k_l − c, k_u − c)`, the
    /// coordinates of a barrier centred at `c`. Curves are shifted in
    /// their parameters (exact); a user function is wrapped.
    pub fn shifted(&self, c: f64) -> Self {
        match self {
            Profile::Curves { lower, upper } => Profile::Curves {
                lower: lower.shifted(c),
                upper: upper.shifted(c),
            },
            Profile::Custom(f) => Profile::Custom(Arc::new(Shifted {
                inner: Arc::clone(f),
                c,
            })),
        }
    }

    /// `Some(k)` when this is the constant symmetric `(−k, k)`.
    pub fn as_symmetric_constant(&self) -> Option<f64> {
        match self {
            Profile::Curves {
                lower: Curve::Constant { value: l },
                upper: Curve::Constant { value: u },
            } if *l == -*u => Some(*u),
            _ => None,
        }
    }

    /// Both bounds at `t`, unchecked.
    ///
    /// # Errors
    /// A user function's [`BoundFnError`].
    #[inline]
    pub fn sample(&self, t: f64) -> Result<BoundSample, BoundFnError> {
        match self {
            Profile::Curves { lower, upper } => Ok(BoundSample {
                lower: lower.eval(t),
                upper: upper.eval(t),
            }),
            Profile::Custom(f) => f.bounds(t),
        }
    }
}

/// The bounds of every joint (`n` profiles) and the buffer they are
/// evaluated into.
#[derive(Debug, Clone, PartialEq)]
pub struct Barrier {
    profiles: Vec<Profile>,
    samples: Vec<BoundSample>,
}

impl Barrier {
    /// The barrier of `profiles` (one per joint).
    ///
    /// # Errors
    /// [`BarrierError::Profile`] for an invalid curve parameter.
    pub fn new(profiles: Vec<Profile>) -> Result<Self, BarrierError> {
        for (j, p) in profiles.iter().enumerate() {
            if let Profile::Curves { lower, upper } = p {
                lower.validate(j)?;
                upper.validate(j)?;
            }
        }
        let samples = vec![BoundSample::default(); profiles.len()];
        Ok(Self { profiles, samples })
    }

    /// The paper's constant symmetric barrier `|x_i| < k_ai`.
    ///
    /// # Errors
    /// As [`new`](Self::new) (a non-finite `k_a`).
    pub fn symmetric(ka: &[f64]) -> Result<Self, BarrierError> {
        Self::new(ka.iter().map(|&k| Profile::symmetric(k)).collect())
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.profiles.len()
    }

    /// The profiles.
    pub fn profiles(&self) -> &[Profile] {
        &self.profiles
    }

    /// Replaces joint `j`'s profile.
    ///
    /// # Errors
    /// [`BarrierError::Length`] for `j ≥ n`; [`BarrierError::Profile`] for
    /// an invalid curve.
    pub fn set_profile(&mut self, j: usize, p: Profile) -> Result<(), BarrierError> {
        if j >= self.profiles.len() {
            return Err(BarrierError::Length {
                expected: self.profiles.len(),
                got: j + 1,
            });
        }
        if let Profile::Curves { lower, upper } = &p {
            lower.validate(j)?;
            upper.validate(j)?;
        }
        self.profiles[j] = p;
        Ok(())
    }

    /// `Some(k_a)` when every joint is constant symmetric (the paper's barrier).
    pub fn as_symmetric_constant(&self) -> Option<Vec<f64>> {
        self.profiles
            .iter()
            .map(Profile::as_symmetric_constant)
            .collect()
    }

    /// Evaluates every joint at `t` into the held buffer ([`samples`](Self::samples)).
    /// Allocation-free on success.
    ///
    /// # Errors
    /// [`BarrierError::Profile`] (a user function failed),
    /// [`BarrierError::NonFinite`] or [`BarrierError::Crossed`]
    /// (`k_l ≥ k_u`), naming the joint and `t`.
    pub fn eval(&mut self, t: f64) -> Result<&[BoundSample], BarrierError> {
        for (j, p) in self.profiles.iter().enumerate() {
            self.samples[j] = checked_sample(p, j, t)?;
        }
        Ok(&self.samples)
    }

    /// The samples of the last successful [`eval`](Self::eval).
    pub fn samples(&self) -> &[BoundSample] {
        &self.samples
    }

    /// Checks every joint on every time of `times` (s): the run's sample
    /// grid, before the run.
    ///
    /// # Errors
    /// As [`eval`](Self::eval), for the first failing time and joint.
    pub fn check_grid(&self, times: impl IntoIterator<Item = f64>) -> Result<(), BarrierError> {
        for t in times {
            for (j, p) in self.profiles.iter().enumerate() {
                checked_sample(p, j, t)?;
            }
        }
        Ok(())
    }
}

/// `p` at `t` with its values finite and `k_l < k_u`.
fn checked_sample(p: &Profile, joint: usize, t: f64) -> Result<BoundSample, BarrierError> {
    let s = p.sample(t).map_err(|e| BarrierError::Profile {
        joint,
        t,
        message: e.0,
    })?;
    let names = ["k_l", "dk_l/dt", "d2k_l/dt2", "k_u", "dk_u/dt", "d2k_u/dt2"];
    let vals = [
        s.lower.0, s.lower.1, s.lower.2, s.upper.0, s.upper.1, s.upper.2,
    ];
    if let Some(k) = vals.iter().position(|v| !v.is_finite()) {
        return Err(BarrierError::NonFinite {
            joint,
            t,
            what: names[k],
            value: vals[k],
        });
    }
    if s.lower.0 >= s.upper.0 {
        return Err(BarrierError::Crossed {
            joint,
            t,
            lower: s.lower.0,
            upper: s.upper.0,
        });
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fd(c: &Curve, t: f64) -> (f64, f64) {
        let h = 1e-5;
        let (a, b) = (c.eval(t - h), c.eval(t + h));
        ((b.0 - a.0) / (2.0 * h), (b.1 - a.1) / (2.0 * h))
    }

    /// First and second derivatives of every curve against central
    /// differences of the value and of the first derivative (step 1e−5 s:
    /// truncation ~1e−10·|f‴|, rounding ~1e−11; tolerance 1e−7 relative to
    /// the scale), inside and across the piecewise blends.
    #[test]
    fn curve_derivatives_match_finite_differences() {
        let curves = [
            Curve::Sinusoid {
                offset: 1.0,
                amplitude: 0.3,
                omega: 2.0,
                phase: 0.4,
            },
            Curve::Funnel {
                start: 1.0,
                end: 1e-3,
                rate: 1.5,
            },
            Curve::Piecewise {
                times: vec![1.0, 3.0],
                values: vec![1.0, 0.6, 0.9],
                blend: 1.5,
            },
        ];
        for c in &curves {
            for k in 0..200 {
                let t = 0.0137 + k as f64 * 0.025;
                let (v, d1, d2) = c.eval(t);
                let (f1, f2) = fd(c, t);
                assert!(v.is_finite());
                assert!((d1 - f1).abs() < 1e-7 * (1.0 + d1.abs()), "{c:?} t = {t}");
                assert!((d2 - f2).abs() < 1e-6 * (1.0 + d2.abs()), "{c:?} t = {t}");
            }
        }
    }

    #[test]
    fn smoothstep_is_c2_at_both_ends_and_piecewise_is_continuous() {
        assert_eq!(smoothstep5(0.0), (0.0, 0.0, 0.0));
        let (s, d, dd) = smoothstep5(1.0);
        assert_eq!((s, d, dd), (1.0, 0.0, 0.0));
        let c = Curve::Piecewise {
            times: vec![1.0],
            values: vec![2.0, 1.0],
            blend: 0.5,
        };
        for t in [1.0, 1.5] {
            let (a, b) = (c.eval(t - 1e-9), c.eval(t + 1e-9));
            assert!((a.0 - b.0).abs() < 1e-8 && (a.1 - b.1).abs() < 1e-6);
        }
        assert_eq!(c.eval(0.0).0, 2.0);
        assert_eq!(c.eval(9.0).0, 1.0);
    }

    #[test]
    fn crossing_nonfinite_and_failing_functions_are_typed_errors_with_joint_and_time() {
        let b = Barrier::new(vec![
            Profile::symmetric(1.0),
            Profile::Curves {
                lower: Curve::Constant { value: -0.5 },
                upper: Curve::Funnel {
                    start: 1.0,
                    end: -1.0,
                    rate: 1.0,
                },
            },
        ])
        .unwrap();
        let grid = (0..=1000).map(|k| k as f64 * 0.01);
        match b.check_grid(grid) {
            Err(BarrierError::Crossed {
                joint,
                t,
                lower,
                upper,
            }) => {
                assert_eq!(joint, 1);
                // upper = −1 + 2e^{−t} reaches lower = −0.5 at t = ln 4 = 1.386;
                // the first grid time at or after it is 1.39
                assert!((1.386..1.395).contains(&t), "t = {t}");
                assert!(lower >= upper);
            }
            other => panic!("{other:?}"),
        }
        let mut f = Barrier::new(vec![Profile::custom(|t: f64| BoundSample {
            lower: (-1.0, 0.0, 0.0),
            upper: (1.0 / (1.0 - t), 0.0, 0.0),
        })])
        .unwrap();
        assert!(f.eval(0.5).is_ok());
        assert!(matches!(
            f.eval(1.0),
            Err(BarrierError::NonFinite {
                joint: 0,
                what: "k_u",
                ..
            })
        ));
        struct Failing;
        impl BoundFn for Failing {
            fn bounds(&self, t: f64) -> Result<BoundSample, BoundFnError> {
                Err(BoundFnError(alloc::format!("no bound at {t}")))
            }
        }
        let mut g = Barrier::new(vec![Profile::custom(Failing)]).unwrap();
        let err = g.eval(2.0).unwrap_err();
        assert_eq!(
            err,
            BarrierError::Profile {
                joint: 0,
                t: 2.0,
                message: "no bound at 2".into()
            }
        );
        assert!(
            Barrier::new(vec![Profile::Curves {
                lower: Curve::Funnel {
                    start: 0.0,
                    end: 0.0,
                    rate: 0.0
                },
                upper: Curve::Constant { value: 1.0 }
            }])
            .is_err()
        );
    }
}
