//! The scaling study's options, results and shared definitions: the grid
//! ([`LEVELS`], [`D`], [`grid_spec`]), the period [`DT`], the network sizes
//! ([`sizes`], from `nn::size`) and one row of the table ([`Entry`]).

use nn::GridSpec;
use serde::Serialize;
use std::path::PathBuf;

/// Levels per input dimension (the paper's `{−1, 1}`).
pub const LEVELS: [f64; 2] = [-1.0, 1.0];
/// Inputs per joint, `ξ_j = [x1_j, x2_j, α_j, α̇_j]`.
pub const D: usize = control::INPUTS_PER_JOINT;
/// Chain and controller period, s (1 kHz).
pub const DT: f64 = 1e-3;

/// Options of [`crate::scaling::scaling`]; [`Default`] is the runner's
/// defaults (`cargo xtask scaling`), stated per field.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalingOptions {
    /// Largest number of joints N; rows are n = 1..=N. Default 7.
    pub max_dof: usize,
    /// Output directory for scaling.md, scaling.json and the plot (replaced
    /// as a whole). Default `out/scaling`.
    pub out: PathBuf,
    /// Memory budget of one network (weights + regressor), bytes; larger
    /// entries are reported as infeasible. Default 1 GiB (nn's default limit).
    pub max_bytes: u64,
    /// Timed repetitions per entry (the median is reported); at least 3.
    /// Default 7.
    pub repetitions: usize,
    /// Wall-clock target of one timed repetition, ms (sets the batch size).
    /// Default 100.
    pub repetition_ms: f64,
    /// Simulated time of each closed-loop run, s. Default 2.
    pub rtf_seconds: f64,
    /// Skip a closed-loop run whose estimated wall time exceeds this, s.
    /// Default 60.
    pub rtf_budget: f64,
    /// URDF of the 7-DOF arm whose first n joints form the chain. Default
    /// `None`: the workspace's `models/panda/panda.urdf`.
    pub urdf: Option<PathBuf>,
    /// Use a generated n-link chain instead of a prefix of the Panda.
    /// Default false.
    pub generated_chain: bool,
    /// Normalise the DCRBF regressor (nn's `normalise`; on by default because
    /// the printed regressor grows like (Σf)^{n−1}). Default true.
    pub normalise: bool,
}

impl Default for ScalingOptions {
    fn default() -> Self {
        Self {
            max_dof: 7,
            out: PathBuf::from("out/scaling"),
            max_bytes: 1 << 30,
            repetitions: 7,
            repetition_ms: 100.0,
            rtf_seconds: 2.0,
            rtf_budget: 60.0,
            urdf: None,
            generated_chain: false,
            normalise: true,
        }
    }
}

/// What [`crate::scaling::scaling`] measured and wrote.
#[derive(Debug, Clone)]
pub struct ScalingResult {
    /// One entry per (n, network).
    pub entries: Vec<Entry>,
    /// `scaling.md`'s text.
    pub markdown: String,
    /// Notes for the user (e.g. the URDF was missing, a generated chain was used).
    pub notes: Vec<String>,
}

/// Which network an entry describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Network {
    /// Dimension-compressed RBF (eq. 34–36).
    Dcrbf,
    /// Conventional tensor-grid RBF (eq. 23–29).
    Rbf,
}

/// Node, weight and byte counts of one network.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sizes {
    /// Regressor length.
    pub nodes: u128,
    /// `nodes × n` (one output per joint).
    pub weights: u128,
    /// `8·(weights + nodes)`: the weights plus one regressor buffer, f64.
    pub bytes: u128,
}

/// Sizes of `net` for `n` joints, `m` levels per input, `d` inputs per joint,
/// from `nn::size` ([`nn::size::dcrbf_nodes`], [`nn::size::conventional_nodes`],
/// [`nn::size::network_bytes`]); `None` when a count overflows `u128`.
pub fn sizes(net: Network, n: usize, m: usize, d: usize) -> Option<Sizes> {
    let levels = vec![m; d];
    let nodes = match net {
        Network::Dcrbf => nn::size::dcrbf_nodes(n, &levels)?,
        Network::Rbf => nn::size::conventional_nodes(n, &levels)?,
    };
    Some(Sizes {
        nodes,
        weights: nodes.checked_mul(n as u128)?,
        bytes: nn::size::network_bytes(nodes, n)?,
    })
}

/// One row of the table.
#[derive(Debug, Clone, Serialize)]
pub struct Entry {
    /// Number of joints n.
    pub dof: usize,
    /// Which network.
    pub network: Network,
    /// Regressor length.
    pub nodes: u128,
    /// Number of weights.
    pub weights: u128,
    /// Bytes of weights + regressor.
    pub bytes: u128,
    /// Median control-step time (compute + adapt), ns; `None` if not run.
    pub step_ns: Option<f64>,
    /// Why the entry could not be built or timed.
    pub infeasible: Option<String>,
    /// Closed-loop real-time factor (simulated / wall time); `None` if not run.
    pub rtf: Option<f64>,
    /// Why the closed loop was not run or did not finish.
    pub rtf_note: Option<String>,
    /// Median time of the network's regressor alone (`S(Z)` / `S'(Z)`), ns.
    pub regressor_ns: Option<f64>,
    /// Median time of one plant step (RK4, 4 forward-dynamics calls), ns.
    pub plant_step_ns: Option<f64>,
}

/// The study's grid: [`D`] inputs per joint, [`LEVELS`] on each, width √2.
pub fn grid_spec() -> GridSpec {
    GridSpec::uniform(D, &LEVELS, std::f64::consts::SQRT_2)
}

/// The entry of `(n, net)`, if measured.
pub fn find(entries: &[Entry], n: usize, net: Network) -> Option<&Entry> {
    entries.iter().find(|e| e.dof == n && e.network == net)
}
