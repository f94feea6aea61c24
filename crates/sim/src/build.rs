//! The typed description of a controller ([`ControllerSpec`]): law (iBLF,
//! log-BLF, backstepping) × network (DCRBF, conventional RBF, none), gains,
//! barrier and input layout. Scenario validation produces one
//! ([`crate::Scenario::controller_spec`]); [`ControllerSpec::build`] reads
//! only it and allocates the controller behind `Box<dyn Controller + Send>`,
//! once per run. This module knows nothing about scenarios. The
//! model-based references ([`Law::ModelBased`]) are built here too, on the
//! nominal model they carry ([`crate::model_based`]).

use control::{
    AdaptScheme, BacksteppingController, BacksteppingParams, ConfigError, Controller,
    IblfController, IblfParams, InputLayout, LogBlfController, LogBlfParams, NetworkPart,
    NoNetwork, Tau2Form,
};
use nn::{ConventionalRbf, Dcrbf, LearningGain, RbfNetwork, SigmaModification, Weights};

use crate::model_based::{ModelBasedController, ModelBasedKind};

/// Size of the network a controller carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct NetworkSize {
    /// Regressor length (`n·m⁴` DCRBF, `m^{4n}` RBF, 0 none).
    pub nodes: usize,
    /// Adaptive weights, `nodes·n`.
    pub weights: usize,
}

/// The control law and its law-specific setting.
#[derive(Debug, Clone, PartialEq)]
pub enum Law {
    /// The paper's integral-BLF backstepping (eqs 11, 48) with the τ2 form of
    /// (15) or the smooth per-joint form (NOTES erratum 5).
    Iblf {
        /// The τ2 form.
        tau2: Tau2Form,
    },
    /// Log-BLF of He, Chen & Yin (2016) with error barrier `k_b` (rad, per joint).
    LogBlf {
        /// `k_b` per joint (rad).
        kb: Vec<f64>,
    },
    /// Plain backstepping, no barrier.
    Backstepping,
    /// A model-based reference on robot-model's dynamics (not the paper).
    ModelBased(ModelBasedSpec),
}

/// A model-based controller: law, diagonal gains and the model it uses.
#[derive(Debug, Clone)]
pub struct ModelBasedSpec {
    /// Computed torque or PD + gravity compensation.
    pub kind: ModelBasedKind,
    /// `K_p` per joint, ≥ 0 (1/s² computed torque, N·m/rad PD + G).
    pub kp: Vec<f64>,
    /// `K_d` per joint, ≥ 0 (1/s computed torque, N·m·s/rad PD + G).
    pub kd: Vec<f64>,
    /// Barrier centre `c` per joint (rad): the controller is fed `x1 − c`
    /// and evaluates its model at `q = x1 + c`.
    pub centre: Vec<f64>,
    /// The controller's model (the plant's, or the nominal one).
    pub model: std::sync::Arc<robot_model::Model>,
}

impl PartialEq for ModelBasedSpec {
    /// Equal gains and kind and the same model instance.
    fn eq(&self, other: &Self) -> bool {
        self.kind == other.kind
            && self.kp == other.kp
            && self.kd == other.kd
            && self.centre == other.centre
            && std::sync::Arc::ptr_eq(&self.model, &other.model)
    }
}

/// The network structure (its grid of centres; no node-sized storage).
#[derive(Debug, Clone, PartialEq)]
pub enum Network {
    /// Dimension-compressed RBF, `n·m⁴` nodes (eq. 36).
    Dcrbf(Dcrbf),
    /// Conventional tensor-grid RBF, `m^{4n}` nodes (eq. 29).
    Rbf(ConventionalRbf),
}

/// The adaptive part: network and σ-modification gains of (50).
#[derive(Debug, Clone, PartialEq)]
pub struct NetworkSpec {
    /// The network structure.
    pub network: Network,
    /// `Q_γ = q_γ·I` per joint, > 0.
    pub q: Vec<f64>,
    /// `θ_γ` per joint, in (0, √2) (eq. 58).
    pub theta: Vec<f64>,
    /// Every initial weight `Ŵ(0)`.
    pub initial_weight: f64,
}

/// Everything needed to build a controller, already checked: gains `k1`
/// (1/s) and `k2` (N·m·s/rad) per joint, barrier `k_a` (rad, in the
/// controller's coordinates), the law, the input layout and the network.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerSpec {
    /// The law.
    pub law: Law,
    /// `k1` per joint (1/s).
    pub k1: Vec<f64>,
    /// `k2` per joint (N·m·s/rad).
    pub k2: Vec<f64>,
    /// `k_a` per joint (rad).
    pub ka: Vec<f64>,
    /// Sub-network input layout.
    pub layout: InputLayout,
    /// Per-dimension input scale `c_j` of the network input (`Z_j = c_j
    /// ξ_j`, length `4n`, joint-major); empty: identity (the paper).
    pub input_scale: Vec<f64>,
    /// The network; `None` switches `τ1` off.
    pub network: Option<NetworkSpec>,
}

/// A one-node stand-in with the real input dimension: lets
/// [`ControllerSpec::check`] run control's own validation of gains, `Q_γ`,
/// `θ_γ` and `Ŵ(0)` without allocating the real network's weights.
struct Probe {
    dim: usize,
}

impl RbfNetwork for Probe {
    fn input_dim(&self) -> usize {
        self.dim
    }
    fn num_nodes(&self) -> usize {
        1
    }
    fn regressor(&self, _z: &[f64], s: &mut [f64]) {
        s.fill(0.0);
    }
}

impl ControllerSpec {
    /// Number of joints `n`.
    pub fn dof(&self) -> usize {
        self.ka.len()
    }

    /// `"dcrbf"`, `"rbf"` or `"none"` (the `network` field of metrics).
    pub fn network_name(&self) -> &'static str {
        match self.network.as_ref().map(|s| &s.network) {
            Some(Network::Dcrbf(_)) => "dcrbf",
            Some(Network::Rbf(_)) => "rbf",
            None => "none",
        }
    }

    /// Nodes and weights of the network.
    pub fn size(&self) -> NetworkSize {
        let nodes = match self.network.as_ref().map(|s| &s.network) {
            Some(Network::Dcrbf(d)) => d.num_nodes(),
            Some(Network::Rbf(r)) => r.num_nodes(),
            None => 0,
        };
        NetworkSize {
            nodes,
            weights: nodes * self.dof(),
        }
    }

    /// Runs control's validation on every setting with a one-node stand-in
    /// network (cheap: nothing node-sized is allocated).
    ///
    /// # Errors
    /// The [`ConfigError`] the real construction would return.
    pub fn check(&self) -> Result<(), ConfigError> {
        let probe = |s: &NetworkSpec| Probe {
            dim: s.network_input_dim(),
        };
        if let Law::ModelBased(m) = &self.law {
            return model_based(m).map(drop);
        }
        let part = self.network.as_ref().map(|s| self.part(s, probe(s)));
        self.with_law(part).map(drop)
    }

    /// Builds the controller (allocates the weights and buffers; call once
    /// per run). Weights use control's exact zero-order-hold update.
    ///
    /// # Errors
    /// [`ConfigError`] (cannot happen after [`check`](Self::check) passed).
    pub fn build(&self) -> Result<Box<dyn Controller + Send>, ConfigError> {
        if let Law::ModelBased(m) = &self.law {
            return Ok(Box::new(model_based(m)?));
        }
        match self.network.as_ref() {
            None => self.with_law::<NoNetwork>(None),
            Some(s) => match &s.network {
                Network::Dcrbf(d) => self.with_law(Some(self.part(s, d.clone()))),
                Network::Rbf(r) => self.with_law(Some(self.part(s, r.clone()))),
            },
        }
    }

    fn part<N: RbfNetwork>(&self, s: &NetworkSpec, network: N) -> NetworkPart<N> {
        let nodes = network.num_nodes();
        NetworkPart {
            network,
            weights: Weights::filled(nodes, self.dof(), s.initial_weight),
            law: SigmaModification {
                q: s.q.iter().map(|&q| LearningGain::Scalar(q)).collect(),
                theta: s.theta.clone(),
            },
        }
    }

    fn with_law<N: RbfNetwork + Send + 'static>(
        &self,
        net: Option<NetworkPart<N>>,
    ) -> Result<Box<dyn Controller + Send>, ConfigError> {
        let (k1, k2, lay) = (self.k1.clone(), self.k2.clone(), self.layout);
        let zoh = AdaptScheme::ExactZoh;
        let identity;
        let scale = if self.input_scale.is_empty() {
            identity = vec![1.0; control::INPUTS_PER_JOINT * self.dof()];
            &identity
        } else {
            &self.input_scale
        };
        Ok(match &self.law {
            Law::Iblf { tau2 } => {
                let p = IblfParams {
                    k1,
                    k2,
                    ka: self.ka.clone(),
                };
                let c = IblfController::new(p, net, *tau2, lay)?;
                Box::new(c.with_adapt_scheme(zoh).with_input_scale(scale)?)
            }
            Law::LogBlf { kb } => {
                let p = LogBlfParams {
                    k1,
                    k2,
                    kb: kb.clone(),
                };
                let c = LogBlfController::new(p, net, lay)?;
                Box::new(c.with_adapt_scheme(zoh).with_input_scale(scale)?)
            }
            Law::Backstepping => {
                let p = BacksteppingParams { k1, k2 };
                let c = BacksteppingController::new(p, net, lay)?;
                Box::new(c.with_adapt_scheme(zoh).with_input_scale(scale)?)
            }
            Law::ModelBased(m) => Box::new(model_based(m)?),
        })
    }
}

/// The model-based controller of `m`, with control's [`ConfigError`] for a
/// vector of the wrong length, a non-finite entry or a gain ≤ 0.
fn model_based(m: &ModelBasedSpec) -> Result<ModelBasedController, ConfigError> {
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

impl NetworkSpec {
    fn network_input_dim(&self) -> usize {
        match &self.network {
            Network::Dcrbf(d) => d.input_dim(),
            Network::Rbf(r) => r.input_dim(),
        }
    }
}
