//! The design of the comparison study: the robots ([`Robot`]), the laws
//! ([`Law`]) and the parameters each is tuned over ([`Law::space`]), the
//! conditions ([`Condition`]) and the study's sizes and options
//! ([`Sizes`], [`CompareOptions`]). Types and their scenario edits only;
//! the runs are in [`crate::compare::simulate`] and
//! [`crate::compare::run`].

use std::path::PathBuf;

use crate::sweep::Engine;
use serde::{Deserialize, Serialize};
use sim::config::{
    ActuatorConfig, ControllerKind, ControllerModel, NetworkKind, PerJoint, ScenarioConfig,
    Tau2Config, TorqueLimits,
};

/// The robots of the study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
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

    /// The link at whose origin the payload and the tool force act.
    pub(crate) fn tool_link(self) -> &'static str {
        match self {
            Robot::TwoLink => "tool",
            Robot::Panda => "panda_link8",
        }
    }

    /// The base scenario file, relative to `models/`.
    pub fn base_file(self) -> &'static str {
        match self {
            Robot::TwoLink => "xia2019-2link/paper-dcrbf.toml",
            Robot::Panda => "panda/panda-iblf-dcrbf.toml",
        }
    }

    /// Actuator torque limits of the limited condition (N·m per joint):
    /// 2-link `[30, 8]` (the paper run's peaks are 22 and 2.7 N·m, so the
    /// tuned laws' larger demands saturate); Panda its URDF's efforts
    /// (87 N·m on joints 1–4, 12 N·m on 5–7).
    pub(crate) fn torque_limits(self) -> TorqueLimits {
        match self {
            Robot::TwoLink => TorqueLimits::Values(PerJoint::Each(vec![30.0, 8.0])),
            Robot::Panda => TorqueLimits::Source("urdf".into()),
        }
    }

    /// Peak of each joint's torque pulse in the impulsive condition (N·m).
    pub(crate) fn pulse(self, n: usize) -> Vec<f64> {
        match self {
            Robot::TwoLink => vec![20.0, 5.0],
            Robot::Panda => (0..n).map(|i| if i < 4 { 20.0 } else { 3.0 }).collect(),
        }
    }
}

/// The conditions of the study. Add a condition by adding a variant here,
/// to [`Condition::ALL`], [`Condition::name`], [`Condition::key`] and its
/// edit in [`Condition::apply`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Condition {
    /// The sampled scenario as it is.
    Nominal,
    /// Every joint's reference scaled so that `|offset − c| + Σ|a| =
    /// 0.95 k_a` (within 5 % of the barrier); the initial state keeps its
    /// sampled offset from the scaled reference (`x1(0) = x_d(0)` where
    /// that offset would put it beyond 0.97 k_a).
    NearBarrier,
    /// Torque pulses of [`IMPULSE_WIDTH`] s at [`IMPULSE_TIMES`] on every
    /// joint (peak `Robot::pulse`, sign away from the barrier centre at the
    /// reference's position then, i.e. toward the nearer barrier).
    Impulsive,
    /// Actuator torque limits on (`[actuator] limits`, docs/actuators.md;
    /// the nominal condition is the same without them).
    ActuatorLimits,
    /// Near the barrier with impulses and actuator limits together.
    Stress,
}

/// Largest computed-torque `ω` the tuner may reach (rad/s): `ω² ≤`
/// `sim::limits::MAX_PD_GAIN` (1e8), so the sampled-stability wall, not
/// the simulator's sanity bound, brackets it.
pub const OMEGA_HARD_MAX: f64 = 9999.0;
/// Smallest `κ` (`K_i = κω³`) the tuner may reach: the integral's pole is
/// near `−κω`, so at `ω ≤ 1e3` rad/s its time constant exceeds 100 s, longer
/// than any run: integral action is off.
pub const KAPPA_HARD_MIN: f64 = 1e-5;
/// Largest `κ`: Routh–Hurwitz `K_p K_d > K_i` is `κ < 2`.
pub const KAPPA_HARD_MAX: f64 = 1.9;

/// Times of the impulsive condition's pulses (s).
pub const IMPULSE_TIMES: [f64; 3] = [2.0, 6.0, 9.0];
/// Width of each pulse (s).
pub const IMPULSE_WIDTH: f64 = 0.05;

impl Condition {
    /// All conditions, in report order.
    pub const ALL: [Condition; 5] = [
        Condition::Nominal,
        Condition::NearBarrier,
        Condition::Impulsive,
        Condition::ActuatorLimits,
        Condition::Stress,
    ];

    /// Name in tables.
    pub fn name(self) -> &'static str {
        match self {
            Condition::Nominal => "nominal",
            Condition::NearBarrier => "reference within 5 % of k_a",
            Condition::Impulsive => "impulsive disturbances",
            Condition::ActuatorLimits => "actuator limits on",
            Condition::Stress => "near barrier + impulses + limits",
        }
    }

    /// A short key (`metrics.json`, Python's `compare(conditions=[…])`,
    /// figure labels).
    pub fn key(self) -> &'static str {
        match self {
            Condition::Nominal => "nominal",
            Condition::NearBarrier => "near_barrier",
            Condition::Impulsive => "impulsive",
            Condition::ActuatorLimits => "actuator_limits",
            Condition::Stress => "stress",
        }
    }

    /// Whether the condition adds torque pulses.
    pub fn impulsive(self) -> bool {
        matches!(self, Condition::Impulsive | Condition::Stress)
    }

    /// Applies the condition's edit to a variant's controller and plant
    /// configurations (`ka`, `centre` the barrier of the robot).
    pub(crate) fn apply(
        self,
        robot: Robot,
        control: &mut ScenarioConfig,
        plant: &mut ScenarioConfig,
        ka: &[f64],
        centre: &[f64],
    ) {
        let near = matches!(self, Condition::NearBarrier | Condition::Stress);
        let limits = matches!(self, Condition::ActuatorLimits | Condition::Stress);
        for c in [control, plant] {
            if near {
                // x(0) keeps its sampled offset from the (new) reference
                let before: Vec<(f64, f64)> = c
                    .reference
                    .joints
                    .iter()
                    .map(|j| {
                        let (x, v, _) = j.eval(0.0);
                        (x, v)
                    })
                    .collect();
                for (i, j) in c.reference.joints.iter_mut().enumerate() {
                    let room = 0.95 * ka[i] - (j.offset - centre[i]).abs();
                    let sum: f64 = j.terms.iter().map(|h| h.amplitude.abs()).sum();
                    if sum > 0.0 && room > 0.0 {
                        let f = room / sum;
                        j.terms.iter_mut().for_each(|h| h.amplitude *= f);
                    }
                }
                for (i, j) in c.reference.joints.iter().enumerate() {
                    let (xd, vd, _) = j.eval(0.0);
                    let mut x = xd + (c.initial.x1[i] - before[i].0);
                    if (x - centre[i]).abs() >= 0.97 * ka[i] {
                        x = xd;
                    }
                    c.initial.x1[i] = x;
                    if let Some(x2) = &mut c.initial.x2 {
                        x2[i] = vd + (x2[i] - before[i].1);
                    }
                }
            }
            if limits {
                c.actuator = Some(ActuatorConfig {
                    limits: Some(robot.torque_limits()),
                    ..ActuatorConfig::default()
                });
            }
        }
    }
}

/// The laws of the study (issue 24: today's and issue 23's baselines).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Law {
    /// iBLF + DCRBF (the paper).
    IblfDcrbf,
    /// iBLF + conventional RBF (2-link only: `2^{4n}` nodes do not fit the Panda).
    IblfRbf,
    /// iBLF + constant regressor (`[network] kind = "constant"`).
    IblfConstant,
    /// iBLF without a network.
    IblfNone,
    /// Saturation-aware iBLF + DCRBF (`iblf_saturation_aware`, `k_xi = 10`, `b_xi = 1`).
    IblfSatAware,
    /// Log-BLF + DCRBF.
    LogBlfDcrbf,
    /// Plain backstepping + DCRBF (no barrier).
    BacksteppingDcrbf,
    /// Backstepping + leaky integral of `z` (`backstepping_leaky_integral`).
    LeakyIntegral,
    /// Slotine–Li adaptive control (`slotine_li`, nominal model's `θ̂(0)`).
    SlotineLi,
    /// Computed torque on the nominal model.
    ComputedTorque,
    /// Computed torque + integral action (`computed_torque_integral`).
    CtIntegral,
    /// PD + gravity compensation on the nominal model.
    PdGravity,
}

impl Law {
    /// Every law, in report order.
    pub const ALL: [Law; 12] = [
        Law::IblfDcrbf,
        Law::IblfRbf,
        Law::IblfConstant,
        Law::IblfNone,
        Law::IblfSatAware,
        Law::LogBlfDcrbf,
        Law::BacksteppingDcrbf,
        Law::LeakyIntegral,
        Law::SlotineLi,
        Law::ComputedTorque,
        Law::CtIntegral,
        Law::PdGravity,
    ];

    /// Name in tables.
    pub fn name(self) -> &'static str {
        match self {
            Law::IblfDcrbf => "iBLF + DCRBF",
            Law::IblfRbf => "iBLF + RBF",
            Law::IblfConstant => "iBLF + constant regressor",
            Law::IblfNone => "iBLF, no network",
            Law::IblfSatAware => "saturation-aware iBLF + DCRBF",
            Law::LogBlfDcrbf => "log-BLF + DCRBF",
            Law::BacksteppingDcrbf => "backstepping + DCRBF",
            Law::LeakyIntegral => "backstepping + leaky integral",
            Law::SlotineLi => "Slotine–Li",
            Law::ComputedTorque => "computed torque",
            Law::CtIntegral => "computed torque + integral",
            Law::PdGravity => "PD + gravity",
        }
    }

    /// A short key (`metrics.json`).
    pub fn key(self) -> &'static str {
        match self {
            Law::IblfDcrbf => "iblf_dcrbf",
            Law::IblfRbf => "iblf_rbf",
            Law::IblfConstant => "iblf_constant",
            Law::IblfNone => "iblf_none",
            Law::IblfSatAware => "iblf_saturation_aware",
            Law::LogBlfDcrbf => "log_blf_dcrbf",
            Law::BacksteppingDcrbf => "backstepping_dcrbf",
            Law::LeakyIntegral => "backstepping_leaky_integral",
            Law::SlotineLi => "slotine_li",
            Law::ComputedTorque => "computed_torque",
            Law::CtIntegral => "computed_torque_integral",
            Law::PdGravity => "pd_gravity",
        }
    }

    /// Whether the law runs on `robot`.
    pub fn runs_on(self, robot: Robot) -> bool {
        !(self == Law::IblfRbf && robot == Robot::Panda)
    }

    /// True for the laws with a barrier (iBLF variants, log-BLF).
    pub fn has_barrier(self) -> bool {
        matches!(
            self,
            Law::IblfDcrbf
                | Law::IblfRbf
                | Law::IblfConstant
                | Law::IblfNone
                | Law::IblfSatAware
                | Law::LogBlfDcrbf
        )
    }

    /// True for the laws that use the robot's (nominal) model.
    pub fn is_model_based(self) -> bool {
        matches!(
            self,
            Law::SlotineLi | Law::ComputedTorque | Law::CtIntegral | Law::PdGravity
        )
    }

    /// The tuned parameters, `(name, lo, hi, start)` of the initial search
    /// box (log scale) and the start point; the first is the law's *main
    /// gain* (the Pareto sweep's). Factors multiply the base scenario's
    /// value; `ω` is absolute (rad/s, `K_p = ω²`, `K_d = 2ω`, hard limit
    /// [`OMEGA_HARD_MAX`]); `κ` sets `K_i = κ ω³` (hard limits
    /// [`KAPPA_HARD_MIN`] and `κ ≤` [`KAPPA_HARD_MAX`]: Routh–Hurwitz
    /// `K_p K_d > K_i` is `κ < 2`). The adaptation gains (`Q`, `q_i`, `γ`)
    /// start at 3 × the shipped value in a box reaching 3000 ×, and `ω` at
    /// 100 rad/s in `[10, 3000]`: each box reaches past the sampled loop's
    /// stability wall (a one-off probe of the training scenarios: on the
    /// Panda, iBLF + DCRBF at `Q` × 1000 stopped at its barrier within 20 ms
    /// at each `k2` factor probed, 1 to 16; on the 2-link arm computed
    /// torque + integral diverged at `ω = 1000`), so the optimum is
    /// bracketed by the wall without a widening. The study of commit
    /// 19a02d1c, whose boxes ended at 300 × and `ω = 300`, left five Panda
    /// `Q` cells on the upper edge with the 48 evaluations spent; `κ` starts
    /// at 0.01 in `[1e-4, 1]` (that study's 2-link `κ` stopped on the lower
    /// edge 1e-3 of `[1e-3, 1]`, while `J` at `ω = 300` is lowest near
    /// `κ = 0.01`).
    pub fn space(self) -> Vec<(&'static str, f64, f64, f64)> {
        match self {
            Law::IblfNone => vec![("k2 factor", 0.5, 16.0, 1.0)],
            Law::ComputedTorque => vec![("omega", 10.0, 3000.0, 100.0)],
            Law::CtIntegral => vec![("omega", 10.0, 3000.0, 100.0), ("kappa", 1e-4, 1.0, 0.01)],
            Law::PdGravity => vec![("gain factor", 0.5, 16.0, 1.0)],
            Law::SlotineLi => vec![
                ("kd factor", 0.5, 16.0, 1.0),
                ("gamma factor", 0.3, 3000.0, 3.0),
            ],
            Law::LeakyIntegral => vec![
                ("k2 factor", 0.5, 16.0, 1.0),
                ("q_i factor", 0.3, 3000.0, 3.0),
            ],
            _ => vec![
                ("k2 factor", 0.5, 16.0, 1.0),
                ("Q factor", 0.3, 3000.0, 3.0),
            ],
        }
    }

    /// The law's *base* (shipped) point in [`Law::space`]'s order: every
    /// factor 1 (the base scenario's gains), computed torque's `ω = 30`
    /// rad/s and `κ = 0.3` (no shipped value: the centre of the original
    /// box). The sampling-rate and delay frontier is measured here.
    pub fn base_point(self) -> Vec<f64> {
        self.space()
            .iter()
            .map(|(name, ..)| match *name {
                "omega" => 30.0,
                "kappa" => 0.3,
                _ => 1.0,
            })
            .collect()
    }

    /// Why the tuner may not widen past `param`'s hard limit on the lower
    /// (`lower = true`) or upper side: the text the report prints beside a
    /// cell whose chosen point sits on it.
    pub fn hard_limit_reason(self, param: &str, lower: bool) -> String {
        match (param, lower) {
            ("omega", false) => format!(
                "sim bounds K_p = ω² by {:e} (MAX_PD_GAIN)",
                sim::limits::MAX_PD_GAIN
            ),
            ("kappa", false) => "Routh–Hurwitz: K_i < K_p K_d is κ < 2".into(),
            ("kappa", true) => format!(
                "integral off is optimal: hard edge at the law's degenerate case (κ → 0 is computed torque; at κ = {KAPPA_HARD_MIN:e} the integral's time constant 1/(κω) exceeds the run at every ω ≤ 1e3 rad/s)"
            ),
            (_, true) => {
                "1e-3 × the initial box's lower edge (a gain → 0 turns the term off)".into()
            }
            (_, false) => "no hard upper limit".into(),
        }
    }
    /// The scenario of this law with parameters `p` (in [`Law::space`]'s
    /// order) on a variant's controller configuration `base` (the robot's
    /// iBLF + DCRBF scenario). The model-based laws use `controller.model =
    /// "plant"` of `base`, i.e. the nominal model of [`crate::compare::scenarios`].
    pub fn config(self, base: &ScenarioConfig, robot: Robot, p: &[f64]) -> ScenarioConfig {
        let mut c = base.clone();
        let scale = |v: &mut Vec<f64>, f: f64| v.iter_mut().for_each(|x| *x *= f);
        let scale_pj = |p: &mut Option<PerJoint>, f: f64| match p {
            Some(PerJoint::All(v)) => *v *= f,
            Some(PerJoint::Each(v)) => v.iter_mut().for_each(|x| *x *= f),
            None => {}
        };
        let n = c.initial.x1.len();
        let pd = |c: &mut ScenarioConfig, kp: Vec<f64>, kd: Vec<f64>, kind: ControllerKind| {
            c.controller.kind = kind;
            c.controller.kp = Some(kp);
            c.controller.kd = Some(kd);
            c.controller.k1.clear();
            c.controller.k2.clear();
            c.controller.model = ControllerModel::Plant;
            c.network.kind = NetworkKind::None;
        };
        match self {
            Law::IblfNone => {
                scale(&mut c.controller.k2, p[0]);
                c.network.kind = NetworkKind::None;
            }
            Law::ComputedTorque | Law::CtIntegral => {
                let w = p[0];
                let ct = self == Law::ComputedTorque;
                let kind = if ct {
                    ControllerKind::ComputedTorque
                } else {
                    ControllerKind::Registered("computed_torque_integral".into())
                };
                pd(&mut c, vec![w * w; n], vec![2.0 * w; n], kind);
                if !ct {
                    c.controller
                        .params
                        .insert("ki".into(), toml::Value::Float(p[1] * w * w * w));
                }
            }
            Law::PdGravity => {
                let (k1, k2) = (c.controller.k1.clone(), c.controller.k2.clone());
                let kp = k1.iter().zip(&k2).map(|(a, b)| p[0] * a * b).collect();
                let kd = k2.iter().map(|b| p[0] * b).collect();
                pd(&mut c, kp, kd, ControllerKind::PdGravity);
            }
            Law::SlotineLi => {
                let (k1, k2) = (c.controller.k1.clone(), c.controller.k2.clone());
                c.controller.kind = ControllerKind::Registered("slotine_li".into());
                c.controller.kd = Some(k2.iter().map(|b| p[0] * b).collect());
                c.controller.k1.clear();
                c.controller.k2.clear();
                c.controller.model = ControllerModel::Plant;
                let lambda =
                    toml::Value::Array(k1.iter().map(|x| toml::Value::Float(*x)).collect());
                c.controller.params.insert("lambda".into(), lambda);
                c.controller
                    .params
                    .insert("gamma".into(), toml::Value::Float(p[1]));
                c.network.kind = NetworkKind::None;
            }
            Law::LeakyIntegral => {
                scale(&mut c.controller.k2, p[0]);
                c.controller.kind =
                    ControllerKind::Registered("backstepping_leaky_integral".into());
                let (q, th) = match robot {
                    Robot::TwoLink => (200.0, 0.0025),
                    Robot::Panda => (50.0, 0.01),
                };
                c.controller
                    .params
                    .insert("q_i".into(), toml::Value::Float(q * p[1]));
                c.controller
                    .params
                    .insert("theta_i".into(), toml::Value::Float(th));
                c.network.kind = NetworkKind::None;
            }
            _ => {
                scale(&mut c.controller.k2, p[0]);
                scale_pj(&mut c.network.q, p[1]);
                match self {
                    Law::IblfRbf => {
                        c.network.kind = NetworkKind::Rbf;
                        c.network.normalise = false;
                    }
                    Law::IblfConstant => c.network.kind = NetworkKind::Constant,
                    Law::IblfSatAware => {
                        c.controller.kind =
                            ControllerKind::Registered("iblf_saturation_aware".into());
                        c.controller
                            .params
                            .insert("k_xi".into(), toml::Value::Float(10.0));
                        c.controller
                            .params
                            .insert("b_xi".into(), toml::Value::Float(1.0));
                    }
                    Law::LogBlfDcrbf => c.controller.kind = ControllerKind::LogBlf,
                    Law::BacksteppingDcrbf => c.controller.kind = ControllerKind::Backstepping,
                    _ => {}
                }
            }
        }
        if !matches!(
            c.controller.kind,
            ControllerKind::Iblf | ControllerKind::Registered(_)
        ) || matches!(self, Law::SlotineLi | Law::LeakyIntegral | Law::CtIntegral)
        {
            c.controller.tau2 = Tau2Config::MoorePenrose;
            c.controller.tau2_z_threshold = None;
        }
        c
    }
}

/// How big the study is: scenario counts, the tuner's budget, the sweeps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sizes {
    /// Training scenarios per robot (the tuner's).
    pub training: usize,
    /// Held-out scenarios per robot (the evaluation's).
    pub held_out: usize,
    /// Evaluations of `J` per law and robot (the same for every law).
    pub budget: usize,
    /// Simulated time of a 2-link run (s).
    pub duration_two_link: f64,
    /// Simulated time of a Panda run (s).
    pub duration_panda: f64,
    /// Factors on the tuned main gain in the Pareto sweep.
    pub pareto_factors: Vec<f64>,
    /// Held-out scenarios used by the Pareto sweep, the frontier and the
    /// model-error sweep (the first ones).
    pub sweep_scenarios: usize,
    /// Bisection steps of the frontier (per bound).
    pub frontier_steps: usize,
    /// The model-error sweep's points `(payload, inertia)`: an extra
    /// payload as a fraction of the arm's mass, and a factor on every
    /// link's mass and inertia (plant only).
    pub model_error_points: Vec<(f64, f64)>,
    /// Conditions of the Pareto sweep.
    pub pareto_conditions: Vec<Condition>,
    /// Evaluations of computed torque's `ω` at each model-error point.
    pub ct_budget: usize,
}

impl Sizes {
    /// The full study (`cargo xtask compare`).
    pub fn full() -> Self {
        Self {
            training: 10,
            held_out: 30,
            budget: 48,
            duration_two_link: 12.0,
            duration_panda: 8.0,
            pareto_factors: vec![0.25, 0.5, 1.0, 2.0, 4.0],
            sweep_scenarios: 6,
            frontier_steps: 5,
            model_error_points: vec![(0.0, 1.0), (0.5, 1.0), (1.0, 1.0), (0.0, 0.5), (0.0, 1.5)],
            pareto_conditions: vec![Condition::Nominal],
            ct_budget: 8,
        }
    }

    /// `cargo xtask compare --quick` (CI): few scenarios, short runs.
    pub fn quick() -> Self {
        Self {
            training: 2,
            held_out: 4,
            budget: 4,
            duration_two_link: 4.0,
            duration_panda: 2.0,
            pareto_factors: vec![0.5, 1.0, 2.0],
            sweep_scenarios: 2,
            frontier_steps: 2,
            model_error_points: vec![(0.0, 1.0), (1.0, 1.0)],
            pareto_conditions: vec![Condition::Nominal],
            ct_budget: 3,
        }
    }

    pub(crate) fn duration(&self, r: Robot) -> f64 {
        match r {
            Robot::TwoLink => self.duration_two_link,
            Robot::Panda => self.duration_panda,
        }
    }
}

/// Options of [`crate::compare::compare`].
#[derive(Debug, Clone, PartialEq)]
pub struct CompareOptions {
    /// Output directory, replaced as a whole. Default `out/compare`.
    pub out: PathBuf,
    /// The workspace's `models/` directory. Default `models`.
    pub models_dir: PathBuf,
    /// Robots studied; default both.
    pub robots: Vec<Robot>,
    /// Conditions studied; default all ([`Condition::ALL`]).
    pub conditions: Vec<Condition>,
    /// Laws studied (each where [`Law::runs_on`]); default all.
    pub laws: Vec<Law>,
    /// The sizes; default [`Sizes::full`].
    pub sizes: Sizes,
    /// Seed of the scenario streams; default 24 (the issue).
    pub seed: u64,
    /// Start of the steady-state metrics window (s); the transient window
    /// is `[0, window_start)`. Default 5.
    pub window_start: f64,
    /// Relative TOST margin: two laws "track alike" when the mean paired
    /// difference of their RMS e lies within `±margin ×` the first law's
    /// mean, at 5 %. Default 0.1.
    pub tost_margin: f64,
    /// Whether to run the Pareto sweep, the frontier and the model-error
    /// sweep (default true).
    pub sweeps: bool,
    /// The simulation engine of every run (`cargo xtask compare --engine`):
    /// [`Engine::Batched`] (default) steps the runs of one evaluation in
    /// lockstep groups of `control::batch::LANES` (one rayon task per
    /// group), the runs with an actuator or a sensing delay on the
    /// single-run engine inside their batch; [`Engine::Single`] runs each
    /// on the single-run engine (one task per run). The metrics are the
    /// same (docs/compare.md, "Engines").
    pub engine: Engine,
}

impl Default for CompareOptions {
    fn default() -> Self {
        Self::new(PathBuf::from("out/compare"), PathBuf::from("models"))
    }
}

impl CompareOptions {
    /// The full study on both robots, written to `out`.
    pub fn new(out: PathBuf, models_dir: PathBuf) -> Self {
        Self {
            out,
            models_dir,
            robots: Robot::ALL.to_vec(),
            conditions: Condition::ALL.to_vec(),
            laws: Law::ALL.to_vec(),
            sizes: Sizes::full(),
            seed: 24,
            window_start: 5.0,
            tost_margin: 0.1,
            sweeps: true,
            engine: Engine::Batched,
        }
    }

    /// The `--quick` study (CI): [`Sizes::quick`], window start 1 s.
    pub fn quick(out: PathBuf, models_dir: PathBuf) -> Self {
        Self {
            sizes: Sizes::quick(),
            window_start: 1.0,
            ..Self::new(out, models_dir)
        }
    }
}
