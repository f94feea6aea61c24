//! The scenario file format, as parsed (serde, `deny_unknown_fields`
//! everywhere). Units: SI (rad, rad/s, N, N·m, kg, m, s). The format is
//! documented key by key in `docs/scenario-format.md`; validation against
//! the robot model lives in [`crate::scenario`].

use serde::{Deserialize, Serialize};

use crate::reference::SinusoidSum;

/// A top-level scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioConfig {
    /// Short name (used in reports); default: the file stem.
    #[serde(default)]
    pub name: Option<String>,
    /// Free text.
    #[serde(default)]
    pub description: Option<String>,
    /// Simulated time `T` (s), > 0.
    pub duration: f64,
    /// Seed of the noise generator (ChaCha8).
    pub seed: u64,
    /// The robot.
    pub robot: RobotConfig,
    /// The reference `x_d(t)`.
    pub reference: ReferenceConfig,
    /// The initial state.
    pub initial: InitialConfig,
    /// Controller law and gains.
    pub controller: ControllerConfig,
    /// The adaptive network (`kind = "none"` switches it off).
    pub network: NetworkConfig,
    /// External force `f(t)`, friction; default none.
    #[serde(default)]
    pub disturbance: DisturbanceConfig,
    /// Plant step, controller rate, weight scheme; defaults as documented.
    #[serde(default)]
    pub integrator: IntegratorConfig,
    /// Trace decimation, metrics window, Fig. 6 samples.
    #[serde(default)]
    pub output: OutputConfig,
    /// `[actuator]`: torque saturation, rate limit and lag between the
    /// controller and the plant; default none (the plant receives the
    /// commanded τ, as in the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub actuator: Option<ActuatorConfig>,
    /// `[sensing]`: encoder quantisation, velocity from a filtered
    /// difference, a delay of whole samples; default none (the controller
    /// measures the plant's state exactly, up to the measurement noise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensing: Option<SensingConfig>,
    /// `[barrier]`: moving per-joint bounds and the barrier form (issue
    /// 28, [`crate::barrier`]); default none (the constant `k_a` of
    /// `[controller]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub barrier: Option<crate::barrier::BarrierConfig>,
}

/// `[robot]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotConfig {
    /// URDF path, relative to the scenario file's directory (or absolute).
    pub urdf: String,
    /// Joints locked at a fixed position (they leave the model's DOF).
    #[serde(default)]
    pub locks: Vec<LockConfig>,
    /// Point masses added to links (robot-model `Payload`).
    #[serde(default)]
    pub payloads: Vec<PayloadConfig>,
    /// Gravity in world axes (m/s²); default `[0, 0, −9.81]`.
    #[serde(default)]
    pub gravity: Option<[f64; 3]>,
}

/// One `[[robot.locks]]` entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LockConfig {
    /// URDF joint name.
    pub joint: String,
    /// Locked position (rad, or m for prismatic).
    pub position: f64,
}

/// One `[[robot.payloads]]` entry: a point mass fixed to a link.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PayloadConfig {
    /// URDF link name.
    pub link: String,
    /// Mass (kg), ≥ 0.
    pub mass: f64,
    /// Position in the link frame (m); default origin.
    #[serde(default)]
    pub com: [f64; 3],
}

/// `[reference]`: one `[[reference.joints]]` per moving joint, model order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceConfig {
    /// `x_d,i(t) = offset + Σ amplitude·sin|cos(omega·t + phase)` (rad).
    pub joints: Vec<SinusoidSum>,
}

/// `[initial]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialConfig {
    /// `x1(0) = q(0)` (rad), one per joint.
    pub x1: Vec<f64>,
    /// `x2(0) = q̇(0)` (rad/s); default zeros.
    #[serde(default)]
    pub x2: Option<Vec<f64>>,
}

/// Controller law: the name of a law in the [`control::LawRegistry`] the
/// scenario is validated with ([`crate::build::registry`] by default). The
/// built-in names are variants; any other registered name is
/// [`ControllerKind::Registered`] (resolved, or refused with the list of
/// known names, at validation).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum ControllerKind {
    /// The paper's integral-BLF backstepping (eqs 11, 48).
    Iblf,
    /// Log-BLF of He, Chen & Yin (2016), `k_b = k_a`.
    LogBlf,
    /// Plain backstepping, no barrier (`k_a` only used for metrics).
    Backstepping,
    /// Computed torque on robot-model's dynamics (not the paper; a
    /// reference): `τ = M(q)(q̈_d − K_d ė − K_p e) + C(q, q̇)q̇ + G(q)`
    /// ([`crate::model_based`]); needs `kp`, `kd` and `[network] kind = "none"`.
    ComputedTorque,
    /// PD + gravity compensation on robot-model's dynamics (not the paper):
    /// `τ = −K_p e − K_d ė + G(q)`; needs `kp`, `kd`, no network.
    PdGravity,
    /// Any other law, by its registered name (e.g. `"backstepping_leaky_integral"`
    /// of the neurobarrier-laws crate).
    Registered(String),
}

impl ControllerKind {
    /// The law's name as written in the scenario (`"iblf"`, `"log_blf"`, …).
    pub fn name(&self) -> &str {
        match self {
            ControllerKind::Iblf => "iblf",
            ControllerKind::LogBlf => "log_blf",
            ControllerKind::Backstepping => "backstepping",
            ControllerKind::ComputedTorque => "computed_torque",
            ControllerKind::PdGravity => "pd_gravity",
            ControllerKind::Registered(s) => s,
        }
    }

    /// The kind of `name` (a built-in variant when it is one).
    pub fn from_name(name: &str) -> Self {
        match name {
            "iblf" => ControllerKind::Iblf,
            "log_blf" => ControllerKind::LogBlf,
            "backstepping" => ControllerKind::Backstepping,
            "computed_torque" => ControllerKind::ComputedTorque,
            "pd_gravity" => ControllerKind::PdGravity,
            other => ControllerKind::Registered(other.to_owned()),
        }
    }

    /// True for the model-based references (`computed_torque`, `pd_gravity`).
    pub fn is_model_based(&self) -> bool {
        matches!(
            self,
            ControllerKind::ComputedTorque | ControllerKind::PdGravity
        )
    }
}

impl Serialize for ControllerKind {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for ControllerKind {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        Ok(ControllerKind::from_name(&name))
    }
}

/// Which rigid-body model a model-based controller uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerModel {
    /// The plant's own model (URDF, locks, gravity and `robot.payloads`):
    /// the exact model. Default.
    #[default]
    Plant,
    /// The nominal URDF (locks and gravity, without `robot.payloads`): the
    /// payload is unknown to the controller (a model mismatch).
    Nominal,
}

fn is_default_model(m: &ControllerModel) -> bool {
    *m == ControllerModel::Plant
}

/// τ2 form (NOTES erratum 5): control's [`control::Tau2Kind`]
/// (`moore_penrose` | `smooth`).
pub use control::Tau2Kind as Tau2Config;

/// `k_a` taken from the URDF's joint position limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KaFromLimits {
    /// Margin (rad) taken off the limits, ≥ 0; default 0.
    #[serde(default)]
    pub margin: f64,
    /// `false` (default): a barrier about 0, `k_a,i = min(−lower_i, upper_i)
    /// − margin` (needs `lower < 0 < upper`). `true`: a barrier centred on the
    /// range, `c_i = (lower_i + upper_i)/2`, `k_a,i = (upper_i − lower_i)/2 −
    /// margin`; the controller sees `x1 − c`.
    #[serde(default, skip_serializing_if = "is_false")]
    pub centred: bool,
}

fn is_false(b: &bool) -> bool {
    !*b
}

/// `[controller]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerConfig {
    /// `iblf` | `log_blf` | `backstepping` | `computed_torque` | `pd_gravity`
    /// | any law registered with the registry the scenario is validated with.
    pub kind: ControllerKind,
    /// `k1` (1/s), one per joint, > 0. Required by the paper's laws, not
    /// used (must be absent) by the model-based kinds.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub k1: Vec<f64>,
    /// `k2` (N·m·s/rad), one per joint, > 1 (eq. 57). As `k1`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub k2: Vec<f64>,
    /// Model-based kinds only: `K_p` per joint, ≥ 0 (computed torque: 1/s²;
    /// PD + gravity: N·m/rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kp: Option<Vec<f64>>,
    /// Model-based kinds only: `K_d` per joint, ≥ 0 (computed torque: 1/s;
    /// PD + gravity: N·m·s/rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kd: Option<Vec<f64>>,
    /// Model-based kinds only: `plant` (default, the exact model) |
    /// `nominal` (without `robot.payloads`).
    #[serde(default, skip_serializing_if = "is_default_model")]
    pub model: ControllerModel,
    /// Explicit `k_a` (rad), one per joint. Exactly one of `k_a` and
    /// `k_a_from_urdf_limits` must be given.
    #[serde(default)]
    pub k_a: Option<Vec<f64>>,
    /// `k_a` from the URDF limits.
    #[serde(default)]
    pub k_a_from_urdf_limits: Option<KaFromLimits>,
    /// Barrier centre `c` (rad), one per joint, with an explicit `k_a`: the
    /// constraint is `|x1_i − c_i| < k_a,i` and the controller sees `x1 − c`,
    /// `x_d − c`. Default all 0 (the paper's eq. 6).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub barrier_centre: Option<Vec<f64>>,
    /// Log-BLF only: error barrier `k_b` (rad), one per joint; default
    /// `k_a − k_c1` (the value that keeps `|x_1| < k_a`).
    #[serde(default)]
    pub k_b: Option<Vec<f64>>,
    /// iBLF only: `moore_penrose` (default, the paper) | `smooth`.
    #[serde(default = "default_tau2")]
    pub tau2: Tau2Config,
    /// `‖z‖` (rad/s) at or below which `(zᵀ)† = 0` in the Moore–Penrose
    /// form; default `control::DEFAULT_Z_THRESHOLD` (1e-9).
    #[serde(default)]
    pub tau2_z_threshold: Option<f64>,
    /// Keys of a registered law that are not built in (e.g.
    /// `[controller.params] q_i = 20.0`), passed to the law's factory;
    /// default none. See `docs/scenario-format.md`.
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub params: std::collections::BTreeMap<String, toml::Value>,
}

fn default_tau2() -> Tau2Config {
    Tau2Config::MoorePenrose
}

/// Network kind: control's [`control::NetworkKind`] (`dcrbf` | `rbf` |
/// `constant` | `none`).
pub use control::NetworkKind;

/// Sub-network input layout (NOTES "Not given by the paper"): control's
/// [`control::InputLayout`], TOML `"state"` (default; `"state_fig2"`
/// accepted) | `"error"` (`"error_eq24"` accepted).
pub use control::InputLayout as LayoutConfig;

/// A number given once for all joints or once per joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PerJoint {
    /// The same value for every joint.
    All(f64),
    /// One value per joint.
    Each(Vec<f64>),
}

impl PerJoint {
    /// Expands to `n` values; `None` if a per-joint list has the wrong length.
    pub fn expand(&self, n: usize) -> Option<Vec<f64>> {
        match self {
            PerJoint::All(v) => Some(vec![*v; n]),
            PerJoint::Each(v) => (v.len() == n).then(|| v.clone()),
        }
    }

    /// Length as written (1 for a scalar).
    pub fn written_len(&self) -> usize {
        match self {
            PerJoint::All(_) => 1,
            PerJoint::Each(v) => v.len(),
        }
    }
}

/// `[network]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetworkConfig {
    /// `dcrbf` | `rbf` | `constant` | `none`. `constant`: the regressor
    /// `S(Z) ≡ s₀` with the node count of the DCRBF of `levels`, `width`,
    /// `normalise` and `‖s₀‖² = target_norm2` (issue 23's mechanism control).
    pub kind: NetworkKind,
    /// Centre levels per input dimension, the same list for all 4 inputs of
    /// every joint (the paper: `[-1, 1]`). Required unless `kind = "none"`.
    #[serde(default)]
    pub levels: Option<Vec<f64>>,
    /// Gaussian width `Δ` in `exp(−‖x − c‖²/Δ²)`. Required unless `kind = "none"`.
    #[serde(default)]
    pub width: Option<f64>,
    /// `state` (default) | `error`.
    #[serde(default = "default_layout")]
    pub input_layout: LayoutConfig,
    /// Learning gain `Q_γ = q·I` (scalar or per joint), > 0.
    #[serde(default)]
    pub q: Option<PerJoint>,
    /// σ-modification `θ_γ` (scalar or per joint), in (0, √2) (eq. 58).
    #[serde(default)]
    pub theta: Option<PerJoint>,
    /// Every initial weight `Ŵ(0)`; default 0.
    #[serde(default)]
    pub initial_weight: f64,
    /// DCRBF only: normalise the product-of-sums regressor; default false.
    #[serde(default)]
    pub normalise: bool,
    /// `kind = "constant"` only: `‖s₀‖²` of the constant regressor
    /// (dimensionless, finite, > 0); default the DCRBF's `‖S′(0)‖²` at
    /// `Z = 0` for `levels`, `width`, `normalise` (8192 e^{−8} ≈ 2.748 for
    /// the paper's grid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target_norm2: Option<f64>,
    /// Scale the network input into the centres' box (not in the paper):
    /// `Z_j = (L / r_j) ξ_j` with `L = max |level|` and the range `r_j` of
    /// input `j`: `input_range` when given, else for joint `i` `k_a,i` for
    /// `x_1i` (the barrier bounds it), `r_v,i = max|ẋ_d,i| + k1_i k_a,i` for
    /// `x_2i` and `α_i`, and `max|ẍ_d,i| + k1_i r_v,i` for `α̇_i` (analytic,
    /// conservative bounds from the reference). Default false: the paper's
    /// raw input.
    #[serde(default, skip_serializing_if = "is_false")]
    pub input_normalisation: bool,
    /// With `input_normalisation`: the range `r` of each input, 4 values
    /// (`[x1, x2, α, α̇]`, the same for every joint) or `4n` (joint-major),
    /// each > 0 (units of the input: rad, rad/s, rad/s, rad/s²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub input_range: Option<Vec<f64>>,
}

fn default_layout() -> LayoutConfig {
    LayoutConfig::State
}

/// World axis of a force component.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Axis {
    /// World x.
    X,
    /// World y.
    Y,
    /// World z.
    Z,
}

impl Axis {
    /// 0, 1, 2.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// One `[[disturbance.force]]` entry: `f_axis(t) = offset + Σ terms + d(t)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForceComponent {
    /// World axis (`x`, `y`, `z`); each at most once.
    pub axis: Axis,
    /// Constant part (N).
    #[serde(default)]
    pub offset: f64,
    /// Harmonic terms (N).
    #[serde(default)]
    pub terms: Vec<crate::reference::Harmonic>,
    /// Add the noise `d(t)` to this component; default true.
    #[serde(default = "yes")]
    pub noise: bool,
}

fn yes() -> bool {
    true
}

/// `[disturbance.friction]`: `τ_f = b q̇ + c tanh(q̇/v_s)`, subtracted from τ.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionConfig {
    /// `b` (N·m·s/rad), scalar or per joint; default 0.
    #[serde(default)]
    pub viscous: Option<PerJoint>,
    /// `c` (N·m), scalar or per joint; default 0.
    #[serde(default)]
    pub coulomb: Option<PerJoint>,
    /// `v_s` (rad/s), > 0; default 0.01.
    #[serde(default = "default_vs")]
    pub smoothing_velocity: f64,
}

fn default_vs() -> f64 {
    0.01
}

/// One `[[disturbance.pulse]]` entry: a rectangular joint-torque pulse
/// added to the applied torque for `start ≤ t < start + width`
/// ([`crate::disturbance::TorquePulse`]). Several pulses may overlap: their
/// torques add.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PulseConfig {
    /// Start time (s), finite and ≥ 0.
    pub start: f64,
    /// Width (s), finite and > 0.
    pub width: f64,
    /// Torque (N·m), scalar (every joint) or one per joint, finite.
    pub torque: PerJoint,
}

/// `[disturbance]`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DisturbanceConfig {
    /// Link at whose frame origin `f` acts; required when `force` is non-empty.
    #[serde(default)]
    pub link: Option<String>,
    /// Force components in world axes (N).
    #[serde(default)]
    pub force: Vec<ForceComponent>,
    /// Standard deviation `σ` of `d(t)` (N), ≥ 0; default 0.
    #[serde(default)]
    pub noise_sigma: f64,
    /// One `d(t)` for all noisy components (the paper, default) or one each.
    #[serde(default = "yes")]
    pub noise_shared: bool,
    /// Joint friction-like torque; default none.
    #[serde(default)]
    pub friction: Option<FrictionConfig>,
    /// Joint-torque pulses (`[[disturbance.pulse]]`); default none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pulse: Vec<PulseConfig>,
    /// Standard deviation (rad) of Gaussian noise on the position the
    /// controller measures (not the plant's), ≥ 0; default 0
    /// ([`crate::measurement`]).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub measurement_noise_x1: f64,
    /// Standard deviation (rad/s) of Gaussian noise on the measured
    /// velocity, ≥ 0; default 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub measurement_noise_x2: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// How the adaptive weights are integrated (see the crate README).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WeightScheme {
    /// Exact solution of (50) over the controller period with `S'(Z)`, `z`
    /// held (control's `adapt`). Default.
    ZohExact,
    /// RK4 of (50) at the plant step with `S'(Z)`, `z` held
    /// (control's `adaptive_derivative`).
    Rk4,
}

/// `[integrator]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorConfig {
    /// Plant RK4 step (s), > 0; default 1e-3.
    #[serde(default = "default_dt")]
    pub dt: f64,
    /// Controller period (s), an integer multiple of `dt`; default `dt`.
    #[serde(default)]
    pub controller_period: Option<f64>,
    /// `zoh_exact` (default) | `rk4`.
    #[serde(default = "default_scheme")]
    pub weights: WeightScheme,
}

fn default_dt() -> f64 {
    1e-3
}

fn default_scheme() -> WeightScheme {
    WeightScheme::ZohExact
}

impl Default for IntegratorConfig {
    fn default() -> Self {
        Self {
            dt: default_dt(),
            controller_period: None,
            weights: default_scheme(),
        }
    }
}

/// `[output]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputConfig {
    /// Keep every N-th controller sample in the trace (≥ 1); default 10.
    /// Metrics always use every sample.
    #[serde(default = "default_decimation")]
    pub trace_decimation: usize,
    /// Metrics window `[t0, t1]` (s); default `[5, 30]` (the paper's inset).
    #[serde(default = "default_window")]
    pub metrics_window: [f64; 2],
    /// Collect the samples `(Z, F(Z))` of the network input and the unknown
    /// term (eq. 47) for the weight-approximation analysis (the paper's
    /// Fig. 6); default false. TOML `approximation_samples`; the old key
    /// `fig6_samples` is accepted.
    #[serde(default, alias = "fig6_samples")]
    pub approximation_samples: bool,
    /// Take an approximation sample every N-th controller sample (≥ 1);
    /// default 10. TOML `approximation_stride`; `fig6_stride` is accepted.
    #[serde(default = "default_decimation", alias = "fig6_stride")]
    pub approximation_stride: usize,
}

fn default_decimation() -> usize {
    10
}

fn default_window() -> [f64; 2] {
    [5.0, 30.0]
}

impl Default for OutputConfig {
    fn default() -> Self {
        Self {
            trace_decimation: default_decimation(),
            metrics_window: default_window(),
            approximation_samples: false,
            approximation_stride: default_decimation(),
        }
    }
}

/// `actuator.limits`: explicit torque limits or the URDF's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(
    untagged,
    expecting = "a torque limit in N·m, a list of one per joint, or \"urdf\""
)]
pub enum TorqueLimits {
    /// The same limit (N·m) for every joint, or one per joint.
    Values(PerJoint),
    /// `"urdf"`: each joint's `<limit effort>` (N·m); a joint without one
    /// is an error naming it.
    Source(String),
}

/// `[actuator]` (docs/actuators.md): per joint, the commanded τ is clamped
/// to `±limits`, then rate-limited to `rate_limit`, then passed through a
/// first-order lag of `time_constant`; the plant receives the result, the
/// controller, trace `tau` and `max_abs_tau` keep the command. Every key is
/// optional; an empty `[actuator]` delivers the command unchanged (but
/// reports the actuator metrics and traces the delivered torque).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorConfig {
    /// Torque limits `L` (N·m), each finite and > 0: a number for every
    /// joint, a list (one per joint), or `"urdf"`; default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<TorqueLimits>,
    /// Torque-rate limit `R` (N·m/s), finite and > 0, scalar or per joint;
    /// default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_limit: Option<PerJoint>,
    /// First-order lag time constant `T_a` (s), finite, 0 ≤ `T_a` ≤ 10,
    /// scalar or per joint (0: no lag); default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_constant: Option<PerJoint>,
}

/// Encoder counts per revolution: one integer for every joint or one per joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(
    untagged,
    expecting = "an integer number of counts per revolution, or a list of one per joint"
)]
pub enum Counts {
    /// The same count for every joint.
    All(i64),
    /// One count per joint.
    Each(Vec<i64>),
}

/// `[sensing]` (docs/actuators.md): what the controller measures. The
/// control period itself is `integrator.controller_period`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensingConfig {
    /// The controller at sample `k` sees the measurement of sample `k − d`
    /// (whole controller periods), 0 ≤ d ≤ 10 000; default 0.
    #[serde(default, skip_serializing_if = "is_zero_i64")]
    pub delay_samples: i64,
    /// Encoder counts per revolution (integer ≥ 1, scalar or per joint):
    /// the position is quantised to `Δ = 2π/counts` rad; default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub encoder_counts_per_rev: Option<Counts>,
    /// Cutoff (Hz, > 0) of the first-order low pass on the finite
    /// difference of the (quantised) position that replaces the measured
    /// velocity; default none (the plant's velocity).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_filter_hz: Option<f64>,
}

fn is_zero_i64(x: &i64) -> bool {
    *x == 0
}
