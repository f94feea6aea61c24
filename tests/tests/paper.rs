//! The paper's §4 experiment end to end (issue 5): both scenario files of
//! `models/xia2019-2link/`, full 30 s, iBLF with DCRBF (32 nodes) and with the
//! conventional RBF (256 nodes).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::Instant;

use sim::{RunOutput, Scenario, Signal};

fn model_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/xia2019-2link")
}

fn load(name: &str) -> Scenario {
    let p = model_dir().join(name);
    Scenario::from_file(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn timed_run(s: &Scenario) -> RunOutput {
    let t0 = Instant::now();
    let out = sim::run(s).expect("run");
    eprintln!(
        "{}: {:.2} s wall (test profile)",
        s.name(),
        t0.elapsed().as_secs_f64()
    );
    out
}

fn dcrbf() -> &'static (Scenario, RunOutput) {
    static R: OnceLock<(Scenario, RunOutput)> = OnceLock::new();
    R.get_or_init(|| {
        let s = load("paper-dcrbf.toml");
        let o = timed_run(&s);
        (s, o)
    })
}

fn rbf() -> &'static (Scenario, RunOutput) {
    static R: OnceLock<(Scenario, RunOutput)> = OnceLock::new();
    R.get_or_init(|| {
        let s = load("paper-rbf.toml");
        let o = timed_run(&s);
        (s, o)
    })
}

#[test]
fn scenarios_carry_the_papers_values() {
    for (s, nodes) in [(&dcrbf().0, 32), (&rbf().0, 256)] {
        let c = s.config();
        assert_eq!(c.controller.k1, vec![35.0, 6.0]);
        assert_eq!(c.controller.k2, vec![65.0, 15.0]);
        assert_eq!(s.ka(), &[1.1, 2.1]);
        assert_eq!(s.x1_0(), &[0.0, 2.0]);
        assert_eq!(s.x2_0(), &[0.0, 0.0]);
        assert_eq!(c.duration, 30.0);
        assert_eq!(c.network.levels.as_deref(), Some(&[-1.0, 1.0][..]));
        // x_d = [sin 0.5t, 2cos 0.5t], checked against the closed form.
        let (mut xd, mut v, mut a) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        s.reference().eval_into(1.7, &mut xd, &mut v, &mut a);
        assert!(
            (xd[0] - (0.85f64).sin()).abs() < 1e-15
                && (xd[1] - 2.0 * (0.85f64).cos()).abs() < 1e-15
        );
        let f = s.force(0);
        let t = 0.4f64;
        let fx = f.at(t);
        assert!((fx[0] - (2.0 * t.cos() + 0.5)).abs() < 1e-15);
        assert_eq!(fx[1], 0.0);
        assert!((fx[2] - (t.sin() + 1.0)).abs() < 1e-15);
        let out = if nodes == 32 { &dcrbf().1 } else { &rbf().1 };
        assert_eq!(out.network.nodes, nodes);
        assert_eq!(out.network.weights, 2 * nodes);
    }
}

#[test]
fn both_runs_stay_inside_the_barrier_and_track() {
    for (s, out) in [dcrbf(), rbf()] {
        let m = &out.metrics;
        eprintln!(
            "{}: rms_e[5,30] = {:?}, max|e|[5,30] = {:?}, min margin = {:?}, violations = {}, max|τ| = {:?}, step median {} ns",
            s.name(),
            m.rms_e_window,
            m.max_abs_e_window,
            m.min_barrier_margin,
            m.violations,
            m.max_abs_tau,
            m.step_time_ns_median
        );
        assert!(
            out.outcome.is_completed(),
            "{}: {:?}",
            s.name(),
            out.outcome
        );
        assert_eq!(m.samples, 30_001);
        assert_eq!(m.violations, 0, "{}", s.name());
        // Independently of the accumulator: every traced sample is inside.
        for r in 0..out.trace.len() {
            for (x, ka) in out.trace.row(Signal::X1, r).iter().zip(s.ka()) {
                assert!(x.abs() < *ka);
            }
        }
        for i in 0..2 {
            assert!(m.min_barrier_margin[i] > 0.0);
            assert!(
                m.max_abs_e_window[i] < 0.05,
                "{} joint {i}: max|e| = {}",
                s.name(),
                m.max_abs_e_window[i]
            );
        }
        // The window statistics recomputed from the trace (every 10th sample).
        let t = &out.trace.t;
        for i in 0..2 {
            let e = out.trace.series(Signal::E, i);
            let max_w = t
                .iter()
                .zip(&e)
                .filter(|(t, _)| **t >= 5.0)
                .map(|(_, e)| e.abs())
                .fold(0.0, f64::max);
            assert!(max_w <= m.max_abs_e_window[i]);
            // e = x1 − x_d, from the trace's own columns.
            let (x1, xd) = (
                out.trace.series(Signal::X1, i),
                out.trace.series(Signal::Xd, i),
            );
            for k in 0..e.len() {
                assert!((e[k] - (x1[k] - xd[k])).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn dcrbf_tracks_at_least_as_well_as_rbf() {
    let (d, r) = (&dcrbf().1.metrics, &rbf().1.metrics);
    for i in 0..2 {
        assert!(
            d.rms_e_window[i] <= 1.1 * r.rms_e_window[i],
            "joint {i}: DCRBF {} vs RBF {}",
            d.rms_e_window[i],
            r.rms_e_window[i]
        );
    }
}

#[test]
fn same_seed_gives_a_bit_identical_trace() {
    let (s, first) = dcrbf();
    let again = sim::run(s).expect("run");
    assert_eq!(first.trace.len(), again.trace.len());
    for sig in Signal::ALL {
        let (a, b) = (first.trace.raw(sig), again.trace.raw(sig));
        assert!(
            a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()),
            "{sig:?} differs"
        );
    }
    assert!(
        first
            .trace
            .v1
            .iter()
            .zip(&again.trace.v1)
            .all(|(x, y)| x.to_bits() == y.to_bits())
    );
    // A different seed changes the noise, hence the trace.
    let mut other = s.clone();
    other.seed = s.seed + 1;
    let o = sim::run(&other).expect("run");
    assert!(
        o.trace
            .raw(Signal::Tau)
            .iter()
            .zip(first.trace.raw(Signal::Tau))
            .any(|(x, y)| x != y)
    );
}

/// Fig. 6 as the paper reads it (§4: "we assume that the neural network
/// approaches the ideal model W*, W_k* when time comes to 30 s"): W* is the
/// conventional RBF's learned `Ŵ(30 s)`, `W_k* = A†W*` (43), `ε = κW*` (44)
/// with `κ = E − AA†` formed explicitly, `ΔW = W* − AW_k* − ε`.
#[test]
fn fig6_delta_w_of_the_learned_weights_is_rounding_only() {
    let (s, out) = rbf();
    let spec = nn::GridSpec::uniform(4, &[-1.0, 1.0], s.config().network.width.unwrap());
    let conv = nn::ConventionalRbf::new(2, &spec).unwrap();
    let dc = nn::Dcrbf::new(2, &spec, false).unwrap();
    let a = nn::CompressionMatrix::for_networks(&conv, &dc).unwrap();
    let kappa = nn::analysis::kappa(&a, nn::size::SizeLimit::default()).unwrap();
    let (big_n, small) = (a.rows(), a.cols());
    assert_eq!((big_n, small), (256, 32));
    assert_eq!(out.final_weights.len(), 2 * big_n);
    let mut max_dw = 0.0f64;
    let mut max_w = 0.0f64;
    for g in 0..2 {
        let w = &out.final_weights[g * big_n..(g + 1) * big_n];
        max_w = w.iter().fold(max_w, |m, v| m.max(v.abs()));
        let mut wk = vec![0.0; small];
        nn::analysis::anova_projection(&a, w, &mut wk);
        let mut awk = vec![0.0; big_n];
        a.apply(&wk, &mut awk);
        for i in 0..big_n {
            let eps_i: f64 = (0..big_n).map(|j| kappa[(i, j)] * w[j]).sum();
            max_dw = max_dw.max((w[i] - awk[i] - eps_i).abs());
        }
    }
    eprintln!("fig6 (learned Ŵ(30 s), max|W*| = {max_w}): max|ΔW| = {max_dw:e}");
    assert!(max_w > 1e-3, "the RBF must have learned something");
    assert!(max_dw <= 1e-9, "max |ΔW| = {max_dw}");
}

/// Fig. 6 by least squares (eqs 40–46, NOTES erratum 3/4): `W* = φ†g` on the
/// samples `(Z, F(Z))` of the RBF run. The trajectory is close to a closed
/// curve in the 8-dimensional input space, so `φ` (3001 × 256) is
/// numerically rank-deficient: the plain minimum-norm `W*` has entries of
/// order 1e8 and fits no better. Both fits therefore use a truncated SVD with
/// the relative cut-off `rcond = 1e-6` (the value `cargo xtask
/// reproduce-paper` uses and reports, `APPROXIMATION_RCOND` in experiments); `ΔW` is then pure
/// rounding, below the absolute 1e-9.
#[test]
fn fig6_least_squares_analysis() {
    let (s, out) = rbf();
    let f6 = out
        .approximation
        .as_ref()
        .expect("paper-rbf.toml collects Fig. 6 samples");
    assert_eq!(f6.input_dim, 8);
    assert_eq!(f6.outputs, 2);
    assert!(f6.len() > 1000);
    let spec = nn::GridSpec::uniform(4, &[-1.0, 1.0], s.config().network.width.unwrap());
    let conv = nn::ConventionalRbf::new(2, &spec).unwrap();
    let dc = nn::Dcrbf::new(2, &spec, false).unwrap();
    let t0 = Instant::now();
    let opts = nn::analysis::AnalysisOptions {
        rcond: 1e-6,
        ..Default::default()
    };
    let wa = nn::analysis::weight_analysis_with(&conv, &dc, &f6.z, &f6.f, &opts)
        .expect("weight analysis");
    let max_w = wa
        .w_star
        .as_slice()
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    eprintln!(
        "fig6 LS ({} samples, {:.2} s): rank φ = {}, max|W*| = {:e}, max|ΔW| = {:e}, ‖ε‖/‖W*‖ = {}, max|μ| = {:e}, residuals conventional {:e} projected {:e} direct {:e}",
        f6.len(),
        t0.elapsed().as_secs_f64(),
        wa.rank_phi,
        max_w,
        wa.max_abs_delta_w,
        wa.eps_rel,
        wa.max_abs_mu,
        wa.residual_conventional,
        wa.residual_projected,
        wa.residual_direct
    );
    assert!(
        wa.max_abs_delta_w <= 1e-9,
        "max |ΔW| = {} (max |W*| = {max_w})",
        wa.max_abs_delta_w
    );
    // The truncation regularises without giving up the fit: the residual of
    // the conventional fit stays within 10 % of the untruncated one's.
    let plain = nn::analysis::weight_analysis(&conv, &dc, &f6.z, &f6.f).expect("plain analysis");
    assert!(
        wa.residual_conventional <= 1.1 * plain.residual_conventional,
        "truncated {} vs plain {}",
        wa.residual_conventional,
        plain.residual_conventional
    );
    // Erratum 3: the direct DCRBF fit is never worse than the projection.
    assert!(wa.residual_direct <= wa.residual_projected * (1.0 + 1e-9));
}

/// Erratum 16 (NOTES 11): Lemma 2.2's `|S′_i| ≤ √n·‖S‖` fails on the paper's
/// own trajectory, while the tight bound `m^{2(n−1)} = 4` (Cauchy–Schwarz) and
/// `‖S′‖²/‖S‖² ≤ λ_max(AAᵀ) = 32` hold on every sample.
#[test]
fn lemma_2_2_fails_on_the_paper_run() {
    let (s, out) = rbf();
    let f6 = out.approximation.as_ref().expect("Fig. 6 samples");
    let spec = nn::GridSpec::uniform(4, &[-1.0, 1.0], s.config().network.width.unwrap());
    let conv = nn::ConventionalRbf::new(2, &spec).unwrap();
    let dc = nn::Dcrbf::new(2, &spec, false).unwrap();
    let st = experiments::paper::approx_samples::regressor_stats(&conv, &dc, &f6.z).expect("stats");
    eprintln!("Lemma 2.2 on the rbf run: {st:?}");
    assert_eq!(st.samples, f6.len());
    assert!(
        st.max_component_ratio > 2f64.sqrt(),
        "the paper run is a counter-example: {st:?}"
    );
    assert!(st.max_component_ratio <= 4.0 * (1.0 + 1e-12));
    assert!(st.max_norm_ratio.powi(2) <= 32.0 * (1.0 + 1e-12));
    assert!(st.mean_scale > 1.0 && st.mean_scale <= 32.0);
}
