//! Moving barriers in a scenario (issue 28): the `[barrier]` section
//! ([`BarrierConfig`]), its validation into control's
//! [`control::barrier::Barrier`] and [`control::BarrierLaw`] (checked on the
//! run's sample grid before the run: crossing bounds, non-finite values,
//! the initial state and the reference inside), and the run-time
//! bookkeeping of the margins to the moving bounds ([`MovingBarrier`],
//! [`MovingBarrierMetrics`]). Without a `[barrier]` section nothing here runs and a
//! scenario behaves as before, bit for bit.

use serde::{Deserialize, Serialize};

use control::barrier::{Barrier, BarrierError, BoundSample, Curve, FormKind, Profile};

/// `[barrier]`: the form and the per-joint bounds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BarrierConfig {
    /// `"iblf"` (the paper's integral BLF, generalised) | `"log"` | `"tan"` | `"ppc"`.
    pub form: String,
    /// `"position"` (default): the bounds are on the joint position `q`
    /// (absolute, rad); `"error"`: on the tracking error `e = q − x_d` (a
    /// prescribed-performance funnel).
    #[serde(default = "default_on")]
    pub on: String,
    /// Per-joint bounds `[[barrier.joints]]`; a joint not listed keeps the
    /// constant barrier `c ± k_a` of `[controller]` (position bounds only;
    /// with `on = "error"` every joint must be listed).
    #[serde(default)]
    pub joints: Vec<JointBarrierConfig>,
    /// Weight `γ > 0` of the barrier in `V2 = γ V1 + ½ zᵀMz`; default 1
    /// (control's `BarrierParams::weight`).
    #[serde(default = "one")]
    pub weight: f64,
    /// Velocity bounds `k_c` (rad/s, one per joint, > 0): before the run
    /// `sup|α_i| < k_c,i` over the bounds and the run is checked
    /// (`BarrierError::VelocityInfeasible` otherwise), and the metrics
    /// count the samples with `|q̇_i| ≥ k_c,i`; default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<Vec<f64>>,
}

fn one() -> f64 {
    1.0
}

fn default_on() -> String {
    "position".into()
}

/// `[[barrier.joints]]`: one joint's bounds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointBarrierConfig {
    /// The joint's URDF name.
    pub joint: String,
    /// `k_l(t)`.
    pub lower: CurveConfig,
    /// `k_u(t)`.
    pub upper: CurveConfig,
}

/// One bound: `kind` and that kind's keys (rad, s, rad/s, 1/s).
///
/// * `constant`: `value`;
/// * `sinusoid`: `offset + amplitude sin(omega t + phase)` (`phase` default 0);
/// * `funnel`: `end + (start − end) e^{−rate t}`;
/// * `piecewise`: `values` (n + 1) joined at `times` (n) by quintic
///   smoothsteps of duration `blend`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveConfig {
    /// `constant` | `sinusoid` | `funnel` | `piecewise`.
    pub kind: String,
    /// `constant`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub value: Option<f64>,
    /// `sinusoid`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<f64>,
    /// `sinusoid`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude: Option<f64>,
    /// `sinusoid` (rad/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub omega: Option<f64>,
    /// `sinusoid` (rad), default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phase: Option<f64>,
    /// `funnel`: value at t = 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<f64>,
    /// `funnel`: limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end: Option<f64>,
    /// `funnel` (1/s), > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate: Option<f64>,
    /// `piecewise` (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub times: Option<Vec<f64>>,
    /// `piecewise`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub values: Option<Vec<f64>>,
    /// `piecewise` (s), > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub blend: Option<f64>,
}

/// A `[barrier]` key problem: the dotted field and why.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct FieldError {
    pub field: String,
    pub value: String,
    pub reason: String,
}

fn field_err(field: String, value: impl core::fmt::Debug, reason: &str) -> FieldError {
    FieldError {
        field,
        value: format!("{value:?}"),
        reason: reason.to_owned(),
    }
}

impl CurveConfig {
    /// The curve, shifted by `−shift` (the barrier centre).
    fn curve(&self, field: &str, shift: f64) -> Result<Curve, FieldError> {
        let all = [
            ("value", self.value.is_some()),
            ("offset", self.offset.is_some()),
            ("amplitude", self.amplitude.is_some()),
            ("omega", self.omega.is_some()),
            ("phase", self.phase.is_some()),
            ("start", self.start.is_some()),
            ("end", self.end.is_some()),
            ("rate", self.rate.is_some()),
            ("times", self.times.is_some()),
            ("values", self.values.is_some()),
            ("blend", self.blend.is_some()),
        ];
        let (used, optional): (&[&str], &[&str]) = match self.kind.as_str() {
            "constant" => (&["value"], &[]),
            "sinusoid" => (&["offset", "amplitude", "omega"], &["phase"]),
            "funnel" => (&["start", "end", "rate"], &[]),
            "piecewise" => (&["times", "values", "blend"], &[]),
            other => {
                return Err(field_err(
                    format!("{field}.kind"),
                    other,
                    "expected \"constant\", \"sinusoid\", \"funnel\" or \"piecewise\"",
                ));
            }
        };
        for (k, given) in all {
            if given && !used.contains(&k) && !optional.contains(&k) {
                return Err(field_err(
                    format!("{field}.{k}"),
                    &self.kind,
                    "is not a key of this kind of bound",
                ));
            }
            if !given && used.contains(&k) {
                return Err(field_err(
                    format!("{field}.{k}"),
                    &self.kind,
                    "is required by this kind of bound",
                ));
            }
        }
        let n = |v: Option<f64>| v.unwrap_or(0.0);
        Ok(match self.kind.as_str() {
            "constant" => Curve::Constant {
                value: n(self.value) - shift,
            },
            "sinusoid" => Curve::Sinusoid {
                offset: n(self.offset) - shift,
                amplitude: n(self.amplitude),
                omega: n(self.omega),
                phase: n(self.phase),
            },
            "funnel" => Curve::Funnel {
                start: n(self.start) - shift,
                end: n(self.end) - shift,
                rate: n(self.rate),
            },
            _ => Curve::Piecewise {
                times: self.times.clone().unwrap_or_default(),
                values: self.values.iter().flatten().map(|v| v - shift).collect(),
                blend: n(self.blend),
            },
        })
    }
}

/// A validated `[barrier]`: the form, the profiles in the joints'
/// coordinates (absolute `q`, or `e`) and in the controller's (`q − c`).
#[derive(Debug, Clone, PartialEq)]
pub struct MovingBarrierSpec {
    /// The form.
    pub form: FormKind,
    /// Bounds on the error rather than the position.
    pub on_error: bool,
    /// Per joint, absolute coordinates (what the metrics and plots use).
    pub absolute: Barrier,
    /// Per joint, the controller's coordinates (`q − c` for position bounds).
    pub controller: Barrier,
    /// The barrier's weight `γ`.
    pub weight: f64,
    /// Velocity bounds `k_c` (rad/s) per joint, if given.
    pub velocity: Option<Vec<f64>>,
}

impl MovingBarrierSpec {
    /// The bounds `(k_l, k_u)` on the position `q` of every joint at `t`,
    /// given the reference `x_d(t)` (used with `on_error`), into `out`.
    ///
    /// # Errors
    /// As [`Barrier::eval`].
    pub fn position_bounds(
        barrier: &mut Barrier,
        on_error: bool,
        t: f64,
        xd: &[f64],
        out: &mut [(f64, f64)],
    ) -> Result<(), BarrierError> {
        let s = barrier.eval(t)?;
        for (i, b) in s.iter().enumerate() {
            let sh = if on_error { xd[i] } else { 0.0 };
            out[i] = (b.lower.0 + sh, b.upper.0 + sh);
        }
        Ok(())
    }
}

/// Builds the `[barrier]` of a scenario. `joints`: model joint names;
/// `ka`, `centre`: the constant barrier of `[controller]`.
pub(crate) fn resolve(
    cfg: &BarrierConfig,
    joints: &[String],
    ka: &[f64],
    centre: &[f64],
) -> Result<MovingBarrierSpec, FieldError> {
    let form: FormKind = cfg.form.parse().map_err(|e: control::ParseNameError| {
        field_err("barrier.form".into(), &cfg.form, &e.to_string())
    })?;
    let on_error = match cfg.on.as_str() {
        "position" => false,
        "error" => true,
        other => {
            return Err(field_err(
                "barrier.on".into(),
                other,
                "expected \"position\" or \"error\"",
            ));
        }
    };
    if on_error && form == FormKind::Iblf {
        return Err(field_err(
            "barrier.on".into(),
            "error",
            "the integral BLF bounds the position: use on = \"position\"",
        ));
    }
    if !(cfg.weight.is_finite() && cfg.weight > 0.0) {
        return Err(field_err(
            "barrier.weight".into(),
            cfg.weight,
            "must be finite and > 0",
        ));
    }
    let n = joints.len();
    if let Some(kc) = &cfg.velocity {
        if kc.len() != n {
            return Err(field_err(
                "barrier.velocity".into(),
                kc,
                &format!("needs one value per joint ({n})"),
            ));
        }
        if let Some(j) = kc.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(field_err(
                format!("barrier.velocity[{j}] ({})", joints[j]),
                kc[j],
                "must be finite and > 0 rad/s",
            ));
        }
    }
    let mut abs: Vec<Option<Profile>> = vec![None; n];
    let mut ctl: Vec<Option<Profile>> = vec![None; n];
    for (k, jc) in cfg.joints.iter().enumerate() {
        let field = format!("barrier.joints[{k}]");
        let Some(j) = joints.iter().position(|x| *x == jc.joint) else {
            return Err(field_err(
                format!("{field}.joint"),
                &jc.joint,
                &format!("no such joint; the model's joints: {}", joints.join(", ")),
            ));
        };
        if abs[j].is_some() {
            return Err(field_err(
                format!("{field}.joint"),
                &jc.joint,
                "listed twice",
            ));
        }
        let shift = if on_error { 0.0 } else { centre[j] };
        let mk = |s: f64| -> Result<Profile, FieldError> {
            Ok(Profile::Curves {
                lower: jc.lower.curve(&format!("{field}.lower"), s)?,
                upper: jc.upper.curve(&format!("{field}.upper"), s)?,
            })
        };
        abs[j] = Some(mk(0.0)?);
        ctl[j] = Some(mk(shift)?);
    }
    let mut a = Vec::with_capacity(n);
    let mut c = Vec::with_capacity(n);
    for j in 0..n {
        match (abs[j].take(), ctl[j].take()) {
            (Some(x), Some(y)) => {
                a.push(x);
                c.push(y);
            }
            _ if on_error => {
                return Err(field_err(
                    "barrier.joints".into(),
                    &joints[j],
                    "with on = \"error\" every joint needs its bounds",
                ));
            }
            _ => {
                a.push(Profile::constant(centre[j] - ka[j], centre[j] + ka[j]));
                c.push(Profile::symmetric(ka[j]));
            }
        }
    }
    let wrap = |e: BarrierError| field_err("barrier.joints".into(), "", &e.to_string());
    Ok(MovingBarrierSpec {
        form,
        on_error,
        absolute: Barrier::new(a).map_err(wrap)?,
        controller: Barrier::new(c).map_err(wrap)?,
        weight: cfg.weight,
        velocity: cfg.velocity.clone(),
    })
}

/// Checks `spec` before a run on the sample grid `t_k = k·period`,
/// `k = 0..=periods`: bounds finite and not crossing, the reference
/// strictly inside the position bounds (position bounds: every form needs
/// `k_l < x_d < k_u`), and the initial state inside at `t = 0`.
pub(crate) fn check_before_run(
    spec: &MovingBarrierSpec,
    reference: &crate::reference::SinusoidReference,
    x1_0: &[f64],
    period: f64,
    periods: usize,
) -> Result<(), BarrierError> {
    let n = x1_0.len();
    let mut b = spec.absolute.clone();
    let (mut xd, mut v, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for k in 0..=periods {
        let t = k as f64 * period;
        let s = b.eval(t)?;
        reference.eval_into(t, &mut xd, &mut v, &mut a);
        for i in 0..n {
            let BoundSample { lower, upper } = s[i];
            if k == 0 {
                let (what, value) = if spec.on_error {
                    ("e", x1_0[i] - xd[i])
                } else {
                    ("x1", x1_0[i])
                };
                if !(lower.0 < value && value < upper.0) {
                    return Err(BarrierError::Outside {
                        joint: i,
                        t,
                        what,
                        value,
                        lower: lower.0,
                        upper: upper.0,
                    });
                }
            }
            let inside = lower.0 < xd[i] && xd[i] < upper.0;
            if !(spec.on_error || inside) {
                return Err(BarrierError::Outside {
                    joint: i,
                    t,
                    what: "xd",
                    value: xd[i],
                    lower: lower.0,
                    upper: upper.0,
                });
            }
        }
    }
    Ok(())
}

/// Run-time bookkeeping against moving bounds (allocation-free per sample).
#[derive(Debug, Clone)]
pub(crate) struct MovingBarrier {
    pub(crate) spec: MovingBarrierSpec,
    pub(crate) bounds: Vec<(f64, f64)>,
    pub(crate) min_margin_ratio: Vec<f64>,
    pub(crate) outside: Vec<u64>,
    pub(crate) velocity_outside: Vec<u64>,
    pub(crate) failure: Option<BarrierError>,
}

impl MovingBarrier {
    pub(crate) fn new(spec: MovingBarrierSpec) -> Self {
        let n = spec.absolute.dof();
        Self {
            spec,
            bounds: vec![(0.0, 0.0); n],
            min_margin_ratio: vec![f64::INFINITY; n],
            outside: vec![0; n],
            velocity_outside: vec![0; n],
            failure: None,
        }
    }

    /// One sample: the position bounds at `t` into `bounds`, then per joint
    /// the margin to the nearer bound of `q` into `min_margin` (rad, the
    /// metric `min_barrier_margin`) and of `margin/width` into
    /// `min_margin_ratio`, and the violations (`q` at or past a bound) into
    /// `(per joint, samples)`, the metrics' counts for `k_a`.
    pub(crate) fn sample(
        &mut self,
        t: f64,
        (q, v): (&[f64], &[f64]),
        xd: &[f64],
        min_margin: &mut [f64],
        (violations_joint, violations): (&mut [u64], &mut u64),
    ) {
        if let Some(kc) = &self.spec.velocity {
            for (i, k) in kc.iter().enumerate() {
                if v[i].abs() >= *k {
                    self.velocity_outside[i] += 1;
                }
            }
        }
        if let Err(e) = MovingBarrierSpec::position_bounds(
            &mut self.spec.absolute,
            self.spec.on_error,
            t,
            xd,
            &mut self.bounds,
        ) {
            // counted by the controller's refusal; keep the first failure
            if self.failure.is_none() {
                self.failure = Some(e);
            }
            return;
        }
        let mut any = false;
        for (i, &(lo, hi)) in self.bounds.iter().enumerate() {
            let m = (q[i] - lo).min(hi - q[i]);
            min_margin[i] = min_margin[i].min(m);
            self.min_margin_ratio[i] = self.min_margin_ratio[i].min(m / (hi - lo));
            if m <= 0.0 {
                violations_joint[i] += 1;
                self.outside[i] += 1;
                any = true;
            }
        }
        if any {
            *violations += 1;
        }
    }

    pub(crate) fn metrics(&self) -> MovingBarrierMetrics {
        MovingBarrierMetrics {
            form: self.spec.form.name().to_owned(),
            on: if self.spec.on_error {
                "error"
            } else {
                "position"
            }
            .to_owned(),
            min_margin_ratio: self.min_margin_ratio.clone(),
            samples_outside: self.outside.clone(),
            velocity_samples_outside: self
                .spec
                .velocity
                .as_ref()
                .map(|_| self.velocity_outside.clone()),
            failure: self.failure.as_ref().map(ToString::to_string),
        }
    }
}

/// `metrics.moving_barrier` of a run with a `[barrier]` section (absent
/// otherwise). `min_barrier_margin`, `violations` and
/// `violations_per_joint` of [`crate::Metrics`] are then measured against
/// the moving bounds: the margin is `min(q − k_l, k_u − q)` (rad).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MovingBarrierMetrics {
    /// `iblf` | `log` | `tan` | `ppc`.
    pub form: String,
    /// `position` | `error`.
    pub on: String,
    /// min over samples of `min(q − k_l, k_u − q)/(k_u − k_l)` per joint
    /// (dimensionless, ≤ ½; ≤ 0 a violation).
    pub min_margin_ratio: Vec<f64>,
    /// Samples with `q` at or past a bound, per joint (for `on = "error"`:
    /// `e` outside the funnel).
    pub samples_outside: Vec<u64>,
    /// With `[barrier] velocity`: samples with `|q̇_i| ≥ k_c,i` per joint
    /// (the feasibility check `sup|α| < k_c` passed before the run; `z` is
    /// not barrier-bounded, docs/barriers.md); `None` without it.
    pub velocity_samples_outside: Option<Vec<u64>>,
    /// The first failure of the bounds at run time, if any.
    pub failure: Option<String>,
}
