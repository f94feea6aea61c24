//! Validation of `[disturbance]`: the force `f(t)` (its axes and link), the
//! joint-torque pulses `[[disturbance.pulse]]` and the friction; and the
//! scenario's disturbance as the plant takes it ([`force`], for
//! [`Scenario::force`](super::Scenario::force)).

use robot_model::Model;

use super::context::{Ctx, missing};
use crate::config::PerJoint;
use crate::disturbance::{Force, Friction, TorquePulse};
use crate::error::ScenarioError;
use crate::reference::SinusoidSum;

/// `[disturbance]`: noise ≥ 0, each force axis once with finite terms and
/// an existing `link`, friction coefficients ≥ 0; returns the friction.
pub(super) fn validate_disturbance(
    cx: &Ctx<'_>,
    d: &crate::config::DisturbanceConfig,
    model: &Model,
    n: usize,
) -> Result<Option<Friction>, ScenarioError> {
    if !(d.noise_sigma.is_finite() && d.noise_sigma >= 0.0) {
        return Err(cx.invalid(
            "disturbance.noise_sigma",
            d.noise_sigma,
            "must be finite and ≥ 0 N",
        ));
    }
    let mut seen = [false; 3];
    for f in &d.force {
        let a = f.axis.index();
        if seen[a] {
            return Err(cx.invalid_written(
                "disturbance.force.axis",
                &f.axis,
                "each axis at most once",
            ));
        }
        seen[a] = true;
        let s = SinusoidSum {
            offset: f.offset,
            terms: f.terms.clone(),
        };
        if !s.is_finite() {
            return Err(cx.invalid(
                format!("disturbance.force ({:?})", f.axis),
                s,
                "every number must be finite",
            ));
        }
    }
    if !d.force.is_empty() {
        let link = d
            .link
            .as_ref()
            .ok_or_else(|| missing(cx.source, "link", "[disturbance] with `force` needs `link`"))?;
        if model.link_id(link).is_none() {
            return Err(cx.invalid("disturbance.link", link, "no such link in the URDF"));
        }
    }
    d.friction
        .as_ref()
        .map(|fc| validate_friction(cx, fc, n))
        .transpose()
}

/// `[[disturbance.pulse]]`: each pulse's `start` finite and ≥ 0 s, `width`
/// finite and > 0 s, `torque` finite, scalar or one per joint; errors name
/// the pulse by its index (`disturbance.pulse[2].width`).
pub(super) fn validate_pulses(
    cx: &Ctx<'_>,
    pulses: &[crate::config::PulseConfig],
    n: usize,
) -> Result<Vec<TorquePulse>, ScenarioError> {
    pulses
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let field = |f: &str| format!("disturbance.pulse[{k}].{f}");
            if !(p.start.is_finite() && p.start >= 0.0) {
                return Err(cx.invalid(field("start"), p.start, "must be finite and ≥ 0 s"));
            }
            if !(p.width.is_finite() && p.width > 0.0) {
                return Err(cx.invalid(field("width"), p.width, "must be finite and > 0 s"));
            }
            let torque = cx.per_joint(&field("torque"), &p.torque, n)?;
            Ok(TorquePulse {
                start: p.start,
                width: p.width,
                torque,
            })
        })
        .collect()
}

/// `[disturbance.friction]`: `b`, `c` ≥ 0 (scalar or per joint), `v_s` > 0.
pub(super) fn validate_friction(
    cx: &Ctx<'_>,
    fc: &crate::config::FrictionConfig,
    n: usize,
) -> Result<Friction, ScenarioError> {
    let zero = PerJoint::All(0.0);
    let viscous = cx.per_joint(
        "disturbance.friction.viscous",
        fc.viscous.as_ref().unwrap_or(&zero),
        n,
    )?;
    let coulomb = cx.per_joint(
        "disturbance.friction.coulomb",
        fc.coulomb.as_ref().unwrap_or(&zero),
        n,
    )?;
    if let Some(i) = viscous.iter().chain(&coulomb).position(|v| *v < 0.0) {
        return Err(cx.invalid("disturbance.friction", i, "coefficients must be ≥ 0"));
    }
    let vs = fc.smoothing_velocity;
    if !(vs.is_finite() && vs > 0.0) {
        return Err(cx.invalid(
            "disturbance.friction.smoothing_velocity",
            vs,
            "must be finite and > 0 rad/s",
        ));
    }
    Ok(Friction {
        viscous,
        coulomb,
        smoothing_velocity: vs,
    })
}

/// The force `f(t)` of `[disturbance]` `d` with the noise seed `seed`,
/// carrying the validated `pulses`.
pub(super) fn force(
    d: &crate::config::DisturbanceConfig,
    pulses: &[TorquePulse],
    seed: u64,
) -> Force {
    let mut axes: [SinusoidSum; 3] = Default::default();
    let mut noisy = [false; 3];
    for f in &d.force {
        axes[f.axis.index()] = SinusoidSum {
            offset: f.offset,
            terms: f.terms.clone(),
        };
        noisy[f.axis.index()] = f.noise;
    }
    Force::new(axes, noisy, d.noise_sigma, d.noise_shared, seed).with_pulses(pulses.to_vec())
}
