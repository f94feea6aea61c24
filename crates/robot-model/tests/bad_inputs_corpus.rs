//! Runs the URDF regression corpus `tests/bad-inputs/urdf/`: every file, named
//! `<ExpectedError>--<what>.urdf`, must be refused with that `ModelError` variant (for
//! `NoDof`: load, then be refused by `Model::require_dof`), with a message naming the file.

use neurobarrier_robot_model::{LoadOptions, Model, ModelError};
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
        let result = Model::from_urdf_file(path, &LoadOptions::default());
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
        if got != expected {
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
