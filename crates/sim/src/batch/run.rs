//! [`BatchSimulation`]: B scenarios of one structure run in lockstep, in
//! groups of [`LANES`] (the last group padded with inactive lanes), each
//! group one [`LanePlant`] and one [`LaneController`]; one [`RunOutput`] per
//! scenario, the same type and content as [`crate::run`] gives it.
//!
//! # One sample of a group
//! At `t_k = k·T_c` (the same `k` for every lane of a group), for every
//! active lane: the plant's held noise ([`LanePlant::sample`]), the lane's
//! reference, `x1 − c` and `x_d − c` and the barrier metrics; then the
//! group's [`LaneController::compute`]; a lane whose sample is refused ends
//! with the single-run engine's outcome; the accepted lanes are told the
//! applied torque, adapt over `T_c` (not at their last sample), and their
//! samples are recorded: the accumulators (errors, torque, effort with the
//! group plant's `G(q)`, barrier and device metrics) over the lanes at once
//! (`metrics::LaneAccumulator`, each lane the single-run recorder's
//! arithmetic, stored into the run's recorder when it is refused and at the
//! end), the rest through the single-run engine's recorder
//! (`run::record`: `V1(0)`, the model-dependent observer, trace rows) at
//! the samples it reads, a run's buffers filled from the lanes only there;
//! the lanes still running are
//! advanced over `T_c` ([`LanePlant::advance`]) and a lane whose state is no
//! longer finite ends as [`Outcome::PlantDiverged`](crate::Outcome). A lane
//! that ends is masked out; the others go on. Nothing allocates once built.
//!
//! # What a batch shares, and what runs alone
//! The batched runs must share a [`Structure`]: the number and names of the
//! joints, the law (the controller's name) and its number of adaptive
//! weights, the network label, `dt` and the controller period (the lanes
//! of a group are sampled at the same times). Gains, barriers and centres,
//! seeds, references, initial states, payloads and link parameters,
//! disturbances, durations, metrics windows and trace decimations differ
//! freely. Scenarios that differ in structure are refused with
//! [`BatchError::Structure`] naming the scenario and the field.
//!
//! Scenarios with a feature the batch loop does not cover run on the
//! single-run engine ([`Simulation`]) inside the same batch, their outputs
//! in their place ([`fallback_reason`] says which and why): an
//! `[actuator]`, a `[sensing]` chain, a moving `[barrier]`, RK4 weights
//! (`integrator.weights = "rk4"`) and the approximation samples
//! (`output.approximation_samples`, eq. 47's `F(Z)` evaluated with the
//! plant's disturbance state). They take no part in the structure check.
//!
//! # A plant of its own
//! [`BatchSimulation::with_plants`] pairs each control scenario with a
//! plant scenario, as [`Simulation::new`]`(&control)?.`[`with_plant`](Simulation::with_plant)`(`
//! [`Integrated::new`]`(plant.plant(), control.dt())?)` does for one run:
//! the controller (with its measurement noise), the reference, the initial
//! state, the timing (`dt`, `T_c`, duration), the metrics window, the
//! trace, the velocity-gain scan and the velocity limits come from the
//! control scenario (what the controller believes); the integrated plant
//! (model, payloads, disturbance force with the plant scenario's seed,
//! friction, torque pulses) and the model the observer, the effort's
//! `G(q)`, the bounds report and the stability indicator evaluate come
//! from the plant scenario (the true robot). The fallback and the
//! structure are the control scenario's; a control scenario that falls
//! back runs that same single-run pairing.
//!
//! # What the groups of a batch evaluate once
//! The groups of a batch step the same sample times, so a batch of two
//! groups or more evaluates the common time functions once for all of them:
//! the first run's reference at every sample (`ReferenceTape`, for every
//! lane with an equal reference) and each deterministic disturbance force
//! at every RK4 stage time ([`ForceTape`], for the groups whose lanes all
//! have it), looked up bit for bit. In [`BatchSimulation::finish`] each
//! group runs its four runs' model passes together
//! ([`LanePlant::mass_matrices`] and the certificates over the lanes,
//! `run::indicator::visit_lanes`), each run's result its own pass's.
//!
//! # Where the implementations are chosen
//! [`group_plant`] and [`group_controller`] (`batch/factory.rs`) build a
//! group's plant and controller from its four scenarios; they are the one
//! place where the lane types are chosen:
//! [`LaneRigidBodyPlant`](super::LaneRigidBodyPlant) and
//! [`IblfLanes`](control::batch::IblfLanes) where the group allows, else
//! [`PerLanePlant`](super::PerLanePlant) over the scenarios'
//! `Integrated<RigidBodyPlant>` and [`PerLane`](control::batch::PerLane)
//! over their controllers.
//!
//! # What is not per run
//! The controller's wall-clock time of a timed sample
//! (`metrics.step_time_ns_*`) is the group's `compute` + `adapt` time
//! divided by the group's accepted lanes at that sample, and
//! `metrics.wall_time_s` is the group's stepping time divided by its runs:
//! a run's share of the lockstep work.

use std::sync::Arc;
use std::time::Instant;

use control::batch::{LANES, LaneController, LaneReference, Lanes, Mask};
use control::{Controller, StepError};

use super::factory::group_plant_with;
pub use super::factory::{group_controller, group_plant, group_plant_at};
use super::plant::LanePlant;
use crate::error::SimError;
use crate::metrics::LaneAccumulator;
use crate::plant::{Dynamics, Integrated};
use crate::run::record::{Accepted, End, Recorder};
use crate::run::{LoopOptions, RunOutput, STEP_TIMING_STRIDE, Simulation};
use crate::scenario::Scenario;

mod member;
mod pass;
mod structure;
mod tape;

use member::{Run, Signals};
pub use structure::{Structure, fallback_reason};
use tape::{ForceShare, ReferenceTape};

/// Why a batch cannot be set up.
#[derive(Debug, thiserror::Error)]
pub enum BatchError {
    /// No scenario was given.
    #[error("a batch needs at least one scenario")]
    Empty,
    /// [`BatchSimulation::with_plants`] was given another number of plant
    /// scenarios than of control scenarios.
    #[error("a batch of {control} control scenarios needs {control} plant scenarios, got {plants}")]
    Plants {
        /// Number of control scenarios.
        control: usize,
        /// Number of plant scenarios.
        plants: usize,
    },
    /// Scenario `index` does not share the batch's structure (that of
    /// scenario `first`, the first batched one).
    #[error(
        "scenario {index} ({name}): {what} is {got}, but the batch's structure (scenario {first}) has {expected}: runs batched together must share their structure"
    )]
    Structure {
        /// Index of the scenario in the slice given.
        index: usize,
        /// Its name.
        name: String,
        /// The field that differs (e.g. `dt`, `law`, `joints`).
        what: &'static str,
        /// The batch's value.
        expected: String,
        /// This scenario's value.
        got: String,
        /// Index of the scenario that set the batch's structure.
        first: usize,
    },
    /// Scenario `index` could not be set up.
    #[error("scenario {index} ({name}): {source}")]
    Sim {
        /// Index of the scenario in the slice given.
        index: usize,
        /// Its name.
        name: String,
        /// The setup error.
        #[source]
        source: Box<SimError>,
    },
}

impl BatchError {
    fn sim(scenarios: &[Scenario], index: usize, source: SimError) -> Self {
        Self::Sim {
            index,
            name: scenarios[index].name().to_owned(),
            source: Box::new(source),
        }
    }
}

/// A group of up to [`LANES`] runs stepped in lockstep.
struct Group {
    plant: Box<dyn LanePlant + Send>,
    ctrl: Box<dyn LaneController + Send>,
    /// Lane `l` runs `runs[l]` (fewer than `LANES` in a padded group).
    runs: Vec<Run>,
    active: Mask,
    k: usize,
    period: f64,
    /// Structure-of-arrays signals, per joint and lane.
    q: Vec<Lanes>,
    x1c: Vec<Lanes>,
    xdc: Vec<Lanes>,
    xd_dot: Vec<Lanes>,
    xd_ddot: Vec<Lanes>,
    /// `x_d` (rad), not centred, for the true error's metrics.
    xd: Vec<Lanes>,
    /// The barrier centres `c` (rad).
    centre: Vec<Lanes>,
    tau: Vec<Lanes>,
    gravity: Vec<Lanes>,
    status: [Result<(), StepError>; LANES],
    /// The runs' accumulators, stepped over the lanes (stored into each
    /// run's recorder when it is refused, and in `finish`; `stored`).
    acc: LaneAccumulator,
    stored: Mask,
    /// Each lane's `violations` before this sample's barrier metrics.
    before: [u64; LANES],
    wall: f64,
    /// Per lane, the first lane with an equal reference (itself if none):
    /// its `x_d(t)` is copied, bit for bit, instead of evaluated again.
    ref_src: [usize; LANES],
    /// The batch's shared reference samples, and which lanes' reference
    /// they are (module doc).
    tape: Option<(Arc<ReferenceTape>, Mask)>,
}

/// Where scenario `i`'s run is.
enum Slot {
    /// Lane `lane` of group `group`.
    Lane { group: usize, lane: usize },
    /// The single-run engine, `singles[i]`.
    Single(usize),
}

/// B scenarios stepped in lockstep groups of [`LANES`] (module doc).
/// [`new`](Self::new) allocates everything; [`run_to_end`](Self::run_to_end)
/// allocates nothing; [`finish`](Self::finish) post-processes.
pub struct BatchSimulation {
    groups: Vec<Group>,
    singles: Vec<Simulation>,
    slots: Vec<Slot>,
}

impl std::fmt::Debug for BatchSimulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BatchSimulation")
            .field("runs", &self.slots.len())
            .field("groups", &self.groups.len())
            .field("singles", &self.singles.len())
            .finish()
    }
}

impl BatchSimulation {
    /// Sets up the runs of `scenarios` (B ≥ 1): the batched ones in groups
    /// of [`LANES`] in their order, the others ([`fallback_reason`]) on the
    /// single-run engine.
    ///
    /// # Errors
    /// [`BatchError::Empty`] for no scenario; [`BatchError::Structure`] if
    /// a batched scenario does not share the first batched one's
    /// [`Structure`]; [`BatchError::Sim`] if one cannot be set up.
    pub fn new(scenarios: &[Scenario]) -> Result<Self, BatchError> {
        Self::build(scenarios, scenarios)
    }

    /// Sets up the runs of the control scenarios `control` (B ≥ 1), run `i`
    /// on the plant of `plants[i]` (module doc, "A plant of its own"): the
    /// batched ones in groups of [`LANES`], the others
    /// ([`fallback_reason`] of the control scenario) on the single-run
    /// engine as `Simulation::new(&control[i])?.with_plant(…)`.
    /// `with_plants(s, s)` is [`new`](Self::new)`(s)`.
    ///
    /// # Errors
    /// As [`new`](Self::new); [`BatchError::Plants`] if the slices differ
    /// in length; [`BatchError::Sim`] naming the plant scenario if its plant
    /// cannot be integrated at the control scenario's `dt`.
    pub fn with_plants(control: &[Scenario], plants: &[Scenario]) -> Result<Self, BatchError> {
        if control.len() != plants.len() {
            return Err(BatchError::Plants {
                control: control.len(),
                plants: plants.len(),
            });
        }
        Self::build(control, plants)
    }

    fn build(scenarios: &[Scenario], plants: &[Scenario]) -> Result<Self, BatchError> {
        if scenarios.is_empty() {
            return Err(BatchError::Empty);
        }
        let sim_err = |index: usize| move |e| BatchError::sim(scenarios, index, e);
        let mut slots = Vec::with_capacity(scenarios.len());
        let mut singles = Vec::new();
        let mut lanes: Vec<usize> = Vec::new();
        let mut parts = Vec::new();
        let mut first: Option<(usize, Structure)> = None;
        for (i, s) in scenarios.iter().enumerate() {
            if fallback_reason(s).is_some() {
                slots.push(Slot::Single(singles.len()));
                let sim = Simulation::new(s).map_err(sim_err(i))?;
                let sim = if std::ptr::eq(s, &plants[i]) {
                    sim
                } else {
                    let plant_err = |e| BatchError::sim(plants, i, e);
                    let plant = Integrated::new(plants[i].plant(), s.dt()).map_err(plant_err)?;
                    sim.with_plant(plant).map_err(sim_err(i))?
                };
                singles.push(sim);
                continue;
            }
            let (ctrl, opts) = Simulation::scenario_parts(s).map_err(sim_err(i))?;
            let st = Structure::from_parts(ctrl.as_ref(), &opts);
            match &first {
                None => first = Some((i, st)),
                Some((f, base)) => {
                    if let Some((what, expected, got)) = base.difference(&st) {
                        return Err(BatchError::Structure {
                            index: i,
                            name: s.name().to_owned(),
                            what,
                            expected,
                            got,
                            first: *f,
                        });
                    }
                }
            }
            slots.push(Slot::Lane {
                group: lanes.len() / LANES,
                lane: lanes.len() % LANES,
            });
            lanes.push(i);
            parts.push((ctrl, opts));
        }
        let mut groups = Vec::with_capacity(lanes.len().div_ceil(LANES));
        let mut share = ForceShare {
            on: lanes.len() > LANES,
            periods: parts.iter().map(|(_, o)| o.periods).max().unwrap_or(0),
            tapes: Vec::new(),
        };
        let mut parts = parts.into_iter();
        for chunk in lanes.chunks(LANES) {
            let members = parts.by_ref().take(chunk.len()).collect();
            groups.push(Group::new((scenarios, plants), chunk, members, &mut share)?);
        }
        share_reference(&mut groups);
        Ok(Self {
            groups,
            singles,
            slots,
        })
    }

    /// Number of runs B.
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// Always false: a batch has at least one run.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    /// Number of lockstep groups (`⌈batched runs / LANES⌉`).
    pub fn groups(&self) -> usize {
        self.groups.len()
    }

    /// Number of runs on the single-run engine ([`fallback_reason`]).
    pub fn singles(&self) -> usize {
        self.singles.len()
    }

    /// Steps every run until it ends: each group in lockstep until all its
    /// lanes have ended, then each single run. Allocation-free.
    pub fn run_to_end(&mut self) {
        for g in &mut self.groups {
            g.run_to_end();
        }
        for s in &mut self.singles {
            s.run_to_end();
        }
    }

    /// Post-processes into one [`RunOutput`] per scenario, in the order
    /// given (allocates; call once at the end).
    pub fn finish(self) -> Vec<RunOutput> {
        let mut lanes: Vec<Vec<Option<RunOutput>>> = self
            .groups
            .into_iter()
            .map(|g| g.finish().into_iter().map(Some).collect())
            .collect();
        let mut singles: Vec<Option<RunOutput>> =
            self.singles.into_iter().map(|s| Some(s.finish())).collect();
        self.slots
            .iter()
            .map(|slot| {
                let out = match *slot {
                    Slot::Lane { group, lane } => lanes[group][lane].take(),
                    Slot::Single(i) => singles[i].take(),
                };
                out.unwrap_or_else(|| unreachable!("every slot holds one run"))
            })
            .collect()
    }
}

/// Runs `scenarios` batched ([`BatchSimulation`]) from start to end: one
/// [`RunOutput`] per scenario, in order.
///
/// # Errors
/// As [`BatchSimulation::new`]. A run that hits a barrier or diverges is not
/// an error: see [`RunOutput::outcome`].
pub fn run_batch(scenarios: &[Scenario]) -> Result<Vec<RunOutput>, BatchError> {
    let mut b = BatchSimulation::new(scenarios)?;
    b.run_to_end();
    Ok(b.finish())
}

/// Runs the control scenarios `control`, run `i` on the plant of
/// `plants[i]` ([`BatchSimulation::with_plants`]), from start to end: one
/// [`RunOutput`] per control scenario, in order.
///
/// # Errors
/// As [`BatchSimulation::with_plants`].
pub fn run_batch_with_plants(
    control: &[Scenario],
    plants: &[Scenario],
) -> Result<Vec<RunOutput>, BatchError> {
    let mut b = BatchSimulation::with_plants(control, plants)?;
    b.run_to_end();
    Ok(b.finish())
}

/// Gives the groups that follow the first run's reference, at its period,
/// one shared [`ReferenceTape`] (when there are two groups or more: a
/// single group evaluates each sample once already).
fn share_reference(groups: &mut [Group]) {
    if groups.len() < 2 {
        return;
    }
    let first = &groups[0].runs[0];
    let (reference, period) = (first.reference.clone(), groups[0].period);
    let on = |g: &Group| -> Mask {
        std::array::from_fn(|l| {
            g.period == period && g.runs.get(l).is_some_and(|r| r.reference == reference)
        })
    };
    let periods = groups
        .iter()
        .flat_map(|g| {
            let on = on(g);
            g.runs
                .iter()
                .enumerate()
                .filter(move |(l, _)| on[*l])
                .map(|(_, r)| r.opts.periods)
        })
        .max()
        .unwrap_or(0);
    let tape = Arc::new(ReferenceTape::new(
        &reference,
        first.xd.len(),
        period,
        periods,
    ));
    for g in groups.iter_mut() {
        let on = on(g);
        if on.contains(&true) {
            g.tape = Some((Arc::clone(&tape), on));
        }
    }
}

impl Group {
    /// The group of the control scenarios `scenarios[chunk[l]]` (1 to
    /// `LANES` of them) on the plants of `plants[chunk[l]]`, with the
    /// single-run engine's controllers and options `members`.
    fn new(
        (scenarios, plants): (&[Scenario], &[Scenario]),
        chunk: &[usize],
        members: Vec<(Box<dyn Controller + Send>, LoopOptions)>,
        share: &mut ForceShare,
    ) -> Result<Self, BatchError> {
        let pad = chunk[0];
        let lane_of = |l: usize| chunk.get(l).copied().unwrap_or(pad);
        let group: [&Scenario; LANES] = std::array::from_fn(|l| &scenarios[lane_of(l)]);
        let plant_group: [&Scenario; LANES] = std::array::from_fn(|l| &plants[lane_of(l)]);
        let mut runs = Vec::with_capacity(chunk.len());
        let mut ctrls = Vec::with_capacity(LANES);
        for (&index, (ctrl, opts)) in chunk.iter().zip(members) {
            let s = &scenarios[index];
            let mut model = plants[index].plant();
            let has_model = Dynamics::model(&mut model).is_some();
            let mut rec = Recorder::new(s.dof(), &opts, has_model, s.x1_0(), ctrl.adaptive_len());
            rec.velocity_gain = crate::stability::velocity_gain(s.controller_spec());
            rec.dev = crate::metrics::DeviceAccumulator::new(
                s.dof(),
                opts.metrics_window,
                s.velocity_limits(),
            );
            runs.push(Run::new(s, opts, rec, model, ctrl.as_ref()));
            ctrls.push(ctrl);
        }
        // padding lanes: the first run's scenario again, never active
        while ctrls.len() < LANES {
            let (ctrl, _) = Simulation::scenario_parts(&scenarios[pad])
                .map_err(|e| BatchError::sim(scenarios, pad, e))?;
            ctrls.push(ctrl);
        }
        let ctrls: [Box<dyn Controller + Send>; LANES] = ctrls
            .try_into()
            .unwrap_or_else(|_| unreachable!("LANES controllers were built"));
        let dt = runs[0].opts.dt;
        let period = runs[0].opts.controller_period;
        let mut plant = group_plant_with(plant_group, dt, |p| share.attach(p, period, dt))
            .map_err(|e| BatchError::sim(plants, pad, e))?;
        plant
            .check_period(period)
            .map_err(|e| BatchError::sim(scenarios, pad, e))?;
        for (l, s) in group.iter().enumerate() {
            plant.set_state(l, s.x1_0(), s.x2_0());
        }
        let ctrl = group_controller(group, ctrls);
        let n = plant.dof();
        let centre = (0..n)
            .map(|i| std::array::from_fn(|l| runs.get(l).map_or(0.0, |r| r.opts.centre[i])))
            .collect();
        let acc = LaneAccumulator::load(
            &runs
                .iter()
                .map(|r| (&r.rec.acc, &r.rec.dev, &r.opts.ka[..]))
                .collect::<Vec<_>>(),
        );
        let soa = || vec![[0.0; LANES]; n];
        let mut active = [false; LANES];
        active[..runs.len()].fill(true);
        let ref_src = std::array::from_fn(|l| {
            (0..l.min(runs.len()))
                .find(|&m| l < runs.len() && runs[m].reference == runs[l].reference)
                .unwrap_or(l)
        });
        Ok(Self {
            plant,
            ctrl,
            runs,
            active,
            k: 0,
            period,
            q: soa(),
            x1c: soa(),
            xdc: soa(),
            xd_dot: soa(),
            xd_ddot: soa(),
            xd: soa(),
            centre,
            tau: soa(),
            gravity: soa(),
            status: [Ok(()); LANES],
            acc,
            stored: [false; LANES],
            before: [0; LANES],
            wall: 0.0,
            ref_src,
            tape: None,
        })
    }

    fn run_to_end(&mut self) {
        let clock = Instant::now();
        while self.step() {}
        self.wall += clock.elapsed().as_secs_f64();
    }

    /// One controller period of every active lane (module doc). Returns
    /// false once every lane has ended. Allocation-free.
    fn step(&mut self) -> bool {
        let (k, period) = (self.k, self.period);
        let t = k as f64 * period;
        let active = self.active;
        if !active.contains(&true) {
            return false;
        }
        self.plant.sample(active, t);
        self.gather(active, k, t);
        let r = LaneReference {
            xd: &self.xdc,
            xd_dot: &self.xd_dot,
            xd_ddot: &self.xd_ddot,
        };
        let clock = k.is_multiple_of(STEP_TIMING_STRIDE).then(Instant::now);
        self.ctrl.set_time(t);
        let x2 = self.plant.x2();
        self.ctrl
            .compute(active, &self.x1c, x2, &r, &mut self.tau, &mut self.status);
        let mut ok = active;
        for (l, run) in self.runs.iter_mut().enumerate() {
            if let (true, Err(e)) = (active[l], self.status[l]) {
                // the refusal's violation is counted on the run's own accumulator
                self.acc.store(l, &mut run.rec.acc, &mut run.rec.dev);
                self.stored[l] = true;
                run.rec.refused(t, e, self.before[l]);
                run.stop(k, (&self.q, l));
                ok[l] = false;
            }
        }
        self.ctrl.observe_applied(ok, &self.tau);
        let mut adapt = ok;
        for (l, run) in self.runs.iter().enumerate() {
            adapt[l] &= k != run.opts.periods;
        }
        // every batched run has the zero-order-hold weights (fallback_reason)
        self.ctrl.adapt(adapt, period);
        if let Some(clock) = clock {
            let accepted = ok.iter().filter(|&&a| a).count().max(1) as u64;
            let ns = clock.elapsed().as_nanos() as u64 / accepted;
            for (l, run) in self.runs.iter_mut().enumerate() {
                if ok[l] {
                    run.rec.timed(ns);
                }
            }
        }
        let has_gravity = self.plant.gravity(ok, &self.q, &mut self.gravity);
        let diag = self.ctrl.diagnostics();
        let errors = (&diag.e[..], &diag.z[..], &self.tau[..]);
        let gravity = has_gravity.then_some(&self.gravity[..]);
        self.acc.sample(ok, t, errors, gravity, period);
        self.acc.state(ok, t, self.plant.x2(), &self.q, &self.xd);
        let signals = Signals {
            x: (&self.q, self.plant.x2()),
            x1c: &self.x1c,
            xd: &self.xd,
            tau: &self.tau,
        };
        for (l, run) in self.runs.iter_mut().enumerate() {
            if !ok[l] {
                continue;
            }
            let last = k == run.opts.periods;
            if run.rec.reads_signals(&run.opts, k, last) {
                // the recorder reads α, α̇ and the weight norms only in a
                // trace row (Recorder::accepted_rest), τ₁ and τ₂ never
                run.fill(l, &signals, diag, run.opts.trace_row(k, last));
                let sample = Accepted {
                    k,
                    t,
                    q: &run.q,
                    v: &run.v,
                    x1c: &run.x1c,
                    xd: &run.xd,
                    tau: &run.tau,
                    d: &run.diag,
                    actuator: None,
                    measured: None,
                    last,
                };
                let model = Dynamics::model(&mut run.model);
                run.rec.accepted_rest(&run.opts, &sample, model);
            } else {
                let has_model = Dynamics::model(&mut run.model).is_some();
                run.rec.accepted_time(t, has_model);
            }
            if last {
                ok[l] = false;
            }
        }
        self.plant.advance(ok, t, period, &self.tau);
        let (x1, x2) = (self.plant.x1(), self.plant.x2());
        for (l, run) in self.runs.iter_mut().enumerate() {
            if ok[l] && x1.iter().chain(x2).any(|x| !x[l].is_finite()) {
                run.rec.diverged(t);
                run.stop(k, (x1, l));
                ok[l] = false;
            }
        }
        self.active = ok;
        self.k += 1;
        ok.contains(&true)
    }

    /// Every active lane's state, reference and barrier metrics at `t`,
    /// into the structure-of-arrays inputs (a run's own buffers get its
    /// reference only when it evaluates it; `Run::fill` copies the rest
    /// where the recorder reads them).
    fn gather(&mut self, active: Mask, k: usize, t: f64) {
        let x1 = self.plant.x1();
        let tape = self
            .tape
            .as_ref()
            .and_then(|(tp, on)| Some((tp.row(k)?, on)));
        let n = self.q.len();
        for (l, run) in self.runs.iter_mut().enumerate() {
            if !active[l] {
                continue;
            }
            let src = self.ref_src[l];
            let (xd, xd_dot, xd_ddot) = (&mut self.xd, &mut self.xd_dot, &mut self.xd_ddot);
            match tape {
                Some(((r, r_dot, r_ddot), on)) if on[l] => {
                    for i in 0..n {
                        (xd[i][l], xd_dot[i][l], xd_ddot[i][l]) = (r[i], r_dot[i], r_ddot[i]);
                    }
                }
                // an earlier lane with an equal reference, bit for bit
                _ if src < l && active[src] => {
                    for i in 0..n {
                        (xd[i][l], xd_dot[i][l], xd_ddot[i][l]) =
                            (xd[i][src], xd_dot[i][src], xd_ddot[i][src]);
                    }
                }
                _ => {
                    run.reference
                        .eval_into(t, &mut run.xd, &mut run.xd_dot, &mut run.xd_ddot);
                    for i in 0..n {
                        (xd[i][l], xd_dot[i][l], xd_ddot[i][l]) =
                            (run.xd[i], run.xd_dot[i], run.xd_ddot[i]);
                    }
                }
            }
        }
        // the change of coordinates of a centred barrier (exact for c = 0)
        let soa = self.q.iter_mut().zip(&mut self.x1c).zip(&mut self.xdc);
        for (((q, x1c), xdc), ((x, c), xd)) in soa.zip(x1.iter().zip(&self.centre).zip(&self.xd)) {
            for l in 0..LANES {
                if active[l] {
                    q[l] = x[l];
                    x1c[l] = x[l] - c[l];
                    xdc[l] = xd[l] - c[l];
                }
            }
        }
        self.before = self.acc.violations();
        self.acc.barrier(active, &self.x1c);
    }

    fn finish(mut self) -> Vec<RunOutput> {
        let mut passes = self.model_passes();
        let share = self.wall / self.runs.len() as f64;
        let (ctrl, period) = (self.ctrl, self.period);
        for (l, run) in self.runs.iter_mut().enumerate() {
            if !self.stored[l] {
                self.acc.store(l, &mut run.rec.acc, &mut run.rec.dev);
            }
        }
        self.runs
            .into_iter()
            .enumerate()
            .map(|(l, mut run)| {
                let mut w = vec![0.0; ctrl.adaptive_len()];
                ctrl.adaptive_state(l, &mut w);
                run.rec.wall = share;
                let end = End {
                    controller: ctrl.name(),
                    final_weights: w,
                    model: Dynamics::model(&mut run.model),
                    stop: (&run.stop_q, run.stop_k as f64 * period),
                    actuator: None,
                    sensing: None,
                    moving: None,
                    pass: passes[l].take(),
                };
                run.rec.finish(&run.opts, end)
            })
            .collect()
    }
}
