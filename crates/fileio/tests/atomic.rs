//! Atomic writes: the destination holds the old or the new bytes, never a
//! mixture, and no temporary file survives a success or a failure. Each test
//! works in its own folder (a fresh temporary directory each), so the
//! tests can run in parallel.

use std::fs;
use std::path::{Path, PathBuf};

use neurobarrier_fileio::Error;
use neurobarrier_fileio::atomic::{temp_path_for, write_atomic, write_with};

/// A fresh, empty directory of the calling test's own (unique name), kept
/// alive by the returned guard and removed when it drops.
fn fresh_dir(test: &str) -> (tempfile::TempDir, PathBuf) {
    let d = tempfile::Builder::new()
        .prefix(&format!("nb-fileio-{test}-"))
        .tempdir()
        .unwrap();
    let p = d.path().to_path_buf();
    (d, p)
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    v.sort();
    v
}

#[test]
fn write_replaces_content_and_leaves_no_temporary() {
    let (_guard, dir) = fresh_dir("replace");
    let dest = dir.join("a.txt");
    write_atomic(&dest, b"first").unwrap();
    write_atomic(&dest, b"second").unwrap();
    assert_eq!(fs::read(&dest).unwrap(), b"second");
    assert_eq!(entries(&dir), ["a.txt"]);
}

#[test]
fn a_failing_producer_leaves_neither_temporary_nor_destination() {
    let (_guard, dir) = fresh_dir("producer");
    let dest = dir.join("b.png");
    let err = write_with(&dest, |tmp| -> Result<(), Error> {
        assert_eq!(tmp.extension().unwrap(), "png", "the extension is kept");
        assert_eq!(tmp.parent(), Some(dir.as_path()), "beside the destination");
        fs::write(tmp, b"half").unwrap();
        Err(Error::Output {
            path: tmp.to_path_buf(),
            reason: "encoder failed".into(),
        })
    });
    assert!(matches!(err, Err(Error::Output { .. })));
    assert!(entries(&dir).is_empty(), "{:?}", entries(&dir));
}

#[test]
fn a_failed_write_names_the_path_and_keeps_the_old_file() {
    let (_guard, dir) = fresh_dir("fail");
    let dest = dir.join("c.json");
    write_atomic(&dest, b"old").unwrap();
    // The destination's folder is missing: the temporary cannot be created.
    let missing = dir.join("no-such-folder").join("c.json");
    let e = write_atomic(&missing, b"new").unwrap_err();
    assert!(matches!(&e, Error::Io { path, .. } if path.starts_with(dir.join("no-such-folder"))));
    assert!(e.to_string().contains("no-such-folder"), "{e}");
    // Renaming over a directory fails after the temporary was written: the
    // temporary is removed and the directory untouched.
    let over_dir = dir.join("sub");
    fs::create_dir(&over_dir).unwrap();
    fs::write(over_dir.join("keep"), b"k").unwrap();
    assert!(write_atomic(&over_dir, b"x").is_err());
    assert_eq!(entries(&dir), ["c.json", "sub"]);
    assert_eq!(fs::read(&dest).unwrap(), b"old");
}

#[test]
fn temporary_names_are_unique_and_hidden() {
    let dest = Path::new("/x/figure.svg");
    let (a, b) = (temp_path_for(dest), temp_path_for(dest));
    assert_ne!(a, b);
    for t in [&a, &b] {
        let name = t.file_name().unwrap().to_str().unwrap();
        assert!(name.starts_with(".figure.svg."), "{name}");
        assert!(name.ends_with(".tmp.svg"), "{name}");
        assert_eq!(t.parent(), dest.parent());
    }
}
