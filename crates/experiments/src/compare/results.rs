//! The study's results ([`Study`] and its parts): the types shared by the
//! runs ([`crate::compare::run`]), the statistics
//! ([`crate::compare::analysis`]) and the report; serialised into
//! `metrics.json` and read back by [`crate::compare::render`].

use serde::{Deserialize, Serialize};

use crate::compare::design::{Condition, Law, Robot, Sizes};
use crate::compare::scenarios::Distribution;
use crate::compare::simulate::RunMetrics;

/// One law's tuning on one robot.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Tuned {
    /// Robot.
    pub robot: Robot,
    /// Law.
    pub law: Law,
    /// Parameter names ([`Law::space`]).
    pub names: Vec<String>,
    /// The chosen point.
    pub best: Vec<f64>,
    /// `J` there on the training scenarios (rad; *training*, not held out).
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub j: f64,
    /// Distinct evaluations.
    pub evaluations: usize,
    /// Evaluations the stability screen rejected.
    pub unstable: usize,
    /// Every widening, as text (`param side from → to`).
    pub widenings: Vec<String>,
    /// Box edges the chosen point still touches (empty: bracketed), each
    /// saying whether it is a hard limit (and why) or a soft edge.
    pub on_edge: Vec<String>,
    /// How many of `on_edge` are soft edges (the box could have widened
    /// but the budget or the widenings ran out): an unbracketed optimum.
    #[serde(default)]
    pub soft_edges: usize,
    /// The final box per parameter.
    pub final_box: Vec<(f64, f64)>,
}

/// One law × condition on one robot, over the held-out scenarios (in
/// scenario order, so cells pair up).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Cell {
    /// Robot.
    pub robot: Robot,
    /// Condition.
    pub condition: Condition,
    /// Law.
    pub law: Law,
    /// One run per held-out scenario.
    pub runs: Vec<RunMetrics>,
}

/// One point of a law's Pareto sweep.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ParetoPoint {
    /// Factor on the tuned main gain.
    pub factor: f64,
    /// Mean over the sweep's scenarios of the objective (rad); NaN if unstable.
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub error: f64,
    /// Mean of `∫‖τ − G‖² dt` (N²·m²·s); NaN if unstable.
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub effort: f64,
    /// Whether some run was unstable, or the gain is beyond what the
    /// simulator accepts (drawn as such, not on the front).
    pub unstable: bool,
}

/// A law's Pareto sweep in one condition.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ParetoLaw {
    /// Robot.
    pub robot: Robot,
    /// Condition.
    pub condition: Condition,
    /// Law.
    pub law: Law,
    /// The sweep's points, in factor order.
    pub points: Vec<ParetoPoint>,
    /// Indices of the non-dominated stable points.
    pub front: Vec<usize>,
    /// 2-D hypervolume of the front in `(log10 error, log10 effort)` against
    /// the robot and condition's common reference point (larger is better).
    #[serde(deserialize_with = "crate::compare::nan::de")]
    pub hypervolume: f64,
}

/// A law's sampling-rate and delay frontier on one robot.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Frontier {
    /// Robot.
    pub robot: Robot,
    /// Law.
    pub law: Law,
    /// The gains it is measured at: the law's base (shipped) point
    /// ([`Law::base_point`]), not the tuned one (a law tuned to the
    /// sampled-stability wall has no margin in period or delay by
    /// construction).
    #[serde(default)]
    pub params: Vec<f64>,
    /// Held-out scenario indices the frontier is measured on: the first
    /// sweep scenarios that pass at the base period without delay.
    #[serde(default)]
    pub scenarios: Vec<usize>,
    /// Sweep scenarios screened out because the law fails on them at the
    /// base period without delay (unstable or a violation).
    #[serde(default)]
    pub failed_at_base: Vec<usize>,
    /// Largest controller period (ms) in `[0.5, 10]` on the 0.5 ms grid at
    /// which every frontier scenario completes, passes the stability screen
    /// and stays inside the barrier; `None` if not even 0.5 ms does or no
    /// scenario passes at the base period.
    pub max_period_ms: Option<f64>,
    /// Largest measurement delay (samples at the scenario's period) in
    /// `[0, 64]` with the same test; `None` if not even 0 does.
    pub max_delay: Option<usize>,
}

/// One law at one model-error point.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ModelErrorCell {
    /// Robot.
    pub robot: Robot,
    /// Extra payload as a fraction of the arm's mass (plant only).
    pub payload: f64,
    /// Factor on every link's mass and inertia (plant only).
    pub inertia: f64,
    /// Law.
    pub law: Law,
    /// Parameters used (computed torque's `ω` retuned at this point).
    pub params: Vec<f64>,
    /// One run per sweep scenario.
    pub runs: Vec<RunMetrics>,
}

/// Everything the study measured.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Study {
    /// The sizes.
    pub sizes: Sizes,
    /// Steady-window start (s).
    pub window_start: f64,
    /// Relative TOST margin.
    pub tost_margin: f64,
    /// Seed of the scenario streams.
    pub seed: u64,
    /// The distribution per robot.
    pub distributions: Vec<(Robot, Distribution)>,
    /// Tunings.
    pub tuned: Vec<Tuned>,
    /// Held-out cells.
    pub cells: Vec<Cell>,
    /// Pareto sweeps.
    pub pareto: Vec<ParetoLaw>,
    /// Frontiers.
    pub frontier: Vec<Frontier>,
    /// Model-error sweep.
    pub model_error: Vec<ModelErrorCell>,
    /// Simulations run.
    pub runs: u64,
    /// Wall time (s).
    pub wall_s: f64,
    /// rayon threads.
    pub threads: usize,
}

impl Study {
    /// The cell of `(robot, condition, law)`.
    pub fn cell(&self, r: Robot, c: Condition, l: Law) -> Option<&Cell> {
        self.cells
            .iter()
            .find(|x| x.robot == r && x.condition == c && x.law == l)
    }

    /// The tuning of `(robot, law)`.
    pub fn tuning(&self, r: Robot, l: Law) -> Option<&Tuned> {
        self.tuned.iter().find(|x| x.robot == r && x.law == l)
    }
}
