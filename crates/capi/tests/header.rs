//! `include/neurobarrier.h` is what cbindgen generates from the crate today:
//! the test regenerates it in memory and fails, naming the command that
//! rewrites it, when the checked-in file differs.

use std::path::Path;

const BLESS: &str = "NEUROBARRIER_BLESS_HEADER";

#[test]
fn checked_in_header_is_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_crate(dir)
        .with_config(config)
        .generate()
        .expect("cbindgen generates the header");
    let mut fresh = Vec::new();
    bindings.write(&mut fresh);
    let fresh = String::from_utf8(fresh).expect("UTF-8 header");
    let path = dir.join("include").join("neurobarrier.h");
    if std::env::var_os(BLESS).is_some() {
        std::fs::write(&path, &fresh).expect("write include/neurobarrier.h");
        return;
    }
    let current = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        current == fresh,
        "{} is stale (it differs from what cbindgen generates from src/); regenerate it with\n    \
         {BLESS}=1 cargo test -p neurobarrier-capi --test header",
        path.display()
    );
    for f in [
        "nb_controller_create_from_toml",
        "nb_controller_create_from_path",
        "nb_controller_step",
        "nb_controller_adapt",
        "nb_controller_reset",
        "nb_controller_destroy",
        "nb_last_error",
        "NB_STATUS_BARRIER",
    ] {
        assert!(fresh.contains(f), "the header lacks {f}");
    }
}
