//! [`LaneAccumulator`]: the per-sample bookkeeping of [`Accumulator`]
//! (`barrier`, `sample`, `effort_with`) and of [`DeviceAccumulator::state`]
//! for the [`LANES`] runs of a batched group, lane `l`'s statistics in lane
//! `l` of structure-of-arrays vectors (joint `i`, lane `l` at `x[i][l]`).
//!
//! Lane `l` performs exactly the scalar methods' operations on its own
//! values, in their order (a lane's sums never meet another lane's), and a
//! lane whose mask is `false` is left as it is. So after
//! [`store`](LaneAccumulator::store) a run's [`Accumulator`] and
//! [`DeviceAccumulator`] hold, bit for bit, what the scalar methods would
//! have made of the same samples (the tests below compare every field on
//! random samples and masks). A velocity limit that is absent (`None`) is
//! `+∞` here: `|q̇| > +∞` is false for every `q̇`, NaN included, as the
//! scalar path's skipped comparison.
//!
//! One group's sample costs one pass over `n` joints of four lanes instead
//! of four passes over runs' vectors (the batched engine, `crate::batch`).

use control::batch::{LANES, Lanes, Mask};

use super::{Accumulator, DeviceAccumulator, NEAR_BARRIER_FRACTION};

/// A count per lane.
type Counts = [u64; LANES];

/// One joint's statistics over the lanes (every field of one joint side by
/// side, so that a sample indexes one vector once per joint).
#[derive(Debug, Clone, Copy)]
struct Joint {
    /// The barrier half-width `k_a` (rad).
    ka: Lanes,
    sum_e2: Lanes,
    sum_z2: Lanes,
    max_e: Lanes,
    max_z: Lanes,
    sum_e2_w: Lanes,
    sum_z2_w: Lanes,
    max_e_w: Lanes,
    max_z_w: Lanes,
    min_margin: Lanes,
    violations: Counts,
    max_tau: Lanes,
    sum_e2_t: Lanes,
    max_e_t: Lanes,
    prev_tau: Lanes,
    /// [`DeviceAccumulator::state`]'s part: the velocity limit (rad/s,
    /// `+∞` for none), its exceedances and the true error's sums.
    vel_limit: Lanes,
    vel_exceed: Counts,
    dev_sum_e2: Lanes,
    dev_max_e: Lanes,
    dev_sum_e2_w: Lanes,
}

/// The accumulators of up to [`LANES`] runs with `n` joints each, transposed
/// (module doc). Allocated once ([`LaneAccumulator::load`]); the per-sample
/// methods allocate nothing.
#[derive(Debug, Clone)]
pub(crate) struct LaneAccumulator {
    joints: Vec<Joint>,
    /// Per lane, the metrics window `[t0, t1]` (s).
    w0: Lanes,
    w1: Lanes,
    samples: Counts,
    samples_window: Counts,
    samples_transient: Counts,
    violations: Counts,
    min_margin_ratio: Lanes,
    near_barrier: Counts,
    barrier_samples: Counts,
    int_tau2: Lanes,
    int_tau_g2: Lanes,
    int_tau_dot2: Lanes,
    gravity_known: Mask,
    has_prev_tau: Mask,
    /// [`DeviceAccumulator::state`]'s window and counts.
    dev_w0: Lanes,
    dev_w1: Lanes,
    dev_samples: Counts,
    dev_samples_window: Counts,
    vel_exceed_any: Counts,
}

impl LaneAccumulator {
    /// The accumulators of `runs[l] = (acc, dev, ka)` in lane `l` (1 to
    /// [`LANES`] runs of the same `n`, `ka` the run's barrier half-widths);
    /// a lane without a run holds a copy of the first and must stay
    /// inactive. Any accumulated state is carried over, so `load` then
    /// `store` is the identity.
    ///
    /// # Panics
    /// If `runs` is empty or longer than [`LANES`], or the runs' joint
    /// counts differ (a programmer error: a group shares its structure).
    pub(crate) fn load(runs: &[(&Accumulator, &DeviceAccumulator, &[f64])]) -> Self {
        assert!(
            !runs.is_empty() && runs.len() <= LANES,
            "LaneAccumulator::load: 1 to {LANES} runs, got {}",
            runs.len()
        );
        let n = runs[0].0.n;
        assert!(
            runs.iter()
                .all(|(a, d, ka)| a.n == n && d.n == n && ka.len() == n),
            "LaneAccumulator::load: every run has {n} joints"
        );
        let run = |l: usize| runs.get(l).unwrap_or(&runs[0]);
        let acc = |l: usize| run(l).0;
        let dev = |l: usize| run(l).1;
        fn lanes<T>(f: impl Fn(usize) -> T) -> [T; LANES] {
            std::array::from_fn(f)
        }
        let joints = (0..n)
            .map(|i| Joint {
                ka: lanes(|l| run(l).2[i]),
                sum_e2: lanes(|l| acc(l).sum_e2[i]),
                sum_z2: lanes(|l| acc(l).sum_z2[i]),
                max_e: lanes(|l| acc(l).max_e[i]),
                max_z: lanes(|l| acc(l).max_z[i]),
                sum_e2_w: lanes(|l| acc(l).sum_e2_w[i]),
                sum_z2_w: lanes(|l| acc(l).sum_z2_w[i]),
                max_e_w: lanes(|l| acc(l).max_e_w[i]),
                max_z_w: lanes(|l| acc(l).max_z_w[i]),
                min_margin: lanes(|l| acc(l).min_margin[i]),
                violations: lanes(|l| acc(l).violations_joint[i]),
                max_tau: lanes(|l| acc(l).max_tau[i]),
                sum_e2_t: lanes(|l| acc(l).sum_e2_t[i]),
                max_e_t: lanes(|l| acc(l).max_e_t[i]),
                prev_tau: lanes(|l| acc(l).prev_tau[i]),
                vel_limit: lanes(|l| {
                    let v = dev(l).vel_limits.get(i).copied().flatten();
                    v.unwrap_or(f64::INFINITY)
                }),
                vel_exceed: lanes(|l| dev(l).vel_exceed[i]),
                dev_sum_e2: lanes(|l| dev(l).sum_e2[i]),
                dev_max_e: lanes(|l| dev(l).max_e[i]),
                dev_sum_e2_w: lanes(|l| dev(l).sum_e2_w[i]),
            })
            .collect();
        Self {
            joints,
            w0: lanes(|l| acc(l).window[0]),
            w1: lanes(|l| acc(l).window[1]),
            samples: lanes(|l| acc(l).samples),
            samples_window: lanes(|l| acc(l).samples_window),
            samples_transient: lanes(|l| acc(l).samples_transient),
            violations: lanes(|l| acc(l).violations),
            min_margin_ratio: lanes(|l| acc(l).min_margin_ratio),
            near_barrier: lanes(|l| acc(l).near_barrier),
            barrier_samples: lanes(|l| acc(l).barrier_samples),
            int_tau2: lanes(|l| acc(l).int_tau2),
            int_tau_g2: lanes(|l| acc(l).int_tau_g2),
            int_tau_dot2: lanes(|l| acc(l).int_tau_dot2),
            gravity_known: lanes(|l| acc(l).gravity_known),
            has_prev_tau: lanes(|l| acc(l).has_prev_tau),
            dev_w0: lanes(|l| dev(l).window[0]),
            dev_w1: lanes(|l| dev(l).window[1]),
            dev_samples: lanes(|l| dev(l).samples),
            dev_samples_window: lanes(|l| dev(l).samples_window),
            vel_exceed_any: lanes(|l| dev(l).vel_exceed_any),
        }
    }

    /// Lane `l`'s statistics into its run's accumulators (every field
    /// [`load`](Self::load) read; the velocity limits, windows and actuator
    /// fields, which no per-sample method here changes, are left as they are).
    ///
    /// # Panics
    /// If `l ≥ LANES` or the accumulators do not have `n` joints.
    pub(crate) fn store(&self, l: usize, acc: &mut Accumulator, dev: &mut DeviceAccumulator) {
        let n = self.joints.len();
        assert!(
            acc.n == n && dev.n == n,
            "LaneAccumulator::store: {n} joints"
        );
        for (i, j) in self.joints.iter().enumerate() {
            acc.sum_e2[i] = j.sum_e2[l];
            acc.sum_z2[i] = j.sum_z2[l];
            acc.max_e[i] = j.max_e[l];
            acc.max_z[i] = j.max_z[l];
            acc.sum_e2_w[i] = j.sum_e2_w[l];
            acc.sum_z2_w[i] = j.sum_z2_w[l];
            acc.max_e_w[i] = j.max_e_w[l];
            acc.max_z_w[i] = j.max_z_w[l];
            acc.min_margin[i] = j.min_margin[l];
            acc.violations_joint[i] = j.violations[l];
            acc.max_tau[i] = j.max_tau[l];
            acc.sum_e2_t[i] = j.sum_e2_t[l];
            acc.max_e_t[i] = j.max_e_t[l];
            acc.prev_tau[i] = j.prev_tau[l];
            dev.vel_exceed[i] = j.vel_exceed[l];
            dev.sum_e2[i] = j.dev_sum_e2[l];
            dev.max_e[i] = j.dev_max_e[l];
            dev.sum_e2_w[i] = j.dev_sum_e2_w[l];
        }
        acc.samples = self.samples[l];
        acc.samples_window = self.samples_window[l];
        acc.samples_transient = self.samples_transient[l];
        acc.violations = self.violations[l];
        acc.min_margin_ratio = self.min_margin_ratio[l];
        acc.near_barrier = self.near_barrier[l];
        acc.barrier_samples = self.barrier_samples[l];
        acc.int_tau2 = self.int_tau2[l];
        acc.int_tau_g2 = self.int_tau_g2[l];
        acc.int_tau_dot2 = self.int_tau_dot2[l];
        acc.gravity_known = self.gravity_known[l];
        acc.has_prev_tau = self.has_prev_tau[l];
        dev.samples = self.dev_samples[l];
        dev.samples_window = self.dev_samples_window[l];
        dev.vel_exceed_any = self.vel_exceed_any[l];
    }

    /// Each lane's count of samples with a violation (`Accumulator::violations`).
    pub(crate) fn violations(&self) -> Counts {
        self.violations
    }

    /// [`Accumulator::barrier`] of every `active` lane at its `x1 − c`
    /// (rad, per joint and lane).
    pub(crate) fn barrier(&mut self, active: Mask, x1c: &[Lanes]) {
        let mut any = [false; LANES];
        let mut near = [false; LANES];
        for (j, x) in self.joints.iter_mut().zip(x1c) {
            // every lane computes, an inactive one keeps its values (fold)
            let m: Lanes = std::array::from_fn(|l| j.ka[l] - x[l].abs());
            let ratio: Lanes = std::array::from_fn(|l| m[l] / j.ka[l]);
            fold(&mut j.min_margin, active, &m, f64::min);
            fold(&mut self.min_margin_ratio, active, &ratio, f64::min);
            for l in 0..LANES {
                near[l] |= active[l] & (ratio[l] < NEAR_BARRIER_FRACTION);
                let over = active[l] & (m[l] <= 0.0);
                j.violations[l] += u64::from(over);
                any[l] |= over;
            }
        }
        for l in 0..LANES {
            self.barrier_samples[l] += u64::from(active[l]);
            self.near_barrier[l] += u64::from(near[l]);
            self.violations[l] += u64::from(any[l]);
        }
    }

    /// [`Accumulator::sample`] and [`Accumulator::effort_with`] of every
    /// `active` lane at `t` (s, every lane's sample time): its `e`, `z`
    /// (rad, rad/s) and commanded `tau` (N·m), with `gravity = G(q)` (N·m)
    /// when the plant's model gives it, held over `period` (s).
    pub(crate) fn sample(
        &mut self,
        active: Mask,
        t: f64,
        (e, z, tau): (&[Lanes], &[Lanes], &[Lanes]),
        gravity: Option<&[Lanes]>,
        period: f64,
    ) {
        let inw: Mask = std::array::from_fn(|l| active[l] & (t >= self.w0[l]) & (t <= self.w1[l]));
        let intr: Mask = std::array::from_fn(|l| active[l] & (t < self.w0[l]));
        for l in 0..LANES {
            self.samples[l] += u64::from(active[l]);
            self.samples_window[l] += u64::from(inw[l]);
            self.samples_transient[l] += u64::from(intr[l]);
        }
        let mut s2 = [0.0; LANES];
        let mut sg = [0.0; LANES];
        let mut sd = [0.0; LANES];
        // G per joint, or 0 for every joint without gravity (sg then unused)
        let zero = [[0.0; LANES]];
        let g = gravity.unwrap_or(&zero).iter().cycle();
        for ((j, g), ((e, z), tau)) in self.joints.iter_mut().zip(g).zip(e.iter().zip(z).zip(tau)) {
            // whole-vector operations: every lane computes, an inactive one
            // keeps its values (selects, no branch, so they vectorise)
            let (ae, az) = (e.map(f64::abs), z.map(f64::abs));
            let e2: Lanes = std::array::from_fn(|l| e[l] * e[l]);
            let z2: Lanes = std::array::from_fn(|l| z[l] * z[l]);
            let add = |x: f64, v: f64| x + v;
            fold(&mut j.sum_e2_t, intr, &e2, add);
            fold(&mut j.max_e_t, intr, &ae, f64::max);
            fold(&mut j.sum_e2, active, &e2, add);
            fold(&mut j.sum_z2, active, &z2, add);
            fold(&mut j.max_e, active, &ae, f64::max);
            fold(&mut j.max_z, active, &az, f64::max);
            fold(&mut j.max_tau, active, &tau.map(f64::abs), f64::max);
            fold(&mut j.sum_e2_w, inw, &e2, add);
            fold(&mut j.sum_z2_w, inw, &z2, add);
            fold(&mut j.max_e_w, inw, &ae, f64::max);
            fold(&mut j.max_z_w, inw, &az, f64::max);
            // effort_with's sums, joint by joint (an inactive lane's, and
            // the gravity sum without gravity, are discarded below)
            let dg: Lanes = std::array::from_fn(|l| tau[l] - g[l]);
            let dd: Lanes = std::array::from_fn(|l| (tau[l] - j.prev_tau[l]) / period);
            s2 = std::array::from_fn(|l| s2[l] + tau[l] * tau[l]);
            sg = std::array::from_fn(|l| sg[l] + dg[l] * dg[l]);
            sd = std::array::from_fn(|l| sd[l] + dd[l] * dd[l]);
            fold(&mut j.prev_tau, active, tau, |_, v| v);
        }
        for l in 0..LANES {
            if !active[l] {
                continue;
            }
            self.int_tau2[l] += s2[l] * period;
            match gravity {
                Some(_) => self.int_tau_g2[l] += sg[l] * period,
                None => self.gravity_known[l] = false,
            }
            if self.has_prev_tau[l] {
                self.int_tau_dot2[l] += sd[l] * period;
            }
            self.has_prev_tau[l] = true;
        }
    }

    /// [`DeviceAccumulator::state`] of every `active` lane at `t` (s): the
    /// true `q̇` (rad/s) against the velocity limits and the true error
    /// `q − x_d` (rad, `x_d` not centred).
    pub(crate) fn state(&mut self, active: Mask, t: f64, qd: &[Lanes], q: &[Lanes], xd: &[Lanes]) {
        let inw: Mask =
            std::array::from_fn(|l| active[l] & (t >= self.dev_w0[l]) & (t <= self.dev_w1[l]));
        let mut any = [false; LANES];
        for (j, (qd, (q, xd))) in self.joints.iter_mut().zip(qd.iter().zip(q.iter().zip(xd))) {
            let e: Lanes = std::array::from_fn(|l| q[l] - xd[l]);
            let e2: Lanes = std::array::from_fn(|l| e[l] * e[l]);
            let add = |x: f64, v: f64| x + v;
            fold(&mut j.dev_sum_e2, active, &e2, add);
            fold(&mut j.dev_max_e, active, &e.map(f64::abs), f64::max);
            fold(&mut j.dev_sum_e2_w, inw, &e2, add);
            for l in 0..LANES {
                let over = active[l] & (qd[l].abs() > j.vel_limit[l]);
                j.vel_exceed[l] += u64::from(over);
                any[l] |= over;
            }
        }
        for l in 0..LANES {
            self.dev_samples[l] += u64::from(active[l]);
            self.dev_samples_window[l] += u64::from(inw[l]);
            self.vel_exceed_any[l] += u64::from(any[l]);
        }
    }
}

/// `x[l] = f(x[l], v[l])` in every lane `l` where `on[l]`, the others
/// unchanged (selects over the whole vector, not branches).
#[inline(always)]
fn fold(x: &mut Lanes, on: Mask, v: &Lanes, f: impl Fn(f64, f64) -> f64) {
    let new: Lanes = std::array::from_fn(|l| f(x[l], v[l]));
    *x = std::array::from_fn(|l| if on[l] { new[l] } else { x[l] });
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;

    /// A value of either sign, sometimes a special one (NaN, ±∞, ±0, a
    /// value at the barrier).
    fn value(rng: &mut ChaCha8Rng, scale: f64) -> f64 {
        match rng.random_range(0..40) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 0.0,
            4 => -0.0,
            5 => scale,
            _ => scale * rng.random_range(-1.5..1.5),
        }
    }

    /// The lane accumulator against four scalar ones fed the same samples,
    /// every field compared bit for bit (through `Debug`, which prints each
    /// f64 exactly and −0 as −0): random windows, barriers, velocity limits
    /// (some absent), masks (a lane switched off stays as it was), samples
    /// with special values, with and without gravity, from a fresh start and
    /// from accumulators that already hold samples.
    #[test]
    fn every_lane_is_the_scalar_accumulator_bit_for_bit() {
        let mut rng = ChaCha8Rng::seed_from_u64(27);
        for case in 0..60 {
            let n = 1 + case % 7;
            let runs = 1 + case % LANES;
            let mut accs: Vec<Accumulator> = Vec::new();
            let mut devs: Vec<DeviceAccumulator> = Vec::new();
            let mut kas: Vec<Vec<f64>> = Vec::new();
            for _ in 0..runs {
                let t0 = rng.random_range(0.0..0.02);
                accs.push(Accumulator::new(n, [t0, t0 + rng.random_range(0.0..0.03)]));
                let limits = (0..n)
                    .map(|_| rng.random_bool(0.6).then(|| rng.random_range(0.1..2.0)))
                    .collect();
                let t0 = rng.random_range(0.0..0.02);
                devs.push(DeviceAccumulator::new(n, [t0, t0 + 0.02], limits));
                kas.push((0..n).map(|_| rng.random_range(0.2..1.5)).collect());
            }
            let period = 1e-3 * rng.random_range(0.5..2.0);
            let sample = |rng: &mut ChaCha8Rng, s: f64| -> Vec<Lanes> {
                (0..n)
                    .map(|_| std::array::from_fn(|_| value(rng, s)))
                    .collect()
            };
            // some history before the load, so load carries state over
            let pre = rng.random_range(0..3);
            let mut lane = None;
            for k in 0..50 {
                if k == pre {
                    let parts: Vec<_> = (0..runs)
                        .map(|l| (&accs[l], &devs[l], kas[l].as_slice()))
                        .collect();
                    lane = Some(LaneAccumulator::load(&parts));
                }
                let t = k as f64 * period;
                let mut active: Mask = std::array::from_fn(|l| l < runs && rng.random_bool(0.85));
                if k % 17 == 0 {
                    active = [false; LANES];
                }
                let (x1c, e, z, tau) = (
                    sample(&mut rng, 1.0),
                    sample(&mut rng, 0.3),
                    sample(&mut rng, 2.0),
                    sample(&mut rng, 50.0),
                );
                let (g, qd, q, xd) = (
                    sample(&mut rng, 20.0),
                    sample(&mut rng, 2.0),
                    sample(&mut rng, 1.0),
                    sample(&mut rng, 1.0),
                );
                let with_g = rng.random_bool(0.8);
                let col = |x: &[Lanes], l: usize| -> Vec<f64> { x.iter().map(|v| v[l]).collect() };
                for l in (0..runs).filter(|&l| active[l]) {
                    accs[l].barrier(&col(&x1c, l), &kas[l]);
                    accs[l].sample(t, &col(&e, l), &col(&z, l), &col(&tau, l));
                    let gl = col(&g, l);
                    accs[l].effort_with(&col(&tau, l), with_g.then_some(&gl[..]), period);
                    devs[l].state(t, &col(&qd, l), &col(&q, l), &col(&xd, l));
                }
                if let Some(lane) = &mut lane {
                    lane.barrier(active, &x1c);
                    lane.sample(active, t, (&e, &z, &tau), with_g.then_some(&g[..]), period);
                    lane.state(active, t, &qd, &q, &xd);
                    for (l, acc) in accs.iter().enumerate() {
                        assert_eq!(lane.violations()[l], acc.violations);
                    }
                }
            }
            let lane = lane.expect("loaded");
            for l in 0..runs {
                let mut acc = Accumulator::new(n, accs[l].window);
                let mut dev = DeviceAccumulator::new(n, devs[l].window, devs[l].vel_limits.clone());
                lane.store(l, &mut acc, &mut dev);
                assert_eq!(
                    format!("{acc:?}"),
                    format!("{:?}", accs[l]),
                    "case {case} lane {l}"
                );
                assert_eq!(
                    format!("{dev:?}"),
                    format!("{:?}", devs[l]),
                    "case {case} lane {l}"
                );
            }
        }
    }
}
