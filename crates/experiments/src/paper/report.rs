//! `report.md` of `cargo xtask reproduce-paper`: the tables a reader checks
//! (runs, per-joint details, bounds), every parameter the paper leaves
//! unstated with the value used, the approximation-samples analysis (Fig. 6), the errata applied and
//! the provenance. Built from data only; the tables come from
//! [`crate::paper::metrics`].

use sim::Scenario;
use sim::config::{LayoutConfig, PerJoint, ScenarioConfig, Tau2Config, WeightScheme};

use crate::harness::format::{markdown_table, num, per_joint};
use crate::paper::approx_samples::Analysis;
use crate::paper::metrics::{self, RunRow};

/// One run as the report needs it.
pub struct RunInfo<'a> {
    /// Name, description, metrics.
    pub row: RunRow<'a>,
    /// How the run differs from its base file.
    pub change: &'a str,
    /// The validated scenario.
    pub scenario: &'a Scenario,
}

/// Everything the report is made of.
pub struct Inputs<'a> {
    /// The runs, in report order.
    pub runs: Vec<RunInfo<'a>>,
    /// The approximation-samples analysis (Fig. 6).
    pub analysis: &'a Analysis,
    /// Figure stems written beside the report.
    pub figures: Vec<&'a str>,
}

/// The errata of NOTES.md (1–6) and the other deviations from the printed
/// paper (found by this project's crates), with where each one lives; the
/// report prints them as a numbered list. This is the one source of the
/// list: `docs/paper-figures.md` ("Deviations from the printed paper") holds
/// the same items in the same order, rewrapped, and a test keeps the two
/// texts equal up to line breaks.
pub const ERRATA: [&str; 16] = [
    "**(61), G₁ = (m1 l_k2 + m2 l1) g cos q1 must read m1 l_k1** (NOTES 1), and G₁ also lacks m2 l_k2 g \
     cos(q1 + q2) (robot-model README, Deviations). The printed closed forms are not used anywhere: the \
     plant's M, C, G and J come from `models/xia2019-2link/xia2019-2link.urdf` through robot-model \
     (RNEA/CRBA), which is tested against the corrected closed forms \
     (`crates/robot-model/tests/two_link.rs`) and Pinocchio goldens.",
    "**(63), C(2,2) = m2 l1 l_k2 q̇1 sin q2 must be 0** (NOTES 2); robot-model's C is the Christoffel \
     form (Ṁ − 2C skew-symmetric, tested).",
    "**(43), A†φ†g ≠ (φA)†g** (NOTES 3): W_k* = A†φ†g is not the least-squares DCRBF fit. Both fits are \
     computed and their residuals reported (`residual_projected`, `residual_direct`; the Fig. 6 analysis \
     of `report.md` and `metrics.json`).",
    "**Fig. 6's ΔW = W* − AW_k* − ε is zero by construction** (NOTES 4; ε = κW* = W* − AA†W*): `fig6` \
     still shows it, as the paper does (rounding only); `fig6_eps` plots the informative ε_γ = κW*_γ \
     beside W*_γ, and the report gives ‖ε‖/‖W*‖, max |μ(Z)| and both residuals.",
    "**τ2 of (15)/(48) is discontinuous at z = 0** (NOTES 5). The paper's Moore–Penrose form, (zᵀ)† = \
     z/‖z‖², is the default, `controller.tau2 = \"moore_penrose\"`, with (zᵀ)† = 0 for ‖z‖ ≤ \
     `controller.tau2_z_threshold` (default 1e−9 rad/s; the paper defines only z = 0). The smooth \
     per-joint form, with the same zᵀτ2 and hence the same Lyapunov derivative, is `controller.tau2 = \
     \"smooth\"` (run `dcrbf_smooth_tau2`, figure `ablation_tau2`). On this experiment the two track \
     alike (RMS e within a few per cent, see the report's tables).",
    "**A has rank n(m⁴ − 1) + 1, not full column rank** (NOTES 6): A† is a true pseudo-inverse (SVD of \
     the dense A, cross-checked against the closed-form ANOVA projection, which is used for large N; \
     method and agreement in the Fig. 6 table of `report.md`), never (AᵀA)⁻¹Aᵀ.",
    "**ρ (10) in its stable form** ρ = k_a²/(k_a² − x1·x_d)·atanh(u)/u, u = e·k_a/(k_a² − x1·x_d); V1 in \
     closed form; α̇ analytic (NOTES numerics; control README, Deviations 1 and 3). Always on.",
    "**(14) drops ½zᵀṀz** (control README, Deviations 6): the exact V̇2 has Cα where (47) has C x2. The \
     control law does not change. The Fig. 6 targets use (47) as printed, F = −(Jᵀf + C(x1, x2)x2 + G + \
     Mα̇) (sim's `Plant::unknown_term`).",
    "**(18): ∂p/∂σ lacks a positive factor k²/(k² − (σ + x_d)²)**; the sign argument stands (control \
     README, Deviations 6). **(20)** is finite only for |e_i| < k_ai − k_c1i. Neither changes a result.",
    "**Discrete time.** The paper's laws are continuous. The plant is integrated by RK4 at \
     `integrator.dt` (1 ms), the controller runs at `integrator.controller_period` (1 ms) with zero-order \
     hold of τ, the weight law (50) is advanced by its exact solution over each period with S′(Z) and z \
     held (`integrator.weights = \"zoh_exact\"`; `\"rk4\"` selectable), and the noise d(t) is drawn once \
     per controller period and held.",
    "**Unstated values, chosen** (each is commented in the scenario files and printed in `report.md`): \
     Q_γ = 10·I (`network.q`), θ_γ = 0.1 (`network.theta`), Δ = √2 (`network.width`), σ of d(t) = 0.1 N \
     (`disturbance.noise_sigma`, shared by both components as printed, `disturbance.noise_shared`), Ŵ(0) \
     = 0 (`network.initial_weight`), the unnormalised S′ (`network.normalise = false`), seed 20190101 \
     (`seed`, or `--seed`).",
    "**Network input.** ξ_i = [x_1i, x_2i, α_i, α̇_i] as in Fig. 2 and §3.2.3 (`network.input_layout = \
     \"state\"`, control's `InputLayout::State`); the eqs (24)–(26) reading [e_i, z_i, α_i, α̇_i] is \
     `\"error\"` (`InputLayout::Error`). The old spellings `\"state_fig2\"` and `\"error_eq24\"` are \
     accepted.",
    "**The arm.** Table 1's I_i are taken about each link's centre of mass (I_i = m_i l_i²/4 exactly), \
     which sits at l_i/2 (\"material is uniform\"); joint angles are measured from the horizontal, as cos \
     q1 in (61) implies; the disturbance f acts at the tip (`disturbance.link = \"tool\"`) through Jᵀ, J \
     being (64).",
    "**Figure symbols.** Fig. 5(b)'s x_2d is drawn as the virtual control α (11), which x2 is driven to; \
     the weights in Figs 4(f)/5(f) are the adaptive estimates Ŵ_{k,γ} (DCRBF) and Ŵ_γ (RBF). Panels (a) \
     and (b) use one set of axes per joint (the two joints' ranges and barriers differ), where the paper \
     overlays them.",
    "**Fig. 6's ideal weights** are least-squares fits on samples of the `rbf` run rather than the \
     adaptive weights at 30 s, with a truncated SVD (`rcond = 1e−6`) because one trajectory makes φ \
     rank-deficient.",
    "**Lemma 2.2's bound |S′_i| ≤ √n·s is false** (NOTES 11). Block j of S′ is f^{(j)}·Π_{l≠j} σ_l, and \
     σ_l ≤ m²‖f^{(l)}‖ only, so the tight bounds are |S′_i| ≤ m^{2(n−1)}‖S‖ and ‖S′‖ ≤ √n·m^{2(n−1)}‖S‖; \
     the lemma's ‖S′‖ ≤ n·m²·s holds at n = 2 and fails for n ≥ 3. A closed-form counter-example: ξ_1 on \
     the node (1, 1, 1, 1), ξ_2 = 0, Δ = √2 give max |S′_i|/‖S‖ = 4/(1 + e^{−4})² = 3.86 > √2 \
     (`experiments::paper::approx_samples::regressor_stats`, tested); on the `rbf` run's samples the report's Fig. 6 \
     table gives the measured maximum (2.68 at the paper's seed). The set Ω_w of (3), and with it the \
     constants of the stability argument, must use the tight bound; no run depends on it.",
];

fn fmt_list(v: &[f64]) -> String {
    if v.is_empty() {
        "—".into()
    } else {
        v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ")
    }
}

fn per_joint_cfg(p: &Option<PerJoint>) -> String {
    match p {
        None => "—".into(),
        Some(PerJoint::All(v)) => format!("{} (all joints)", num(*v)),
        Some(PerJoint::Each(v)) => fmt_list(v),
    }
}

/// Rows `[parameter, the paper, value]` of the unstated parameters of one scenario.
pub fn unstated_parameters(s: &Scenario) -> Vec<[String; 4]> {
    let c: &ScenarioConfig = s.config();
    let nw = &c.network;
    let d = &c.disturbance;
    let it = &c.integrator;
    let networked = s.config().network.kind != sim::config::NetworkKind::None;
    let na = |v: String| {
        if networked {
            v
        } else {
            "— (no network)".into()
        }
    };
    vec![
        [
            "learning gain Q_γ = q·I".into(),
            "not given".into(),
            na(per_joint_cfg(&nw.q)),
            "`network.q`".into(),
        ],
        [
            "σ-modification θ_γ".into(),
            "0 < θ_γ < √2 (58), value not given".into(),
            na(per_joint_cfg(&nw.theta)),
            "`network.theta`".into(),
        ],
        [
            "Gaussian width Δ, exp(−‖x − c‖²/Δ²)".into(),
            "not given".into(),
            na(nw.width.map_or("—".into(), num)),
            "`network.width`".into(),
        ],
        [
            "centre levels per input".into(),
            "2 levels on [−1, 1]".into(),
            na(nw.levels.as_deref().map_or("—".into(), fmt_list)),
            "`network.levels`".into(),
        ],
        [
            "sub-network input ξ_i".into(),
            "Fig. 2: [x_1i, x_2i, α_i, α̇_i]; eqs 24–26: [e_i, z_i, α_i, α̇_i]".into(),
            na(match nw.input_layout {
                LayoutConfig::State => "[x_1i, x_2i, α_i, α̇_i] (Fig. 2)".into(),
                LayoutConfig::Error => "[e_i, z_i, α_i, α̇_i] (eqs 24–26)".into(),
            }),
            "`network.input_layout`".into(),
        ],
        [
            "initial weights Ŵ(0)".into(),
            "not given".into(),
            na(num(nw.initial_weight)),
            "`network.initial_weight`".into(),
        ],
        [
            "DCRBF regressor normalisation".into(),
            "none (printed S')".into(),
            na(if nw.normalise {
                "normalised".into()
            } else {
                "none".into()
            }),
            "`network.normalise`".into(),
        ],
        [
            "noise d(t): standard deviation σ".into(),
            "\"white Gaussian noise\", variance not given".into(),
            format!("{} N, held over each controller period", num(d.noise_sigma)),
            "`disturbance.noise_sigma`".into(),
        ],
        [
            "noise d(t): one signal or one per component".into(),
            "the same d(t) in both components".into(),
            if d.noise_shared {
                "shared".into()
            } else {
                "independent".into()
            },
            "`disturbance.noise_shared`".into(),
        ],
        [
            "point where f acts (J of eq. 64)".into(),
            "end effector (J is the tip Jacobian)".into(),
            d.link
                .clone()
                .map_or("—".into(), |l| format!("origin of link `{l}`")),
            "`disturbance.link`".into(),
        ],
        [
            "noise seed".into(),
            "—".into(),
            s.seed.to_string(),
            "`seed`".into(),
        ],
        [
            "plant integrator and step".into(),
            "not given".into(),
            format!("RK4, dt = {} s", num(it.dt)),
            "`integrator.dt`".into(),
        ],
        [
            "controller period (ZOH of τ)".into(),
            "not given".into(),
            format!("{} s", num(s.controller_period())),
            "`integrator.controller_period`".into(),
        ],
        [
            "weight update (50) in discrete time".into(),
            "continuous".into(),
            na(match it.weights {
                WeightScheme::ZohExact => "exact solution over each period with S', z held".into(),
                WeightScheme::Rk4 => "RK4 at the plant step with S', z held".into(),
            }),
            "`integrator.weights`".into(),
        ],
        [
            "(zᵀ)† near z = 0 (Moore–Penrose τ2)".into(),
            "undefined at z = 0".into(),
            match c.controller.tau2 {
                Tau2Config::MoorePenrose => format!(
                    "0 for ‖z‖ ≤ {} rad/s",
                    num(c
                        .controller
                        .tau2_z_threshold
                        .unwrap_or(control::DEFAULT_Z_THRESHOLD))
                ),
                Tau2Config::Smooth => "— (smooth τ2)".into(),
            },
            "`controller.tau2_z_threshold`".into(),
        ],
    ]
}

fn bounds_line(m: &sim::Metrics) -> String {
    let b = &m.bounds;
    let opt = |v: Option<f64>| v.map_or("—".into(), num);
    format!(
        "Theorem 3.1 bounds (as far as computable): p (55) = {} (terms k1 = {}, λ-term = {}, θ-term = {}); \
         λ(M) over the trajectory ∈ [{}, {}] kg·m²; V1(0) = {}, V2(0) = {}; Ω_e lower bound (59) = {} rad, \
         sup = k_a − k_c1 = {} rad; Ω_z lower bound (60) = {} rad/s.",
        opt(b.p),
        opt(b.p_terms[0]),
        opt(b.p_terms[1]),
        opt(b.p_terms[2]),
        num(b.lambda_m_min),
        num(b.lambda_m_max),
        num(b.v1_0),
        num(b.v2_0),
        per_joint(&b.omega_e_lower),
        per_joint(&b.omega_e_sup),
        opt(b.omega_z_lower),
    )
}

/// How to read the DCRBF-vs-RBF rows: the regressor-scale effect, measured on
/// the `rbf` run's samples, and where the fair comparison is.
pub fn regressor_scale_reading(st: &crate::paper::approx_samples::RegressorStats) -> String {
    format!(
        "Reading the DCRBF-vs-RBF rows: at equal Q and θ the DCRBF's regressor is larger, mean ‖S′(Z)‖²/‖S(Z)‖² \
         = {} on the `rbf` run's samples (S′ = AᵀS; at n = 2, m = 2 AAᵀ has eigenvalues 32, 16 and 0), so under \
         σ-modification (50) the DCRBF learns with an effective adaptive gain about {}× the conventional \
         network's. A tracking difference at equal Q and θ is therefore mostly this regressor-scale effect, \
         not evidence of better approximation. The comparison study (`cargo xtask compare`, \
         `docs/compare.md`) matches the scale, tunes every controller on training seeds and reports on \
         held-out ones.\n\n",
        num(st.mean_scale),
        num(st.mean_scale)
    )
}

/// A plain reading of the Fig. 6 numbers (which of them carry information).
pub fn fig6_reading(a: &nn::analysis::WeightAnalysis, w_norm: f64, rel_delta: f64) -> String {
    let mut r = format!(
        "Reading: ΔW is rounding only — {} relative to the largest entry of W* — as erratum 4 predicts; the \
         information is in ε, μ and the residuals. ",
        num(rel_delta)
    );
    if a.residual_projected > 10.0 * a.residual_direct {
        r.push_str(&format!(
            "Here W* = φ†g is the minimum-norm least-squares fit on one trajectory, and φ (rank {}) is badly \
             conditioned on it: ‖W*‖ = {} N·m, so W*, ε = κW*, μ and the projected DCRBF fit A†W* \
             (residual {}) are dominated by directions the trajectory hardly excites. The direct DCRBF fit (φA)†g \
             reaches residual {} against {} for the conventional fit: on this data the 32-node DCRBF fits F(Z) \
             about as well as the 256-node network, but not through A†W* as eq. (43) claims (erratum 3).\n\n",
            a.rank_phi,
            num(w_norm),
            num(a.residual_projected),
            num(a.residual_direct),
            num(a.residual_conventional)
        ));
    } else {
        r.push_str(&format!(
            "The projected DCRBF fit A†W* has residual {}, the direct fit (φA)†g {} and the conventional fit {} \
             (erratum 3: the direct fit is never worse than the projected one).\n\n",
            num(a.residual_projected),
            num(a.residual_direct),
            num(a.residual_conventional)
        ));
    }
    r
}

/// Ratios of RMS e over 5–30 s to the `rbf` and `no_nn` runs, per joint,
/// and the barrier verdict: the comparisons the paper's claims rest on.
pub fn comparison(runs: &[RunInfo<'_>]) -> String {
    let find = |n: &str| {
        runs.iter()
            .find(|ri| ri.row.name == n)
            .map(|ri| ri.row.metrics)
    };
    let ratio = |a: &[f64], b: &[f64]| -> String {
        a.iter()
            .zip(b)
            .map(|(x, y)| num(x / y))
            .collect::<Vec<_>>()
            .join(" / ")
    };
    let mut r = String::from("## Comparison\n\n");
    let (Some(rbf), Some(off)) = (find("rbf"), find("no_nn")) else {
        return String::new();
    };
    let body: Vec<Vec<String>> = runs
        .iter()
        .map(|ri| {
            let m = ri.row.metrics;
            vec![
                format!("`{}`", ri.row.name),
                ratio(&m.rms_e_window, &rbf.rms_e_window),
                ratio(&m.rms_e_window, &off.rms_e_window),
                ratio(&m.max_abs_e_window, &rbf.max_abs_e_window),
            ]
        })
        .collect();
    r.push_str(&markdown_table(
        &[
            "run",
            "RMS e / RMS e of rbf",
            "RMS e / RMS e of no_nn",
            "max |e| / max |e| of rbf",
        ],
        &body,
    ));
    let violating: Vec<&str> = runs
        .iter()
        .filter(|ri| ri.row.metrics.violations > 0)
        .map(|ri| ri.row.name)
        .collect();
    r.push_str(&format!(
        "\nOver 5–30 s, per joint (joint 1 / joint 2); below 1 means smaller errors than the reference run. \
         Barrier: {}.\n\n",
        if violating.is_empty() {
            "no run has a sample with |x_1i| ≥ k_ai".to_owned()
        } else {
            format!("samples with |x_1i| ≥ k_ai in {}", violating.join(", "))
        }
    ));
    r
}

/// The whole report.
pub fn render(inp: &Inputs<'_>) -> String {
    let mut r = String::new();
    let first = inp.runs.first().map(|ri| sim::Provenance::of(ri.scenario));
    r.push_str("# Reproduction of Xia et al. (2019), Section 4: Figs 4–6\n\n");
    if let Some(p) = &first {
        r.push_str(&format!(
            "Regenerated by `cargo xtask reproduce-paper` at {}, neurobarrier {}, git commit {}{}. \
             The mapping of the paper's figures to the files beside this report, and every deviation from the \
             printed paper, are in `docs/paper-figures.md`.\n\n",
            p.written_utc.as_deref().unwrap_or("unknown time"),
            p.neurobarrier_version,
            p.git_commit.as_deref().map_or("unknown".into(), |c| format!("`{c}`")),
            match inp.runs.first().and_then(|ri| sim::output::git_dirty(ri.scenario.base_dir())) {
                Some(true) => " (the working tree had uncommitted changes)",
                _ => "",
            },
        ));
    }

    r.push_str("## Runs\n\n");
    let rows: Vec<RunRow<'_>> = inp.runs.iter().map(|ri| ri.row.clone()).collect();
    r.push_str(&metrics::main_table(&rows));
    r.push_str(
        "\nPer-joint values are given as joint 1 / joint 2. \"5–30 s\" is the window of the paper's Fig. 4(c)/5(c) \
         insets; errors are sampled at every controller period. The barrier margin is min over the run of \
         k_a − |x_1| (≤ 0 would be a violation); `violations` counts samples with |x_1i| ≥ k_ai on some joint. \
         Step time is the median wall time of one control step (control law and weight update, not the plant), \
         wall time that of the whole run loop; both are measured on this machine, not asserted.\n\n",
    );
    for ri in &inp.runs {
        r.push_str(&format!(
            "- `{}` — {}: {}.\n",
            ri.row.name, ri.row.description, ri.change
        ));
    }
    r.push('\n');

    r.push_str(&comparison(&inp.runs));
    r.push_str(&regressor_scale_reading(&inp.analysis.regressor));
    r.push_str("## Per-run details\n\n");
    for ri in &inp.runs {
        r.push_str(&format!(
            "### `{}` — {}\n\n",
            ri.row.name, ri.row.description
        ));
        r.push_str(&metrics::joint_table(ri.row.metrics));
        r.push('\n');
        r.push_str(&bounds_line(ri.row.metrics));
        r.push_str("\n\n");
    }

    if let Some(ri) = inp.runs.first() {
        r.push_str(&format!(
            "On the bounds: {}\n\n",
            ri.row.metrics.bounds.note
        ));
    }
    r.push_str("## Parameters the paper leaves unstated\n\n");
    r.push_str(
        "Values as read from the scenarios the runs used (the ablations inherit `dcrbf`'s).\n\n",
    );
    let dc = inp.runs.iter().find(|ri| ri.row.name == "dcrbf");
    let rb = inp.runs.iter().find(|ri| ri.row.name == "rbf");
    if let (Some(dc), Some(rb)) = (dc, rb) {
        let a = unstated_parameters(dc.scenario);
        let b = unstated_parameters(rb.scenario);
        let body: Vec<Vec<String>> = a
            .into_iter()
            .zip(b)
            .map(|(x, y)| {
                vec![
                    x[0].clone(),
                    x[1].clone(),
                    x[2].clone(),
                    y[2].clone(),
                    x[3].clone(),
                ]
            })
            .collect();
        r.push_str(&markdown_table(
            &["parameter", "the paper", "dcrbf", "rbf", "scenario key"],
            &body,
        ));
        r.push('\n');
    }
    if let Some(lb) = inp.runs.iter().find(|ri| ri.row.name == "log_blf") {
        r.push_str(&format!(
            "`log_blf` uses the error barrier k_b = {} rad (`controller.k_b`, default k_a − k_c1: the value \
             for which |e| < k_b keeps |x_1| < k_a).\n\n",
            per_joint(lb.scenario.kb())
        ));
    }

    r.push_str("## Fig. 6 analysis\n\n");
    let a = &inp.analysis.analysis;
    r.push_str(&format!(
        "From {} samples (Z, F(Z)) taken every {} controller periods along the `rbf` run, with F the true unknown \
         term of (47) computed from the plant model; conventional network N = {} nodes, DCRBF n·m⁴ = {} nodes, \
         same centres and width. Both least-squares fits (W* = φ†g and (φA)†g) use a truncated SVD that \
         drops singular values below rcond·σ_max with rcond = {} (`APPROXIMATION_RCOND`): one trajectory makes φ \
         numerically rank-deficient, and the plain pseudo-inverse returns weights of order 1e8 that fit no \
         better.\n\n",
        inp.analysis.samples,
        inp.analysis.stride,
        inp.analysis.nodes,
        inp.analysis.dc_nodes,
        crate::paper::approx_samples::APPROXIMATION_RCOND
    ));
    let frob = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let max_abs = |v: &[f64]| v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let w_norm = frob(a.w_star.as_slice());
    let rel_delta = a.max_abs_delta_w / max_abs(a.w_star.as_slice());
    let reg = &inp.analysis.regressor;
    let bound_row = |what: &str, [measured, claimed, tight]: [f64; 3]| {
        vec![
            what.to_owned(),
            format!(
                "{} (claimed {}, tight {})",
                num(measured),
                num(claimed),
                num(tight)
            ),
        ]
    };
    let body = vec![
        vec![
            "max |ΔW|, ΔW = W* − AW_k* − ε (Fig. 6; 0 by construction)".into(),
            num(a.max_abs_delta_w),
        ],
        vec![
            "max |ΔW| / max |W*| (relative rounding)".into(),
            num(rel_delta),
        ],
        vec!["‖W*‖_F, W* = φ†g (N·m)".into(), num(w_norm)],
        vec!["‖ε‖/‖W*‖, ε = κW*".into(), num(a.eps_rel)],
        vec!["‖ε_γ‖ per output (N·m)".into(), per_joint(&a.eps_norms)],
        vec![
            "max |μ(Z)| on the samples, μ = εᵀS(Z) (N·m)".into(),
            num(a.max_abs_mu),
        ],
        vec![
            "bound (46) per output, ‖ε_γ‖·max ‖S(Z)‖ (N·m)".into(),
            per_joint(&a.mu_bound),
        ],
        vec!["max ‖S(Z)‖ on the samples".into(), num(a.s_bound)],
        vec![
            "identity (45) check, max |εᵀS − (W*ᵀS − W_k*ᵀS')|".into(),
            num(a.mu_identity_gap),
        ],
        vec![
            "residual ‖φW* − g‖ (conventional fit, N·m)".into(),
            num(a.residual_conventional),
        ],
        vec![
            "residual ‖φA·A†W* − g‖ (projected DCRBF, eq. 43, N·m)".into(),
            num(a.residual_projected),
        ],
        vec![
            "residual ‖φA·(φA)†g − g‖ (direct DCRBF fit, N·m)".into(),
            num(a.residual_direct),
        ],
        bound_row(
            "Lemma 2.2: max |S′_i(Z)|/‖S(Z)‖ on the samples (claimed ≤ √n; tight bound p^{(n−1)/2})",
            [
                reg.max_component_ratio,
                reg.lemma_component_bound,
                reg.tight_component_bound,
            ],
        ),
        bound_row(
            "Lemma 2.2: max ‖S′(Z)‖/‖S(Z)‖ on the samples (claimed ≤ n·m²; tight √n·p^{(n−1)/2})",
            [
                reg.max_norm_ratio,
                reg.lemma_norm_bound,
                reg.tight_norm_bound,
            ],
        ),
        vec![
            "regressor scale, mean ‖S′(Z)‖²/‖S(Z)‖² on the samples".into(),
            num(reg.mean_scale),
        ],
        vec!["rank φ (machine cut-off)".into(), a.rank_phi.to_string()],
        vec!["A† computed by".into(), format!("{:?}", a.projection)],
        vec![
            "max |A†W*(SVD) − A†W*(closed form)|".into(),
            a.anova_vs_svd.map_or("—".into(), num),
        ],
    ];
    r.push_str(&markdown_table(&["quantity", "value"], &body));
    r.push('\n');
    r.push_str(&fig6_reading(a, w_norm, rel_delta));

    r.push_str("## Errata and deviations from the printed paper\n\n");
    for (k, e) in ERRATA.iter().enumerate() {
        r.push_str(&format!("{}. {e}\n", k + 1));
    }
    r.push('\n');

    r.push_str("## Provenance\n\n");
    let body: Vec<Vec<String>> = inp
        .runs
        .iter()
        .map(|ri| {
            let p = sim::Provenance::of(ri.scenario);
            vec![
                format!("`{}`", ri.row.name),
                p.scenario_source.clone(),
                p.urdf.clone(),
                p.seed.to_string(),
                p.neurobarrier_version.clone(),
                p.git_commit.clone().unwrap_or_else(|| "unknown".into()),
            ]
        })
        .collect();
    r.push_str(&markdown_table(
        &["run", "scenario", "URDF", "seed", "version", "git commit"],
        &body,
    ));
    r.push_str(
        "\nEach run's directory holds `trace.csv`, `metrics.json` (full metrics with provenance) and \
         `scenario.toml` (the exact scenario used, with a provenance header); `rbf/` also holds \
         `approximation_samples.csv`. `provenance.json` beside this report collects the same per run.\n\n",
    );

    r.push_str("## Files\n\n");
    r.push_str(&format!(
        "Figures (PNG and SVG): {}.\n",
        inp.figures
            .iter()
            .map(|f| format!("`{f}`"))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    r.push_str("Data: `metrics.json`, `provenance.json`, and one directory per run.\n");
    r
}

#[cfg(test)]
mod tests {
    use super::ERRATA;

    /// `text` with every run of whitespace (line breaks, indentation) made one space.
    fn collapse(text: &str) -> String {
        text.split_whitespace().collect::<Vec<_>>().join(" ")
    }

    /// The numbered items of the "Deviations from the printed paper" section
    /// of `docs/paper-figures.md`, each with its line breaks collapsed.
    fn doc_errata() -> Vec<String> {
        let path = crate::harness::models_dir().join("../docs/paper-figures.md");
        let doc = std::fs::read_to_string(&path).expect("docs/paper-figures.md is readable");
        let start = doc
            .find("## Deviations from the printed paper\n")
            .expect("the section exists");
        let section = &doc[start..];
        let end = section[3..].find("\n## ").map_or(section.len(), |e| e + 3);
        let mut items: Vec<String> = Vec::new();
        for line in section[..end].lines() {
            let number = line.split_once(". ").and_then(|(k, rest)| {
                (!k.is_empty() && k.bytes().all(|b| b.is_ascii_digit())).then_some((k, rest))
            });
            match number {
                Some((k, rest)) => {
                    assert_eq!(k, (items.len() + 1).to_string(), "items numbered in order");
                    items.push(rest.to_owned());
                }
                None if line.starts_with("   ") => {
                    let last = items
                        .last_mut()
                        .expect("an indented line continues an item");
                    last.push(' ');
                    last.push_str(line);
                }
                None => assert!(items.is_empty() || line.is_empty(), "{line:?}"),
            }
        }
        items.iter().map(|i| collapse(i)).collect()
    }

    #[test]
    fn errata_equal_the_docs() {
        let doc = doc_errata();
        let ours: Vec<String> = ERRATA.iter().map(|e| collapse(e)).collect();
        assert_eq!(
            doc.len(),
            ours.len(),
            "as many items in the docs as in ERRATA"
        );
        for (k, (d, e)) in doc.iter().zip(&ours).enumerate() {
            assert_eq!(
                d,
                e,
                "erratum {} differs between docs/paper-figures.md and ERRATA",
                k + 1
            );
        }
    }

    #[test]
    fn the_report_numbers_the_errata_as_the_docs_do() {
        // "erratum 4" in the docs, the figures and the report's readings is
        // item 4 of this list.
        assert!(ERRATA[3].contains("Fig. 6's ΔW"));
        assert!(ERRATA[4].contains("τ2 of (15)/(48)"));
        assert!(ERRATA[2].contains("(43)"));
    }
}
