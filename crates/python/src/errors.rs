//! The exception hierarchy of the `neurobarrier` Python package and the
//! conversions from the Rust crates' typed errors.
//!
//! ```text
//! ValueError
//! └── NeurobarrierError
//!     ├── ModelError          robot_model::ModelError (URDF, locks, payloads)
//!     ├── ConfigError         control::ConfigError, nn::NnError (gains, networks)
//!     ├── ScenarioError       sim::ScenarioError (unknown keys, bad values, missing URDF)
//!     ├── SimulationError     sim::SimError other than a scenario error
//!     └── StepError           control::StepError (one control step refused)
//!         ├── BarrierReached           |x_1i| ≥ k_ai (attributes joint, x1, ka)
//!         ├── ReferenceOutsideBarrier  |x_di| ≥ k_ai (attributes joint, xd, ka)
//!         └── NonFiniteError           NaN/∞ input or result (attributes what, joint)
//! ```
//!
//! Every message is the Rust error's `Display`, which names the file, field,
//! joint and value at fault, passed through [`tidy`]: a number written with
//! more than 17 digits (a Rust `{}` of 1e300 has 301) is rewritten in
//! exponent form (control's and sim's messages already print values in
//! `Debug` form; this catches the crates' other `Display` sites), and any run of more than [`MAX_ECHO_CHARS`] characters
//! without a space (an echoed input: a path, a value, a key) is cut to its
//! start and end with its length stated, so a message never echoes a
//! megabyte of input.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

pyo3::create_exception!(
    neurobarrier,
    NeurobarrierError,
    PyValueError,
    "Base class of every neurobarrier error (a ValueError)."
);
pyo3::create_exception!(
    neurobarrier,
    ModelError,
    NeurobarrierError,
    "A URDF could not be loaded (the message names the file and the joint, link or attribute)."
);
pyo3::create_exception!(
    neurobarrier,
    ConfigError,
    NeurobarrierError,
    "Invalid controller gains or network settings (names the quantity, joint and value)."
);
pyo3::create_exception!(
    neurobarrier,
    ScenarioError,
    NeurobarrierError,
    "An invalid scenario (names the key, and its line for a file)."
);
pyo3::create_exception!(
    neurobarrier,
    SimulationError,
    NeurobarrierError,
    "A simulation could not be set up or its output not written."
);
pyo3::create_exception!(
    neurobarrier,
    StepError,
    NeurobarrierError,
    "A control step was refused (base of BarrierReached, ReferenceOutsideBarrier, NonFiniteError)."
);
pyo3::create_exception!(
    neurobarrier,
    BarrierReached,
    StepError,
    "A joint is at or past its barrier, |x1[joint]| >= ka; attributes joint, x1 (rad), ka (rad)."
);
pyo3::create_exception!(
    neurobarrier,
    ReferenceOutsideBarrier,
    StepError,
    "The reference is at or past the barrier, |xd[joint]| >= ka; attributes joint, xd (rad), ka (rad)."
);
pyo3::create_exception!(
    neurobarrier,
    NonFiniteError,
    StepError,
    "A NaN or infinite input or result; attributes what (the quantity) and joint."
);

pyo3::create_exception!(
    neurobarrier,
    ModelWarning,
    pyo3::exceptions::PyUserWarning,
    "A URDF loaded but is physically suspect (a non-PSD or triangle-violating inertia, a \
     tensor without mass, a singular M(0), ...): issued by warnings.warn once per finding, \
     naming the link or joint; `strict_inertia=True` refuses the inertia classes instead."
);

/// Issues each of `model`'s load warnings as a Python `ModelWarning`
/// (`warnings.warn`, attributed to the caller's line).
///
/// # Errors
/// The warnings filter turned the warning into an exception (`-W error`).
pub fn warn_model(py: Python<'_>, model: &robot_model::Model) -> PyResult<()> {
    let category = py.get_type::<ModelWarning>();
    for w in model.warnings() {
        let text = std::ffi::CString::new(w.to_string().replace('\0', " "))
            .unwrap_or_else(|_| c"(unprintable warning)".to_owned());
        PyErr::warn(py, &category, &text, 1)?;
    }
    Ok(())
}

/// Adds the exception classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("NeurobarrierError", py.get_type::<NeurobarrierError>())?;
    m.add("ModelError", py.get_type::<ModelError>())?;
    m.add("ModelWarning", py.get_type::<ModelWarning>())?;
    m.add("ConfigError", py.get_type::<ConfigError>())?;
    m.add("ScenarioError", py.get_type::<ScenarioError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add("StepError", py.get_type::<StepError>())?;
    m.add("BarrierReached", py.get_type::<BarrierReached>())?;
    m.add(
        "ReferenceOutsideBarrier",
        py.get_type::<ReferenceOutsideBarrier>(),
    )?;
    m.add("NonFiniteError", py.get_type::<NonFiniteError>())?;
    Ok(())
}

/// Longest run of characters without a space that a message echoes: 200.
pub const MAX_ECHO_CHARS: usize = 200;

/// `s` if it has at most [`MAX_ECHO_CHARS`] characters, else its first 120
/// and last 40 characters around `… (N characters) …`.
pub fn capped(s: &str) -> String {
    let n = s.chars().count();
    if n <= MAX_ECHO_CHARS {
        return s.to_owned();
    }
    let head: String = s.chars().take(120).collect();
    let tail: String = s.chars().skip(n - 40).collect();
    format!("{head}… ({n} characters) …{tail}")
}

/// A message as Python shows it: each run of digits longer than 17 (with
/// its sign, point and fraction) in exponent form, then each
/// space-free run over [`MAX_ECHO_CHARS`] characters [`capped`].
pub fn tidy(msg: &str) -> String {
    let mut out = String::with_capacity(msg.len().min(4096));
    let mut chars = msg.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        if c.is_ascii_digit() {
            let mut end = i + 1;
            while let Some(&(j, d)) = chars.peek() {
                if d.is_ascii_digit() || d == '.' {
                    end = j + 1;
                    chars.next();
                } else {
                    break;
                }
            }
            let num = &msg[i..end];
            let digits = num.bytes().filter(u8::is_ascii_digit).count();
            match num.parse::<f64>() {
                Ok(x) if digits > 17 => out.push_str(&format!("{x:e}")),
                _ => out.push_str(num),
            }
        } else {
            out.push(c);
        }
    }
    out.split(' ').map(capped).collect::<Vec<_>>().join(" ")
}

/// A URDF error as `ModelError`.
pub fn model_error(e: &robot_model::ModelError) -> PyErr {
    ModelError::new_err(tidy(&e.to_string()))
}

/// A controller configuration error as `ConfigError`.
pub fn config_error(e: &control::ConfigError) -> PyErr {
    ConfigError::new_err(tidy(&e.to_string()))
}

/// A network construction error as `ConfigError`.
pub fn nn_error(e: &nn::NnError) -> PyErr {
    ConfigError::new_err(tidy(&e.to_string()))
}

/// A scenario error as `ScenarioError`.
pub fn scenario_error(e: &sim::ScenarioError) -> PyErr {
    ScenarioError::new_err(tidy(&e.to_string()))
}

/// A simulation error: `ScenarioError` for a bad scenario, `SimulationError` otherwise.
pub fn sim_error(e: &sim::SimError) -> PyErr {
    match e {
        sim::SimError::Scenario(s) => scenario_error(s),
        other => SimulationError::new_err(tidy(&other.to_string())),
    }
}

/// A refused control step as the matching `StepError` subclass, with its
/// fields as attributes.
pub fn step_error(py: Python<'_>, e: &control::StepError) -> PyErr {
    let msg = tidy(&e.to_string());
    let err = match e {
        control::StepError::BarrierReached { .. } => BarrierReached::new_err(msg),
        control::StepError::ReferenceOutsideBarrier { .. } => ReferenceOutsideBarrier::new_err(msg),
        control::StepError::NonFinite { .. } => NonFiniteError::new_err(msg),
    };
    let value = err.value(py);
    let set = || -> PyResult<()> {
        match *e {
            control::StepError::BarrierReached { joint, x1, ka } => {
                value.setattr("joint", joint)?;
                value.setattr("x1", x1)?;
                value.setattr("ka", ka)
            }
            control::StepError::ReferenceOutsideBarrier { joint, xd, ka } => {
                value.setattr("joint", joint)?;
                value.setattr("xd", xd)?;
                value.setattr("ka", ka)
            }
            control::StepError::NonFinite { what, joint } => {
                value.setattr("what", what)?;
                value.setattr("joint", joint)
            }
        }
    };
    match set() {
        Ok(()) => err,
        Err(e) => e,
    }
}
