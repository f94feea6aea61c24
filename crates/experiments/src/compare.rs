//! The controller comparison study (`cargo xtask compare`, issue 13;
//! design in `docs/compare.md`): controllers × conditions × noise seeds on
//! the paper's 2-link arm and the 7-DOF Panda, every learning parameter
//! tuned by a small stated grid on *training* seeds for one objective, the
//! results reported on *held-out* seeds.
//!
//! * Controllers ([`ControllerId`]): iBLF + DCRBF, iBLF + conventional RBF
//!   (2-link only: `2^{4n}` nodes do not fit for the Panda), both with and
//!   without input normalisation (`network.input_normalisation`), the
//!   regressor-scale-matched RBF (paper gains only; scale from
//!   [`crate::fig6::regressor_stats`]), iBLF without a network,
//!   log-BLF + DCRBF, plain backstepping + DCRBF, and the model-based
//!   references computed torque and PD + gravity compensation
//!   ([`sim::model_based`]).
//! * Conditions ([`Condition`]): the paper's gains, low gains, a 30 %
//!   payload mismatch, the barrier stress, an incommensurate disturbance,
//!   measurement noise.
//! * Tuning ([`tune`]): the grid of [`grid`] on [`TrainingSeeds`] for
//!   `J = mean_i RMS e_i + λ ∫ Σ τ_i² dt` ([`CompareOptions::effort_penalty`]);
//!   [`TrainingSeeds`] can only be taken from a [`SeedSets`], whose two sets
//!   are disjoint by construction, so tuning cannot read a held-out seed.
//!
//! Every run goes through [`crate::run_scenario`] (a scenario built with
//! [`sim::Scenario::from_config`]); the runs of one phase are spread over
//! rayon's pool. [`compare`] writes `report.md`, `metrics.json` and the
//! figures ([`crate::compare_report`]) into one [`sim::output::StagedDir`].

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context as _, Result, bail};
use rayon::prelude::*;
use serde::Serialize;
use sim::config::{
    ControllerKind, ControllerModel, NetworkKind, PayloadConfig, ScenarioConfig, Tau2Config,
};
use sim::{Scenario, Signal};

use crate::Progress;

/// The robots of the study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Robot {
    /// The paper's planar 2-link arm (`models/xia2019-2link/paper-dcrbf.toml`).
    TwoLink,
    /// The 7-DOF Franka Panda (`models/panda/panda-iblf-dcrbf.toml`).
    Panda,
}

impl Robot {
    /// Both robots.
    pub const ALL: [Robot; 2] = [Robot::TwoLink, Robot::Panda];

    /// Name in tables and file names.
    pub fn name(self) -> &'static str {
        match self {
            Robot::TwoLink => "2-link",
            Robot::Panda => "panda",
        }
    }

    /// The link at whose origin the payload and the disturbance act.
    fn tool_link(self) -> &'static str {
        match self {
            Robot::TwoLink => "tool",
            Robot::Panda => "panda_link8",
        }
    }
}

/// The conditions of the study (issue 13's list).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Condition {
    /// The base scenario as it is (the paper's gains on the 2-link arm).
    PaperGains,
    /// Low gains: 2-link `k1 = [5, 3]`, `k2 = [10, 5]`; Panda `k1/4`,
    /// `max(k2/4, 1.5)`.
    LowGains,
    /// A payload of 30 % of the arm's mass at the tool link's origin that
    /// the model-based references do not know (`controller.model = "nominal"`).
    Mismatch,
    /// Low gains and a large tip force pushing toward the barrier (2-link:
    /// `tests/scenarios/barrier-disturbance.toml`; Panda: 30 N down);
    /// the iBLF uses the smooth τ2 (NOTES erratum 5).
    BarrierStress,
    /// The disturbance's frequency 1 rad/s replaced by √2 rad/s
    /// (incommensurate with the reference's).
    Incommensurate,
    /// Gaussian measurement noise of 1e-4 rad on `x1` and 1e-2 rad/s on `x2`.
    MeasurementNoise,
}

impl Condition {
    /// All conditions, in report order.
    pub const ALL: [Condition; 6] = [
        Condition::PaperGains,
        Condition::LowGains,
        Condition::Mismatch,
        Condition::BarrierStress,
        Condition::Incommensurate,
        Condition::MeasurementNoise,
    ];

    /// Name in tables.
    pub fn name(self) -> &'static str {
        match self {
            Condition::PaperGains => "paper gains",
            Condition::LowGains => "low gains",
            Condition::Mismatch => "30 % payload mismatch",
            Condition::BarrierStress => "barrier stress",
            Condition::Incommensurate => "incommensurate disturbance",
            Condition::MeasurementNoise => "measurement noise",
        }
    }

    /// A one-word name for figure axes.
    pub fn short_name(self) -> &'static str {
        match self {
            Condition::PaperGains => "paper",
            Condition::LowGains => "low gains",
            Condition::Mismatch => "mismatch",
            Condition::BarrierStress => "stress",
            Condition::Incommensurate => "incomm.",
            Condition::MeasurementNoise => "noise",
        }
    }

    /// True when the plant differs from the model the references use.
    pub fn has_mismatch(self) -> bool {
        self == Condition::Mismatch
    }
}

/// The controllers of the study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerId {
    /// iBLF + DCRBF (the paper).
    IblfDcrbf,
    /// iBLF + DCRBF at the paper's `Q`, `θ`, untuned (paper gains, 2-link
    /// only): the reference of the regressor-scale-matched comparison.
    IblfDcrbfPaper,
    /// iBLF + DCRBF with `network.input_normalisation = true`.
    IblfDcrbfNormalised,
    /// iBLF + conventional RBF (2-link only).
    IblfRbf,
    /// iBLF + conventional RBF, input normalised (2-link only).
    IblfRbfNormalised,
    /// iBLF + conventional RBF with `Q × r`, `θ / r`, `r = ‖S′‖²/‖S‖²`
    /// measured on the DCRBF's run (paper gains, 2-link only; untuned).
    IblfRbfMatched,
    /// iBLF without a network.
    IblfNone,
    /// Log-BLF + DCRBF.
    LogBlfDcrbf,
    /// Plain backstepping (no barrier) + DCRBF.
    BacksteppingDcrbf,
    /// Plain backstepping without a network (the barrier-stress baseline of
    /// `tests/scenarios/barrier-disturbance.toml`).
    BacksteppingNone,
    /// Computed torque on robot-model's dynamics.
    ComputedTorque,
    /// PD + gravity compensation on robot-model's dynamics.
    PdGravity,
}

impl ControllerId {
    /// Every controller, in report order.
    pub const ALL: [ControllerId; 12] = [
        ControllerId::IblfDcrbf,
        ControllerId::IblfDcrbfPaper,
        ControllerId::IblfDcrbfNormalised,
        ControllerId::IblfRbf,
        ControllerId::IblfRbfNormalised,
        ControllerId::IblfRbfMatched,
        ControllerId::IblfNone,
        ControllerId::LogBlfDcrbf,
        ControllerId::BacksteppingDcrbf,
        ControllerId::BacksteppingNone,
        ControllerId::ComputedTorque,
        ControllerId::PdGravity,
    ];

    /// Name in tables.
    pub fn name(self) -> &'static str {
        match self {
            ControllerId::IblfDcrbf => "iBLF + DCRBF",
            ControllerId::IblfDcrbfPaper => "iBLF + DCRBF, paper's Q, θ (untuned)",
            ControllerId::IblfDcrbfNormalised => "iBLF + DCRBF, normalised input",
            ControllerId::IblfRbf => "iBLF + RBF",
            ControllerId::IblfRbfNormalised => "iBLF + RBF, normalised input",
            ControllerId::IblfRbfMatched => "iBLF + RBF, regressor scale matched",
            ControllerId::IblfNone => "iBLF, no network",
            ControllerId::LogBlfDcrbf => "log-BLF + DCRBF",
            ControllerId::BacksteppingDcrbf => "backstepping + DCRBF",
            ControllerId::BacksteppingNone => "backstepping, no network",
            ControllerId::ComputedTorque => "computed torque",
            ControllerId::PdGravity => "PD + gravity",
        }
    }

    /// True for the laws with a barrier (iBLF, log-BLF).
    pub fn has_barrier(self) -> bool {
        !matches!(
            self,
            ControllerId::BacksteppingDcrbf
                | ControllerId::BacksteppingNone
                | ControllerId::ComputedTorque
                | ControllerId::PdGravity
        )
    }

    /// True when the controller carries a network.
    pub fn has_network(self) -> bool {
        !matches!(
            self,
            ControllerId::IblfNone
                | ControllerId::BacksteppingNone
                | ControllerId::ComputedTorque
                | ControllerId::PdGravity
        )
    }

    /// True for the variants with `network.input_normalisation`.
    pub fn is_normalised(self) -> bool {
        matches!(
            self,
            ControllerId::IblfDcrbfNormalised | ControllerId::IblfRbfNormalised
        )
    }

    fn is_rbf(self) -> bool {
        matches!(
            self,
            ControllerId::IblfRbf | ControllerId::IblfRbfNormalised | ControllerId::IblfRbfMatched
        )
    }

    /// Whether the study runs this controller on `robot` in `condition`.
    pub fn runs_in(self, robot: Robot, condition: Condition) -> bool {
        match self {
            ControllerId::IblfRbfMatched | ControllerId::IblfDcrbfPaper => {
                robot == Robot::TwoLink && condition == Condition::PaperGains
            }
            c if c.is_rbf() => robot == Robot::TwoLink,
            _ => true,
        }
    }
}

/// One point of a tuning grid: factors applied to the base scenario's
/// `Q_γ`, `θ_γ` (network controllers) or `k2` (the no-network iBLF).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tuning {
    /// Factor on `network.q`.
    pub q_factor: f64,
    /// Factor on `network.theta`.
    pub theta_factor: f64,
    /// Factor on `controller.k2`.
    pub k2_factor: f64,
    /// Model-based references: computed torque's bandwidth `ω` (rad/s,
    /// `K_p = ω²`, `K_d = 2ω`), or PD + gravity's factor on `(K_p, K_d) =
    /// (k1 k2, k2)`; 0 elsewhere.
    pub gain: f64,
}

impl Tuning {
    /// No change.
    pub const IDENTITY: Tuning = Tuning {
        q_factor: 1.0,
        theta_factor: 1.0,
        k2_factor: 1.0,
        gain: 0.0,
    };
}

/// Factors on `network.q` in the network controllers' tuning grid.
pub const Q_FACTORS: [f64; 2] = [1.0, 5.0];
/// Factors on `network.theta` in the network controllers' tuning grid.
pub const THETA_FACTORS: [f64; 2] = [1.0, 0.1];
/// Factors on `controller.k2` for the laws without a network.
pub const K2_FACTORS: [f64; 3] = [1.0, 1.5, 3.0];
/// Computed torque's bandwidths `ω` (rad/s; `K_p = ω²`, `K_d = 2ω`).
pub const CT_OMEGAS: [f64; 3] = [10.0, 30.0, 100.0];
/// PD + gravity's factors `f` on `(K_p, K_d) = (k1 k2, k2)`.
pub const PD_FACTORS: [f64; 3] = [1.0, 3.0, 10.0];

/// The stated tuning grid of `c` (the identity first for the paper's
/// laws): network controllers `Q ×` [`Q_FACTORS`] `× θ ×` [`THETA_FACTORS`]
/// (4 points); the no-network laws `k2 ×` [`K2_FACTORS`]; computed torque
/// `ω ∈` [`CT_OMEGAS`]; PD + gravity `(K_p, K_d) = f·(k1 k2, k2)`, `f ∈`
/// [`PD_FACTORS`]; the matched RBF and the paper's untuned DCRBF are not
/// tuned (they are defined by the paper's settings and the measured scale).
pub fn grid(c: ControllerId) -> Vec<Tuning> {
    let each = |v: &[f64], f: fn(f64) -> Tuning| v.iter().map(|&x| f(x)).collect();
    match c {
        ControllerId::IblfNone | ControllerId::BacksteppingNone => each(&K2_FACTORS, |k| Tuning {
            k2_factor: k,
            ..Tuning::IDENTITY
        }),
        ControllerId::ComputedTorque => each(&CT_OMEGAS, |w| Tuning {
            gain: w,
            ..Tuning::IDENTITY
        }),
        ControllerId::PdGravity => each(&PD_FACTORS, |f| Tuning {
            gain: f,
            ..Tuning::IDENTITY
        }),
        ControllerId::IblfRbfMatched | ControllerId::IblfDcrbfPaper => vec![Tuning::IDENTITY],
        _ => {
            let mut v = Vec::new();
            for q in Q_FACTORS {
                for th in THETA_FACTORS {
                    v.push(Tuning {
                        q_factor: q,
                        theta_factor: th,
                        ..Tuning::IDENTITY
                    });
                }
            }
            v
        }
    }
}

/// Whether `t` lies on the edge of `c`'s grid in the direction of more
/// aggressive learning or feedback (the largest `Q` or `k2` factor, the
/// smallest `θ` factor, the largest model-based gain): a chosen point there
/// means the grid did not bracket the optimum.
pub fn on_aggressive_edge(c: ControllerId, t: &Tuning) -> bool {
    let max = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    match c {
        ControllerId::IblfRbfMatched | ControllerId::IblfDcrbfPaper => false,
        ControllerId::IblfNone | ControllerId::BacksteppingNone => t.k2_factor == max(&K2_FACTORS),
        ControllerId::ComputedTorque => t.gain == max(&CT_OMEGAS),
        ControllerId::PdGravity => t.gain == max(&PD_FACTORS),
        _ => t.q_factor == max(&Q_FACTORS) || t.theta_factor == min(&THETA_FACTORS),
    }
}

/// `{a, b, c}` for the report's statement of the grid.
pub fn set_text(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x}")).collect();
    format!("{{{}}}", items.join(", "))
}

/// The training and held-out noise seeds, disjoint by construction.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct SeedSets {
    training: Vec<u64>,
    held_out: Vec<u64>,
}

/// The training seeds: only [`SeedSets::training`] makes one, so a function
/// taking `&TrainingSeeds` (the tuner) never sees a held-out seed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TrainingSeeds(Vec<u64>);

impl TrainingSeeds {
    /// The seeds.
    pub fn seeds(&self) -> &[u64] {
        &self.0
    }
}

impl SeedSets {
    /// Two non-empty, disjoint sets of seeds.
    ///
    /// # Errors
    /// If a set is empty or a seed is in both.
    pub fn new(training: Vec<u64>, held_out: Vec<u64>) -> Result<Self> {
        if training.is_empty() || held_out.is_empty() {
            bail!("the training and the held-out seed sets must both be non-empty");
        }
        if let Some(s) = training.iter().find(|s| held_out.contains(s)) {
            bail!("seed {s} is both a training and a held-out seed");
        }
        Ok(Self { training, held_out })
    }

    /// The seeds the tuner may use.
    pub fn training(&self) -> TrainingSeeds {
        TrainingSeeds(self.training.clone())
    }

    /// The seeds the results are reported on.
    pub fn held_out(&self) -> &[u64] {
        &self.held_out
    }
}

impl Default for SeedSets {
    /// Training `{1, 2}`, held out `{101, 102, 103}` (sized for the
    /// 15-minute budget of `cargo xtask compare` on a 2-core machine).
    fn default() -> Self {
        Self {
            training: vec![1, 2],
            held_out: vec![101, 102, 103],
        }
    }
}

/// Options of [`compare`].
#[derive(Debug, Clone, PartialEq)]
pub struct CompareOptions {
    /// Output directory (the runner's default `out/compare`).
    pub out: PathBuf,
    /// The workspace's `models/` directory (base scenarios and URDFs).
    pub models_dir: PathBuf,
    /// Robots studied; default both.
    pub robots: Vec<Robot>,
    /// Conditions studied; default all six.
    pub conditions: Vec<Condition>,
    /// Controllers studied (each where [`ControllerId::runs_in`]); default all.
    pub controllers: Vec<ControllerId>,
    /// Training and held-out seeds.
    pub seeds: SeedSets,
    /// Simulated time of a 2-link run (s); default 30 (the paper's).
    pub duration_two_link: f64,
    /// Simulated time of a Panda run (s); default 20 (its scenario's).
    pub duration_panda: f64,
    /// Start of the metrics window (s); default 5 (the paper's inset). The
    /// window ends at the run's duration.
    pub window_start: f64,
    /// `λ` of the objective `J = mean_i RMS e_i + λ ∫Σ τ_i² dt`
    /// (rad per N²·m²·s); default 1e-7.
    pub effort_penalty: f64,
}

impl CompareOptions {
    /// The full study: both robots, every condition and controller, default
    /// seeds and durations, written to `out`.
    pub fn new(out: PathBuf, models_dir: PathBuf) -> Self {
        Self {
            out,
            models_dir,
            robots: Robot::ALL.to_vec(),
            conditions: Condition::ALL.to_vec(),
            controllers: ControllerId::ALL.to_vec(),
            seeds: SeedSets::default(),
            duration_two_link: 30.0,
            duration_panda: 20.0,
            window_start: 5.0,
            effort_penalty: 1e-7,
        }
    }

    fn duration(&self, r: Robot) -> f64 {
        match r {
            Robot::TwoLink => self.duration_two_link,
            Robot::Panda => self.duration_panda,
        }
    }
}

/// What one run measured (per-joint vectors in model joint order; rad,
/// N·m, s).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunResult {
    /// Noise seed.
    pub seed: u64,
    /// True when the run lasted the whole duration.
    pub completed: bool,
    /// `sim::Outcome` as text (`Completed`, `BarrierReached { … }`, …).
    pub outcome: String,
    /// RMS `e` over the metrics window (rad), NaN if the window is empty.
    pub rms_e: Vec<f64>,
    /// max `|e|` over the whole run (rad).
    pub max_abs_e: Vec<f64>,
    /// Samples at or past the barrier (some joint).
    pub violations: u64,
    /// min `k_a − |x1 − c|` over the run (rad).
    pub min_margin: Vec<f64>,
    /// max `|τ|` (N·m).
    pub max_abs_tau: Vec<f64>,
    /// `∫ Σ_i τ_i² dt` over the run (N²·m²·s), rectangle rule on the held τ.
    pub int_tau2: f64,
    /// Median wall time of one control step (ns; measured, machine-dependent).
    pub step_ns: f64,
    /// The objective `J` (rad); +∞ for a run that stopped early.
    pub objective: f64,
}

/// Mean and extreme values of one controller over the held-out seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Aggregate {
    /// Runs (held-out seeds).
    pub runs: usize,
    /// Runs that stopped early.
    pub stopped: usize,
    /// Mean over seeds of the window RMS `e` (rad), per joint.
    pub rms_e: Vec<f64>,
    /// Max over seeds of max `|e|` (rad), per joint.
    pub max_abs_e: Vec<f64>,
    /// Total violation samples.
    pub violations: u64,
    /// Min over seeds of the barrier margin (rad), per joint.
    pub min_margin: Vec<f64>,
    /// Max over seeds of max `|τ|` (N·m), per joint.
    pub max_abs_tau: Vec<f64>,
    /// Mean over seeds of `∫Σ τ² dt` (N²·m²·s).
    pub int_tau2: f64,
    /// Mean over seeds of the median step time (ns).
    pub step_ns: f64,
    /// Mean over seeds of `J` (rad).
    pub objective: f64,
}

impl Aggregate {
    /// Mean over joints of [`rms_e`](Self::rms_e) (rad).
    pub fn mean_rms_e(&self) -> f64 {
        mean(&self.rms_e)
    }
}

/// One controller in one condition on one robot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Entry {
    /// Robot.
    pub robot: Robot,
    /// Condition.
    pub condition: Condition,
    /// Controller.
    pub controller: ControllerId,
    /// The chosen grid point.
    pub tuning: Tuning,
    /// The parameters it stands for, as text (`Q = …, θ = …`).
    pub parameters: String,
    /// Mean `J` on the training seeds of every grid point (grid order).
    pub training_objective: Vec<f64>,
    /// The held-out runs.
    pub runs: Vec<RunResult>,
    /// Their aggregate.
    pub aggregate: Aggregate,
}

/// The regressor scale measured for the matched comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RegressorScale {
    /// Mean of `‖S′(Z)‖²/‖S(Z)‖²` over the DCRBF run's samples `Z`
    /// ([`crate::fig6::regressor_stats`]).
    pub ratio: f64,
    /// Samples used.
    pub samples: usize,
    /// The seed of the run the samples came from (a training seed).
    pub seed: u64,
}

/// The study's results.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// Training and held-out seeds.
    pub seeds: SeedSets,
    /// `λ` of the objective.
    pub effort_penalty: f64,
    /// Simulated time per robot (s).
    pub durations: Vec<(Robot, f64)>,
    /// Metrics window start (s).
    pub window_start: f64,
    /// The 2-link regressor scale at the paper's settings, if measured.
    pub regressor_scale: Option<RegressorScale>,
    /// Every (robot, condition, controller), in report order.
    pub entries: Vec<Entry>,
    /// Simulations run (tuning + measurement + held-out).
    pub runs: usize,
    /// Wall time of all runs (s).
    pub wall_s: f64,
    /// rayon threads.
    pub threads: usize,
}

impl Comparison {
    /// The entry of `(robot, condition, controller)`, if run.
    pub fn entry(&self, r: Robot, c: Condition, k: ControllerId) -> Option<&Entry> {
        self.entries
            .iter()
            .find(|e| e.robot == r && e.condition == c && e.controller == k)
    }
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

/// The base scenario of `robot` (its file's config and directory).
fn base(models: &Path, robot: Robot) -> Result<(ScenarioConfig, PathBuf)> {
    let path = match robot {
        Robot::TwoLink => models.join("xia2019-2link/paper-dcrbf.toml"),
        Robot::Panda => models.join("panda/panda-iblf-dcrbf.toml"),
    };
    let s = Scenario::from_file(&path).with_context(|| format!("loading {}", path.display()))?;
    Ok((s.config().clone(), s.base_dir().to_path_buf()))
}

/// The base scenario of `robot` in `condition` (iBLF + DCRBF, before the
/// controller is chosen).
///
/// # Errors
/// If a base file cannot be read.
pub fn condition_config(
    models: &Path,
    robot: Robot,
    condition: Condition,
    duration: f64,
    window_start: f64,
) -> Result<(ScenarioConfig, PathBuf)> {
    let (mut c, dir) = base(models, robot)?;
    let n = c.initial.x1.len();
    let low = |c: &mut ScenarioConfig| match robot {
        Robot::TwoLink => {
            c.controller.k1 = vec![5.0, 3.0];
            c.controller.k2 = vec![10.0, 5.0];
        }
        Robot::Panda => {
            c.controller.k1.iter_mut().for_each(|k| *k /= 4.0);
            c.controller
                .k2
                .iter_mut()
                .for_each(|k| *k = (*k / 4.0).max(1.5));
        }
    };
    match condition {
        Condition::PaperGains => {}
        Condition::LowGains => low(&mut c),
        Condition::Mismatch => {
            let model = sim::Scenario::from_config(c.clone(), &dir, "mass")?;
            let mass = 0.3 * model.model().total_mass();
            c.robot.payloads.push(PayloadConfig {
                link: robot.tool_link().into(),
                mass,
                com: [0.0; 3],
            });
        }
        Condition::BarrierStress => match robot {
            Robot::TwoLink => {
                let file = models.join("../tests/scenarios/barrier-disturbance.toml");
                let s = Scenario::from_file(&file)
                    .with_context(|| format!("loading {}", file.display()))?;
                let b = s.config();
                c.reference = b.reference.clone();
                c.initial = b.initial.clone();
                c.controller.k1 = b.controller.k1.clone();
                c.controller.k2 = b.controller.k2.clone();
                c.controller.k_a = b.controller.k_a.clone();
                c.controller.tau2 = Tau2Config::Smooth;
                c.disturbance = b.disturbance.clone();
            }
            Robot::Panda => {
                low(&mut c);
                let z = c
                    .disturbance
                    .force
                    .iter_mut()
                    .find(|f| f.axis == sim::config::Axis::Z);
                if let Some(z) = z {
                    z.offset = 30.0;
                }
            }
        },
        Condition::Incommensurate => {
            for f in &mut c.disturbance.force {
                for h in &mut f.terms {
                    if h.omega == 1.0 {
                        h.omega = std::f64::consts::SQRT_2;
                    }
                }
            }
        }
        Condition::MeasurementNoise => {
            c.disturbance.measurement_noise_x1 = 1e-4;
            c.disturbance.measurement_noise_x2 = 1e-2;
        }
    }
    c.duration = duration;
    c.output.metrics_window = [window_start.min(duration), duration];
    c.output.trace_decimation = 1;
    c.output.approximation_samples = false;
    debug_assert_eq!(c.initial.x1.len(), n);
    Ok((c, dir))
}

/// The scenario of controller `k` at grid point `t` on a condition's base
/// `c`. The model-based references' gains ([`Tuning::gain`]): computed
/// torque `K_p = ω²`, `K_d = 2ω` (critically damped); PD + gravity `f` times
/// `K_p = k1 k2`, `K_d = k2` (the linear part of backstepping's `−k2 (ė +
/// k1 e)`). In the mismatch condition they use the nominal model. `matched_ratio` is `r` of [`ControllerId::IblfRbfMatched`].
pub fn controller_config(
    c: &ScenarioConfig,
    k: ControllerId,
    t: Tuning,
    mismatch: bool,
    matched_ratio: f64,
) -> ScenarioConfig {
    let mut c = c.clone();
    let nw = &mut c.network;
    let scale = |p: &mut Option<sim::config::PerJoint>, f: f64| {
        if let Some(p) = p {
            match p {
                sim::config::PerJoint::All(v) => *v *= f,
                sim::config::PerJoint::Each(v) => v.iter_mut().for_each(|x| *x *= f),
            }
        }
    };
    scale(&mut nw.q, t.q_factor);
    scale(&mut nw.theta, t.theta_factor);
    c.controller.k2.iter_mut().for_each(|x| *x *= t.k2_factor);
    nw.input_normalisation = k.is_normalised();
    if !nw.input_normalisation {
        nw.input_range = None;
    }
    if k.is_rbf() {
        nw.kind = NetworkKind::Rbf;
        // The conventional RBF has no normalised variant of its regressor.
        nw.normalise = false;
    }
    if k == ControllerId::IblfRbfMatched {
        scale(&mut nw.q, matched_ratio);
        scale(&mut nw.theta, 1.0 / matched_ratio);
    }
    match k {
        ControllerId::LogBlfDcrbf => c.controller.kind = ControllerKind::LogBlf,
        ControllerId::BacksteppingDcrbf => c.controller.kind = ControllerKind::Backstepping,
        ControllerId::BacksteppingNone => {
            c.controller.kind = ControllerKind::Backstepping;
            c.network.kind = NetworkKind::None;
        }
        ControllerId::IblfNone => nw.kind = NetworkKind::None,
        ControllerId::ComputedTorque | ControllerId::PdGravity => {
            let (k1, k2) = (c.controller.k1.clone(), c.controller.k2.clone());
            let ct = k == ControllerId::ComputedTorque;
            c.controller.kind = if ct {
                ControllerKind::ComputedTorque
            } else {
                ControllerKind::PdGravity
            };
            let (w, f) = (t.gain, t.gain);
            c.controller.kp = Some(if ct {
                vec![w * w; k1.len()]
            } else {
                k1.iter().zip(&k2).map(|(a, b)| f * a * b).collect()
            });
            c.controller.kd = Some(if ct {
                vec![2.0 * w; k1.len()]
            } else {
                k2.iter().map(|b| f * b).collect()
            });
            c.controller.k1.clear();
            c.controller.k2.clear();
            c.controller.model = if mismatch {
                ControllerModel::Nominal
            } else {
                ControllerModel::Plant
            };
            c.network.kind = NetworkKind::None;
        }
        _ => {}
    }
    if !matches!(c.controller.kind, ControllerKind::Iblf) {
        c.controller.tau2 = Tau2Config::MoorePenrose;
        c.controller.tau2_z_threshold = None;
    }
    c
}

/// Runs one scenario and measures it.
///
/// # Errors
/// If the scenario does not validate or cannot be set up.
pub fn measure(
    config: &ScenarioConfig,
    dir: &Path,
    name: &str,
    seed: u64,
    penalty: f64,
) -> Result<RunResult> {
    let mut s = Scenario::from_config(config.clone(), dir, name)
        .with_context(|| format!("the study's scenario {name} is invalid"))?;
    s.seed = seed;
    let out = crate::run_scenario(&s, name, None)?;
    let m = &out.metrics;
    let tau = out.trace.raw(Signal::Tau);
    let int_tau2 = tau.iter().map(|x| x * x).sum::<f64>() * s.controller_period();
    let completed = out.outcome.is_completed();
    let rms_e = if m.samples_window == 0 {
        vec![f64::NAN; m.rms_e.len()]
    } else {
        m.rms_e_window.clone()
    };
    let objective = if completed {
        mean(&rms_e) + penalty * int_tau2
    } else {
        f64::INFINITY
    };
    Ok(RunResult {
        seed,
        completed,
        outcome: format!("{:?}", out.outcome),
        rms_e,
        max_abs_e: m.max_abs_e.clone(),
        violations: m.violations,
        min_margin: m.min_barrier_margin.clone(),
        max_abs_tau: m.max_abs_tau.clone(),
        int_tau2,
        step_ns: m.step_time_ns_median,
        objective,
    })
}

/// The aggregate of runs over seeds.
pub fn aggregate(runs: &[RunResult]) -> Aggregate {
    let n = runs.first().map_or(0, |r| r.rms_e.len());
    let per = |f: &dyn Fn(&RunResult) -> &Vec<f64>, pick: fn(f64, f64) -> f64, init: f64| {
        (0..n)
            .map(|j| runs.iter().map(|r| f(r)[j]).fold(init, pick))
            .collect::<Vec<_>>()
    };
    let k = runs.len().max(1) as f64;
    Aggregate {
        runs: runs.len(),
        stopped: runs.iter().filter(|r| !r.completed).count(),
        rms_e: (0..n)
            .map(|j| runs.iter().map(|r| r.rms_e[j]).sum::<f64>() / k)
            .collect(),
        max_abs_e: per(&|r| &r.max_abs_e, f64::max, 0.0),
        violations: runs.iter().map(|r| r.violations).sum(),
        min_margin: per(&|r| &r.min_margin, f64::min, f64::INFINITY),
        max_abs_tau: per(&|r| &r.max_abs_tau, f64::max, 0.0),
        int_tau2: runs.iter().map(|r| r.int_tau2).sum::<f64>() / k,
        step_ns: runs.iter().map(|r| r.step_ns).sum::<f64>() / k,
        objective: runs.iter().map(|r| r.objective).sum::<f64>() / k,
    }
}

/// One tuning problem: a controller's grid on a condition.
struct Problem {
    robot: Robot,
    condition: Condition,
    controller: ControllerId,
    base: ScenarioConfig,
    dir: PathBuf,
}

/// The grid index with the smallest mean training objective (the first on
/// ties; stopped runs count +∞), and every point's mean objective.
///
/// `evaluate(point, seed)` runs grid point `point` with `seed`; [`tune`]
/// calls it with the training seeds only.
pub fn tune(
    points: usize,
    training: &TrainingSeeds,
    evaluate: impl Fn(usize, u64) -> f64 + Sync,
) -> (usize, Vec<f64>) {
    let jobs: Vec<(usize, u64)> = (0..points)
        .flat_map(|p| training.seeds().iter().map(move |&s| (p, s)))
        .collect();
    let values: Vec<f64> = jobs.par_iter().map(|&(p, s)| evaluate(p, s)).collect();
    let k = training.seeds().len();
    let means: Vec<f64> = values.chunks(k).map(mean).collect();
    let mut best = 0;
    for (i, m) in means.iter().enumerate() {
        if *m < means[best] {
            best = i;
        }
    }
    (best, means)
}

fn parameters(c: &ScenarioConfig) -> String {
    let pj = |p: &Option<sim::config::PerJoint>| match p {
        Some(sim::config::PerJoint::All(v)) => crate::report::num(*v),
        Some(sim::config::PerJoint::Each(v)) => crate::report::per_joint(v),
        None => "—".into(),
    };
    let ct = &c.controller;
    if ct.kind.is_model_based() {
        let v = |o: &Option<Vec<f64>>| crate::report::per_joint(o.as_deref().unwrap_or(&[]));
        return format!("Kp = {}, Kd = {}", v(&ct.kp), v(&ct.kd));
    }
    let mut s = format!(
        "k1 = {}, k2 = {}",
        crate::report::per_joint(&ct.k1),
        crate::report::per_joint(&ct.k2)
    );
    if c.network.kind != NetworkKind::None {
        s.push_str(&format!(
            ", Q = {}, θ = {}",
            pj(&c.network.q),
            pj(&c.network.theta)
        ));
    }
    s
}

/// The regressor scale of the DCRBF (`dcrbf`) against the conventional RBF
/// (`rbf`) of two validated scenarios over the samples `z` (rows of `4n`):
/// [`crate::fig6::regressor_stats`]'s mean of `‖S′(Z)‖²/‖S(Z)‖²`.
///
/// # Errors
/// If either scenario has no network of the expected kind, or as
/// [`crate::fig6::regressor_stats`].
pub fn regressor_ratio(dcrbf: &Scenario, rbf: &Scenario, z: &[f64]) -> Result<f64> {
    use control::Network;
    let net = |s: &Scenario| {
        s.controller_spec()
            .network
            .as_ref()
            .map(|n| n.network.clone())
    };
    let (Some(Network::Dcrbf(d)), Some(Network::Rbf(r))) = (net(dcrbf), net(rbf)) else {
        bail!("the regressor scale needs a DCRBF and a conventional RBF scenario");
    };
    Ok(crate::fig6::regressor_stats(&r, &d, z)?.mean_scale)
}

/// Measures the 2-link regressor scale at the paper's settings on the
/// first training seed: the iBLF + DCRBF run's network inputs `Z` fed to
/// both networks.
fn measure_scale(
    base: &ScenarioConfig,
    dir: &Path,
    training: &TrainingSeeds,
) -> Result<RegressorScale> {
    let seed = training.seeds()[0];
    let mut c = controller_config(base, ControllerId::IblfDcrbf, Tuning::IDENTITY, false, 1.0);
    c.output.approximation_samples = true;
    let mut s = Scenario::from_config(c.clone(), dir, "regressor-scale-dcrbf")?;
    s.seed = seed;
    let out = crate::run_scenario(&s, "regressor-scale", None)?;
    let samples = out
        .fig6
        .context("the regressor-scale run collected no samples")?;
    let rc = controller_config(base, ControllerId::IblfRbf, Tuning::IDENTITY, false, 1.0);
    let rbf = Scenario::from_config(rc, dir, "regressor-scale-rbf")?;
    let ratio = regressor_ratio(&s, &rbf, &samples.z)?;
    Ok(RegressorScale {
        ratio,
        samples: samples.len(),
        seed,
    })
}

/// The range `r` of every network input (`4n`, joint-major `[x1 − c, x2,
/// α, α̇]`, rad, rad/s, rad/s, rad/s²): the max absolute value on the iBLF +
/// DCRBF run of `base` with the first training seed (at least 1e-6).
///
/// # Errors
/// If the scenario does not validate.
pub fn input_ranges(
    base: &ScenarioConfig,
    dir: &Path,
    training: &TrainingSeeds,
) -> Result<Vec<f64>> {
    let c = controller_config(base, ControllerId::IblfDcrbf, Tuning::IDENTITY, false, 1.0);
    let mut s = Scenario::from_config(c, dir, "input-range-pilot")?;
    s.seed = training.seeds()[0];
    let out = crate::run_scenario(&s, "input-range-pilot", None)?;
    let n = s.dof();
    let centre = s.barrier_centre();
    let sigs = [Signal::X1, Signal::X2, Signal::Alpha, Signal::AlphaDot];
    let mut r = vec![1e-6_f64; 4 * n];
    for (k, sig) in sigs.iter().enumerate() {
        for row in out.trace.raw(*sig).chunks_exact(n) {
            for (j, v) in row.iter().enumerate() {
                let v = if k == 0 { v - centre[j] } else { *v };
                r[4 * j + k] = r[4 * j + k].max(v.abs());
            }
        }
    }
    Ok(r)
}

/// Runs the study and returns its results (no files; [`compare`] writes
/// them). `progress` is called as `(phase, runs done, runs in the phase)`.
///
/// # Errors
/// If a base scenario cannot be read or a study scenario does not validate.
pub fn run_study(opts: &CompareOptions, progress: Option<Progress<'_>>) -> Result<Comparison> {
    let t0 = Instant::now();
    let training = opts.seeds.training();
    let penalty = opts.effort_penalty;
    let mut problems: Vec<Problem> = Vec::new();
    for &robot in &opts.robots {
        for &condition in &opts.conditions {
            let (base, dir) = condition_config(
                &opts.models_dir,
                robot,
                condition,
                opts.duration(robot),
                opts.window_start,
            )?;
            for &controller in &opts.controllers {
                if controller.runs_in(robot, condition) {
                    problems.push(Problem {
                        robot,
                        condition,
                        controller,
                        base: base.clone(),
                        dir: dir.clone(),
                    });
                }
            }
        }
    }
    // The input ranges of the normalised variants: measured on a pilot run
    // of iBLF + DCRBF (first training seed) in the same condition.
    let mut pilots: Vec<(Robot, Condition, Vec<f64>)> = Vec::new();
    let mut runs = 0usize;
    for p in problems.iter_mut().filter(|p| p.controller.is_normalised()) {
        let known = pilots
            .iter()
            .find(|(r, c, _)| *r == p.robot && *c == p.condition)
            .map(|(_, _, v)| v.clone());
        let ranges = match known {
            Some(v) => v,
            None => {
                runs += 1;
                let v = input_ranges(&p.base, &p.dir, &training)?;
                pilots.push((p.robot, p.condition, v.clone()));
                v
            }
        };
        p.base.network.input_range = Some(ranges);
    }
    // Validate every scenario before anything runs.
    for p in &problems {
        let c = controller_config(
            &p.base,
            p.controller,
            grid(p.controller)[0],
            p.condition.has_mismatch(),
            1.0,
        );
        Scenario::from_config(c, &p.dir, "check").with_context(|| {
            format!(
                "{} / {} / {}",
                p.robot.name(),
                p.condition.name(),
                p.controller.name()
            )
        })?;
    }
    let counter = std::sync::atomic::AtomicU64::new(0);
    // 1. The regressor scale (training seed).
    let regressor_scale = match problems
        .iter()
        .find(|p| p.controller == ControllerId::IblfRbfMatched)
    {
        Some(p) => {
            runs += 1;
            Some(measure_scale(&p.base, &p.dir, &training)?)
        }
        None => None,
    };
    let ratio = regressor_scale.as_ref().map_or(1.0, |r| r.ratio);
    // 2. Tuning on the training seeds.
    let tune_total: u64 = problems
        .iter()
        .map(|p| (grid(p.controller).len() * training.seeds().len()) as u64)
        .filter(|&k| k > training.seeds().len() as u64)
        .sum();
    let mut chosen = Vec::with_capacity(problems.len());
    for p in &problems {
        let points = grid(p.controller);
        if points.len() == 1 {
            chosen.push((points[0], Vec::new()));
            continue;
        }
        let mismatch = p.condition.has_mismatch();
        let (best, means) = tune(points.len(), &training, |i, seed| {
            let c = controller_config(&p.base, p.controller, points[i], mismatch, ratio);
            let j =
                measure(&c, &p.dir, "tuning", seed, penalty).map_or(f64::INFINITY, |r| r.objective);
            let k = counter.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            if let Some(cb) = progress {
                cb("tuning", k, tune_total);
            }
            j
        });
        runs += points.len() * training.seeds().len();
        chosen.push((points[best], means));
    }
    // 3. The held-out runs.
    counter.store(0, std::sync::atomic::Ordering::Relaxed);
    let held = opts.seeds.held_out();
    let jobs: Vec<(usize, u64)> = (0..problems.len())
        .flat_map(|i| held.iter().map(move |&s| (i, s)))
        .collect();
    let total = jobs.len() as u64;
    let results: Vec<Result<RunResult>> = jobs
        .par_iter()
        .map(|&(i, seed)| {
            let p = &problems[i];
            let c = controller_config(
                &p.base,
                p.controller,
                chosen[i].0,
                p.condition.has_mismatch(),
                ratio,
            );
            let r = measure(&c, &p.dir, "held-out", seed, penalty);
            let k = counter.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            if let Some(cb) = progress {
                cb("held-out", k, total);
            }
            r
        })
        .collect();
    runs += jobs.len();
    let mut results = results.into_iter();
    let mut entries = Vec::with_capacity(problems.len());
    for (p, (tuning, training_objective)) in problems.iter().zip(chosen) {
        let rs = (0..held.len())
            .map(|_| results.next().context("missing run")?)
            .collect::<Result<Vec<_>>>()?;
        let c = controller_config(
            &p.base,
            p.controller,
            tuning,
            p.condition.has_mismatch(),
            ratio,
        );
        entries.push(Entry {
            robot: p.robot,
            condition: p.condition,
            controller: p.controller,
            tuning,
            parameters: parameters(&c),
            training_objective,
            aggregate: aggregate(&rs),
            runs: rs,
        });
    }
    Ok(Comparison {
        seeds: opts.seeds.clone(),
        effort_penalty: penalty,
        durations: opts.robots.iter().map(|&r| (r, opts.duration(r))).collect(),
        window_start: opts.window_start,
        regressor_scale,
        entries,
        runs,
        wall_s: t0.elapsed().as_secs_f64(),
        threads: rayon::current_num_threads(),
    })
}

/// What [`compare`] ran and wrote.
#[derive(Debug, Clone)]
pub struct CompareResult {
    /// The output directory.
    pub out: PathBuf,
    /// `report.md`'s text.
    pub markdown: String,
    /// The results.
    pub comparison: Comparison,
}

/// Runs the study ([`run_study`]) and writes `report.md`, `metrics.json`
/// (with provenance) and the figures `compare-<robot>.{png,svg}` into
/// `opts.out`, replaced as a whole ([`sim::output::StagedDir`]).
///
/// # Errors
/// As [`run_study`], or if an output cannot be written.
pub fn compare(opts: &CompareOptions, progress: Option<Progress<'_>>) -> Result<CompareResult> {
    let stage = sim::output::StagedDir::begin(&opts.out).map_err(|e| anyhow::anyhow!("{e}"))?;
    let comparison = run_study(opts, progress)?;
    let markdown = crate::compare_report::markdown(&comparison);
    let dir = stage.path();
    stage
        .write_file("report.md", markdown.as_bytes())
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let json = crate::compare_report::metrics_json(&comparison, &opts.models_dir)?;
    stage
        .write_file("metrics.json", json.as_bytes())
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    crate::compare_report::figures(dir, &comparison)?;
    stage.commit().map_err(|e| anyhow::anyhow!("{e}"))?;
    Ok(CompareResult {
        out: opts.out.clone(),
        markdown,
        comparison,
    })
}
