//! `fileio::provenance::git_commit` and `git_dirty`, the workspace's one git
//! describe, inside and outside a repository.
//!
//! A test binary of its own: spawning `git` while another test thread drops
//! and retakes a `StagedDir` lock can leave the lock's file description
//! briefly shared with the child (between its fork and exec), so these
//! calls are kept out of the lib tests' process.

use std::path::Path;

use neurobarrier_fileio::provenance::{git_commit, git_dirty};

#[test]
fn git_describe_inside_and_outside_a_repository() {
    let outside = tempfile::Builder::new()
        .prefix("nb-git-")
        .tempdir()
        .unwrap();
    assert_eq!(git_commit(outside.path()), None);
    assert_eq!(git_dirty(outside.path()), None);
    outside.close().unwrap();
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    // Only in a checkout (`.git` is a directory, or a file in a worktree); a
    // packaged crate has none.
    if here.join("../../.git").exists() {
        let c = git_commit(here).expect("a commit in the checkout");
        assert!(c.len() == 40 || c.len() == 64, "{c}");
        assert!(c.bytes().all(|b| b.is_ascii_hexdigit()), "{c}");
        assert!(git_dirty(here).is_some());
        // An empty directory means the current one (the test's cwd is the
        // crate directory).
        assert_eq!(git_commit(Path::new("")), git_commit(here));
    }
}
