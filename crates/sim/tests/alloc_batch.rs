//! No allocation in the batched engine's step loop once built
//! (`BatchSimulation::run_to_end`): 6 runs of the paper's 2-link arm in two
//! groups (one padded), one of them stopped at its barrier in mid-batch, and
//! the Panda. Counted by the per-thread counting allocator of
//! `neurobarrier-alloc-count` (this thread's allocations only).

use std::path::Path;

use alloc_count::{CountingAllocator, count_allocations};
use neurobarrier_sim::batch::BatchSimulation;
use neurobarrier_sim::{Outcome, Scenario};

// Counts the allocations of the measuring thread only, not the harness's.
#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn scenario(model: &str, file: &str, i: usize, barrier: bool) -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../models")
        .join(model);
    let text = std::fs::read_to_string(dir.join(file)).unwrap();
    let mut t: toml::Table = text.parse().unwrap();
    t.insert("duration".into(), 0.5.into());
    t.insert("seed".into(), (3 + i as i64).into());
    let out = t.get_mut("output").unwrap().as_table_mut().unwrap();
    out.remove("fig6_samples");
    out.insert("approximation_samples".into(), false.into());
    if barrier {
        let c = t.get_mut("controller").unwrap().as_table_mut().unwrap();
        c.insert("k1".into(), toml::Value::try_from([35.0, 0.5]).unwrap());
        c.insert("k2".into(), toml::Value::try_from([65.0, 1.5]).unwrap());
        c.insert("k_a".into(), toml::Value::try_from([1.1, 2.05]).unwrap());
        let init = t.get_mut("initial").unwrap().as_table_mut().unwrap();
        init.insert("x2".into(), toml::Value::try_from([0.0, 40.0]).unwrap());
    }
    Scenario::from_toml_value(t.into(), &dir, file).unwrap()
}

#[test]
fn the_batched_step_loop_allocates_nothing() {
    let (probe, seen) = count_allocations(|| std::hint::black_box(vec![1u8; 16]));
    assert!(seen >= 1, "the counter counts");
    drop(probe);
    let two_link: Vec<Scenario> = (0..6)
        .map(|i| scenario("xia2019-2link", "paper-dcrbf.toml", i, i == 2))
        .collect();
    let panda: Vec<Scenario> = (0..2)
        .map(|i| scenario("panda", "panda-iblf-dcrbf.toml", i, false))
        .collect();
    for (name, batch) in [("2-link", two_link), ("panda", panda)] {
        let mut b = BatchSimulation::new(&batch).unwrap();
        let ((), n) = count_allocations(|| b.run_to_end());
        let out = b.finish();
        assert!(out.iter().any(|o| o.metrics.samples > 400), "{name}: ran");
        if name == "2-link" {
            assert!(matches!(out[2].outcome, Outcome::BarrierReached { .. }));
        }
        assert_eq!(n, 0, "{name}: {n} allocations in the batched step loop");
    }
}
