//! Test support shared by sim's integration tests: a shipped scenario file
//! loaded as TOML, shortened and edited before it is validated.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use neurobarrier_sim::{Scenario, ScenarioError};

/// `models/<model>` of the workspace.
pub fn model_dir(model: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../models")
        .join(model)
}

/// `models/<model>/<file>` over `duration` s, without the approximation
/// samples (a batched run would fall back for them), with `edit` applied
/// to the TOML before validation.
pub fn try_scenario(
    model: &str,
    file: &str,
    duration: f64,
    edit: impl FnOnce(&mut toml::Table),
) -> Result<Scenario, ScenarioError> {
    let dir = model_dir(model);
    let text = std::fs::read_to_string(dir.join(file)).unwrap();
    let mut t: toml::Table = text.parse().unwrap();
    t.insert("duration".into(), duration.into());
    let out = t.get_mut("output").unwrap().as_table_mut().unwrap();
    out.remove("fig6_samples");
    out.insert("approximation_samples".into(), false.into());
    edit(&mut t);
    Scenario::from_toml_value(t.into(), &dir, file)
}

/// As [`try_scenario`], for a configuration that validates.
pub fn scenario(
    model: &str,
    file: &str,
    duration: f64,
    edit: impl FnOnce(&mut toml::Table),
) -> Scenario {
    try_scenario(model, file, duration, edit).unwrap()
}

/// The table `t[k]`, made empty when absent.
pub fn table<'a>(t: &'a mut toml::Table, k: &str) -> &'a mut toml::Table {
    t.entry(k)
        .or_insert_with(|| toml::Value::Table(Default::default()))
        .as_table_mut()
        .unwrap()
}
