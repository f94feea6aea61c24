//! Measurement noise on the controller's inputs: [`NoisyMeasurement`] wraps
//! any [`Controller`] and feeds it `x1 + n1`, `x2 + n2` with independent
//! zero-mean Gaussian `n1 ~ N(0, σ1²)` (rad) and `n2 ~ N(0, σ2²)` (rad/s)
//! per joint, drawn once per controller sample from a seeded ChaCha8
//! generator. The plant, the metrics and the trace keep the true state: the
//! noise only corrupts what the controller sees (an encoder and a velocity
//! estimate). Not part of the paper (scenario keys
//! `disturbance.measurement_noise_x1` / `_x2`, docs/scenario-format.md).

use control::{Controller, Diagnostics, Reference, StepError};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// Seed offset of the measurement-noise stream (so it never repeats the
/// force noise `d(t)` drawn from the scenario's own seed).
pub const SEED_OFFSET: u64 = 0x006d_6561_7375_7265;

/// The noise stream of a scenario's `seed` (offset by [`SEED_OFFSET`]).
fn stream(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed.wrapping_add(SEED_OFFSET))
}

/// `x + σ·d` with the next standard normal `d` of `rng`: one measured value.
fn noisy(rng: &mut ChaCha8Rng, sigma: f64, x: f64) -> f64 {
    let d: f64 = StandardNormal.sample(rng);
    x + sigma * d
}

/// A controller whose position and velocity inputs carry Gaussian noise.
pub struct NoisyMeasurement<C: ?Sized> {
    sigma_x1: f64,
    sigma_x2: f64,
    rng: ChaCha8Rng,
    x1: Vec<f64>,
    x2: Vec<f64>,
    inner: Box<C>,
}

impl<C: Controller + ?Sized> NoisyMeasurement<C> {
    /// Wraps `inner`; `sigma_x1` (rad) and `sigma_x2` (rad/s) are the
    /// standard deviations (finite, ≥ 0, checked by scenario validation),
    /// `seed` seeds the noise stream.
    pub fn new(inner: Box<C>, sigma_x1: f64, sigma_x2: f64, seed: u64) -> Self {
        let n = inner.dof();
        Self {
            sigma_x1,
            sigma_x2,
            rng: stream(seed),
            x1: vec![0.0; n],
            x2: vec![0.0; n],
            inner,
        }
    }
}

impl<C: Controller + ?Sized> Controller for NoisyMeasurement<C> {
    fn dof(&self) -> usize {
        self.inner.dof()
    }
    fn name(&self) -> &'static str {
        self.inner.name()
    }
    fn compute(
        &mut self,
        x1: &[f64],
        x2: &[f64],
        r: &Reference<'_>,
        tau: &mut [f64],
    ) -> Result<(), StepError> {
        for (o, x) in self.x1.iter_mut().zip(x1) {
            *o = noisy(&mut self.rng, self.sigma_x1, *x);
        }
        for (o, x) in self.x2.iter_mut().zip(x2) {
            *o = noisy(&mut self.rng, self.sigma_x2, *x);
        }
        self.inner.compute(&self.x1, &self.x2, r, tau)
    }
    fn adapt(&mut self, dt: f64) {
        self.inner.adapt(dt);
    }
    fn set_time(&mut self, t: f64) {
        self.inner.set_time(t);
    }
    fn adaptive_len(&self) -> usize {
        self.inner.adaptive_len()
    }
    fn adaptive_state(&self) -> &[f64] {
        self.inner.adaptive_state()
    }
    fn adaptive_state_mut(&mut self) -> &mut [f64] {
        self.inner.adaptive_state_mut()
    }
    fn adaptive_derivative(&self, w: &[f64], out: &mut [f64]) {
        self.inner.adaptive_derivative(w, out);
    }
    fn diagnostics(&self) -> &Diagnostics {
        self.inner.diagnostics()
    }
    fn observe_applied(&mut self, applied: &[f64]) {
        self.inner.observe_applied(applied);
    }
}

/// [`NoisyMeasurement`] for a group of [`LANES`](control::batch::LANES)
/// runs: wraps a [`LaneController`](control::batch::LaneController) and
/// feeds each active lane `x1 + n1`, `x2 + n2` drawn from that lane's own
/// stream, in the single run's order (every joint of `x1`, then every joint
/// of `x2`, once per compute of an active lane), so lane `l` sees the bits
/// the single-run [`NoisyMeasurement`] of its scenario feeds its
/// controller. A lane with both σ = 0 draws nothing (the single run has no
/// wrapper then).
pub struct NoisyLanes {
    /// Per lane: `(σ1, σ2, stream)`, `None` for a lane without noise.
    lanes: [Option<(f64, f64, ChaCha8Rng)>; control::batch::LANES],
    x1: Vec<control::batch::Lanes>,
    x2: Vec<control::batch::Lanes>,
    inner: Box<dyn control::batch::LaneController + Send>,
}

impl NoisyLanes {
    /// Wraps `inner`; `noise[l] = (σ1, σ2, seed)` of lane `l` (rad, rad/s,
    /// the scenario's seed; [`SEED_OFFSET`] is added as in
    /// [`NoisyMeasurement::new`]).
    pub fn new(
        inner: Box<dyn control::batch::LaneController + Send>,
        noise: [(f64, f64, u64); control::batch::LANES],
    ) -> Self {
        let n = inner.dof();
        let lanes =
            noise.map(|(s1, s2, seed)| (s1 > 0.0 || s2 > 0.0).then(|| (s1, s2, stream(seed))));
        Self {
            lanes,
            x1: vec![[0.0; control::batch::LANES]; n],
            x2: vec![[0.0; control::batch::LANES]; n],
            inner,
        }
    }
}

impl control::batch::LaneController for NoisyLanes {
    fn dof(&self) -> usize {
        self.inner.dof()
    }
    fn name(&self) -> &'static str {
        self.inner.name()
    }
    fn compute(
        &mut self,
        active: control::batch::Mask,
        x1: &[control::batch::Lanes],
        x2: &[control::batch::Lanes],
        r: &control::batch::LaneReference<'_>,
        tau: &mut [control::batch::Lanes],
        status: &mut [Result<(), StepError>; control::batch::LANES],
    ) {
        self.x1.copy_from_slice(x1);
        self.x2.copy_from_slice(x2);
        for (l, lane) in self.lanes.iter_mut().enumerate() {
            let Some((s1, s2, rng)) = lane.as_mut().filter(|_| active[l]) else {
                continue;
            };
            for (o, x) in self.x1.iter_mut().zip(x1) {
                o[l] = noisy(rng, *s1, x[l]);
            }
            for (o, x) in self.x2.iter_mut().zip(x2) {
                o[l] = noisy(rng, *s2, x[l]);
            }
        }
        self.inner
            .compute(active, &self.x1, &self.x2, r, tau, status);
    }
    fn observe_applied(&mut self, active: control::batch::Mask, applied: &[control::batch::Lanes]) {
        self.inner.observe_applied(active, applied);
    }
    fn adapt(&mut self, active: control::batch::Mask, dt: f64) {
        self.inner.adapt(active, dt);
    }
    fn set_time(&mut self, t: f64) {
        self.inner.set_time(t);
    }
    fn diagnostics(&self) -> &control::batch::LaneDiagnostics {
        self.inner.diagnostics()
    }
    fn adaptive_len(&self) -> usize {
        self.inner.adaptive_len()
    }
    fn adaptive_state(&self, lane: usize, out: &mut [f64]) {
        self.inner.adaptive_state(lane, out);
    }
    /// The inner controller's lane reset, and the lane's noise stream
    /// restarted from `seed` (as [`NoisyLanes::new`] seeds it).
    fn reset_lane(&mut self, lane: usize, seed: u64) -> bool {
        if !self.inner.reset_lane(lane, seed) {
            return false;
        }
        if let Some((_, _, rng)) = &mut self.lanes[lane] {
            *rng = stream(seed);
        }
        true
    }
}
