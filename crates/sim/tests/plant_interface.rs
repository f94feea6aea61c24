//! The plant interface from outside sim: a user type that wraps robot-model's
//! model (its own ABA calls, its own buffers) implements `Dynamics` and
//! `PlantModel`, runs the paper's scenario through `Simulation::with_plant`,
//! and gives the built-in `RigidBodyPlant`'s metrics, trace, approximation
//! samples and weights bit for bit. The analysis observer switched off, or a
//! plant without a model, changes the trace by nothing and reports what it
//! could not compute.
//!
//! What the bit-for-bit comparison checks is the generic path — `Integrated`
//! of a foreign `Dynamics`, `with_plant`, the `sample` and `model` hooks, the
//! observer's calls — against the built-in one. `UserArm` writes eqs (1)–(2)
//! and eq. (47) with the same floating-point operations, in the same order,
//! as `RigidBodyPlant` (another order, e.g. RNEA for `h + M α̇`, would differ
//! by rounding and the comparison could not be exact); the equations
//! themselves are checked against independent sources in `tests/plant.rs`.

use std::path::Path;
use std::sync::Arc;

use nalgebra::{DMatrix, Vector6};
use neurobarrier_sim::disturbance::{Force, Friction};
use neurobarrier_sim::{
    Dynamics, Integrated, Metrics, Plant, PlantModel, RunOutput, Scenario, Simulation,
};
use robot_model::{Data, LinkId, Model};

/// A user's arm: the URDF model, a world-frame force `f(t)` at one link
/// (`−Jᵀ f` on the joints), optional friction — eqs (1)–(2), written here.
struct UserArm {
    model: Arc<Model>,
    data: Data,
    link: Option<LinkId>,
    force: Force,
    friction: Option<Friction>,
    tau_eff: Vec<f64>,
    tau_f: Vec<f64>,
}

impl UserArm {
    fn of(s: &Scenario) -> Self {
        let model = s.model_arc();
        let n = model.nv();
        Self {
            data: Data::new(&model),
            link: s.disturbance_link().and_then(|l| model.link_id(l)),
            force: s.force(s.seed),
            friction: s.friction().cloned(),
            tau_eff: vec![0.0; n],
            tau_f: vec![0.0; n],
            model,
        }
    }
}

impl Dynamics for UserArm {
    fn dof(&self) -> usize {
        self.model.nv()
    }

    fn derivative(&mut self, t: f64, y: &[f64], tau: &[f64], dy: &mut [f64]) {
        let n = self.model.nv();
        let (q, v) = y.split_at(n);
        self.tau_eff.copy_from_slice(tau);
        if let Some(fr) = &self.friction {
            fr.torque(v, &mut self.tau_f);
            for (t, f) in self.tau_eff.iter_mut().zip(&self.tau_f) {
                *t -= f;
            }
        }
        let qdd = match self.link {
            None => robot_model::forward_dynamics(&self.model, &mut self.data, q, v, &self.tau_eff),
            Some(link) => {
                let f = self.force.at(t);
                let w = Vector6::new(-f[0], -f[1], -f[2], 0.0, 0.0, 0.0);
                robot_model::forward_dynamics_with_forces(
                    &self.model,
                    &mut self.data,
                    q,
                    v,
                    &self.tau_eff,
                    &[(link, w)],
                )
            }
        };
        dy[..n].copy_from_slice(v);
        dy[n..].copy_from_slice(qdd.as_slice());
    }

    fn sample(&mut self, _t: f64) {
        self.force.sample_noise();
    }

    fn model(&mut self) -> Option<&mut dyn PlantModel> {
        Some(self)
    }
}

impl PlantModel for UserArm {
    fn mass_matrix(&mut self, q: &[f64]) -> &DMatrix<f64> {
        robot_model::crba(&self.model, &mut self.data, q)
    }

    /// `G(q)`: RNEA at zero velocity and acceleration.
    fn gravity(&mut self, q: &[f64], out: &mut [f64]) -> bool {
        let zero = vec![0.0; q.len()];
        let g = robot_model::rnea(&self.model, &mut self.data, q, &zero, &zero);
        out.copy_from_slice(g.as_slice());
        true
    }

    /// `F = −(Jᵀ f + h(q, q̇) + M(q) α̇ + τ_f(q̇))`, eq. (47).
    fn unknown_term(&mut self, t: f64, q: &[f64], v: &[f64], ad: &[f64], out: &mut [f64]) {
        let n = q.len();
        out.fill(0.0);
        if let Some(link) = self.link {
            let f = self.force.at(t);
            let j = robot_model::frame_jacobian(&self.model, &mut self.data, q, link);
            for (c, o) in out.iter_mut().enumerate() {
                *o = j[(0, c)] * f[0] + j[(1, c)] * f[1] + j[(2, c)] * f[2];
            }
        }
        let h = robot_model::nonlinear_effects(&self.model, &mut self.data, q, v);
        for i in 0..n {
            out[i] += h[i];
        }
        let m = robot_model::crba(&self.model, &mut self.data, q);
        for i in 0..n {
            let mut s = 0.0;
            for j in 0..n {
                s += m[(i, j)] * ad[j];
            }
            out[i] += s;
        }
        if let Some(fr) = &self.friction {
            fr.torque(v, &mut self.tau_f);
            for (o, f) in out.iter_mut().zip(&self.tau_f) {
                *o += f;
            }
        }
        for o in out.iter_mut() {
            *o = -*o;
        }
    }
}

/// The same arm without a model: `Plant::model` is `None`.
struct ModelFree(UserArm);

impl Dynamics for ModelFree {
    fn dof(&self) -> usize {
        self.0.dof()
    }
    fn derivative(&mut self, t: f64, y: &[f64], tau: &[f64], dy: &mut [f64]) {
        self.0.derivative(t, y, tau, dy);
    }
    fn sample(&mut self, t: f64) {
        Dynamics::sample(&mut self.0, t);
    }
}

fn paper(duration: Option<f64>) -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link");
    let mut t: toml::Table = std::fs::read_to_string(dir.join("paper-dcrbf.toml"))
        .unwrap()
        .parse()
        .unwrap();
    if let Some(d) = duration {
        t.insert("duration".into(), d.into());
    }
    Scenario::from_toml_value(t.into(), &dir, "paper-dcrbf").unwrap()
}

fn run<P: Plant>(mut sim: Simulation<dyn control::Controller + Send, P>) -> RunOutput {
    sim.run_to_end();
    sim.finish()
}

fn user(s: &Scenario) -> RunOutput {
    let plant = Integrated::new(UserArm::of(s), s.dt()).unwrap();
    run(Simulation::new(s).unwrap().with_plant(plant).unwrap())
}

fn trace_csv(out: &RunOutput) -> Vec<u8> {
    let mut b = Vec::new();
    out.trace.write_csv(&mut b).unwrap();
    b
}

/// Every field of two runs' metrics compared with `==`, timing fields
/// (wall clock) excepted; the destructuring names every field, so a new one
/// must be added here.
fn assert_same_metrics(a: &Metrics, b: &Metrics) {
    let Metrics {
        scenario,
        controller,
        network,
        nodes,
        weights,
        joints,
        ka,
        barrier_centre,
        outcome,
        samples,
        absent,
        t_end,
        rms_e,
        max_abs_e,
        rms_z,
        max_abs_z,
        window,
        samples_window,
        rms_e_window,
        max_abs_e_window,
        rms_z_window,
        max_abs_z_window,
        min_barrier_margin,
        violations_per_joint,
        violations,
        max_abs_tau,
        effort,
        barrier_proximity,
        transient,
        bounds,
        max_lambda_dt,
        velocity_gain,
        step_time_ns_median: _,
        step_time_ns_p90: _,
        wall_time_s: _,
        real_time_factor: _,
        actuator,
        velocity_limits,
        sensing,
        moving_barrier,
    } = a;
    assert!(*scenario == b.scenario && *controller == b.controller && *network == b.network);
    assert!(*nodes == b.nodes && *weights == b.weights && *joints == b.joints);
    assert!(*ka == b.ka && *barrier_centre == b.barrier_centre);
    assert!(*outcome == b.outcome && *samples == b.samples && *absent == b.absent);
    assert!(*t_end == b.t_end && *window == b.window && *samples_window == b.samples_window);
    assert!(*rms_e == b.rms_e && *max_abs_e == b.max_abs_e, "e");
    assert!(*rms_z == b.rms_z && *max_abs_z == b.max_abs_z, "z");
    assert!(*rms_e_window == b.rms_e_window && *max_abs_e_window == b.max_abs_e_window);
    assert!(*rms_z_window == b.rms_z_window && *max_abs_z_window == b.max_abs_z_window);
    assert!(*min_barrier_margin == b.min_barrier_margin, "margin");
    assert!(*violations_per_joint == b.violations_per_joint && *violations == b.violations);
    assert!(*max_abs_tau == b.max_abs_tau, "tau");
    assert!(*effort == b.effort, "effort {effort:?}\n{:?}", b.effort);
    assert!(*barrier_proximity == b.barrier_proximity && *transient == b.transient);
    assert!(*actuator == b.actuator && *sensing == b.sensing, "devices");
    assert!(*moving_barrier == b.moving_barrier, "moving barrier");
    assert!(*velocity_limits == b.velocity_limits, "velocity limits");
    assert!(*max_lambda_dt == b.max_lambda_dt && *velocity_gain == b.velocity_gain);
    // Every field of the bounds report is finite or None on this run, so
    // == is exact equality (no NaN).
    assert!(*bounds == b.bounds, "{bounds:?}\n{:?}", b.bounds);
}

#[test]
fn a_user_plant_reproduces_the_built_in_plant_bit_for_bit() {
    // The paper's scenario as committed: 30 s, noise, Fig. 6 samples on.
    let s = paper(None);
    let built_in = neurobarrier_sim::run(&s).unwrap();
    let mine = user(&s);
    assert!(built_in.outcome.is_completed());
    assert_eq!(built_in.metrics.samples, 30_001);
    assert!(built_in.metrics.bounds.v2_0.is_finite() && built_in.metrics.bounds.p.is_some());
    assert_same_metrics(&mine.metrics, &built_in.metrics);
    assert!(trace_csv(&mine) == trace_csv(&built_in), "traces differ");
    let (a, b) = (
        mine.approximation.as_ref().unwrap(),
        built_in.approximation.as_ref().unwrap(),
    );
    assert!(a == b, "approximation samples differ");
    let bits = |w: &[f64]| w.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&mine.final_weights), bits(&built_in.final_weights));
}

#[test]
fn the_observer_off_changes_the_trace_by_nothing() {
    let s = paper(Some(2.0));
    let on = neurobarrier_sim::run(&s).unwrap();
    let off = run(Simulation::new(&s)
        .unwrap()
        .with_options(|o| o.model_analysis = false)
        .unwrap());
    assert!(trace_csv(&on) == trace_csv(&off), "traces differ");
    assert_eq!(on.final_weights, off.final_weights);
    assert_eq!(on.metrics.rms_e, off.metrics.rms_e);
    assert_eq!(on.metrics.max_abs_tau, off.metrics.max_abs_tau);
    assert!(on.approximation.is_some() && off.approximation.is_none());
    // A 2 s run: the window [5, 30] s is empty in both; the analysis adds
    // two notes, the stability indicator one.
    let why = off
        .metrics
        .absent
        .strip_prefix(&on.metrics.absent[..])
        .expect("the same notes first");
    assert_eq!(why.len(), 3, "{why:?}");
    assert!(why[2].starts_with("max_lambda_dt"), "{why:?}");
    assert!(why.iter().all(|w| w.contains("switched off")), "{why:?}");
    assert!(off.metrics.bounds.v2_0.is_nan() && off.metrics.bounds.p.is_none());
    // V1(0) and k_a − k_c1 need no model.
    assert_eq!(off.metrics.bounds.v1_0, on.metrics.bounds.v1_0);
    assert_eq!(
        off.metrics.bounds.omega_e_sup,
        on.metrics.bounds.omega_e_sup
    );
}

#[test]
fn a_plant_without_a_model_runs_and_says_what_is_absent() {
    let s = paper(Some(1.0));
    let on = neurobarrier_sim::run(&s).unwrap();
    let plant = Integrated::new(ModelFree(UserArm::of(&s)), s.dt()).unwrap();
    let out = run(Simulation::new(&s).unwrap().with_plant(plant).unwrap());
    assert!(trace_csv(&on) == trace_csv(&out), "traces differ");
    assert!(out.approximation.is_none());
    let why = out
        .metrics
        .absent
        .strip_prefix(&on.metrics.absent[..])
        .expect("the same notes first");
    assert_eq!(why.len(), 3, "{why:?}");
    assert!(why[0].contains("bounds.lambda_m_max") && why[0].contains("no model"));
    assert!(why[1].contains("approximation samples") && why[1].contains("no model"));
    assert!(why[2].starts_with("max_lambda_dt") && why[2].contains("no model"));
    assert!(out.metrics.max_lambda_dt.is_none() && on.metrics.max_lambda_dt.is_some());
    assert!(out.metrics.bounds.lambda_m_min.is_nan());
    // In metrics.json the absent values are null, with the reason beside them.
    let json = serde_json::to_value(&out.metrics).unwrap();
    assert!(json["bounds"]["v2_0"].is_null() && json["bounds"]["p"].is_null());
    assert_eq!(
        json["absent"].as_array().unwrap().len(),
        on.metrics.absent.len() + 3
    );
}

#[test]
fn the_plant_is_replaced_only_before_the_first_step() {
    let s = paper(Some(0.1));
    let mut sim = Simulation::new(&s).unwrap();
    assert!(sim.step());
    let plant = Integrated::new(UserArm::of(&s), s.dt()).unwrap();
    let err = sim.with_plant(plant).unwrap_err();
    assert!(err.to_string().contains("before the first step"), "{err}");
    // A plant whose step does not divide the controller period is refused.
    let plant = Integrated::new(UserArm::of(&s), 0.3 * s.dt()).unwrap();
    let err = Simulation::new(&s).unwrap().with_plant(plant).unwrap_err();
    assert!(err.to_string().contains("controller_period"), "{err}");
}
