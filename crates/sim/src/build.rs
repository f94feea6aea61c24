//! The glue between a scenario and control's one controller description
//! ([`control::spec::ControllerSpec`], re-exported here): the law registry
//! scenarios resolve `[controller] kind` through ([`registry`]: control's
//! laws, the neurobarrier-laws crate's, and the model-based references of
//! [`crate::model_based`], which need the robot model and so stay in sim),
//! and the model-based laws' description ([`ModelBasedSpec`], a
//! [`CustomLaw`]). Scenario validation produces the spec
//! ([`crate::Scenario::controller_spec`]); its `build` allocates the
//! controller, once per run.

use std::sync::Arc;

use control::ConfigError;
use control::registry::{LawArgs, LawError, LawInfo, LawParams, LawRegistry, ParamValue};
use control::spec::{BoxedController, CustomLaw};

pub use control::spec::{ControllerSpec, LawSpec, Network, NetworkSize, NetworkSpec};

use crate::model_based::{ModelBasedController, ModelBasedKind};

/// What sim's factories read besides a law's keys: the robot models and the
/// barrier centre (the model-based laws evaluate their model at `x1 + c`).
#[derive(Debug, Clone)]
pub struct LawContext {
    /// The plant's model (URDF, locks, gravity and `robot.payloads`).
    pub plant: Arc<robot_model::Model>,
    /// The nominal model (without `robot.payloads`), when the scenario asks
    /// for it (`[controller] model = "nominal"`).
    pub nominal: Option<Arc<robot_model::Model>>,
    /// Barrier centre `c` per joint (rad).
    pub centre: Vec<f64>,
}

/// The registry scenarios are validated with.
pub type SimRegistry = LawRegistry<LawContext>;

/// control's laws (`iblf`, `log_blf`, `backstepping`), the laws crate's
/// (`backstepping_leaky_integral`) and the model-based references
/// (`computed_torque`, `pd_gravity`: keys `kp`, `kd` (> 0 per joint,
/// required), `model` = `"plant"` (default) | `"nominal"`).
pub fn registry() -> SimRegistry {
    let mut r = LawRegistry::with_builtins();
    laws::register(&mut r).expect("the laws crate's names are distinct from control's");
    for kind in [ModelBasedKind::ComputedTorque, ModelBasedKind::PdGravity] {
        let info = LawInfo {
            uses_gains: false,
            uses_network: false,
            ..LawInfo::new(kind.key(), &["kp", "kd", "model"], kind.summary())
        };
        r.register(info, move |a, p| model_based_factory(kind, a, p))
            .expect("the model-based names are distinct");
    }
    r
}

/// `kp`, `kd` (per joint, > 0, required) and `model`.
fn model_based_factory(
    kind: ModelBasedKind,
    a: &LawArgs<'_, LawContext>,
    p: &mut LawParams,
) -> Result<LawSpec, LawError> {
    let mut gain = |key: &str| -> Result<Vec<f64>, LawError> {
        let v = p
            .take_per_joint(key, a.n, false)?
            .ok_or_else(|| p.missing(key, "a model-based [controller] needs `kp` and `kd`"))?;
        match v.iter().position(|x| *x <= 0.0) {
            Some(j) => Err(p.invalid(key, Some(j), v[j], "must be > 0")),
            None => Ok(v),
        }
    };
    let kp = gain("kp")?;
    let kd = gain("kd")?;
    let model = match p.take_text("model")?.as_deref() {
        None | Some("plant") => Arc::clone(&a.context.plant),
        Some("nominal") => a.context.nominal.clone().ok_or_else(|| LawError::Context {
            law: kind.key().into(),
            key: "model".into(),
            message: "the nominal model was not loaded".into(),
        })?,
        Some(other) => {
            return Err(p.invalid("model", None, other, "expected \"plant\" or \"nominal\""));
        }
    };
    Ok(LawSpec::Custom(Arc::new(ModelBasedSpec {
        kind,
        kp,
        kd,
        centre: a.context.centre.clone(),
        model,
    })))
}

/// A model-based controller: law, diagonal gains and the model it uses.
#[derive(Debug, Clone)]
pub struct ModelBasedSpec {
    /// Computed torque or PD + gravity compensation.
    pub kind: ModelBasedKind,
    /// `K_p` per joint, > 0 (1/s² computed torque, N·m/rad PD + G).
    pub kp: Vec<f64>,
    /// `K_d` per joint, > 0 (1/s computed torque, N·m·s/rad PD + G).
    pub kd: Vec<f64>,
    /// Barrier centre `c` per joint (rad): the controller is fed `x1 − c`
    /// and evaluates its model at `q = x1 + c`.
    pub centre: Vec<f64>,
    /// The controller's model (the plant's, or the nominal one).
    pub model: Arc<robot_model::Model>,
}

impl PartialEq for ModelBasedSpec {
    /// Equal gains and kind and the same model instance.
    fn eq(&self, other: &Self) -> bool {
        self.kind == other.kind
            && self.kp == other.kp
            && self.kd == other.kd
            && self.centre == other.centre
            && Arc::ptr_eq(&self.model, &other.model)
    }
}

impl CustomLaw for ModelBasedSpec {
    fn kind(&self) -> &str {
        self.kind.key()
    }
    fn uses_gains(&self) -> bool {
        false
    }
    fn check(&self, _spec: &ControllerSpec) -> Result<(), ConfigError> {
        checked(self).map(drop)
    }
    fn build(&self, _spec: &ControllerSpec) -> Result<BoxedController, ConfigError> {
        Ok(Box::new(checked(self)?))
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}

/// The model-based controller of `m`, with control's [`ConfigError`] for a
/// vector of the wrong length, a non-finite entry or a gain ≤ 0.
fn checked(m: &ModelBasedSpec) -> Result<ModelBasedController, ConfigError> {
    let n = m.model.nv();
    for (what, v, gain) in [
        ("kp", &m.kp, true),
        ("kd", &m.kd, true),
        ("barrier centre", &m.centre, false),
    ] {
        if v.len() != n {
            return Err(ConfigError::Length {
                what,
                expected: n,
                got: v.len(),
            });
        }
        if let Some(joint) = v.iter().position(|x| !x.is_finite()) {
            return Err(ConfigError::NonFinite {
                what,
                joint,
                value: v[joint],
            });
        }
        if let Some(joint) = v.iter().position(|x| gain && *x <= 0.0) {
            return Err(ConfigError::NotPositive {
                what,
                joint,
                value: v[joint],
            });
        }
    }
    Ok(ModelBasedController::new(
        m.kind,
        m.model.clone(),
        m.kp.clone(),
        m.kd.clone(),
        m.centre.clone(),
    ))
}

/// A TOML value of `[controller.params]` as a law parameter (integers as
/// numbers); `None` for a table, a date or a list that is not all numbers.
pub fn param_value(v: &toml::Value) -> Option<ParamValue> {
    let num = |v: &toml::Value| match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    };
    Some(match v {
        toml::Value::Boolean(b) => ParamValue::Bool(*b),
        toml::Value::String(s) => ParamValue::Text(s.clone()),
        toml::Value::Array(a) => ParamValue::Numbers(a.iter().map(num).collect::<Option<_>>()?),
        other => ParamValue::Number(num(other)?),
    })
}
