//! The batched engine against the single-run engine (issue 27): B runs of
//! one scenario structure through `BatchSimulation` give, run by run, the
//! `RunOutput` of `sim::run` — for 13 runs of the paper's 2-link arm (3 full
//! groups of 4 and one group with one active lane) with different seeds,
//! gains, payloads and initial states; for 6 runs whose lanes differ in
//! barrier centre, metrics window, trace decimation and reference; with one
//! run stopping at its barrier in mid-batch; for the Panda; with a run on
//! the single-run fallback; and the typed error for a batch whose runs do
//! not share a structure.
//!
//! The comparison is per field with a relative tolerance
//! `|a − b| ≤ tol·(1 + |b|)`: with `PerLane`/`PerLanePlant` (what the
//! factories give today) every lane is its single run bit for bit, so every
//! tolerance is 0; a lane-parallel implementation states its own here.

mod common;

use neurobarrier_sim::batch::{BatchError, BatchSimulation, Structure, fallback_reason, run_batch};
use neurobarrier_sim::{Outcome, RunOutput, Scenario, Signal, run};

/// Tolerance of the trace's signals (every column, every row), as
/// `|a − b| ≤ tol·(1 + |b|)`. The batch's controller (`IblfLanes`) and
/// measurement noise are bit for bit the single run's; its plant
/// (`LaneRigidBodyPlant`) is not: the lane ABA sums in another order than
/// nalgebra's (≤ 2e-13 relative per call in robot-model's tests/lanes.rs),
/// and over these runs (1.5 s on the 2-link arm, 0.5 s on the Panda) every
/// number agrees within 1e-12 (and not within 0).
const TOL_TRACE: f64 = 1e-12;
/// Tolerance of every number of the metrics (outcome included).
const TOL_METRICS: f64 = 1e-12;
/// Tolerance of the final weights `Ŵ(T)`.
const TOL_WEIGHTS: f64 = 1e-12;

/// The metrics that are wall-clock measurements, not results.
const TIMING: [&str; 4] = [
    "step_time_ns_median",
    "step_time_ns_p90",
    "wall_time_s",
    "real_time_factor",
];

use common::{scenario as load, table};

fn floats(v: &[f64]) -> toml::Value {
    toml::Value::try_from(v).unwrap()
}

/// Run `i` of the 2-link family: its own seed, gains, payload and start.
fn two_link(i: usize, duration: f64) -> Scenario {
    load("xia2019-2link", "paper-dcrbf.toml", duration, |t| {
        let f = i as f64;
        t.insert("name".into(), format!("2link-{i}").into());
        t.insert("seed".into(), (1000 + 7 * i as i64).into());
        let c = table(t, "controller");
        c.insert("k1".into(), floats(&[30.0 + f, 5.0 + 0.25 * f]));
        c.insert("k2".into(), floats(&[60.0 + 2.0 * f, 14.0 + 0.5 * f]));
        let init = table(t, "initial");
        init.insert("x1".into(), floats(&[0.02 * f, 2.0 - 0.01 * f]));
        if !i.is_multiple_of(3) {
            let mut p = toml::Table::new();
            p.insert("link".into(), "link2".into());
            p.insert("mass".into(), (0.2 * f).into());
            p.insert("com".into(), floats(&[0.1, 0.0, 0.0]));
            let robot = table(t, "robot");
            robot.insert("payloads".into(), toml::Value::Array(vec![p.into()]));
        }
    })
}

/// `|a − b| ≤ tol·(1 + |b|)`, NaN only against NaN.
fn close(what: &str, a: f64, b: f64, tol: f64) {
    let ok = a == b || (a.is_nan() && b.is_nan()) || (a - b).abs() <= tol * (1.0 + b.abs());
    assert!(ok, "{what}: batched {a:?}, single {b:?} (tol {tol})");
}

fn close_all(what: &str, a: &[f64], b: &[f64], tol: f64) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        close(&format!("{what}[{i}]"), *x, *y, tol);
    }
}

fn close_json(what: &str, a: &serde_json::Value, b: &serde_json::Value, tol: f64) {
    use serde_json::Value as V;
    match (a, b) {
        (V::Number(x), V::Number(y)) => close(what, x.as_f64().unwrap(), y.as_f64().unwrap(), tol),
        (V::Array(x), V::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{what}: lengths");
            for (i, (x, y)) in x.iter().zip(y).enumerate() {
                close_json(&format!("{what}[{i}]"), x, y, tol);
            }
        }
        (V::Object(x), V::Object(y)) => {
            let keys = |m: &serde_json::Map<String, V>| m.keys().cloned().collect::<Vec<_>>();
            assert_eq!(keys(x), keys(y), "{what}: keys");
            for (k, v) in x {
                if what == "metrics" && TIMING.contains(&k.as_str()) {
                    continue;
                }
                close_json(&format!("{what}.{k}"), v, &y[k], tol);
            }
        }
        _ => assert_eq!(a, b, "{what}"),
    }
}

/// Every result of `a` (batched) against `b` (single run), per field.
fn same_run(a: &RunOutput, b: &RunOutput) {
    let name = &b.metrics.scenario;
    assert_eq!(a.metrics.scenario, *name);
    let (ma, mb) = (
        serde_json::to_value(&a.metrics).unwrap(),
        serde_json::to_value(&b.metrics).unwrap(),
    );
    close_json("metrics", &ma, &mb, TOL_METRICS);
    assert_eq!(
        std::mem::discriminant(&a.outcome),
        std::mem::discriminant(&b.outcome),
        "{name}: outcome {:?} vs {:?}",
        a.outcome,
        b.outcome
    );
    assert_eq!(a.trace.len(), b.trace.len(), "{name}: trace rows");
    close_all(
        &format!("{name}: trace t"),
        &a.trace.t,
        &b.trace.t,
        TOL_TRACE,
    );
    for sig in Signal::ALL {
        let what = format!("{name}: trace {}", sig.stem());
        close_all(&what, a.trace.raw(sig), b.trace.raw(sig), TOL_TRACE);
    }
    let stems = |o: &RunOutput| o.trace.extra_stems().collect::<Vec<_>>();
    assert_eq!(stems(a), stems(b), "{name}: trace extras");
    for s in stems(b) {
        let (x, y) = (a.trace.extra(s).unwrap(), b.trace.extra(s).unwrap());
        close_all(&format!("{name}: trace {s}"), x, y, TOL_TRACE);
    }
    close_all(
        &format!("{name}: final weights"),
        &a.final_weights,
        &b.final_weights,
        TOL_WEIGHTS,
    );
    assert_eq!(a.network, b.network, "{name}: network size");
    match (&a.approximation, &b.approximation) {
        (None, None) => {}
        (Some(x), Some(y)) => {
            close_all(&format!("{name}: approximation z"), &x.z, &y.z, TOL_TRACE);
            close_all(&format!("{name}: approximation f"), &x.f, &y.f, TOL_TRACE);
        }
        _ => panic!("{name}: approximation samples present in one engine only"),
    }
}

fn against_single(scenarios: &[Scenario]) -> Vec<RunOutput> {
    let batched = run_batch(scenarios).unwrap();
    assert_eq!(batched.len(), scenarios.len());
    for (s, a) in scenarios.iter().zip(&batched) {
        same_run(a, &run(s).unwrap());
    }
    batched
}

#[test]
fn thirteen_two_link_runs_equal_their_single_runs() {
    let scenarios: Vec<Scenario> = (0..13).map(|i| two_link(i, 1.5)).collect();
    let b = BatchSimulation::new(&scenarios).unwrap();
    assert_eq!((b.len(), b.groups(), b.singles()), (13, 4, 0));
    let out = against_single(&scenarios);
    // the runs do differ (seeds, gains, payloads): no lane copies another
    let rms: Vec<f64> = out.iter().map(|o| o.metrics.rms_e[0]).collect();
    for i in 1..rms.len() {
        assert_ne!(rms[i], rms[i - 1], "runs {i} and {} coincide", i - 1);
    }
    assert!(out.iter().all(|o| o.outcome == Outcome::Completed));
}

/// Run `i` of a family whose lanes differ in what the batch keeps per lane:
/// barrier centres, metrics windows (inside the run, so the window sums
/// count), trace decimations, and references (runs 1, 3 and 4 follow
/// another amplitude than run 0: in the first group lane 1 evaluates its
/// reference and lane 3 copies it, in the second lane 0 evaluates its own
/// and lane 1 reads the batch's shared samples of run 0's).
fn per_lane(i: usize) -> Scenario {
    load("xia2019-2link", "paper-dcrbf.toml", 1.5, |t| {
        let f = i as f64;
        t.insert("name".into(), format!("2link-lane-{i}").into());
        t.insert("seed".into(), (500 + i as i64).into());
        let c = table(t, "controller");
        c.insert("barrier_centre".into(), floats(&[0.015 * f, -0.01 * f]));
        let out = table(t, "output");
        out.insert("metrics_window".into(), floats(&[0.4 + 0.1 * f, 1.2]));
        out.insert("trace_decimation".into(), (7 + 3 * (i % 3) as i64).into());
        if matches!(i, 1 | 3 | 4) {
            let r = table(t, "reference");
            let joints = r.get_mut("joints").unwrap().as_array_mut().unwrap();
            let terms = joints[0].as_table_mut().unwrap().get_mut("terms").unwrap();
            let t0 = terms.as_array_mut().unwrap()[0].as_table_mut().unwrap();
            t0.insert("amplitude".into(), 0.9.into());
        }
    })
}

#[test]
fn runs_with_their_own_centres_windows_decimations_and_references_equal_their_single_runs() {
    let scenarios: Vec<Scenario> = (0..6).map(per_lane).collect();
    let b = BatchSimulation::new(&scenarios).unwrap();
    assert_eq!((b.groups(), b.singles()), (2, 0));
    let out = against_single(&scenarios);
    for (i, o) in out.iter().enumerate() {
        assert_eq!(o.outcome, Outcome::Completed, "run {i}");
        assert!(
            o.metrics.samples_window > 0 && o.metrics.samples_window < o.metrics.samples,
            "run {i}: the window covers part of the run"
        );
        assert_eq!(o.metrics.barrier_centre[1], -0.01 * i as f64, "run {i}");
    }
}

/// A run whose joint 2 starts fast towards a barrier pulled in next to
/// its start: the iBLF refuses a sample with `x1` at `k_a` a few periods in.
fn hits_barrier() -> Scenario {
    load("xia2019-2link", "paper-dcrbf.toml", 1.5, |t| {
        t.insert("name".into(), "2link-barrier".into());
        let c = table(t, "controller");
        c.insert("k1".into(), floats(&[35.0, 0.5]));
        c.insert("k2".into(), floats(&[65.0, 1.5]));
        c.insert("k_a".into(), floats(&[1.1, 2.05]));
        let init = table(t, "initial");
        init.insert("x2".into(), floats(&[0.0, 40.0]));
    })
}

#[test]
fn a_run_that_reaches_its_barrier_stops_alone() {
    let alone = run(&hits_barrier()).unwrap();
    let Outcome::BarrierReached { t: t_stop, .. } = alone.outcome else {
        panic!(
            "the barrier run must reach its barrier: {:?}",
            alone.outcome
        );
    };
    assert!(t_stop > 0.0 && t_stop < 1.0, "stops at {t_stop} s");
    // lane 1 of group 0, the others around it in the same and later groups
    let mut scenarios: Vec<Scenario> = (0..6).map(|i| two_link(i, 1.5)).collect();
    scenarios.insert(1, hits_barrier());
    let out = against_single(&scenarios);
    assert_eq!(out[1].outcome, alone.outcome);
    assert!(out[1].metrics.t_end < 1.0);
    for (i, o) in out.iter().enumerate().filter(|(i, _)| *i != 1) {
        assert_eq!(o.outcome, Outcome::Completed, "run {i}");
        assert!(o.metrics.t_end > 1.49, "run {i} ran to the end");
    }
}

#[test]
fn panda_runs_equal_their_single_runs() {
    let scenarios: Vec<Scenario> = (0..5)
        .map(|i| {
            load("panda", "panda-iblf-dcrbf.toml", 0.3, |t| {
                t.insert("name".into(), format!("panda-{i}").into());
                t.insert("seed".into(), (11 + i as i64).into());
                let robot = table(t, "robot");
                let p = robot.get_mut("payloads").unwrap().as_array_mut().unwrap();
                let p0 = p[0].as_table_mut().unwrap();
                p0.insert("mass".into(), (0.5 + 0.3 * i as f64).into());
            })
        })
        .collect();
    let b = BatchSimulation::new(&scenarios).unwrap();
    assert_eq!((b.groups(), b.singles()), (2, 0));
    against_single(&scenarios);
}

#[test]
fn a_feature_the_batch_does_not_cover_runs_on_the_single_engine() {
    // the paper scenario as committed: it collects the Fig. 6 samples
    let dir = common::model_dir("xia2019-2link");
    let text = std::fs::read_to_string(dir.join("paper-dcrbf.toml")).unwrap();
    let mut t: toml::Table = text.parse().unwrap();
    t.insert("duration".into(), 0.5.into());
    t.insert("name".into(), "2link-fig6".into());
    let fig6 = Scenario::from_toml_value(t.into(), &dir, "fig6").unwrap();
    assert!(fig6.config().output.approximation_samples);
    assert!(fallback_reason(&fig6).is_some());
    assert_eq!(Structure::of(&fig6).unwrap(), None);
    let scenarios = vec![two_link(0, 0.5), fig6, two_link(1, 0.5)];
    let b = BatchSimulation::new(&scenarios).unwrap();
    assert_eq!((b.groups(), b.singles()), (1, 1));
    let out = against_single(&scenarios);
    assert!(out[1].approximation.as_ref().is_some_and(|a| !a.is_empty()));
}

#[test]
fn runs_of_another_structure_are_refused_by_index_and_field() {
    let other = load("xia2019-2link", "paper-dcrbf.toml", 0.5, |t| {
        table(t, "integrator").insert("dt".into(), 0.0005.into());
    });
    let scenarios = vec![two_link(0, 0.5), two_link(1, 0.5), other];
    match BatchSimulation::new(&scenarios) {
        Err(BatchError::Structure {
            index, what, first, ..
        }) => assert_eq!((index, what, first), (2, "dt", 0)),
        other => panic!("expected a structure error, got {other:?}"),
    }
    let panda = load("panda", "panda-iblf-dcrbf.toml", 0.1, |_| {});
    let err = BatchSimulation::new(&[two_link(0, 0.5), panda]).unwrap_err();
    assert!(
        matches!(
            err,
            BatchError::Structure {
                index: 1,
                what: "joints",
                ..
            }
        ),
        "{err}"
    );
    assert!(matches!(BatchSimulation::new(&[]), Err(BatchError::Empty)));
}
