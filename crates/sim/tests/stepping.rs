//! The time-stepping scheme: the two weight schemes agree, the plant
//! integration converges in `dt` at a fixed controller rate, and the
//! controller rate is honoured.

use std::path::{Path, PathBuf};

use neurobarrier_sim::{Scenario, Signal};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link")
}

fn paper(edit: impl Fn(&mut toml::Table)) -> Scenario {
    let mut t: toml::Table = std::fs::read_to_string(dir().join("paper-dcrbf.toml"))
        .unwrap()
        .parse()
        .unwrap();
    t.insert("duration".into(), 3.0.into());
    edit(&mut t);
    Scenario::from_toml_value(t.into(), &dir(), "stepping").unwrap()
}

fn set(t: &mut toml::Table, table: &str, key: &str, v: toml::Value) {
    t.get_mut(table)
        .unwrap()
        .as_table_mut()
        .unwrap()
        .insert(key.into(), v);
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn zoh_exact_and_rk4_weights_agree() {
    // Both integrate the same linear ODE (50) with S, z held; RK4's error
    // for q·θ·dt = 1e-3 is far below 1e-10.
    let a = neurobarrier_sim::run(&paper(|_| {})).unwrap();
    let b =
        neurobarrier_sim::run(&paper(|t| set(t, "integrator", "weights", "rk4".into()))).unwrap();
    let scale = a.final_weights.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    assert!(scale > 1e-3);
    let d = max_diff(&a.final_weights, &b.final_weights);
    assert!(d < 1e-10 * scale.max(1.0), "final weights differ by {d}");
    assert!(max_diff(a.trace.raw(Signal::X1), b.trace.raw(Signal::X1)) < 1e-10);
}

#[test]
fn plant_integration_converges_in_dt() {
    // Controller fixed at 2 ms, noise off; plant at 1 ms, 0.5 ms, 0.25 ms.
    // RK4 is 4th order, so successive differences shrink by ≈ 16.
    let run = |dt: f64| {
        let s = paper(|t| {
            set(t, "integrator", "dt", dt.into());
            set(t, "integrator", "controller_period", 0.002.into());
            set(t, "disturbance", "noise_sigma", 0.0.into());
        });
        assert_eq!(s.substeps(), (0.002 / dt).round() as usize);
        neurobarrier_sim::run(&s).unwrap()
    };
    let (a, b, c) = (run(1e-3), run(5e-4), run(2.5e-4));
    let d1 = max_diff(a.trace.raw(Signal::X1), b.trace.raw(Signal::X1));
    let d2 = max_diff(b.trace.raw(Signal::X1), c.trace.raw(Signal::X1));
    eprintln!("x1 differences: dt 1 → 0.5 ms {d1:e}, 0.5 → 0.25 ms {d2:e}");
    assert!(d1 < 1e-6, "dt 1 ms vs 0.5 ms: {d1}");
    assert!(d2 < d1 / 8.0, "no 4th-order convergence: {d1} then {d2}");
}

#[test]
fn controller_rate_is_honoured() {
    let s = paper(|t| set(t, "integrator", "controller_period", 0.004.into()));
    assert_eq!(s.substeps(), 4);
    assert_eq!(s.periods(), 750);
    let out = neurobarrier_sim::run(&s).unwrap();
    assert_eq!(out.metrics.samples, 751);
    // Traced every 10th sample: 0, 40 ms, 80 ms, …
    assert!((out.trace.t[1] - 0.04).abs() < 1e-12);
    assert!(out.outcome.is_completed());
    assert_eq!(out.metrics.violations, 0);
}
