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
    /// `max_lambda_dt`, its gain report, and why it is absent: the
    /// indicator of [`crate::stability`] over `x1(0)`, the trace rows and
    /// the state where the run stopped (post-processing; allocates).
    ///
    /// `model` is the plant's (`None` when the analysis did not run);
    /// `stop` the plant's `q` (rad) and the time (s) of the sample where
    /// the run stopped, visited when the run did not complete.
    pub(super) fn stability(
        &self,
        o: &LoopOptions,
        model: Option<&mut dyn PlantModel>,
        (stop_q, stop_t): (&[f64], f64),
    ) -> (Option<f64>, Option<VelocityGainReport>, Option<String>) {
        let gain = match &self.velocity_gain {
            Ok(g) => g.clone(),
            Err(why) => return (None, None, Some(why.clone())),
        };
        let model = model.filter(|_| self.analysis.is_on());
        let Some(model) = model else {
            let why = if o.model_analysis {
                "max_lambda_dt, velocity_gain: absent, the plant has no model (Plant::model)"
            } else {
                "max_lambda_dt, velocity_gain: absent, the model-dependent analysis is switched \
                 off (LoopOptions::model_analysis = false)"
            };
            return (None, None, Some(why.to_owned()));
        };
        let period = o.controller_period;
        let mut scan = Scan::new(gain);
        scan.visit(model.mass_matrix(&self.x1_0), &self.x1_0, 0.0);
        for r in 0..self.trace.len() {
            let q = self.trace.row(crate::trace::Signal::X1, r);
            let t = self.trace.t[r];
            scan.visit(model.mass_matrix(q), q, t);
        }
        // where the run stopped: the plant's state at the refused sample
        if !self.outcome.is_completed() && stop_q.iter().all(|x| x.is_finite()) {
            scan.visit(model.mass_matrix(stop_q), stop_q, stop_t);
        }
        match scan.report(period) {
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
        }
    }
}
