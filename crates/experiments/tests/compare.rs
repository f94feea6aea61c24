//! The comparison study on reduced configurations (short runs, one or two
//! seeds): determinism, the barrier stress, low gains, computed torque as
//! the harness check, and the separation of training and held-out seeds.
//! The assertions state what the reduced runs measure; the full study's
//! numbers are in `out/compare/report.md` (docs/compare.md).

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use neurobarrier_experiments::compare::{
    CompareOptions, Comparison, Condition, ControllerId, Robot, SeedSets, run_study, tune,
};

fn models() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models")
}

fn opts(conditions: &[Condition], controllers: &[ControllerId], duration: f64) -> CompareOptions {
    let mut o = CompareOptions::new(PathBuf::from("unused"), models());
    o.robots = vec![Robot::TwoLink];
    o.conditions = conditions.to_vec();
    o.controllers = controllers.to_vec();
    o.seeds = SeedSets::new(vec![1], vec![11]).unwrap();
    o.duration_two_link = duration;
    o.window_start = (duration / 3.0).min(5.0);
    o
}

fn rms(c: &Comparison, k: Condition, id: ControllerId) -> Vec<f64> {
    c.entry(Robot::TwoLink, k, id)
        .unwrap()
        .aggregate
        .rms_e
        .clone()
}

#[test]
fn the_metrics_are_deterministic_for_a_fixed_seed_set() {
    let o = opts(
        &[Condition::MeasurementNoise],
        &[ControllerId::IblfDcrbf, ControllerId::PdGravity],
        1.0,
    );
    let (a, b) = (run_study(&o, None).unwrap(), run_study(&o, None).unwrap());
    assert_eq!(a.entries.len(), 2);
    for (x, y) in a.entries.iter().zip(&b.entries) {
        assert_eq!(x.tuning, y.tuning);
        assert_eq!(x.training_objective, y.training_objective);
        for (r, s) in x.runs.iter().zip(&y.runs) {
            assert_eq!(
                (&r.rms_e, &r.max_abs_e, &r.max_abs_tau, r.int_tau2),
                (&s.rms_e, &s.max_abs_e, &s.max_abs_tau, s.int_tau2)
            );
        }
    }
}

#[test]
fn under_barrier_stress_backstepping_crosses_and_the_barrier_laws_do_not() {
    let ids = [
        ControllerId::BacksteppingDcrbf,
        ControllerId::IblfDcrbf,
        ControllerId::IblfNone,
        ControllerId::LogBlfDcrbf,
    ];
    let c = run_study(&opts(&[Condition::BarrierStress], &ids, 6.0), None).unwrap();
    let v = |id| {
        c.entry(Robot::TwoLink, Condition::BarrierStress, id)
            .unwrap()
            .aggregate
            .violations
    };
    let entry = |id| {
        c.entry(Robot::TwoLink, Condition::BarrierStress, id)
            .unwrap()
    };
    // Plain backstepping + DCRBF crosses k_a and keeps running past it.
    assert!(v(ControllerId::BacksteppingDcrbf) > 0);
    let margin = |id| {
        entry(id)
            .aggregate
            .min_margin
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
    };
    assert!(margin(ControllerId::BacksteppingDcrbf) < 0.0);
    // Both iBLF variants complete with 0 violations.
    for id in [ControllerId::IblfDcrbf, ControllerId::IblfNone] {
        assert_eq!(v(id), 0, "{}", id.name());
        assert_eq!(entry(id).aggregate.stopped, 0, "{}", id.name());
        assert!(margin(id) > 0.0, "{}", id.name());
    }
    // Measured: the sampled log-BLF reaches its *error* barrier k_b = k_a − k_c1
    // early in the transient and the run is refused there (one refused sample,
    // counted as a violation), while |x1| stays well inside k_a.
    let log = entry(ControllerId::LogBlfDcrbf);
    assert!(log.aggregate.violations <= 1);
    assert!(margin(ControllerId::LogBlfDcrbf) > 0.1);
    assert!(
        log.aggregate.stopped == 0
            || log
                .runs
                .iter()
                .all(|r| r.outcome.starts_with("BarrierReached")),
        "{:?}",
        log.runs
    );
}

#[test]
fn at_low_gains_the_tuned_dcrbf_tracks_better_than_no_network() {
    let c = run_study(
        &opts(
            &[Condition::LowGains],
            &[ControllerId::IblfDcrbf, ControllerId::IblfNone],
            15.0,
        ),
        None,
    )
    .unwrap();
    let d = rms(&c, Condition::LowGains, ControllerId::IblfDcrbf);
    let n = rms(&c, Condition::LowGains, ControllerId::IblfNone);
    for j in 0..2 {
        assert!(
            d[j] < n[j],
            "joint {j}: DCRBF {} vs no network {}",
            d[j],
            n[j]
        );
    }
}

#[test]
fn computed_torque_with_the_exact_model_tracks_best_without_mismatch() {
    let ids = [
        ControllerId::IblfDcrbf,
        ControllerId::IblfNone,
        ControllerId::BacksteppingDcrbf,
        ControllerId::PdGravity,
        ControllerId::ComputedTorque,
    ];
    let k = Condition::PaperGains;
    let c = run_study(&opts(&[k], &ids, 6.0), None).unwrap();
    let ct = rms(&c, k, ControllerId::ComputedTorque);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    for id in &ids[..4] {
        let other = rms(&c, k, *id);
        assert!(
            mean(&ct) < mean(&other),
            "{}: {other:?} vs computed torque {ct:?}",
            id.name()
        );
    }
}

#[test]
fn tuning_never_reads_the_held_out_seeds() {
    // Disjoint by construction: an overlap is refused.
    assert!(SeedSets::new(vec![1, 2], vec![2, 3]).is_err());
    let sets = SeedSets::new(vec![1, 2], vec![101, 102]).unwrap();
    // The tuner only receives the training set; record what it evaluates.
    let seen = Mutex::new(Vec::new());
    let (best, means) = tune(3, &sets.training(), |p, seed| {
        seen.lock().unwrap().push(seed);
        (p as f64 - 1.0).abs() + seed as f64 * 1e-3
    });
    assert_eq!(best, 1);
    assert_eq!(means.len(), 3);
    let seen = seen.into_inner().unwrap();
    assert_eq!(seen.len(), 6);
    assert!(seen.iter().all(|s| [1, 2].contains(s)));
    assert!(seen.iter().all(|s| !sets.held_out().contains(s)));
}

/// The edge test the report's "did not bracket the optimum" sentence uses:
/// each grid's first point (the paper's values, or the mildest gain) is not
/// on the aggressive edge, its last (most aggressive) point is, and an
/// untuned controller never is.
#[test]
fn the_aggressive_edge_of_each_grid_is_recognised() {
    use neurobarrier_experiments::compare::{grid, on_aggressive_edge};
    for id in ControllerId::ALL {
        let g = grid(id);
        if g.len() == 1 {
            assert!(!on_aggressive_edge(id, &g[0]), "{}", id.name());
            continue;
        }
        // Exactly the points with an extreme factor are on the edge, and
        // some point is and some is not.
        let on: Vec<bool> = g.iter().map(|t| on_aggressive_edge(id, t)).collect();
        assert!(
            on.iter().any(|&x| x) && on.iter().any(|&x| !x),
            "{}: {on:?}",
            id.name()
        );
        assert!(on_aggressive_edge(id, g.last().unwrap()), "{}", id.name());
        assert!(!on_aggressive_edge(id, &g[0]), "{}", id.name());
    }
}
