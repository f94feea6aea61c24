//! The centred barrier `|x1 − c| < k_a` (`barrier_centre`,
//! `k_a_from_urdf_limits = { centred = true }`): a change of coordinates in
//! front of the unchanged controller. Checked against an equivalent shifted
//! problem (joint 1 of the 2-link arm is cyclic without gravity and external
//! force, so shifting it by `c` changes nothing physical), against the
//! controller's own diagnostics, and against the uncentred run (`c = 0`
//! reproduces it bit for bit). Also: the typed errors.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use neurobarrier_sim::{Outcome, RunOutput, Scenario, ScenarioError, Signal, Simulation};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link")
}

/// The paper's DCRBF scenario, shortened to `duration` s.
fn paper(duration: f64) -> toml::Table {
    let mut t: toml::Table = std::fs::read_to_string(dir().join("paper-dcrbf.toml"))
        .unwrap()
        .parse()
        .unwrap();
    t.insert("duration".into(), duration.into());
    t
}

fn table<'a>(t: &'a mut toml::Table, k: &str) -> &'a mut toml::Table {
    t.get_mut(k).unwrap().as_table_mut().unwrap()
}

fn floats(v: &[f64]) -> toml::Value {
    toml::Value::Array(v.iter().map(|x| (*x).into()).collect())
}

fn load(t: toml::Table) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_value(t.into(), &dir(), "centred-test")
}

fn bits_equal(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

fn same_run(a: &RunOutput, b: &RunOutput) {
    assert_eq!(a.outcome, b.outcome);
    assert_eq!(a.trace.t, b.trace.t);
    for sig in Signal::ALL {
        assert!(bits_equal(a.trace.raw(sig), b.trace.raw(sig)), "{sig:?}");
    }
    assert!(bits_equal(&a.trace.v1, &b.trace.v1));
    assert!(bits_equal(&a.final_weights, &b.final_weights));
    let (ma, mb) = (&a.metrics, &b.metrics);
    assert_eq!(ma.rms_e, mb.rms_e);
    assert_eq!(ma.min_barrier_margin, mb.min_barrier_margin);
    assert_eq!(ma.violations, mb.violations);
    assert_eq!(ma.bounds.v2_0.to_bits(), mb.bounds.v2_0.to_bits());
}

#[test]
fn zero_centre_reproduces_the_uncentred_run_bit_for_bit() {
    let base = load(paper(2.0)).unwrap();
    assert_eq!(base.barrier_centre(), &[0.0, 0.0]);
    assert!(!base.is_centred());
    let mut t = paper(2.0);
    table(&mut t, "controller").insert("barrier_centre".into(), floats(&[0.0, 0.0]));
    let zero = load(t).unwrap();
    assert_eq!(zero.kc1(), base.kc1());
    let (a, b) = (
        neurobarrier_sim::run(&base).unwrap(),
        neurobarrier_sim::run(&zero).unwrap(),
    );
    assert!(a.outcome.is_completed());
    same_run(&a, &b);
    assert_eq!(a.metrics.barrier_centre, vec![0.0, 0.0]);
}

#[test]
fn centred_urdf_barrier_on_a_symmetric_range_is_the_uncentred_one() {
    // The 2-link URDF's limits are ±π: the centred form gives c = 0 and
    // k_a = π − margin, exactly what the uncentred form gives.
    let with = |centred: bool| {
        let mut t = paper(1.0);
        let c = table(&mut t, "controller");
        c.remove("k_a");
        let mut lim = toml::Table::new();
        lim.insert("margin".into(), 0.5.into());
        lim.insert("centred".into(), centred.into());
        c.insert("k_a_from_urdf_limits".into(), lim.into());
        load(t).unwrap()
    };
    let (u, c) = (with(false), with(true));
    assert_eq!(c.barrier_centre(), &[0.0, 0.0]);
    assert_eq!(c.ka(), u.ka());
    assert!((c.ka()[0] - (PI - 0.5)).abs() < 1e-15);
    same_run(
        &neurobarrier_sim::run(&u).unwrap(),
        &neurobarrier_sim::run(&c).unwrap(),
    );
}

/// The paper's arm without gravity and external force (joint 1 cyclic), with
/// joint 1's reference, initial position and barrier centre shifted by `c1`.
fn shifted(c1: f64, centre: bool) -> Scenario {
    let mut t = paper(2.0);
    t.remove("disturbance");
    table(&mut t, "robot").insert("gravity".into(), floats(&[0.0, 0.0, 0.0]));
    let r = table(&mut t, "reference");
    let j1 = r.get_mut("joints").unwrap().as_array_mut().unwrap()[0]
        .as_table_mut()
        .unwrap();
    j1.insert("offset".into(), c1.into());
    table(&mut t, "initial").insert("x1".into(), floats(&[c1, 2.0]));
    if centre {
        table(&mut t, "controller").insert("barrier_centre".into(), floats(&[c1, 0.0]));
    }
    table(&mut t, "output").insert("fig6_samples".into(), true.into());
    load(t).unwrap()
}

#[test]
fn centred_run_equals_the_shifted_problem() {
    let c1 = 0.7;
    let plain = shifted(0.0, false);
    let moved = shifted(c1, true);
    assert_eq!(moved.barrier_centre(), &[c1, 0.0]);
    // Assumption 1 about c: |x_d1 − c1| ≤ 1 < k_a1 = 1.1.
    assert_eq!(moved.kc1(), plain.kc1());
    let (a, b) = (
        neurobarrier_sim::run(&plain).unwrap(),
        neurobarrier_sim::run(&moved).unwrap(),
    );
    assert!(a.outcome.is_completed() && b.outcome.is_completed());
    assert_eq!(b.metrics.barrier_centre, vec![c1, 0.0]);
    let close = |x: &[f64], y: &[f64], tol: f64, what: &str| {
        assert_eq!(x.len(), y.len());
        for (k, (p, q)) in x.iter().zip(y).enumerate() {
            assert!((p - q).abs() <= tol, "{what}[{k}]: {p} vs {q}");
        }
    };
    // The trace is in joint coordinates: x1 and x_d of joint 1 are shifted by c1 …
    let n = 2;
    let shift = |sig: Signal| -> Vec<f64> {
        b.trace
            .raw(sig)
            .iter()
            .enumerate()
            .map(|(k, x)| if k % n == 0 { x - c1 } else { *x })
            .collect()
    };
    close(&shift(Signal::X1), a.trace.raw(Signal::X1), 1e-9, "x1 − c");
    close(
        &shift(Signal::Xd),
        a.trace.raw(Signal::Xd),
        1e-12,
        "x_d − c",
    );
    // … and everything the controller computes is the same.
    for sig in [
        Signal::X2,
        Signal::Alpha,
        Signal::AlphaDot,
        Signal::E,
        Signal::Z,
        Signal::Tau,
        Signal::WeightNorm,
    ] {
        close(b.trace.raw(sig), a.trace.raw(sig), 1e-7, sig.stem());
    }
    close(&b.trace.v1, &a.trace.v1, 1e-9, "v1");
    // Metrics in the barrier's coordinates: margin k_a − |x1 − c|.
    close(
        &b.metrics.min_barrier_margin,
        &a.metrics.min_barrier_margin,
        1e-9,
        "margin",
    );
    assert_eq!(b.metrics.violations, 0);
    // Approximation samples (Fig. 6): Z is what the network saw (x1 − c), F(Z) the same physics.
    let (fa, fb) = (
        a.approximation.as_ref().unwrap(),
        b.approximation.as_ref().unwrap(),
    );
    close(&fb.z, &fa.z, 1e-7, "Z");
    close(&fb.f, &fa.f, 1e-6, "F(Z)");
}

#[test]
fn controller_input_is_q_minus_c() {
    let c1 = 0.7;
    let s = shifted(c1, true);
    let c = s.barrier_centre().to_vec();
    let mut sim = Simulation::new(&s).unwrap();
    for _ in 0..50 {
        let q: Vec<f64> = sim.state().0.to_vec();
        assert!(sim.step());
        let d = sim.controller().diagnostics();
        // the state layout: ξ_i = [x1_i, x2_i, α_i, α̇_i] with x1 = q − c.
        for i in 0..2 {
            assert_eq!(d.nn_input[4 * i].to_bits(), (q[i] - c[i]).to_bits());
        }
    }
    // The first sample's V1 (7) is the iBLF of e = x1 − x_d about x_d − c:
    // V1 = Σ ∫₀^{e} σ k_a²/(k_a² − (σ + x_d − c)²) dσ = 0 at e(0) = 0.
    let out = sim.finish();
    assert!(out.trace.v1[0].abs() < 1e-12, "{}", out.trace.v1[0]);
}

#[test]
fn centred_barrier_checks_reference_and_initial_state_about_c() {
    // Reference about 0.7 with k_a1 = 1.1: fine about c1 = 0.7 (bound 1.0) …
    let ok = shifted(0.7, true);
    assert_eq!(ok.kc1()[0], 1.0);
    // … but outside a barrier about 0 (bound 1.7 ≥ 1.1).
    let mut t = paper(1.0);
    let j1 = table(&mut t, "reference")
        .get_mut("joints")
        .unwrap()
        .as_array_mut()
        .unwrap()[0]
        .as_table_mut()
        .unwrap();
    j1.insert("offset".into(), 0.7.into());
    table(&mut t, "initial").insert("x1".into(), floats(&[0.7, 2.0]));
    match load(t.clone()) {
        Err(ScenarioError::ReferenceOutsideBarrier {
            joint, kc1, centre, ..
        }) => {
            assert_eq!(joint, 0);
            assert!((kc1 - 1.7).abs() < 1e-15);
            assert_eq!(centre, 0.0);
        }
        other => panic!("expected ReferenceOutsideBarrier, got {other:?}"),
    }
    // x1(0) is checked about c: 1.9 is outside 0.7 ± 1.1.
    table(&mut t, "controller").insert("barrier_centre".into(), floats(&[0.7, 0.0]));
    table(&mut t, "initial").insert("x1".into(), floats(&[1.9, 2.0]));
    match load(t) {
        Err(ScenarioError::InitialOutsideBarrier {
            joint,
            x1,
            ka,
            centre,
            ..
        }) => assert_eq!((joint, x1, ka, centre), (0, 1.9, 1.1, 0.7)),
        other => panic!("expected InitialOutsideBarrier, got {other:?}"),
    }
}

#[test]
fn non_positive_centred_k_a_is_a_typed_error_naming_the_joint() {
    for margin in [PI, 4.0] {
        let mut t = paper(1.0);
        let c = table(&mut t, "controller");
        c.remove("k_a");
        let mut lim = toml::Table::new();
        lim.insert("margin".into(), margin.into());
        lim.insert("centred".into(), true.into());
        c.insert("k_a_from_urdf_limits".into(), lim.into());
        match load(t) {
            Err(e @ ScenarioError::CentredBarrierEmpty { .. }) => {
                let msg = e.to_string();
                let ScenarioError::CentredBarrierEmpty {
                    joint,
                    lower,
                    upper,
                    ka,
                    ..
                } = e
                else {
                    unreachable!()
                };
                assert_eq!(joint, "joint1");
                assert_eq!((lower, upper), (-PI, PI));
                assert!(ka <= 0.0);
                assert!(msg.contains("`joint1`"), "{msg}");
            }
            other => panic!("margin {margin}: expected CentredBarrierEmpty, got {other:?}"),
        }
    }
}

#[test]
fn barrier_centre_is_validated() {
    // With k_a_from_urdf_limits: use `centred = true` instead.
    let mut t = paper(1.0);
    let c = table(&mut t, "controller");
    c.remove("k_a");
    c.insert("k_a_from_urdf_limits".into(), toml::Table::new().into());
    c.insert("barrier_centre".into(), floats(&[0.0, 0.0]));
    assert!(matches!(
        load(t),
        Err(ScenarioError::Invalid { field, .. }) if field == "controller.barrier_centre"
    ));
    // One entry per joint, finite.
    let mut t = paper(1.0);
    table(&mut t, "controller").insert("barrier_centre".into(), floats(&[0.0]));
    assert!(matches!(
        load(t),
        Err(ScenarioError::Dimension { field, expected: 2, got: 1, .. })
            if field == "controller.barrier_centre"
    ));
    let mut t = paper(1.0);
    table(&mut t, "controller").insert("barrier_centre".into(), floats(&[0.0, f64::NAN]));
    assert!(matches!(
        load(t),
        Err(ScenarioError::Invalid { field, .. }) if field == "controller.barrier_centre[1]"
    ));
}

#[test]
fn outputs_carry_the_centre() {
    let s = shifted(0.7, true);
    let out = neurobarrier_sim::run(&s).unwrap();
    assert_eq!(out.outcome, Outcome::Completed);
    let dir = tempfile::Builder::new()
        .prefix("sim-centred-")
        .tempdir()
        .unwrap();
    let tmp = dir.path().join("out");
    neurobarrier_sim::write_outputs(&tmp, &s, &out).unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(json["barrier_centre"], serde_json::json!([0.7, 0.0]));
    let copy = std::fs::read_to_string(tmp.join("scenario.toml")).unwrap();
    assert!(copy.contains("# barrier centre c"), "{copy}");
    dir.close().unwrap();
}
