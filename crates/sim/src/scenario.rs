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

use robot_model::Model;

use crate::build::{ControllerSpec, SimRegistry};
use crate::config::ScenarioConfig;
use crate::disturbance::Friction;
use crate::error::ScenarioError;
use crate::reference::SinusoidReference;

mod context;
mod devices;
mod disturbance;
mod moving;
mod sections;
use context::Ctx;
pub(crate) use context::name_joints;
pub use devices::{MAX_COUNTS_PER_REV, MAX_TIME_CONSTANT, MAX_TORQUE_LIMIT, MAX_TORQUE_RATE};
use disturbance::{validate_disturbance, validate_pulses};
use sections::{
    check_memory, controller_spec, validate_barrier, validate_barrier_reach, validate_gains,
    validate_initial, validate_integrator, validate_law_keys, validate_network, validate_output,
    validate_reference, validate_robot,
};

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
    /// The validated `[[disturbance.pulse]]` list.
    pulses: Vec<crate::disturbance::TorquePulse>,
    controller: ControllerSpec,
    dt: f64,
    controller_period: f64,
    substeps: usize,
    periods: usize,
    actuator: Option<crate::actuator::ActuatorSpec>,
    sensing: Option<crate::sensing::SensingSpec>,
    moving_barrier: Option<crate::barrier::MovingBarrierSpec>,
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
    classify_at(e, text, source_name, true)
}

/// Keys the scenario format renamed, `(current, old)` dotted paths; the old
/// names are still accepted (serde aliases in [`crate::config`]).
const RENAMED: &[(&str, &str)] = &[
    ("output.approximation_samples", "output.fig6_samples"),
    ("output.approximation_stride", "output.fig6_stride"),
];

/// Whether the dotted `path` is a key of `table`.
fn has_key(table: &toml::Table, path: &str) -> bool {
    let mut t = table;
    let mut parts = path.split('.').peekable();
    while let Some(p) = parts.next() {
        match t.get(p) {
            Some(_) if parts.peek().is_none() => return true,
            Some(toml::Value::Table(sub)) => t = sub,
            _ => return false,
        }
    }
    false
}

/// `e` with a renamed key named as the user wrote it: an `Invalid` error
/// on `output.approximation_stride` of a scenario that wrote the old
/// `output.fig6_stride` names `output.fig6_stride`, and its reason says
/// what the key is called now.
fn as_written(mut e: ScenarioError, table: &toml::Table) -> ScenarioError {
    if let ScenarioError::Invalid { field, reason, .. } = &mut e {
        for (new, old) in RENAMED {
            if field == new && has_key(table, old) && !has_key(table, new) {
                *field = (*old).to_owned();
                reason.push_str(&format!(" (`{old}` is the old name of `{new}`)"));
                break;
            }
        }
    }
    e
}

/// The dotted key (`controller.k1`) whose value starts on the line of byte
/// `offset` in the TOML `text`: the key before that line's `=`, under the
/// last `[table]` header above it. `None` where the line holds no `key =`.
pub(crate) fn key_path_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let start = text[..offset].rfind('\n').map_or(0, |p| p + 1);
    let line = &text[start..];
    let line = &line[..line.find('\n').unwrap_or(line.len())];
    let key = line.split_once('=')?.0.trim();
    if key.is_empty() || key.starts_with('[') {
        return None;
    }
    let header = text[..start].lines().rev().find_map(|l| {
        let l = l.trim();
        l.starts_with('[').then(|| {
            l.trim_start_matches('[')
                .trim_end_matches(']')
                .trim()
                .to_owned()
        })
    });
    Some(match header {
        Some(h) if !h.is_empty() => format!("{h}.{key}"),
        _ => key.to_owned(),
    })
}

/// As [`classify`]; a value of the wrong type is named by its key path
/// (found in `text`), and `lines` says whether `text` is the user's (its
/// line and column are shown) or generated from a value (they are not).
fn classify_at(
    e: &toml::de::Error,
    text: Option<&str>,
    source_name: &str,
    lines: bool,
) -> ScenarioError {
    let mut message = e.message().trim().to_owned();
    let (line, col) = match (text, e.span()) {
        (Some(t), Some(span)) if lines => line_col(t, span.start),
        _ => (0, 0),
    };
    if let (Some(t), Some(span)) = (text, e.span())
        && !message.contains("field `")
        && let Some(key) = key_path_at(t, span.start)
    {
        message = format!("`{key}`: {message}");
    }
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

impl Scenario {
    /// Reads, parses and validates a scenario file. Relative paths inside
    /// (the URDF) are taken from the file's directory.
    ///
    /// # Errors
    /// [`ScenarioError`]: unknown keys and missing keys name the key and its
    /// `line:col`; every other variant names the field and value.
    pub fn from_file(path: &Path) -> Result<Scenario, ScenarioError> {
        Self::from_file_with_laws(path, &crate::build::registry())
    }

    /// As [`Scenario::from_file`], resolving `[controller] kind` through
    /// `laws` (e.g. [`crate::build::registry`] with a crate's own laws
    /// registered).
    ///
    /// # Errors
    /// As [`Scenario::from_file`]; an unregistered kind is
    /// [`ScenarioError::UnknownLaw`] listing the registered names.
    pub fn from_file_with_laws(path: &Path, laws: &SimRegistry) -> Result<Scenario, ScenarioError> {
        let source_name = path.display().to_string();
        let text = crate::limits::read_scenario_text(path, crate::limits::MAX_SCENARIO_BYTES)?;
        Self::from_toml_str_with_laws(
            &text,
            path.parent().unwrap_or(Path::new(".")),
            &source_name,
            Some(path),
            laws,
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
        let laws = crate::build::registry();
        Self::from_toml_str_with_laws(text, base_dir, source_name, source_path, &laws)
    }

    /// As [`Scenario::from_toml_str`], with the law registry `laws`.
    ///
    /// # Errors
    /// As [`Scenario::from_file_with_laws`].
    pub fn from_toml_str_with_laws(
        text: &str,
        base_dir: &Path,
        source_name: &str,
        source_path: Option<&Path>,
        laws: &SimRegistry,
    ) -> Result<Scenario, ScenarioError> {
        crate::limits::check_size(
            source_name,
            "scenario text",
            text.len(),
            crate::limits::MAX_SCENARIO_BYTES,
        )?;
        let table = match text.parse::<toml::Table>() {
            Ok(t) => t,
            Err(e) => {
                let (line, col) = e.span().map_or((0, 0), |s| line_col(text, s.start));
                return Err(ScenarioError::Syntax {
                    source_name: source_name.to_owned(),
                    line,
                    col,
                    message: e.message().trim().to_owned(),
                });
            }
        };
        let config: ScenarioConfig =
            toml::from_str(text).map_err(|e| classify(&e, Some(text), source_name))?;
        Self::validate(
            config,
            text.to_owned(),
            base_dir,
            source_name,
            source_path,
            laws,
        )
        .map_err(|e| as_written(e, &table))
    }

    /// Builds a scenario from an already parsed TOML value (e.g. a file whose
    /// keys a sweep has overridden, or a Python dict). Errors carry no line
    /// numbers (a `toml::Value` has no spans) but still name the key: an
    /// unknown or missing key by its name, a value of the wrong type by its
    /// dotted path (`` `controller.k1`: invalid type … ``).
    ///
    /// # Errors
    /// As [`Scenario::from_file`].
    pub fn from_toml_value(
        v: toml::Value,
        base_dir: &Path,
        source_name: &str,
    ) -> Result<Scenario, ScenarioError> {
        let text = as_toml(&v, source_name)?;
        let table = v.as_table().cloned().unwrap_or_default();
        let config: ScenarioConfig = v.try_into().map_err(|e| {
            // the value has no spans: the same error from its TOML text has
            // one, which names the key (under the name the user wrote)
            match toml::from_str::<ScenarioConfig>(&text) {
                Err(e2) => classify_at(&e2, Some(&text), source_name, false),
                Ok(_) => classify(&e, None, source_name),
            }
        })?;
        let laws = crate::build::registry();
        Self::validate(config, text, base_dir, source_name, None, &laws)
            .map_err(|e| as_written(e, &table))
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
        Self::from_config_with_laws(config, base_dir, source_name, &crate::build::registry())
    }

    /// As [`Scenario::from_config`], with the law registry `laws`.
    ///
    /// # Errors
    /// As [`Scenario::from_config`].
    pub fn from_config_with_laws(
        config: ScenarioConfig,
        base_dir: &Path,
        source_name: &str,
        laws: &SimRegistry,
    ) -> Result<Scenario, ScenarioError> {
        let text = as_toml(&config, source_name)?;
        Self::validate(config, text, base_dir, source_name, None, laws)
    }

    /// Validates `config`; an error that names a joint by index names it
    /// by its URDF name too ([`name_joints`]), for a file as for a dict.
    fn validate(
        config: ScenarioConfig,
        source_text: String,
        base_dir: &Path,
        source_name: &str,
        source_path: Option<&Path>,
        laws: &SimRegistry,
    ) -> Result<Scenario, ScenarioError> {
        let mut joints = Vec::new();
        let robot_config = config.robot.clone();
        Self::validate_named(
            config,
            source_text,
            base_dir,
            source_name,
            source_path,
            laws,
            &mut joints,
        )
        .map_err(|e| {
            if joints.is_empty() {
                // an error before the model loaded (the ranges of every
                // number): the joint names come from the robot if it loads
                let cx = Ctx {
                    source: source_name,
                    joints: Vec::new(),
                };
                if let Ok(robot) = validate_robot(&cx, &robot_config, base_dir) {
                    joints = robot.model.joint_names().map(str::to_owned).collect();
                }
            }
            name_joints(e, &joints)
        })
    }

    /// [`validate`](Self::validate) proper; `joints` receives the model's
    /// joint names once the model is loaded.
    fn validate_named(
        config: ScenarioConfig,
        source_text: String,
        base_dir: &Path,
        source_name: &str,
        source_path: Option<&Path>,
        laws: &SimRegistry,
        joints: &mut Vec<String>,
    ) -> Result<Scenario, ScenarioError> {
        let mut cx = Ctx {
            source: source_name,
            joints: Vec::new(),
        };
        let rates = validate_integrator(&cx, &config)?;
        validate_output(&cx, &config.output)?;
        // Ranges of every number, the name, dt ≤ controller period ≤ duration.
        crate::limits::check_ranges(&config, source_name)?;
        let robot = validate_robot(&cx, &config.robot, base_dir)?;
        let model = Arc::clone(&robot.model);
        let n = model.nv();
        cx.joints = model.joint_names().map(str::to_owned).collect();
        joints.clone_from(&cx.joints);
        check_memory(&cx, n, rates.periods, &config.output)?;
        devices::check_device_memory(&cx, &config, n, rates.periods)?;
        let reference = validate_reference(&cx, &config.reference, n)?;
        let x2_0 = validate_initial(&cx, &config.initial, n)?;
        let c = &config.controller;
        let info = laws
            .lookup(c.kind.name())
            .map_err(|e| cx.law_error(e, &c.params))?;
        validate_gains(&cx, c, info, config.network.kind, n)?;
        let (ka, centre) = validate_barrier(&cx, c, &model)?;
        let kc1 = validate_barrier_reach(&cx, &config, &reference, &ka, &centre)?;
        let kb = validate_law_keys(&cx, c, n, &ka, &kc1)?;
        let network_gains = validate_network(&cx, &config.network, n)?;
        let friction = validate_disturbance(&cx, &config.disturbance, &model, n)?;
        let pulses = validate_pulses(&cx, &config.disturbance.pulse, n)?;
        let actuator = config
            .actuator
            .as_ref()
            .map(|a| devices::validate_actuator(&cx, a, &model, n))
            .transpose()?;
        let sensing = config
            .sensing
            .as_ref()
            .map(|s| devices::validate_sensing(&cx, s, n))
            .transpose()?;

        let barrier = (ka.as_slice(), kc1.as_slice(), centre.as_slice());
        let mut controller = controller_spec(&cx, &config, laws, &robot, barrier, network_gains)?;
        let moving_barrier = match &config.barrier {
            None => None,
            Some(b) => Some(moving::moving_barrier(
                &cx,
                b,
                &mut controller,
                (&ka, &centre),
                (&reference, &config.initial.x1),
                (rates.controller_period, rates.periods),
            )?),
        };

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
            urdf_path: robot.urdf_path,
            model,
            ka,
            centre,
            kc1,
            kb,
            reference,
            x2_0,
            friction,
            pulses,
            controller,
            dt: rates.dt,
            controller_period: rates.controller_period,
            substeps: rates.substeps,
            periods: rates.periods,
            actuator,
            sensing,
            moving_barrier,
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
    /// The scenario with joint `joint`'s bounds given by `profile` (absolute
    /// joint coordinates, or the error with `on = "error"`), e.g. a Python
    /// callable: the `[barrier]` section must exist (it gives the form);
    /// the bounds are checked on the sample grid again, as at load.
    ///
    /// # Errors
    /// [`ScenarioError::Invalid`] naming `barrier` (no section) or the
    /// joint (unknown name); [`ScenarioError::Barrier`] as at load (a
    /// user function's error message included).
    pub fn with_barrier_profile(
        mut self,
        joint: &str,
        profile: control::barrier::Profile,
    ) -> Result<Scenario, ScenarioError> {
        let names = self.joint_names();
        let run = moving::Run {
            source: &self.source_name,
            names: &names,
            centre: &self.centre,
            reference: &self.reference,
            x1_0: &self.x1_0,
            period: self.controller_period,
            periods: self.periods,
        };
        let spec = self.moving_barrier.as_mut();
        moving::replace_profile(&run, spec, &mut self.controller, joint, profile)?;
        Ok(self)
    }

    /// The validated `[barrier]` (moving bounds and form), if the scenario has one.
    pub fn moving_barrier(&self) -> Option<&crate::barrier::MovingBarrierSpec> {
        self.moving_barrier.as_ref()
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

    /// The validated `[actuator]`, if the scenario has one.
    pub fn actuator(&self) -> Option<&crate::actuator::ActuatorSpec> {
        self.actuator.as_ref()
    }

    /// The validated `[sensing]`, if the scenario has one.
    pub fn sensing(&self) -> Option<&crate::sensing::SensingSpec> {
        self.sensing.as_ref()
    }

    /// The URDF's velocity limit per joint (rad/s or m/s; `None` where the
    /// URDF gives none), model order: what the metrics' velocity-limit
    /// exceedances count against.
    pub fn velocity_limits(&self) -> Vec<Option<f64>> {
        self.model
            .joints()
            .iter()
            .map(|j| j.limits.velocity.filter(|v| v.is_finite() && *v > 0.0))
            .collect()
    }

    /// The URDF's effort limit per joint (N·m or N; `None` where the URDF
    /// gives none), model order.
    pub fn effort_limits(&self) -> Vec<Option<f64>> {
        self.model
            .joints()
            .iter()
            .map(|j| j.limits.effort.filter(|v| v.is_finite() && *v > 0.0))
            .collect()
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

    /// The external force `f(t)` with this scenario's settings and the given
    /// seed, carrying its joint-torque pulses ([`Scenario::pulses`]).
    pub fn force(&self, seed: u64) -> crate::disturbance::Force {
        disturbance::force(&self.config.disturbance, &self.pulses, seed)
    }

    /// The validated `[[disturbance.pulse]]` list (empty: none), torques
    /// one per joint (N·m), in file order.
    pub fn pulses(&self) -> &[crate::disturbance::TorquePulse] {
        &self.pulses
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_path_is_found_under_its_table() {
        let text = "name = \"x\"\n[controller]\nk1 = [1.0, \"x\"]\n\n[robot]\nurdf = 3\n";
        let at = |needle: &str| key_path_at(text, text.find(needle).unwrap());
        assert_eq!(at("\"x\"]").as_deref(), Some("controller.k1"));
        assert_eq!(at("3\n").as_deref(), Some("robot.urdf"));
        assert_eq!(at("\"x\"\n").as_deref(), Some("name"));
        assert_eq!(at("[robot]"), None);
    }

    #[test]
    fn a_dict_value_of_the_wrong_type_is_named_by_its_key_written_as_given() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../models/xia2019-2link/paper-dcrbf.toml");
        let mut t: toml::Table = std::fs::read_to_string(&path).unwrap().parse().unwrap();
        let ctl = t
            .get_mut("controller")
            .and_then(toml::Value::as_table_mut)
            .unwrap();
        ctl.insert("k1".into(), toml::Value::String("x".into()));
        let dir = path.parent().unwrap();
        let e = Scenario::from_toml_value(t.into(), dir, "<dict>").unwrap_err();
        let msg = e.to_string();
        assert!(
            matches!(e, ScenarioError::BadValue { line: 0, .. }),
            "{e:?}"
        );
        assert!(
            msg.contains("`controller.k1`") && msg.contains("invalid type"),
            "{msg}"
        );
    }

    #[test]
    fn a_renamed_key_is_reported_under_the_name_written() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../models/xia2019-2link/paper-dcrbf.toml");
        // the paper's file still writes the old names
        let text = std::fs::read_to_string(&path).unwrap().replacen(
            "fig6_stride = 10",
            "fig6_stride = 0",
            1,
        );
        assert!(text.contains("fig6_stride = 0") && !text.contains("approximation_stride"));
        let dir = path.parent().unwrap();
        for r in [
            Scenario::from_toml_str(&text, dir, "s.toml", None),
            Scenario::from_toml_value(toml::Value::Table(text.parse().unwrap()), dir, "<dict>"),
        ] {
            match r {
                Err(ScenarioError::Invalid { field, reason, .. }) => {
                    assert_eq!(field, "output.fig6_stride");
                    assert!(
                        reason.contains("old name of `output.approximation_stride`"),
                        "{reason}"
                    );
                }
                other => panic!("{other:?}"),
            }
        }
    }
}
