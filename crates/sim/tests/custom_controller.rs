//! sim runs any `control::Controller`: a computed-torque controller defined
//! here (not one of the workspace's laws) closes the loop on the paper's
//! 2-link arm through `Simulation::from_parts`. With the exact model and no
//! disturbance, the tracking error obeys `ë + 2ω ė + ω² e = 0`, whose closed
//! form `e(t) = (e0 + (ė0 + ω e0) t) e^{−ωt}` the run must follow up to the
//! zero-order hold's O(ω·T_c) error.

use std::path::Path;
use std::sync::Arc;

use control::{Controller, Diagnostics, Reference, StepError};
use neurobarrier_sim::config::WeightScheme;
use neurobarrier_sim::disturbance::Force;
use neurobarrier_sim::run::LoopOptions;
use neurobarrier_sim::{Integrated, RigidBodyPlant};
use neurobarrier_sim::{Signal, SimError, Simulation, SinusoidReference};
use robot_model::{Data, LoadOptions, Model};

/// `τ = M(q)(ẍ_d − 2ω ė − ω² e) + h(q, q̇)`, no adaptive state.
struct ComputedTorque {
    model: Arc<Model>,
    data: Data,
    omega: f64,
    acc: Vec<f64>,
    diag: Diagnostics,
}

impl Controller for ComputedTorque {
    fn dof(&self) -> usize {
        self.model.nv()
    }
    fn name(&self) -> &'static str {
        "computed-torque"
    }
    fn compute(
        &mut self,
        x1: &[f64],
        x2: &[f64],
        r: &Reference<'_>,
        tau: &mut [f64],
    ) -> Result<(), StepError> {
        let w = self.omega;
        for i in 0..x1.len() {
            let (e, de) = (x1[i] - r.xd[i], x2[i] - r.xd_dot[i]);
            self.acc[i] = r.xd_ddot[i] - 2.0 * w * de - w * w * e;
            self.diag.e[i] = e;
            self.diag.z[i] = de;
            self.diag.alpha[i] = r.xd_dot[i];
            self.diag.alpha_dot[i] = r.xd_ddot[i];
        }
        let m = robot_model::crba(&self.model, &mut self.data, x1);
        for i in 0..x1.len() {
            tau[i] = (0..x1.len()).map(|j| m[(i, j)] * self.acc[j]).sum();
        }
        let h = robot_model::nonlinear_effects(&self.model, &mut self.data, x1, x2);
        for (t, h) in tau.iter_mut().zip(h.iter()) {
            *t += h;
        }
        Ok(())
    }
    fn adapt(&mut self, _dt: f64) {}
    fn adaptive_len(&self) -> usize {
        0
    }
    fn adaptive_state(&self) -> &[f64] {
        &[]
    }
    fn adaptive_state_mut(&mut self) -> &mut [f64] {
        &mut []
    }
    fn adaptive_derivative(&self, _w: &[f64], _out: &mut [f64]) {}
    fn diagnostics(&self) -> &Diagnostics {
        &self.diag
    }
}

const OMEGA: f64 = 10.0;
const PERIOD: f64 = 1e-3;

fn model() -> Arc<Model> {
    let urdf =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link/xia2019-2link.urdf");
    Arc::new(Model::from_urdf_file(&urdf, &LoadOptions::default()).unwrap())
}

fn options(n: usize) -> LoopOptions {
    let reference = SinusoidReference::paper();
    LoopOptions {
        name: "computed-torque".into(),
        joint_names: (1..=n).map(|i| format!("j{i}")).collect(),
        network: "none".into(),
        dt: PERIOD,
        controller_period: PERIOD,
        periods: 2000,
        duration: 2.0,
        weights: WeightScheme::ZohExact,
        ka: vec![1.1, 2.1],
        centre: vec![0.0; n],
        kc1: reference.bound(),
        trace_decimation: 1,
        metrics_window: [0.5, 2.0],
        approximation_stride: None,
        model_analysis: true,
        layout: control::InputLayout::State,
        bound_gains: None,
    }
}

fn controller(model: &Arc<Model>) -> Box<ComputedTorque> {
    let n = model.nv();
    Box::new(ComputedTorque {
        data: Data::new(model),
        model: Arc::clone(model),
        omega: OMEGA,
        acc: vec![0.0; n],
        diag: Diagnostics::zeros(n, 0),
    })
}

#[test]
fn computed_torque_follows_the_closed_form_error_dynamics() {
    let model = model();
    let n = model.nv();
    let plant = Integrated::new(
        RigidBodyPlant::new(Arc::clone(&model), None, Force::zero(), None),
        PERIOD,
    )
    .unwrap();
    // x_d(0) = [0, 2], ẋ_d(0) = [0.5, 0]: start off the reference.
    let e0 = [0.1, -0.2];
    let de0 = [-0.5, 0.0];
    let x1_0 = [e0[0], 2.0 + e0[1]];
    let x2_0 = [0.5 + de0[0], de0[1]];
    let mut sim = Simulation::from_parts(
        plant,
        controller(&model),
        SinusoidReference::paper(),
        &x1_0,
        &x2_0,
        options(n),
    )
    .unwrap();
    sim.run_to_end();
    assert_eq!(sim.controller().name(), "computed-torque");
    let out = sim.finish();
    assert!(out.outcome.is_completed(), "{:?}", out.outcome);
    assert_eq!(out.metrics.controller, "computed-torque");
    assert_eq!(out.network.weights, 0);
    assert!(out.metrics.bounds.p.is_none(), "no gains given, no p");
    let tr = &out.trace;
    assert_eq!(tr.len(), 2001);
    let mut worst = 0.0f64;
    for j in 0..n {
        let e = tr.series(Signal::E, j);
        for (k, &t) in tr.t.iter().enumerate() {
            let cf = (e0[j] + (de0[j] + OMEGA * e0[j]) * t) * (-OMEGA * t).exp();
            worst = worst.max((e[k] - cf).abs() / e0[j].abs());
        }
    }
    // τ is held over T_c, so the loop lags by about T_c/2: a relative error
    // of order ω·T_c = 1e-2 at the peak of ė, far below the signal itself.
    assert!(worst < OMEGA * PERIOD, "max |e − e_cf|/|e0| = {worst}");
    // Over the metrics window [0.5, 2] s, |e_cf| decays monotonically (its
    // extremum lies at t ≤ 0 for these e0, ė0), so the window's max |e| is
    // |e_cf(0.5)| within the same hold error.
    for j in 0..n {
        let cf = ((e0[j] + (de0[j] + OMEGA * e0[j]) * 0.5) * (-OMEGA * 0.5).exp()).abs();
        let m = out.metrics.max_abs_e_window[j];
        assert!(
            (m - cf).abs() <= OMEGA * PERIOD * e0[j].abs(),
            "joint {j}: {m} vs {cf}"
        );
    }
}

#[test]
fn parts_of_another_size_are_a_typed_error() {
    let model = model();
    let plant = Integrated::new(
        RigidBodyPlant::new(Arc::clone(&model), None, Force::zero(), None),
        PERIOD,
    )
    .unwrap();
    let mut opts = options(2);
    opts.ka = vec![1.1];
    let err = Simulation::from_parts(
        plant,
        controller(&model),
        SinusoidReference::paper(),
        &[0.0, 2.0],
        &[0.0, 0.0],
        opts,
    )
    .unwrap_err();
    assert!(
        matches!(
            err,
            SimError::Dimension {
                what: "ka",
                expected: 2,
                got: 1,
                n: 2
            }
        ),
        "{err}"
    );
}
