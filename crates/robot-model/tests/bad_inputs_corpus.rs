//! Runs the URDF regression corpus `tests/bad-inputs/urdf/`: every file, named
//! `<ExpectedError>--<what>.urdf`, must be refused with that `ModelError` variant, with a
//! message naming the file. Some classes load by default, as Pinocchio loads them:
//! - `NoDof`: load, then be refused by `Model::require_dof`;
//! - the suspect-inertia classes (`InertiaNotPositiveSemidefinite`, `TriangleInequality`,
//!   `InertiaWithoutMass`): load with a `LoadWarning` of the same name, and be refused with
//!   `LoadOptions::strict_inertia`;
//! - the singular-M classes (`MasslessJoint`, `SingularMassMatrix`): load with a
//!   `LoadWarning` of the same name, and be refused by `check_regular` at q = 0.

use neurobarrier_robot_model::{LoadOptions, Model, ModelError, check_regular};
use std::path::PathBuf;

/// The variant name of an error, from its `Debug` form (`Variant { … }` or `Variant(…)`).
fn variant(e: &ModelError) -> String {
    let dbg = format!("{e:?}");
    dbg.split(|c: char| !c.is_alphanumeric())
        .next()
        .unwrap_or_default()
        .to_owned()
}

#[test]
fn every_corpus_file_gives_its_expected_error_naming_the_file() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/bad-inputs/urdf");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "urdf"))
        .collect();
    files.sort();
    assert!(
        files.len() >= 25,
        "the corpus shrank: {} files",
        files.len()
    );
    let mut failures = Vec::new();
    for path in &files {
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let (expected, _) = stem
            .split_once("--")
            .unwrap_or_else(|| panic!("{stem}: name must be <ExpectedError>--<what>.urdf"));
        let strict_class = matches!(
            expected,
            "InertiaNotPositiveSemidefinite" | "TriangleInequality" | "InertiaWithoutMass"
        );
        let singular_class = matches!(expected, "MasslessJoint" | "SingularMassMatrix");
        if strict_class || singular_class {
            match Model::from_urdf_file(path, &LoadOptions::default()) {
                Ok(model) => {
                    let warned = model
                        .warnings()
                        .iter()
                        .any(|w| format!("{w:?}").starts_with(&format!("{expected} ")));
                    if !warned {
                        failures.push(format!(
                            "{stem}: loaded without a {expected} warning: {:?}",
                            model.warnings()
                        ));
                    }
                }
                Err(e) => failures.push(format!("{stem}: should load by default, got {e}")),
            }
        }
        let result = if strict_class {
            Model::from_urdf_file(path, &LoadOptions::default().strict_inertia(true))
        } else if singular_class {
            Model::from_urdf_file(path, &LoadOptions::default())
                .and_then(|m| check_regular(&m, &vec![0.0; m.nv()]).map(|()| m))
        } else {
            Model::from_urdf_file(path, &LoadOptions::default())
        };
        let error = match (expected, result) {
            ("NoDof", Ok(model)) => model.require_dof().expect_err("no moving joint"),
            ("NoDof", Err(e)) => {
                failures.push(format!("{stem}: should load, got {e}"));
                continue;
            }
            (_, Ok(model)) => {
                failures.push(format!("{stem}: loaded ({} DOF)", model.nv()));
                continue;
            }
            (_, Err(e)) => e,
        };
        let got = variant(&error);
        let msg = error.to_string();
        // strict_inertia requires a positive mass on a moving link, which it checks first
        let alias = strict_class && expected == "InertiaWithoutMass" && got == "InvalidMass";
        if got != expected && !alias {
            failures.push(format!("{stem}: expected {expected}, got {got}: {msg}"));
        } else if expected != "NoDof"
            && !msg.contains(&*path.file_name().unwrap().to_string_lossy())
        {
            failures.push(format!("{stem}: the message does not name the file: {msg}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    println!(
        "bad-inputs/urdf: {} files, all refused as expected",
        files.len()
    );
}
