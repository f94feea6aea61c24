//! A group's model passes in [`BatchSimulation::finish`](super::BatchSimulation::finish):
//! the four runs' states visited together over the lanes ([`super`]'s module doc).

use control::batch::LANES;

use super::Group;
use crate::plant::Dynamics;
use crate::run::indicator::{LaneWork, PassState, visit_lanes};
use crate::run::record::PassResult;
use crate::spectrum::visiting_order;

/// A run's model pass in a group's finish: its trackers and its states
/// (`q`, rad, and `t`, s; [`Recorder::pass_states`]).
type LanePass<'a> = (PassState, Vec<(&'a [f64], f64)>);

impl Group {
    /// The model passes of the post-processing ([`Recorder::pass_begin`])
    /// with the four lanes' mass matrices computed together
    /// ([`LanePlant::mass_matrices`]): lane `l` visits its own states in
    /// [`visiting_order`] of its own count (the order over the longest
    /// run's states, the indices past a shorter run's end left out), each
    /// state's `M(q)` from the lane-parallel model. `None` for a run whose
    /// analysis does not run with a model, and for every run when the plant
    /// has no lane-parallel mass matrix: those runs' own models evaluate
    /// their states in [`Recorder::finish`].
    pub(super) fn model_passes(&mut self) -> Vec<Option<PassResult>> {
        let none = |k: usize| (0..k).map(|_| None).collect::<Vec<_>>();
        let n = self.plant.dof();
        let has: Vec<bool> = self
            .runs
            .iter_mut()
            .map(|r| Dynamics::model(&mut r.model).is_some())
            .collect();
        let mut work: Vec<Option<LanePass<'_>>> = self
            .runs
            .iter()
            .zip(&has)
            .map(|(r, &h)| {
                h.then(|| r.rec.pass_begin().map(|st| (st, r.rec.pass_states())))
                    .flatten()
            })
            .collect();
        let longest = work.iter().flatten().map(|(_, s)| s.len()).max();
        let Some(longest) = longest else {
            return none(self.runs.len());
        };
        // a lane past its states is evaluated at its x1(0), a lane without
        // a pass (or padding) at q = 0: valid states, results unused
        let mut q = vec![[0.0; LANES]; n];
        let mut lane_work = LaneWork::new(n);
        for i in visiting_order(longest) {
            for (l, w) in work.iter().enumerate() {
                if let Some((_, s)) = w
                    && let Some((x, _)) = s.get(i).or(s.first())
                {
                    for (dst, &x) in q.iter_mut().zip(x.iter()) {
                        dst[l] = x;
                    }
                }
            }
            let Some(ms) = self.plant.mass_matrices(&q).filter(|ms| ms.len() == n * n) else {
                return none(self.runs.len());
            };
            let mut at: [Option<(&mut PassState, &[f64], f64)>; LANES] =
                std::array::from_fn(|_| None);
            for (a, w) in at.iter_mut().zip(work.iter_mut()) {
                if let Some((st, s)) = w
                    && let Some(&(x, t)) = s.get(i)
                {
                    *a = Some((st, x, t));
                }
            }
            visit_lanes(&mut at, i, ms, &mut lane_work);
        }
        let done: Vec<Option<(PassState, usize)>> = work
            .into_iter()
            .map(|w| w.map(|(st, s)| (st, s.len())))
            .collect();
        let period = self.period;
        self.runs
            .iter_mut()
            .zip(done)
            .map(|(run, d)| {
                let (st, states) = d?;
                let model = Dynamics::model(&mut run.model)?;
                let stop = (run.stop_q.as_slice(), run.stop_k as f64 * period);
                Some(run.rec.pass_end(&run.opts, st, states, model, stop))
            })
            .collect()
    }
}
