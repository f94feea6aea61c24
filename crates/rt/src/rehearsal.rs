//! One timed run: the scenario's controller at a fixed wall-clock rate in a
//! control thread, the scenario's plant integrated in real time in a plant
//! thread, exchanging state and torque through two seqlocks
//! ([`crate::exchange`]).
//!
//! # The two threads
//!
//! Both run on one `CLOCK_MONOTONIC` grid `t_j = t_0 + j·T` (`T` the
//! period, 1 ms by default) with absolute-time sleeps
//! ([`crate::sys::wait_until_ns`]):
//!
//! * **plant** ("the robot"): wakes at `t_{j+1}`, reads the latest torque,
//!   integrates the scenario's [`RigidBodyPlant`] over `[t_j, t_{j+1}]`
//!   with that torque held (sim's RK4 at the scenario's `dt`; the
//!   disturbance noise drawn at `t_j`, as in a simulation), and publishes
//!   the state `x(t_{j+1})` stamped `j + 1`. A plant that wakes more than a
//!   period late integrates every period it owes at once (the physics does
//!   not wait), so its simulated time keeps up with the wall clock.
//! * **control**: wakes at `t_k + φ` (`φ` the control phase, 200 µs by
//!   default, so the state of `t_k` has been published), reads the latest
//!   state, evaluates the reference at the state's time, computes `τ`
//!   ([`control::Controller::compute`] on the barrier coordinates `x1 − c`), adapts
//!   the weights over `T` (the discrete update a robot runs), and
//!   publishes `τ` stamped with the state's index.
//!
//! When every step meets its deadline the plant integrates
//! `[t_k, t_{k+1}]` under the `τ` computed from `x(t_k)` — the zero-order
//! hold of an offline simulation. A late controller shows as a plant
//! period under an older `τ` ([`RunResult::stale_taus`]), a late plant as a
//! control step on an older state ([`RunResult::stale_states`]).
//!
//! # Measurements
//!
//! Per control cycle: the wake-up jitter (actual wake minus the scheduled
//! `t_k + φ`, ns) and the step latency (from the wake to the publication of
//! `τ`: state read, reference, `compute`, `adapt`, publication). A
//! **deadline miss** is a step that ends after the next cycle's scheduled
//! wake (`t_{k+1} + φ`: it did not finish within its 1 ms period) or a
//! cycle skipped because the thread woke more than a period late; a
//! **budget miss** a step whose latency exceeds the compute budget (500 µs
//! by default: what libfranka leaves of its 1 ms). The plant thread
//! records its wake jitter, its integration time per wake and its
//! real-time factor.
//!
//! Both threads run with the counting allocator of `neurobarrier-alloc-count`
//! armed from the first cycle to the last; the counts are part of the
//! result.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};

use alloc_count::Counting;
use control::{Reference, StepError};
use serde::Serialize;
use sim::plant::{Integrated, Plant};
use sim::{RigidBodyPlant, Scenario};

use crate::error::RtError;
use crate::exchange::{Publisher, Subscriber, channel};
use crate::load::Load;
use crate::stats::{LogHistogram, Recorder, Summary};
use crate::sys::{self, Priority};

/// Stack size of the control and plant threads, bytes.
const THREAD_STACK: usize = 8 << 20;
/// Bytes of stack each timed thread writes before its loop.
const PREFAULT_STACK: usize = 512 << 10;

/// The timing settings of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RtOptions {
    /// Wall-clock length of the timed loop, s. Default 600 (10 minutes).
    pub duration_s: f64,
    /// Control (and plant publication) period `T`, s. Default 0.001 (1 kHz).
    /// Must be a whole multiple of the scenario's plant `dt`.
    pub period_s: f64,
    /// Control phase `φ`: the control thread wakes `φ` after the plant's
    /// publication instant, s. Default 200e-6. In `[0, T)`.
    pub phase_s: f64,
    /// Compute budget of a step, s. Default 500e-6.
    pub budget_s: f64,
    /// `SCHED_FIFO` priority of the control thread (the plant thread gets
    /// one less; load threads stay at normal priority). 0: do not ask.
    /// Default 80.
    pub priority: i32,
    /// Spin tail: sleep until `spin` before each wake-up and busy-wait the
    /// rest, s. Default 0 (pure `clock_nanosleep`).
    pub spin_s: f64,
    /// Call `mlockall(MCL_CURRENT | MCL_FUTURE)` before the run. Default on.
    pub lock_memory: bool,
}

impl Default for RtOptions {
    fn default() -> Self {
        Self {
            duration_s: 600.0,
            period_s: 1e-3,
            phase_s: 200e-6,
            budget_s: 500e-6,
            priority: 80,
            spin_s: 0.0,
            lock_memory: true,
        }
    }
}

impl RtOptions {
    /// Checks the settings and returns the number of cycles
    /// `round(duration / T)`.
    ///
    /// # Errors
    /// [`RtError::Option`] naming the setting.
    pub fn cycles(&self) -> Result<usize, RtError> {
        let bad = |what: &'static str, value: f64, reason: &'static str| RtError::Option {
            what,
            value: value.to_string(),
            reason,
        };
        let p = self.period_s;
        if !(p.is_finite() && (1e-5..=1.0).contains(&p)) {
            return Err(bad("period", p, "must be in [10 µs, 1 s]"));
        }
        let d = self.duration_s;
        if !(d.is_finite() && d > 0.0 && d <= 86_400.0) {
            return Err(bad("duration", d, "must be > 0 s and at most one day"));
        }
        if !(self.phase_s.is_finite() && self.phase_s >= 0.0 && self.phase_s < p) {
            return Err(bad("phase", self.phase_s, "must be in [0, period)"));
        }
        if !(self.budget_s.is_finite() && self.budget_s > 0.0) {
            return Err(bad("budget", self.budget_s, "must be > 0 s"));
        }
        if !(self.spin_s.is_finite() && self.spin_s >= 0.0 && self.spin_s < p) {
            return Err(bad("spin", self.spin_s, "must be in [0, period)"));
        }
        if !(0..=99).contains(&self.priority) {
            return Err(bad(
                "priority",
                f64::from(self.priority),
                "must be in 0..=99 (0: normal priority)",
            ));
        }
        let cycles = (d / p).round();
        if cycles < 1.0 {
            return Err(bad("duration", d, "must be at least one period"));
        }
        Ok(cycles as usize)
    }
}

/// What the plant thread did.
#[derive(Debug, Clone, Serialize)]
pub struct PlantResult {
    /// Scheduling obtained by the plant thread.
    pub priority: Priority,
    /// Periods integrated (each `T` of simulated time).
    pub periods: u64,
    /// Simulated time / wall time of the plant loop (1.0: real time).
    pub real_time_factor: f64,
    /// Wake-up jitter of the plant thread (actual minus scheduled), µs.
    pub wake_jitter: Option<Summary>,
    /// Integration time per wake (all periods it owed, plus publication), µs.
    pub step: Option<Summary>,
    /// Wakes more than one period late (the plant then integrated several
    /// periods at once).
    pub late_wakes: u64,
    /// Allocation calls of the plant thread during its loop (must be 0).
    pub allocations: usize,
    /// Times the plant thread was preempted during its loop
    /// ([`sys::involuntary_switches`]).
    pub involuntary_switches: u64,
    /// Why the plant stopped early (a non-finite state), if it did.
    pub diverged: Option<String>,
}

/// The result of one run (one load level).
#[derive(Debug, Clone, Serialize)]
pub struct RunResult {
    /// Load threads running during the run.
    pub load_threads: usize,
    /// Buffer sweeps the load threads completed (evidence of the load).
    pub load_sweeps: u64,
    /// Scheduling obtained by the control thread.
    pub priority: Priority,
    /// Cycles of the schedule (`round(duration / T)`).
    pub cycles_scheduled: usize,
    /// Cycles run (a step computed and published).
    pub cycles_run: usize,
    /// Cycles skipped because the control thread woke more than a period late.
    pub cycles_skipped: usize,
    /// Step latency (wake to publication of `τ`), µs.
    pub latency: Option<Summary>,
    /// Wake-up jitter of the control thread (actual minus scheduled), µs.
    pub jitter: Option<Summary>,
    /// Histogram of the step latencies (ns bins).
    pub latency_histogram: LogHistogram,
    /// Histogram of the wake-up jitter (ns bins).
    pub jitter_histogram: LogHistogram,
    /// Steps that ended after the next cycle's scheduled wake, plus skipped cycles.
    pub deadline_misses: usize,
    /// Steps whose latency exceeded the budget.
    pub budget_misses: usize,
    /// The budget, µs.
    pub budget_us: f64,
    /// Control steps that read a state older than their cycle's.
    pub stale_states: usize,
    /// Plant periods integrated under a torque older than the previous state's.
    pub stale_taus: u64,
    /// Seqlock reads retried because a write overlapped (both threads).
    pub exchange_retries: u64,
    /// Largest tracking error `max_i |x1_i − x_d,i|` over the run, rad
    /// (evidence the loop was closed: it stays far below the barrier).
    pub max_abs_error_rad: f64,
    /// Allocation calls of the control thread during its loop (must be 0).
    pub allocations: usize,
    /// Times the control thread was preempted during its loop
    /// ([`sys::involuntary_switches`]).
    pub involuntary_switches: u64,
    /// CPU time stolen by the hypervisor from this machine's CPUs during
    /// the run, s (summed over CPUs; [`sys::steal_seconds`]); `None` when
    /// the kernel does not report it.
    pub host_steal_s: Option<f64>,
    /// `"completed"`, or why the controller stopped the run.
    pub outcome: String,
    /// The plant thread.
    pub plant: PlantResult,
}

impl RunResult {
    /// True when the run completed with no allocation in either loop and
    /// the plant did not diverge.
    pub fn is_clean(&self) -> bool {
        self.outcome == "completed"
            && self.allocations == 0
            && self.plant.allocations == 0
            && self.plant.diverged.is_none()
    }
}

/// The start and stop of the timed threads: each reports itself ready, the
/// main thread then sets the grid origin `t_0` (ns); `stop` ends both loops
/// early (a controller refusal, a diverged plant, a failed spawn).
#[derive(Debug)]
struct Start {
    ready: AtomicUsize,
    t0: AtomicU64,
    stop: AtomicBool,
}

impl Start {
    /// Reports this thread ready and waits (sleeping 1 ms at a time, before
    /// the timed loop) until `t_0` is set; `None` if stopped first.
    fn wait(&self) -> Option<u64> {
        self.ready.fetch_add(1, Ordering::AcqRel);
        loop {
            if self.stop.load(Ordering::Acquire) {
                return None;
            }
            let t0 = self.t0.load(Ordering::Acquire);
            if t0 != 0 {
                return Some(t0);
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
    }
}

/// Everything the control thread owns.
struct ControlSide {
    ctrl: control::BoxedController,
    reference: sim::SinusoidReference,
    centre: Vec<f64>,
    state_rx: Subscriber,
    tau_tx: Publisher,
    n: usize,
}

/// What the control thread returns.
struct ControlOut {
    priority: Priority,
    latency: Recorder,
    jitter: Recorder,
    run: usize,
    skipped: usize,
    deadline: usize,
    budget: usize,
    stale: usize,
    retries: u64,
    max_err: f64,
    allocations: usize,
    switches: u64,
    error: Option<StepError>,
}

/// Everything the plant thread owns.
struct PlantSide {
    plant: Integrated<RigidBodyPlant>,
    state_tx: Publisher,
    tau_rx: Subscriber,
    n: usize,
}

/// Runs one rehearsal of `s` with `load` busy threads. Memory locking is
/// the caller's ([`crate::rehearse`] locks once for all runs).
///
/// # Errors
/// [`RtError::Option`] for bad settings or a period that is not a multiple
/// of the scenario's `dt`; [`RtError::Control`] if the controller cannot be
/// built; [`RtError::Thread`] if a thread cannot be spawned or panicked.
/// A controller refusal during the run is not an error: it ends the run
/// and is its [`RunResult::outcome`].
pub fn run_once(s: &Scenario, o: &RtOptions, load: usize) -> Result<RunResult, RtError> {
    let cycles = o.cycles()?;
    let n = s.dof();
    let ctrl = s
        .controller_spec()
        .build()
        .map_err(|e| RtError::Control(e.to_string()))?;
    let mut plant = Integrated::new(s.plant(), s.dt()).map_err(RtError::Sim)?;
    plant.check_period(o.period_s).map_err(RtError::Sim)?;
    plant.set_state(s.x1_0(), s.x2_0());
    let (mut state_tx, state_rx) = channel(2 * n);
    let (tau_tx, tau_rx) = channel(n);
    let mut y0 = s.x1_0().to_vec();
    y0.extend_from_slice(s.x2_0());
    state_tx.publish(0, &y0);

    let control = ControlSide {
        ctrl,
        reference: s.reference().clone(),
        centre: s.barrier_centre().to_vec(),
        state_rx,
        tau_tx,
        n,
    };
    let plant = PlantSide {
        plant,
        state_tx,
        tau_rx,
        n,
    };
    let start = Arc::new(Start {
        ready: AtomicUsize::new(0),
        t0: AtomicU64::new(0),
        stop: AtomicBool::new(false),
    });
    // The load is started from this (normal-priority) thread so that it
    // inherits normal scheduling; dropping it on any path stops it.
    let load = Load::start(load).map_err(|e| RtError::Thread(format!("load thread: {e}")))?;
    let steal0 = sys::steal_seconds();
    let o2 = o.clone();
    let st = start.clone();
    let ch = std::thread::Builder::new()
        .name("rt-control".into())
        .stack_size(THREAD_STACK)
        .spawn(move || control_loop(control, &o2, cycles, &st))
        .map_err(|e| RtError::Thread(format!("control thread: {e}")))?;
    let o3 = o.clone();
    let st = start.clone();
    let ph = match std::thread::Builder::new()
        .name("rt-plant".into())
        .stack_size(THREAD_STACK)
        .spawn(move || plant_loop(plant, &o3, cycles, &st))
    {
        Ok(h) => h,
        Err(e) => {
            // the control thread waits for t0: the stop flag releases it
            start.stop.store(true, Ordering::Release);
            let _ = ch.join();
            return Err(RtError::Thread(format!("plant thread: {e}")));
        }
    };
    while start.ready.load(Ordering::Acquire) < 2 && !(ch.is_finished() || ph.is_finished()) {
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    // the grid starts 20 ms from now, when both threads wait for it
    start
        .t0
        .store(sys::now_ns() + 20_000_000, Ordering::Release);
    let c = ch.join();
    if c.is_err() {
        // a control thread that panicked never set the stop flag
        start.stop.store(true, Ordering::Release);
    }
    let p = ph.join();
    let steal = sys::steal_seconds().zip(steal0).map(|(b, a)| b - a);
    let load_threads = load.threads();
    let load_sweeps = load.stop();
    let c = c.map_err(|_| RtError::Thread("the control thread panicked".into()))?;
    let p = p.map_err(|_| RtError::Thread("the plant thread panicked".into()))?;

    let outcome = match c.error {
        None => "completed".to_owned(),
        Some(e) => format!("the controller refused a step: {e}"),
    };
    Ok(RunResult {
        load_threads,
        load_sweeps,
        priority: c.priority,
        cycles_scheduled: cycles,
        cycles_run: c.run,
        cycles_skipped: c.skipped,
        latency: Summary::of(c.latency.samples()),
        jitter: Summary::of(c.jitter.samples()),
        latency_histogram: LogHistogram::of(c.latency.samples()),
        jitter_histogram: LogHistogram::of(c.jitter.samples()),
        deadline_misses: c.deadline,
        budget_misses: c.budget,
        budget_us: o.budget_s * 1e6,
        stale_states: c.stale,
        stale_taus: p.stale_taus,
        exchange_retries: c.retries + p.retries,
        max_abs_error_rad: c.max_err,
        allocations: c.allocations,
        involuntary_switches: c.switches,
        host_steal_s: steal,
        outcome,
        plant: p.result,
    })
}

fn ns(s: f64) -> u64 {
    (s * 1e9).round() as u64
}

/// The control thread. See the module doc.
fn control_loop(mut c: ControlSide, o: &RtOptions, cycles: usize, start: &Start) -> ControlOut {
    let priority = sys::request_fifo(o.priority);
    sys::prefault_stack::<PREFAULT_STACK>();
    let n = c.n;
    let mut y = vec![0.0; 2 * n];
    let (mut x1c, mut xdc) = (vec![0.0; n], vec![0.0; n]);
    let (mut xd, mut xd_dot, mut xd_ddot) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut tau = vec![0.0; n];
    let mut out = ControlOut {
        priority,
        latency: Recorder::with_capacity(cycles),
        jitter: Recorder::with_capacity(cycles),
        run: 0,
        skipped: 0,
        deadline: 0,
        budget: 0,
        stale: 0,
        retries: 0,
        max_err: 0.0,
        allocations: 0,
        switches: 0,
        error: None,
    };
    let (period, phase, spin, budget) =
        (ns(o.period_s), ns(o.phase_s), ns(o.spin_s), ns(o.budget_s));
    let Some(t0) = start.wait() else {
        return out;
    };
    let switches = sys::involuntary_switches();
    let guard = Counting::arm();
    let mut k = 0usize;
    while k < cycles && !start.stop.load(Ordering::Acquire) {
        let target = t0 + k as u64 * period + phase;
        sys::wait_until_ns(target, spin);
        let wake = sys::now_ns();
        out.jitter.push(wake - target);
        let r = c.state_rx.read(&mut y);
        out.retries += u64::from(r.retries);
        if (r.stamp as usize) < k {
            out.stale += 1;
        }
        let t = r.stamp as f64 * o.period_s;
        c.reference.eval_into(t, &mut xd, &mut xd_dot, &mut xd_ddot);
        let (q, v) = y.split_at(n);
        for i in 0..n {
            x1c[i] = q[i] - c.centre[i];
            xdc[i] = xd[i] - c.centre[i];
        }
        let rf = Reference {
            xd: &xdc,
            xd_dot: &xd_dot,
            xd_ddot: &xd_ddot,
        };
        if let Err(e) = c.ctrl.compute(&x1c, v, &rf, &mut tau) {
            out.error = Some(e);
            break;
        }
        c.ctrl.adapt(o.period_s);
        c.tau_tx.publish(r.stamp, &tau);
        let done = sys::now_ns();
        let lat = done - wake;
        out.latency.push(lat);
        out.run += 1;
        if lat > budget {
            out.budget += 1;
        }
        if done > target + period {
            out.deadline += 1;
        }
        for e in &c.ctrl.diagnostics().e {
            out.max_err = out.max_err.max(e.abs());
        }
        // the next cycle whose wake is still ahead, if this one overran by
        // more than a period (a robot loop skips; it does not burst)
        k += 1;
        let late_by = done.saturating_sub(t0 + k as u64 * period + phase);
        if late_by > period {
            let skip = (late_by / period) as usize;
            let skip = skip.min(cycles - k);
            out.skipped += skip;
            out.deadline += skip;
            k += skip;
        }
    }
    out.allocations = guard.count();
    drop(guard);
    out.switches = sys::involuntary_switches() - switches;
    if out.error.is_some() {
        start.stop.store(true, Ordering::Release);
    }
    out
}

/// What the plant thread returns.
struct PlantOut {
    result: PlantResult,
    stale_taus: u64,
    retries: u64,
}

/// The plant thread. See the module doc.
fn plant_loop(mut p: PlantSide, o: &RtOptions, cycles: usize, start: &Start) -> PlantOut {
    let priority = sys::request_fifo(if o.priority > 1 {
        o.priority - 1
    } else {
        o.priority
    });
    sys::prefault_stack::<PREFAULT_STACK>();
    let n = p.n;
    let mut tau = vec![0.0; n];
    let mut y = vec![0.0; 2 * n];
    let mut wake_jitter = Recorder::with_capacity(cycles);
    let mut step = Recorder::with_capacity(cycles);
    let (mut stale_taus, mut retries, mut late_wakes) = (0u64, 0u64, 0u64);
    let mut diverged = None;
    let (period, spin) = (ns(o.period_s), ns(o.spin_s));
    let t0 = start.wait();
    let switches = sys::involuntary_switches();
    let guard = Counting::arm();
    let mut j = 0u64;
    let t0 = t0.unwrap_or(0);
    while t0 != 0 && (j as usize) < cycles && !start.stop.load(Ordering::Acquire) {
        let target = t0 + (j + 1) * period;
        sys::wait_until_ns(target, spin);
        let wake = sys::now_ns();
        wake_jitter.push(wake - target);
        if wake - target > period {
            late_wakes += 1;
        }
        // every period that is due: [t_j, t_{j+1}] for t_{j+1} ≤ now
        loop {
            let r = p.tau_rx.read(&mut tau);
            retries += u64::from(r.retries);
            if r.writes == 0 || r.stamp != j {
                stale_taus += 1;
            }
            let t = j as f64 * o.period_s;
            p.plant.sample(t);
            p.plant.advance(t, o.period_s, &tau);
            j += 1;
            y[..n].copy_from_slice(p.plant.x1());
            y[n..].copy_from_slice(p.plant.x2());
            if y.iter().any(|x| !x.is_finite()) {
                diverged = Some(j);
                break;
            }
            p.state_tx.publish(j, &y);
            if j as usize >= cycles || sys::now_ns() < t0 + (j + 1) * period {
                break;
            }
        }
        step.push(sys::now_ns() - wake);
        if diverged.is_some() {
            start.stop.store(true, Ordering::Release);
            break;
        }
    }
    let end = sys::now_ns();
    let allocations = guard.count();
    drop(guard);
    let switches = sys::involuntary_switches() - switches;
    let wall = (end.saturating_sub(t0)) as f64 * 1e-9;
    let sim_time = j as f64 * o.period_s;
    PlantOut {
        result: PlantResult {
            priority,
            periods: j,
            real_time_factor: if wall > 0.0 { sim_time / wall } else { 0.0 },
            wake_jitter: Summary::of(wake_jitter.samples()),
            step: Summary::of(step.samples()),
            late_wakes,
            allocations,
            involuntary_switches: switches,
            diverged: diverged.map(|j| {
                format!(
                    "non-finite state at t = {} s (period {j})",
                    j as f64 * o.period_s
                )
            }),
        },
        stale_taus,
        retries,
    }
}
