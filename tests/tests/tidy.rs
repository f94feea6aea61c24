//! House rules kept as tests ("tidy", after rust-analyzer): every Rust file
//! in the workspace starts with a module doc (`//!`, or the crate doc pulled
//! from the README), and no test is ignored or marked should-panic (a
//! panic on user input is a bug here; expected failures are typed errors).

use std::path::{Path, PathBuf};

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ sits in the workspace root")
        .to_path_buf()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if path.is_dir() {
            if name != "target" && name != ".git" && name != "out" {
                rust_files(&path, out);
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn all_rust_files() -> Vec<PathBuf> {
    let root = workspace_root();
    let mut files = Vec::new();
    for sub in ["crates", "xtask", "tests"] {
        rust_files(&root.join(sub), &mut files);
    }
    files.sort();
    assert!(
        files.len() > 50,
        "found only {} Rust files: is the walk broken?",
        files.len()
    );
    files
}

#[test]
fn every_rust_file_starts_with_a_module_doc() {
    let mut missing = Vec::new();
    for f in all_rust_files() {
        let text = std::fs::read_to_string(&f).expect("readable source");
        let first = text.lines().map(str::trim).find(|l| !l.is_empty());
        let ok =
            first.is_some_and(|l| l.starts_with("//!") || l.starts_with("#![doc = include_str!"));
        if !ok {
            missing.push(f.display().to_string());
        }
    }
    assert!(
        missing.is_empty(),
        "files without a leading `//!` doc: {missing:#?}"
    );
}

#[test]
fn no_ignored_or_should_panic_tests() {
    // Built from pieces so that this file does not match itself.
    let banned = [concat!("#[", "ignore"), concat!("#[", "should_panic")];
    let mut hits = Vec::new();
    for f in all_rust_files() {
        let text = std::fs::read_to_string(&f).expect("readable source");
        for (i, line) in text.lines().enumerate() {
            if banned.iter().any(|b| line.contains(b)) {
                hits.push(format!("{}:{}", f.display(), i + 1));
            }
        }
    }
    assert!(hits.is_empty(), "banned test attributes: {hits:#?}");
}
