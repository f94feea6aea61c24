//! The typed description of a controller ([`ControllerSpec`]): law (iBLF,
//! log-BLF, backstepping) × network (DCRBF, conventional RBF, none), gains,
//! barrier and input layout. Scenario validation produces one
//! ([`crate::Scenario::controller_spec`]); [`ControllerSpec::build`] reads
//! only it and allocates the controller behind `Box<dyn Controller + Send>`,
//! once per run. This module knows nothing about scenarios.

use control::{
    AdaptScheme, BacksteppingController, BacksteppingParams, ConfigError, Controller,
    IblfController, IblfParams, InputLayout, LogBlfController, LogBlfParams, NetworkPart,
    NoNetwork, Tau2Form,
};
use nn::{ConventionalRbf, Dcrbf, LearningGain, RbfNetwork, SigmaModification, Weights};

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
        let part = self.network.as_ref().map(|s| self.part(s, probe(s)));
        self.with_law(part).map(drop)
    }

    /// Builds the controller (allocates the weights and buffers; call once
    /// per run). Weights use control's exact zero-order-hold update.
    ///
    /// # Errors
    /// [`ConfigError`] (cannot happen after [`check`](Self::check) passed).
    pub fn build(&self) -> Result<Box<dyn Controller + Send>, ConfigError> {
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
        Ok(match &self.law {
            Law::Iblf { tau2 } => {
                let p = IblfParams {
                    k1,
                    k2,
                    ka: self.ka.clone(),
                };
                Box::new(IblfController::new(p, net, *tau2, lay)?.with_adapt_scheme(zoh))
            }
            Law::LogBlf { kb } => {
                let p = LogBlfParams {
                    k1,
                    k2,
                    kb: kb.clone(),
                };
                Box::new(LogBlfController::new(p, net, lay)?.with_adapt_scheme(zoh))
            }
            Law::Backstepping => {
                let p = BacksteppingParams { k1, k2 };
                Box::new(BacksteppingController::new(p, net, lay)?.with_adapt_scheme(zoh))
            }
        })
    }
}

impl NetworkSpec {
    fn network_input_dim(&self) -> usize {
        match &self.network {
            Network::Dcrbf(d) => d.input_dim(),
            Network::Rbf(r) => r.input_dim(),
        }
    }
}
