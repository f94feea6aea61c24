//! The comparison study (issue 24) on reduced configurations: the sampled
//! scenarios (inside the barrier, disjoint training and held-out sets,
//! deterministic), the stability screen, the impulsive plant's pulses, the
//! effort metric on a run, the batched engine against the single-run one
//! (every law, the impulsive and model-error conditions), determinism of
//! the study on both engines, and the `--quick` study end to end (what CI
//! runs: `cargo xtask compare --quick` is the same call).

use std::path::{Path, PathBuf};

use neurobarrier_experiments::compare::design::{CompareOptions, Condition, Law, Robot};
use neurobarrier_experiments::compare::run::{model_error_variant, run_study};
use neurobarrier_experiments::compare::scenarios::sample;
use neurobarrier_experiments::compare::simulate::{
    RunMetrics, RunSetup, run_scenarios, simulate, simulate_batch,
};
use neurobarrier_experiments::compare::{analysis, compare, conclusions, report};
use neurobarrier_experiments::sweep::Engine;

fn models() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models")
}

fn base(robot: Robot) -> sim::Scenario {
    sim::Scenario::from_file(&models().join(robot.base_file())).unwrap()
}

#[test]
fn sampled_references_lie_inside_the_barrier_and_the_sets_are_disjoint() {
    let dir = tempfile::tempdir().unwrap();
    for robot in Robot::ALL {
        let b = base(robot);
        let sets = sample(robot, b.config(), b.base_dir(), 24, 10, 30, dir.path()).unwrap();
        let training = sets.training();
        assert_eq!(training.variants().len(), 10);
        assert_eq!(sets.held_out().len(), 30);
        let (ka, c) = (b.ka(), b.barrier_centre());
        for v in training.variants().iter().chain(sets.held_out()) {
            for (i, j) in v.control.reference.joints.iter().enumerate() {
                let bound = (j.offset - c[i]).abs()
                    + j.terms.iter().map(|h| h.amplitude.abs()).sum::<f64>();
                assert!(
                    bound < ka[i],
                    "{} scenario {} joint {i}: {bound} ≥ {}",
                    robot.name(),
                    v.index,
                    ka[i]
                );
                assert!((v.control.initial.x1[i] - c[i]).abs() < ka[i]);
            }
            // the draws are inside the stated intervals
            assert!(v.draw.link_mass.iter().all(|f| (0.7..=1.3).contains(f)));
            assert!(v.draw.link_inertia.iter().all(|f| (0.7..=1.3).contains(f)));
            assert!(v.draw.amplitude.iter().all(|f| (0.5..=1.0).contains(f)));
            assert!((0.5..=1.5).contains(&v.draw.disturbance));
            // the controller's model has the nominal payload, the plant the sampled one
            let tool = |cfg: &sim::config::ScenarioConfig| {
                cfg.robot.payloads.iter().map(|p| p.mass).sum::<f64>()
            };
            assert!((tool(&v.plant) - v.draw.payload_kg).abs() < 1e-12);
            assert!((tool(&v.control) - sets.distribution.nominal_payload).abs() < 1e-12);
        }
        // no held-out scenario equals a training one
        for h in sets.held_out() {
            for t in training.variants() {
                assert!(h.seed != t.seed && h.draw != t.draw);
            }
        }
        // the plant's URDF is the nominal one scaled: its total mass differs
        let p = sim::Scenario::from_config(sets.held_out()[0].plant.clone(), b.base_dir(), "p")
            .unwrap();
        let n = sim::Scenario::from_config(sets.held_out()[0].control.clone(), b.base_dir(), "n")
            .unwrap();
        let extra = sets.held_out()[0].draw.payload_kg - sets.distribution.nominal_payload;
        assert!((p.model().total_mass() - n.model().total_mass() - extra).abs() > 1e-6);
    }
}

#[test]
fn sampling_is_deterministic_for_a_seed() {
    let (d1, d2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let b = base(Robot::TwoLink);
    let a = sample(Robot::TwoLink, b.config(), b.base_dir(), 7, 3, 4, d1.path()).unwrap();
    let c = sample(Robot::TwoLink, b.config(), b.base_dir(), 7, 3, 4, d2.path()).unwrap();
    let other = sample(Robot::TwoLink, b.config(), b.base_dir(), 8, 3, 4, d2.path()).unwrap();
    for (x, y) in a.held_out().iter().zip(c.held_out()) {
        assert_eq!(x.draw, y.draw);
        assert_eq!(x.seed, y.seed);
    }
    assert_ne!(a.held_out()[0].draw, other.held_out()[0].draw);
}

fn setup(d: f64) -> RunSetup {
    RunSetup {
        duration: d,
        window_start: d / 3.0,
        period: None,
        delay: 0,
    }
}

#[test]
fn the_stability_screen_rejects_a_sampled_instability_and_passes_a_stable_run() {
    let dir = tempfile::tempdir().unwrap();
    let b = base(Robot::TwoLink);
    let sets = sample(
        Robot::TwoLink,
        b.config(),
        b.base_dir(),
        24,
        1,
        1,
        dir.path(),
    )
    .unwrap();
    let v = &sets.held_out()[0];
    let (ka, c) = (b.ka(), b.barrier_centre());
    let ok = simulate(
        v,
        Condition::Nominal,
        Law::ComputedTorque,
        &[30.0],
        &setup(3.0),
        ka,
        c,
    )
    .unwrap();
    assert!(ok.completed && ok.unstable.is_none(), "{ok:?}");
    assert!(ok.rms_e < 0.05 && ok.effort_g > 0.0 && ok.effort_dot > 0.0);
    // K_d = 2ω = 1000 1/s at T = 5 ms: T·K_d = 5 > 2, the sampled loop diverges
    let slow = RunSetup {
        period: Some(5e-3),
        ..setup(3.0)
    };
    let bad = simulate(
        v,
        Condition::Nominal,
        Law::ComputedTorque,
        &[500.0],
        &slow,
        ka,
        c,
    )
    .unwrap();
    assert!(bad.unstable.is_some(), "{bad:?}");
    // the actuator-limited condition reports saturation
    let lim = simulate(
        v,
        Condition::ActuatorLimits,
        Law::IblfDcrbf,
        &[4.0, 1.0],
        &setup(3.0),
        ka,
        c,
    )
    .unwrap();
    assert!(lim.peak_tau > 0.0 && lim.saturated > 0.0, "{lim:?}");
}

#[test]
fn the_impulsive_plant_carries_the_pulses_and_the_controller_does_not() {
    use neurobarrier_experiments::compare::design::{IMPULSE_TIMES, IMPULSE_WIDTH};
    let dir = tempfile::tempdir().unwrap();
    let b = base(Robot::TwoLink);
    let sets = sample(
        Robot::TwoLink,
        b.config(),
        b.base_dir(),
        24,
        1,
        3,
        dir.path(),
    )
    .unwrap();
    let (ka, c) = (b.ka(), b.barrier_centre());
    for v in sets.held_out() {
        let law = Law::IblfDcrbf;
        let p = law.base_point();
        let (cs, ps) = run_scenarios(v, Condition::Impulsive, law, &p, &setup(3.0), ka, c).unwrap();
        assert!(cs.pulses().is_empty());
        assert_eq!(ps.pulses().len(), IMPULSE_TIMES.len());
        for (pulse, t0) in ps.pulses().iter().zip(IMPULSE_TIMES) {
            assert_eq!((pulse.start, pulse.width), (t0, IMPULSE_WIDTH));
            // 20 and 5 N·m toward the nearer barrier: the sign of x_d − c at t0
            let (mut xd, mut d1, mut d2) = ([0.0; 2], [0.0; 2], [0.0; 2]);
            cs.reference().eval_into(t0, &mut xd, &mut d1, &mut d2);
            for (i, amp) in [20.0, 5.0].into_iter().enumerate() {
                let sign = if xd[i] - c[i] < 0.0 { -1.0 } else { 1.0 };
                assert_eq!(
                    pulse.torque[i],
                    sign * amp,
                    "scenario {} t0 {t0} joint {i}",
                    v.index
                );
            }
        }
        let (_, nominal) =
            run_scenarios(v, Condition::Nominal, law, &p, &setup(3.0), ka, c).unwrap();
        assert!(nominal.pulses().is_empty());
    }
}

/// Relative agreement `|a − b| ≤ tol·(1 + |b|)` of two runs' metrics (NaN
/// only against NaN), the outcome's kind and the stability verdict; returns
/// the largest `|a − b| / (1 + |b|)` (NaN when not compared). A run that diverged (its state went
/// non-finite: a sampled instability) agrees in outcome and verdict only:
/// its metrics grow exponentially from the rounding difference (1e130 N²·m²/s
/// and up in the quick study) and agree to no digit, on any two plants
/// that round differently.
fn same_metrics(what: &str, a: &RunMetrics, b: &RunMetrics, tol: f64) -> f64 {
    let kind = |o: &str| {
        o.split(|c: char| !c.is_alphanumeric())
            .next()
            .unwrap_or("")
            .to_owned()
    };
    assert_eq!(a.completed, b.completed, "{what}: completed");
    assert_eq!(
        kind(&a.outcome),
        kind(&b.outcome),
        "{what}: {} vs {}",
        a.outcome,
        b.outcome
    );
    assert_eq!(
        a.unstable.is_some(),
        b.unstable.is_some(),
        "{what}: {:?} vs {:?}",
        a.unstable,
        b.unstable
    );
    assert_eq!(a.violations, b.violations, "{what}: violations");
    let mut worst = 0.0_f64;
    if kind(&b.outcome) == "Diverged" {
        return f64::NAN;
    }
    for (name, x, y) in [
        ("rms_e", a.rms_e, b.rms_e),
        ("rms_e_transient", a.rms_e_transient, b.rms_e_transient),
        ("effort_g", a.effort_g, b.effort_g),
        ("effort_dot", a.effort_dot, b.effort_dot),
        ("peak_tau", a.peak_tau, b.peak_tau),
        ("margin_ratio", a.margin_ratio, b.margin_ratio),
        ("near_barrier_s", a.near_barrier_s, b.near_barrier_s),
        ("saturated", a.saturated, b.saturated),
    ] {
        let ok = x == y || (x.is_nan() && y.is_nan()) || (x - y).abs() <= tol * (1.0 + y.abs());
        assert!(ok, "{what}: {name} batched {x:e}, single {y:e}");
        if x.is_finite() && y.is_finite() {
            worst = worst.max((x - y).abs() / (1.0 + y.abs()));
        }
    }
    worst
}

/// The batched engine's metrics equal the single-run engine's, run by run,
/// within 1e-9 relative (the lane plant's ABA rounds differently from
/// nalgebra's, ≤ 1e-12 relative per state over sim's tests/batch.rs runs;
/// the metrics are sums over thousands of samples of those states, so 1e-9
/// leaves three orders of margin while staying far below the 3 significant
/// digits the report prints): both robots, every law at its shipped gains,
/// on the quick study's held-out scenarios (4, so one full group of
/// lanes), under the nominal, impulsive and stress conditions (stress:
/// actuator limits, so those runs take the single-run fallback inside the
/// batch), with a model error (payload = the arm's mass, inertias × 1.3),
/// and with the frontier's loop edits (2 ms period; a 2-sample sensing
/// delay, the fallback again).
#[test]
fn the_batched_engine_gives_the_single_engine_metrics() {
    const TOL: f64 = 1e-9;
    let dir = tempfile::tempdir().unwrap();
    for robot in Robot::ALL {
        let b = base(robot);
        let sets = sample(robot, b.config(), b.base_dir(), 24, 2, 4, dir.path()).unwrap();
        let (ka, c) = (b.ka(), b.barrier_centre());
        let arm = b.model().total_mass();
        let duration = if robot == Robot::TwoLink { 3.0 } else { 1.5 };
        let held = sets.held_out();
        let me_dir = dir.path().join(format!("{}-model-error", robot.name()));
        std::fs::create_dir_all(&me_dir).unwrap();
        let erred: Vec<_> = held
            .iter()
            .map(|v| model_error_variant(v, 1.0, 1.3, arm, &me_dir).unwrap())
            .collect();
        let plain = setup(duration);
        let period = RunSetup {
            period: Some(2e-3),
            ..plain
        };
        let delay = RunSetup { delay: 2, ..plain };
        let cases = [
            ("nominal", Condition::Nominal, held, plain),
            ("impulsive", Condition::Impulsive, held, plain),
            ("stress", Condition::Stress, held, plain),
            ("model error", Condition::Nominal, &erred[..], plain),
            (
                "model error impulsive",
                Condition::Impulsive,
                &erred[..],
                plain,
            ),
            ("period 2 ms", Condition::Impulsive, &held[..2], period),
            ("delay 2", Condition::Nominal, &held[..2], delay),
        ];
        let (mut compared, mut worst) = (0, 0.0_f64);
        for law in Law::ALL.into_iter().filter(|l| l.runs_on(robot)) {
            let p = law.base_point();
            for (name, cond, vs, s) in &cases {
                let single: Vec<RunMetrics> = vs
                    .iter()
                    .map(|v| simulate(v, *cond, law, &p, s, ka, c))
                    .collect::<Result<_, _>>()
                    .unwrap();
                let batched = simulate_batch(vs, *cond, law, &p, s, ka, c).unwrap();
                assert_eq!(batched.len(), single.len());
                for ((a, e), v) in batched.iter().zip(&single).zip(vs.iter()) {
                    let what = format!(
                        "{} / {name} / {} / scenario {}",
                        robot.name(),
                        law.key(),
                        v.index
                    );
                    let d = same_metrics(&what, a, e, TOL);
                    if !d.is_nan() {
                        worst = worst.max(d);
                        compared += 1;
                    }
                }
            }
        }
        // nearly every run is bounded at the shipped gains
        assert!(compared > 240, "{compared} runs compared");
        eprintln!(
            "{}: {compared} bounded runs, largest relative metric difference {worst:.2e}",
            robot.name()
        );
    }
}

fn tiny(out: PathBuf) -> CompareOptions {
    let mut o = CompareOptions::quick(out, models());
    o.robots = vec![Robot::TwoLink];
    o.conditions = vec![Condition::Nominal, Condition::Stress];
    o.laws = vec![
        Law::IblfDcrbf,
        Law::LeakyIntegral,
        Law::BacksteppingDcrbf,
        Law::ComputedTorque,
    ];
    o.sizes.duration_two_link = 3.0;
    o.sweeps = false;
    o
}

#[test]
fn the_study_is_deterministic_for_fixed_seeds() {
    let (d1, d2) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let a = run_study(&tiny(d1.path().into()), &d1.path().join("u"), None).unwrap();
    let b = run_study(&tiny(d2.path().into()), &d2.path().join("u"), None).unwrap();
    let strip = |s: &neurobarrier_experiments::compare::Study| {
        let mut v = serde_json::to_value(s).unwrap();
        v.as_object_mut().unwrap().remove("wall_s");
        v
    };
    assert_eq!(strip(&a), strip(&b));
    // the single-run engine tunes to the same points and measures the same
    // held-out runs (the tuner's choices could only differ at a tie of J
    // within the engines' 1e-12 rounding)
    let d3 = tempfile::tempdir().unwrap();
    let mut o = tiny(d3.path().into());
    o.engine = Engine::Single;
    let s = run_study(&o, &d3.path().join("u"), None).unwrap();
    assert_eq!(s.tuned.len(), a.tuned.len());
    for (x, y) in a.tuned.iter().zip(&s.tuned) {
        assert_eq!((x.law, x.evaluations), (y.law, y.evaluations));
        for (p, q) in x.best.iter().zip(&y.best) {
            assert!((p - q).abs() <= 1e-9 * q.abs(), "{:?}: {p} vs {q}", x.law);
        }
    }
    assert_eq!(s.cells.len(), a.cells.len());
    for (x, y) in a.cells.iter().zip(&s.cells) {
        for (k, (r, q)) in x.runs.iter().zip(&y.runs).enumerate() {
            let what = format!("{:?} / {:?} / run {k}", x.condition, x.law);
            same_metrics(&what, r, q, 1e-9);
        }
    }
    // every tuned law was evaluated within its budget and reports its edges
    for t in &a.tuned {
        assert!(t.evaluations <= a.sizes.budget && t.j.is_finite(), "{t:?}");
    }
    // the paired comparisons pair the same scenarios
    let pairs = analysis::compare_pairs(&a, Law::IblfDcrbf, 0.1);
    assert!(pairs.iter().all(|p| p.n <= a.sizes.held_out));
    let sums = report::summaries(&a);
    let c = conclusions::conclude(&a, &sums, &pairs);
    assert!(!c.dcrbf_vs_baselines.is_empty() && !c.barrier.is_empty());
    for l in c.lines() {
        assert!(
            l.contains("95 % BCa"),
            "a conclusion without its interval: {l}"
        );
    }
}

#[test]
fn the_quick_study_runs_and_writes_its_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("compare");
    let r = compare(&CompareOptions::quick(out.clone(), models()), None).unwrap();
    for f in [
        "report.md",
        "metrics.json",
        "summary.json",
        "compare-2-link-metrics.png",
        "compare-panda-pareto.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let md = &r.markdown;
    assert!(
        md.contains("Tuned cells on an edge:") && md.contains("## Conclusions"),
        "{md}"
    );
    // re-rendering from metrics.json gives the same report
    let again = neurobarrier_experiments::compare::render(&out, &models()).unwrap();
    assert_eq!(&again, md);
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(s["readme"].as_array().is_some_and(|a| a.len() > 1));
    // every law ran in every condition on both robots
    let expect: usize = Robot::ALL
        .iter()
        .map(|r| Law::ALL.iter().filter(|l| l.runs_on(*r)).count() * Condition::ALL.len())
        .sum();
    assert_eq!(r.study.cells.len(), expect);
    assert!(
        !r.study.frontier.is_empty()
            && !r.study.model_error.is_empty()
            && !r.study.pareto.is_empty()
    );
    // the frontier is measured at the base gains, on scenarios that pass there
    for f in &r.study.frontier {
        assert_eq!(f.params, f.law.base_point(), "{f:?}");
        assert!(f.scenarios.len() <= 2 && (f.scenarios.is_empty() || f.max_delay.is_some()));
    }
    the_conclusions_state_only_plausible_numbers(&r.study);
}

/// Every number in a generated sentence, in order: a maximal
/// `[-]digits[.digits][e[-]digits]` not glued to a preceding letter, digit
/// or `_` (so `2-link` gives 2, `Q1` and `k_a` nothing).
fn numbers(text: &str) -> Vec<f64> {
    let c: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let glued = i > 0 && (c[i - 1].is_alphanumeric() || c[i - 1] == '_' || c[i - 1] == '.');
        let neg = (c[i] == '-' || c[i] == '−') && c.get(i + 1).is_some_and(char::is_ascii_digit);
        if glued || !(c[i].is_ascii_digit() || neg) {
            i += 1;
            continue;
        }
        let mut t = String::new();
        if neg {
            t.push('-');
            i += 1;
        }
        while i < c.len() && (c[i].is_ascii_digit() || c[i] == '.') {
            t.push(c[i]);
            i += 1;
        }
        if i + 1 < c.len()
            && c[i] == 'e'
            && (c[i + 1].is_ascii_digit()
                || (c[i + 1] == '-' && c.get(i + 2).is_some_and(char::is_ascii_digit)))
        {
            t.push('e');
            i += 1;
            if c[i] == '-' {
                t.push('-');
                i += 1;
            }
            while i < c.len() && c[i].is_ascii_digit() {
                t.push(c[i]);
                i += 1;
            }
        }
        out.push(t.trim_end_matches('.').parse::<f64>().unwrap_or(f64::NAN));
    }
    out
}

#[test]
fn numbers_are_read_from_sentences() {
    let v = numbers(
        "2-link, Q1: x − y = -0.00129 [-1.36e-3, 2.99e127] rad (n = 29), p = 4.10e-8, k_a 62 %.",
    );
    assert_eq!(
        v,
        vec![2.0, -0.00129, -1.36e-3, 2.99e127, 29.0, 4.10e-8, 62.0]
    );
}

/// Issue 24's rule for generated conclusions, on the quick study: every
/// sentence names its test and its 95 % interval (or says why none is
/// made), states its pairs, and every number in it is finite and
/// physically plausible: |x| < 1e6 (rad-valued errors, p-values, counts,
/// percentages), and a difference of min margin / k_a between two stable
/// runs within [-1, 1] (each ratio is at most 1, and a stable run does not
/// cross the barrier by k_a).
fn the_conclusions_state_only_plausible_numbers(s: &neurobarrier_experiments::compare::Study) {
    let sums = report::summaries(s);
    let pairs = analysis::compare_pairs(s, Law::IblfDcrbf, s.tost_margin);
    let c = conclusions::conclude(s, &sums, &pairs);
    let lines = c.lines();
    assert!(lines.len() > 10, "{lines:?}");
    for l in &lines {
        for bad in ["NaN", "∞", "—"] {
            assert!(!l.contains(bad), "{bad} in a conclusion: {l}");
        }
        assert!(
            !l.split(|c: char| !c.is_alphanumeric()).any(|w| w == "inf"),
            "inf in a conclusion: {l}"
        );
        assert!(
            l.contains("95 % BCa"),
            "a conclusion without its interval: {l}"
        );
        assert!(
            l.contains("Wilcoxon") || l.contains("paired"),
            "a conclusion without its test: {l}"
        );
        if !l.contains("not compared") {
            assert!(l.contains("n = "), "a conclusion without its n: {l}");
        }
        for x in numbers(l) {
            assert!(x.is_finite() && x.abs() < 1e6, "implausible {x} in: {l}");
        }
        if let Some((_, rest)) = l.split_once("min margin/k_a iBLF − backstepping ") {
            let m = numbers(rest);
            assert!(m.len() >= 3, "{l}");
            for x in &m[..3] {
                assert!(
                    (-1.0..=1.0).contains(x),
                    "margin/k_a difference {x} in: {l}"
                );
            }
        }
    }
}
