//! The per-section validators of [`Scenario`](super::Scenario): one
//! function per section of the file (integrator, output, robot, reference,
//! initial state, gains, barrier, law keys, network, disturbance, the law
//! through the registry, the controller description), each reporting the
//! section path of the field and, for a per-joint value, the joint by name.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use control::registry::{LawArgs, LawInfo, LawParams, ParamValue};
use control::{AdaptScheme, LawSpec};
use nn::{ConstantRegressor, ConventionalRbf, Dcrbf, GridSpec};
use robot_model::{LoadOptions, Model, Payload};

use super::context::{Ctx, input_scale, missing};
use crate::build::{ControllerSpec, LawContext, Network, NetworkSpec, SimRegistry, param_value};
use crate::config::{ControllerKind, ControllerModel, NetworkKind, ScenarioConfig, Tau2Config};
use crate::error::ScenarioError;
use crate::reference::SinusoidReference;

/// The time grid of a run.
pub(super) struct Rates {
    pub(super) dt: f64,
    pub(super) controller_period: f64,
    pub(super) substeps: usize,
    pub(super) periods: usize,
}

/// `duration` and `[integrator]`: `dt`, the controller period (an integer
/// multiple of `dt`) and the number of periods.
pub(super) fn validate_integrator(
    cx: &Ctx<'_>,
    config: &ScenarioConfig,
) -> Result<Rates, ScenarioError> {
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
    Ok(Rates {
        dt,
        controller_period,
        substeps,
        periods,
    })
}

/// `[output]`: decimations ≥ 1, a finite metrics window with `t0 ≤ t1`.
pub(super) fn validate_output(
    cx: &Ctx<'_>,
    out: &crate::config::OutputConfig,
) -> Result<(), ScenarioError> {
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
    Ok(())
}

/// The loaded robot: its URDF path, the plant's model and the options of
/// the nominal model (without `robot.payloads`).
pub(super) struct Robot {
    pub(super) urdf_path: PathBuf,
    pub(super) model: Arc<Model>,
    pub(super) nominal_opts: LoadOptions,
}

/// `[robot]`: the URDF (relative to `base_dir`), locks, payloads, gravity;
/// the model must have a moving joint.
pub(super) fn validate_robot(
    cx: &Ctx<'_>,
    robot: &crate::config::RobotConfig,
    base_dir: &Path,
) -> Result<Robot, ScenarioError> {
    let urdf_path = {
        let p = PathBuf::from(&robot.urdf);
        if p.is_absolute() { p } else { base_dir.join(p) }
    };
    if !urdf_path.is_file() {
        return Err(ScenarioError::UrdfNotFound {
            source_name: cx.source.to_owned(),
            path: urdf_path,
        });
    }
    let mut opts = LoadOptions::default();
    for l in &robot.locks {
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
    for p in &robot.payloads {
        opts = opts.payload(Payload {
            link: p.link.clone(),
            mass: p.mass,
            com: p.com,
        });
    }
    if let Some(g) = robot.gravity {
        cx.finite("robot.gravity", &g)?;
        opts = opts.gravity(nalgebra::Vector3::new(g[0], g[1], g[2]));
        nominal_opts = nominal_opts.gravity(nalgebra::Vector3::new(g[0], g[1], g[2]));
    }
    let model = Arc::new(Model::from_urdf_file(&urdf_path, &opts).map_err(|e| cx.model_error(e))?);
    if model.nv() == 0 {
        return Err(cx.invalid("robot.urdf", &robot.urdf, "the model has no moving joint"));
    }
    // A singular M loads (with a warning, as in Pinocchio), but a run needs
    // M⁻¹: refuse it here, at q = 0, naming the joint (robot-model's check).
    robot_model::check_regular(&model, &vec![0.0; model.nv()]).map_err(|e| cx.model_error(e))?;
    Ok(Robot {
        urdf_path,
        model,
        nominal_opts,
    })
}

/// The memory the run will preallocate, before it is allocated.
pub(super) fn check_memory(
    cx: &Ctx<'_>,
    n: usize,
    periods: usize,
    out: &crate::config::OutputConfig,
) -> Result<(), ScenarioError> {
    let samples_stride = out
        .approximation_samples
        .then_some(out.approximation_stride);
    let bytes = crate::limits::run_memory_bytes(n, periods, out.trace_decimation, samples_stride)
        .unwrap_or(u64::MAX);
    if bytes > crate::limits::MAX_RUN_BYTES {
        return Err(ScenarioError::TooLarge {
            source_name: cx.source.to_owned(),
            what: format!(
                "the run's preallocated memory ({periods} controller periods, {n} joints: \
                 trace every {} samples{}, step times)",
                out.trace_decimation,
                samples_stride.map_or(String::new(), |s| format!(", Fig. 6 samples every {s}"))
            ),
            bytes,
            limit: crate::limits::MAX_RUN_BYTES,
        });
    }
    Ok(())
}

/// `[reference]`: one finite sinusoid sum per joint.
pub(super) fn validate_reference(
    cx: &Ctx<'_>,
    r: &crate::config::ReferenceConfig,
    n: usize,
) -> Result<SinusoidReference, ScenarioError> {
    cx.dim("reference.joints", n, r.joints.len())?;
    for (i, j) in r.joints.iter().enumerate() {
        if !j.is_finite() {
            return Err(cx.invalid_written(
                format!("reference.joints[{i}]"),
                j,
                cx.joint_reason(i, "every number must be finite"),
            ));
        }
    }
    Ok(SinusoidReference::new(r.joints.clone()))
}

/// `[initial]`: `x1(0)` and `x2(0)` (default zeros), one finite value per
/// joint; returns `x2(0)`.
pub(super) fn validate_initial(
    cx: &Ctx<'_>,
    init: &crate::config::InitialConfig,
    n: usize,
) -> Result<Vec<f64>, ScenarioError> {
    cx.joint_values("initial.x1", &init.x1, n)?;
    match &init.x2 {
        Some(v) => {
            cx.joint_values("initial.x2", v, n)?;
            Ok(v.clone())
        }
        None => Ok(vec![0.0; n]),
    }
}

/// `[controller] k1`, `k2` as the law needs them (required and one finite
/// value per joint for a backstepping law, absent otherwise), `kp`, `kd`
/// and `model` only for a law that takes them, and no network for a law
/// without one.
pub(super) fn validate_gains(
    cx: &Ctx<'_>,
    c: &crate::config::ControllerConfig,
    info: &LawInfo,
    network: NetworkKind,
    n: usize,
) -> Result<(), ScenarioError> {
    let gains = [("controller.k1", &c.k1), ("controller.k2", &c.k2)];
    if info.uses_gains {
        for (f, v) in gains {
            if v.is_empty() {
                return Err(missing(
                    cx.source,
                    &f["controller.".len()..],
                    "[controller] needs `k1` and `k2`",
                ));
            }
            cx.joint_values(f, v, n)?;
        }
    } else {
        for (f, v) in gains {
            if !v.is_empty() {
                return Err(cx.invalid_written(
                    f,
                    v,
                    format!("not used by kind = {:?} (give `kp` and `kd`)", info.name),
                ));
            }
        }
    }
    let takes = |k: &str| info.keys.iter().any(|d| d == k);
    for (f, v) in [("controller.kp", &c.kp), ("controller.kd", &c.kd)] {
        if v.is_some() && !takes(&f["controller.".len()..]) {
            return Err(cx.invalid_written(f, v, "only used by the model-based kinds"));
        }
    }
    if c.model != ControllerModel::Plant && !takes("model") {
        return Err(cx.invalid_written(
            "controller.model",
            &c.model,
            "only used by the model-based kinds",
        ));
    }
    if !info.uses_network && network != NetworkKind::None {
        return Err(cx.invalid_written(
            "network.kind",
            &network,
            format!("kind = {:?} has no network: use kind = \"none\"", info.name),
        ));
    }
    Ok(())
}

/// `[controller] k_a` with `barrier_centre`, or `k_a_from_urdf_limits`:
/// the barrier `k_a` and its centre `c` per joint.
pub(super) fn validate_barrier(
    cx: &Ctx<'_>,
    c: &crate::config::ControllerConfig,
    model: &Model,
) -> Result<(Vec<f64>, Vec<f64>), ScenarioError> {
    let n = model.nv();
    if c.barrier_centre.is_some() && c.k_a.is_none() {
        return Err(cx.invalid_written(
            "controller.barrier_centre",
            &c.barrier_centre,
            "goes with an explicit `k_a`; with `k_a_from_urdf_limits` use `centred = true`",
        ));
    }
    match (&c.k_a, &c.k_a_from_urdf_limits) {
        (Some(ka), None) => {
            cx.joint_values("controller.k_a", ka, n)?;
            let centre = match &c.barrier_centre {
                Some(cen) => {
                    cx.joint_values("controller.barrier_centre", cen, n)?;
                    cen.clone()
                }
                None => vec![0.0; n],
            };
            Ok((ka.clone(), centre))
        }
        (None, Some(lim)) => ka_from_limits(cx, lim, model),
        (Some(_), Some(_)) => Err(cx.invalid(
            "controller.k_a",
            "both",
            "give either `k_a` or `k_a_from_urdf_limits`, not both",
        )),
        (None, None) => Err(missing(
            cx.source,
            "k_a",
            "[controller] needs `k_a` or `k_a_from_urdf_limits`",
        )),
    }
}

/// `[controller.k_a_from_urdf_limits]`: `k_a` and `c` per joint from the
/// URDF position limits, about 0 or centred on the range, less the margin.
pub(super) fn ka_from_limits(
    cx: &Ctx<'_>,
    lim: &crate::config::KaFromLimits,
    model: &Model,
) -> Result<(Vec<f64>, Vec<f64>), ScenarioError> {
    if !(lim.margin.is_finite() && lim.margin >= 0.0) {
        return Err(cx.invalid(
            "controller.k_a_from_urdf_limits.margin",
            lim.margin,
            "must be finite and ≥ 0 rad",
        ));
    }
    let mut ka = Vec::with_capacity(model.nv());
    let mut centre = Vec::with_capacity(model.nv());
    for j in model.joints() {
        let field = format!("controller.k_a_from_urdf_limits (joint `{}`)", j.name);
        let Some((lo, hi)) = j.limits.position else {
            return Err(cx.no_position_limits(field, j.kind));
        };
        if lim.centred {
            let v = 0.5 * (hi - lo) - lim.margin;
            if !(v > 0.0 && v.is_finite()) {
                return Err(ScenarioError::CentredBarrierEmpty {
                    source_name: cx.source.to_owned(),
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
    Ok((ka, centre))
}

/// Assumption 1 and the initial state, in the controller's coordinates:
/// `|x_d − c| ≤ k_c1 < k_a` with `k_c1,i = |offset_i − c_i| + Σ|a|`
/// (exactly `reference.bound()` for `c = 0`) and `|x1(0) − c| < k_a`;
/// returns `k_c1`.
pub(super) fn validate_barrier_reach(
    cx: &Ctx<'_>,
    config: &ScenarioConfig,
    reference: &SinusoidReference,
    ka: &[f64],
    centre: &[f64],
) -> Result<Vec<f64>, ScenarioError> {
    let kc1 = reference.bound_about(centre);
    if let Err(error) = control::check_assumption1(ka, &kc1) {
        let joint = match &error {
            control::ConfigError::Assumption1 { joint, .. } => *joint,
            control::ConfigError::NotPositive { joint, .. } => *joint,
            _ => 0,
        };
        return Err(ScenarioError::ReferenceOutsideBarrier {
            source_name: cx.source.to_owned(),
            joint,
            joint_name: cx.joints.get(joint).cloned(),
            kc1: kc1[joint],
            ka: ka[joint],
            centre: centre[joint],
            error: Box::new(error),
        });
    }
    let x1 = &config.initial.x1;
    let x1_rel: Vec<f64> = x1.iter().zip(centre).map(|(x, c)| x - c).collect();
    if let Err(error) = control::check_initial_state(&x1_rel, ka) {
        let joint = match &error {
            control::ConfigError::InitialStateOutsideBarrier { joint, .. } => *joint,
            _ => 0,
        };
        return Err(ScenarioError::InitialOutsideBarrier {
            source_name: cx.source.to_owned(),
            joint,
            joint_name: cx.joints.get(joint).cloned(),
            x1: x1[joint],
            ka: ka[joint],
            centre: centre[joint],
            error: Box::new(error),
        });
    }
    Ok(kc1)
}

/// The built-in laws' own keys checked in sim's terms: `k_b` (log-BLF; one
/// finite value per joint, default `k_a − k_c1`; returned) and
/// `tau2_z_threshold` (finite, ≥ 0).
pub(super) fn validate_law_keys(
    cx: &Ctx<'_>,
    c: &crate::config::ControllerConfig,
    n: usize,
    ka: &[f64],
    kc1: &[f64],
) -> Result<Vec<f64>, ScenarioError> {
    let kb = match &c.k_b {
        Some(kb) => {
            cx.joint_values("controller.k_b", kb, n)?;
            kb.clone()
        }
        None => ka.iter().zip(kc1).map(|(a, c)| a - c).collect(),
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
    Ok(kb)
}

/// The network's levels (rad, rad/s, …), width `Δ`, and `Q_γ`, `θ_γ` per joint.
pub(super) type NetworkGains = (Vec<f64>, f64, Vec<f64>, Vec<f64>);

/// `[network]` unless `kind = "none"`: levels, width, `q`, `theta`
/// (scalar or per joint) and a finite initial weight.
pub(super) fn validate_network(
    cx: &Ctx<'_>,
    nw: &crate::config::NetworkConfig,
    n: usize,
) -> Result<Option<NetworkGains>, ScenarioError> {
    if let Some(t) = nw.target_norm2.filter(|_| nw.kind != NetworkKind::Constant) {
        return Err(cx.invalid(
            "network.target_norm2",
            t,
            "only used by kind = \"constant\"",
        ));
    }
    if nw.kind == NetworkKind::None {
        return Ok(None);
    }
    let need = |key: &str, what: &str| {
        missing(
            cx.source,
            key,
            &format!("[network] needs `{key}`{what} unless kind = \"none\""),
        )
    };
    let levels = nw.levels.as_ref().ok_or_else(|| need("levels", ""))?;
    if levels.is_empty() {
        return Err(cx.invalid("network.levels", levels, "needs at least one level"));
    }
    cx.finite("network.levels", levels)?;
    let width = nw.width.ok_or_else(|| need("width", " (Δ)"))?;
    if !(width.is_finite() && width > 0.0) {
        return Err(cx.invalid("network.width", width, "must be finite and > 0"));
    }
    let q = nw.q.as_ref().ok_or_else(|| need("q", " (Q_γ)"))?;
    let theta = nw.theta.as_ref().ok_or_else(|| need("theta", " (θ_γ)"))?;
    if !nw.initial_weight.is_finite() {
        return Err(cx.invalid(
            "network.initial_weight",
            nw.initial_weight,
            "must be finite",
        ));
    }
    Ok(Some((
        levels.clone(),
        width,
        cx.per_joint("network.q", q, n)?,
        cx.per_joint("network.theta", theta, n)?,
    )))
}

/// The network structure (built and checked by nn; no weights) with its gains.
pub(super) fn network_structure(
    cx: &Ctx<'_>,
    nw: &crate::config::NetworkConfig,
    n: usize,
    gains: Option<NetworkGains>,
) -> Result<Option<NetworkSpec>, ScenarioError> {
    let Some((levels, width, q, theta)) = gains else {
        return Ok(None);
    };
    let net_err = |error| ScenarioError::Network {
        source_name: cx.source.to_owned(),
        error,
    };
    let grid = GridSpec::uniform(control::INPUTS_PER_JOINT, &levels, width);
    let network = match nw.kind {
        NetworkKind::Rbf => Network::Rbf(ConventionalRbf::new(n, &grid).map_err(net_err)?),
        // the DCRBF of the grid gives N and the default ‖s₀‖² (nn checks it)
        NetworkKind::Constant => Network::Constant(
            ConstantRegressor::for_grid(n, &grid, nw.normalise, nw.target_norm2)
                .map_err(net_err)?,
        ),
        _ => Network::Dcrbf(Dcrbf::new(n, &grid, nw.normalise).map_err(net_err)?),
    };
    Ok(Some(NetworkSpec {
        network,
        q,
        theta,
        initial_weight: nw.initial_weight,
    }))
}

/// `network.input_range`: only with `input_normalisation`, 4 or `4n`
/// values, each finite and > 0.
pub(super) fn validate_input_range(
    cx: &Ctx<'_>,
    nw: &crate::config::NetworkConfig,
    n: usize,
) -> Result<(), ScenarioError> {
    let Some(r) = &nw.input_range else {
        return Ok(());
    };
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
            source_name: cx.source.to_owned(),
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
    Ok(())
}

/// The controller description; every control / nn configuration error
/// surfaces now (the law's factory, nn's network checks, control's
/// `ControllerSpec::check`), without allocating the weights.
pub(super) fn controller_spec(
    cx: &Ctx<'_>,
    config: &ScenarioConfig,
    laws: &SimRegistry,
    robot: &Robot,
    (ka, kc1, centre): (&[f64], &[f64], &[f64]),
    network_gains: Option<NetworkGains>,
) -> Result<ControllerSpec, ScenarioError> {
    let (c, nw, n) = (&config.controller, &config.network, ka.len());
    let network = network_structure(cx, nw, n, network_gains)?;
    let law = resolve_law(cx, laws, c, robot, (ka, kc1, centre))?;
    validate_input_range(cx, nw, n)?;
    let input_scale = if nw.input_normalisation && network.is_some() {
        input_scale(config, ka, &c.k1)
    } else {
        Vec::new()
    };
    let controller = ControllerSpec {
        law,
        k1: c.k1.clone(),
        k2: c.k2.clone(),
        ka: ka.to_vec(),
        layout: nw.input_layout,
        input_scale,
        network,
        adapt_scheme: AdaptScheme::ExactZoh,
    };
    controller
        .check()
        .map_err(|error| cx.control_error(error))?;
    Ok(controller)
}

/// The law of `[controller] kind` through the registry: the typed keys of
/// the built-in laws (`k_b`, `tau2`, `tau2_z_threshold` for a law that
/// takes them, `kp`, `kd`, `model`) and `[controller.params]` go to the
/// law's factory; the model-based laws get the plant's (or the nominal)
/// model and the barrier centre.
pub(super) fn resolve_law(
    cx: &Ctx<'_>,
    laws: &SimRegistry,
    c: &crate::config::ControllerConfig,
    robot: &Robot,
    (ka, kc1, centre): (&[f64], &[f64], &[f64]),
) -> Result<LawSpec, ScenarioError> {
    let name = c.kind.name();
    let info = laws.lookup(name).map_err(|e| cx.law_error(e, &c.params))?;
    let takes = |k: &str| info.keys.iter().any(|d| d == k);
    let mut p = LawParams::new(name);
    let list = |v: &Vec<f64>| ParamValue::Numbers(v.clone());
    for (key, v) in [("k_b", &c.k_b), ("kp", &c.kp), ("kd", &c.kd)] {
        if let Some(v) = v {
            p.insert(key, list(v));
        }
    }
    if takes("tau2") {
        let kind = match c.tau2 {
            Tau2Config::MoorePenrose => "moore_penrose",
            Tau2Config::Smooth => "smooth",
        };
        p.insert("tau2", ParamValue::Text(kind.into()));
        if let Some(t) = c.tau2_z_threshold {
            p.insert("tau2_z_threshold", ParamValue::Number(t));
        }
    }
    let nominal = c.model == ControllerModel::Nominal;
    if nominal {
        p.insert("model", ParamValue::Text("nominal".into()));
    }
    for (key, v) in &c.params {
        if p.keys().any(|k| k == key) || BUILT_IN_KEYS.contains(&key.as_str()) {
            return Err(cx.invalid(
                format!("controller.params.{key}"),
                v,
                format!("give `{key}` in [controller] itself"),
            ));
        }
        p.insert(
            key,
            param_value(v).ok_or_else(|| {
                cx.invalid(
                    format!("controller.params.{key}"),
                    v,
                    "must be a boolean, a number, a list of numbers or a string",
                )
            })?,
        );
    }
    let nominal = if nominal && takes("model") {
        Some(Arc::new(
            Model::from_urdf_file(&robot.urdf_path, &robot.nominal_opts)
                .map_err(|e| cx.model_error(e))?,
        ))
    } else {
        None
    };
    let context = LawContext {
        plant: Arc::clone(&robot.model),
        nominal,
        centre: centre.to_vec(),
    };
    let args = LawArgs {
        n: ka.len(),
        ka,
        kc1,
        context: &context,
    };
    laws.resolve(name, &args, p)
        .map_err(|e| cx.law_error(e, &c.params))
}

/// The keys of `[controller]` itself (not to be repeated in `[controller.params]`).
const BUILT_IN_KEYS: &[&str] = &[
    "kind",
    "k1",
    "k2",
    "kp",
    "kd",
    "model",
    "k_a",
    "k_a_from_urdf_limits",
    "barrier_centre",
    "k_b",
    "tau2",
    "tau2_z_threshold",
];
