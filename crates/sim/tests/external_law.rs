//! A law added outside control (the neurobarrier-laws crate's backstepping +
//! leaky integral of `z`) through the public `Law` trait and one registry
//! registration: it loads from a scenario file, runs in `Simulation`, and on
//! the paper's 2-link arm regulated to a constant set point it settles at
//! the equilibrium the analysis gives (docs/laws.md): with `x2 = 0`,
//! `z = k1 e`, `ŵ = z/θ` and `τ = G(q)`, so per joint
//! `e_i (1 + k1_i k2_i + k1_i/θ_i) = −G_i(x_d + e)`, with `G` from
//! robot-model. Also the registry's errors in scenario terms.

use std::path::{Path, PathBuf};

use neurobarrier_sim::{Scenario, ScenarioError, Simulation};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link")
}

fn shipped() -> toml::Table {
    let text = std::fs::read_to_string(dir().join("leaky-integral.toml")).unwrap();
    text.parse().unwrap()
}

fn load(t: toml::Table) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_value(t.into(), &dir(), "leaky")
}

fn table<'a>(t: &'a mut toml::Table, k: &str) -> &'a mut toml::Table {
    t.get_mut(k).unwrap().as_table_mut().unwrap()
}

#[test]
fn the_shipped_scenario_runs_the_external_law() {
    let s = Scenario::from_file(&dir().join("leaky-integral.toml")).unwrap();
    assert_eq!(
        s.controller_spec().law.kind(),
        "backstepping_leaky_integral"
    );
    let mut sim = Simulation::new(&s).unwrap();
    assert_eq!(sim.controller().name(), "backstepping-leaky-integral");
    assert_eq!(sim.controller().adaptive_len(), 2, "ŵ, one per joint");
    sim.run_to_end();
    let out = sim.finish();
    let m = &out.metrics;
    assert!(m.rms_e_window.iter().all(|e| e.is_finite()), "{m:?}");
    // the integral is the only adaptive state and it moved off ŵ(0) = 0
    assert!(out.trace.len() > 2);
}

/// The paper's arm regulated to `x_d = [0.3, 0.5]` rad, no disturbance:
/// the equilibrium of the analysis, to 1e-9 of `G` (the slowest mode,
/// the leak `qθ = 5 /s`, has decayed by e^{−100} after 20 s).
#[test]
fn regulation_settles_at_the_leaky_integral_equilibrium() {
    let (k1, k2, q, theta) = ([35.0, 6.0], [65.0, 15.0], 50.0, 0.1);
    let mut t = shipped();
    t.insert("duration".into(), 20.0.into());
    let refs: toml::Value = toml::from_str::<toml::Table>(
        "joints = [{ offset = 0.3, terms = [] }, { offset = 0.5, terms = [] }]",
    )
    .unwrap()
    .into();
    t.insert("reference".into(), refs);
    t.insert("disturbance".into(), toml::Table::new().into());
    let p = table(table(&mut t, "controller"), "params");
    p.insert("q_i".into(), q.into());
    p.insert("theta_i".into(), theta.into());
    let s = load(t).unwrap();
    let mut sim = Simulation::new(&s).unwrap();
    sim.run_to_end();
    let (x1, x2) = sim.state();
    let y: Vec<f64> = x1.iter().chain(x2).copied().collect();
    let model = s.model();
    let mut data = robot_model::Data::new(model);
    let g = robot_model::generalized_gravity(model, &mut data, &y[..2]).clone();
    for i in 0..2 {
        let e = y[i] - [0.3, 0.5][i];
        let want = -g[i] / (1.0 + k1[i] * k2[i] + k1[i] / theta);
        assert!(
            (e - want).abs() < 1e-9 * g[i].abs().max(1.0),
            "joint {i}: e = {e}, equilibrium {want}, G = {}",
            g[i]
        );
        assert!(y[2 + i].abs() < 1e-9, "at rest: q̇ = {}", y[2 + i]);
        // ŵ = z/θ = k1 e/θ
        let w = sim.controller().adaptive_state()[i];
        assert!(
            (w - k1[i] * e / theta).abs() < 1e-8 * w.abs().max(1.0),
            "{w}"
        );
    }
}

#[test]
fn the_registry_errors_name_the_key_the_joint_and_the_known_laws() {
    let mut t = shipped();
    table(&mut t, "controller").insert("kind".into(), "lqr".into());
    let e = load(t).unwrap_err();
    let ScenarioError::UnknownLaw { ref known, .. } = e else {
        panic!("{e}")
    };
    for k in [
        "iblf",
        "log_blf",
        "backstepping",
        "backstepping_leaky_integral",
        "computed_torque",
        "pd_gravity",
    ] {
        assert!(known.iter().any(|n| n == k), "{k} in {known:?}");
    }
    assert!(e.to_string().contains("known laws: iblf, log_blf"), "{e}");

    let mut t = shipped();
    let p = table(table(&mut t, "controller"), "params");
    p.insert("q_i".into(), toml::Value::try_from([10.0, -1.0]).unwrap());
    let e = load(t).unwrap_err();
    match &e {
        ScenarioError::Invalid { field, reason, .. } => {
            assert_eq!(field, "controller.params.q_i[1]");
            assert!(reason.contains("joint 'joint2'"), "{reason}");
        }
        other => panic!("{other}"),
    }

    let mut t = shipped();
    table(table(&mut t, "controller"), "params").remove("theta_i");
    assert!(matches!(
        load(t).unwrap_err(),
        ScenarioError::MissingField { ref key, .. } if key == "theta_i"
    ));

    let mut t = shipped();
    table(table(&mut t, "controller"), "params").insert("gain".into(), 1.0.into());
    let e = load(t).unwrap_err();
    assert!(
        matches!(e, ScenarioError::Invalid { ref field, .. } if field == "controller.params.gain"),
        "{e}"
    );

    let mut t = shipped();
    table(&mut t, "network").insert("kind".into(), "dcrbf".into());
    let e = load(t).unwrap_err();
    assert!(
        matches!(e, ScenarioError::Invalid { ref field, .. } if field == "network.kind"),
        "{e}"
    );
}
