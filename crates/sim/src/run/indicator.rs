//! The stability indicator of a loop ([`crate::stability`]): the law's
//! velocity gain `K` it is computed with, and `max_lambda_dt` over the
//! recorded states, in post-processing ([`Simulation::finish`] and the
//! batched engine's finish, through the run's recorder).

use control::Controller;

use super::Simulation;
use super::options::LoopOptions;
use super::record::Recorder;
use crate::error::SimError;
use crate::plant::{Plant, PlantModel};
use crate::spectrum::{SpectrumRange, visiting_order};
use crate::stability::{Scan, VelocityGain, VelocityGainReport};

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

impl Recorder {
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
    #[allow(clippy::type_complexity)]
    pub(super) fn model_pass(
        &self,
        o: &LoopOptions,
        model: Option<&mut dyn PlantModel>,
        (stop_q, stop_t): (&[f64], f64),
    ) -> (
        Option<(f64, f64)>,
        (Option<f64>, Option<VelocityGainReport>, Option<String>),
    ) {
        let model = model.filter(|_| self.analysis.is_on());
        let Some(model) = model else {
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
            return (None, (None, None, Some(why)));
        };
        let mut scan = self
            .velocity_gain
            .as_ref()
            .ok()
            .map(|g| Scan::new(g.clone()));
        let mut range = SpectrumRange::new();
        let states: Vec<(&[f64], f64)> = std::iter::once((self.x1_0.as_slice(), 0.0))
            .chain(
                (0..self.trace.len())
                    .map(|r| (self.trace.row(crate::trace::Signal::X1, r), self.trace.t[r])),
            )
            .collect();
        let mut pass = crate::stability::Pass::new(self.x1_0.len());
        for i in visiting_order(states.len()) {
            let (q, t) = states[i];
            pass.visit(&mut range, scan.as_mut(), model.mass_matrix(q), q, t, i);
        }
        let last = states.len();
        let range = Some(range.range());
        let Some(mut scan) = scan else {
            let why = self.velocity_gain.as_ref().err().cloned();
            return (range, (None, None, why));
        };
        // where the run stopped: the plant's state at the refused sample
        if !self.outcome.is_completed() && stop_q.iter().all(|x| x.is_finite()) {
            scan.visit(model.mass_matrix(stop_q), stop_q, stop_t, last);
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
}
