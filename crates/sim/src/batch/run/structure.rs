//! The structure a batch's runs share ([`Structure`]) and the features
//! that send a run to the single-run engine ([`fallback_reason`]).

use control::Controller;

use crate::config::WeightScheme;
use crate::error::SimError;
use crate::run::{LoopOptions, Simulation};
use crate::scenario::Scenario;

/// What the runs of one batch share (see [`super`]'s module doc). Times in s.
#[derive(Debug, Clone, PartialEq)]
pub struct Structure {
    /// Joint names, model order (their number is `n`).
    pub joints: Vec<String>,
    /// The controller's name ([`Controller::name`]).
    pub law: &'static str,
    /// The network label (`"dcrbf"`, `"rbf"`, `"none"`, …).
    pub network: String,
    /// Adaptive weights per run ([`Controller::adaptive_len`]).
    pub weights: usize,
    /// The plant's RK4 step `dt` (s).
    pub dt: f64,
    /// The controller period `T_c` (s).
    pub controller_period: f64,
}

impl Structure {
    /// The structure of scenario `s`, or `None` when it runs on the
    /// single-run engine ([`fallback_reason`]). Builds its controller.
    ///
    /// # Errors
    /// [`SimError`] if the controller cannot be built.
    pub fn of(s: &Scenario) -> Result<Option<Self>, SimError> {
        if fallback_reason(s).is_some() {
            return Ok(None);
        }
        let (ctrl, opts) = Simulation::scenario_parts(s)?;
        Ok(Some(Self::from_parts(ctrl.as_ref(), &opts)))
    }

    pub(super) fn from_parts(ctrl: &(dyn Controller + Send), o: &LoopOptions) -> Self {
        Self {
            joints: o.joint_names.clone(),
            law: ctrl.name(),
            network: o.network.clone(),
            weights: ctrl.adaptive_len(),
            dt: o.dt,
            controller_period: o.controller_period,
        }
    }

    /// The first field in which `other` differs: `(what, self's, other's)`.
    pub(super) fn difference(&self, other: &Self) -> Option<(&'static str, String, String)> {
        let d = |what, a: &dyn std::fmt::Debug, b: &dyn std::fmt::Debug| {
            Some((what, format!("{a:?}"), format!("{b:?}")))
        };
        if self.joints != other.joints {
            d("joints", &self.joints, &other.joints)
        } else if self.law != other.law {
            d("law", &self.law, &other.law)
        } else if self.network != other.network {
            d("network", &self.network, &other.network)
        } else if self.weights != other.weights {
            d("adaptive weights", &self.weights, &other.weights)
        } else if self.dt != other.dt {
            d("dt", &self.dt, &other.dt)
        } else if self.controller_period != other.controller_period {
            d(
                "controller_period",
                &self.controller_period,
                &other.controller_period,
            )
        } else {
            None
        }
    }
}

/// Why scenario `s` runs on the single-run engine inside a batch (the
/// feature the batch loop does not cover), or `None` when it is batched.
pub fn fallback_reason(s: &Scenario) -> Option<&'static str> {
    let cfg = s.config();
    if s.actuator().is_some() {
        Some("an [actuator] model")
    } else if s.sensing().is_some() {
        Some("a [sensing] chain")
    } else if s.moving_barrier().is_some() {
        Some("a moving [barrier]")
    } else if cfg.integrator.weights == WeightScheme::Rk4 {
        Some("RK4 weights (integrator.weights = \"rk4\")")
    } else if cfg.output.approximation_samples {
        Some("approximation samples (output.approximation_samples)")
    } else {
        None
    }
}
