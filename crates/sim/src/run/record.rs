//! The recording half of a run, shared by the single-run loop
//! ([`Simulation`](super::Simulation)) and the batched one
//! ([`crate::batch::BatchSimulation`]): the accumulators, the trace, the
//! model-dependent observer, the step timings and the outcome of one run,
//! with the per-sample bookkeeping ([`Recorder::refused`],
//! [`Recorder::accepted`]) and the post-processing into a [`RunOutput`]
//! ([`Recorder::finish`]). Whatever loop steps the plant and the controller,
//! a run's metrics, outcome and trace come from these functions, so both
//! engines record a run the same way bit for bit. (The batched loop keeps
//! the per-sample accumulators of its lanes in a
//! [`LaneAccumulator`](crate::metrics::LaneAccumulator), the same
//! arithmetic lane by lane, stored into each run's recorder before its
//! refusal and `finish`, and calls [`Recorder::accepted_rest`] or
//! [`Recorder::accepted_time`] for the rest.)

use control::{Diagnostics, StepError};

use super::options::{LoopOptions, RunOutput, STEP_TIMING_STRIDE};
use crate::actuator::Actuator;
use crate::analysis::{Analysis, SampleView};
use crate::barrier::MovingBarrier;
use crate::build::NetworkSize;
use crate::metrics::{
    Accumulator, BoundsReport, DeviceAccumulator, Metrics, Outcome, absent_notes, margin_or_absent,
    present, rms,
};
use crate::plant::PlantModel;
use crate::sensing::Sensing;
use crate::stability::{VelocityGain, VelocityGainReport};
use crate::trace::{Row, Trace};

/// One run's recorders (allocated once at setup; the per-sample methods
/// allocate nothing).
#[derive(Debug)]
pub(crate) struct Recorder {
    /// `x1(0)` (rad), for the bounds report and the stability indicator.
    pub(crate) x1_0: Vec<f64>,
    pub(crate) trace: Trace,
    pub(crate) acc: Accumulator,
    pub(crate) analysis: Analysis,
    /// Controller time (ns) of every [`STEP_TIMING_STRIDE`]-th sample.
    pub(crate) step_ns: Vec<u64>,
    pub(crate) outcome: Outcome,
    /// `V1(0)`, from the diagnostics of sample 0.
    pub(crate) v1_0: f64,
    /// The time (s) of the last accepted sample.
    pub(crate) last_t: f64,
    /// Wall-clock time (s) spent stepping.
    pub(crate) wall: f64,
    pub(crate) size: NetworkSize,
    /// Trace rows preallocated (for the optional signals).
    pub(crate) rows: usize,
    pub(crate) dev: DeviceAccumulator,
    /// The law's velocity gain for `max_lambda_dt`, or why there is none.
    pub(crate) velocity_gain: Result<VelocityGain, String>,
    /// `G(q)` (N·m) of the current sample, for the effort metric.
    gravity: Vec<f64>,
}

/// What one accepted sample records, beyond the controller's diagnostics.
pub(crate) struct Accepted<'a> {
    /// Controller sample index `k`.
    pub(crate) k: usize,
    /// `t_k` (s).
    pub(crate) t: f64,
    /// The true `q` (rad) and `q̇` (rad/s).
    pub(crate) q: &'a [f64],
    pub(crate) v: &'a [f64],
    /// `x1 − c` (rad), what the controller saw.
    pub(crate) x1c: &'a [f64],
    /// `x_d` (rad), not centred.
    pub(crate) xd: &'a [f64],
    /// The commanded torque (N·m).
    pub(crate) tau: &'a [f64],
    /// The controller's diagnostics after `compute`.
    pub(crate) d: &'a Diagnostics,
    /// The actuator, when the loop has one (delivered torque, flags).
    pub(crate) actuator: Option<&'a Actuator>,
    /// The sensing chain's `(q̂, v̂)`, when the loop has one.
    pub(crate) measured: Option<(&'a [f64], &'a [f64])>,
    /// The last sample of the run.
    pub(crate) last: bool,
}

/// What a run's model pass gives ([`Recorder::model_pass`]): `(λ_min,
/// λ_max)` of `M(q)` (kg·m²) for the bounds report, and `max_lambda_dt`,
/// its gain report and why it is absent.
pub(crate) type PassResult = (
    Option<(f64, f64)>,
    (Option<f64>, Option<VelocityGainReport>, Option<String>),
);

/// Where and how a run ended, for [`Recorder::finish`].
pub(crate) struct End<'a> {
    /// The controller's name (`metrics.controller`).
    pub(crate) controller: &'a str,
    /// `Ŵ(T)`, column-major.
    pub(crate) final_weights: Vec<f64>,
    /// The plant's model (used only when the analysis ran).
    pub(crate) model: Option<&'a mut dyn PlantModel>,
    /// The plant's `q` (rad) and the time (s) of the sample where it stopped.
    pub(crate) stop: (&'a [f64], f64),
    pub(crate) actuator: Option<&'a Actuator>,
    pub(crate) sensing: Option<&'a Sensing>,
    pub(crate) moving: Option<&'a MovingBarrier>,
    /// The model pass, when the caller ran it ([`Recorder::pass_begin`]);
    /// `None`: [`Recorder::finish`] runs it with `model`.
    pub(crate) pass: Option<PassResult>,
}

impl Recorder {
    /// The recorders of a run of `n` joints under `o`, from `x1(0) = x1_0`,
    /// with the model-dependent analysis on when `o.model_analysis` and
    /// `has_model`, for a controller of `adaptive_len` weights.
    pub(crate) fn new(
        n: usize,
        o: &LoopOptions,
        has_model: bool,
        x1_0: &[f64],
        adaptive_len: usize,
    ) -> Self {
        let periods = o.periods;
        let rows = periods / o.trace_decimation + 2;
        let analysis = Analysis::new(
            o.model_analysis,
            o.model_analysis && has_model,
            n,
            o.approximation_stride,
            periods,
        );
        Self {
            x1_0: x1_0.to_vec(),
            trace: Trace::with_capacity(n, rows),
            acc: Accumulator::new(n, o.metrics_window),
            analysis,
            step_ns: crate::trace::prefaulted(periods / STEP_TIMING_STRIDE + 2),
            outcome: Outcome::Completed,
            v1_0: f64::NAN,
            last_t: 0.0,
            wall: 0.0,
            size: NetworkSize {
                nodes: adaptive_len.checked_div(n).unwrap_or(0),
                weights: adaptive_len,
            },
            rows,
            dev: DeviceAccumulator::new(n, o.metrics_window, Vec::new()),
            velocity_gain: Err(crate::stability::NO_GAIN.to_owned()),
            gravity: vec![0.0; n],
        }
    }

    /// The gravity buffer (length n) for the effort metric's `G(q)`.
    pub(crate) fn gravity_buf(&mut self) -> &mut [f64] {
        &mut self.gravity
    }

    /// The controller refused the sample at `t` (s) with `e`: the run's
    /// outcome, and the refusal counted as a violation (if the barrier
    /// metrics of this sample did not count one already: `violations`
    /// before them was `violations_before`).
    pub(crate) fn refused(&mut self, t: f64, e: StepError, violations_before: u64) {
        self.outcome = match e {
            StepError::BarrierReached { joint, x1, ka } => {
                Outcome::BarrierReached { t, joint, x1, ka }
            }
            StepError::NonFinite { what, joint } => Outcome::NonFinite {
                t,
                what: what.to_owned(),
                joint,
            },
            StepError::ReferenceOutsideBarrier { joint, xd, ka } => {
                Outcome::ReferenceOutsideBarrier { t, joint, xd, ka }
            }
        };
        if let StepError::BarrierReached { joint, .. } = e {
            // A refused sample counts as a violation (already counted if
            // |x1| ≥ k_a; the log-BLF refuses on |e| ≥ k_b first).
            self.acc.count_refusal(joint, violations_before);
        }
    }

    /// The plant's state was not finite after advancing from `t` (s).
    pub(crate) fn diverged(&mut self, t: f64) {
        self.outcome = Outcome::PlantDiverged { t };
    }

    /// The controller time `ns` of a timed sample.
    pub(crate) fn timed(&mut self, ns: u64) {
        self.step_ns.push(ns);
    }

    /// Records an accepted sample: the accumulators, the effort with `G(q)`
    /// from the gravity buffer when `has_gravity`, the analysis with
    /// `model`, and the trace row every `trace_decimation`-th sample and at
    /// the last. Allocation-free.
    pub(crate) fn accepted(
        &mut self,
        o: &LoopOptions,
        s: &Accepted<'_>,
        has_gravity: bool,
        model: Option<&mut dyn PlantModel>,
    ) {
        let (t, d) = (s.t, s.d);
        self.acc.sample(t, &d.e, &d.z, s.tau);
        let g = has_gravity.then_some(self.gravity.as_slice());
        self.acc.effort_with(s.tau, g, o.controller_period);
        self.dev.state(t, s.v, s.q, s.xd);
        self.accepted_rest(o, s, model);
    }

    /// Whether [`accepted_rest`](Self::accepted_rest) at sample `k` (the
    /// run's `last`) reads more of the sample than its time: at `k = 0`
    /// (`V1(0)`, the analysis's `V2(0)`), at an approximation sample and at
    /// a trace row. A loop that keeps the accumulators itself (the batched
    /// one, [`crate::metrics::LaneAccumulator`]) and has no actuator or
    /// sensing chain calls [`accepted_time`](Self::accepted_time) on the
    /// other samples instead, without gathering the sample's signals.
    pub(crate) fn reads_signals(&self, o: &LoopOptions, k: usize, last: bool) -> bool {
        k == 0 || self.analysis.samples_at(k) || o.trace_row(k, last)
    }

    /// [`accepted_rest`](Self::accepted_rest) of a sample `k` at `t` (s)
    /// where [`reads_signals`](Self::reads_signals) is false, the plant's
    /// model present or not (`has_model`): what it does there.
    pub(crate) fn accepted_time(&mut self, t: f64, has_model: bool) {
        self.last_t = t;
        if self.analysis.is_on() && !has_model {
            self.analysis.lost_model();
        }
    }

    /// Records an accepted sample apart from the accumulators (`acc`, and
    /// `dev`'s state half): the actuator's bookkeeping, the time, `V1(0)`,
    /// the analysis with `model`, and the trace row every
    /// `trace_decimation`-th sample and at the last. Allocation-free.
    pub(crate) fn accepted_rest(
        &mut self,
        o: &LoopOptions,
        s: &Accepted<'_>,
        model: Option<&mut dyn PlantModel>,
    ) {
        let (k, t, d) = (s.k, s.t, s.d);
        if let Some(a) = s.actuator {
            self.dev
                .actuator(s.tau, a.delivered(), a.saturated(), a.rate_limited());
        }
        self.last_t = t;
        if k == 0 {
            self.v1_0 = d.v1;
        }
        if self.analysis.is_on() {
            match model {
                Some(model) => self.analysis.sample(
                    model,
                    &SampleView {
                        k,
                        t,
                        x1c: s.x1c,
                        x1: s.q,
                        x2: s.v,
                        d,
                        layout: o.layout,
                    },
                ),
                None => self.analysis.lost_model(),
            }
        }
        if o.trace_row(k, s.last) {
            self.trace.push(Row {
                t,
                signals: [
                    s.q,
                    s.xd,
                    s.v,
                    &d.alpha,
                    &d.alpha_dot,
                    &d.e,
                    &d.z,
                    s.tau,
                    &d.weight_norms,
                ],
                v1: d.v1,
            });
            if let Some(a) = s.actuator {
                self.trace.push_extra("tau_delivered", a.delivered());
            }
            if let Some((qm, vm)) = s.measured {
                self.trace.push_extra("x1_measured", qm);
                self.trace.push_extra("x2_measured", vm);
            }
        }
    }

    /// Post-processes into a [`RunOutput`] (allocates; once, at the end).
    pub(crate) fn finish(mut self, o: &LoopOptions, mut end: End<'_>) -> RunOutput {
        if !self.analysis.is_on() {
            end.model = None;
        }
        // one pass over the recorded states: λ(M) for the bounds report and
        // the stability indicator share each state's M(q)
        let (range, (max_lambda_dt, velocity_gain, note)) = match end.pass.take() {
            Some(done) => done,
            None => self.model_pass(o, end.model, end.stop),
        };
        let bounds = self.bounds(o, range);
        let acc = &self.acc;
        let mut absent = absent_notes(
            acc.samples,
            acc.samples_window,
            o.metrics_window,
            self.last_t,
            o.duration,
        );
        absent.extend(self.analysis.notes());
        let (min_barrier_margin, margin_note) = margin_or_absent(&acc.min_margin, &o.joint_names);
        absent.extend(margin_note);
        let mut ns = self.step_ns.clone();
        ns.sort_unstable();
        let pct = |p: f64| {
            if ns.is_empty() {
                f64::NAN
            } else {
                ns[((ns.len() - 1) as f64 * p).round() as usize] as f64
            }
        };
        let simulated = self.last_t;
        absent.extend(note);
        let acc = &self.acc;
        let outcome = self.outcome.clone().classify(max_lambda_dt, &o.joint_names);
        let metrics = Metrics {
            scenario: o.name.clone(),
            controller: end.controller.to_owned(),
            network: o.network.clone(),
            nodes: self.size.nodes,
            weights: self.size.weights,
            joints: o.joint_names.clone(),
            ka: o.ka.clone(),
            barrier_centre: o.centre.clone(),
            outcome: outcome.clone(),
            samples: acc.samples,
            absent,
            t_end: simulated,
            rms_e: rms(&acc.sum_e2, acc.samples),
            max_abs_e: present(&acc.max_e, acc.samples),
            rms_z: rms(&acc.sum_z2, acc.samples),
            max_abs_z: present(&acc.max_z, acc.samples),
            window: o.metrics_window,
            samples_window: acc.samples_window,
            rms_e_window: rms(&acc.sum_e2_w, acc.samples_window),
            max_abs_e_window: present(&acc.max_e_w, acc.samples_window),
            rms_z_window: rms(&acc.sum_z2_w, acc.samples_window),
            max_abs_z_window: present(&acc.max_z_w, acc.samples_window),
            min_barrier_margin,
            violations_per_joint: acc.violations_joint.clone(),
            violations: acc.violations,
            max_abs_tau: present(&acc.max_tau, acc.samples),
            effort: acc.effort_metrics(),
            barrier_proximity: acc.proximity_metrics(o.controller_period),
            transient: acc.transient_metrics(),
            bounds,
            max_lambda_dt,
            velocity_gain,
            step_time_ns_median: pct(0.5),
            step_time_ns_p90: pct(0.9),
            wall_time_s: self.wall,
            real_time_factor: if self.wall > 0.0 {
                simulated / self.wall
            } else {
                f64::NAN
            },
            actuator: end
                .actuator
                .map(|a| self.dev.actuator_metrics(a, o.controller_period)),
            velocity_limits: self.dev.velocity_metrics(),
            sensing: end.sensing.map(|s| self.dev.sensing_metrics(s)),
            moving_barrier: end.moving.map(|m| m.metrics()),
        };
        RunOutput {
            outcome,
            final_weights: end.final_weights,
            trace: self.trace,
            metrics,
            approximation: self.analysis.take_samples(),
            network: self.size,
        }
    }

    fn bounds(&self, o: &LoopOptions, range: Option<(f64, f64)>) -> BoundsReport {
        self.analysis
            .bounds(range, &o.ka, &o.kc1, o.bound_gains.as_ref(), self.v1_0)
    }
}
