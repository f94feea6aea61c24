//! Loading and validating a scenario: [`Scenario::from_file`] and
//! [`Scenario::from_toml_value`] parse the TOML format of
//! [`crate::config`], load the robot model, resolve `k_a` and the barrier
//! centre `c`, and check everything that can be checked before a run
//! (dimensions against the model's DOF, Assumption 1 and the initial state
//! about `c`, the integrator's rates) and produce the typed
//! [`ControllerSpec`] that [`ControllerSpec::build`] reads: the network's
//! structure is checked by nn and the gains by control's own validation here,
//! so every control/nn configuration error surfaces at load time, typed,
//! while the node-sized weights are allocated only when a run builds the
//! controller.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use robot_model::{LoadOptions, Model, Payload};

use control::{InputLayout, Tau2Form};
use nn::{ConventionalRbf, Dcrbf, GridSpec};

use crate::build::{ControllerSpec, Law, ModelBasedSpec, Network, NetworkSpec};
use crate::config::{
    ControllerKind, ControllerModel, LayoutConfig, NetworkKind, PerJoint, ScenarioConfig,
    Tau2Config,
};
use crate::disturbance::{Force, Friction};
use crate::error::ScenarioError;
use crate::model_based::ModelBasedKind;
use crate::reference::{SinusoidReference, SinusoidSum};

/// A validated scenario, ready for [`crate::run()`].
///
/// Everything is checked at construction; the parsed file stays available
/// through [`Scenario::config`]. `seed` is public so that a sweep can run the
/// same scenario with many seeds (it overrides the file's `seed`).
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Seed of the noise generator; initialised from the file's `seed`.
    pub seed: u64,
    config: ScenarioConfig,
    name: String,
    source_name: String,
    source_path: Option<PathBuf>,
    source_text: String,
    base_dir: PathBuf,
    urdf_path: PathBuf,
    model: Arc<Model>,
    ka: Vec<f64>,
    centre: Vec<f64>,
    kc1: Vec<f64>,
    kb: Vec<f64>,
    reference: SinusoidReference,
    x1_0: Vec<f64>,
    x2_0: Vec<f64>,
    friction: Option<Friction>,
    controller: ControllerSpec,
    dt: f64,
    controller_period: f64,
    substeps: usize,
    periods: usize,
}

/// 1-based (line, column) of byte `offset` in `text`.
pub(crate) fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before
        .rfind('\n')
        .map_or(before.chars().count(), |p| before[p + 1..].chars().count())
        + 1;
    (line, col)
}

fn backticked(message: &str, prefix: &str) -> Option<String> {
    let rest = &message[message.find(prefix)? + prefix.len()..];
    Some(rest[..rest.find('`')?].to_owned())
}

/// Turns a toml deserialisation error into a typed [`ScenarioError`].
fn classify(e: &toml::de::Error, text: Option<&str>, source_name: &str) -> ScenarioError {
    let message = e.message().trim().to_owned();
    let (line, col) = match (text, e.span()) {
        (Some(t), Some(span)) => line_col(t, span.start),
        _ => (0, 0),
    };
    let source_name = source_name.to_owned();
    if let Some(key) = backticked(&message, "unknown field `") {
        ScenarioError::UnknownKey {
            source_name,
            key,
            line,
            col,
            message,
        }
    } else if let Some(key) = backticked(&message, "missing field `") {
        ScenarioError::MissingField {
            source_name,
            key,
            line,
            col,
            message,
        }
    } else {
        ScenarioError::BadValue {
            source_name,
            line,
            col,
            message,
        }
    }
}

struct Ctx<'a> {
    source: &'a str,
}

impl Ctx<'_> {
    fn invalid(
        &self,
        field: impl Into<String>,
        value: impl std::fmt::Debug,
        reason: impl Into<String>,
    ) -> ScenarioError {
        ScenarioError::Invalid {
            source_name: self.source.to_owned(),
            field: field.into(),
            value: format!("{value:?}"),
            reason: reason.into(),
        }
    }

    fn dim(
        &self,
        field: impl Into<String>,
        expected: usize,
        got: usize,
    ) -> Result<(), ScenarioError> {
        if expected == got {
            Ok(())
        } else {
            Err(ScenarioError::Dimension {
                source_name: self.source.to_owned(),
                field: field.into(),
                expected,
                got,
            })
        }
    }

    fn finite(&self, field: &str, v: &[f64]) -> Result<(), ScenarioError> {
        match v.iter().position(|x| !x.is_finite()) {
            Some(i) => Err(self.invalid(format!("{field}[{i}]"), v[i], "must be finite")),
            None => Ok(()),
        }
    }

    fn per_joint(&self, field: &str, v: &PerJoint, n: usize) -> Result<Vec<f64>, ScenarioError> {
        let out = v.expand(n).ok_or_else(|| ScenarioError::Dimension {
            source_name: self.source.to_owned(),
            field: field.to_owned(),
            expected: n,
            got: v.written_len(),
        })?;
        self.finite(field, &out)?;
        Ok(out)
    }
}

impl Scenario {
    /// Reads, parses and validates a scenario file. Relative paths inside
    /// (the URDF) are taken from the file's directory.
    ///
    /// # Errors
    /// [`ScenarioError`]: unknown keys and missing keys name the key and its
    /// `line:col`; every other variant names the field and value.
    pub fn from_file(path: &Path) -> Result<Scenario, ScenarioError> {
        let source_name = path.display().to_string();
        let text = crate::limits::read_scenario_text(path, crate::limits::MAX_SCENARIO_BYTES)?;
        Self::from_toml_str(
            &text,
            path.parent().unwrap_or(Path::new(".")),
            &source_name,
            Some(path),
        )
    }

    /// Parses and validates scenario text; `base_dir` resolves relative paths,
    /// `source_name` names the scenario in errors and provenance.
    ///
    /// # Errors
    /// As [`Scenario::from_file`].
    pub fn from_toml_str(
        text: &str,
        base_dir: &Path,
        source_name: &str,
        source_path: Option<&Path>,
    ) -> Result<Scenario, ScenarioError> {
        crate::limits::check_size(
            source_name,
            "scenario text",
            text.len(),
            crate::limits::MAX_SCENARIO_BYTES,
        )?;
        if let Err(e) = text.parse::<toml::Table>() {
            let (line, col) = e.span().map_or((0, 0), |s| line_col(text, s.start));
            return Err(ScenarioError::Syntax {
                source_name: source_name.to_owned(),
                line,
                col,
                message: e.message().trim().to_owned(),
            });
        }
        let config: ScenarioConfig =
            toml::from_str(text).map_err(|e| classify(&e, Some(text), source_name))?;
        Self::validate(config, text.to_owned(), base_dir, source_name, source_path)
    }

    /// Builds a scenario from an already parsed TOML value (e.g. a file whose
    /// keys a sweep has overridden). Errors carry no line numbers (a
    /// `toml::Value` has no spans) but still name the key.
    ///
    /// # Errors
    /// As [`Scenario::from_file`].
    pub fn from_toml_value(
        v: toml::Value,
        base_dir: &Path,
        source_name: &str,
    ) -> Result<Scenario, ScenarioError> {
        let text = as_toml(&v, source_name)?;
        let config: ScenarioConfig = v.try_into().map_err(|e| classify(&e, None, source_name))?;
        Self::validate(config, text, base_dir, source_name, None)
    }

    /// Validates a scenario given as a Rust value — the typed way to make a
    /// variant: load a file's [`Scenario::config`], edit fields, validate
    /// again. `base_dir` resolves relative paths; `source_name` names the
    /// scenario in errors and provenance; the source text is the config
    /// serialised as TOML.
    ///
    /// # Errors
    /// As [`Scenario::from_file`] (without line numbers).
    pub fn from_config(
        config: ScenarioConfig,
        base_dir: &Path,
        source_name: &str,
    ) -> Result<Scenario, ScenarioError> {
        let text = as_toml(&config, source_name)?;
        Self::validate(config, text, base_dir, source_name, None)
    }

    fn validate(
        config: ScenarioConfig,
        source_text: String,
        base_dir: &Path,
        source_name: &str,
        source_path: Option<&Path>,
    ) -> Result<Scenario, ScenarioError> {
        let cx = Ctx {
            source: source_name,
        };
        // Time and rates.
        if !(config.duration.is_finite() && config.duration > 0.0) {
            return Err(cx.invalid("duration", config.duration, "must be finite and > 0 s"));
        }
        let dt = config.integrator.dt;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(cx.invalid("integrator.dt", dt, "must be finite and > 0 s"));
        }
        let controller_period = config.integrator.controller_period.unwrap_or(dt);
        if !(controller_period.is_finite() && controller_period > 0.0) {
            return Err(cx.invalid(
                "integrator.controller_period",
                controller_period,
                "must be finite and > 0 s",
            ));
        }
        let Some(substeps) = crate::integrator::substeps(controller_period, dt) else {
            return Err(cx.invalid(
                "integrator.controller_period",
                controller_period,
                format!("must be an integer multiple (≥ 1) of integrator.dt = {dt} s"),
            ));
        };
        let periods_f = config.duration / controller_period;
        if periods_f > 1e9 {
            return Err(cx.invalid(
                "duration",
                config.duration,
                "more than 1e9 controller periods",
            ));
        }
        let periods = (periods_f + 1e-9).floor().max(1.0) as usize;
        let out = &config.output;
        if out.trace_decimation == 0 {
            return Err(cx.invalid("output.trace_decimation", 0, "must be ≥ 1"));
        }
        if out.approximation_stride == 0 {
            return Err(cx.invalid("output.approximation_stride", 0, "must be ≥ 1"));
        }
        let [w0, w1] = out.metrics_window;
        if !(w0.is_finite() && w1.is_finite() && w0 <= w1) {
            return Err(cx.invalid(
                "output.metrics_window",
                out.metrics_window,
                "must be finite with t0 ≤ t1",
            ));
        }
        // Ranges of every number, the name, dt ≤ controller period ≤ duration.
        crate::limits::check_ranges(&config, source_name)?;

        // Robot model.
        let urdf_path = {
            let p = PathBuf::from(&config.robot.urdf);
            if p.is_absolute() { p } else { base_dir.join(p) }
        };
        if !urdf_path.is_file() {
            return Err(ScenarioError::UrdfNotFound {
                source_name: source_name.to_owned(),
                path: urdf_path,
            });
        }
        let mut opts = LoadOptions::default();
        for l in &config.robot.locks {
            if !l.position.is_finite() {
                return Err(cx.invalid(
                    format!("robot.locks[{}].position", l.joint),
                    l.position,
                    "must be finite",
                ));
            }
            opts = opts.lock(&l.joint, l.position);
        }
        let mut nominal_opts = opts.clone();
        for p in &config.robot.payloads {
            opts = opts.payload(Payload {
                link: p.link.clone(),
                mass: p.mass,
                com: p.com,
            });
        }
        if let Some(g) = config.robot.gravity {
            cx.finite("robot.gravity", &g)?;
            opts = opts.gravity(nalgebra::Vector3::new(g[0], g[1], g[2]));
            nominal_opts = nominal_opts.gravity(nalgebra::Vector3::new(g[0], g[1], g[2]));
        }
        let model_err = |error| ScenarioError::Model {
            source_name: source_name.to_owned(),
            error: Box::new(error),
        };
        let model = Arc::new(Model::from_urdf_file(&urdf_path, &opts).map_err(model_err)?);
        let n = model.nv();
        if n == 0 {
            return Err(cx.invalid(
                "robot.urdf",
                &config.robot.urdf,
                "the model has no moving joint",
            ));
        }
        // The memory the run will preallocate, before it is allocated.
        let fig6_stride = out
            .approximation_samples
            .then_some(out.approximation_stride);
        let bytes = crate::limits::run_memory_bytes(n, periods, out.trace_decimation, fig6_stride)
            .unwrap_or(u64::MAX);
        if bytes > crate::limits::MAX_RUN_BYTES {
            return Err(ScenarioError::TooLarge {
                source_name: source_name.to_owned(),
                what: format!(
                    "the run's preallocated memory ({periods} controller periods, {n} joints: \
                     trace every {} samples{}, step times)",
                    out.trace_decimation,
                    fig6_stride.map_or(String::new(), |s| format!(", Fig. 6 samples every {s}"))
                ),
                bytes,
                limit: crate::limits::MAX_RUN_BYTES,
            });
        }

        // Reference and initial state.
        cx.dim("reference.joints", n, config.reference.joints.len())?;
        for (i, j) in config.reference.joints.iter().enumerate() {
            if !j.is_finite() {
                return Err(cx.invalid(
                    format!("reference.joints[{i}]"),
                    j,
                    "every number must be finite",
                ));
            }
        }
        let reference = SinusoidReference::new(config.reference.joints.clone());
        cx.dim("initial.x1", n, config.initial.x1.len())?;
        cx.finite("initial.x1", &config.initial.x1)?;
        let x2_0 = match &config.initial.x2 {
            Some(v) => {
                cx.dim("initial.x2", n, v.len())?;
                cx.finite("initial.x2", v)?;
                v.clone()
            }
            None => vec![0.0; n],
        };

        // Gains and barrier.
        let c = &config.controller;
        if c.kind.is_model_based() {
            for (f, v) in [("controller.k1", &c.k1), ("controller.k2", &c.k2)] {
                if !v.is_empty() {
                    return Err(cx.invalid(
                        f,
                        v,
                        "not used by a model-based kind (give `kp` and `kd`)",
                    ));
                }
            }
            for (f, v) in [("controller.kp", &c.kp), ("controller.kd", &c.kd)] {
                let v = v.as_ref().ok_or_else(|| {
                    missing(
                        source_name,
                        &f["controller.".len()..],
                        "a model-based [controller] needs `kp` and `kd`",
                    )
                })?;
                cx.dim(f, n, v.len())?;
                cx.finite(f, v)?;
                if let Some(i) = v.iter().position(|x| *x <= 0.0) {
                    return Err(cx.invalid(format!("{f}[{i}]"), v[i], "must be > 0"));
                }
            }
            if config.network.kind != NetworkKind::None {
                return Err(cx.invalid(
                    "network.kind",
                    config.network.kind,
                    "a model-based controller has no network: use kind = \"none\"",
                ));
            }
        } else {
            for (f, v) in [("controller.k1", &c.k1), ("controller.k2", &c.k2)] {
                if v.is_empty() {
                    return Err(missing(
                        source_name,
                        &f["controller.".len()..],
                        "[controller] needs `k1` and `k2`",
                    ));
                }
                cx.dim(f, n, v.len())?;
                cx.finite(f, v)?;
            }
            for (f, v) in [("controller.kp", &c.kp), ("controller.kd", &c.kd)] {
                if v.is_some() {
                    return Err(cx.invalid(f, v, "only used by the model-based kinds"));
                }
            }
            if c.model != ControllerModel::Plant {
                return Err(cx.invalid(
                    "controller.model",
                    c.model,
                    "only used by the model-based kinds",
                ));
            }
        }
        if c.barrier_centre.is_some() && c.k_a.is_none() {
            return Err(cx.invalid(
                "controller.barrier_centre",
                &c.barrier_centre,
                "goes with an explicit `k_a`; with `k_a_from_urdf_limits` use `centred = true`",
            ));
        }
        let (ka, centre) = match (&c.k_a, &c.k_a_from_urdf_limits) {
            (Some(ka), None) => {
                cx.dim("controller.k_a", n, ka.len())?;
                cx.finite("controller.k_a", ka)?;
                let centre = match &c.barrier_centre {
                    Some(cen) => {
                        cx.dim("controller.barrier_centre", n, cen.len())?;
                        cx.finite("controller.barrier_centre", cen)?;
                        cen.clone()
                    }
                    None => vec![0.0; n],
                };
                (ka.clone(), centre)
            }
            (None, Some(lim)) => {
                if !(lim.margin.is_finite() && lim.margin >= 0.0) {
                    return Err(cx.invalid(
                        "controller.k_a_from_urdf_limits.margin",
                        lim.margin,
                        "must be finite and ≥ 0 rad",
                    ));
                }
                let mut ka = Vec::with_capacity(n);
                let mut centre = Vec::with_capacity(n);
                for j in model.joints() {
                    let field = format!("controller.k_a_from_urdf_limits (joint `{}`)", j.name);
                    let Some((lo, hi)) = j.limits.position else {
                        return Err(cx.invalid(
                            field,
                            j.kind,
                            "the URDF gives no position limits for this joint",
                        ));
                    };
                    if lim.centred {
                        let half = 0.5 * (hi - lo);
                        let v = half - lim.margin;
                        if !(v > 0.0 && v.is_finite()) {
                            return Err(ScenarioError::CentredBarrierEmpty {
                                source_name: source_name.to_owned(),
                                joint: j.name.clone(),
                                lower: lo,
                                upper: hi,
                                margin: lim.margin,
                                ka: v,
                            });
                        }
                        centre.push(0.5 * (lo + hi));
                        ka.push(v);
                        continue;
                    }
                    if !(lo < 0.0 && hi > 0.0) {
                        return Err(cx.invalid(
                            field,
                            (lo, hi),
                            "a barrier about 0 needs lower < 0 < upper \
                             (`centred = true` centres it on the range)",
                        ));
                    }
                    let v = (-lo).min(hi) - lim.margin;
                    if v <= 0.0 {
                        return Err(cx.invalid(
                            field,
                            (lo, hi),
                            format!("margin {} leaves k_a = {v} ≤ 0", lim.margin),
                        ));
                    }
                    ka.push(v);
                    centre.push(0.0);
                }
                (ka, centre)
            }
            (Some(_), Some(_)) => {
                return Err(cx.invalid(
                    "controller.k_a",
                    "both",
                    "give either `k_a` or `k_a_from_urdf_limits`, not both",
                ));
            }
            (None, None) => {
                return Err(ScenarioError::MissingField {
                    source_name: source_name.to_owned(),
                    key: "k_a".into(),
                    line: 0,
                    col: 0,
                    message: "[controller] needs `k_a` or `k_a_from_urdf_limits`".into(),
                });
            }
        };
        // Assumption 1 in the controller's coordinates: |x_d − c| ≤ k_c1,
        // k_c1,i = |offset_i − c_i| + Σ|a| (exactly `reference.bound()` for c = 0).
        let kc1 = reference.bound_about(&centre);
        if let Err(error) = control::check_assumption1(&ka, &kc1) {
            let joint = match &error {
                control::ConfigError::Assumption1 { joint, .. } => *joint,
                control::ConfigError::NotPositive { joint, .. } => *joint,
                _ => 0,
            };
            return Err(ScenarioError::ReferenceOutsideBarrier {
                source_name: source_name.to_owned(),
                joint,
                kc1: kc1[joint],
                ka: ka[joint],
                centre: centre[joint],
                error,
            });
        }
        let x1_rel: Vec<f64> = config
            .initial
            .x1
            .iter()
            .zip(&centre)
            .map(|(x, c)| x - c)
            .collect();
        if let Err(error) = control::check_initial_state(&x1_rel, &ka) {
            let joint = match &error {
                control::ConfigError::InitialStateOutsideBarrier { joint, .. } => *joint,
                _ => 0,
            };
            return Err(ScenarioError::InitialOutsideBarrier {
                source_name: source_name.to_owned(),
                joint,
                x1: config.initial.x1[joint],
                ka: ka[joint],
                centre: centre[joint],
                error,
            });
        }
        let kb = match &c.k_b {
            Some(kb) => {
                cx.dim("controller.k_b", n, kb.len())?;
                cx.finite("controller.k_b", kb)?;
                kb.clone()
            }
            None => ka.iter().zip(&kc1).map(|(a, c)| a - c).collect(),
        };
        if c.k_b.is_some() && c.kind != ControllerKind::LogBlf {
            return Err(cx.invalid("controller.k_b", &c.k_b, "only used by kind = \"log_blf\""));
        }
        if let Some(th) = c.tau2_z_threshold
            && !(th.is_finite() && th >= 0.0)
        {
            return Err(cx.invalid(
                "controller.tau2_z_threshold",
                th,
                "must be finite and ≥ 0 rad/s",
            ));
        }

        // Network.
        let nw = &config.network;
        let network_gains = if nw.kind == NetworkKind::None {
            None
        } else {
            let levels = nw.levels.as_ref().ok_or_else(|| {
                missing(
                    source_name,
                    "levels",
                    "[network] needs `levels` unless kind = \"none\"",
                )
            })?;
            if levels.is_empty() {
                return Err(cx.invalid("network.levels", levels, "needs at least one level"));
            }
            cx.finite("network.levels", levels)?;
            let width = nw.width.ok_or_else(|| {
                missing(
                    source_name,
                    "width",
                    "[network] needs `width` (Δ) unless kind = \"none\"",
                )
            })?;
            if !(width.is_finite() && width > 0.0) {
                return Err(cx.invalid("network.width", width, "must be finite and > 0"));
            }
            let q = nw.q.as_ref().ok_or_else(|| {
                missing(
                    source_name,
                    "q",
                    "[network] needs `q` (Q_γ) unless kind = \"none\"",
                )
            })?;
            let theta = nw.theta.as_ref().ok_or_else(|| {
                missing(
                    source_name,
                    "theta",
                    "[network] needs `theta` (θ_γ) unless kind = \"none\"",
                )
            })?;
            if !nw.initial_weight.is_finite() {
                return Err(cx.invalid(
                    "network.initial_weight",
                    nw.initial_weight,
                    "must be finite",
                ));
            }
            Some((
                levels.clone(),
                width,
                cx.per_joint("network.q", q, n)?,
                cx.per_joint("network.theta", theta, n)?,
            ))
        };

        // Disturbance.
        let d = &config.disturbance;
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
                return Err(cx.invalid("disturbance.force.axis", f.axis, "each axis at most once"));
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
            let link = d.link.as_ref().ok_or_else(|| {
                missing(
                    source_name,
                    "link",
                    "[disturbance] with `force` needs `link`",
                )
            })?;
            if model.link_id(link).is_none() {
                return Err(cx.invalid("disturbance.link", link, "no such link in the URDF"));
            }
        }
        let friction = match &d.friction {
            None => None,
            Some(fc) => {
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
                Some(Friction {
                    viscous,
                    coulomb,
                    smoothing_velocity: vs,
                })
            }
        };

        // The controller description; every control / nn configuration
        // error surfaces now, without allocating the weights.
        let net_err = |error| ScenarioError::Network {
            source_name: source_name.to_owned(),
            error,
        };
        let network = match network_gains {
            None => None,
            Some((levels, width, q, theta)) => {
                let grid = GridSpec::uniform(control::INPUTS_PER_JOINT, &levels, width);
                let network = match nw.kind {
                    NetworkKind::Rbf => {
                        Network::Rbf(ConventionalRbf::new(n, &grid).map_err(net_err)?)
                    }
                    _ => Network::Dcrbf(Dcrbf::new(n, &grid, nw.normalise).map_err(net_err)?),
                };
                Some(NetworkSpec {
                    network,
                    q,
                    theta,
                    initial_weight: nw.initial_weight,
                })
            }
        };
        let law = match c.kind {
            ControllerKind::Iblf => Law::Iblf {
                tau2: match c.tau2 {
                    Tau2Config::MoorePenrose => Tau2Form::MoorePenrose {
                        z_threshold: c.tau2_z_threshold.unwrap_or(control::DEFAULT_Z_THRESHOLD),
                    },
                    Tau2Config::Smooth => Tau2Form::Smooth,
                },
            },
            ControllerKind::LogBlf => Law::LogBlf { kb: kb.clone() },
            ControllerKind::Backstepping => Law::Backstepping,
            ControllerKind::ComputedTorque | ControllerKind::PdGravity => {
                let model = match c.model {
                    ControllerModel::Plant => Arc::clone(&model),
                    ControllerModel::Nominal => Arc::new(
                        Model::from_urdf_file(&urdf_path, &nominal_opts).map_err(model_err)?,
                    ),
                };
                Law::ModelBased(ModelBasedSpec {
                    kind: if c.kind == ControllerKind::ComputedTorque {
                        ModelBasedKind::ComputedTorque
                    } else {
                        ModelBasedKind::PdGravity
                    },
                    kp: c.kp.clone().unwrap_or_default(),
                    kd: c.kd.clone().unwrap_or_default(),
                    centre: centre.clone(),
                    model,
                })
            }
        };
        if let Some(r) = &nw.input_range {
            let per = control::INPUTS_PER_JOINT;
            if !nw.input_normalisation {
                return Err(cx.invalid(
                    "network.input_range",
                    r,
                    "only used with input_normalisation = true",
                ));
            }
            if r.len() != per && r.len() != per * n {
                return Err(ScenarioError::Dimension {
                    source_name: source_name.to_owned(),
                    field: "network.input_range (4 or 4n)".into(),
                    expected: per * n,
                    got: r.len(),
                });
            }
            if let Some(i) = r.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
                return Err(cx.invalid(
                    format!("network.input_range[{i}]"),
                    r[i],
                    "must be finite and > 0",
                ));
            }
        }
        let input_scale = if nw.input_normalisation && network.is_some() {
            input_scale(&config, &ka, &c.k1)
        } else {
            Vec::new()
        };
        let controller = ControllerSpec {
            law,
            k1: c.k1.clone(),
            k2: c.k2.clone(),
            ka: ka.clone(),
            layout: match nw.input_layout {
                LayoutConfig::State => InputLayout::State,
                LayoutConfig::Error => InputLayout::Error,
            },
            input_scale,
            network,
        };
        controller.check().map_err(|error| ScenarioError::Control {
            source_name: source_name.to_owned(),
            error,
        })?;

        let name = config
            .name
            .clone()
            .unwrap_or_else(|| default_name(source_path, source_name));
        let scenario = Scenario {
            seed: config.seed,
            x1_0: config.initial.x1.clone(),
            config,
            name,
            source_name: source_name.to_owned(),
            source_path: source_path.map(Path::to_path_buf),
            source_text,
            base_dir: base_dir.to_path_buf(),
            urdf_path,
            model,
            ka,
            centre,
            kc1,
            kb,
            reference,
            x2_0,
            friction,
            controller,
            dt,
            controller_period,
            substeps,
            periods,
        };
        Ok(scenario)
    }

    /// The parsed file (after defaults).
    pub fn config(&self) -> &ScenarioConfig {
        &self.config
    }
    /// The scenario's name: `name` from the file, else the file stem.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The path or name used in errors and provenance.
    pub fn source_name(&self) -> &str {
        &self.source_name
    }
    /// The file the scenario came from, if any.
    pub fn source_path(&self) -> Option<&Path> {
        self.source_path.as_deref()
    }
    /// The scenario text as read (or as serialised from a `toml::Value`).
    pub fn source_text(&self) -> &str {
        &self.source_text
    }
    /// Directory relative paths are resolved against.
    pub fn base_dir(&self) -> &Path {
        &self.base_dir
    }
    /// The resolved URDF path.
    pub fn urdf_path(&self) -> &Path {
        &self.urdf_path
    }
    /// The robot model (locks and payloads applied).
    pub fn model(&self) -> &Model {
        &self.model
    }
    /// Shared handle to the model.
    pub fn model_arc(&self) -> Arc<Model> {
        Arc::clone(&self.model)
    }
    /// Number of moving joints `n`.
    pub fn dof(&self) -> usize {
        self.model.nv()
    }
    /// Joint names in model order.
    pub fn joint_names(&self) -> Vec<String> {
        self.model.joint_names().map(str::to_owned).collect()
    }
    /// Resolved barrier `k_a` per joint (rad).
    pub fn ka(&self) -> &[f64] {
        &self.ka
    }
    /// Barrier centre `c` per joint (rad): the constraint is `|x1_i − c_i| <
    /// k_a,i` and the controller sees `x1 − c`, `x_d − c`. All 0 unless the
    /// scenario gives `barrier_centre` or `k_a_from_urdf_limits.centred`.
    pub fn barrier_centre(&self) -> &[f64] {
        &self.centre
    }
    /// True when some joint's barrier centre is not 0.
    pub fn is_centred(&self) -> bool {
        self.centre.iter().any(|c| *c != 0.0)
    }
    /// `k_c1`: analytic bound of `|x_d − c|` per joint (rad), Assumption 1
    /// (`|x_d|` when the centre is 0).
    pub fn kc1(&self) -> &[f64] {
        &self.kc1
    }
    /// Error barrier `k_b` of the log-BLF per joint (rad); default `k_a − k_c1`.
    pub fn kb(&self) -> &[f64] {
        &self.kb
    }
    /// The reference trajectory.
    pub fn reference(&self) -> &SinusoidReference {
        &self.reference
    }
    /// `x1(0)` (rad).
    pub fn x1_0(&self) -> &[f64] {
        &self.x1_0
    }
    /// `x2(0)` (rad/s).
    pub fn x2_0(&self) -> &[f64] {
        &self.x2_0
    }
    /// `Q_γ = q_γ·I` per joint (empty without a network).
    pub fn q(&self) -> &[f64] {
        self.controller.network.as_ref().map_or(&[], |s| &s.q)
    }
    /// `θ_γ` per joint (empty without a network).
    pub fn theta(&self) -> &[f64] {
        self.controller.network.as_ref().map_or(&[], |s| &s.theta)
    }
    /// The validated controller description; [`ControllerSpec::build`]
    /// allocates the controller from it.
    pub fn controller_spec(&self) -> &ControllerSpec {
        &self.controller
    }
    /// Friction-like torque, if any.
    pub fn friction(&self) -> Option<&Friction> {
        self.friction.as_ref()
    }
    /// Plant RK4 step (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// Controller period (s).
    pub fn controller_period(&self) -> f64 {
        self.controller_period
    }
    /// Plant steps per controller period.
    pub fn substeps(&self) -> usize {
        self.substeps
    }
    /// Number of controller periods simulated (`⌊duration / period⌋`); the
    /// run has `periods + 1` controller samples, at `k·period`.
    pub fn periods(&self) -> usize {
        self.periods
    }

    /// The URDF link the disturbance force acts on: `disturbance.link` when
    /// the scenario has a `[[disturbance.force]]` table, else `None`.
    pub fn disturbance_link(&self) -> Option<&str> {
        let d = &self.config.disturbance;
        d.link.as_deref().filter(|_| !d.force.is_empty())
    }

    /// The scenario's plant: its model, the force `f(t)` of
    /// [`Scenario::force`] (seed [`Scenario::seed`]) at
    /// [`Scenario::disturbance_link`], and its friction.
    pub fn plant(&self) -> crate::rigid_body::RigidBodyPlant {
        let link = self.disturbance_link().and_then(|l| self.model.link_id(l));
        crate::rigid_body::RigidBodyPlant::new(
            self.model_arc(),
            link,
            self.force(self.seed),
            self.friction.clone(),
        )
    }

    /// The external force `f(t)` with this scenario's settings and the given seed.
    pub fn force(&self, seed: u64) -> Force {
        let d = &self.config.disturbance;
        let mut axes: [SinusoidSum; 3] = Default::default();
        let mut noisy = [false; 3];
        for f in &d.force {
            axes[f.axis.index()] = SinusoidSum {
                offset: f.offset,
                terms: f.terms.clone(),
            };
            noisy[f.axis.index()] = f.noise;
        }
        Force::new(axes, noisy, d.noise_sigma, d.noise_shared, seed)
    }
}

/// The input scale of `network.input_normalisation`, length `4n`
/// (joint-major `[x1, x2, α, α̇]`): `L / r` with `L = max |level|` and the
/// ranges `r` of [`crate::config::NetworkConfig::input_normalisation`]:
/// `network.input_range` (validated: 4 or `4n` values > 0), else from
/// `k_a`, `k1` and the reference's analytic derivative bounds `Σ|a ω|`,
/// `Σ|a ω²|`.
fn input_scale(config: &ScenarioConfig, ka: &[f64], k1: &[f64]) -> Vec<f64> {
    let half = config
        .network
        .levels
        .as_ref()
        .map_or(1.0, |l| l.iter().fold(0.0_f64, |m, v| m.max(v.abs())));
    let per = control::INPUTS_PER_JOINT;
    if let Some(r) = &config.network.input_range {
        return (0..per * ka.len()).map(|j| half / r[j % r.len()]).collect();
    }
    let mut out = Vec::with_capacity(per * ka.len());
    for ((j, &ka), &k1) in config.reference.joints.iter().zip(ka).zip(k1) {
        let v = j
            .terms
            .iter()
            .map(|h| (h.amplitude * h.omega).abs())
            .sum::<f64>();
        let a = j
            .terms
            .iter()
            .map(|h| (h.amplitude * h.omega * h.omega).abs())
            .sum::<f64>();
        let rv = v + k1 * ka;
        let ra = a + k1 * rv;
        out.extend([half / ka, half / rv, half / rv, half / ra]);
    }
    out
}

/// `v` as TOML text (the source text of a scenario built from a value).
fn as_toml(v: &impl serde::Serialize, source_name: &str) -> Result<String, ScenarioError> {
    toml::to_string_pretty(v).map_err(|e| ScenarioError::BadValue {
        source_name: source_name.to_owned(),
        line: 0,
        col: 0,
        message: e.to_string(),
    })
}

/// The name of a scenario without `name`: the file stem, or the source name
/// (a path's stem when it is a path), made one safe path component
/// ([`crate::output::sanitise_component`]) if it is not one already.
fn default_name(source_path: Option<&Path>, source_name: &str) -> String {
    use crate::output::{check_component, sanitise_component};
    let safe = |s: &str| {
        if check_component(s).is_ok() {
            s.to_owned()
        } else {
            sanitise_component(s)
        }
    };
    if let Some(stem) = source_path.and_then(Path::file_stem) {
        return safe(&stem.to_string_lossy());
    }
    if check_component(source_name).is_ok() {
        return source_name.to_owned();
    }
    Path::new(source_name)
        .file_stem()
        .map_or_else(|| safe(source_name), |s| safe(&s.to_string_lossy()))
}

fn missing(source_name: &str, key: &str, message: &str) -> ScenarioError {
    ScenarioError::MissingField {
        source_name: source_name.to_owned(),
        key: key.to_owned(),
        line: 0,
        col: 0,
        message: message.to_owned(),
    }
}
