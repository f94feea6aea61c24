//! Scenario features the 6/7-DOF scenarios need (issue 6): k_a from URDF
//! limits, payloads, friction; `from_toml_value` errors; seed overrides in
//! the scenario copy.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use neurobarrier_sim::{Scenario, ScenarioError};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/xia2019-2link")
}

fn paper() -> toml::Table {
    std::fs::read_to_string(dir().join("paper-dcrbf.toml"))
        .unwrap()
        .parse()
        .unwrap()
}

fn table<'a>(t: &'a mut toml::Table, k: &str) -> &'a mut toml::Table {
    t.get_mut(k).unwrap().as_table_mut().unwrap()
}

fn load(t: toml::Table) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_value(t.into(), &dir(), "test")
}

#[test]
fn k_a_from_urdf_limits_with_margin() {
    let mut t = paper();
    let c = table(&mut t, "controller");
    c.remove("k_a");
    let mut lim = toml::Table::new();
    lim.insert("margin".into(), 0.1.into());
    c.insert("k_a_from_urdf_limits".into(), lim.into());
    let s = load(t).unwrap();
    // The URDF's placeholder limits are ±π.
    for ka in s.ka() {
        assert!((ka - (PI - 0.1)).abs() < 1e-12);
    }
    // Both forms at once is an error.
    let mut t = paper();
    let mut lim = toml::Table::new();
    lim.insert("margin".into(), 0.1.into());
    table(&mut t, "controller").insert("k_a_from_urdf_limits".into(), lim.into());
    assert!(
        matches!(load(t), Err(ScenarioError::Invalid { field, .. }) if field == "controller.k_a")
    );
}

#[test]
fn payload_adds_mass_and_runs() {
    let base = load(paper()).unwrap();
    let mut t = paper();
    let mut p = toml::Table::new();
    p.insert("link".into(), "tool".into());
    p.insert("mass".into(), 0.8.into());
    table(&mut t, "robot").insert("payloads".into(), toml::Value::Array(vec![p.into()]));
    t.insert("duration".into(), 1.0.into());
    let s = load(t).unwrap();
    assert!((s.model().total_mass() - base.model().total_mass() - 0.8).abs() < 1e-12);
    let out = neurobarrier_sim::run(&s).unwrap();
    assert!(out.outcome.is_completed());
}

#[test]
fn friction_settings_are_validated() {
    let mut t = paper();
    let mut f = toml::Table::new();
    f.insert(
        "viscous".into(),
        toml::Value::Array(vec![0.1.into(), 0.2.into(), 0.3.into()]),
    );
    table(&mut t, "disturbance").insert("friction".into(), f.into());
    match load(t) {
        Err(ScenarioError::Dimension {
            field,
            expected,
            got,
            ..
        }) => {
            assert_eq!(
                (field.as_str(), expected, got),
                ("disturbance.friction.viscous", 2, 3)
            )
        }
        other => panic!("{other:?}"),
    }
    let mut t = paper();
    let mut f = toml::Table::new();
    f.insert("coulomb".into(), 0.5.into());
    f.insert("smoothing_velocity".into(), 0.0.into());
    table(&mut t, "disturbance").insert("friction".into(), f.into());
    assert!(
        matches!(load(t), Err(ScenarioError::Invalid { field, .. }) if field == "disturbance.friction.smoothing_velocity")
    );
}

#[test]
fn from_toml_value_names_unknown_and_missing_keys() {
    let mut t = paper();
    table(&mut t, "network").insert("widht".into(), 1.0.into());
    match load(t) {
        Err(ScenarioError::UnknownKey { key, .. }) => assert_eq!(key, "widht"),
        other => panic!("{other:?}"),
    }
    let mut t = paper();
    t.remove("duration");
    match load(t) {
        Err(ScenarioError::MissingField { key, .. }) => assert_eq!(key, "duration"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn syntax_error_has_a_line() {
    let text = "duration = 1.0\nseed = = 3\n";
    match Scenario::from_toml_str(text, &dir(), "inline", None) {
        Err(ScenarioError::Syntax { line, .. }) => assert_eq!(line, 2),
        other => panic!("{other:?}"),
    }
}

#[test]
fn seed_override_is_carried_into_the_copy() {
    let mut s = load(paper()).unwrap();
    s.seed = 99;
    let prov = neurobarrier_sim::Provenance::of(&s);
    assert_eq!(prov.seed, 99);
    let copy = neurobarrier_sim::output::scenario_copy(&s, &prov).unwrap();
    let back = Scenario::from_toml_str(&copy, &dir(), "copy", None).unwrap();
    assert_eq!(back.seed, 99);
    let mut expected = s.config().clone();
    expected.seed = 99;
    assert_eq!(back.config(), &expected);
}

#[test]
fn renamed_keys_accept_their_old_spelling() {
    // The paper files still use the old keys; the new spelling parses to the
    // same configuration.
    let old = load(paper()).unwrap();
    let mut t = paper();
    let out = table(&mut t, "output");
    let samples = out.remove("fig6_samples").unwrap();
    let stride = out.remove("fig6_stride").unwrap();
    out.insert("approximation_samples".into(), samples);
    out.insert("approximation_stride".into(), stride);
    table(&mut t, "network").insert("input_layout".into(), "state".into());
    let new = load(t).unwrap();
    assert_eq!(old.config(), new.config());
    assert!(new.config().output.approximation_samples);
    assert_eq!(new.config().output.approximation_stride, 10);
    let mut t = paper();
    table(&mut t, "network").insert("input_layout".into(), "error_eq24".into());
    assert_eq!(
        load(t).unwrap().config().network.input_layout,
        neurobarrier_sim::config::LayoutConfig::Error
    );
}

#[test]
fn a_typed_variant_validates_like_the_file() {
    // Edit the parsed configuration as a Rust value, validate again.
    let base = Scenario::from_file(&dir().join("paper-dcrbf.toml")).unwrap();
    let mut c = base.config().clone();
    c.controller.k1 = vec![0.0, 6.0];
    let err = Scenario::from_config(c.clone(), base.base_dir(), "variant").unwrap_err();
    assert!(matches!(err, ScenarioError::Control { .. }), "{err}");
    c.controller.k1 = vec![30.0, 5.0];
    let v = Scenario::from_config(c, base.base_dir(), "variant").unwrap();
    assert_eq!(v.controller_spec().k1, [30.0, 5.0]);
    assert_eq!(v.ka(), base.ka());
}
