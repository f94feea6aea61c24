//! Issue 6: the 6-DOF (UR5) and 7-DOF (Panda) scenarios of `models/` run
//! inside the barrier. The files are run as shipped except for a shorter
//! duration (2.5 s, set through the TOML value as `cargo xtask sweep
//! --duration` does) and a metrics window that fits it ([1, 2.5] s).
//!
//! Checked against sources independent of the run: the URDF's joint limits
//! (read by robot-model), the closed-form DCRBF size `n·m⁴`, and the
//! reference sampled densely over the whole run.

use std::path::{Path, PathBuf};

use sim::{Outcome, RunOutput, Scenario, Signal};

/// Simulated seconds per scenario in the test.
const DURATION: f64 = 2.5;

fn models() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../models")
}

/// Loads `models/<rel>`, shortens it, and validates it through sim.
fn load_short(rel: &str) -> Scenario {
    let path = models().join(rel);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut v: toml::Value = toml::from_str(&text).expect("scenario TOML");
    let t = v.as_table_mut().expect("top-level table");
    t.insert("duration".into(), toml::Value::Float(DURATION));
    let out = t
        .get_mut("output")
        .and_then(toml::Value::as_table_mut)
        .expect("[output] table");
    out.insert(
        "metrics_window".into(),
        toml::Value::Array(vec![toml::Value::Float(1.0), toml::Value::Float(DURATION)]),
    );
    Scenario::from_toml_value(v, path.parent().unwrap(), &path.display().to_string())
        .unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// The URDF position limits `(lower, upper)` of the scenario's moving joints.
fn urdf_limits(s: &Scenario) -> Vec<(f64, f64)> {
    s.model()
        .joints()
        .iter()
        .map(|j| j.limits.position.expect("limited joint"))
        .collect()
}

/// Everything both arms must satisfy after a short run.
fn check_inside_barrier(s: &Scenario, out: &RunOutput, dof: usize) {
    let m = &out.metrics;
    assert_eq!(s.dof(), dof);
    assert_eq!(
        out.outcome,
        Outcome::Completed,
        "{}: {:?}",
        s.name(),
        out.outcome
    );
    assert_eq!(m.violations, 0, "{}: barrier violations", s.name());
    assert!(m.violations_per_joint.iter().all(|&v| v == 0));
    // DCRBF size, closed form n·m^d with m = 2, d = 4; one output per joint.
    assert_eq!(m.nodes, dof * 16);
    assert_eq!(m.weights, dof * dof * 16);
    // Every recorded sample is finite and strictly inside |x1 − c| < k_a
    // (the trace's x1 is the joint position q; c = 0 for the UR5).
    let ka = s.ka();
    let c = s.barrier_centre();
    assert_eq!(m.barrier_centre, c, "{}: metrics.barrier_centre", s.name());
    assert!(!out.trace.is_empty());
    for sig in Signal::ALL {
        assert!(
            out.trace.raw(sig).iter().all(|x| x.is_finite()),
            "{}: non-finite {sig:?}",
            s.name()
        );
    }
    let x1 = out.trace.raw(Signal::X1);
    for (k, x) in x1.iter().enumerate() {
        let j = k % dof;
        assert!(
            (x - c[j]).abs() < ka[j],
            "{}: joint {j} at {x} outside c ± k_a = {} ± {}",
            s.name(),
            c[j],
            ka[j]
        );
    }
    for (j, &margin) in m.min_barrier_margin.iter().enumerate() {
        assert!(margin > 0.0, "{}: joint {j} margin {margin}", s.name());
    }
    // Tracking: the error stays below 0.1 rad and 5 % of the barrier on every joint.
    for (j, (&e, &k)) in m.max_abs_e.iter().zip(ka).enumerate() {
        assert!(
            e < (0.05 * k).min(0.1),
            "{}: joint {j} max |e| = {e}",
            s.name()
        );
    }
    assert!(
        m.rms_e_window
            .iter()
            .chain(&m.max_abs_tau)
            .all(|x| x.is_finite())
    );
    // The actual joint positions stay inside the URDF's range, too (implied
    // when c ± k_a lies inside it, as for the centred URDF-derived barrier).
    let lim = urdf_limits(s);
    for (k, x) in x1.iter().enumerate() {
        let (lo, hi) = lim[k % dof];
        assert!(
            *x > lo && *x < hi,
            "{}: joint {} at {x} outside [{lo}, {hi}]",
            s.name(),
            k % dof
        );
    }
}

/// The reference stays inside both the barrier and the URDF range by
/// `min_gap` rad, sampled every 1 ms over the full file duration (20 s).
fn check_reference_inside(s: &Scenario, min_gap: f64) {
    let n = s.dof();
    let lim = urdf_limits(s);
    let (mut xd, mut v, mut a) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for k in 0..=20_000 {
        s.reference()
            .eval_into(k as f64 * 1e-3, &mut xd, &mut v, &mut a);
        for j in 0..n {
            let c = s.barrier_centre()[j];
            assert!(
                (xd[j] - c).abs() < s.ka()[j] - min_gap,
                "{}: x_d{j} = {} near c ± k_a = {c} ± {}",
                s.name(),
                xd[j],
                s.ka()[j]
            );
            assert!(
                xd[j] > lim[j].0 + min_gap && xd[j] < lim[j].1 - min_gap,
                "{}: x_d{j} near the URDF limit",
                s.name()
            );
        }
    }
}

#[test]
fn ur5_six_dof_runs_inside_the_barrier() {
    let s = load_short("ur5/ur5-iblf-dcrbf.toml");
    // k_a comes from the URDF limits (±2π) minus the file's 0.5 rad margin,
    // about 0 (the ranges are symmetric).
    assert!(s.barrier_centre().iter().all(|&c| c == 0.0));
    for (j, (&ka, (lo, hi))) in s.ka().iter().zip(urdf_limits(&s)).enumerate() {
        assert!(
            (ka - ((-lo).min(hi) - 0.5)).abs() < 1e-12,
            "joint {j}: k_a = {ka}"
        );
    }
    check_reference_inside(&s, 0.5);
    let out = sim::run(&s).expect("run");
    check_inside_barrier(&s, &out, 6);
}

#[test]
fn panda_seven_dof_runs_inside_the_barrier() {
    let s = load_short("panda/panda-iblf-dcrbf.toml");
    // The barrier is centred on each URDF range: c = (lower + upper)/2,
    // k_a = (upper − lower)/2 − 0.1 rad, so c ± k_a = [lower + 0.1, upper − 0.1],
    // inside the URDF range on every joint, including joints 4 and 6 whose
    // ranges exclude 0.
    let lim = urdf_limits(&s);
    assert!(lim[3].1 < 0.0 && lim[5].0 < 0.0, "joints 4 and 6 exclude 0");
    for (j, ((&ka, &c), (lo, hi))) in s
        .ka()
        .iter()
        .zip(s.barrier_centre())
        .zip(lim.iter().copied())
        .enumerate()
    {
        assert!((c - 0.5 * (lo + hi)).abs() < 1e-12, "joint {j}: c = {c}");
        assert!(
            (ka - (0.5 * (hi - lo) - 0.1)).abs() < 1e-12,
            "joint {j}: k_a = {ka}"
        );
        assert!(
            c - ka > lo && c + ka < hi,
            "joint {j}: c ± k_a inside the URDF range"
        );
    }
    // Joint 4 swings to |x_d − c| ≤ 0.985 rad against k_a = 1.401: 0.4 rad to spare.
    check_reference_inside(&s, 0.4);
    let out = sim::run(&s).expect("run");
    check_inside_barrier(&s, &out, 7);
}

#[test]
fn payload_and_friction_are_in_the_scenarios() {
    for rel in ["ur5/ur5-iblf-dcrbf.toml", "panda/panda-iblf-dcrbf.toml"] {
        let s = load_short(rel);
        let c = s.config();
        assert_eq!(c.robot.payloads.len(), 1, "{rel}: one tool payload");
        assert!(c.robot.payloads[0].mass > 0.0);
        assert!(s.friction().is_some(), "{rel}: friction-like disturbance");
        assert!(c.disturbance.noise_sigma > 0.0, "{rel}: noisy tool force");
        assert!(c.network.normalise, "{rel}: normalised DCRBF");
    }
}
