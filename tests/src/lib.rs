//! Workspace-level integration tests live in `tests/tests/*.rs`; this library
//! is empty and exists so that Cargo has a package to hang them on.
