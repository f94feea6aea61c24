//! Typed errors: [`ScenarioError`] for everything a scenario file can get
//! wrong (reported at load time, before anything runs or is written), and
//! [`SimError`] for running and writing outputs.

use std::path::PathBuf;

/// `name:line:col`, or just `name` when the position is unknown (line 0: a
/// scenario built from a `toml::Value`, e.g. after `sweep --vary`).
fn at(name: &str, line: usize, col: usize) -> String {
    if line == 0 {
        name.to_owned()
    } else {
        format!("{name}:{line}:{col}")
    }
}

/// `'name' (index i)`, or `i` when the name is unknown.
fn joint_label(i: usize, name: Option<&str>) -> String {
    match name {
        Some(n) => format!("'{n}' (index {i})"),
        None => i.to_string(),
    }
}

/// A scenario that cannot be loaded or fails validation. Every variant names
/// the scenario (`source`: its path or the name given to
/// [`Scenario::from_toml_value`](crate::Scenario::from_toml_value)).
///
/// Messages are self-contained: a variant that wraps a lower-level error
/// (I/O, robot-model, control, nn) prints it as part of its own message and
/// does not also return it from `source()`, so `{:#}` chains (anyhow) print
/// each cause once.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The `[barrier]` bounds fail before the run (crossing, non-finite,
    /// the initial state or the reference outside), naming the joint by its
    /// URDF name and the time.
    #[error("{source_name}: [barrier] joint {joint_name}: {error}")]
    Barrier {
        /// Scenario path or name.
        source_name: String,
        /// The joint's URDF name.
        joint_name: String,
        /// control's error (joint index, time, values).
        error: control::BarrierError,
    },
    /// The scenario file could not be read.
    #[error("{source_name}: cannot read scenario: {error}")]
    Io {
        /// Scenario path.
        source_name: String,
        /// Underlying error.
        error: std::io::Error,
    },
    /// An input or a run's preallocated memory over its limit
    /// ([`crate::limits`]); checked before the input is held or the memory
    /// allocated.
    #[error("{source_name}: {what} is {bytes} bytes, over the limit of {limit} bytes")]
    TooLarge {
        /// Scenario path or name.
        source_name: String,
        /// What is too large (the file; the run's trace + Fig. 6 samples + step times).
        what: String,
        /// Its size in bytes (at least this much for a file read up to the
        /// limit; `u64::MAX` when the computation overflowed).
        bytes: u64,
        /// The limit (bytes).
        limit: u64,
    },
    /// TOML syntax error.
    #[error("{}: TOML syntax error: {message}", at(source_name, *line, *col))]
    Syntax {
        /// Scenario path or name.
        source_name: String,
        /// 1-based line (0 when unknown).
        line: usize,
        /// 1-based column (0 when unknown).
        col: usize,
        /// Parser message.
        message: String,
    },
    /// A key the scenario format does not know (`deny_unknown_fields`).
    #[error("{}: unknown key `{key}` ({message})", at(source_name, *line, *col))]
    UnknownKey {
        /// Scenario path or name.
        source_name: String,
        /// The offending key.
        key: String,
        /// 1-based line of the key (0 when parsed from a `toml::Value`).
        line: usize,
        /// 1-based column (0 when unknown).
        col: usize,
        /// The parser's message, which lists the expected keys.
        message: String,
    },
    /// A required key is absent.
    #[error("{}: missing key `{key}` ({message})", at(source_name, *line, *col))]
    MissingField {
        /// Scenario path or name.
        source_name: String,
        /// The missing key.
        key: String,
        /// 1-based line of the table that lacks it (0 when unknown).
        line: usize,
        /// 1-based column (0 when unknown).
        col: usize,
        /// The parser's message.
        message: String,
    },
    /// A value of the wrong type or shape (e.g. a string where a number belongs).
    #[error("{}: {message}", at(source_name, *line, *col))]
    BadValue {
        /// Scenario path or name.
        source_name: String,
        /// 1-based line (0 when unknown).
        line: usize,
        /// 1-based column (0 when unknown).
        col: usize,
        /// The parser's message.
        message: String,
    },
    /// A value that parses but is not allowed.
    #[error("{source_name}: `{field}` = {value}: {reason}")]
    Invalid {
        /// Scenario path or name.
        source_name: String,
        /// Dotted key path, e.g. `integrator.dt`.
        field: String,
        /// The value as written.
        value: String,
        /// Why it is rejected.
        reason: String,
    },
    /// A per-joint list whose length is not the model's number of joints.
    #[error("{source_name}: `{field}` has {got} entries, the model has {expected} joints")]
    Dimension {
        /// Scenario path or name.
        source_name: String,
        /// Dotted key path.
        field: String,
        /// The model's number of moving joints.
        expected: usize,
        /// Entries in the scenario.
        got: usize,
    },
    /// The robot's URDF file does not exist.
    #[error("{source_name}: `robot.urdf` = {path:?}: file not found")]
    UrdfNotFound {
        /// Scenario path or name.
        source_name: String,
        /// The resolved path (relative paths are taken from the scenario's directory).
        path: PathBuf,
    },
    /// The URDF exists but the model cannot be built from it.
    #[error("{source_name}: robot model: {error}")]
    Model {
        /// Scenario path or name.
        source_name: String,
        /// Underlying error (boxed: it is large).
        error: Box<robot_model::ModelError>,
    },
    /// Assumption 1 (eq. 6): the reference's analytic bound `k_c1` on
    /// `|x_d − c|` reaches `k_a`.
    #[error(
        "{source_name}: `reference` joint {}: bound |x_d − c| ≤ {kc1} (barrier centre c = {centre}) is not inside k_a = {ka} (Assumption 1, eq. 6): {error}",
        joint_label(*joint, joint_name.as_deref())
    )]
    ReferenceOutsideBarrier {
        /// Scenario path or name.
        source_name: String,
        /// 0-based joint index.
        joint: usize,
        /// The joint's name (model order), when the model is loaded.
        joint_name: Option<String>,
        /// `k_c1` of that joint (rad): the bound on `|x_d − c|`.
        kc1: f64,
        /// `k_a` of that joint (rad).
        ka: f64,
        /// Barrier centre `c` of that joint (rad; 0 unless centred).
        centre: f64,
        /// The control crate's verdict.
        error: Box<control::ConfigError>,
    },
    /// The initial position is not strictly inside the barrier,
    /// `|x1(0) − c| < k_a`.
    #[error(
        "{source_name}: `initial.x1` joint {} = {x1} is not inside c ± k_a = {centre} ± {ka}: {error}",
        joint_label(*joint, joint_name.as_deref())
    )]
    InitialOutsideBarrier {
        /// Scenario path or name.
        source_name: String,
        /// 0-based joint index.
        joint: usize,
        /// The joint's name (model order), when the model is loaded.
        joint_name: Option<String>,
        /// `x1(0)` of that joint (rad), joint coordinates (the control
        /// crate's verdict in `error` is about `x1(0) − c`).
        x1: f64,
        /// `k_a` of that joint (rad).
        ka: f64,
        /// Barrier centre `c` of that joint (rad; 0 unless centred).
        centre: f64,
        /// The control crate's verdict.
        error: Box<control::ConfigError>,
    },
    /// `k_a_from_urdf_limits = { centred = true }`: half the joint's range
    /// minus the margin is not a positive barrier.
    #[error(
        "{source_name}: `controller.k_a_from_urdf_limits` joint `{joint}`: range [{lower}, {upper}] rad, half-width − margin {margin} = k_a {ka} is not > 0"
    )]
    CentredBarrierEmpty {
        /// Scenario path or name.
        source_name: String,
        /// URDF joint name.
        joint: String,
        /// URDF lower limit (rad).
        lower: f64,
        /// URDF upper limit (rad).
        upper: f64,
        /// The scenario's margin (rad).
        margin: f64,
        /// `(upper − lower)/2 − margin` (rad).
        ka: f64,
    },
    /// The control crate rejects the controller configuration (gains, (57), (58), …).
    #[error(
        "{source_name}: controller configuration{}: {error}",
        joint.as_deref().map_or(String::new(), |j| format!(" (joint '{j}')"))
    )]
    Control {
        /// Scenario path or name.
        source_name: String,
        /// The name of the joint the error's index names (model order),
        /// when the model is loaded and the error is about one joint.
        joint: Option<String>,
        /// Underlying error.
        error: control::ConfigError,
    },
    /// `[controller] kind` names no law of the registry the scenario is
    /// validated with.
    #[error("{source_name}: `controller.kind` = {name:?}: unknown law; known laws: {}", known.join(", "))]
    UnknownLaw {
        /// Scenario path or name.
        source_name: String,
        /// The name given.
        name: String,
        /// The registered names.
        known: Vec<String>,
    },
    /// The nn crate rejects the network configuration (levels, width, size).
    #[error("{source_name}: network configuration: {error}")]
    Network {
        /// Scenario path or name.
        source_name: String,
        /// Underlying error.
        error: nn::NnError,
    },
}

impl From<fileio::Error> for SimError {
    /// The IO layer's write errors are this crate's [`SimError::Io`] and
    /// [`SimError::Output`], with the same messages.
    fn from(e: fileio::Error) -> Self {
        match e {
            fileio::Error::Io { path, error } => SimError::Io { path, error },
            fileio::Error::Output { path, reason } => SimError::Output { path, reason },
            other => SimError::Output {
                path: PathBuf::new(),
                reason: other.to_string(),
            },
        }
    }
}

/// Failure while running a scenario or writing its outputs.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
    /// The scenario is invalid (also returned by [`crate::simulate_file`]).
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// Writing an output file failed; no partially written file is left behind.
    #[error("cannot write {path:?}: {error}")]
    Io {
        /// File or directory concerned.
        path: PathBuf,
        /// Underlying error.
        error: std::io::Error,
    },
    /// [`Simulation::from_parts`](crate::Simulation::from_parts) was given
    /// parts of different sizes (e.g. a 2-DOF controller on a 3-DOF plant).
    #[error(
        "closed loop: {what} has length {got}, the plant has n = {n} joints (expected {expected})"
    )]
    Dimension {
        /// The part or field.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        got: usize,
        /// Plant DOF.
        n: usize,
    },
    /// [`Simulation::from_parts`](crate::Simulation::from_parts) was given
    /// an out-of-range option.
    #[error("closed loop: option `{what}` = {value}: {reason}")]
    Option {
        /// The option.
        what: &'static str,
        /// Its value.
        value: String,
        /// What it must be.
        reason: &'static str,
    },
    /// The output folder cannot be used (names no folder, is a file, is a
    /// foreign non-empty folder, is locked by another writer, …); reported
    /// before the run when checked by [`crate::output::StagedDir::begin`].
    #[error("output folder {path:?}: {reason}")]
    Output {
        /// The folder (or file) concerned.
        path: PathBuf,
        /// Why it cannot be used.
        reason: String,
    },
    /// Serialising metrics or the scenario copy failed.
    #[error("cannot serialise {what}: {message}")]
    Serialize {
        /// What was being serialised.
        what: &'static str,
        /// Serializer message.
        message: String,
    },
}
