//! `neurobarrier._native`: the Python extension module of the `neurobarrier`
//! package (pyo3, stable ABI for CPython ≥ 3.10, NumPy arrays in and out).
//!
//! It binds the workspace crates without adding numerics of its own:
//! [`dynamics`] (robot-model: `Model`), [`networks`] (nn: `Dcrbf`,
//! `ConventionalRbf`, `ConstantRegressor`), [`controllers`] (control: `IblfController` and the
//! baselines), [`simulate`] (sim: `simulate`, `load_scenario`), [`experiments`]
//! (`reproduce_paper`, `compare`, `scaling`), [`sweep`] (the sweep engine's local
//! backend, and the driver and worker halves of the Ray backend),
//! [`external`] (`ExternalLoop`, `plant_rollout`: a plant stepped in Python,
//! e.g. MuJoCo), [`gym`] (`Env`, `VecEnv`: the environment of
//! `neurobarrier.gym`) and [`errors`] (the exception hierarchy). The pure-Python package in
//! `python/neurobarrier/` re-exports everything and holds the type stubs.
//!
//! Nothing here panics on user input: every argument is validated (dtype,
//! shape, finiteness, ranges) before a Rust function that would assert on
//! it is called, and every Rust error becomes a typed Python exception.

// pyo3's `#[pymodule]`, `#[pyclass]` and `create_exception!` macros expand to
// `unsafe` FFI glue (type objects, method tables) that is sound by pyo3's own
// contract; this crate writes no `unsafe` block itself.
#![allow(unsafe_code)]

use pyo3::prelude::*;

pub mod arrays;
pub mod batch;
pub mod controllers;
pub mod dynamics;
pub mod errors;
pub mod experiments;
pub mod external;
pub mod gym;
pub mod networks;
pub mod simulate;
pub mod sweep;

/// The extension module. Adding a function is one `add_function` line here
/// plus its re-export in `python/neurobarrier/__init__.py` and its stub.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<dynamics::PyModel>()?;
    m.add_class::<networks::PyDcrbf>()?;
    m.add_class::<networks::PyConventionalRbf>()?;
    m.add_class::<networks::PyConstantRegressor>()?;
    m.add_class::<controllers::PyController>()?;
    m.add_class::<controllers::PyIblfController>()?;
    m.add_class::<controllers::PyLogBlfController>()?;
    m.add_class::<controllers::PyBacksteppingController>()?;
    m.add_function(wrap_pyfunction!(controllers::controller, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::load_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(experiments::reproduce_paper, m)?)?;
    m.add_function(wrap_pyfunction!(experiments::compare, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_run_batch, m)?)?;
    m.add_class::<sweep::PySweepSession>()?;
    m.add_function(wrap_pyfunction!(experiments::scaling, m)?)?;
    m.add_class::<external::PyExternalLoop>()?;
    m.add_function(wrap_pyfunction!(external::plant_rollout, m)?)?;
    m.add_class::<gym::PyEnv>()?;
    m.add_class::<gym::PyVecEnv>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
