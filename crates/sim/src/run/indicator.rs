//! The stability indicator of a loop ([`crate::stability`]): the law's
//! velocity gain `K` it is computed with, and `max_lambda_dt` over the
//! recorded states, in post-processing ([`Simulation::finish`] and the
//! batched engine's finish, through the run's recorder).

use control::Controller;

use super::Simulation;
use super::options::LoopOptions;
use super::record::{PassResult, Recorder};
use crate::error::SimError;
use crate::plant::{Plant, PlantModel};
use crate::spectrum::{
    SpectrumRange, certify_lanes, factors_shifted_lanes, trace_abs_lanes, visiting_order,
};
use crate::stability::{Pass, Scan, VelocityGain};
use control::batch::{LANES, Lanes, Mask, gather};
use nalgebra::DMatrix;

impl<C: Controller + ?Sized, P: Plant> Simulation<C, P> {
    /// The loop with the velocity-feedback gain `K` of its law, for
    /// `Metrics::max_lambda_dt` and the [`Outcome::Diverged`] verdict
    /// ([`crate::stability`]); [`Simulation::new`] sets it from the
    /// scenario's law ([`crate::stability::velocity_gain`]). Without it
    /// `max_lambda_dt` is absent and a stopped run keeps its own outcome.
    /// For a loop not yet stepped.
    ///
    /// # Errors
    /// [`SimError::Dimension`] if `gain` is not for the plant's `n` joints;
    /// [`SimError::Option`] naming `plant` once the loop has been stepped.
    pub fn with_velocity_gain(mut self, gain: VelocityGain) -> Result<Self, SimError> {
        self.check_fresh()?;
        let len = gain.direct.len();
        let scaled = gain
            .scaled
            .as_ref()
            .map_or(len, |(m, v)| if m.nv() == len { v.len() } else { m.nv() });
        for got in [len, scaled] {
            if got != self.n {
                return Err(SimError::Dimension {
                    what: "velocity gain",
                    expected: self.n,
                    got,
                    n: self.n,
                });
            }
        }
        self.rec.velocity_gain = Ok(gain);
        Ok(self)
    }
}

/// A run's model pass in progress: the two trackers fed one state at a
/// time, in [`visiting_order`] over [`Recorder::pass_states`], by whoever
/// computes the states' mass matrices (the run's own model in
/// [`Recorder::model_pass`], four runs' lane-parallel model in the batched
/// engine's finish). [`Recorder::pass_end`] concludes it.
pub(crate) struct PassState {
    scan: Option<Scan>,
    range: SpectrumRange,
    pass: Pass,
}

impl PassState {
    /// Empty trackers for `n` joints: the range, and the indicator's scan
    /// when the law has a velocity gain (`scan`).
    pub(crate) fn new(scan: Option<Scan>, n: usize) -> Self {
        Self {
            scan,
            range: SpectrumRange::new(),
            pass: Pass::new(n),
        }
    }

    /// The trackers' results: `(λ_min, λ_max)` and the scan's best
    /// `(λ_max(M⁻¹K), t)`.
    #[cfg(test)]
    pub(crate) fn results(&self) -> ((f64, f64), Option<(f64, f64)>) {
        (self.range.range(), self.scan.as_ref().and_then(|s| s.best))
    }

    /// The state `q` (rad) at `t` (s), position `order` in the run's
    /// states, with mass matrix `m` (n × n, symmetric; only the lower
    /// triangle and the diagonal are read by the certificates, the whole of
    /// it by the solvers).
    pub(crate) fn visit(&mut self, m: &DMatrix<f64>, q: &[f64], t: f64, order: usize) {
        self.pass
            .visit(&mut self.range, self.scan.as_mut(), m, q, t, order);
    }

    /// The joint certificate's inputs for the state `q` (rad) whose `M` has
    /// `tr = Σ |M_ii|` ([`Pass::inputs`]). A state that passes the
    /// certificate ([`crate::spectrum::certify_lanes`]) is
    /// [`skipped`](Self::skipped), as [`visit`](Self::visit) would skip it.
    pub(crate) fn certificate(&self, q: &[f64], tr: f64, shifts: &mut [f64]) -> Option<(f64, f64)> {
        Pass::inputs(&self.range, self.scan.as_ref(), q, tr, shifts)
    }

    /// A state certified by the caller through
    /// [`certificate`](Self::certificate): for both trackers.
    pub(crate) fn skipped(&mut self) {
        self.range.skipped();
    }

    /// A state whose range side the caller certified, visited by the scan
    /// alone (`m`, `q`, `t`, `order` as in [`visit`](Self::visit)).
    pub(crate) fn visit_scan(&mut self, m: &DMatrix<f64>, q: &[f64], t: f64, order: usize) {
        self.range.skipped();
        if let Some(sc) = &mut self.scan {
            sc.visit(m, q, t, order);
        }
    }

    /// A state whose indicator side the caller certified, visited by the
    /// range alone.
    pub(crate) fn visit_range(&mut self, m: &DMatrix<f64>) {
        self.range.visit(m);
    }
}

/// The work buffers of [`visit_lanes`] for `n` joints.
pub(crate) struct LaneWork {
    n: usize,
    shifts: Vec<Lanes>,
    gain: Vec<Lanes>,
    lane_shift: Vec<f64>,
    cert: Vec<Lanes>,
    m: DMatrix<f64>,
    /// States the lane certificate skipped (the rest visited alone).
    pub(crate) certified: usize,
}

impl LaneWork {
    /// For `n` joints (allocates once).
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            shifts: vec![[0.0; LANES]; n],
            gain: vec![[0.0; LANES]; n],
            lane_shift: vec![0.0; n],
            cert: vec![[0.0; LANES]; n * n],
            m: DMatrix::zeros(n, n),
            certified: 0,
        }
    }
}

/// One state of up to four model passes at once: lane `l`'s pass, when
/// `at[l]` holds it, visits its state `q` (rad) at `t` (s), position
/// `order` in its run, whose `M(q)` is lane `l` of `ms` (n × n
/// column-major per lane, symmetric; `ms` has n² lanes). The joint
/// certificate runs over the lanes ([`certify_lanes`]); where it fails but
/// the upper side holds, each tracker's own lower side is tried over the
/// lanes; a tracker still uncertified visits the state alone (and solves
/// it, or certifies it by its own test). Every certificate is sound on its
/// own, so each pass ends as [`PassState::visit`] alone would leave it,
/// bit for bit.
pub(crate) fn visit_lanes(
    at: &mut [Option<(&mut PassState, &[f64], f64)>; LANES],
    order: usize,
    ms: &[Lanes],
    w: &mut LaneWork,
) {
    let n = w.n;
    debug_assert_eq!(ms.len(), n * n, "visit_lanes: n² lanes of M");
    let tr = trace_abs_lanes(ms, n);
    let mut on = [false; LANES];
    let (mut lower, mut upper) = ([0.0; LANES], [0.0; LANES]);
    for (l, a) in at.iter().enumerate() {
        if let Some((st, q, _)) = a
            && let Some((lo, hi)) = st.certificate(q, tr[l], &mut w.lane_shift)
        {
            on[l] = true;
            (lower[l], upper[l]) = (lo, hi);
            for (dst, d) in w.gain.iter_mut().zip(&w.lane_shift) {
                dst[l] = *d;
            }
        }
    }
    for (j, g) in w.gain.iter().enumerate() {
        w.shifts[j] = std::array::from_fn(|l| g[l].max(lower[l]));
    }
    let (up, certified) = if on.contains(&true) {
        certify_lanes(ms, n, &w.shifts, upper, on, &mut w.cert)
    } else {
        (on, on)
    };
    // where the joint shift fails on a lane whose upper side holds, each
    // tracker's own lower side: the range's `M − (lo + s·tr) I` and the
    // indicator's `M − diag(k_i/b)` (the two parts of the joint shift)
    let retry: Mask = std::array::from_fn(|l| up[l] && !certified[l]);
    let (range_ok, scan_ok) = if retry.contains(&true) {
        let r = factors_shifted_lanes(ms, n, |_| lower, &mut w.cert);
        let s = factors_shifted_lanes(ms, n, |i| w.gain[i], &mut w.cert);
        (
            std::array::from_fn(|l| retry[l] && r[l]),
            std::array::from_fn(|l| retry[l] && s[l]),
        )
    } else {
        ([false; LANES], [false; LANES])
    };
    for (l, a) in at.iter_mut().enumerate() {
        if let Some((st, q, t)) = a {
            if certified[l] || (range_ok[l] && scan_ok[l]) {
                st.skipped();
                w.certified += 1;
                continue;
            }
            gather(ms, l, w.m.as_mut_slice());
            match (range_ok[l], scan_ok[l]) {
                (true, _) => st.visit_scan(&w.m, q, *t, order),
                (_, true) => st.visit_range(&w.m),
                _ => st.visit(&w.m, q, *t, order),
            }
        }
    }
}

impl Recorder {
    /// The states of the model pass, in the run's order: `x1(0)` at 0 s,
    /// then every trace row's `q` (rad) at its time (s).
    pub(crate) fn pass_states(&self) -> Vec<(&[f64], f64)> {
        std::iter::once((self.x1_0.as_slice(), 0.0))
            .chain(
                (0..self.trace.len())
                    .map(|r| (self.trace.row(crate::trace::Signal::X1, r), self.trace.t[r])),
            )
            .collect()
    }

    /// The empty trackers of the model pass, or `None` when the
    /// model-dependent analysis did not run.
    pub(crate) fn pass_begin(&self) -> Option<PassState> {
        self.analysis.is_on().then(|| {
            let scan = self
                .velocity_gain
                .as_ref()
                .ok()
                .map(|g| Scan::new(g.clone()));
            PassState::new(scan, self.x1_0.len())
        })
    }

    /// The pass's result without a model or without the analysis: no range,
    /// and why `max_lambda_dt` is absent.
    pub(crate) fn pass_absent(&self, o: &LoopOptions) -> PassResult {
        let why = match &self.velocity_gain {
            Err(why) => why.clone(),
            Ok(_) if o.model_analysis => {
                "max_lambda_dt, velocity_gain: absent, the plant has no model (Plant::model)"
                    .to_owned()
            }
            Ok(_) => "max_lambda_dt, velocity_gain: absent, the model-dependent analysis is \
                      switched off (LoopOptions::model_analysis = false)"
                .to_owned(),
        };
        (None, (None, None, Some(why)))
    }

    /// Concludes a pass that visited all [`pass_states`](Self::pass_states)
    /// (`states` of them): the state where the run stopped (`stop`: the
    /// plant's `q`, rad, and the time, s, of the refused sample, visited
    /// with `model` when the run did not complete), and the reports.
    pub(crate) fn pass_end(
        &self,
        o: &LoopOptions,
        st: PassState,
        states: usize,
        model: &mut dyn PlantModel,
        (stop_q, stop_t): (&[f64], f64),
    ) -> PassResult {
        let range = Some(st.range.range());
        let Some(mut scan) = st.scan else {
            let why = self.velocity_gain.as_ref().err().cloned();
            return (range, (None, None, why));
        };
        // where the run stopped: the plant's state at the refused sample
        if !self.outcome.is_completed() && stop_q.iter().all(|x| x.is_finite()) {
            scan.visit(model.mass_matrix(stop_q), stop_q, stop_t, states);
        }
        let period = o.controller_period;
        let indicator = match scan.report(period) {
            Some(rep) => (Some(rep.lambda_max * period), Some(rep), None),
            None => (
                None,
                None,
                Some(format!(
                    "max_lambda_dt, velocity_gain: absent, M(q) was not positive definite at the {} \
                     state(s) evaluated",
                    scan.failed
                )),
            ),
        };
        (range, indicator)
    }

    /// The model's pass over the recorded states (post-processing;
    /// allocates): `(λ_min, λ_max)` of `M(q)` over `x1(0)` and the trace
    /// rows for the bounds report (`None` without a model or the analysis),
    /// and `max_lambda_dt`, its gain report and why it is absent: the
    /// indicator of [`crate::stability`] over the same states and the state
    /// where the run stopped. Each state's `M(q)` is computed once.
    ///
    /// `model` is the plant's (`None` when the analysis did not run);
    /// `stop` the plant's `q` (rad) and the time (s) of the sample where
    /// the run stopped, visited when the run did not complete.
    pub(super) fn model_pass(
        &self,
        o: &LoopOptions,
        model: Option<&mut dyn PlantModel>,
        stop: (&[f64], f64),
    ) -> PassResult {
        let (Some(model), Some(mut st)) = (model, self.pass_begin()) else {
            return self.pass_absent(o);
        };
        let states = self.pass_states();
        for i in visiting_order(states.len()) {
            let (q, t) = states[i];
            st.visit(model.mass_matrix(q), q, t, i);
        }
        self.pass_end(o, st, states.len(), model, stop)
    }
}
