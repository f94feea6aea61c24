//! Joint-torque pulses (`[[disturbance.pulse]]`, `disturbance::TorquePulse`)
//! against independent expectations: a pulse on a free joint of known
//! inertia changes its velocity by `∫τ dt / I`; a scenario with pulses runs
//! bit for bit as the same scenario without them on a plant wrapped in a
//! pulse-adding `Dynamics` (the comparison study's former `Pulsed`
//! wrapper, re-implemented here as the reference), with friction on (the
//! pulse is added before the friction is subtracted); the batched engine
//! with a plant scenario of its own (`BatchSimulation::with_plants`) gives
//! each run the single-run engine's `Simulation::new(c)?.with_plant(…)`
//! result; and bad pulse tables are refused with errors naming the field.

use std::sync::Arc;

use neurobarrier_sim::batch::{BatchError, BatchSimulation, run_batch_with_plants};
use neurobarrier_sim::disturbance::{Force, TorquePulse};
use neurobarrier_sim::{
    Dynamics, ExternalLoop, Integrated, Plant, PlantModel, RigidBodyPlant, RunOutput, Scenario,
    ScenarioError, SimError, Simulation,
};
use robot_model::{LoadOptions, Model};

/// One revolute joint about the world z axis (gravity −z does no work on
/// it), a link of mass 2 kg with its centre of mass on the axis and
/// `I_zz = 0.5` kg·m²: `q̈ = τ / 0.5`.
const FREE_JOINT: &str = r#"<robot name="spinner">
  <link name="base"/>
  <link name="wheel">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.5"/>
    </inertial>
  </link>
  <joint name="spin" type="revolute">
    <parent link="base"/>
    <child link="wheel"/>
    <axis xyz="0 0 1"/>
    <limit lower="-100" upper="100" effort="100" velocity="100"/>
  </joint>
</robot>"#;

#[test]
fn a_pulse_on_a_free_joint_changes_its_velocity_by_its_impulse_over_the_inertia() {
    let model = Arc::new(Model::from_urdf_str(FREE_JOINT, &LoadOptions::default()).unwrap());
    // binary-exact times, so the RK4 stage times meet the window's ends exactly
    let (start, width, torque, inertia) = (0.125, 0.0625, 3.0, 0.5);
    let force = Force::zero().with_pulses(vec![TorquePulse {
        start,
        width,
        torque: vec![torque],
    }]);
    let dt = 1.0 / 1024.0;
    let mut p = Integrated::new(RigidBodyPlant::new(model, None, force, None), dt).unwrap();
    p.set_state(&[0.0], &[0.0]);
    let steps = 384; // 0.375 s: the pulse and as long again after it
    for k in 0..steps {
        p.advance(k as f64 * dt, dt, &[0.0]);
    }
    let (a, dv) = (torque / inertia, torque * width / inertia);
    // the velocity is the impulse over I exactly: the step ending at the
    // pulse's start sees it at its last stage only (weight 1/6), the step
    // ending at its end misses it there (5/6), the 63 between see it whole
    let (q, v) = (p.x1()[0], p.x2()[0]);
    assert!((v - dv).abs() < 1e-12, "Δq̇ = {v}, ∫τ dt / I = {dv}");
    // the angle grows at that rate from the pulse's middle; RK4 across the
    // discontinuity gives the velocity h·a/6 too early over the pulse's
    // width, a first-order error of the angle of a·h·w/6 (6.1e-5 rad),
    // plus O(a·h²)
    let t_end = steps as f64 * dt;
    let q_exact = dv * (t_end - (start + 0.5 * width));
    let bound = a * dt * width / 6.0 + a * dt * dt;
    assert!(
        (q - q_exact).abs() <= bound,
        "q = {q}, exact {q_exact}, bound {bound}"
    );
}

mod common;

/// The paper's 2-link scenario over `duration` s with `edit` applied.
fn two_link(duration: f64, edit: impl FnOnce(&mut toml::Table)) -> Result<Scenario, ScenarioError> {
    common::try_scenario("xia2019-2link", "paper-dcrbf.toml", duration, edit)
}

fn disturbance(t: &mut toml::Table) -> &mut toml::Table {
    common::table(t, "disturbance")
}

fn pulse(start: f64, width: f64, torque: toml::Value) -> toml::Value {
    let mut p = toml::Table::new();
    p.insert("start".into(), start.into());
    p.insert("width".into(), width.into());
    p.insert("torque".into(), torque);
    p.into()
}

fn floats(v: &[f64]) -> toml::Value {
    toml::Value::try_from(v).unwrap()
}

/// Two overlapping pulses (per joint and scalar) and friction.
fn with_pulses(t: &mut toml::Table) {
    let d = disturbance(t);
    d.insert(
        "pulse".into(),
        toml::Value::Array(vec![
            pulse(0.2, 0.05, floats(&[20.0, -5.0])),
            pulse(0.23, 0.1, 4.0.into()),
        ]),
    );
    with_friction(t);
}

fn with_friction(t: &mut toml::Table) {
    let mut f = toml::Table::new();
    f.insert("viscous".into(), floats(&[0.3, 0.1]));
    f.insert("coulomb".into(), 0.5.into());
    disturbance(t).insert("friction".into(), f.into());
}

/// The reference: `τ + Σ p` of the pulses active at `t` (window
/// `[t0, t0 + w)`), then the inner plant.
struct Pulsed<D> {
    inner: D,
    pulses: Vec<(f64, f64, Vec<f64>)>,
    buf: Vec<f64>,
}

impl<D: Dynamics> Dynamics for Pulsed<D> {
    fn dof(&self) -> usize {
        self.inner.dof()
    }
    fn derivative(&mut self, t: f64, y: &[f64], tau: &[f64], dy: &mut [f64]) {
        self.buf.copy_from_slice(tau);
        for (t0, w, p) in &self.pulses {
            if t >= *t0 && t < t0 + w {
                for (b, p) in self.buf.iter_mut().zip(p) {
                    *b += p;
                }
            }
        }
        self.inner.derivative(t, y, &self.buf, dy);
    }
    fn sample(&mut self, t: f64) {
        self.inner.sample(t);
    }
    fn model(&mut self) -> Option<&mut dyn PlantModel> {
        self.inner.model()
    }
}

fn run_single(c: &Scenario, p: &Scenario) -> RunOutput {
    let plant = Integrated::new(p.plant(), c.dt()).unwrap();
    let mut sim = Simulation::new(c).unwrap().with_plant(plant).unwrap();
    sim.run_to_end();
    sim.finish()
}

#[test]
fn the_scenario_pulses_equal_the_wrapper_bit_for_bit() {
    let s = two_link(0.6, with_pulses).unwrap();
    assert_eq!(
        s.pulses(),
        &[
            TorquePulse {
                start: 0.2,
                width: 0.05,
                torque: vec![20.0, -5.0]
            },
            TorquePulse {
                start: 0.23,
                width: 0.1,
                torque: vec![4.0, 4.0]
            }
        ]
    );
    let bare = two_link(0.6, with_friction).unwrap();
    let mut a = Simulation::new(&s).unwrap();
    a.run_to_end();
    let a = a.finish();
    let wrapped = Pulsed {
        inner: bare.plant(),
        pulses: s
            .pulses()
            .iter()
            .map(|p| (p.start, p.width, p.torque.clone()))
            .collect(),
        buf: vec![0.0; 2],
    };
    let plant = Integrated::new(wrapped, bare.dt()).unwrap();
    let mut b = Simulation::new(&bare).unwrap().with_plant(plant).unwrap();
    b.run_to_end();
    let b = b.finish();
    let bits = |o: &RunOutput| {
        let (q, v) = (
            o.trace.raw(neurobarrier_sim::Signal::X1),
            o.trace.raw(neurobarrier_sim::Signal::X2),
        );
        q.iter().chain(v).map(|x| x.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(bits(&a), bits(&b));
    let rms = |o: &RunOutput| {
        let m = &o.metrics.rms_e_window;
        m.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(rms(&a), rms(&b));
    // and the pulses did something: the run without them differs
    let mut c = Simulation::new(&bare).unwrap();
    c.run_to_end();
    assert_ne!(bits(&c.finish()), bits(&a));
}

#[test]
fn a_batch_with_plants_of_its_own_equals_the_single_runs() {
    // 6 runs, one on the fallback (a full group and one lane of another): the controller's
    // scenario nominal, the plant's with a payload, pulses and friction;
    // run 3 has a sensing delay (the single-run fallback inside the batch)
    let control: Vec<Scenario> = (0..6)
        .map(|i| {
            two_link(0.6, |t| {
                t.insert("seed".into(), (40 + i as i64).into());
                if i == 3 {
                    let mut s = toml::Table::new();
                    s.insert("delay_samples".into(), 2.into());
                    t.insert("sensing".into(), s.into());
                }
            })
            .unwrap()
        })
        .collect();
    let plants: Vec<Scenario> = (0..6)
        .map(|i| {
            two_link(0.6, |t| {
                t.insert("seed".into(), (40 + i as i64).into());
                with_pulses(t);
                let mut p = toml::Table::new();
                p.insert("link".into(), "link2".into());
                p.insert("mass".into(), (0.3 * i as f64 + 0.1).into());
                p.insert("com".into(), floats(&[0.1, 0.0, 0.0]));
                let robot = t.get_mut("robot").unwrap().as_table_mut().unwrap();
                robot.insert("payloads".into(), toml::Value::Array(vec![p.into()]));
            })
            .unwrap()
        })
        .collect();
    let b = BatchSimulation::with_plants(&control, &plants).unwrap();
    assert_eq!((b.len(), b.groups(), b.singles()), (6, 2, 1));
    let batched = run_batch_with_plants(&control, &plants).unwrap();
    for (i, out) in batched.iter().enumerate() {
        let single = run_single(&control[i], &plants[i]);
        // the lane plant's ABA sums in another order than nalgebra's:
        // tests/batch.rs's 1e-12 relative; the fallback run is bit for bit
        let tol = if i == 3 { 0.0 } else { 1e-12 };
        for (sig, what) in [
            (neurobarrier_sim::Signal::X1, "x1"),
            (neurobarrier_sim::Signal::X2, "x2"),
            (neurobarrier_sim::Signal::Tau, "tau"),
        ] {
            let (a, e) = (out.trace.raw(sig), single.trace.raw(sig));
            assert_eq!(a.len(), e.len());
            for (x, y) in a.iter().zip(e) {
                assert!(
                    (x - y).abs() <= tol * (1.0 + y.abs()),
                    "run {i} {what}: batched {x}, single {y}"
                );
            }
        }
        let (ea, eb) = (
            out.metrics.effort.int_tau_minus_gravity2.unwrap(),
            single.metrics.effort.int_tau_minus_gravity2.unwrap(),
        );
        assert!(
            (ea - eb).abs() <= 1e-12 * (1.0 + eb.abs()),
            "run {i}: {ea} vs {eb}"
        );
        // the plant is the plant scenario's: without its payload the run differs
        let own = run_single(&control[i], &control[i]);
        assert!(
            own.trace.raw(neurobarrier_sim::Signal::X1)
                != out.trace.raw(neurobarrier_sim::Signal::X1)
        );
    }
    assert!(matches!(
        BatchSimulation::with_plants(&control, &plants[..4]),
        Err(BatchError::Plants {
            control: 6,
            plants: 4
        })
    ));
}

fn invalid_field(e: ScenarioError) -> String {
    match e {
        ScenarioError::Invalid { field, .. } | ScenarioError::Dimension { field, .. } => field,
        other => panic!("not a field error: {other}"),
    }
}

#[test]
fn bad_pulses_are_refused_naming_the_field() {
    let bad = |p: toml::Value| {
        two_link(0.1, |t| {
            disturbance(t).insert(
                "pulse".into(),
                toml::Value::Array(vec![pulse(0.0, 0.1, 1.0.into()), p]),
            );
        })
        .unwrap_err()
    };
    assert_eq!(
        invalid_field(bad(pulse(-0.1, 0.1, 1.0.into()))),
        "disturbance.pulse[1].start"
    );
    assert_eq!(
        invalid_field(bad(pulse(0.1, 0.0, 1.0.into()))),
        "disturbance.pulse[1].width"
    );
    assert_eq!(
        invalid_field(bad(pulse(0.1, f64::INFINITY, 1.0.into()))),
        "disturbance.pulse[1].width"
    );
    assert_eq!(
        invalid_field(bad(pulse(0.1, 0.1, floats(&[1.0, 2.0, 3.0])))),
        "disturbance.pulse[1].torque"
    );
    assert!(
        invalid_field(bad(pulse(0.1, 0.1, floats(&[1.0, f64::NAN]))))
            .starts_with("disturbance.pulse[1].torque")
    );
    let mut extra = pulse(0.1, 0.1, 1.0.into());
    extra
        .as_table_mut()
        .unwrap()
        .insert("height".into(), 1.0.into());
    let e = bad(extra);
    assert!(matches!(e, ScenarioError::UnknownKey { .. }), "{e}");
    assert!(e.to_string().contains("height"), "{e}");
}

#[test]
fn an_external_loop_refuses_pulses_it_could_not_apply() {
    let s = two_link(0.1, with_pulses).unwrap();
    match ExternalLoop::new(&s) {
        Err(SimError::Option { what, .. }) => assert_eq!(what, "disturbance.pulse"),
        other => panic!("expected the pulses refused, got {:?}", other.map(|_| ())),
    }
    assert!(ExternalLoop::new(&two_link(0.1, with_friction).unwrap()).is_ok());
}
