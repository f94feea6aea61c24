//! `[barrier]` (issue 28) in a scenario: resolving and checking the moving
//! bounds at load ([`moving_barrier`], which puts control's `BarrierLaw` in
//! place of the iBLF) and replacing one joint's bounds by a user function
//! afterwards ([`replace_profile`], behind
//! `Scenario::with_barrier_profile`, the Python callable).

use std::sync::Arc;

use crate::build::ControllerSpec;
use crate::error::ScenarioError;
use crate::reference::SinusoidReference;
use crate::scenario::context::Ctx;

/// `[barrier]`: resolves the bounds, checks them on the run's sample grid
/// before the run, and replaces the law of `controller` (which must be the
/// iBLF: its `k1`, `k2`, `tau2` and network are kept) by control's
/// [`control::BarrierLaw`].
pub(super) fn moving_barrier(
    cx: &Ctx<'_>,
    b: &crate::barrier::BarrierConfig,
    controller: &mut ControllerSpec,
    (ka, centre): (&[f64], &[f64]),
    (reference, x1_0): (&SinusoidReference, &[f64]),
    (period, periods): (f64, usize),
) -> Result<crate::barrier::MovingBarrierSpec, ScenarioError> {
    let control::LawSpec::Iblf { tau2 } = controller.law else {
        return Err(ScenarioError::Invalid {
            source_name: cx.source.to_owned(),
            field: "controller.kind".into(),
            value: controller.law.kind().to_owned(),
            reason: "a [barrier] section needs kind = \"iblf\" (its k1, k2, tau2 and network \
                     are used with the barrier form of [barrier] form)"
                .into(),
        });
    };
    let spec =
        crate::barrier::resolve(b, &cx.joints, ka, centre).map_err(|e| ScenarioError::Invalid {
            source_name: cx.source.to_owned(),
            field: e.field,
            value: e.value,
            reason: e.reason,
        })?;
    crate::barrier::check_before_run(&spec, reference, x1_0, period, periods).map_err(|error| {
        let joint = match &error {
            control::BarrierError::Crossed { joint, .. }
            | control::BarrierError::NonFinite { joint, .. }
            | control::BarrierError::Profile { joint, .. }
            | control::BarrierError::Outside { joint, .. }
            | control::BarrierError::VelocityInfeasible { joint, .. } => *joint,
            _ => 0,
        };
        ScenarioError::Barrier {
            source_name: cx.source.to_owned(),
            joint_name: cx.joints.get(joint).cloned().unwrap_or_default(),
            error,
        }
    })?;
    if let Some(kc) = &spec.velocity {
        // sup|α| over the bounds on (at most 2001 times of) the sample grid
        let stride = periods.div_ceil(2000).max(1);
        let times = (0..=periods)
            .step_by(stride)
            .map(|k| k as f64 * period)
            .collect::<Vec<_>>();
        // the controller's coordinates: its bounds and x_d − c
        let mut b = spec.controller.clone();
        let refr = |t: f64, xd: &mut [f64], v: &mut [f64], a: &mut [f64]| {
            reference.eval_into(t, xd, v, a);
            if !spec.on_error {
                for (x, ci) in xd.iter_mut().zip(centre) {
                    *x -= ci;
                }
            }
        };
        control::barrier::velocity_feasibility(
            spec.form,
            &mut b,
            spec.on_error,
            &controller.k1,
            Some(kc),
            times,
            refr,
        )
        .map_err(|error| {
            let j = match &error {
                control::BarrierError::VelocityInfeasible { joint, .. }
                | control::BarrierError::Crossed { joint, .. }
                | control::BarrierError::NonFinite { joint, .. }
                | control::BarrierError::Profile { joint, .. } => *joint,
                _ => 0,
            };
            ScenarioError::Barrier {
                source_name: cx.source.to_owned(),
                joint_name: cx.joints.get(j).cloned().unwrap_or_default(),
                error,
            }
        })?;
    }
    let law = control::BarrierLaw {
        barrier: spec.controller.clone(),
        form: spec.form,
        on_error: spec.on_error,
        tau2,
        weight: spec.weight,
    };
    controller.law = control::LawSpec::Custom(Arc::new(law));
    controller.check().map_err(|error| ScenarioError::Control {
        source_name: cx.source.to_owned(),
        joint: None,
        error,
    })?;
    Ok(spec)
}

/// What [`replace_profile`] reads of the scenario besides the parts it edits.
pub(super) struct Run<'a> {
    pub source: &'a str,
    pub names: &'a [String],
    pub centre: &'a [f64],
    pub reference: &'a SinusoidReference,
    pub x1_0: &'a [f64],
    pub period: f64,
    pub periods: usize,
}

/// Joint `joint`'s bounds replaced by `profile` in `spec` (absolute and
/// controller coordinates) and in the barrier law of `controller`, checked
/// on the sample grid as at load.
pub(super) fn replace_profile(
    run: &Run<'_>,
    spec: Option<&mut crate::barrier::MovingBarrierSpec>,
    controller: &mut ControllerSpec,
    joint: &str,
    profile: control::barrier::Profile,
) -> Result<(), ScenarioError> {
    let invalid = |field: &str, reason: String| ScenarioError::Invalid {
        source_name: run.source.to_owned(),
        field: field.to_owned(),
        value: joint.to_owned(),
        reason,
    };
    let Some(j) = run.names.iter().position(|n| n == joint) else {
        let known = run.names.join(", ");
        return Err(invalid(
            "barrier.joints",
            format!("no such joint; the model's joints: {known}"),
        ));
    };
    let Some(spec) = spec else {
        let why = "a bound function needs a [barrier] section (it gives the form)";
        return Err(invalid("barrier", why.into()));
    };
    let barrier_error = |error: control::BarrierError| {
        let i = match &error {
            control::BarrierError::Crossed { joint, .. }
            | control::BarrierError::NonFinite { joint, .. }
            | control::BarrierError::Profile { joint, .. }
            | control::BarrierError::Outside { joint, .. } => *joint,
            _ => j,
        };
        ScenarioError::Barrier {
            source_name: run.source.to_owned(),
            joint_name: run.names.get(i).cloned().unwrap_or_default(),
            error,
        }
    };
    let shift = if spec.on_error { 0.0 } else { run.centre[j] };
    let ctl = profile.shifted(shift);
    spec.absolute
        .set_profile(j, profile)
        .map_err(barrier_error)?;
    spec.controller.set_profile(j, ctl).map_err(barrier_error)?;
    let (r, x, p, n) = (run.reference, run.x1_0, run.period, run.periods);
    crate::barrier::check_before_run(spec, r, x, p, n).map_err(barrier_error)?;
    let Some(law) = controller.law.custom::<control::BarrierLaw>() else {
        return Err(invalid(
            "barrier",
            "the controller is not the barrier law".into(),
        ));
    };
    let law = control::BarrierLaw {
        barrier: spec.controller.clone(),
        ..law.clone()
    };
    controller.law = control::LawSpec::Custom(Arc::new(law));
    Ok(())
}
