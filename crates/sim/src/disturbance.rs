//! The external disturbance `f(t)` of eq. (1) and the optional joint
//! friction-like torque.
//!
//! `f(t) ∈ ℝ³` is a force (N) in world axes applied at one link's frame
//! origin; it enters the plant as `−Jᵀ(q) f(t)` with `J` the world-aligned
//! linear rows of that link's frame Jacobian. Each world axis carries a
//! deterministic [`SinusoidSum`] plus, optionally, white Gaussian noise
//! `d(t)` of standard deviation `σ` (N). The noise is drawn from a seeded
//! ChaCha8 generator once per controller sample and held over the controller
//! period (a zero-order-held band-limited white noise), so a run is
//! reproducible bit for bit from its seed. `shared = true` (the paper's
//! printed `f = [2cos t + 0.5 + d(t), sin t + 1 + d(t)]`) draws one `d(t)`
//! and adds it to every noisy axis; `shared = false` draws one per axis.
//!
//! A [`Force`] also carries the scenario's joint-torque pulses
//! ([`TorquePulse`], `[[disturbance.pulse]]`): rectangular pulses added to
//! the applied torque inside their window, evaluated at each RK4 stage time
//! by both the single-run [`RigidBodyPlant`](crate::rigid_body::RigidBodyPlant)
//! and the lane plant ([`crate::batch::LaneRigidBodyPlant`]), so both
//! engines run them with the same arithmetic.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::reference::SinusoidSum;

/// A rectangular joint-torque pulse: `τ_p = torque` (N·m, one per joint,
/// model order) for `start ≤ t < start + width` (s), zero elsewhere; added
/// to the applied torque before the friction is subtracted (the plant feels
/// `τ + Σ τ_p − τ_f(q̇)`). The window's end is computed as `start + width`
/// in f64 at every evaluation, so a stage time exactly at the end is
/// outside.
#[derive(Debug, Clone, PartialEq)]
pub struct TorquePulse {
    /// Start time (s), finite and ≥ 0.
    pub start: f64,
    /// Width (s), finite and > 0.
    pub width: f64,
    /// Torque per joint (N·m), finite, length n.
    pub torque: Vec<f64>,
}

impl TorquePulse {
    /// True when `t` (s) is inside `[start, start + width)`.
    #[inline]
    pub fn active(&self, t: f64) -> bool {
        t >= self.start && t < self.start + self.width
    }
}

/// Deterministic part plus held noise of a world-frame force `f(t)` (N),
/// and the joint-torque pulses of the same `[disturbance]` section.
#[derive(Debug, Clone)]
pub struct Force {
    axes: [SinusoidSum; 3],
    noisy: [bool; 3],
    sigma: f64,
    shared: bool,
    rng: ChaCha8Rng,
    held: [f64; 3],
    pulses: Vec<TorquePulse>,
}

impl Force {
    /// A force with deterministic components `axes` (world x, y, z; N),
    /// noise of standard deviation `sigma` (N) on the axes where `noisy` is
    /// true, shared or independent across axes, seeded with `seed`.
    /// The held noise starts at zero until the first [`Force::sample_noise`].
    pub fn new(
        axes: [SinusoidSum; 3],
        noisy: [bool; 3],
        sigma: f64,
        shared: bool,
        seed: u64,
    ) -> Self {
        Self {
            axes,
            noisy,
            sigma,
            shared,
            rng: ChaCha8Rng::seed_from_u64(seed),
            held: [0.0; 3],
            pulses: Vec::new(),
        }
    }

    /// The same force with the joint-torque pulses `pulses` (replacing any
    /// it had), in the order they are added at a time where several are
    /// active. Their torques must have the plant's `n` entries
    /// ([`add_pulses`](Self::add_pulses) panics otherwise); a scenario's
    /// `[[disturbance.pulse]]` list is validated for that.
    pub fn with_pulses(mut self, pulses: Vec<TorquePulse>) -> Self {
        self.pulses = pulses;
        self
    }

    /// The joint-torque pulses (empty: none).
    pub fn pulses(&self) -> &[TorquePulse] {
        &self.pulses
    }

    /// Adds every pulse active at `t` (s) to `tau` (N·m, length n), in
    /// order; returns whether one was. Allocation-free.
    #[inline]
    #[track_caller]
    pub fn add_pulses(&self, t: f64, tau: &mut [f64]) -> bool {
        let mut any = false;
        for p in &self.pulses {
            if p.active(t) {
                assert!(p.torque.len() == tau.len(), "pulse torque sizes");
                for (x, d) in tau.iter_mut().zip(&p.torque) {
                    *x += d;
                }
                any = true;
            }
        }
        any
    }

    /// A force that is identically zero.
    pub fn zero() -> Self {
        Self::new(Default::default(), [false; 3], 0.0, true, 0)
    }

    /// Restarts the noise stream from `seed`, with the held noise back at
    /// zero: the force [`Force::new`] builds with `seed` (the deterministic
    /// part unchanged). Allocation-free: e.g. a vector environment's
    /// in-place reset.
    pub fn reseed(&mut self, seed: u64) {
        self.rng = ChaCha8Rng::seed_from_u64(seed);
        self.held = [0.0; 3];
    }

    /// Draws the noise for the next hold interval. Allocation-free.
    pub fn sample_noise(&mut self) {
        if self.sigma == 0.0 || !self.noisy.iter().any(|&b| b) {
            return;
        }
        if self.shared {
            let d: f64 = StandardNormal.sample(&mut self.rng);
            for a in 0..3 {
                self.held[a] = if self.noisy[a] { self.sigma * d } else { 0.0 };
            }
        } else {
            for a in 0..3 {
                self.held[a] = if self.noisy[a] {
                    let d: f64 = StandardNormal.sample(&mut self.rng);
                    self.sigma * d
                } else {
                    0.0
                };
            }
        }
    }

    /// The deterministic components (world x, y, z; N): `f(t)` is
    /// `axes[a].value(t) + held_noise()[a]` per axis, exactly as [`Force::at`].
    pub fn axes(&self) -> &[SinusoidSum; 3] {
        &self.axes
    }

    /// The noise currently held, per world axis (N).
    pub fn held_noise(&self) -> [f64; 3] {
        self.held
    }

    /// `f(t)` (N, world axes): deterministic part at `t` plus the held noise.
    #[inline]
    pub fn at(&self, t: f64) -> [f64; 3] {
        std::array::from_fn(|a| self.axes[a].value(t) + self.held[a])
    }

    /// True when the world-frame force is identically zero (no terms, no
    /// offset, no noise); the torque pulses are not part of this test.
    pub fn is_zero(&self) -> bool {
        self.axes
            .iter()
            .all(|s| s.offset == 0.0 && s.terms.is_empty())
            && (self.sigma == 0.0 || !self.noisy.iter().any(|&b| b))
    }
}

/// Joint friction-like torque `τ_f = b ⊙ q̇ + c ⊙ tanh(q̇ / v_s)` (N·m, `tanh`
/// from [`lanes::tanh_in_place`], within 3 ulp of libm's), which
/// the plant subtracts from the applied torque: viscous `b` (N·m·s/rad),
/// smooth Coulomb `c` (N·m) with smoothing velocity `v_s` (rad/s, > 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Friction {
    /// Viscous coefficients `b`, one per joint (N·m·s/rad).
    pub viscous: Vec<f64>,
    /// Coulomb levels `c`, one per joint (N·m).
    pub coulomb: Vec<f64>,
    /// Smoothing velocity `v_s` of the `tanh` (rad/s).
    pub smoothing_velocity: f64,
}

impl Friction {
    /// Writes `τ_f(q̇)` into `out` (length n). Allocation-free.
    #[track_caller]
    pub fn torque(&self, v: &[f64], out: &mut [f64]) {
        assert!(
            v.len() == self.viscous.len() && out.len() == v.len(),
            "friction sizes"
        );
        // tanh of all joints four at a time (lanes: within 3 ulp of libm's,
        // the same bits on every CPU), then the two terms per joint. One
        // division for all joints (q̇·(1/v_s), within 1 ulp of q̇/v_s).
        let inv = 1.0 / self.smoothing_velocity;
        for (o, &vi) in out.iter_mut().zip(v) {
            *o = vi * inv;
        }
        lanes::tanh_in_place(out);
        for ((o, &vi), (&b, &c)) in out
            .iter_mut()
            .zip(v)
            .zip(self.viscous.iter().zip(&self.coulomb))
        {
            *o = b * vi + c * *o;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::{Harmonic, Trig};

    fn paper_axes() -> [SinusoidSum; 3] {
        let h = |kind, amplitude| Harmonic {
            kind,
            amplitude,
            omega: 1.0,
            phase: 0.0,
        };
        [
            SinusoidSum {
                offset: 0.5,
                terms: vec![h(Trig::Cos, 2.0)],
            },
            SinusoidSum::default(),
            SinusoidSum {
                offset: 1.0,
                terms: vec![h(Trig::Sin, 1.0)],
            },
        ]
    }

    #[test]
    fn deterministic_part_matches_paper() {
        let f = Force::new(paper_axes(), [true, false, true], 0.0, true, 1);
        for k in 0..100 {
            let t = 0.3 * k as f64;
            let v = f.at(t);
            assert!((v[0] - (2.0 * t.cos() + 0.5)).abs() < 1e-15);
            assert_eq!(v[1], 0.0);
            assert!((v[2] - (t.sin() + 1.0)).abs() < 1e-15);
        }
    }

    #[test]
    fn noise_statistics_and_sharing() {
        let n = 200_000;
        for shared in [true, false] {
            let mut f = Force::new(Default::default(), [true, false, true], 0.3, shared, 7);
            let (mut s, mut s2, mut cross) = (0.0, 0.0, 0.0);
            for _ in 0..n {
                f.sample_noise();
                let d = f.held_noise();
                assert_eq!(d[1], 0.0);
                if shared {
                    assert_eq!(d[0].to_bits(), d[2].to_bits());
                }
                s += d[0];
                s2 += d[0] * d[0];
                cross += d[0] * d[2];
            }
            let mean = s / n as f64;
            let var = s2 / n as f64 - mean * mean;
            // Standard error of the mean is 0.3/√n ≈ 6.7e-4; of the variance ≈ 2.0e-4.
            assert!(mean.abs() < 4e-3, "mean {mean}");
            assert!((var - 0.09).abs() < 2e-3, "var {var}");
            let corr = cross / n as f64 / 0.09;
            if shared {
                assert!((corr - 1.0).abs() < 0.03);
            } else {
                assert!(corr.abs() < 0.02, "independent axes correlate: {corr}");
            }
        }
    }

    #[test]
    fn same_seed_same_noise_and_hold() {
        let mut a = Force::new(paper_axes(), [true, false, true], 0.1, true, 42);
        let mut b = Force::new(paper_axes(), [true, false, true], 0.1, true, 42);
        let mut c = Force::new(paper_axes(), [true, false, true], 0.1, true, 43);
        let mut differs = false;
        for k in 0..1000 {
            a.sample_noise();
            b.sample_noise();
            c.sample_noise();
            let t = k as f64 * 1e-3;
            // Held: the same draw at two times inside the interval.
            let d0 = a.at(t)[0] - (2.0 * t.cos() + 0.5);
            let d1 = a.at(t + 5e-4)[0] - (2.0 * (t + 5e-4).cos() + 0.5);
            assert!((d0 - d1).abs() < 1e-12);
            assert_eq!(a.at(t).map(f64::to_bits), b.at(t).map(f64::to_bits));
            differs |= a.held_noise() != c.held_noise();
        }
        assert!(differs);
    }

    #[test]
    fn pulses_add_inside_their_window_in_order() {
        let f = Force::zero().with_pulses(vec![
            TorquePulse {
                start: 1.0,
                width: 0.5,
                torque: vec![3.0, -1.0],
            },
            TorquePulse {
                start: 1.25,
                width: 1.0,
                torque: vec![0.25, 2.0],
            },
        ]);
        for (t, expect, any) in [
            (0.999, [0.5, 0.5], false),
            (1.0, [3.5, -0.5], true),
            (1.25, [3.75, 1.5], true),
            (1.5, [0.75, 2.5], true),
            (2.25, [0.5, 0.5], false),
        ] {
            let mut tau = [0.5, 0.5];
            assert_eq!(f.add_pulses(t, &mut tau), any, "t = {t}");
            assert_eq!(tau, expect, "t = {t}");
        }
        // the world force stays zero
        assert!(f.is_zero() && f.at(1.2) == [0.0; 3]);
    }

    #[test]
    fn friction_is_odd_and_saturates() {
        let fr = Friction {
            viscous: vec![0.5],
            coulomb: vec![2.0],
            smoothing_velocity: 0.01,
        };
        let mut out = [0.0];
        fr.torque(&[1.0], &mut out);
        assert!((out[0] - (0.5 + 2.0 * 100f64.tanh())).abs() < 1e-15);
        let mut neg = [0.0];
        fr.torque(&[-1.0], &mut neg);
        assert_eq!(out[0], -neg[0]);
        fr.torque(&[0.0], &mut out);
        assert_eq!(out[0], 0.0);
    }
}
