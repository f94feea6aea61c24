//! A short rehearsal of the paper's 2-link scenario, without and with one
//! load thread: it completes, allocates nothing in either timed loop, and
//! writes a report whose structure and invariants hold. No wall-clock
//! limit is asserted (the machine is shared): only counts and orderings.

use std::path::PathBuf;

use alloc_count::CountingAllocator;
use neurobarrier_rt::{Rehearsal, RtError, RtOptions, rehearse, run_once};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn two_link() -> PathBuf {
    root().join("models/xia2019-2link/paper-dcrbf.toml")
}

fn quick() -> RtOptions {
    RtOptions {
        duration_s: 1.0,
        ..RtOptions::default()
    }
}

#[test]
fn a_short_two_link_run_without_and_with_load_writes_a_valid_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rt");
    let r = Rehearsal {
        scenario: two_link(),
        options: quick(),
        loads: vec![0, 1],
        out: out.clone(),
    };
    let report = rehearse(&r, &|_| {}).expect("a clean rehearsal");
    for f in ["report.json", "report.md", "histogram.png", "histogram.svg"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    assert_eq!(json["provenance"]["scenario"], "paper-dcrbf");
    assert_eq!(json["provenance"]["dof"], 2);
    assert_eq!(json["runs"].as_array().unwrap().len(), 2);
    assert_eq!(json["runs"][0]["label"], "no load");
    assert_eq!(json["runs"][1]["label"], "load 1");
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("| no load | step latency |") && md.contains("| load 1 | wake jitter |"));

    let ka_min = 1.1; // the scenario's k_a = [1.1, 2.1] rad
    for (run, load) in report.runs.iter().zip([0, 1]) {
        let x = &run.result;
        assert_eq!(x.load_threads, load);
        if load > 0 {
            assert!(x.load_sweeps > 0, "the load ran");
        }
        assert_eq!(x.outcome, "completed");
        assert_eq!(x.allocations, 0, "control loop allocated");
        assert_eq!(x.plant.allocations, 0, "plant loop allocated");
        assert!(x.plant.diverged.is_none());
        // 1 s at 1 kHz
        assert_eq!(x.cycles_scheduled, 1000);
        assert_eq!(x.cycles_run + x.cycles_skipped, x.cycles_scheduled);
        assert!(x.deadline_misses >= x.cycles_skipped);
        assert!(x.deadline_misses <= x.cycles_scheduled && x.budget_misses <= x.cycles_run);
        assert!(x.stale_states <= x.cycles_run);
        // the plant integrated every period of the schedule
        assert_eq!(x.plant.periods, 1000);
        assert!(x.stale_taus <= x.plant.periods);
        assert!(x.plant.real_time_factor > 0.0 && x.plant.real_time_factor <= 1.0 + 1e-9);
        for (s, count) in [
            (x.latency.unwrap(), x.cycles_run),
            (x.jitter.unwrap(), x.cycles_run),
        ] {
            assert_eq!(s.count, count);
            assert!(s.min_us >= 0.0);
            assert!(s.min_us <= s.p50_us && s.p50_us <= s.p99_us);
            assert!(s.p99_us <= s.p999_us && s.p999_us <= s.max_us);
            assert!(s.min_us <= s.mean_us && s.mean_us <= s.max_us);
        }
        assert_eq!(x.latency_histogram.total(), x.cycles_run as u64);
        assert_eq!(x.jitter_histogram.total(), x.cycles_run as u64);
        // a step takes time
        assert!(x.latency.unwrap().min_us > 0.0);
        // budget misses are exactly the steps over the budget: none when the max is under it
        if x.latency.unwrap().max_us <= x.budget_us {
            assert_eq!(x.budget_misses, 0);
        }
        // the loop is closed: the tracking error stays inside the barrier
        assert!(x.max_abs_error_rad.is_finite() && x.max_abs_error_rad < ka_min);
        if let Some(steal) = x.host_steal_s {
            assert!(steal >= 0.0 && steal.is_finite());
        }
        // FIFO obtained, or the refusal is stated
        for p in [&x.priority, &x.plant.priority] {
            assert_eq!(p.is_fifo(), p.refused.is_none(), "{p:?}");
            if p.is_fifo() {
                assert!((1..=99).contains(&p.priority));
            }
        }
    }
    assert!(report.failures().is_empty());
}

#[test]
fn settings_and_a_period_off_the_plant_grid_are_refused_with_typed_errors() {
    let s = sim::Scenario::from_file(&two_link()).unwrap();
    // the 2-link plant steps at dt = 1 ms: 1.5 ms is not a multiple
    let o = RtOptions {
        period_s: 1.5e-3,
        phase_s: 0.0,
        ..quick()
    };
    let e = run_once(&s, &o, 0).unwrap_err();
    assert!(
        matches!(e, RtError::Sim(_)) && e.to_string().contains("controller_period"),
        "{e}"
    );
    for (o, what) in [
        (
            RtOptions {
                duration_s: -1.0,
                ..quick()
            },
            "duration",
        ),
        (
            RtOptions {
                period_s: f64::NAN,
                ..quick()
            },
            "period",
        ),
        (
            RtOptions {
                phase_s: 2e-3,
                ..quick()
            },
            "phase",
        ),
        (
            RtOptions {
                priority: 100,
                ..quick()
            },
            "priority",
        ),
        (
            RtOptions {
                spin_s: -1.0,
                ..quick()
            },
            "spin",
        ),
        (
            RtOptions {
                budget_s: 0.0,
                ..quick()
            },
            "budget",
        ),
    ] {
        match o.cycles() {
            Err(RtError::Option { what: w, .. }) => assert_eq!(w, what),
            other => panic!("{what}: {other:?}"),
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let r = Rehearsal {
        scenario: two_link(),
        options: quick(),
        loads: vec![],
        out: dir.path().join("x"),
    };
    assert!(matches!(
        rehearse(&r, &|_| {}),
        Err(RtError::Option { what: "load", .. })
    ));
    let r = Rehearsal {
        scenario: dir.path().join("missing.toml"),
        ..r
    };
    let r = Rehearsal {
        loads: vec![0],
        ..r
    };
    let e = rehearse(&r, &|_| {}).unwrap_err();
    assert!(
        matches!(e, RtError::Scenario(_)) && e.to_string().contains("missing.toml"),
        "{e}"
    );
}
