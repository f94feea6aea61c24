//! Builds the controller a scenario describes: law (iBLF, log-BLF,
//! backstepping) × network (DCRBF, conventional RBF, none), behind
//! `Box<dyn Controller + Send>`.

use control::{
    AdaptScheme, BacksteppingController, BacksteppingParams, Controller, IblfController,
    IblfParams, InputLayout, LogBlfController, LogBlfParams, NetworkPart, NoNetwork, Tau2Form,
};
use nn::{ConventionalRbf, Dcrbf, GridSpec, LearningGain, RbfNetwork, SigmaModification, Weights};

use crate::config::{ControllerKind, LayoutConfig, NetworkKind, Tau2Config};
use crate::error::ScenarioError;
use crate::scenario::Scenario;

/// Inputs per joint of each sub-network, `ξ_i = [·, ·, α_i, α̇_i]`.
pub const INPUTS_PER_JOINT: usize = 4;

/// Size of the network a scenario describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct NetworkSize {
    /// Regressor length (`n·m⁴` DCRBF, `m^{4n}` RBF, 0 none).
    pub nodes: usize,
    /// Adaptive weights, `nodes·n`.
    pub weights: usize,
}

fn layout(s: &Scenario) -> InputLayout {
    match s.config().network.input_layout {
        LayoutConfig::StateFig2 => InputLayout::StateFig2,
        LayoutConfig::ErrorEq24 => InputLayout::ErrorEq24,
    }
}

fn part<N: RbfNetwork>(s: &Scenario, network: N) -> NetworkPart<N> {
    let n = s.dof();
    let nodes = network.num_nodes();
    NetworkPart {
        network,
        weights: Weights::filled(nodes, n, s.config().network.initial_weight),
        law: SigmaModification {
            q: s.q().iter().map(|&q| LearningGain::Scalar(q)).collect(),
            theta: s.theta().to_vec(),
        },
    }
}

fn with_law<N: RbfNetwork + Send + 'static>(
    s: &Scenario,
    net: Option<NetworkPart<N>>,
) -> Result<Box<dyn Controller + Send>, control::ConfigError> {
    let c = &s.config().controller;
    let lay = layout(s);
    Ok(match c.kind {
        ControllerKind::Iblf => {
            let tau2 = match c.tau2 {
                Tau2Config::MoorePenrose => Tau2Form::MoorePenrose {
                    z_threshold: c.tau2_z_threshold.unwrap_or(control::DEFAULT_Z_THRESHOLD),
                },
                Tau2Config::Smooth => Tau2Form::Smooth,
            };
            let p = IblfParams {
                k1: c.k1.clone(),
                k2: c.k2.clone(),
                ka: s.ka().to_vec(),
            };
            Box::new(
                IblfController::new(p, net, tau2, lay)?.with_adapt_scheme(AdaptScheme::ExactZoh),
            )
        }
        ControllerKind::LogBlf => {
            let p = LogBlfParams {
                k1: c.k1.clone(),
                k2: c.k2.clone(),
                kb: s.kb().to_vec(),
            };
            Box::new(LogBlfController::new(p, net, lay)?.with_adapt_scheme(AdaptScheme::ExactZoh))
        }
        ControllerKind::Backstepping => {
            let p = BacksteppingParams {
                k1: c.k1.clone(),
                k2: c.k2.clone(),
            };
            Box::new(
                BacksteppingController::new(p, net, lay)?.with_adapt_scheme(AdaptScheme::ExactZoh),
            )
        }
    })
}

fn grid(s: &Scenario) -> GridSpec {
    let nw = &s.config().network;
    GridSpec::uniform(
        INPUTS_PER_JOINT,
        nw.levels.as_deref().unwrap_or(&[]),
        nw.width.unwrap_or(f64::NAN),
    )
}

/// Builds the scenario's controller (allocates the network; call once per run).
/// A control or nn configuration error is reported against the scenario's
/// source name.
pub fn build_controller(s: &Scenario) -> Result<Box<dyn Controller + Send>, ScenarioError> {
    let control = |error| ScenarioError::Control {
        source_name: s.source_name().to_owned(),
        error,
    };
    let network = |error| ScenarioError::Network {
        source_name: s.source_name().to_owned(),
        error,
    };
    let n = s.dof();
    match s.config().network.kind {
        NetworkKind::None => with_law::<NoNetwork>(s, None).map_err(control),
        NetworkKind::Dcrbf => {
            let net = Dcrbf::new(n, &grid(s), s.config().network.normalise).map_err(network)?;
            with_law(s, Some(part(s, net))).map_err(control)
        }
        NetworkKind::Rbf => {
            let net = ConventionalRbf::new(n, &grid(s)).map_err(network)?;
            with_law(s, Some(part(s, net))).map_err(control)
        }
    }
}
