//! The plant side of the batched engine: [`LanePlant`], a group of
//! [`LANES`] plants of one structure advanced in lockstep with their state
//! laid out per joint and lane (`x1[i][l]`: joint `i` of lane `l`), and
//! [`PerLanePlant`], which runs any four [`Plant`]s behind it one lane at a
//! time (bit for bit the single-run plants; the reference the lane-parallel
//! rigid-body plant is tested against, and the fallback for other plants).
//!
//! An inactive lane (its run has ended, or it pads the last group) is left
//! untouched by every method: its state keeps the values it had when the
//! lane was switched off.

use control::batch::{LANES, Lanes, Mask};

use crate::error::SimError;
use crate::plant::Plant;

/// A group of [`LANES`] plants with the same number of joints, advanced
/// together. Every method allocates nothing.
pub trait LanePlant {
    /// Number of joints n (every lane).
    fn dof(&self) -> usize;

    /// Positions `x1 = q` (rad), per joint and lane (length n).
    fn x1(&self) -> &[Lanes];

    /// Velocities `x2 = q̇` (rad/s), per joint and lane (length n).
    fn x2(&self) -> &[Lanes];

    /// Sets lane `lane`'s state (`x1`, `x2`: length n each, rad and rad/s).
    fn set_state(&mut self, lane: usize, x1: &[f64], x2: &[f64]);

    /// [`Plant::sample`] for every active lane at the controller sample `t`
    /// (s): e.g. each lane draws its held disturbance noise.
    fn sample(&mut self, active: Mask, t: f64);

    /// [`Plant::check_period`] for every lane.
    ///
    /// # Errors
    /// [`SimError::Option`] naming `controller_period`.
    fn check_period(&self, period: f64) -> Result<(), SimError>;

    /// [`Plant::advance`] for every active lane: from `t` to `t + period`
    /// (s) with the torque `tau` (N·m, per joint and lane) held.
    fn advance(&mut self, active: Mask, t: f64, period: f64, tau: &[Lanes]);

    /// As [`advance`](Self::advance), each active lane `l` from its own
    /// time `t[l]` (s) to `t[l] + period`: the lanes of a vector
    /// environment, whose episodes restart at different times
    /// ([`VecEnv`](super::VecEnv)). Default: one
    /// [`advance`](Self::advance) per distinct time, over the lanes at that
    /// time (exact for any plant; a lane-parallel plant overrides it to
    /// advance every lane in one pass).
    fn advance_at(&mut self, active: Mask, t: Lanes, period: f64, tau: &[Lanes]) {
        let mut done = [false; LANES];
        for l in 0..LANES {
            if !active[l] || done[l] {
                continue;
            }
            let mut same = [false; LANES];
            for m in l..LANES {
                same[m] = active[m] && !done[m] && t[m] == t[l];
                done[m] |= same[m];
            }
            self.advance(same, t[l], period, tau);
        }
    }

    /// Re-initialises lane `lane` in place as the plant of a fresh run with
    /// noise seed `seed` (the disturbance's stream restarted from `seed`,
    /// its held noise zero) and state (`x1`, `x2`: length n, rad, rad/s),
    /// allocating nothing; returns `false` (and leaves the lane unchanged)
    /// when the plant cannot, the default. A vector environment resets an
    /// episode this way ([`VecEnv`](super::VecEnv)), and runs on the
    /// single-run engine when a plant returns `false`.
    fn reset_lane(&mut self, lane: usize, x1: &[f64], x2: &[f64], seed: u64) -> bool {
        let _ = (lane, x1, x2, seed);
        false
    }

    /// The gravity torque `G(q)` (N·m) of every active lane's plant model
    /// at `q` (rad, per joint and lane) into `out`, for the effort metric
    /// `∫‖τ − G(q)‖²`; `false` (and `out` unspecified) when the plants
    /// have no model ([`PlantModel::gravity`](crate::PlantModel::gravity)).
    fn gravity(&mut self, active: Mask, q: &[Lanes], out: &mut [Lanes]) -> bool;

    /// The joint-space mass matrices `M(q)` of the four lanes' plant
    /// models at `q` (rad, per joint and lane), for the post-processing's
    /// model pass: the full symmetric n × n matrix of each lane,
    /// column-major (entry `(i, j)` at `i + n·j`; kg·m², kg·m or kg).
    /// `None`, the default, when the plant has no lane-parallel mass
    /// matrix: each run's model then evaluates its own states. Allocates
    /// nothing.
    fn mass_matrices(&mut self, q: &[Lanes]) -> Option<&[Lanes]> {
        let _ = q;
        None
    }
}

/// Any four [`Plant`]s behind [`LanePlant`], each advanced on its own
/// lane's torque.
#[derive(Debug)]
pub struct PerLanePlant<P> {
    plants: [P; LANES],
    n: usize,
    x1: Vec<Lanes>,
    x2: Vec<Lanes>,
    /// One lane's torque (or `q`), then its gravity (n each).
    buf: Vec<f64>,
}

impl<P: Plant> PerLanePlant<P> {
    /// The four plants, lane `l` advanced by `plants[l]`.
    ///
    /// # Panics
    /// If the plants' [`dof`](Plant::dof) differ (a programmer error: a
    /// group shares its structure).
    pub fn new(plants: [P; LANES]) -> Self {
        let n = plants[0].dof();
        assert!(
            plants.iter().all(|p| p.dof() == n),
            "a lane group's plants must have the same number of joints"
        );
        let mut s = Self {
            plants,
            n,
            x1: vec![[0.0; LANES]; n],
            x2: vec![[0.0; LANES]; n],
            buf: vec![0.0; 2 * n],
        };
        for l in 0..LANES {
            s.gather(l);
        }
        s
    }

    /// Lane `lane`'s plant.
    pub fn lane(&self, lane: usize) -> &P {
        &self.plants[lane]
    }

    /// Lane `lane`'s plant, mutable.
    pub fn lane_mut(&mut self, lane: usize) -> &mut P {
        &mut self.plants[lane]
    }

    fn gather(&mut self, l: usize) {
        let p = &self.plants[l];
        for (i, (a, b)) in p.x1().iter().zip(p.x2()).enumerate() {
            self.x1[i][l] = *a;
            self.x2[i][l] = *b;
        }
    }
}

impl<P: Plant> LanePlant for PerLanePlant<P> {
    fn dof(&self) -> usize {
        self.n
    }

    fn x1(&self) -> &[Lanes] {
        &self.x1
    }

    fn x2(&self) -> &[Lanes] {
        &self.x2
    }

    fn set_state(&mut self, lane: usize, x1: &[f64], x2: &[f64]) {
        self.plants[lane].set_state(x1, x2);
        self.gather(lane);
    }

    fn sample(&mut self, active: Mask, t: f64) {
        for (p, on) in self.plants.iter_mut().zip(active) {
            if on {
                p.sample(t);
            }
        }
    }

    fn check_period(&self, period: f64) -> Result<(), SimError> {
        self.plants.iter().try_for_each(|p| p.check_period(period))
    }

    fn advance(&mut self, active: Mask, t: f64, period: f64, tau: &[Lanes]) {
        let n = self.n;
        for l in 0..LANES {
            if !active[l] {
                continue;
            }
            let u = &mut self.buf[..n];
            for i in 0..n {
                u[i] = tau[i][l];
            }
            self.plants[l].advance(t, period, u);
            self.gather(l);
        }
    }

    fn gravity(&mut self, active: Mask, q: &[Lanes], out: &mut [Lanes]) -> bool {
        let n = self.n;
        for l in 0..LANES {
            if !active[l] {
                continue;
            }
            let (qa, g) = self.buf.split_at_mut(n);
            for i in 0..n {
                qa[i] = q[i][l];
            }
            let has = self.plants[l].model().is_some_and(|m| m.gravity(qa, g));
            if !has {
                return false;
            }
            for i in 0..n {
                out[i][l] = g[i];
            }
        }
        true
    }
}
