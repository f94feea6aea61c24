//! The scaling study ([`scaling`]; the runner's `cargo xtask scaling`): how
//! the DCRBF and the conventional RBF scale with the number of joints `n`,
//! measured rather than asserted.
//!
//! For `n = 1..=N` (default 7) and both networks (`m = 2` levels per input,
//! `d = 4` inputs per joint, the paper's grid) it reports
//!
//! * **nodes** (`n·m^d` for the DCRBF, eq. 34–36; `m^{dn}` for the
//!   conventional RBF, eq. 23–29), **weights** (`nodes × n` outputs) and
//!   **bytes** (`8·(weights + one regressor)`), all in overflow-checked `u128`;
//! * the **median control-step time**: one [`control::Controller::compute`]
//!   (regressor + τ) plus one [`control::Controller::adapt`] (weight update)
//!   of an [`control::IblfController`], timed over batches of steps cycling
//!   through precomputed in-barrier states, median over several repetitions;
//! * the **closed-loop real-time factor**: the same controller (fresh
//!   weights) at 1 kHz on an `n`-joint chain in sim's [`sim::Simulation`]
//!   (RK4 plant at 1 ms, zero-order hold, no disturbance; the same loop as a
//!   scenario run, trace and metrics included), `RTF = simulated time / wall
//!   time`. The chain is the first `n` joints of the
//!   7-DOF Panda (`models/panda/panda.urdf`, the other joints locked at
//!   their nominal pose, see below) or, with `--generated-chain` or when that file is missing, a
//!   generated spatial chain of `n` 1 kg links with alternating axes.
//!
//! A conventional entry whose bytes exceed `--max-bytes` (default 1 GiB, nn's
//! default limit) is reported as infeasible with the bytes it would need; nn's
//! own [`nn::NnError::TooLarge`] is reported the same way. A closed loop whose
//! estimated wall time exceeds `--rtf-budget` seconds is skipped with its
//! estimate.
//!
//! Outputs (atomic): `<out>/scaling.md`, `<out>/scaling.json` (entries with an
//! extra `rtf` field, plus the machine notes) and `<out>/scaling.{png,svg}`.
//! With `--json` the last stdout line is exactly
//! `[{"dof":n,"network":"dcrbf"|"rbf","nodes":…,"weights":…,"bytes":…,"step_ns":…|null,"infeasible":null|"reason"},…]`.
//!
//! The joint barrier is centred on each joint's range: the controller sees
//! `x1 = q − c` with `c` the mid-range, and `k_a` is 90 % of the half-range,
//! so the symmetric iBLF constraint `|x1| < k_a` is the URDF range shrunk by
//! 10 % (the Panda's joints 4 and 6 have ranges that exclude 0). The nominal
//! pose puts each joint a quarter of `k_a` off mid-range, alternating in sign
//! (so that the Panda's joints 1 and 3 are not collinear); the reference is
//! that pose plus `a_i sin(ω_i t)`, `a_i = min(0.1 k_a, 0.2)` rad. Gains:
//! `k1 = 10`, `k2_i = max(2, 50/(M⁻¹)_ii)` at the nominal pose, `Q = 10`,
//! `θ = 0.1`, smooth τ2, Fig. 2 input layout, zero initial weights; the
//! DCRBF is normalised unless `--normalise false`.

use anyhow::{Context as _, bail};
use control::{
    BoxedController, Controller, ControllerSpec, InputLayout, LawSpec, NetworkSpec, Reference,
    Tau2Form,
};
use nn::{ConventionalRbf, Dcrbf, GridSpec, RbfNetwork};
use robot_model::{Data, LoadOptions, Model};
use serde::Serialize;
use sim::config::WeightScheme;
use sim::disturbance::Force;
use sim::plant::Plant as SimPlant;
use sim::reference::{Harmonic, SinusoidSum, Trig};
use sim::run::LoopOptions;
use sim::{Simulation, SinusoidReference};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use plot::log::{Panel, Series, write_panels};

use crate::timing::median;

/// One forward-dynamics call (ABA) on the `n`-joint chain, measured in this
/// run: a quarter of the plant's RK4 step (four ABAs plus a few vector
/// operations), ns. The yardstick of the step's cost; Pinocchio is not timed
/// here (a figure from another run is no comparison, docs/performance.md).
fn aba_ns(entries: &[Entry], n: usize) -> Option<f64> {
    find(entries, n, Network::Dcrbf)
        .and_then(|e| e.plant_step_ns)
        .map(|t| t / 4.0)
}

/// Levels per input dimension (the paper's `{−1, 1}`).
const LEVELS: [f64; 2] = [-1.0, 1.0];
/// Inputs per joint, `ξ_j = [x1_j, x2_j, α_j, α̇_j]`.
const D: usize = control::INPUTS_PER_JOINT;
/// Chain and controller period, s (1 kHz).
const DT: f64 = 1e-3;

/// Options of [`scaling`] (the runner's defaults in brackets).
#[derive(Debug, Clone, PartialEq)]
pub struct ScalingOptions {
    /// Largest number of joints N; rows are n = 1..=N.
    pub max_dof: usize,
    /// Output directory for scaling.md, scaling.json and the plot.
    pub out: PathBuf,
    /// Memory budget of one network (weights + regressor), bytes; larger
    /// entries are reported as infeasible. Default 1 GiB (nn's default limit).
    pub max_bytes: u64,
    /// Timed repetitions per entry (the median is reported); at least 3.
    pub repetitions: usize,
    /// Wall-clock target of one timed repetition, ms (sets the batch size).
    pub repetition_ms: f64,
    /// Simulated time of each closed-loop run, s.
    pub rtf_seconds: f64,
    /// Skip a closed-loop run whose estimated wall time exceeds this, s.
    pub rtf_budget: f64,
    /// URDF of the 7-DOF arm whose first n joints form the chain.
    pub urdf: Option<PathBuf>,
    /// Use a generated n-link chain instead of a prefix of the Panda.
    pub generated_chain: bool,
    /// Normalise the DCRBF regressor (nn's `normalise`; on by default because
    /// the printed regressor grows like (Σf)^{n−1}).
    pub normalise: bool,
}

/// What [`scaling`] measured and wrote.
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

/// Sizes of `net` for `n` joints, `m` levels per input, `d` inputs per joint;
/// `None` when a count overflows `u128`.
pub fn sizes(net: Network, n: usize, m: usize, d: usize) -> Option<Sizes> {
    let n128 = n as u128;
    let per_joint = (m as u128).checked_pow(u32::try_from(d).ok()?)?;
    let nodes = match net {
        Network::Dcrbf => per_joint.checked_mul(n128)?,
        Network::Rbf => per_joint.checked_pow(u32::try_from(n).ok()?)?,
    };
    let weights = nodes.checked_mul(n128)?;
    let bytes = weights.checked_add(nodes)?.checked_mul(8)?;
    Some(Sizes {
        nodes,
        weights,
        bytes,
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

/// The exact shape of one element of the `--json` line.
#[derive(Serialize)]
struct JsonRow<'a> {
    dof: usize,
    network: Network,
    nodes: u128,
    weights: u128,
    bytes: u128,
    step_ns: Option<f64>,
    infeasible: Option<&'a str>,
}

/// The `--json` line: the entries with exactly the keys of issue 6.
pub fn json_line(entries: &[Entry]) -> anyhow::Result<String> {
    let rows: Vec<JsonRow<'_>> = entries
        .iter()
        .map(|e| JsonRow {
            dof: e.dof,
            network: e.network,
            nodes: e.nodes,
            weights: e.weights,
            bytes: e.bytes,
            step_ns: e.step_ns,
            infeasible: e.infeasible.as_deref(),
        })
        .collect();
    Ok(serde_json::to_string(&rows)?)
}

/// Measures every (n, network) pair for `n = 1..=max_dof` and writes
/// `scaling.md`, `scaling.json` and `scaling.{png,svg}` into `args.out`.
/// `progress("n = …, dcrbf|rbf", entries done, total)` is called after each
/// entry.
///
/// # Errors
/// Out-of-range options, a URDF that cannot be loaded or has too few
/// joints, or a failed write.
pub fn scaling(
    args: &ScalingOptions,
    progress: Option<crate::Progress<'_>>,
) -> anyhow::Result<ScalingResult> {
    let mut notes = Vec::new();
    if args.max_dof == 0 || args.max_dof > nn::MAX_JOINTS {
        bail!(
            "--max-dof must be in 1..={}, got {}",
            nn::MAX_JOINTS,
            args.max_dof
        );
    }
    if !(args.rtf_seconds > 0.0 && args.rtf_seconds.is_finite()) {
        bail!("--rtf-seconds must be > 0, got {}", args.rtf_seconds);
    }
    if !(args.repetition_ms > 0.0 && args.repetition_ms.is_finite()) {
        bail!("--repetition-ms must be > 0, got {}", args.repetition_ms);
    }
    let urdf = args
        .urdf
        .clone()
        .unwrap_or_else(|| crate_root().join("models/panda/panda.urdf"));
    let arm = if args.generated_chain {
        None
    } else if urdf.exists() {
        let full = Model::from_urdf_file(&urdf, &LoadOptions::default())
            .with_context(|| format!("loading {}", urdf.display()))?;
        Some(Arm {
            path: urdf.clone(),
            full,
        })
    } else if args.urdf.is_some() {
        bail!("{} not found", urdf.display());
    } else {
        notes.push(format!(
            "{} not found, using a generated chain",
            urdf.display()
        ));
        None
    };
    if let Some(a) = arm.as_ref().filter(|a| a.full.nv() < args.max_dof) {
        bail!(
            "{} has {} joints, fewer than --max-dof {}",
            urdf.display(),
            a.full.nv(),
            args.max_dof
        );
    }
    let chain_desc = match &arm {
        Some(_) => format!(
            "first n joints of {} (the others locked at their nominal pose)",
            urdf.strip_prefix(crate_root()).unwrap_or(&urdf).display()
        ),
        None => {
            "generated n-link chain (1 kg, 0.3 m links along x, alternating z/y axes)".to_string()
        }
    };
    let mut entries = Vec::new();
    for n in 1..=args.max_dof {
        for net in [Network::Dcrbf, Network::Rbf] {
            let e = measure(args, arm.as_ref(), n, net)?;
            if let Some(p) = progress {
                let what = format!(
                    "n = {n}, {net:?}: step {}, RTF {}{}",
                    fmt_ns(e.step_ns),
                    fmt_rtf(e.rtf),
                    e.infeasible
                        .as_ref()
                        .or(e.rtf_note.as_ref())
                        .map_or_else(String::new, |n| format!(" ({n})"))
                );
                p(&what, entries.len() as u64 + 1, 2 * args.max_dof as u64);
            }
            entries.push(e);
        }
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let machine = machine_notes();
    let md = markdown(&entries, &chain_desc, &machine, args.normalise);
    plot::atomic::write(&args.out.join("scaling.md"), md.as_bytes())?;
    let json = serde_json::json!({
        "levels_per_input": LEVELS.len(),
        "inputs_per_joint": D,
        "chain": chain_desc,
        "normalised_dcrbf": args.normalise,
        "dt_s": DT,
        "rtf_seconds": args.rtf_seconds,
        "machine": machine,
        "entries": entries,
    });
    plot::atomic::write(
        &args.out.join("scaling.json"),
        (serde_json::to_string_pretty(&json)? + "\n").as_bytes(),
    )?;
    plot(&args.out, &entries)?;
    Ok(ScalingResult {
        entries,
        markdown: md,
        notes,
    })
}

/// The workspace root (the crate's grandparent), for default model paths.
fn crate_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn grid_spec() -> GridSpec {
    GridSpec::uniform(D, &LEVELS, std::f64::consts::SQRT_2)
}

/// Sizes, step time and RTF of one (n, network) pair.
fn measure(
    args: &ScalingOptions,
    arm: Option<&Arm>,
    n: usize,
    net: Network,
) -> anyhow::Result<Entry> {
    let s = sizes(net, n, LEVELS.len(), D).context("node count overflows u128")?;
    let mut entry = Entry {
        dof: n,
        network: net,
        nodes: s.nodes,
        weights: s.weights,
        bytes: s.bytes,
        step_ns: None,
        infeasible: None,
        rtf: None,
        rtf_note: None,
        regressor_ns: None,
        plant_step_ns: None,
    };
    if s.bytes > u128::from(args.max_bytes) {
        entry.infeasible = Some(format!(
            "needs {} ({} B) for weights + regressor, over the --max-bytes budget {}",
            human_bytes(s.bytes),
            s.bytes,
            human_bytes(u128::from(args.max_bytes))
        ));
        return Ok(entry);
    }
    let limit = nn::size::SizeLimit::new(u128::from(args.max_bytes));
    let plant = Chain::new(arm, n)?;
    let result = match net {
        Network::Dcrbf => Dcrbf::with_limit(n, &grid_spec(), args.normalise, n, limit)
            .map(|nw| time_and_run(args, &plant, nw, &mut entry)),
        Network::Rbf => ConventionalRbf::with_limit(n, &grid_spec(), n, limit)
            .map(|nw| time_and_run(args, &plant, nw, &mut entry)),
    };
    match result {
        // The weights themselves are allocated fallibly: a refusal is
        // infeasible, not an abort.
        Ok(Err(e)) if matches!(e.downcast_ref(), Some(nn::NnError::TooLarge { .. })) => {
            entry.infeasible = Some(e.to_string());
        }
        Ok(r) => r?,
        Err(e @ nn::NnError::TooLarge { .. }) => entry.infeasible = Some(e.to_string()),
        Err(e) => return Err(e).context("building the network"),
    }
    Ok(entry)
}

/// An n-joint chain with its reference and barrier, in controller coordinates.
/// The URDF a chain is cut from, and its full model (for names and limits).
struct Arm {
    path: PathBuf,
    full: Model,
}

struct Chain {
    model: Arc<Model>,
    /// Joint centre `c_i` (mid-range), rad: the controller sees `q − c`.
    centre: Vec<f64>,
    /// Barrier `k_a`, rad (90 % of the half-range).
    ka: Vec<f64>,
    /// The reference in joint coordinates, `x_d,i = c_i + o_i + a_i sin(ω_i t)`
    /// (rad): offset `o_i = ±k_a/4` off mid-range, amplitude
    /// `a_i = min(0.1 k_a, 0.2)`, `ω_i = 0.8 + 0.15 i` rad/s.
    reference: SinusoidReference,
    /// `k2_i = max(2, 50 s⁻¹ / (M⁻¹(q0))_ii)` (N·m·s/rad): a 50 rad/s velocity
    /// loop on the apparent inertia of every joint, so the spectral radius of
    /// `dt·M⁻¹K2` (≤ its trace) keeps the 1 kHz zero-order-hold loop stable.
    k2: Vec<f64>,
}

impl Chain {
    /// Nominal position of joint `i` with range `(lo, hi)`: a quarter of the
    /// barrier away from mid-range, alternating in sign along the chain, so
    /// that no two consecutive axes line up (the Panda's joints 1 and 3 are
    /// collinear at mid-range of joint 2).
    fn nominal(i: usize, (lo, hi): (f64, f64)) -> f64 {
        let sign = if i.is_multiple_of(2) { 1.0 } else { -1.0 };
        0.5 * (lo + hi) + sign * 0.25 * 0.45 * (hi - lo)
    }

    fn new(arm: Option<&Arm>, n: usize) -> anyhow::Result<Self> {
        let unlimited = (-std::f64::consts::PI, std::f64::consts::PI);
        let (model, ranges) = match arm {
            Some(Arm { path, full }) => {
                let mut opts = LoadOptions::default();
                let mut ranges = Vec::new();
                for (i, j) in full.joints().iter().enumerate() {
                    let r = j.limits.position.unwrap_or(unlimited);
                    if i < n {
                        ranges.push(r);
                    } else {
                        opts = opts.lock(&j.name, Self::nominal(i, r));
                    }
                }
                (Model::from_urdf_file(path, &opts)?, ranges)
            }
            None => (
                Model::from_urdf_str(&generated_chain(n), &LoadOptions::default())?,
                vec![(-2.5, 2.5); n],
            ),
        };
        anyhow::ensure!(
            model.nv() == n,
            "chain has {} joints, expected {n}",
            model.nv()
        );
        let centre: Vec<f64> = ranges.iter().map(|(lo, hi)| 0.5 * (lo + hi)).collect();
        let ka: Vec<f64> = ranges.iter().map(|(lo, hi)| 0.45 * (hi - lo)).collect();
        let offset: Vec<f64> = ranges
            .iter()
            .enumerate()
            .map(|(i, &r)| Self::nominal(i, r) - 0.5 * (r.0 + r.1))
            .collect();
        let reference = SinusoidReference::new(
            (0..n)
                .map(|i| SinusoidSum {
                    offset: centre[i] + offset[i],
                    terms: vec![Harmonic {
                        kind: Trig::Sin,
                        amplitude: (0.1 * ka[i]).min(0.2),
                        omega: 0.8 + 0.15 * i as f64,
                        phase: 0.0,
                    }],
                })
                .collect(),
        );
        let q0: Vec<f64> = centre.iter().zip(&offset).map(|(c, o)| c + o).collect();
        let mut data = Data::new(&model);
        let m = robot_model::crba(&model, &mut data, &q0).clone();
        let minv = m
            .try_inverse()
            .context("singular mass matrix at the nominal pose")?;
        let k2 = (0..n).map(|i| (50.0 / minv[(i, i)]).max(2.0)).collect();
        Ok(Self {
            model: Arc::new(model),
            centre,
            ka,
            reference,
            k2,
        })
    }

    fn n(&self) -> usize {
        self.ka.len()
    }

    /// Reference in controller coordinates at time `t`: `x_d − c`, `ẋ_d`, `ẍ_d`.
    fn reference(&self, t: f64, xd: &mut [f64], xdd: &mut [f64], xddd: &mut [f64]) {
        self.reference.eval_into(t, xd, xdd, xddd);
        for (x, c) in xd.iter_mut().zip(&self.centre) {
            *x -= c;
        }
    }

    /// The iBLF controller of the study on `network`, through control's
    /// one builder; the weights' bytes are checked against `limit` first.
    fn controller(
        &self,
        network: control::Network,
        limit: nn::size::SizeLimit,
    ) -> anyhow::Result<BoxedController> {
        let n = self.n();
        let len = network
            .num_nodes()
            .checked_mul(n)
            .context("weight count overflows usize")?;
        limit.check(|| "weights".into(), nn::size::checked_bytes(len as u128))?;
        let law = LawSpec::Iblf {
            tau2: Tau2Form::Smooth,
        };
        let mut spec = ControllerSpec::new(law, vec![10.0; n], self.k2.clone(), self.ka.clone());
        spec.network = Some(NetworkSpec {
            network,
            q: vec![10.0; n],
            theta: vec![0.1; n],
            initial_weight: 0.0,
        });
        Ok(spec.build()?)
    }
}

/// Times the control step, then runs the closed loop; fills `entry`.
fn time_and_run<N: RbfNetwork + Clone + Into<control::Network>>(
    args: &ScalingOptions,
    plant: &Chain,
    network: N,
    entry: &mut Entry,
) -> anyhow::Result<()> {
    let limit = nn::size::SizeLimit::new(u128::from(args.max_bytes));
    let mut ctrl = plant.controller(network.clone().into(), limit)?;
    let step = median_step_ns(
        ctrl.as_mut(),
        plant,
        args.repetitions.max(3),
        args.repetition_ms * 1e6,
    )?;
    entry.step_ns = Some(step);
    let reps = args.repetitions.max(3);
    entry.regressor_ns = Some(median_regressor_ns(
        &network,
        reps,
        args.repetition_ms * 1e6,
    ));
    entry.plant_step_ns = Some(median_plant_ns(plant, reps, args.repetition_ms * 1e6));
    // Closed loop: 4 plant evaluations + 1 control step per millisecond.
    let steps = (args.rtf_seconds / DT).round() as usize;
    let estimate_s = steps as f64 * step * 1e-9;
    if estimate_s > args.rtf_budget {
        entry.rtf_note = Some(format!(
            "not run: the control steps alone would take ≈{estimate_s:.0} s for {} s simulated (> --rtf-budget {} s)",
            args.rtf_seconds, args.rtf_budget
        ));
        return Ok(());
    }
    // Up to three runs (median), each with a fresh controller (zero
    // weights): the timing adapted the timed one on states that were not a
    // trajectory. Its weights go before the runs allocate theirs.
    drop(ctrl);
    let runs = if 3.0 * estimate_s > args.rtf_budget {
        1
    } else {
        3
    };
    let mut rtfs = Vec::with_capacity(runs);
    for _ in 0..runs {
        let ctrl = plant.controller(network.clone().into(), limit)?;
        match closed_loop(ctrl, plant, entry.network, steps) {
            Ok(wall) => rtfs.push(steps as f64 * DT / wall),
            Err(e) => {
                entry.rtf_note = Some(format!("closed loop stopped: {e:#}"));
                return Ok(());
            }
        }
    }
    entry.rtf = Some(median(&mut rtfs));
    Ok(())
}

/// Median ns of one `compute` + `adapt`, over `reps` batches of ~`target_ns`.
fn median_step_ns<C: Controller + ?Sized>(
    ctrl: &mut C,
    plant: &Chain,
    reps: usize,
    target_ns: f64,
) -> anyhow::Result<f64> {
    let n = plant.n();
    // 64 in-barrier states along the reference with a small tracking error.
    const K: usize = 64;
    let mut states = Vec::with_capacity(K);
    for k in 0..K {
        let t = 0.1 * k as f64;
        let (mut xd, mut xdd, mut xddd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        plant.reference(t, &mut xd, &mut xdd, &mut xddd);
        let x1: Vec<f64> = (0..n)
            .map(|i| xd[i] + 0.02 * plant.ka[i] * (1.3 * t + i as f64).sin())
            .collect();
        let x2: Vec<f64> = (0..n)
            .map(|i| xdd[i] + 0.05 * (0.7 * t + i as f64).cos())
            .collect();
        states.push((x1, x2, xd, xdd, xddd));
    }
    let mut tau = vec![0.0; n];
    let mut step = |k: usize, ctrl: &mut C| -> anyhow::Result<()> {
        let (x1, x2, xd, xdd, xddd) = &states[k % K];
        let r = Reference {
            xd,
            xd_dot: xdd,
            xd_ddot: xddd,
        };
        ctrl.compute(x1, x2, &r, &mut tau)?;
        ctrl.adapt(DT);
        Ok(())
    };
    // Warm-up and batch size.
    let t0 = Instant::now();
    step(0, ctrl)?;
    let first = t0.elapsed().as_nanos() as f64;
    let t0 = Instant::now();
    let mut calib = 1usize;
    while t0.elapsed().as_nanos() < 2_000_000 && calib < 100_000 && first < 2e6 {
        step(calib, ctrl)?;
        calib += 1;
    }
    let per = if calib > 1 {
        t0.elapsed().as_nanos() as f64 / (calib - 1) as f64
    } else {
        first
    };
    let batch = ((target_ns / per).round() as usize).clamp(1, 10_000_000);
    let mut times = Vec::with_capacity(reps);
    for _ in 0..reps {
        let t0 = Instant::now();
        for k in 0..batch {
            step(k, ctrl)?;
        }
        times.push(t0.elapsed().as_nanos() as f64 / batch as f64);
    }
    // Weights must stay finite through the timing (a sanity check, not a result).
    anyhow::ensure!(
        ctrl.adaptive_state().iter().all(|w| w.is_finite()),
        "weights became non-finite while timing"
    );
    Ok(median(&mut times))
}

/// Median over `reps` batches (sized to ~`target_ns` each) of the ns per call
/// of `f(k)`, `k` counting calls.
fn median_ns(reps: usize, target_ns: f64, mut f: impl FnMut(usize)) -> f64 {
    let t0 = Instant::now();
    f(0);
    let first = t0.elapsed().as_nanos() as f64;
    let t0 = Instant::now();
    let mut calib = 1usize;
    while first < 2e6 && t0.elapsed().as_nanos() < 2_000_000 && calib < 100_000 {
        f(calib);
        calib += 1;
    }
    let per = if calib > 1 {
        t0.elapsed().as_nanos() as f64 / (calib - 1) as f64
    } else {
        first
    };
    let batch = ((target_ns / per.max(1.0)).round() as usize).clamp(1, 10_000_000);
    let mut times: Vec<f64> = (0..reps)
        .map(|_| {
            let t0 = Instant::now();
            for k in 0..batch {
                f(k);
            }
            t0.elapsed().as_nanos() as f64 / batch as f64
        })
        .collect();
    median(&mut times)
}

/// Median ns of `network.regressor` on 64 inputs spread over `[−1.5, 1.5]`.
fn median_regressor_ns<N: RbfNetwork>(network: &N, reps: usize, target_ns: f64) -> f64 {
    let dim = network.input_dim();
    let zs: Vec<Vec<f64>> = (0..64)
        .map(|k| {
            (0..dim)
                .map(|i| 1.5 * ((k * 7 + i * 3) as f64 * 0.37).sin())
                .collect()
        })
        .collect();
    let mut out = vec![0.0; network.num_nodes()];
    median_ns(reps, target_ns, |k| {
        network.regressor(&zs[k % zs.len()], &mut out);
        std::hint::black_box(&out);
    })
}

/// Median ns of one RK4 plant step (four `forward_dynamics` calls) at
/// states along the reference, τ = 0.
fn median_plant_ns(plant: &Chain, reps: usize, target_ns: f64) -> f64 {
    let n = plant.n();
    let mut data = Data::new(&plant.model);
    let (mut xd, mut xdd, mut xddd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let states: Vec<(Vec<f64>, Vec<f64>)> = (0..64)
        .map(|k| {
            plant.reference(0.1 * k as f64, &mut xd, &mut xdd, &mut xddd);
            (
                (0..n).map(|i| plant.centre[i] + xd[i]).collect(),
                xdd.clone(),
            )
        })
        .collect();
    let tau = vec![0.0; n];
    let mut acc = 0.0;
    let t = median_ns(reps, target_ns, |k| {
        let (q, v) = &states[k % states.len()];
        for _ in 0..4 {
            acc += robot_model::forward_dynamics(&plant.model, &mut data, q, v, &tau)[0];
        }
    });
    std::hint::black_box(acc);
    t
}

/// Runs `steps` ms of the closed loop of `ctrl` on `chain` in sim's
/// [`Simulation`] (RK4 plant at [`DT`], zero-order hold, the controller's
/// `adapt` once per period, no disturbance) from `x1(0) = x_d(0)`,
/// `x2(0) = ẋ_d(0)`; returns the wall time of the stepping, s.
///
/// # Errors
/// The loop cannot be set up, or it stops before the end (the outcome is
/// named).
fn closed_loop(
    ctrl: BoxedController,
    chain: &Chain,
    network: Network,
    steps: usize,
) -> anyhow::Result<f64> {
    let n = chain.n();
    let reference = chain.reference.clone();
    let (mut xd, mut xdd, mut xddd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    reference.eval_into(0.0, &mut xd, &mut xdd, &mut xddd);
    let opts = LoopOptions {
        name: format!("scaling n = {n}, {network:?}"),
        joint_names: chain
            .model
            .joints()
            .iter()
            .map(|j| j.name.clone())
            .collect(),
        network: format!("{network:?}").to_lowercase(),
        dt: DT,
        controller_period: DT,
        periods: steps,
        duration: steps as f64 * DT,
        weights: WeightScheme::ZohExact,
        ka: chain.ka.clone(),
        centre: chain.centre.clone(),
        kc1: reference.bound_about(&chain.centre),
        trace_decimation: 1,
        metrics_window: [0.0, steps as f64 * DT],
        approximation_stride: None,
        layout: InputLayout::State,
        bound_gains: None,
    };
    let plant = SimPlant::new(Arc::clone(&chain.model), None, Force::zero(), None);
    let mut sim = Simulation::from_parts(plant, ctrl, reference, &xd, &xdd, opts)?;
    let t0 = Instant::now();
    sim.run_to_end();
    let wall = t0.elapsed().as_secs_f64();
    let outcome = sim.finish().metrics.outcome;
    anyhow::ensure!(outcome.is_completed(), "{outcome:?}");
    Ok(wall)
}

/// URDF of a spatial chain of `n` revolute joints: 0.3 m, 1 kg links along
/// the local x axis (COM at mid-link, uniform-rod inertia), axes alternating
/// z, y (both perpendicular to the links, so every joint moves at least
/// `m l²/3` of inertia), limits ±2.5 rad.
pub fn generated_chain(n: usize) -> String {
    let mut x =
        String::from("<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n  <link name=\"base\"/>\n");
    let (m, l) = (1.0_f64, 0.3_f64);
    let i_rod = m * l * l / 12.0;
    for i in 0..n {
        let parent = if i == 0 {
            "base".to_string()
        } else {
            format!("link{i}")
        };
        let axis = if i.is_multiple_of(2) {
            "0 0 1"
        } else {
            "0 1 0"
        };
        let x0 = if i == 0 { 0.0 } else { l };
        x += &format!(
            "  <joint name=\"joint{}\" type=\"revolute\">\n    <parent link=\"{parent}\"/><child link=\"link{}\"/>\n    \
             <origin xyz=\"{x0} 0 0\" rpy=\"0 0 0\"/><axis xyz=\"{axis}\"/>\n    \
             <limit lower=\"-2.5\" upper=\"2.5\" effort=\"100\" velocity=\"3\"/>\n  </joint>\n",
            i + 1,
            i + 1
        );
        x += &format!(
            "  <link name=\"link{}\">\n    <inertial><origin xyz=\"{} 0 0\"/><mass value=\"{m}\"/>\n      \
             <inertia ixx=\"1e-4\" iyy=\"{i_rod}\" izz=\"{i_rod}\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n  </link>\n",
            i + 1,
            l / 2.0
        );
    }
    x + "</robot>\n"
}

/// `1234567` → `"1.23 MB"` (decimal units, B … EB).
pub fn human_bytes(b: u128) -> String {
    const U: [&str; 7] = ["B", "kB", "MB", "GB", "TB", "PB", "EB"];
    let mut v = b as f64;
    let mut u = 0;
    while v >= 1000.0 && u + 1 < U.len() {
        v /= 1000.0;
        u += 1;
    }
    if u == 0 {
        format!("{b} B")
    } else {
        format!("{v:.3} {}", U[u])
    }
}

fn fmt_rtf(r: Option<f64>) -> String {
    match r {
        None => "—".into(),
        Some(r) if r < 10.0 => format!("{r:.2}×"),
        Some(r) => format!("{r:.0}×"),
    }
}

fn fmt_ns(ns: Option<f64>) -> String {
    match ns {
        None => "—".into(),
        Some(v) if v < 1e3 => format!("{v:.0} ns"),
        Some(v) if v < 1e6 => format!("{:.2} µs", v / 1e3),
        Some(v) if v < 1e9 => format!("{:.2} ms", v / 1e6),
        Some(v) => format!("{:.2} s", v / 1e9),
    }
}

/// CPU, core count and build notes for the report.
fn machine_notes() -> serde_json::Value {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into());
    let cores = std::thread::available_parallelism().map_or(0, |c| c.get());
    serde_json::json!({
        "cpu": cpu,
        "available_parallelism": cores,
        "os": std::env::consts::OS,
        "arch": std::env::consts::ARCH,
        "profile": if cfg!(debug_assertions) { "debug" } else { "release" },
    })
}

fn find(entries: &[Entry], n: usize, net: Network) -> Option<&Entry> {
    entries.iter().find(|e| e.dof == n && e.network == net)
}

/// The Markdown report: the table, the ratio per n and the speed goals.
fn markdown(
    entries: &[Entry],
    chain: &str,
    machine: &serde_json::Value,
    normalise: bool,
) -> String {
    let mut s = String::from("# DCRBF vs conventional RBF: scaling with the number of joints\n\n");
    s += &format!(
        "Grid: m = {} levels per input, d = {D} inputs per joint; outputs = n; DCRBF regressor normalised: {normalise}.\n\
         Step = `IblfController::compute` + `adapt` (median over repetitions). RTF = simulated / wall time of the closed loop \
         (sim's `Simulation`: RK4 at 1 ms, controller at 1 kHz, trace and metrics) on the {chain}.\n\
         Machine: {}, {} hardware threads, {} profile.\n\n",
        LEVELS.len(),
        machine["cpu"].as_str().unwrap_or("?"),
        machine["available_parallelism"],
        machine["profile"].as_str().unwrap_or("?"),
    );
    s += "| n | network | nodes | weights | bytes | step (median) | of which regressor | RBF/DCRBF step | plant RK4 step | RTF | note |\n";
    s += "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for e in entries {
        let ratio = match (
            e.network,
            find(entries, e.dof, Network::Dcrbf).and_then(|d| d.step_ns),
        ) {
            (Network::Rbf, Some(d)) => e
                .step_ns
                .map_or_else(|| "—".into(), |r| format!("{:.1}", r / d)),
            _ => String::new(),
        };
        let note = e
            .infeasible
            .clone()
            .or_else(|| e.rtf_note.clone())
            .unwrap_or_default();
        s += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            e.dof,
            match e.network {
                Network::Dcrbf => "DCRBF",
                Network::Rbf => "RBF",
            },
            e.nodes,
            e.weights,
            human_bytes(e.bytes),
            fmt_ns(e.step_ns),
            fmt_ns(e.regressor_ns),
            ratio,
            fmt_ns(e.plant_step_ns),
            fmt_rtf(e.rtf),
            note.replace('|', "\\|"),
        );
    }
    s += "\n## Speed goals (issue 6)\n\n";
    let dc = |n| find(entries, n, Network::Dcrbf).and_then(|e| e.step_ns);
    let rb = |n| find(entries, n, Network::Rbf).and_then(|e| e.step_ns);
    let verdict = |ok: bool| if ok { "met" } else { "NOT met" };
    if let (Some(d7), Some(a7)) = (dc(7), aba_ns(entries, 7)) {
        s += &format!(
            "- DCRBF control step, 7 joints: {} against {} for one robot-model ABA on the same chain \
             (a quarter of the plant's RK4 step, measured in this run): {:.2} ABAs. The same-run \
             ratios of issue 15 are `cargo xtask bench-step`'s (docs/performance.md).\n",
            fmt_ns(Some(d7)),
            fmt_ns(Some(a7)),
            d7 / a7
        );
    }
    for (n, goal) in [(2, 8.0), (3, 100.0)] {
        if let (Some(d), Some(r)) = (dc(n), rb(n)) {
            s += &format!(
                "- Conventional/DCRBF step-cost ratio at n = {n}: {:.1} (goal ≥ {goal}) — {}.\n",
                r / d,
                verdict(r / d >= goal)
            );
        }
    }
    if let Some(r) = find(entries, 7, Network::Dcrbf).and_then(|e| e.rtf) {
        s += &format!(
            "- 7-DOF closed loop (DCRBF): {r:.0}× real time (goal ≥ 100×) — {}.\n",
            verdict(r >= 100.0)
        );
    }
    s
}

fn plot(dir: &Path, entries: &[Entry]) -> anyhow::Result<()> {
    let pts = |net: Network, f: &dyn Fn(&Entry) -> Option<f64>, built: bool| -> Vec<(f64, f64)> {
        entries
            .iter()
            .filter(|e| e.network == net && (e.infeasible.is_none()) == built)
            .filter_map(|e| f(e).map(|y| (e.dof as f64, y)))
            .collect()
    };
    let bytes = |e: &Entry| Some(e.bytes as f64);
    let step = |e: &Entry| e.step_ns;
    let mem = Panel {
        title: "Memory: weights + regressor".into(),
        x_label: "joints n".into(),
        y_label: "bytes".into(),
        log_y: true,
        series: vec![
            Series {
                label: "DCRBF".into(),
                colour: 0,
                points: pts(Network::Dcrbf, &bytes, true),
                hollow: false,
            },
            Series {
                label: "conventional RBF".into(),
                colour: 1,
                points: pts(Network::Rbf, &bytes, true),
                hollow: false,
            },
            Series {
                label: "conventional RBF (not allocated)".into(),
                colour: 1,
                points: pts(Network::Rbf, &bytes, false),
                hollow: true,
            },
        ],
        hlines: vec![],
        integer_x: true,
        legend: Default::default(),
    };
    let time = Panel {
        title: "Median control step (compute + adapt)".into(),
        x_label: "joints n".into(),
        y_label: "ns".into(),
        log_y: true,
        series: vec![
            Series {
                label: "DCRBF".into(),
                colour: 0,
                points: pts(Network::Dcrbf, &step, true),
                hollow: false,
            },
            Series {
                label: "conventional RBF".into(),
                colour: 1,
                points: pts(Network::Rbf, &step, true),
                hollow: false,
            },
        ],
        hlines: aba_ns(entries, 7)
            .map(|a| (a, "robot-model ABA, 7-DOF (this run)".into()))
            .into_iter()
            .collect(),
        integer_x: true,
        legend: Default::default(),
    };
    write_panels(dir, "scaling", &[mem, time])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_match_the_closed_forms_and_notes_figures() {
        // NOTES.md: conventional weights n·m^{4n}·8 B = 4 KB at n = 2, 42 MB at
        // n = 5, 0.8 GB at n = 6, 15 GB at n = 7; DCRBF n = 7: n²m⁴ = 784 weights.
        let w_bytes = |n| {
            let s = sizes(Network::Rbf, n, 2, 4).unwrap();
            s.weights * 8
        };
        assert_eq!(w_bytes(2), 4096);
        assert_eq!(w_bytes(5), 5 * (1 << 20) * 8);
        assert!((w_bytes(5) as f64 / 1e6 - 42.0).abs() < 0.5);
        assert!((w_bytes(6) as f64 / 1e9 - 0.805).abs() < 0.001);
        assert!((w_bytes(7) as f64 / 1e9 - 15.03).abs() < 0.01);
        let d7 = sizes(Network::Dcrbf, 7, 2, 4).unwrap();
        assert_eq!(
            (d7.nodes, d7.weights, d7.bytes),
            (112, 784, (784 + 112) * 8)
        );
        let c2 = sizes(Network::Rbf, 2, 2, 4).unwrap();
        assert_eq!((c2.nodes, c2.weights, c2.bytes), (256, 512, 768 * 8));
        // The paper's 2-joint DCRBF: 32 nodes.
        assert_eq!(sizes(Network::Dcrbf, 2, 2, 4).unwrap().nodes, 32);
    }

    #[test]
    fn sizes_agree_with_nn_size_module() {
        for n in 1..=7 {
            let c = sizes(Network::Rbf, n, 2, 4).unwrap();
            let nodes = nn::size::conventional_nodes(n, &[2; 4]).unwrap();
            assert_eq!(c.nodes, nodes);
            assert_eq!(Some(c.bytes), nn::size::network_bytes(nodes, n));
            let d = sizes(Network::Dcrbf, n, 2, 4).unwrap();
            assert_eq!(Some(d.nodes), nn::size::dcrbf_nodes(n, &[2; 4]));
        }
    }

    #[test]
    fn sizes_overflow_is_none_not_a_wrap() {
        assert!(sizes(Network::Rbf, 16, 10, 16).is_none());
        assert!(sizes(Network::Rbf, 8, 16, 4).is_none()); // 2^128 nodes
        assert!(sizes(Network::Rbf, 7, 16, 4).is_some()); // 2^112 nodes ·8·8 fits
    }

    #[test]
    fn json_line_has_exactly_the_issue_keys() {
        let e = |net, step: Option<f64>, inf: Option<&str>| Entry {
            dof: 3,
            network: net,
            nodes: 4096,
            weights: 12288,
            bytes: 131072,
            step_ns: step,
            infeasible: inf.map(str::to_string),
            rtf: Some(500.0),
            rtf_note: Some("x".into()),
            regressor_ns: Some(5.0),
            plant_step_ns: Some(6.0),
        };
        let line = json_line(&[
            e(Network::Dcrbf, Some(12.5), None),
            e(Network::Rbf, None, Some("too big")),
        ])
        .unwrap();
        assert!(!line.contains('\n'));
        let v: serde_json::Value = serde_json::from_str(&line).unwrap();
        let arr = v.as_array().unwrap();
        assert_eq!(arr.len(), 2);
        for row in arr {
            let mut keys: Vec<&str> = row
                .as_object()
                .unwrap()
                .keys()
                .map(String::as_str)
                .collect();
            keys.sort_unstable();
            assert_eq!(
                keys,
                [
                    "bytes",
                    "dof",
                    "infeasible",
                    "network",
                    "nodes",
                    "step_ns",
                    "weights"
                ]
            );
        }
        assert_eq!(arr[0]["network"], "dcrbf");
        assert_eq!(arr[0]["step_ns"], 12.5);
        assert!(arr[0]["infeasible"].is_null());
        assert_eq!(arr[1]["network"], "rbf");
        assert!(arr[1]["step_ns"].is_null());
        assert_eq!(arr[1]["infeasible"], "too big");
        assert_eq!(arr[1]["nodes"], 4096);
    }

    #[test]
    fn bytes_beyond_u64_serialise_as_json_integers() {
        let s = sizes(Network::Rbf, 7, 16, 4).unwrap();
        let e = Entry {
            dof: 7,
            network: Network::Rbf,
            nodes: s.nodes,
            weights: s.weights,
            bytes: s.bytes,
            step_ns: None,
            infeasible: Some("x".into()),
            rtf: None,
            rtf_note: None,
            regressor_ns: None,
            plant_step_ns: None,
        };
        let line = json_line(&[e]).unwrap();
        assert!(line.contains(&format!("\"bytes\":{}", s.bytes)), "{line}");
    }

    #[test]
    fn human_bytes_units() {
        assert_eq!(human_bytes(999), "999 B");
        assert_eq!(human_bytes(6144), "6.144 kB");
        assert_eq!(human_bytes(15_032_385_536), "15.032 GB");
    }

    #[test]
    fn generated_chain_loads_with_n_joints() {
        for n in [1, 4, 7] {
            let m = Model::from_urdf_str(&generated_chain(n), &LoadOptions::default()).unwrap();
            assert_eq!(m.nv(), n);
            assert!((m.total_mass() - n as f64).abs() < 1e-12);
        }
        // One link: a uniform rod about its end, M = m l²/3 (closed form).
        let one = Model::from_urdf_str(&generated_chain(1), &LoadOptions::default()).unwrap();
        let mut data = Data::new(&one);
        let m = robot_model::crba(&one, &mut data, &[0.3]);
        assert!((m[(0, 0)] - 0.3 * 0.3 / 3.0).abs() < 1e-12, "{}", m[(0, 0)]);
    }

    #[test]
    fn chain_reference_is_the_documented_sinusoid_in_controller_coordinates() {
        // Generated chain: ranges ±2.5 rad, so c = 0, k_a = 0.45·5 = 2.25 rad,
        // o_i = ±k_a/4 = ±0.5625 rad (+ for even i), a_i = min(0.225, 0.2) = 0.2 rad,
        // ω_i = 0.8 + 0.15 i rad/s.
        let chain = Chain::new(None, 3).unwrap();
        let t = 0.7;
        let (mut xd, mut xdd, mut xddd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        chain.reference(t, &mut xd, &mut xdd, &mut xddd);
        for i in 0..3 {
            let o = if i % 2 == 0 { 0.5625 } else { -0.5625 };
            let w = 0.8 + 0.15 * i as f64;
            assert!((xd[i] - (o + 0.2 * (w * t).sin())).abs() < 1e-15, "x_d {i}");
            assert!((xdd[i] - 0.2 * w * (w * t).cos()).abs() < 1e-15, "ẋ_d {i}");
            assert!(
                (xddd[i] + 0.2 * w * w * (w * t).sin()).abs() < 1e-15,
                "ẍ_d {i}"
            );
        }
        assert_eq!(chain.centre, [0.0; 3]);
        assert_eq!(chain.ka, [2.25; 3]);
    }

    #[test]
    fn end_to_end_on_a_generated_chain_writes_every_output() {
        let out = std::env::temp_dir().join(format!("nb-scaling-e2e-{}", std::process::id()));
        let args = ScalingOptions {
            max_dof: 2,
            out: out.clone(),
            max_bytes: 4096,
            repetitions: 3,
            repetition_ms: 0.2,
            rtf_seconds: 0.02,
            rtf_budget: 60.0,
            urdf: None,
            generated_chain: true,
            normalise: true,
        };
        scaling(&args, None).unwrap();
        let j: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("scaling.json")).unwrap())
                .unwrap();
        let e = j["entries"].as_array().unwrap();
        assert_eq!(e.len(), 4);
        // n = 2 conventional: 6144 B > 4096 B budget, reported, not built.
        assert_eq!(e[3]["bytes"], 6144);
        assert!(e[3]["step_ns"].is_null());
        assert!(e[3]["infeasible"].as_str().unwrap().contains("6144 B"));
        for entry in &e[..3] {
            assert!(entry["step_ns"].as_f64().unwrap() > 0.0);
            assert!(
                entry["rtf"].as_f64().unwrap() > 0.0,
                "closed loop ran: {entry}"
            );
        }
        for f in ["scaling.md", "scaling.png", "scaling.svg"] {
            assert!(out.join(f).is_file(), "{f}");
        }
        std::fs::remove_dir_all(&out).unwrap();
    }
}
