//! Runs the regression corpus `tests/bad-inputs/` (issue 14): every file is
//! refused with the typed error its `# expect:` line names, and the message
//! names the file (and, for `Invalid`, the field).

use std::path::{Path, PathBuf};

use sim::{Scenario, ScenarioError};

fn corpus(kind: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("bad-inputs")
        .join(kind);
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    v
}

/// `(variant, field)` from the first line, `# expect: Variant [field]`.
fn expectation(text: &str, file: &Path) -> (String, Option<String>) {
    let line = text.lines().next().unwrap_or_default();
    let rest = line
        .strip_prefix("# expect: ")
        .unwrap_or_else(|| panic!("{}: first line must be `# expect: …`", file.display()));
    let mut it = rest.split_whitespace();
    let variant = it.next().unwrap().to_owned();
    (variant, it.next().map(str::to_owned))
}

/// The variant name of an error, from its `Debug` form.
fn variant(e: &ScenarioError) -> String {
    format!("{e:?}")
        .split(|c: char| !c.is_alphanumeric())
        .next()
        .unwrap()
        .to_owned()
}

#[test]
fn every_bad_scenario_gets_its_typed_error() {
    let files = corpus("scenario");
    assert!(files.len() >= 20, "corpus too small: {}", files.len());
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let (want, field) = expectation(&text, f);
        let e = match Scenario::from_file(f) {
            Ok(_) => panic!("{}: accepted", f.display()),
            Err(e) => e,
        };
        let msg = e.to_string();
        assert_eq!(variant(&e), want, "{}: {msg}", f.display());
        assert!(
            msg.contains(&f.display().to_string()),
            "{}: {msg}",
            f.display()
        );
        if let Some(field) = field {
            match &e {
                ScenarioError::Invalid { field: got, .. } => {
                    assert_eq!(got, &field, "{}: {msg}", f.display())
                }
                other => panic!(
                    "{}: a field is expected only for Invalid: {other:?}",
                    f.display()
                ),
            }
            assert!(msg.contains(&format!("`{field}`")), "{msg}");
        }
        println!("{}: {msg}", f.file_name().unwrap().to_string_lossy());
    }
}

#[test]
fn endless_input_is_refused_unread() {
    // /dev/zero: a device, refused before it is opened.
    #[cfg(unix)]
    match Scenario::from_file(Path::new("/dev/zero")) {
        Err(e @ ScenarioError::Io { .. }) => {
            let msg = e.to_string();
            assert!(
                msg.contains("/dev/zero") && msg.contains("a character device"),
                "{msg}"
            );
        }
        other => panic!("expected Io (not a regular file), got {other:?}"),
    }
    // A directory is an I/O error naming it, not a panic.
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("bad-inputs");
    assert!(matches!(
        Scenario::from_file(&dir),
        Err(ScenarioError::Io { .. })
    ));
}

/// A run shorter than the start of its metrics window: the window
/// statistics are absent (`null`) with the reason, never `max |e| = 0.0`.
#[test]
fn an_empty_window_is_absent_with_its_reason_not_zero() {
    let src =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/xia2019-2link/paper-dcrbf.toml");
    let mut t: toml::Table = std::fs::read_to_string(&src).unwrap().parse().unwrap();
    t.insert("duration".into(), 0.2.into());
    let s =
        Scenario::from_toml_value(t.into(), src.parent().unwrap(), "paper-dcrbf 0.2 s").unwrap();
    let out = sim::run(&s).unwrap();
    let m = &out.metrics;
    assert_eq!(m.window, [5.0, 30.0]);
    assert_eq!(m.samples_window, 0);
    assert!(m.max_abs_e_window.iter().all(|x| x.is_nan()));
    assert!(m.rms_e_window.iter().all(|x| x.is_nan()));
    assert_eq!(m.absent.len(), 1, "{:?}", m.absent);
    assert!(m.absent[0].contains("max_abs_e_window") && m.absent[0].contains("0.2 s"));
    // Whole-run statistics exist and are finite.
    assert!(m.max_abs_e.iter().chain(&m.rms_e).all(|x| x.is_finite()));
    let tmp = tempfile::Builder::new()
        .prefix("nb-absent-")
        .tempdir()
        .unwrap();
    let dir = tmp.path().join("out");
    sim::write_outputs(&dir, &s, &out).unwrap();
    let text = std::fs::read_to_string(dir.join("metrics.json")).unwrap();
    assert!(!text.contains("NaN"), "metrics.json carries NaN");
    let j: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert!(j["max_abs_e_window"][0].is_null() && j["rms_e_window"][1].is_null());
    assert!(j["absent"][0].as_str().unwrap().contains("starts after"));
    tmp.close().unwrap();
}
