//! No allocation per step through the plant interface: `Integrated` of a
//! `Dynamics` (sim's RK4), a `Plant` implemented directly (a held-state
//! plant advanced by closed form), the analysis observer on and off, and the
//! model-free `ExternalLoop`. Counted by the workspace's per-thread counting
//! allocator (`neurobarrier-alloc-count`), so the harness's own threads and
//! any other test are not counted.

use std::path::Path;

use alloc_count::{CountingAllocator, count_allocations as counted};
use neurobarrier_sim::{Integrated, Plant, Simulation};

// Counts the allocations of the measuring thread only, not the harness's.
#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn scenario() -> neurobarrier_sim::Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link");
    let text = std::fs::read_to_string(dir.join("paper-dcrbf.toml")).unwrap();
    let mut t: toml::Table = text.parse().unwrap();
    t.insert("duration".into(), 0.3.into());
    neurobarrier_sim::Scenario::from_toml_value(t.into(), &dir, "alloc-plant").unwrap()
}

/// Decoupled unit masses under gravity-free held torque, advanced in closed
/// form: `q += q̇ T + ½ τ T²`, `q̇ += τ T` (no model, no ODE).
struct PointMasses {
    y: Vec<f64>,
    n: usize,
}

impl Plant for PointMasses {
    fn dof(&self) -> usize {
        self.n
    }
    fn x1(&self) -> &[f64] {
        &self.y[..self.n]
    }
    fn x2(&self) -> &[f64] {
        &self.y[self.n..]
    }
    fn set_state(&mut self, x1: &[f64], x2: &[f64]) {
        self.y[..self.n].copy_from_slice(x1);
        self.y[self.n..].copy_from_slice(x2);
    }
    fn advance(&mut self, _t: f64, period: f64, tau: &[f64]) {
        let (q, v) = self.y.split_at_mut(self.n);
        for ((q, v), t) in q.iter_mut().zip(v.iter_mut()).zip(tau) {
            *q += *v * period + 0.5 * t * period * period;
            *v += t * period;
        }
    }
}

/// Steps `sim` to its end with the counter on; returns the allocations.
fn count<P: Plant>(sim: &mut Simulation<dyn control::Controller + Send, P>) -> usize {
    let (steps, allocs) = counted(|| {
        let mut steps = 0usize;
        while sim.step() {
            steps += 1;
        }
        steps
    });
    assert!(steps > 100, "{steps} steps");
    allocs
}

#[test]
fn stepping_through_the_plant_interface_allocates_nothing() {
    // The counter counts.
    let (probe, n) = counted(|| std::hint::black_box(vec![1u8; 16]));
    assert!(n >= 1);
    drop(probe);

    let s = scenario();
    // Integrated<RigidBodyPlant> through with_plant, the observer on
    // (approximation samples every 10th sample) and off.
    for on in [true, false] {
        let plant = Integrated::new(s.plant(), s.dt()).unwrap();
        let mut sim = Simulation::new(&s)
            .unwrap()
            .with_options(|o| o.model_analysis = on)
            .unwrap()
            .with_plant(plant)
            .unwrap();
        assert_eq!(count(&mut sim), 0, "Integrated, analysis {on}");
        let out = sim.finish();
        assert_eq!(out.approximation.is_some(), on);
    }
    // A Plant advanced in closed form, without a model.
    let n = s.dof();
    let plant = PointMasses {
        y: vec![0.0; 2 * n],
        n,
    };
    let mut sim = Simulation::new(&s).unwrap().with_plant(plant).unwrap();
    assert_eq!(count(&mut sim), 0, "PointMasses");
    // ExternalLoop without a model, fed a constant state.
    let mut lp = neurobarrier_sim::ExternalLoop::with_analysis(&s, false).unwrap();
    let (x1, x2) = (s.x1_0().to_vec(), s.x2_0().to_vec());
    let (k, allocs) = counted(|| {
        let mut k = 0usize;
        while lp.control(&x1, &x2).unwrap().is_some() {
            k += 1;
        }
        k
    });
    assert!(k > 100);
    assert_eq!(allocs, 0, "ExternalLoop without model");
}
