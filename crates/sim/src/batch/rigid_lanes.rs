//! [`LaneRigidBodyPlant`]: four [`RigidBodyPlant`]s of one structure integrated by RK4 in
//! lockstep, their dynamics evaluated by robot-model's lane-parallel ABA
//! ([`robot_model::aba_lanes`]), so that a group of four runs' plant step costs about one
//! run's. The lane-parallel `Integrated<RigidBodyPlant>`.
//!
//! Per lane it integrates the plant of eqs (1)–(2),
//! `M(q) q̈ + C(q, q̇) q̇ + G(q) = τ − Jᵀ(q) f(t) − τ_f(q̇)`, exactly as
//! [`Integrated`](crate::Integrated)`<`[`RigidBodyPlant`]`>` does: the same classical RK4
//! stages and stage times at the step `dt`, `period/dt` steps per period with `τ` held, the
//! disturbance `f(t)` of each lane's own [`Force`] (its held noise drawn at
//! [`LanePlant::sample`], the value at `t + h/2` shared by the two middle stages) entering
//! the ABA as the wrench `[−f; 0]` at the disturbance link's origin, and each lane's own
//! [`Friction`] (`b ⊙ q̇ + c ⊙ tanh(q̇/v_s)`, the same `tanh` bits), after the lane's
//! torque pulses active at the stage time ([`Force::pulses`]) are added to `τ`. Only the ABA's operation
//! order differs from the single-run plant, so a lane equals
//! `PerLanePlant<Integrated<RigidBodyPlant>>` to rounding, not bit for bit:
//! `tests/batch_plant.rs` checks the states over 2000 steps of 1 ms of a closed loop on the
//! 2-link arm and the Panda (with per-lane payloads, forces, noise and friction).
//!
//! The lanes share the stage times, so the deterministic part of the force
//! (`Force::axes`, a sum of sinusoids) is evaluated once per stage time for every group
//! of lanes with equal deterministic parts, and kept for the last two stage times across
//! a sample (a period's last stage time is usually the next one's first); each lane adds
//! its own held noise, `axes[a].value(t) + held[a]` as `Force::at`, so the force is the
//! single run's bit for bit.
//!
//! The effort metric's `G(q)` at a sample ([`LanePlant::gravity`]) places the lane data at
//! that `q` ([`robot_model::lanes::place_gravity_lanes`]: the bodies' world placements,
//! joint columns and world inertias, in the pass that gives `G`), and the first RK4 stage of the following
//! [`advance`](LanePlant::advance) reuses them ([`robot_model::lanes::aba_placed`]) when
//! its `q` is bit for bit the placed one on every active lane (as in the batched loop,
//! which asks for `G` at the state it then advances); otherwise, and at every other stage,
//! the ABA places the bodies itself. Both give the same bits, so the sharing changes no
//! result.
//!
//! An inactive lane's state is never written (its derivative is evaluated with the others,
//! in the same registers, and discarded).

use std::sync::Arc;

use control::batch::{LANES, Lanes, Mask};
use robot_model::lanes::{
    LaneData, LaneModel, LaneModelError, aba_lanes, aba_placed, crba_lanes, place_gravity_lanes,
};
use robot_model::{LinkId, Model};

use crate::batch::plant::LanePlant;
use crate::disturbance::{Force, Friction};
use crate::error::SimError;
use crate::integrator::{steps_per_period, substeps};
use crate::rigid_body::RigidBodyPlant;

/// Why four plants cannot be one [`LaneRigidBodyPlant`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LanePlantError {
    /// The four models do not share a structure (or one has mimic joints).
    #[error(transparent)]
    Model(#[from] LaneModelError),
    /// Two lanes apply their disturbance force at different links.
    #[error(
        "lane plants: lane {lane} applies its disturbance force at link {got}, lane {first_lane} at {expected}"
    )]
    Link {
        /// The first lane with a link.
        first_lane: usize,
        /// Its link name.
        expected: String,
        /// The lane that differs.
        lane: usize,
        /// That lane's link name.
        got: String,
    },
    /// A lane's friction has coefficient vectors of another length than n.
    #[error(
        "lane plants: lane {lane}'s friction has {got} {what} coefficients, the plant has n = {n} joints"
    )]
    Friction {
        /// The lane.
        lane: usize,
        /// `viscous` or `coulomb`.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The plant's n.
        n: usize,
    },
    /// A lane's torque pulse has another number of joint torques than n.
    #[error(
        "lane plants: lane {lane}'s torque pulse {pulse} has {got} joint torques, the plant has n = {n} joints"
    )]
    Pulse {
        /// The lane.
        lane: usize,
        /// The pulse's index in the lane's force.
        pulse: usize,
        /// Its length.
        got: usize,
        /// The plant's n.
        n: usize,
    },
    /// The integration step is not finite and > 0.
    #[error("lane plants: dt = {0} s must be finite and > 0")]
    Dt(f64),
}

/// The friction of the lanes, per joint and lane; a lane without friction has `on = false`.
#[derive(Debug, Clone)]
struct LaneFriction {
    viscous: Vec<Lanes>,
    coulomb: Vec<Lanes>,
    /// `1 / v_s` (s/rad), computed as the single-run `Friction::torque` does.
    inv_vs: Lanes,
    on: Mask,
}

/// The parts of one lane's plant: its model, the link its disturbance force acts on (`None`:
/// none), the force and the friction (as [`RigidBodyPlant::new`] takes them).
pub type LaneParts = (Arc<Model>, Option<LinkId>, Force, Option<Friction>);

/// Four rigid-body plants of one structure (the same URDF tree; masses, inertias, payloads,
/// placements, forces, noise seeds and friction per lane), integrated by RK4 at `dt` in
/// lockstep: the lane-parallel [`Integrated`](crate::Integrated)`<`[`RigidBodyPlant`]`>`.
/// State per joint and lane, `x1` (rad) and `x2` (rad/s). Allocation-free after
/// construction.
#[derive(Debug)]
pub struct LaneRigidBodyPlant {
    models: [Arc<Model>; LANES],
    lane_model: LaneModel,
    data: LaneData,
    n: usize,
    dt: f64,
    /// The disturbance link (shared), `None` when no lane has one.
    link: Option<LinkId>,
    /// Which lanes have a disturbance link (the others get `f = 0`).
    has_force: Mask,
    forces: [Force; LANES],
    /// Per lane with a force, the first lane whose deterministic part (its
    /// [`Force::axes`]) is the same: the lanes share the stage time, so that
    /// lane's `axes[a].value(t)` is this one's, bit for bit, and is evaluated
    /// once (the sines and cosines of the force are most of a 2-link stage
    /// otherwise). `None` after [`force_mut`](Self::force_mut): recomputed at
    /// the next evaluation.
    force_src: Option<[usize; LANES]>,
    friction: Option<LaneFriction>,
    /// `[x1; x2]`, per joint and lane (2n).
    y: Vec<Lanes>,
    /// RK4 stages (2n each) and the stage state.
    k: [Vec<Lanes>; 4],
    tmp: Vec<Lanes>,
    /// `τ − τ_f(q̇)` (n), when some lane has friction.
    tau_eff: Vec<Lanes>,
    /// `τ + τ_p(t)` (n) when some lane's force has torque pulses (`pulsed`).
    tau_pulsed: Vec<Lanes>,
    pulsed: bool,
    /// `(t, −f(t))` of the last force evaluation (per-lane times), cleared
    /// at each sample.
    last_force: Option<(Lanes, [Lanes; 3])>,
    /// `(t, axes[a].value(t))` per axis and lane of the last two evaluation times (per-lane
    /// times; the deterministic part outlives a sample: a step's last stage time is often
    /// the next period's first), slot `det_next` replaced next; cleared by `force_mut`.
    det_cache: [Option<(Lanes, [Lanes; 3])>; 2],
    det_next: usize,
    /// A batch's shared deterministic force ([`ForceTape`]), the lanes it
    /// serves, and the entry the next evaluation looks at first.
    tape: Option<(Arc<ForceTape>, Mask)>,
    tape_pos: usize,
    /// Evaluations the tape served.
    tape_hits: u64,
}

/// The deterministic part of one force, `axes[a].value(t)` (N, world axes),
/// at every stage time of a run's RK4 steps, in the order the plant
/// evaluates them: evaluated once for all the groups of a batch whose lanes
/// have that force and step the same times (the groups of
/// [`BatchSimulation`](super::BatchSimulation)), which look each stage time
/// up, bit for bit the value they would compute (the same `value` at the
/// same `t`).
#[derive(Debug)]
pub struct ForceTape {
    axes: [crate::reference::SinusoidSum; 3],
    /// `(t, axes[a].value(t))`, in evaluation order.
    entries: Vec<(f64, [f64; 3])>,
}

impl ForceTape {
    /// The tape of `force`'s deterministic part over `periods` controller
    /// periods of `period` (s) from 0, at the RK4 step `dt` (s): the
    /// distinct stage times ([`stage_times`]) of every step
    /// ([`substep_time`]) that [`LanePlant::advance`] takes from `k·T`,
    /// `k < periods`.
    pub fn new(force: &Force, period: f64, periods: usize, dt: f64) -> Self {
        let steps = steps_per_period(period, dt);
        let mut entries = Vec::with_capacity(periods * steps * 3);
        let axes = force.axes();
        for k in 0..periods {
            let t = k as f64 * period;
            for s in 0..steps {
                let [t0, mid, end] = stage_times(substep_time(t, s, dt), dt);
                for ti in [t0, mid, end] {
                    entries.push((ti, std::array::from_fn(|a| axes[a].value(ti))));
                }
            }
        }
        Self {
            axes: axes.clone(),
            entries,
        }
    }

    /// Whether `force`'s deterministic part is this tape's.
    pub fn serves(&self, force: &Force) -> bool {
        *force.axes() == self.axes
    }

    /// The entry at `t` among `entries[pos..pos + 4]`, and its index.
    fn find(&self, pos: usize, t: f64) -> Option<(usize, &[f64; 3])> {
        let end = (pos + 4).min(self.entries.len());
        (pos.min(end)..end)
            .find(|&i| self.entries[i].0.to_bits() == t.to_bits())
            .map(|i| (i, &self.entries[i].1))
    }
}

impl LaneRigidBodyPlant {
    /// The lane-parallel plant of four single-run plants (lane `l` from `plants[l]`: its
    /// model, disturbance link, force with its generator state, friction), integrated at
    /// `dt` (s), the step [`Scenario::dt`](crate::Scenario::dt) gives their
    /// `Integrated` plants. The state starts at 0 (set it with [`LanePlant::set_state`]).
    ///
    /// # Errors
    /// [`LanePlantError`] when the models differ in structure
    /// ([`LaneModelError`], also for mimic joints), the disturbance links differ, a
    /// friction has the wrong length, or `dt` is not finite and > 0.
    pub fn from_plants(plants: [RigidBodyPlant; LANES], dt: f64) -> Result<Self, LanePlantError> {
        Self::from_parts(plants.map(RigidBodyPlant::into_parts), dt)
    }

    /// As [`from_plants`](Self::from_plants), from each lane's [`LaneParts`]. Lanes without
    /// a disturbance link (`None`) feel no force; the others must name the same link.
    ///
    /// # Errors
    /// As [`from_plants`](Self::from_plants).
    pub fn from_parts(parts: [LaneParts; LANES], dt: f64) -> Result<Self, LanePlantError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(LanePlantError::Dt(dt));
        }
        let [p0, p1, p2, p3] = parts;
        let models = [p0.0, p1.0, p2.0, p3.0];
        let links = [p0.1, p1.1, p2.1, p3.1];
        let forces = [p0.2, p1.2, p2.2, p3.2];
        let frictions = [p0.3, p1.3, p2.3, p3.3];
        let lane_model = LaneModel::new(std::array::from_fn(|l| &*models[l]))?;
        let n = lane_model.nv();
        let mut link: Option<(usize, LinkId)> = None;
        for (lane, lk) in links.iter().enumerate() {
            if let Some(lk) = *lk {
                match link {
                    None => link = Some((lane, lk)),
                    Some((first, l0)) if l0 != lk => {
                        return Err(LanePlantError::Link {
                            first_lane: first,
                            expected: models[first].link_name(l0).to_owned(),
                            lane,
                            got: models[lane].link_name(lk).to_owned(),
                        });
                    }
                    Some(_) => {}
                }
            }
        }
        for (lane, f) in frictions.iter().enumerate() {
            if let Some(f) = f {
                for (what, got) in [("viscous", f.viscous.len()), ("coulomb", f.coulomb.len())] {
                    if got != n {
                        return Err(LanePlantError::Friction { lane, what, got, n });
                    }
                }
            }
        }
        for (lane, f) in forces.iter().enumerate() {
            if let Some((pulse, p)) = f
                .pulses()
                .iter()
                .enumerate()
                .find(|(_, p)| p.torque.len() != n)
            {
                let got = p.torque.len();
                return Err(LanePlantError::Pulse {
                    lane,
                    pulse,
                    got,
                    n,
                });
            }
        }
        let pulsed = forces.iter().any(|f| !f.pulses().is_empty());
        let friction = frictions.iter().any(Option::is_some).then(|| {
            let get = |l: usize, i: usize, c: bool| {
                frictions[l]
                    .as_ref()
                    .map_or(0.0, |f| if c { f.coulomb[i] } else { f.viscous[i] })
            };
            LaneFriction {
                viscous: (0..n)
                    .map(|i| std::array::from_fn(|l| get(l, i, false)))
                    .collect(),
                coulomb: (0..n)
                    .map(|i| std::array::from_fn(|l| get(l, i, true)))
                    .collect(),
                inv_vs: std::array::from_fn(|l| {
                    frictions[l]
                        .as_ref()
                        .map_or(0.0, |f| 1.0 / f.smoothing_velocity)
                }),
                on: std::array::from_fn(|l| frictions[l].is_some()),
            }
        });
        let data = LaneData::new(&lane_model);
        let z = vec![[0.0; LANES]; 2 * n];
        Ok(Self {
            models,
            lane_model,
            data,
            n,
            dt,
            link: link.map(|(_, l)| l),
            has_force: links.map(|l| l.is_some()),
            force_src: None,
            forces,
            friction,
            y: z.clone(),
            k: [z.clone(), z.clone(), z.clone(), z.clone()],
            tmp: z,
            tau_eff: vec![[0.0; LANES]; n],
            tau_pulsed: vec![[0.0; LANES]; n],
            pulsed,
            last_force: None,
            det_cache: [None; 2],
            det_next: 0,
            tape: None,
            tape_pos: 0,
            tape_hits: 0,
        })
    }

    /// The integration step `dt` (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Lane `lane`'s model.
    pub fn model(&self, lane: usize) -> &Model {
        &self.models[lane]
    }

    /// The packed models the lane ABA runs on.
    pub fn lane_model(&self) -> &LaneModel {
        &self.lane_model
    }

    /// The link the lanes' disturbance force acts on (`None`: no lane has
    /// one).
    pub fn disturbance_link(&self) -> Option<LinkId> {
        self.link
    }

    /// Lane `lane`'s disturbance force.
    pub fn force(&self, lane: usize) -> &Force {
        &self.forces[lane]
    }

    /// Takes the deterministic force of the lanes `tape` serves from it
    /// ([`ForceTape`]); the other lanes evaluate their own.
    pub fn share_force(&mut self, tape: Arc<ForceTape>) {
        let on = std::array::from_fn(|l| self.has_force[l] && tape.serves(&self.forces[l]));
        self.tape = on.contains(&true).then_some((tape, on));
        self.tape_pos = 0;
    }

    /// How many force evaluations the shared tape served
    /// ([`share_force`](Self::share_force)); a diagnostic.
    pub fn force_tape_hits(&self) -> u64 {
        self.tape_hits
    }

    /// Lane `lane`'s disturbance force, mutable (clears the cached force
    /// value and the shared tape).
    pub fn force_mut(&mut self, lane: usize) -> &mut Force {
        self.last_force = None;
        self.force_src = None;
        self.det_cache = [None; 2];
        self.tape = None;
        &mut self.forces[lane]
    }

    /// `−f(t)` per axis and lane (N, world axes; lane `l` at its time `t[l]`), cached for
    /// the repeated stage time.
    fn neg_force(&mut self, t: Lanes) -> [Lanes; 3] {
        if let Some((tl, f)) = self.last_force
            && tl == t
        {
            return f;
        }
        let src = match self.force_src {
            Some(src) => src,
            None => {
                let src = force_sources(&self.forces, self.has_force);
                self.force_src = Some(src);
                src
            }
        };
        // Force::at per lane, `axes[a].value(t) + held[a]`, the deterministic
        // part taken from the first lane that has the same one (or from the cache)
        let taped = self.tape.as_ref().and_then(|(tape, on)| {
            let t0 = t[0];
            let same = (0..LANES).all(|l| !self.has_force[l] || (on[l] && t[l] == t0));
            same.then(|| tape.find(self.tape_pos, t0)).flatten()
        });
        // the tape first; the two-slot cache is searched only when it misses
        let det = if let Some((i, v)) = taped {
            self.tape_pos = i + 1;
            self.tape_hits += 1;
            [[v[0]; LANES], [v[1]; LANES], [v[2]; LANES]]
        } else if let Some((_, det)) = self.det_cache.iter().flatten().find(|(tc, _)| *tc == t) {
            *det
        } else {
            let mut det = [[0.0; LANES]; 3];
            for (l, force) in self.forces.iter().enumerate() {
                if self.has_force[l] {
                    for (d, axis) in det.iter_mut().zip(force.axes()) {
                        // a lane at another time than its source (a
                        // vector environment's lanes restart apart)
                        // evaluates its own
                        d[l] = if src[l] == l || t[src[l]] != t[l] {
                            axis.value(t[l])
                        } else {
                            d[src[l]]
                        };
                    }
                }
            }
            self.det_cache[self.det_next] = Some((t, det));
            self.det_next ^= 1;
            det
        };
        let mut f = [[0.0; LANES]; 3];
        for (l, force) in self.forces.iter().enumerate() {
            if self.has_force[l] {
                let held = force.held_noise();
                for a in 0..3 {
                    f[a][l] = -(det[a][l] + held[a]);
                }
            }
        }
        self.last_force = Some((t, f));
        f
    }

    /// `ẏ = [q̇; q̈]` for the stage state `y` (2n) at time `t` into stage `k` (the
    /// single-run `RigidBodyPlant::derivative` per lane). `placed`: the lane data is placed
    /// at this `q` on every lane that matters ([`placed_at_y`](Self::placed_at_y)), so the
    /// ABA takes the placements from it.
    fn derivative(&mut self, t: Lanes, from_tmp: bool, k: usize, tau: &[Lanes], placed: bool) {
        let n = self.n;
        let f = self.link.map(|_| self.neg_force(t));
        let y = if from_tmp { &self.tmp } else { &self.y };
        let (q, v) = y.split_at(n);
        // each lane's torque pulses active at t, added to τ in their order
        // (the single-run RigidBodyPlant::derivative's arithmetic)
        let tau = if self.pulsed {
            self.tau_pulsed.copy_from_slice(tau);
            for (l, force) in self.forces.iter().enumerate() {
                for p in force.pulses().iter().filter(|p| p.active(t[l])) {
                    for (x, d) in self.tau_pulsed.iter_mut().zip(&p.torque) {
                        x[l] += d;
                    }
                }
            }
            &self.tau_pulsed[..]
        } else {
            tau
        };
        // τ − τ_f(q̇), or τ itself without friction
        let tau_eff: &[Lanes] = match &self.friction {
            Some(fr) => {
                // tanh(q̇ / v_s) of every joint and lane in one call (AVX2 where the CPU
                // has it; the same bits as the single-run Friction::torque's)
                for (t, vi) in self.tau_eff.iter_mut().zip(v) {
                    for l in 0..LANES {
                        t[l] = vi[l] * fr.inv_vs[l];
                    }
                }
                lanes::tanh_in_place(self.tau_eff.as_flattened_mut());
                for i in 0..n {
                    for l in 0..LANES {
                        let th = self.tau_eff[i][l];
                        self.tau_eff[i][l] = if fr.on[l] {
                            tau[i][l] - (fr.viscous[i][l] * v[i][l] + fr.coulomb[i][l] * th)
                        } else {
                            tau[i][l]
                        };
                    }
                }
                &self.tau_eff
            }
            None => tau,
        };
        let fext = self.link.zip(f.as_ref());
        let qdd = if placed {
            aba_placed(&self.lane_model, &mut self.data, v, tau_eff, fext)
        } else {
            aba_lanes(&self.lane_model, &mut self.data, q, v, tau_eff, fext)
        };
        let dy = &mut self.k[k];
        dy[..n].copy_from_slice(v);
        dy[n..].copy_from_slice(qdd);
    }

    /// Whether the lane data is placed ([`LaneData::placed_at`]) at `y`'s positions, bit
    /// for bit, on every active lane (an inactive lane's derivative is discarded, and lanes
    /// never mix, so its placement does not matter).
    fn placed_at_y(&self, active: Mask) -> bool {
        self.data.placed_at().is_some_and(|p| {
            p.iter()
                .zip(&self.y[..self.n])
                .all(|(p, q)| (0..LANES).all(|l| !active[l] || p[l].to_bits() == q[l].to_bits()))
        })
    }

    /// `tmp = y + h·k_k`.
    fn stage_state(&mut self, k: usize, h: f64) {
        for ((t, y), kk) in self.tmp.iter_mut().zip(&self.y).zip(&self.k[k]) {
            *t = std::array::from_fn(|l| y[l] + h * kk[l]);
        }
    }

    /// One RK4 step from `t` (per lane) by `h` of the active lanes (`Rk4::step`'s
    /// arithmetic).
    fn rk4_step(&mut self, active: Mask, t: Lanes, h: f64, tau: &[Lanes]) {
        let half = 0.5 * h;
        let times = t.map(|t| stage_times(t, h));
        let at = |i: usize| -> Lanes { std::array::from_fn(|l| times[l][i]) };
        let placed = self.placed_at_y(active);
        self.derivative(at(0), false, 0, tau, placed);
        self.stage_state(0, half);
        self.derivative(at(1), true, 1, tau, false);
        self.stage_state(1, half);
        self.derivative(at(1), true, 2, tau, false);
        self.stage_state(2, h);
        self.derivative(at(2), true, 3, tau, false);
        let sixth = h / 6.0;
        let [k1, k2, k3, k4] = &self.k;
        for (i, y) in self.y.iter_mut().enumerate() {
            // every lane's sum (one vector expression), kept on the active lanes only
            let next: Lanes = std::array::from_fn(|l| {
                y[l] + sixth * (k1[i][l] + 2.0 * k2[i][l] + 2.0 * k3[i][l] + k4[i][l])
            });
            for l in 0..LANES {
                if active[l] {
                    y[l] = next[l];
                }
            }
        }
    }
}

/// The start of RK4 step `s` of a period that starts at `t` (s), at the step `dt` (s).
#[inline]
fn substep_time(t: f64, s: usize, dt: f64) -> f64 {
    t + s as f64 * dt
}

/// The distinct stage times of an RK4 step of `h` (s) from `t` (s): `t`, `t + h/2` (the
/// second and third stages) and `t + h`.
#[inline]
fn stage_times(t: f64, h: f64) -> [f64; 3] {
    [t, t + 0.5 * h, t + h]
}

/// Per lane with a force, the first lane (≤ it) with a force of the same deterministic
/// part ([`Force::axes`]); lanes without a force map to themselves (and are skipped).
fn force_sources(forces: &[Force; LANES], has_force: Mask) -> [usize; LANES] {
    std::array::from_fn(|l| {
        (0..l)
            .find(|&m| has_force[m] && has_force[l] && forces[m].axes() == forces[l].axes())
            .unwrap_or(l)
    })
}

impl LanePlant for LaneRigidBodyPlant {
    fn dof(&self) -> usize {
        self.n
    }

    fn x1(&self) -> &[Lanes] {
        &self.y[..self.n]
    }

    fn x2(&self) -> &[Lanes] {
        &self.y[self.n..]
    }

    #[track_caller]
    fn set_state(&mut self, lane: usize, x1: &[f64], x2: &[f64]) {
        let n = self.n;
        assert!(
            x1.len() == n && x2.len() == n,
            "lane plant state sizes (n = {n})"
        );
        for i in 0..n {
            self.y[i][lane] = x1[i];
            self.y[n + i][lane] = x2[i];
        }
    }

    /// Draws each active lane's held disturbance noise (`RigidBodyPlant`'s sample).
    fn sample(&mut self, active: Mask, _t: f64) {
        self.last_force = None;
        for (f, on) in self.forces.iter_mut().zip(active) {
            if on {
                f.sample_noise();
            }
        }
    }

    fn check_period(&self, period: f64) -> Result<(), SimError> {
        match substeps(period, self.dt) {
            Some(_) => Ok(()),
            None => Err(SimError::Option {
                what: "controller_period",
                value: period.to_string(),
                reason: "must be an integer multiple (≥ 1) of the plant's dt",
            }),
        }
    }

    #[track_caller]
    fn advance(&mut self, active: Mask, t: f64, period: f64, tau: &[Lanes]) {
        self.advance_at(active, [t; LANES], period, tau);
    }

    /// Every active lane in one pass, each lane's force at its own times.
    #[track_caller]
    fn advance_at(&mut self, active: Mask, t: Lanes, period: f64, tau: &[Lanes]) {
        assert!(tau.len() == self.n, "lane plant torque size");
        if !active.iter().any(|&a| a) {
            return;
        }
        let steps = steps_per_period(period, self.dt);
        for s in 0..steps {
            let ts = t.map(|t| substep_time(t, s, self.dt));
            self.rk4_step(active, ts, self.dt, tau);
        }
    }

    /// The lane's state, and its force's noise stream restarted from `seed`
    /// ([`Force::reseed`]).
    fn reset_lane(&mut self, lane: usize, x1: &[f64], x2: &[f64], seed: u64) -> bool {
        self.set_state(lane, x1, x2);
        self.forces[lane].reseed(seed);
        self.last_force = None;
        true
    }

    /// robot-model's lane-parallel gravity on each lane's model (payload included), placing
    /// the lane data at `q` for the next RK4 step's first stage (module doc).
    fn gravity(&mut self, active: Mask, q: &[Lanes], out: &mut [Lanes]) -> bool {
        let g = place_gravity_lanes(&self.lane_model, &mut self.data, q);
        for (o, g) in out.iter_mut().zip(g) {
            for l in 0..LANES {
                if active[l] {
                    o[l] = g[l];
                }
            }
        }
        true
    }
    /// robot-model's lane-parallel CRBA on each lane's model (payload included).
    fn mass_matrices(&mut self, q: &[Lanes]) -> Option<&[Lanes]> {
        (q.len() == self.n).then(|| crba_lanes(&self.lane_model, &mut self.data, q))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plant() -> LaneRigidBodyPlant {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../models/xia2019-2link/xia2019-2link.urdf");
        let m =
            Arc::new(Model::from_urdf_file(&path, &robot_model::LoadOptions::default()).unwrap());
        LaneRigidBodyPlant::from_parts(
            std::array::from_fn(|_| (m.clone(), None, Force::zero(), None)),
            1e-3,
        )
        .unwrap()
    }

    /// The first stage reuses `gravity`'s placement exactly when its `q` equals the
    /// state's bit for bit on every active lane.
    #[test]
    fn the_first_stage_shares_the_placement_only_at_the_same_bits() {
        let mut p = plant();
        for l in 0..LANES {
            p.set_state(l, &[0.3 * l as f64, 0.0], &[0.1, -0.2]);
        }
        let all = [true; LANES];
        let mut g = vec![[0.0; LANES]; 2];
        assert!(!p.placed_at_y(all), "placed before any gravity call");
        let q = p.x1().to_vec();
        assert!(p.gravity(all, &q, &mut g));
        assert!(p.placed_at_y(all));
        // joint 1 is +0 in every lane: −0 in lane 2 is == but not the same bits
        let mut qz = q.clone();
        qz[1][2] = -0.0;
        assert!(p.gravity(all, &qz, &mut g));
        assert!(!p.placed_at_y(all));
        assert!(p.placed_at_y([true, true, false, true]), "lane 2 is off");
        // after an advance the stages have overwritten the placement
        assert!(p.gravity(all, &q, &mut g));
        p.advance(all, 0.0, 1e-3, &[[1.0; LANES]; 2]);
        assert!(!p.placed_at_y(all));
        assert!(p.data.placed_at().is_none());
    }
}
